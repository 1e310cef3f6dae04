/* tests/bench/shear.c - what a host's shear costs a call: segremix_step with the face flux w of
   a linear shear against the same call with w = NULL (issue 9's T5), and the host helpers a
   sigma host calls with it (segremix_sigma_flux, segremix_layer_thickness), at nz = 20 and
   100 (S = 1, D = 0.1, h = 1, dt = 1e-3: one sub-step). Trials of the two calls alternate
   (thread CPU time, the least of 401 trials of 1000 calls each: on a shared machine the
   least of many short alternated trials moves by a few per cent, a median of a few long ones
   by tens). `make bench-shear`; a benchmark, never a test. */
#define _POSIX_C_SOURCE 199309L
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static volatile double sink;

int main(void)
{
    static const int NZ[2] = {20, 100};
    enum { TRIALS = 401, CALLS = 1000 };
    int a;
    printf("### segremix_step with a shear w against w = NULL (gcc -O2; least of %d alternated trials of %d calls)\n\n",
           TRIALS, CALLS);
    printf("| nz | w = NULL (ns a call) | with w | ratio (T5 at nz = 20, target <= 1.3) | segremix_sigma_flux | segremix_layer_thickness |\n");
    printf("|---|---|---|---|---|---|\n");
    for (a = 0; a < 2; a++) {
        int nz = NZ[a], k, r, c, m;
        segremix_params p = segremix_params_default(1.0, 0.1);
        double *phi[2], *w = (double *)malloc(((size_t)nz + 1) * sizeof(double));
        double *div = (double *)malloc((size_t)nz * sizeof(double));
        double *t = (double *)malloc((size_t)nz * sizeof(double)), best[4] = {1e30, 1e30, 1e30, 1e30};
        void *work = malloc(segremix_work_size(nz));
        for (k = 0; k <= nz; k++) w[k] = 0.2 * ((double)k / nz) * (1.0 - (double)k / nz);
        for (k = 0; k < nz; k++) div[k] = 0.2 * (1.0 - 2.0 * (k + 0.5) / nz) / nz;
        for (m = 0; m < 2; m++) {
            phi[m] = (double *)malloc((size_t)nz * sizeof(double));
            for (k = 0; k < nz; k++) phi[m][k] = 0.5 + 0.4 * sin(6.0 * (k + 0.5) / nz);
        }
        for (r = 0; r < TRIALS; r++)
            for (m = 0; m < 4; m++) {
                double t0 = now(), e;
                for (c = 0; c < CALLS; c++) {
                    if (m == 0) segremix_step(&p, nz, 1.0, 1e-3, phi[0], NULL, work);
                    else if (m == 1) segremix_step(&p, nz, 1.0, 1e-3, phi[1], w, work);
                    else if (m == 2) segremix_sigma_flux(nz, div, w);
                    else segremix_layer_thickness(nz, 1.0, 1e-3, w, t);
                }
                e = (now() - t0) / CALLS * 1e9;
                if (e < best[m]) best[m] = e;
            }
        sink = phi[0][0] + phi[1][0] + t[0];
        printf("| %d | %.1f | %.1f | %.2f | %.1f | %.1f |\n", nz, best[0], best[1], best[1] / best[0], best[2], best[3]);
        for (m = 0; m < 2; m++) free(phi[m]);
        free(w); free(div); free(t); free(work);
    }
    return 0;
}
