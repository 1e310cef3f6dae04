/* tests/fuzz/fuzz_meanflux.c - libFuzzer harness for segremix_mean_flux (issue 12) and
 * segremix_column_equilibrium: random and extreme S, D, kappa, h, phibar, profile and alpha
 * (raw bits, [0,1), decades from 1e-320 to 1e320, values next to 0 and 1, the quarters).
 * segremix_mean_flux:
 *  - on error, F and dF are untouched;
 *  - on OK, F is in [0,1] and between the sharp state's flux G(phibar) and phibar
 *    (phi_eq falls with zeta and u/ubar rises, so the steady state's flux lies between the
 *    fully segregated and the uniform column's), to 1e-12; dF is finite and >= 0;
 *  - F does not fall when phibar grows by a small step, to 5e-14 (tests/test_meanflux.c
 *    asks 3e-14 on its points; at kappa within a few ulps of 1 LINEAR's closed form, whose
 *    terms are allowed up to 8, rounds F by up to 1.5e-14 either way: this harness found a
 *    fall of 3.0e-14 at kappa = 1 - 2.2e-16, phibar = 1 - 9e-15).
 * segremix_column_equilibrium on the same S, D, kappa and h and a column of 1 to 64 layers
 * (values on a grid of 200, or drawn as above): untouched on error and where h == 0 or
 * nz == 1; otherwise bounded, non-increasing from the base up and with the input's mean
 * (a long-double sum, to 16 eps a layer). Its seed regress-equilibrium-kappa-near-1 is the
 * column of mean 0.126 it returned as zeros at kappa = 1 - 2^-52.
 * Build and run: make fuzz (next to fuzz_step, after fuzz_columns). The corpus seed
 * tests/fuzz/corpus_meanflux/regress-bagnold-tiny-phibar is the first input it failed on
 * (dF = -8e-110 at phibar = 1e-17: g near the base lost to 1 - y sqrt(y)). */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct reader { const uint8_t *d; size_t n, i; } reader;
static unsigned rd8(reader *r) { return r->i < r->n ? r->d[r->i++] : 0u; }
static double rdval(reader *r)
{
    uint64_t u = 0;
    double x, t;
    unsigned sel = rd8(r);
    int k;
    for (k = 0; k < 8; k++) u = (u << 8) | (uint64_t)rd8(r);
    t = (double)(u >> 11) / 9007199254740992.0; /* [0,1) */
    switch (sel % 6) {
    case 0: memcpy(&x, &u, sizeof x); return x;
    case 1: return t;
    case 2: return pow(10.0, -320.0 + 640.0 * t);
    case 3: return 1.0 - pow(10.0, -17.0 * t);
    case 4: return pow(10.0, -17.0 * t);
    default: return 0.25 * (double)(u % 5u);
    }
}

/* the flux of the sharp state, fines in the bottom phibar: int_0^phibar u/ubar */
static double sharp(int prof, double al, double ph)
{
    double y = 1.0 - ph;
    if (prof == SEGREMIX_PROFILE_LINEAR) return al * ph + (1.0 - al) * ph * ph;
    if (prof == SEGREMIX_PROFILE_BAGNOLD) return (5.0 / 3.0) * ph - (2.0 / 3.0) * (1.0 - y * y * sqrt(y));
    return ph;
}

static void fz_equilibrium(reader *r, const segremix_params *p, double h)
{
    double phi[64], save[64];
    long double m0 = 0.0L, m1 = 0.0L;
    int nz = 1 + (int)(rd8(r) % 64u), k, rc, valid = 1;
    for (k = 0; k < nz; k++) {
        unsigned c = rd8(r);
        phi[k] = c < 200u ? (double)c / 199.0 : rdval(r);
        if (!(phi[k] >= -p->phi_tol && phi[k] <= 1.0 + p->phi_tol)) valid = 0;
        save[k] = phi[k];
        m0 += (long double)phi[k];
    }
    rc = segremix_column_equilibrium(p, nz, h, phi);
    if (rc != SEGREMIX_OK || h == 0.0 || nz == 1) {
        if (memcmp(phi, save, sizeof(double) * (size_t)nz) != 0) {
            fprintf(stderr, "column_equilibrium: rc %d, h %g, nz %d, but phi written\n", rc, h, nz);
            abort();
        }
        return;
    }
    if (!valid) {
        fprintf(stderr, "column_equilibrium accepted phi beyond phi_tol\n");
        abort();
    }
    m0 = m0 < 0.0L ? 0.0L : (m0 > (long double)nz ? (long double)nz : m0); /* the mean taken into [0,1] */
    for (k = 0; k < nz; k++) {
        m1 += (long double)phi[k];
        if (!(phi[k] >= 0.0 && phi[k] <= 1.0) || (k && !(phi[k] <= phi[k - 1]))) {
            fprintf(stderr, "column_equilibrium: phi[%d] = %.17g (below %.17g); nz %d S %.17g D %.17g h %.17g kappa %.17g\n",
                    k, phi[k], k ? phi[k - 1] : 1.0, nz, p->S, p->D, h, p->kappa);
            abort();
        }
    }
    if (!(fabsl(m1 - m0) <= 16.0L * (long double)DBL_EPSILON * (long double)nz)) {
        fprintf(stderr, "column_equilibrium: mean moved by %.3Lg; nz %d S %.17g D %.17g h %.17g kappa %.17g\n",
                (m1 - m0) / (long double)nz, nz, p->S, p->D, h, p->kappa);
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    reader r;
    segremix_params p = segremix_params_default(1.0, 0.1);
    double h, ph, al, F = -7.0, dF = -7.0, F2 = -7.0, dF2 = -7.0, lo, q;
    int prof, rc;
    r.d = data;
    r.n = size;
    r.i = 0;
    prof = (int)(rd8(&r) % 4u); /* 3: an unknown profile */
    p.S = rdval(&r);
    p.D = rdval(&r);
    h = rdval(&r);
    ph = rdval(&r);
    al = rdval(&r);
    p.kappa = rd8(&r) & 1u ? rdval(&r) : 0.0;
    rc = segremix_mean_flux(&p, h, ph, prof, al, &F, &dF);
    fz_equilibrium(&r, &p, h);
    if (rc != SEGREMIX_OK) {
        if (F != -7.0 || dF != -7.0) {
            fprintf(stderr, "rc %d but F, dF written\n", rc);
            abort();
        }
        return 0;
    }
    q = ph < 0.0 ? 0.0 : (ph > 1.0 ? 1.0 : ph); /* within SEGREMIX_PHI_TOL: taken as 0 or 1 */
    lo = sharp(prof, al, q);
    if (!(F >= 0.0 && F <= 1.0 && F >= lo - 1e-12 && F <= q + 1e-12) || !(dF >= 0.0) ||
        !(dF < HUGE_VAL)) {
        fprintf(stderr, "F %.17g (sharp %.17g, phibar %.17g) dF %.17g; S %.17g D %.17g h %.17g "
                        "profile %d alpha %.17g kappa %.17g\n",
                F, lo, q, dF, p.S, p.D, h, prof, al, p.kappa);
        abort();
    }
    if (q < 1.0) {
        double ph2 = q + (1.0 - q) * (double)(rd8(&r) + 1u) / 4096.0;
        if (segremix_mean_flux(&p, h, ph2, prof, al, &F2, &dF2) != SEGREMIX_OK || !(F2 >= F - 5e-14)) {
            fprintf(stderr, "F falls: %.17g at phibar %.17g, %.17g at %.17g; S %.17g D %.17g h %.17g "
                            "profile %d alpha %.17g kappa %.17g\n",
                    F, q, F2, ph2, p.S, p.D, h, prof, al, p.kappa);
            abort();
        }
    }
    return 0;
}
