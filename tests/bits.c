/* tests/bits.c - one hash of the bits of many calls, for comparing builds (tests/bits.mk):
   segremix promises results that do not depend on the compiler, its flags (-O level,
   -march, the -O2 the implementation compiles itself at, SEGREMIX_KEEP_OPT_LEVEL) or the
   instruction set chosen at run time. Each build of this program prints the FNV-1a hash
   of every double written by segremix_step (orders 1 and 2, kappa, a shear w, stiff and
   equilibrium calls, the coarse regime), segremix_step_columns and segremix_mean_flux,
   after a fixed sequence of calls from fixed starts; bits_check.sh requires every build to
   print the same. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include <stdio.h>
#include <string.h>
#include <stdint.h>

static uint64_t hash = 1469598103934665603ULL;

static void mix(const double *x, int n)
{
    int i, b;
    for (i = 0; i < n; i++) {
        unsigned char c[sizeof(double)];
        memcpy(c, &x[i], sizeof c);
        for (b = 0; b < (int)sizeof c; b++) hash = (hash ^ c[b]) * 1099511628211ULL;
    }
}

enum { NZMAX = 160, NCOL = 21 };
static double phi[NZMAX * NCOL], wf[(NZMAX + 1) * NCOL], hh[NCOL];
static double work[1 << 18];

/* The starts from integers and single divisions only: no a*b + c that a compiler could
   fuse in this file (where no pragma of the header reaches), so every build steps the same
   inputs. */
static void start(int nz, int ncol, int shape)
{
    int j, k;
    for (j = 0; j < ncol; j++) {
        hh[j] = (double)(500 + (j * 37 + shape * 11) % 700) / 1000.0;
        for (k = 0; k < nz; k++) {
            double v;
            if (shape == 0) v = (double)(50 + (k * 7919 + j * 104729) % 901) / 1000.0;
            else if (shape == 1) v = 2 * k < nz ? 0.0 : 1.0; /* reverse graded */
            else v = (k * 7 + j * 3) % 5 == 0 ? 1.0 : 0.3;
            phi[(size_t)j * nz + k] = v;
        }
        for (k = 0; k <= nz; k++) /* a face flux well inside the thickness test for dt < 0.1 */
            wf[(size_t)j * (nz + 1) + k] = k > 0 && k < nz ? (double)((k * 13 + j * 7) % 11 - 5) / 2000.0 : 0.0;
    }
}

int main(void)
{
    static const int nzs[] = {1, 3, 4, 7, 20, 33, 100, 160};
    static const double dts[] = {1e-3, 0.05, 1.0, 30.0};
    int a, b, o, kp, s, n, j, bad = 0, calls = 0;
    if (segremix_work_size(NZMAX) > sizeof work || segremix_columns_work_size(NZMAX, NCOL) > sizeof work) {
        printf("bits: 0 passed, 1 failed (workspace)\n");
        return 1;
    }
    for (a = 0; a < (int)(sizeof nzs / sizeof nzs[0]); a++)
        for (b = 0; b < (int)(sizeof dts / sizeof dts[0]); b++)
            for (o = 1; o <= 2; o++)
                for (kp = 0; kp < 2; kp++)
                    for (s = 0; s < 3; s++) {
                        int nz = nzs[a];
                        segremix_params p = segremix_params_default(1.0, s == 2 ? 0.0 : 0.02);
                        p.order = o;
                        p.kappa = kp ? 0.6 : 0.0;
                        start(nz, NCOL, s);
                        for (n = 0; n < 4; n++)
                            for (j = 0; j < NCOL; j++) {
                                const double *w = (j % 4 == 1 && dts[b] < 0.1) ? wf + (size_t)j * (nz + 1) : NULL;
                                { int rc = segremix_step(&p, nz, hh[j], dts[b], phi + (size_t)j * nz, w, work); if (rc) { bad = 1; printf("rc %d nz %d dt %g o %d s %d j %d\n", rc, nz, dts[b], o, s, j); } }
                                calls++;
                            }
                        mix(phi, nz * NCOL);
#ifndef SEGREMIX_NO_COLUMNS
                        start(nz, NCOL, s);
                        for (n = 0; n < 4; n++) {
                            bad |= segremix_step_columns(&p, nz, NCOL, hh, dts[b], phi, 1, nz, NULL, 0, 0, work) != SEGREMIX_OK;
                            calls++;
                        }
                        mix(phi, nz * NCOL);
#endif
                    }
#ifndef SEGREMIX_NO_HOST
    {
        /* segremix_mean_flux on a grid of literals (both profiles, kappa from 0 to within
           1e-12 of 1, z0 from 1e-7 to 1e5, phibar from 1e-300 to 1 - 1e-12): its own exp,
           expm1 and log1p (segremix__mf_vmath) are two an instruction on SSE2 and plain C
           with SEGREMIX_NO_VECTOR_EXTENSIONS, one source; the gcc-O2-novec build compares
           the two */
        static const double z0s[] = {1e-7, 1e-4, 3e-3, 0.02, 0.07, 0.3, 1.0, 3.0, 30.0, 1e5};
        static const double phs[] = {1e-300, 1e-12, 1e-3, 0.05, 0.3, 0.5, 0.77, 0.95, 0.999, 0.999999999999};
        static const double kps[] = {0.0, 0.3, 0.9, 0.99, 0.999999999999};
        int pr, iz, ip, ik;
        for (pr = 0; pr < 2; pr++)
            for (ik = 0; ik < 5; ik++)
                for (iz = 0; iz < 10; iz++)
                    for (ip = 0; ip < 10; ip++) {
                        segremix_params p = segremix_params_default(1.0, z0s[iz]);
                        double fd[2] = {-1.0, -1.0};
                        p.kappa = kps[ik];
                        bad |= segremix_mean_flux(&p, 1.0, phs[ip], pr ? SEGREMIX_PROFILE_BAGNOLD : SEGREMIX_PROFILE_LINEAR,
                                                  0.3, fd, fd + 1) != SEGREMIX_OK;
                        calls++;
                        mix(fd, 2);
                    }
    }
#endif
    printf("bits: %d calls, hash %016llx\n", calls, (unsigned long long)hash);
    printf("bits: %d passed, %d failed\n", !bad, bad);
    return bad;
}
