/* tests/bench/meanflux_bench.c - ns per call of segremix_mean_flux (issue 12), by profile
   and by range of z0, F and dF both wanted, for kappa = 0 and three kappa > 0: means over
   each band, and the dearest single call of a grid. Timings are printed, never tested.
   Build and run: make bench-meanflux */
#define _POSIX_C_SOURCE 199309L
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include <stdio.h>
#include <math.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#define NV 1024

int main(void)
{
    static double z0s[NV], phis[NV];
    const int kinds[] = {SEGREMIX_PROFILE_PLUG, SEGREMIX_PROFILE_LINEAR, SEGREMIX_PROFILE_BAGNOLD};
    const char *names[] = {"plug", "linear(0.3)", "bagnold"};
    const double lo[] = {1e-6, 1e-3, 0.03, 1.0, 1e-6}, hi[] = {1e-3, 0.03, 1.0, 1e3, 1e3};
    const char *band[] = {"z0 1e-6..1e-3", "z0 1e-3..0.03", "z0 0.03..1", "z0 1..1e3", "z0 1e-6..1e3 (all)"};
    int b, k, i, rep;
    unsigned s = 12345u;
    double sink = 0.0;
    const double kappas[] = {0.0, 0.3, 0.9, 0.99};
    int q;
    printf("segremix_mean_flux: ns per call (F and dF), phibar uniform in (0,1), z0 log-uniform\n");
    for (q = 0; q < 4; q++) {
    printf("kappa = %-12g %12s %12s %12s\n", kappas[q], names[0], names[1], names[2]);
    for (b = 0; b < 5; b++) {
        for (i = 0; i < NV; i++) {
            s = s * 1664525u + 1013904223u;
            phis[i] = ((double)(s >> 8) + 0.5) / 16777216.0;
            s = s * 1664525u + 1013904223u;
            z0s[i] = lo[b] * pow(hi[b] / lo[b], (double)(s >> 8) / 16777216.0);
        }
        printf("%-20s", band[b]);
        for (k = 0; k < 3; k++) {
            double t0, t1, best = 1e30;
            for (rep = 0; rep < 7; rep++) {
                t0 = now();
                for (i = 0; i < NV * 20; i++) {
                    segremix_params p = segremix_params_default(1.0, z0s[i % NV]);
                    double F, dF;
                    p.kappa = kappas[q];
                    segremix_mean_flux(&p, 1.0, phis[i % NV], kinds[k], 0.3, &F, &dF);
                    sink += F + dF;
                }
                t1 = now();
                if (t1 - t0 < best) best = t1 - t0;
            }
            printf(" %12.1f", 1e9 * best / (NV * 20.0));
        }
        printf("\n");
    }
    /* the dearest single call: z0 at 4 a decade from 1e-6 to 1e3, phibar 0.05 .. 0.95,
       each point called 400 times in a row (least of 3) */
    printf("%-20s", "worst single call");
    for (k = 0; k < 3; k++) {
        double worst = 0.0, wz = 0.0, wp = 0.0;
        int iz, ip;
        for (iz = 0; iz <= 36; iz++)
            for (ip = 0; ip <= 18; ip++) {
                double z0 = pow(10.0, -6.0 + 0.25 * iz), ph = 0.05 + 0.05 * ip, best = 1e30;
                for (rep = 0; rep < 3; rep++) {
                    double t0 = now(), t1;
                    for (i = 0; i < 400; i++) {
                        segremix_params p = segremix_params_default(1.0, z0);
                        double F, dF;
                        p.kappa = kappas[q];
                        segremix_mean_flux(&p, 1.0, ph, kinds[k], 0.3, &F, &dF);
                        sink += F + dF;
                    }
                    t1 = now();
                    if (t1 - t0 < best) best = t1 - t0;
                }
                if (best > worst) { worst = best; wz = z0; wp = ph; }
            }
        printf(" %5.0f (%.0e,%.2f)", 1e9 * worst / 400.0, wz, wp);
    }
    printf("   ns (z0, phibar)\n");
    }
    printf("(checksum %g)\n", sink);
    return 0;
}
