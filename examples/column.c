/* examples/column.c - one column released homogeneous (phi_m = 0.55, S_r = 1, D_r = 0.1),
   stepped to t = 2 with dt = 1e-3, printed beside the steady state (3.4) of the paper,
   with the drift of the column's mass. Build and run: make demo */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include <stdio.h>
#include <stdlib.h>
#include <math.h>

#define NZ 40

int main(void)
{
    segremix_params p = segremix_params_default(1.0, 0.1); /* S_r = 1, D_r = 0.1 */
    double phi[NZ], steady[NZ], m0 = 0.0, m1 = 0.0, l1 = 0.0, dt = 1e-3;
    void *work = malloc(segremix_work_size(NZ));
    int k, n, rc = SEGREMIX_OK, nsteps = 2000;
    if (!work) return 1;
    for (k = 0; k < NZ; k++) { phi[k] = 0.55; m0 += phi[k]; }
    for (n = 0; n < nsteps && rc == SEGREMIX_OK; n++)
        rc = segremix_step(&p, NZ, 1.0, dt, phi, NULL, work);
    if (rc != SEGREMIX_OK) {
        fprintf(stderr, "segremix_step: %s\n", segremix_result_string(rc));
        free(work);
        return 1;
    }
    segremix_steady_state(NZ, p.D / p.S, 0.55, steady);
    printf("segremix %s: homogeneous column phi_m = 0.55, S_r = 1, D_r = 0.1, nz = %d, dt = %g, t = %g\n",
           SEGREMIX_VERSION_STRING, NZ, dt, nsteps * dt);
    printf("   z      phi(t=2)  steady(3.4)\n");
    for (k = NZ - 1; k >= 0; k--) {
        double z = (k + 0.5) / NZ;
        int bar = (int)(phi[k] * 40.0 + 0.5), b;
        printf("  %5.3f   %7.4f   %7.4f   |", z, phi[k], steady[k]);
        for (b = 0; b < bar; b++) putchar('#');
        putchar('\n');
    }
    for (k = 0; k < NZ; k++) { m1 += phi[k]; l1 += fabs(phi[k] - steady[k]) / NZ; }
    printf("mass: start %.17g, end %.17g, drift %.3g over %d steps\n", m0, m1, m1 - m0, nsteps);
    printf("L1 distance from the steady state at t = 2: %.3g (the paper: all cases reach it by t = 2)\n", l1);
    free(work);
    return 0;
}
