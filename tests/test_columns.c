/* tests/test_columns.c - segremix_step_columns (issue 6) is segremix_step on every column:
   random columns in layer-major, column-major and padded layouts (negative strides too),
   with and without w, mixed depths including h = 0, thin stiff columns (equilibrium),
   relaxed columns and columns whose sub-step counts differ inside one block of
   SEGREMIX_LANES. Without a fused multiply-add in the build (no __FP_FAST_FMA) the
   two must agree bit for bit, since the block kernels do the same operations in the
   same order; with one the compiler may contract the two differently, and the bound is
   then 1e-12 (a few hundred eps on O(1) values; both are within round-off of the
   scheme). Bad input in any one column must write nothing and name that column. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "test.h"
#include <stdlib.h>
#include <float.h>

static unsigned long long rng_state = 0x9e3779b97f4a7c15ULL;
static double urand(void)
{
    rng_state ^= rng_state << 13; rng_state ^= rng_state >> 7; rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

static void fill(double *phi, int nz, int kind)
{
    int k;
    for (k = 0; k < nz; k++) {
        double z = (k + 0.5) / nz;
        switch (kind % 5) {
        case 0: phi[k] = 0.55; break;
        case 1: phi[k] = z > 0.5 ? 1.0 : 0.0; break;
        case 2: phi[k] = urand(); break;
        case 3: phi[k] = 0.5 + 0.45 * sin(7.0 * z + kind); break;
        default: phi[k] = (double)(k % 2); break;
        }
    }
}

/* a depth from the mixture a host produces */
static double random_depth(int kind)
{
    switch (kind % 6) {
    case 0: return 0.0;                       /* dry column */
    case 1: return 1e-6 * (1.0 + urand());    /* thin: stiff, equilibrium */
    case 2: return 0.03 * (1.0 + urand());    /* several sub-steps, maybe relaxed */
    default: return 0.5 + urand();            /* ordinary */
    }
}

static void random_w(double *w, int nz, double h, double dt, double wmax)
{
    int k;
    double dz = h / nz, lim = 0.375 * dz / (dt > 0.0 ? dt : 1.0);
    w[0] = w[nz] = 0.0;
    for (k = 1; k < nz; k++) {
        w[k] = wmax * (2.0 * urand() - 1.0);
        if (w[k] > lim) w[k] = lim;
        if (w[k] < -lim) w[k] = -lim;
    }
}

static int worst_bits = 0;

/* one random scene, stepped both ways; returns the largest |difference| */
static double compare(int nz, int ncol, int layout, int usew, segremix_params p, double dt,
                      int same_h, void *work1, int *rc_out)
{
    /* layout 0 layer-major, 1 column-major, 2 padded layer-major, 3 padded column-major,
       4 column-major with negative layer stride (surface first in memory) */
    ptrdiff_t ls, cs, base = 0, wls, wcs, wbase = 0;
    size_t n, nwv;
    double *a, *b, *wv, *h, *col, *wcol, worst = 0.0;
    void *work;
    int j, k, rc;
    switch (layout) {
    case 0: ls = ncol; cs = 1; break;
    case 1: ls = 1; cs = nz; break;
    case 2: ls = ncol + 3; cs = 1; break;
    case 3: ls = 1; cs = nz + 5; break;
    default: ls = -1; cs = nz; base = nz - 1; break;
    }
    n = (size_t)((ls < 0 ? -ls : ls) * (nz + 1) + (cs < 0 ? -cs : cs) * (ncol + 1));
    a = (double *)calloc(n, sizeof(double));
    b = (double *)calloc(n, sizeof(double));
    /* w: column-major with a pad in one case, layer-major in the other */
    if (layout % 2) { wls = 1; wcs = nz + 2; } else { wls = ncol + 1; wcs = 1; }
    nwv = (size_t)((nz + 2) * (ncol + 2) * 2);
    wv = (double *)calloc(nwv, sizeof(double));
    h = (double *)calloc((size_t)ncol, sizeof(double));
    col = (double *)malloc(sizeof(double) * (size_t)nz);
    wcol = (double *)malloc(sizeof(double) * (size_t)(nz + 1));
    work = malloc(segremix_columns_work_size(nz, ncol));
    for (j = 0; j < ncol; j++) {
        h[j] = same_h == 1 ? 0.8 : same_h == 2 ? 0.4 + 1.2 * urand() : random_depth((int)(urand() * 6.0));
        fill(col, nz, (int)(urand() * 5.0));
        for (k = 0; k < nz; k++) a[base + k * ls + j * cs] = b[base + k * ls + j * cs] = col[k];
        random_w(wcol, nz, h[j] > 0.0 ? h[j] : 1.0, dt, 3.0 * h[j]);
        for (k = 0; k <= nz; k++) wv[wbase + k * wls + j * wcs] = wcol[k];
    }
    rc = segremix_step_columns(&p, nz, ncol, h, dt, a + base, ls, cs, usew ? wv + wbase : NULL,
                               wls, wcs, work);
    *rc_out = rc;
    for (j = 0; j < ncol; j++) {
        int rj;
        for (k = 0; k < nz; k++) col[k] = b[base + k * ls + j * cs];
        for (k = 0; k <= nz; k++) wcol[k] = wv[wbase + k * wls + j * wcs];
        rj = segremix_step(&p, nz, h[j], dt, col, usew ? wcol : NULL, work1);
        if (rj != rc) *rc_out = rc == SEGREMIX_OK ? rj : rc; /* report a disagreement */
        for (k = 0; k < nz; k++) {
            double x = a[base + k * ls + j * cs], e = fabs(x - col[k]);
            if (memcmp(&x, &col[k], sizeof x) != 0) worst_bits = 1;
            if (e > worst || e != e) worst = e != e ? 1.0 : e;
        }
    }
    free(a); free(b); free(wv); free(h); free(col); free(wcol); free(work);
    return worst;
}

static void test_agree(void *work1)
{
    static const int nzs[] = {1, 2, 3, 4, 7, 50, 101};
    static const int ncols[] = {1, 5, 8, 13, 37};
    static const double dts[] = {0.0, 1e-3, 0.05, 2.0};
    double worst = 0.0;
    int i, c, layout, usew, pk, d, calls = 0, bad_rc = 0;
    for (i = 0; i < (int)(sizeof nzs / sizeof nzs[0]); i++)
        for (c = 0; c < (int)(sizeof ncols / sizeof ncols[0]); c++)
            for (layout = 0; layout < 5; layout++)
                for (usew = 0; usew < 2; usew++)
                    for (pk = 0; pk < 5; pk++)
                        for (d = 0; d < (int)(sizeof dts / sizeof dts[0]); d++) {
                            segremix_params p = segremix_params_default(1.0, 0.02);
                            int rc;
                            double e;
                            if (pk == 1) p.D = 0.0;
                            if (pk == 2) p.S = 0.0;
                            if (pk == 3) p.max_substeps = 3; /* relaxed columns */
                            if (pk == 4) p.courant = 0.37;
                            e = compare(nzs[i], ncols[c], layout, usew, p, dts[d], 0, work1, &rc);
                            if (rc != SEGREMIX_OK) bad_rc++;
                            if (e > worst) worst = e;
                            calls++;
                            /* equal depths, where blocks share pivots; and ordinary
                               depths 0.4..1.6, whose sub-step counts differ in a block */
                            e = compare(nzs[i], ncols[c], layout, usew, p, dts[d], 1, work1, &rc);
                            if (rc != SEGREMIX_OK) bad_rc++;
                            if (e > worst) worst = e;
                            e = compare(nzs[i], ncols[c], layout, usew, p, dts[d], 2, work1, &rc);
                            if (rc != SEGREMIX_OK) bad_rc++;
                            if (e > worst) worst = e;
                            calls += 2;
                        }
    CHECK(bad_rc == 0, "%d scenes: every call returns SEGREMIX_OK, as segremix_step does on each column (%d did not)", calls, bad_rc);
#ifdef __FP_FAST_FMA
    CHECK(worst <= 1e-12, "step_columns == step per column (FMA build): worst |difference| %.3g, bound 1e-12 (bit for bit: %s)",
          worst, worst_bits ? "no" : "yes");
#else
    CHECK(worst == 0.0 && !worst_bits, "step_columns == step per column bit for bit in %d scenes (layer-/column-major, padded, negative stride, w, h = 0, stiff, relaxed, mixed sub-steps): worst |difference| %.3g",
          calls, worst);
#endif
}

static void test_bad_column(void *work1)
{
    enum { NZ = 20, NC = 30 };
    double phi[NZ * NC], copy[NZ * NC], w[(NZ + 1) * NC], h[NC];
    void *work = malloc(segremix_columns_work_size(NZ, NC));
    segremix_params p = segremix_params_default(1.0, 0.1);
    int j, k, layout, all = 1, wholes = 1, rc;
    (void)work1;
    for (layout = 0; layout < 2; layout++) {
        ptrdiff_t ls = layout ? 1 : NC, cs = layout ? NZ : 1;
        ptrdiff_t wls = layout ? 1 : NC, wcs = layout ? NZ + 1 : 1;
        int what;
        for (what = 0; what < 5; what++)
            for (j = 0; j < NC; j += 7) {
                int code, jb2 = j + 3 < NC ? j + 3 : -1;
                for (k = 0; k < NZ * NC; k++) phi[k] = urand();
                for (k = 0; k < (NZ + 1) * NC; k++) w[k] = 0.0;
                for (k = 0; k < NC; k++) h[k] = 1.0;
                switch (what) {
                case 0: h[j] = -1.0; code = SEGREMIX_ERR_DEPTH; break;
                case 1: h[j] = (double)NAN; code = SEGREMIX_ERR_DEPTH; break;
                case 2: phi[(NZ - 1) * ls + j * cs] = (double)NAN; code = SEGREMIX_ERR_PHI; break;
                case 3: phi[5 * ls + j * cs] = 1.0 + 1e-6; code = SEGREMIX_ERR_PHI; break;
                default: w[7 * wls + j * wcs] = 2.0; code = SEGREMIX_ERR_W; break; /* thickness 0.05 - 0.2 < 0 */
                }
                if (jb2 >= 0) phi[2 * ls + jb2 * cs] = -0.5; /* a second bad column, later */
                memcpy(copy, phi, sizeof phi);
                rc = segremix_step_columns(&p, NZ, NC, h, 0.1, phi, ls, cs, w, wls, wcs, work);
                if (!(rc == code - SEGREMIX_COLUMN_BASE * (j + 1) && SEGREMIX_COLUMN_INDEX(rc) == j &&
                      SEGREMIX_COLUMN_CODE(rc) == code && memcmp(phi, copy, sizeof phi) == 0)) {
                    all = 0;
                    printf("  layout %d what %d column %d: rc %d (index %d code %d)\n", layout, what, j, rc,
                           SEGREMIX_COLUMN_INDEX(rc), SEGREMIX_COLUMN_CODE(rc));
                }
            }
    }
    CHECK(all, "a bad h, phi or w in any one column: nothing written, rc names the lowest bad column and segremix_step's code");
    for (k = 0; k < NZ * NC; k++) phi[k] = 0.5;
    for (k = 0; k < NC; k++) h[k] = 1.0;
    memcpy(copy, phi, sizeof phi);
#define WHOLE(call, code) do { rc = (call); if (rc != (code) || SEGREMIX_COLUMN_INDEX(rc) != -1 || memcmp(phi, copy, sizeof phi) != 0) { wholes = 0; printf("  %s: %d\n", #call, rc); } } while (0)
    WHOLE(segremix_step_columns(NULL, NZ, NC, h, 0.1, phi, NC, 1, NULL, 0, 0, work), SEGREMIX_ERR_NULL);
    WHOLE(segremix_step_columns(&p, NZ, NC, NULL, 0.1, phi, NC, 1, NULL, 0, 0, work), SEGREMIX_ERR_NULL);
    WHOLE(segremix_step_columns(&p, 0, NC, h, 0.1, phi, NC, 1, NULL, 0, 0, work), SEGREMIX_ERR_SIZE);
    WHOLE(segremix_step_columns(&p, NZ, 0, h, 0.1, phi, NC, 1, NULL, 0, 0, work), SEGREMIX_ERR_SIZE);
    WHOLE(segremix_step_columns(&p, NZ, NC, h, -0.1, phi, NC, 1, NULL, 0, 0, work), SEGREMIX_ERR_DT);
    p.courant = 2.0;
    WHOLE(segremix_step_columns(&p, NZ, NC, h, 0.1, phi, NC, 1, NULL, 0, 0, work), SEGREMIX_ERR_PARAMS);
    p.courant = 0.9;
    WHOLE(segremix_step_columns(&p, NZ, NC, h, 0.1, phi, NC, 0, NULL, 0, 0, work), SEGREMIX_ERR_ALIAS);
    WHOLE(segremix_step_columns(&p, NZ, NC, h, 0.1, phi, 1, 1, NULL, 0, 0, work), SEGREMIX_ERR_ALIAS);
    WHOLE(segremix_step_columns(&p, NZ, NC, h, 0.1, phi, NC, 1, NULL, 0, 0, phi + 3), SEGREMIX_ERR_ALIAS);
    WHOLE(segremix_step_columns(&p, NZ, NC, h, 0.1, phi, NC, 1, phi + 10, NC, 1, work), SEGREMIX_ERR_ALIAS);
#undef WHOLE
    CHECK(wholes, "whole-call errors (NULL, sizes, dt, params, strides that collide, overlaps): their code, index -1, nothing written");
    CHECK(segremix_columns_work_size(0, 5) == 0 && segremix_columns_work_size(5, 0) == 0 &&
          segremix_columns_work_size(100, 1) == segremix_columns_work_size(100, 100000),
          "columns work size: 0 for nz or ncol < 1, independent of ncol");
    free(work);
}

/* The pivots of 16 lanes that differ in r = D tau/dz^2 are built by one lane routine
   (segremix__k_pivots) when every lane is on the same form (closed form for r <= 2, the
   recurrence above), lane by lane otherwise: each case must give segremix_step's bits.
   Depths are chosen so that r spans each case: 16 equal-count lanes (dt small enough for
   one sub-step in every column), order 1, layer-major. */
static void test_lane_pivots(void *work1)
{
    static const int nzs[] = {5, 8, 37, 100};
    static const char *what[] = {"every lane r <= 2", "every lane r > 2", "mixed"};
    int a, c, j, k;
    for (a = 0; a < 4; a++)
        for (c = 0; c < 3; c++) {
            enum { NC = 16 };
            int nz = nzs[a], rc, same = 1;
            double h[NC], *phi = (double *)malloc(sizeof(double) * (size_t)(nz * NC));
            double *col = (double *)malloc(sizeof(double) * (size_t)nz);
            void *work = malloc(segremix_columns_work_size(nz, NC));
            segremix_params p = segremix_params_default(1.0, 1.0);
            double dt = 1e-3 / nz; /* one sub-step: S dt nz/h = 1e-3/h */
            for (j = 0; j < NC; j++) {
                /* r = D dt nz^2/h^2: r in [0.1, 1.9], [2.1, 40], or both */
                double r = c == 0 ? 0.1 + 1.8 * j / (NC - 1.0) : c == 1 ? 2.1 + 38.0 * j / (NC - 1.0)
                                                                 : (j % 2 ? 0.5 : 8.0) + 0.01 * j;
                h[j] = sqrt(p.D * dt * nz * (double)nz / r);
                for (k = 0; k < nz; k++) phi[k * NC + j] = 0.5 + 0.45 * sin(0.7 * k + j);
            }
            rc = segremix_step_columns(&p, nz, NC, h, dt, phi, NC, 1, NULL, 0, 0, work);
            CHECK(rc == SEGREMIX_OK, "lane pivots nz %d, %s: rc %d", nz, what[c], rc);
            for (j = 0; j < NC; j++) {
                for (k = 0; k < nz; k++) col[k] = 0.5 + 0.45 * sin(0.7 * k + j);
                segremix_step(&p, nz, h[j], dt, col, NULL, work1);
                for (k = 0; k < nz; k++) same &= memcmp(&col[k], &phi[k * NC + j], sizeof(double)) == 0;
            }
            CHECK(same, "lane pivots nz %d, %s: step_columns gives segremix_step's bits", nz, what[c]);
            free(phi); free(col); free(work);
        }
}

int main(int argc, char **argv)
{
    void *work1 = malloc(segremix_work_size(200));
    test_init(argc, argv);
    test_agree(work1);
    test_bad_column(work1);
    test_lane_pivots(work1);
    free(work1);
    return test_summary(argv[0]);
}
