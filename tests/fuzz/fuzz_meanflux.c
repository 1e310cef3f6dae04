/* tests/fuzz/fuzz_meanflux.c - libFuzzer harness for segremix_mean_flux (issue 12): random
 * and extreme S, D, kappa, h, phibar, profile and alpha (raw bits, [0,1), decades from
 * 1e-320 to 1e320, values next to 0 and 1, the quarters). Then:
 *  - on error, F and dF are untouched;
 *  - on OK, F is in [0,1] and between the sharp state's flux G(phibar) and phibar
 *    (phi_eq falls with zeta and u/ubar rises, so the steady state's flux lies between the
 *    fully segregated and the uniform column's), to 1e-12; dF is finite and >= 0;
 *  - F does not fall when phibar grows by a small step (to 3e-14, as tests/test_meanflux.c).
 * Build and run: make fuzz (next to fuzz_step, after fuzz_columns). The corpus seed
 * tests/fuzz/corpus_meanflux/regress-bagnold-tiny-phibar is the first input it failed on
 * (dF = -8e-110 at phibar = 1e-17: g near the base lost to 1 - y sqrt(y)). */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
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
        if (segremix_mean_flux(&p, h, ph2, prof, al, &F2, &dF2) != SEGREMIX_OK || !(F2 >= F - 3e-14)) {
            fprintf(stderr, "F falls: %.17g at phibar %.17g, %.17g at %.17g; S %.17g D %.17g h %.17g "
                            "profile %d alpha %.17g kappa %.17g\n",
                    F, q, F2, ph2, p.S, p.D, h, prof, al, p.kappa);
            abort();
        }
    }
    return 0;
}
