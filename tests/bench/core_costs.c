/* tests/bench/core_costs.c - the figures quoted for the core step (issue 2):
   1. mass drift of one column over 1e6 calls (nz = 100, S = 1, D = 0.1, dt = 1e-3, h = 1),
      measured with a compensated sum, in units of nz eps;
   2. the cost of one call against the Courant number S dt nz/h, from 0.1 (ordinary) to
      1e6 (the largest tested), with the regime and sub-steps each uses.
   Timings are printed, never asserted. Run: make core-costs */
#define _POSIX_C_SOURCE 199309L
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include <stdio.h>
#include <stdlib.h>
#include <float.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double ksum(const double *x, int n)
{
    double s = 0.0, c = 0.0;
    int k;
    for (k = 0; k < n; k++) {
        double t = s + x[k];
        c += fabs(s) >= fabs(x[k]) ? (s - t) + x[k] : (x[k] - t) + s;
        s = t;
    }
    return s + c;
}

int main(int argc, char **argv)
{
    enum { NZ = 100 };
    double phi[NZ], m0, m1, maxdev = 0.0, t0;
    void *work = malloc(segremix_work_size(NZ));
    segremix_params p = segremix_params_default(1.0, 0.1);
    long n, nsteps = argc > 1 ? atol(argv[1]) : 1000000L;
    int k, order;
    for (order = 1; order <= 2; order++) {
        p.order = order;
        for (k = 0; k < NZ; k++) phi[k] = 0.55;
        m0 = ksum(phi, NZ);
        maxdev = 0.0;
        t0 = now();
        for (n = 0; n < nsteps; n++) {
            segremix_step(&p, NZ, 1.0, 1e-3, phi, NULL, work);
            if (n % 1000 == 0) {
                double d = fabs(ksum(phi, NZ) - m0);
                if (d > maxdev) maxdev = d;
            }
        }
        m1 = ksum(phi, NZ);
        printf("order %d: %ld calls in %.2f s: mass drift %.3g (%.2f nz eps), largest excursion %.3g (%.2f nz eps)\n",
               order, nsteps, now() - t0, m1 - m0, (m1 - m0) / (NZ * DBL_EPSILON), maxdev, maxdev / (NZ * DBL_EPSILON));
    }
    printf("\ncost of one call, nz = %d, h = 1, S = 1, D = 0.1 (z0 = 0.1), alternating 0/1 layers:\n", NZ);
    printf("  S dt nz/h   order  regime  substeps   ns/call   ratio to ordinary\n");
    for (order = 1; order <= 2; order++) {
        double cour, base = 0.0;
        p.order = order;
        for (cour = 0.1; cour <= 1.01e6; cour *= 10.0) {
            double dt = cour / NZ, best = 1e300;
            int rep, calls = 2000;
            segremix_stats st = {0, 0, 0};
            for (rep = 0; rep < 5; rep++) {
                double t;
                int c;
                t0 = now();
                for (c = 0; c < calls; c++) {
                    for (k = 0; k < NZ; k++) phi[k] = (double)(k % 2);
                    segremix_step_ex(&p, NZ, 1.0, dt, phi, NULL, work, segremix_work_size(NZ), &st);
                }
                t = (now() - t0) / calls * 1e9;
                if (t < best) best = t;
            }
            if (cour < 0.2) base = best;
            printf("  %9.3g   %5d   %6d   %8d   %7.0f   %6.2f\n", cour, order, st.regime, st.substeps, best, best / base);
        }
    }
    free(work);
    return 0;
}
