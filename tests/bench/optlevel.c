/* tests/bench/optlevel.c - segremix_step (S = 1, D = 0.1, h = 1, dt = 1e-3: one sub-step) from
   three copies of the implementation in one process (tests/bench/optlevel_unit.c): gcc -O2;
   gcc -O3 -march=native, which compiles the implementation at -O2 (the header's pragma); and
   gcc -O3 -march=native with SEGREMIX_KEEP_OPT_LEVEL, the unit's own -O3. Trials of the three
   are interleaved (thread CPU time, the least of 200 trials of 1000 calls each), so the ratios
   are side by side; the three columns must also end bit for bit equal. `make bench-optlevel`;
   a benchmark, never a test. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <time.h>

int step_o2(int nz, double *phi, void *work, long n);
int step_o3n(int nz, double *phi, void *work, long n);
int step_o3n_keep(int nz, double *phi, void *work, long n);

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void)
{
    static const int nzs[] = {20, 100};
    int (*fn[3])(int, double *, void *, long) = {step_o2, step_o3n, step_o3n_keep};
    static const char *name[3] = {"-O2", "-O3 -march=native", "-O3 -march=native, KEEP_OPT_LEVEL"};
    void *work = malloc(1 << 20);
    int a, m, t, k, bad = 0;
    printf("### segremix_step, ns per cell-update (least of 200 interleaved trials)\n\n");
    printf("| nz | %s | %s | %s | KEEP / default at -O3n |\n|---|---|---|---|---|\n", name[0], name[1], name[2]);
    for (a = 0; a < 2; a++) {
        int nz = nzs[a];
        double phi[3][100], best[3] = {1e30, 1e30, 1e30};
        for (m = 0; m < 3; m++)
            for (k = 0; k < nz; k++) phi[m][k] = 0.5 + 0.4 * sin(6.0 * (k + 0.5) / nz);
        for (t = 0; t < 200; t++)
            for (m = 0; m < 3; m++) {
                double t0 = now();
                bad |= fn[m](nz, phi[m], work, 1000);
                t0 = now() - t0;
                if (t0 < best[m]) best[m] = t0;
            }
        bad |= memcmp(phi[0], phi[1], (size_t)nz * sizeof(double)) != 0 ||
               memcmp(phi[0], phi[2], (size_t)nz * sizeof(double)) != 0;
        printf("| %d | %.2f | %.2f | %.2f | %.2f |\n", nz, best[0] / 1000 / nz * 1e9,
               best[1] / 1000 / nz * 1e9, best[2] / 1000 / nz * 1e9, best[2] / best[1]);
    }
    printf("\nthe three copies %s\n", bad ? "DIFFER (or a call failed)" : "give the same bits");
    free(work);
    return bad;
}
