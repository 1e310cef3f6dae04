/* tests/matrix/unit_b.c - compile-matrix unit 2 of 2: includes the header (and under
 * SEGREMIX_STATIC its own private implementation) and calls the API; linked with unit_a
 * it proves there are no duplicate or missing symbols. */
#ifdef SEGREMIX_STATIC
#define SEGREMIX_IMPLEMENTATION
#endif
#include "segremix.h"

int matrix_unit_b(void);
int matrix_unit_b(void)
{
    double phi[5];
    int rc = segremix_steady_state(5, 0.1, 0.4, phi);
    if (rc != SEGREMIX_OK || !(phi[0] > phi[4])) return 1;
    return segremix_work_size(0) == 0 ? 0 : 1;
}
