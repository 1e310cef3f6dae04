/* tests/bench/meanflux_ab.c - segremix_mean_flux of two headers side by side in one process
   (this machine's speed moves by up to 1.5x from process to process, so only a ratio taken
   within one is worth quoting): the same random points, by profile, kappa and band of z0,
   in alternated trials; the least time of each kept. Prints ns a call of both and their
   ratio (new/old). Timings are printed, never tested.
   Build and run: make bench-meanflux-ab BEFORE=<git revision> */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <math.h>
#include <time.h>

double mf_old(int kind, double kappa, int n, const double *z0, const double *phibar);
double mf_new(int kind, double kappa, int n, const double *z0, const double *phibar);

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

#define NP 256
#define TRIALS 31

int main(void)
{
    static double z0s[NP], phis[NP];
    const int kinds[] = {1, 2}; /* SEGREMIX_PROFILE_LINEAR, SEGREMIX_PROFILE_BAGNOLD */
    const char *names[] = {"linear(0.3)", "bagnold"};
    const double kappas[] = {0.0, 0.3, 0.9, 0.99};
    const double lo[] = {1e-6, 1e-3, 0.03, 1.0}, hi[] = {1e-3, 0.03, 1.0, 1e3};
    int q, k, b, i, t;
    unsigned s = 12345u;
    volatile double sink = 0.0;
    printf("segremix_mean_flux, new/old: ns a call (least of %d alternated trials of %d random points)\n", TRIALS, NP);
    printf("%-6s %-12s %-22s %-22s %-22s %-22s\n", "kappa", "profile", "z0 1e-6..1e-3", "z0 1e-3..0.03", "z0 0.03..1", "z0 1..1e3");
    for (q = 0; q < 4; q++)
        for (k = 0; k < 2; k++) {
            printf("%-6g %-12s", kappas[q], names[k]);
            for (b = 0; b < 4; b++) {
                double best[2] = {1e30, 1e30};
                for (i = 0; i < NP; i++) {
                    s = s * 1664525u + 1013904223u;
                    z0s[i] = lo[b] * pow(hi[b] / lo[b], (s >> 8) / 16777216.0);
                    s = s * 1664525u + 1013904223u;
                    phis[i] = ((s >> 8) + 0.5) / 16777216.0;
                }
                for (t = 0; t < TRIALS; t++) {
                    int w;
                    for (w = 0; w < 2; w++) {
                        double t0 = now(), el;
                        sink += w ? mf_new(kinds[k], kappas[q], NP, z0s, phis)
                                  : mf_old(kinds[k], kappas[q], NP, z0s, phis);
                        el = (now() - t0) / NP * 1e9;
                        if (el < best[w]) best[w] = el;
                    }
                }
                printf("  %6.1f/%6.1f = %4.2f   ", best[1], best[0], best[1] / best[0]);
            }
            printf("\n");
        }
    return sink == 12345.0;
}
