/* tests/bench/optlevel_unit.c - one private copy of segremix (SEGREMIX_STATIC) and a loop of
   segremix_step calls, compiled by tests/bench/bench.mk once per optimisation setting, each
   under its own name (-DNAME=...), and linked with tests/bench/optlevel.c. */
#define SEGREMIX_STATIC
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"

int NAME(int nz, double *phi, void *work, long n);
int NAME(int nz, double *phi, void *work, long n)
{
    segremix_params p = segremix_params_default(1.0, 0.1);
    long i;
    int rc = 0;
    for (i = 0; i < n; i++) rc |= segremix_step(&p, nz, 1.0, 1e-3, phi, NULL, work);
    return rc;
}
