/* tests/test_badinput.c - every public entry point, every argument, bad values.
 *
 * For each call with one bad argument (all others valid and non-trivial) the
 * test checks the documented code, and that nothing was written: phi, w, the
 * workspace and the stats struct live in one arena that is compared bit for
 * bit (memcmp) with a snapshot taken before the call. Aliasing cases pass
 * pointers into the same arena. */
#ifndef STAB_EXTERNAL_IMPL /* make fastmath links an implementation built with -ffast-math */
#define SEGREMIX_IMPLEMENTATION
#endif
#include "segremix.h"
#include "test.h"
#include "stab_common.h"
#include <limits.h>
#include <stdint.h>
#include <stdlib.h>

#define NZ 16

/* arena: [phi NZ doubles][w NZ+1 doubles][work WS bytes + slack][stats] */
typedef struct arena {
    unsigned char *base, *snap;
    size_t bytes, ws;
    double *phi, *w;
    unsigned char *work;
    segremix_stats *stats;
} arena;

static void arena_init(arena *a)
{
    size_t off_w = NZ * sizeof(double), off_work = off_w + (NZ + 1) * sizeof(double), off_st;
    a->ws = segremix_work_size(NZ);
    off_st = off_work + ((a->ws + 64 + 15) / 16) * 16;
    a->bytes = off_st + sizeof(segremix_stats);
    a->base = (unsigned char *)malloc(a->bytes);
    a->snap = (unsigned char *)malloc(a->bytes);
    if (!a->base || !a->snap) abort();
    a->phi = (double *)(void *)a->base;
    a->w = (double *)(void *)(a->base + off_w);
    a->work = a->base + off_work;
    a->stats = (segremix_stats *)(void *)(a->base + off_st);
}

/* valid, non-trivial state: a random column, w varying face to face, work
 * and stats filled with a byte pattern so any write shows. */
static void arena_fill(arena *a)
{
    int k;
    stab_profile(STAB_RANDOM, a->phi, NZ, 42u);
    for (k = 0; k <= NZ; k++) a->w[k] = 0.002 * sin(1.0 + 2.0 * k);
    memset(a->work, 0xA5, a->bytes - (size_t)(a->work - a->base));
    memset(a->stats, 0x5A, sizeof(segremix_stats));
}
static void arena_snap(arena *a) { memcpy(a->snap, a->base, a->bytes); }
static int arena_same(const arena *a) { return memcmp(a->snap, a->base, a->bytes) == 0; }

static segremix_params good_params(void)
{
    return segremix_params_default(0.05, 1e-3);
}

/* the call under test: step_ex, or step (then work_bytes and stats unused) */
static int call(int ex, const segremix_params *p, int nz, double h, double dt, double *phi, const double *w,
                void *work, size_t wb, segremix_stats *st)
{
    if (ex) return segremix_step_ex(p, nz, h, dt, phi, w, work, wb, st);
    return segremix_step(p, nz, h, dt, phi, w, work);
}

static void expect_err(arena *a, int ex, const char *what, int want, const segremix_params *p, int nz, double h,
                       double dt, double *phi, const double *w, void *work, size_t wb, segremix_stats *st)
{
    int rc;
    arena_snap(a);
    rc = call(ex, p, nz, h, dt, phi, w, work, wb, st);
    CHECK(rc == want, "%s %s: code %d (%s), want %d (%s)", ex ? "step_ex" : "step", what, rc,
          segremix_result_string(rc), want, segremix_result_string(want));
    CHECK(arena_same(a), "%s %s: phi, w, work and stats untouched bit for bit", ex ? "step_ex" : "step", what);
}

/* an accepted call: OK and the result in [0,1] */
static void expect_ok(arena *a, int ex, const char *what, const segremix_params *p, int nz, double h, double dt,
                      double *phi, const double *w, void *work, size_t wb, segremix_stats *st)
{
    int rc = call(ex, p, nz, h, dt, phi, w, work, wb, st);
    CHECK(rc == SEGREMIX_OK, "%s %s: accepted (code %d %s)", ex ? "step_ex" : "step", what, rc,
          segremix_result_string(rc));
    CHECK(stab_in_unit(a->phi, NZ), "%s %s: result in [0,1]", ex ? "step_ex" : "step", what);
}

static void bad_step(int ex)
{
    arena a;
    segremix_params p;
    double nan = strtod("nan", NULL), inf = HUGE_VAL, tol = SEGREMIX_PHI_TOL;
    double badf[5];
    int i, k;
    char what[96];
    arena_init(&a);
    badf[0] = nan; badf[1] = inf; badf[2] = -inf; badf[3] = -1.0; badf[4] = -DBL_MIN;

#define ARGS_OK &p, NZ, 1.0, 0.5, a.phi, a.w, a.work, a.ws, a.stats
    /* NULL pointers */
    arena_fill(&a); p = good_params();
    expect_err(&a, ex, "p NULL", SEGREMIX_ERR_NULL, NULL, NZ, 1.0, 0.5, a.phi, a.w, a.work, a.ws, a.stats);
    expect_err(&a, ex, "phi NULL", SEGREMIX_ERR_NULL, &p, NZ, 1.0, 0.5, NULL, a.w, a.work, a.ws, a.stats);
    expect_err(&a, ex, "work NULL", SEGREMIX_ERR_NULL, &p, NZ, 1.0, 0.5, a.phi, a.w, NULL, a.ws, a.stats);
    /* sizes */
    expect_err(&a, ex, "nz 0", SEGREMIX_ERR_SIZE, &p, 0, 1.0, 0.5, a.phi, a.w, a.work, a.ws, a.stats);
    expect_err(&a, ex, "nz -1", SEGREMIX_ERR_SIZE, &p, -1, 1.0, 0.5, a.phi, a.w, a.work, a.ws, a.stats);
    expect_err(&a, ex, "nz INT_MIN", SEGREMIX_ERR_SIZE, &p, INT_MIN, 1.0, 0.5, a.phi, a.w, a.work, a.ws, a.stats);
    /* depth and dt */
    for (i = 0; i < 5; i++) {
        sprintf(what, "h = %g", badf[i]);
        expect_err(&a, ex, what, SEGREMIX_ERR_DEPTH, &p, NZ, badf[i], 0.5, a.phi, a.w, a.work, a.ws, a.stats);
        sprintf(what, "dt = %g", badf[i]);
        expect_err(&a, ex, what, SEGREMIX_ERR_DT, &p, NZ, 1.0, badf[i], a.phi, a.w, a.work, a.ws, a.stats);
    }
    /* h = +0, -0 and dt = +0, -0: OK, nothing done */
    {
        static const double zeros[] = {0.0, -0.0};
        int z;
        for (z = 0; z < 2; z++) {
            int rc;
            arena_snap(&a);
            rc = call(ex, &p, NZ, zeros[z], 0.5, a.phi, a.w, a.work, a.ws, NULL);
            CHECK(rc == SEGREMIX_OK && memcmp(a.base, a.snap, NZ * sizeof(double)) == 0,
                  "%s h=%g: OK (%d) and phi unchanged", ex ? "step_ex" : "step", zeros[z], rc);
            rc = call(ex, &p, NZ, 1.0, zeros[z], a.phi, a.w, a.work, a.ws, NULL);
            CHECK(rc == SEGREMIX_OK && memcmp(a.base, a.snap, NZ * sizeof(double)) == 0,
                  "%s dt=%g: OK (%d) and phi unchanged", ex ? "step_ex" : "step", zeros[z], rc);
        }
    }
    /* parameters: S, D negative or non-finite */
    for (i = 0; i < 5; i++) {
        p = good_params(); p.S = badf[i];
        sprintf(what, "S = %g", badf[i]);
        expect_err(&a, ex, what, SEGREMIX_ERR_PARAMS, ARGS_OK);
        p = good_params(); p.D = badf[i];
        sprintf(what, "D = %g", badf[i]);
        expect_err(&a, ex, what, SEGREMIX_ERR_PARAMS, ARGS_OK);
        p = good_params(); p.courant = badf[i];
        sprintf(what, "courant = %g", badf[i]);
        expect_err(&a, ex, what, SEGREMIX_ERR_PARAMS, ARGS_OK);
        p = good_params(); p.relax_after = badf[i];
        sprintf(what, "relax_after = %g", badf[i]);
        if (i != 1) expect_err(&a, ex, what, SEGREMIX_ERR_PARAMS, ARGS_OK); /* +inf: never relax, valid */
    }
    {
        static const double courants[] = {0.0, -0.0, 1.0000000000000002, 1.5};
        static const int orders[] = {0, 3, -1, INT_MAX, INT_MIN};
        static const int caps[] = {0, -1, INT_MIN};
        for (i = 0; i < 4; i++) {
            p = good_params(); p.courant = courants[i];
            sprintf(what, "courant = %.17g", courants[i]);
            expect_err(&a, ex, what, SEGREMIX_ERR_PARAMS, ARGS_OK);
        }
        for (i = 0; i < 5; i++) {
            p = good_params(); p.order = orders[i];
            sprintf(what, "order = %d", orders[i]);
            expect_err(&a, ex, what, SEGREMIX_ERR_PARAMS, ARGS_OK);
        }
        for (i = 0; i < 3; i++) {
            p = good_params(); p.max_substeps = caps[i];
            sprintf(what, "max_substeps = %d", caps[i]);
            expect_err(&a, ex, what, SEGREMIX_ERR_PARAMS, ARGS_OK);
        }
    }
    p = good_params();
    /* phi: NaN, Inf, outside [0,1] by more than the tolerance, at the base, middle and surface */
    {
        double badphi[7];
        int where[3];
        where[0] = 0; where[1] = NZ / 2; where[2] = NZ - 1;
        badphi[0] = nan; badphi[1] = inf; badphi[2] = -inf; badphi[3] = -2.0 * tol; badphi[4] = 1.0 + 2.0 * tol;
        badphi[5] = -0.5; badphi[6] = 2.0;
        for (i = 0; i < 7; i++)
            for (k = 0; k < 3; k++) {
                arena_fill(&a);
                a.phi[where[k]] = badphi[i];
                sprintf(what, "phi[%d] = %.17g", where[k], badphi[i]);
                expect_err(&a, ex, what, SEGREMIX_ERR_PHI, ARGS_OK);
            }
        /* within the tolerance: accepted, result in [0,1] and mass within the clip */
        for (k = 0; k < 3; k++) {
            double v[4];
            int j;
            v[0] = -0.5 * tol; v[1] = 1.0 + 0.5 * tol; v[2] = -0.0; v[3] = -4.9406564584124654e-324;
            for (j = 0; j < 4; j++) {
                long double m0;
                arena_fill(&a);
                a.phi[where[k]] = v[j];
                m0 = stab_sum(a.phi, NZ);
                sprintf(what, "phi[%d] = %.17g (within tolerance)", where[k], v[j]);
                /* w NULL here, so that sum(phi) is the mass */
                expect_ok(&a, ex, what, &p, NZ, 1.0, 0.5, a.phi, NULL, a.work, a.ws, a.stats);
                CHECK((double)fabsl(stab_sum(a.phi, NZ) - m0) <= tol + 1e3 * NZ * STAB_EPS,
                      "%s %s: mass changes only by the clip (%.3g)", ex ? "step_ex" : "step", what,
                      (double)fabsl(stab_sum(a.phi, NZ) - m0));
            }
        }
    }
    /* w: non-finite at an interior face, a zero or negative intermediate thickness */
    {
        double badw[3];
        badw[0] = nan; badw[1] = inf; badw[2] = -inf;
        for (i = 0; i < 3; i++) {
            arena_fill(&a); a.w[1] = badw[i];
            sprintf(what, "w[1] = %g", badw[i]);
            expect_err(&a, ex, what, SEGREMIX_ERR_W, ARGS_OK);
            arena_fill(&a); a.w[NZ - 1] = badw[i];
            sprintf(what, "w[nz-1] = %g", badw[i]);
            expect_err(&a, ex, what, SEGREMIX_ERR_W, ARGS_OK);
        }
        /* thickness h/nz + dt (w[k+1] - w[k]) exactly zero for layer 5 */
        arena_fill(&a);
        a.w[5] = 0.0; a.w[6] = -(1.0 / NZ) / 0.5;
        expect_err(&a, ex, "zero layer thickness", SEGREMIX_ERR_W, ARGS_OK);
        arena_fill(&a);
        a.w[5] = 0.5; a.w[6] = -0.5;
        expect_err(&a, ex, "negative layer thickness", SEGREMIX_ERR_W, ARGS_OK);
        /* the base and surface layers: thickness h/nz + dt w[1] and h/nz - dt w[nz-1] */
        arena_fill(&a);
        a.w[1] = -0.2;
        expect_err(&a, ex, "negative base layer", SEGREMIX_ERR_W, ARGS_OK);
        arena_fill(&a);
        a.w[NZ - 1] = 0.2;
        expect_err(&a, ex, "negative surface layer", SEGREMIX_ERR_W, ARGS_OK);
        /* finite w whose differences overflow */
        arena_fill(&a);
        a.w[3] = 1e308; a.w[4] = -1e308;
        expect_err(&a, ex, "w differences overflow", SEGREMIX_ERR_W, ARGS_OK);
        /* w[0] and w[nz] are ignored: NaN there is accepted and changes nothing */
        {
            double ref[NZ];
            int rc;
            arena_fill(&a);
            a.w[0] = 0.0; a.w[NZ] = 0.0;
            rc = call(ex, ARGS_OK);
            memcpy(ref, a.phi, sizeof ref);
            arena_fill(&a);
            a.w[0] = nan; a.w[NZ] = -inf;
            rc |= call(ex, ARGS_OK);
            CHECK(rc == 0 && memcmp(ref, a.phi, sizeof ref) == 0,
                  "%s: w[0] = NaN, w[nz] = -Inf are ignored (rc %d, same result bit for bit)",
                  ex ? "step_ex" : "step", rc);
        }
    }
    /* workspace too small (step_ex only) */
    if (ex) {
        arena_fill(&a);
        expect_err(&a, ex, "work_bytes 0", SEGREMIX_ERR_WORK, &p, NZ, 1.0, 0.5, a.phi, a.w, a.work, 0, a.stats);
        expect_err(&a, ex, "work_bytes ws-1", SEGREMIX_ERR_WORK, &p, NZ, 1.0, 0.5, a.phi, a.w, a.work, a.ws - 1,
                   a.stats);
    }
    /* aliasing */
    arena_fill(&a);
    expect_err(&a, ex, "work == phi", SEGREMIX_ERR_ALIAS, &p, NZ, 1.0, 0.5, a.phi, a.w, (void *)a.phi, a.ws,
               a.stats);
    expect_err(&a, ex, "work overlaps the end of phi", SEGREMIX_ERR_ALIAS, &p, NZ, 1.0, 0.5, a.phi, a.w,
               (void *)(a.phi + NZ - 1), a.ws, a.stats);
    expect_err(&a, ex, "work overlaps w", SEGREMIX_ERR_ALIAS, &p, NZ, 1.0, 0.5, a.phi, a.w,
               (void *)(a.w + NZ), a.ws, a.stats);
    expect_err(&a, ex, "w == phi", SEGREMIX_ERR_ALIAS, &p, NZ, 1.0, 0.5, a.phi, a.phi, a.work, a.ws, a.stats);
    expect_err(&a, ex, "w overlaps phi's end", SEGREMIX_ERR_ALIAS, &p, NZ, 1.0, 0.5, a.phi, a.phi + NZ - 1,
               a.work, a.ws, a.stats);
    expect_err(&a, ex, "phi inside w", SEGREMIX_ERR_ALIAS, &p, NZ, 1.0, 0.5, a.w + 1, a.w, a.work, a.ws,
               a.stats);
    /* the stats struct is optional */
    if (ex) {
        arena_fill(&a);
        expect_ok(&a, ex, "stats NULL", &p, NZ, 1.0, 0.5, a.phi, a.w, a.work, a.ws, NULL);
    }
    /* w NULL is valid */
    arena_fill(&a);
    expect_ok(&a, ex, "w NULL", &p, NZ, 1.0, 0.5, a.phi, NULL, a.work, a.ws, a.stats);
    /* an unaligned workspace */
    {
        double ref[NZ];
        unsigned char *buf = (unsigned char *)malloc(a.ws + 16);
        int rc;
        arena_fill(&a);
        memcpy(ref, a.phi, sizeof ref);
        memset(buf, 0x3C, a.ws + 16);
        rc = call(ex, &p, NZ, 1.0, 0.5, a.phi, a.w, buf + 1, a.ws, NULL);
        /* found by UBSan: the step stored doubles at the odd address (undefined behaviour) */
        CHECK(rc == SEGREMIX_ERR_WORK && memcmp(ref, a.phi, sizeof ref) == 0 && buf[1] == 0x3C && buf[a.ws] == 0x3C,
              "%s: a workspace at an odd address is refused with SEGREMIX_ERR_WORK, nothing written (rc %d)",
              ex ? "step_ex" : "step", rc);
        free(buf);
    }
#undef ARGS_OK
    free(a.base);
    free(a.snap);
}

static void bad_steady(void)
{
    double phi[NZ], snap[NZ], nan = strtod("nan", NULL), inf = HUGE_VAL, tol = SEGREMIX_PHI_TOL;
    double badz0[4], badm[6];
    int i, rc;
    badz0[0] = nan; badz0[1] = -1.0; badz0[2] = -inf; badz0[3] = -DBL_MIN;
    badm[0] = nan; badm[1] = inf; badm[2] = -inf; badm[3] = -2.0 * tol; badm[4] = 1.0 + 2.0 * tol; badm[5] = -1.0;
#define STEADY_BAD(what, want_any, want, call_)                                                               \
    do {                                                                                                      \
        stab_profile(STAB_RANDOM, phi, NZ, 9u);                                                               \
        memcpy(snap, phi, sizeof phi);                                                                        \
        rc = call_;                                                                                           \
        CHECK((want_any) ? rc < 0 : rc == (want), "steady_state %s: code %d (%s)", what, rc,                  \
              segremix_result_string(rc));                                                                    \
        CHECK(memcmp(snap, phi, sizeof phi) == 0, "steady_state %s: phi untouched bit for bit", what);       \
    } while (0)
    STEADY_BAD("nz 0", 0, SEGREMIX_ERR_SIZE, segremix_steady_state(0, 0.1, 0.5, phi));
    STEADY_BAD("nz -1", 0, SEGREMIX_ERR_SIZE, segremix_steady_state(-1, 0.1, 0.5, phi));
    STEADY_BAD("nz INT_MIN", 0, SEGREMIX_ERR_SIZE, segremix_steady_state(INT_MIN, 0.1, 0.5, phi));
    rc = segremix_steady_state(NZ, 0.1, 0.5, NULL);
    CHECK(rc == SEGREMIX_ERR_NULL, "steady_state phi NULL: code %d", rc);
    for (i = 0; i < 4; i++) {
        char what[64];
        sprintf(what, "z0 = %g", badz0[i]);
        STEADY_BAD(what, 0, SEGREMIX_ERR_PARAMS, segremix_steady_state(NZ, badz0[i], 0.5, phi));
    }
    for (i = 0; i < 6; i++) {
        char what[64];
        sprintf(what, "phim = %.17g", badm[i]);
        STEADY_BAD(what, 1, 0, segremix_steady_state(NZ, 0.1, badm[i], phi));
    }
    /* valid edge values */
    rc = segremix_steady_state(NZ, inf, 0.3, phi);
    CHECK(rc == 0 && phi[0] == 0.3 && phi[NZ - 1] == 0.3,
          "steady_state z0 = +inf: uniform phim (rc %d, %.17g %.17g)", rc, phi[0], phi[NZ - 1]);
    rc = segremix_steady_state(NZ, -0.0, 0.3, phi);
    CHECK(rc == 0 && stab_in_unit(phi, NZ), "steady_state z0 = -0: accepted as 0 (rc %d)", rc);
    rc = segremix_steady_state(NZ, 0.1, -0.5 * tol, phi);
    CHECK(rc == 0 ? stab_in_unit(phi, NZ) : rc < 0, "steady_state phim slightly below 0 within tolerance: rc %d, in [0,1]", rc);
    rc = segremix_steady_state(NZ, 0.1, 1.0 + 0.5 * tol, phi);
    CHECK(rc == 0 ? stab_in_unit(phi, NZ) : rc < 0, "steady_state phim slightly above 1 within tolerance: rc %d, in [0,1]", rc);
    rc = segremix_steady_state(1, 0.0, 0.7, phi);
    CHECK(rc == 0 && phi[0] == 0.7, "steady_state nz=1: the mean (%.17g)", phi[0]);
#undef STEADY_BAD
}

static void misc(void)
{
    size_t s1 = segremix_work_size(1), s16 = segremix_work_size(16), smax = segremix_work_size(INT_MAX);
    segremix_params p = segremix_params_default(0.25, 0.125);
    int c, k;
    const char *strs[10];
    CHECK(segremix_work_size(0) == 0 && segremix_work_size(-1) == 0 && segremix_work_size(INT_MIN) == 0,
          "work_size of nz < 1 is 0");
    CHECK(s16 >= s1, "work_size grows with nz (%lu, %lu)", (unsigned long)s1, (unsigned long)s16);
    CHECK(smax == 0 || smax >= (size_t)INT_MAX, "work_size(INT_MAX) does not wrap (%.0f bytes)", (double)smax);
    CHECK(p.S == 0.25 && p.D == 0.125 && p.order == 1 && p.max_substeps == 64 && p.courant == 0.9 &&
              p.relax_after == 8.0,
          "params_default: S, D as given; order 1, max_substeps 64, courant 0.9, relax_after 8");
    for (c = 0; c >= -9; c--) {
        strs[-c] = segremix_result_string(c);
        CHECK(strs[-c] != NULL && strs[-c][0] != '\0', "result_string(%d) is a sentence", c);
    }
    for (c = 0; c < 10; c++)
        for (k = c + 1; k < 10; k++)
            if (strs[c] && strs[k]) CHECK(strcmp(strs[c], strs[k]) != 0, "result_string(%d) != result_string(%d)", -c, -k);
    CHECK(segremix_result_string(12345) != NULL && segremix_result_string(INT_MIN) != NULL &&
              segremix_result_string(-10) != NULL,
          "result_string of an unknown code is not NULL");
}

#ifndef SEGREMIX_NO_HOST
/* The host helpers: one bad argument at a time, code and untouched outputs. */
static void bad_host(void)
{
    double nan = strtod("nan", NULL), inf = HUGE_VAL, tol = SEGREMIX_PHI_TOL;
    double in[NZ + 1], out[NZ + 1], snap_in[NZ + 1], snap_out[NZ + 1], v, vsnap;
    double bad4[4];
    int i, rc;
    char what[80];
    segremix_params p;
    bad4[0] = nan; bad4[1] = inf; bad4[2] = -inf; bad4[3] = -1.0;
#define HOST_FILL()                                                                   \
    do {                                                                              \
        int q_;                                                                       \
        for (q_ = 0; q_ <= NZ; q_++) { in[q_] = 0.3 + 0.02 * q_; out[q_] = -7.0 - q_; } \
        memcpy(snap_in, in, sizeof in); memcpy(snap_out, out, sizeof out);            \
        v = vsnap = -123.0;                                                           \
    } while (0)
#define HOST_EXPECT(what_, want_, call_)                                                               \
    do {                                                                                               \
        rc = call_;                                                                                    \
        CHECK(rc == (want_), "%s: code %d (%s), want %d", what_, rc, segremix_result_string(rc), want_); \
        CHECK(memcmp(in, snap_in, sizeof in) == 0 && memcmp(out, snap_out, sizeof out) == 0 && v == vsnap, \
              "%s: inputs and outputs untouched bit for bit", what_);                                 \
    } while (0)
    /* profile_layers */
    HOST_FILL();
    HOST_EXPECT("profile_layers f NULL", SEGREMIX_ERR_NULL, segremix_profile_layers(SEGREMIX_PROFILE_PLUG, 0.5, NZ, NULL));
    HOST_EXPECT("profile_layers nz 0", SEGREMIX_ERR_SIZE, segremix_profile_layers(SEGREMIX_PROFILE_PLUG, 0.5, 0, out));
    HOST_EXPECT("profile_layers nz INT_MIN", SEGREMIX_ERR_SIZE, segremix_profile_layers(SEGREMIX_PROFILE_PLUG, 0.5, INT_MIN, out));
    HOST_EXPECT("profile_layers kind 3", SEGREMIX_ERR_PARAMS, segremix_profile_layers(3, 0.5, NZ, out));
    HOST_EXPECT("profile_layers kind -1", SEGREMIX_ERR_PARAMS, segremix_profile_layers(-1, 0.5, NZ, out));
    for (i = 0; i < 4; i++) {
        HOST_FILL();
        sprintf(what, "profile_layers LINEAR alpha %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_PARAMS, segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, bad4[i], NZ, out));
    }
    HOST_FILL();
    HOST_EXPECT("profile_layers LINEAR alpha 1+eps", SEGREMIX_ERR_PARAMS,
                segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, 1.0000000000000002, NZ, out));
    rc = segremix_profile_layers(SEGREMIX_PROFILE_BAGNOLD, nan, NZ, out);
    CHECK(rc == SEGREMIX_OK, "profile_layers BAGNOLD ignores alpha = NaN (rc %d)", rc);
    /* sigma_flux */
    HOST_FILL();
    HOST_EXPECT("sigma_flux div NULL", SEGREMIX_ERR_NULL, segremix_sigma_flux(NZ, NULL, out));
    HOST_EXPECT("sigma_flux w NULL", SEGREMIX_ERR_NULL, segremix_sigma_flux(NZ, in, NULL));
    HOST_EXPECT("sigma_flux nz 0", SEGREMIX_ERR_SIZE, segremix_sigma_flux(0, in, out));
    HOST_EXPECT("sigma_flux nz -1", SEGREMIX_ERR_SIZE, segremix_sigma_flux(-1, in, out));
    for (i = 0; i < 3; i++) {
        HOST_FILL();
        in[NZ / 2] = bad4[i];
        memcpy(snap_in, in, sizeof in);
        sprintf(what, "sigma_flux div[mid] %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_W, segremix_sigma_flux(NZ, in, out));
    }
    HOST_FILL();
    in[0] = 1.7e308; in[1] = 1.7e308;
    memcpy(snap_in, in, sizeof in);
    HOST_EXPECT("sigma_flux div whose sum overflows", SEGREMIX_ERR_W, segremix_sigma_flux(NZ, in, out));
    /* aliasing w == div: either refused untouched or the same result as separate arrays */
    {
        double ref[NZ + 1];
        HOST_FILL();
        segremix_sigma_flux(NZ, in, ref);
        rc = segremix_sigma_flux(NZ, in, in);
        CHECK((rc == SEGREMIX_ERR_ALIAS && memcmp(in, snap_in, sizeof in) == 0) ||
                  (rc == SEGREMIX_OK && memcmp(in, ref, sizeof ref) == 0),
              "sigma_flux with w == div: refused (ERR_ALIAS) or correct (rc %d, %s)", rc,
              rc == 0 ? (memcmp(in, ref, sizeof ref) == 0 ? "same" : "WRONG RESULT") : "refused");
    }
    /* layer_thickness: w small enough that every layer is valid, except where a test breaks it */
#undef HOST_FILL
#define HOST_FILL()                                                                       \
    do {                                                                                  \
        int q_;                                                                           \
        for (q_ = 0; q_ <= NZ; q_++) { in[q_] = 0.002 * sin(1.0 + q_); out[q_] = -7.0 - q_; } \
        memcpy(snap_in, in, sizeof in); memcpy(snap_out, out, sizeof out);                \
        v = vsnap = -123.0;                                                               \
    } while (0)
    HOST_FILL();
    HOST_EXPECT("layer_thickness t NULL", SEGREMIX_ERR_NULL, segremix_layer_thickness(NZ, 1.0, 0.5, in, NULL));
    HOST_EXPECT("layer_thickness nz 0", SEGREMIX_ERR_SIZE, segremix_layer_thickness(0, 1.0, 0.5, in, out));
    for (i = 0; i < 4; i++) {
        sprintf(what, "layer_thickness h %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_DEPTH, segremix_layer_thickness(NZ, bad4[i], 0.5, in, out));
        sprintf(what, "layer_thickness dt %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_DT, segremix_layer_thickness(NZ, 1.0, bad4[i], in, out));
    }
    for (i = 0; i < 3; i++) {
        HOST_FILL();
        in[3] = bad4[i];
        memcpy(snap_in, in, sizeof in);
        sprintf(what, "layer_thickness w[3] %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_W, segremix_layer_thickness(NZ, 1.0, 0.5, in, out));
    }
    HOST_FILL();
    in[5] = 0.0; in[6] = -(1.0 / NZ) / 0.5;
    memcpy(snap_in, in, sizeof in);
    HOST_EXPECT("layer_thickness zero layer", SEGREMIX_ERR_W, segremix_layer_thickness(NZ, 1.0, 0.5, in, out));
    HOST_FILL();
    in[0] = nan; in[NZ] = inf;
    memcpy(snap_in, in, sizeof in);
    rc = segremix_layer_thickness(NZ, 1.0, 0.5, in, out);
    CHECK(rc == SEGREMIX_OK, "layer_thickness ignores w[0] = NaN, w[nz] = Inf (rc %d)", rc);
    /* aliasing t = w + 1: t[0] would overwrite w[1] before it is read */
    {
        double ref[NZ + 1];
        HOST_FILL();
        segremix_layer_thickness(NZ, 1.0, 0.5, in, ref);
        rc = segremix_layer_thickness(NZ, 1.0, 0.5, in, in + 1);
        CHECK((rc == SEGREMIX_ERR_ALIAS && memcmp(in, snap_in, sizeof in) == 0) ||
                  (rc == SEGREMIX_OK && memcmp(in + 1, ref, NZ * sizeof(double)) == 0),
              "layer_thickness with t = w + 1: refused (ERR_ALIAS) or correct (rc %d, %s)", rc,
              rc == 0 ? (memcmp(in + 1, ref, NZ * sizeof(double)) == 0 ? "same" : "WRONG RESULT") : "refused");
    }
    /* column_flux / column_mean */
    HOST_FILL();
    HOST_EXPECT("column_flux phi NULL", SEGREMIX_ERR_NULL, segremix_column_flux(NZ, NULL, out, &v));
    HOST_EXPECT("column_flux fphi NULL", SEGREMIX_ERR_NULL, segremix_column_flux(NZ, in, out, NULL));
    HOST_EXPECT("column_flux nz 0", SEGREMIX_ERR_SIZE, segremix_column_flux(0, in, out, &v));
    HOST_EXPECT("column_mean mean NULL", SEGREMIX_ERR_NULL, segremix_column_mean(NZ, in, NULL));
    HOST_EXPECT("column_mean nz -1", SEGREMIX_ERR_SIZE, segremix_column_mean(-1, in, &v));
    {
        double badphi[5];
        badphi[0] = nan; badphi[1] = inf; badphi[2] = -inf; badphi[3] = -2.0 * tol; badphi[4] = 1.0 + 2.0 * tol;
        for (i = 0; i < 5; i++) {
            HOST_FILL();
            in[NZ - 1] = badphi[i];
            memcpy(snap_in, in, sizeof in);
            sprintf(what, "column_flux phi %.17g", badphi[i]);
            HOST_EXPECT(what, SEGREMIX_ERR_PHI, segremix_column_flux(NZ, in, NULL, &v));
            sprintf(what, "column_mean phi %.17g", badphi[i]);
            HOST_EXPECT(what, SEGREMIX_ERR_PHI, segremix_column_mean(NZ, in, &v));
        }
    }
    for (i = 0; i < 3; i++) {
        HOST_FILL();
        out[2] = bad4[i];
        memcpy(snap_out, out, sizeof out);
        for (rc = 0; rc < NZ; rc++) in[rc] = 0.5;
        memcpy(snap_in, in, sizeof in);
        sprintf(what, "column_flux f[2] %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_PARAMS, segremix_column_flux(NZ, in, out, &v));
    }
    /* column_equilibrium */
    HOST_FILL();
    for (rc = 0; rc < NZ; rc++) in[rc] = 0.4;
    memcpy(snap_in, in, sizeof in);
    p = good_params();
    HOST_EXPECT("column_equilibrium p NULL", SEGREMIX_ERR_NULL, segremix_column_equilibrium(NULL, NZ, 1.0, in));
    HOST_EXPECT("column_equilibrium phi NULL", SEGREMIX_ERR_NULL, segremix_column_equilibrium(&p, NZ, 1.0, NULL));
    HOST_EXPECT("column_equilibrium nz 0", SEGREMIX_ERR_SIZE, segremix_column_equilibrium(&p, 0, 1.0, in));
    for (i = 0; i < 4; i++) {
        p = good_params(); p.S = bad4[i];
        sprintf(what, "column_equilibrium S %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_PARAMS, segremix_column_equilibrium(&p, NZ, 1.0, in));
        p = good_params(); p.D = bad4[i];
        sprintf(what, "column_equilibrium D %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_PARAMS, segremix_column_equilibrium(&p, NZ, 1.0, in));
        p = good_params();
        sprintf(what, "column_equilibrium h %g", bad4[i]);
        HOST_EXPECT(what, SEGREMIX_ERR_DEPTH, segremix_column_equilibrium(&p, NZ, bad4[i], in));
    }
    in[4] = nan;
    memcpy(snap_in, in, sizeof in);
    HOST_EXPECT("column_equilibrium phi NaN", SEGREMIX_ERR_PHI, segremix_column_equilibrium(&p, NZ, 1.0, in));
    /* valid extremes: S h underflows with D = 0 (z0 = 0/0 unless guarded), huge D/S */
    {
        static const double Ss[] = {1e-300, 1e-300, 1e300, 1e-300};
        static const double Ds[] = {0.0, 1e300, 0.0, 1e-300};
        static const double hs[] = {1e-300, 1e-300, 1e-300, 4.9406564584124654e-324};
        for (i = 0; i < 4; i++) {
            p = segremix_params_default(Ss[i], Ds[i]);
            for (rc = 0; rc < NZ; rc++) in[rc] = 0.4;
            rc = segremix_column_equilibrium(&p, NZ, hs[i], in);
            CHECK(rc == SEGREMIX_OK && stab_in_unit(in, NZ),
                  "column_equilibrium S=%g D=%g h=%g (valid): rc %d (%s), result in [0,1]", Ss[i], Ds[i], hs[i], rc,
                  segremix_result_string(rc));
        }
    }
#undef HOST_FILL
#undef HOST_EXPECT
}
#endif

#ifndef SEGREMIX_NO_EXACT
/* The exact solutions: one bad argument at a time; outputs (the struct, coef, phi) are
 * filled with a pattern and compared bit for bit. */
static void bad_exact(void)
{
    double nan = strtod("nan", NULL), inf = HUGE_VAL, tol = SEGREMIX_PHI_TOL;
    segremix_exact s, ssnap, good;
    double coef[64], csnap[64], phi[NZ], psnap[NZ], z[NZ], zsnap[NZ], phi0[NZ];
    double badz0[5], badpar[5], badT[4];
    int i, rc, k;
    char what[96];
    badz0[0] = nan; badz0[1] = -1.0; badz0[2] = inf; badz0[3] = 1e-7; badz0[4] = 1e7;
    badpar[0] = nan; badpar[1] = inf; badpar[2] = -inf; badpar[3] = -2.0 * tol; badpar[4] = 1.0 + 2.0 * tol;
    badT[0] = nan; badT[1] = -1.0; badT[2] = -inf; badT[3] = -DBL_MIN;
    for (k = 0; k < NZ; k++) { z[k] = (k + 0.5) / NZ; phi0[k] = (k < NZ / 2) ? 0.8 : 0.1; }
#define EX_FILL()                                                                    \
    do {                                                                             \
        memset(&s, 0xA5, sizeof s); memcpy(&ssnap, &s, sizeof s);                    \
        for (k = 0; k < 64; k++) coef[k] = csnap[k] = -3.0 - k;                      \
        for (k = 0; k < NZ; k++) phi[k] = psnap[k] = -5.0 - k;                       \
        memcpy(zsnap, z, sizeof z);                                                  \
    } while (0)
#define EX_EXPECT(what_, want_any_, want_, call_)                                                          \
    do {                                                                                                   \
        EX_FILL();                                                                                         \
        rc = call_;                                                                                        \
        CHECK((want_any_) ? rc < 0 : rc == (want_), "%s: code %d (%s), want %d", what_, rc,                \
              segremix_result_string(rc), want_);                                                         \
        CHECK(memcmp(&s, &ssnap, sizeof s) == 0 && memcmp(coef, csnap, sizeof coef) == 0 &&                 \
                  memcmp(phi, psnap, sizeof phi) == 0 && memcmp(z, zsnap, sizeof z) == 0,                  \
              "%s: outputs untouched bit for bit", what_);                                                 \
    } while (0)
    /* init */
    EX_EXPECT("exact_init s NULL", 0, SEGREMIX_ERR_NULL, segremix_exact_init(NULL, SEGREMIX_EXACT_HOMOGENEOUS, 0.5, 0.1));
    EX_EXPECT("exact_init kind 9", 0, SEGREMIX_ERR_PARAMS, segremix_exact_init(&s, 9, 0.5, 0.1));
    EX_EXPECT("exact_init kind CELLS", 0, SEGREMIX_ERR_PARAMS, segremix_exact_init(&s, SEGREMIX_EXACT_CELLS, 0.5, 0.1));
    EX_EXPECT("exact_init kind -1", 0, SEGREMIX_ERR_PARAMS, segremix_exact_init(&s, -1, 0.5, 0.1));
    for (i = 0; i < 5; i++) {
        sprintf(what, "exact_init z0 %g", badz0[i]);
        EX_EXPECT(what, 0, SEGREMIX_ERR_PARAMS, segremix_exact_init(&s, SEGREMIX_EXACT_HOMOGENEOUS, 0.5, badz0[i]));
        sprintf(what, "exact_init HOMOGENEOUS phim %.17g", badpar[i]);
        EX_EXPECT(what, 0, SEGREMIX_ERR_PHI, segremix_exact_init(&s, SEGREMIX_EXACT_HOMOGENEOUS, badpar[i], 0.1));
        sprintf(what, "exact_init REVERSE z_r %.17g", badpar[i]);
        EX_EXPECT(what, 0, SEGREMIX_ERR_PARAMS, segremix_exact_init(&s, SEGREMIX_EXACT_REVERSE, badpar[i], 0.1));
    }
    /* init_cells */
    EX_EXPECT("exact_init_cells s NULL", 0, SEGREMIX_ERR_NULL, segremix_exact_init_cells(NULL, 0.1, NZ, phi0, 32, coef));
    EX_EXPECT("exact_init_cells phi0 NULL", 0, SEGREMIX_ERR_NULL, segremix_exact_init_cells(&s, 0.1, NZ, NULL, 32, coef));
    EX_EXPECT("exact_init_cells coef NULL", 0, SEGREMIX_ERR_NULL, segremix_exact_init_cells(&s, 0.1, NZ, phi0, 32, NULL));
    EX_EXPECT("exact_init_cells nc 0", 0, SEGREMIX_ERR_SIZE, segremix_exact_init_cells(&s, 0.1, 0, phi0, 32, coef));
    EX_EXPECT("exact_init_cells nterms 0", 0, SEGREMIX_ERR_SIZE, segremix_exact_init_cells(&s, 0.1, NZ, phi0, 0, coef));
    EX_EXPECT("exact_init_cells nterms -1", 0, SEGREMIX_ERR_SIZE, segremix_exact_init_cells(&s, 0.1, NZ, phi0, -1, coef));
    EX_EXPECT("exact_init_cells z0 0.01", 0, SEGREMIX_ERR_PARAMS, segremix_exact_init_cells(&s, 0.01, NZ, phi0, 32, coef));
    for (i = 0; i < 5; i++) {
        double bad[NZ];
        memcpy(bad, phi0, sizeof bad);
        bad[3] = badpar[i];
        sprintf(what, "exact_init_cells z0 %g", badz0[i]);
        EX_EXPECT(what, 0, SEGREMIX_ERR_PARAMS, segremix_exact_init_cells(&s, badz0[i], NZ, phi0, 32, coef));
        sprintf(what, "exact_init_cells phi0[3] %.17g", badpar[i]);
        EX_EXPECT(what, 0, SEGREMIX_ERR_PHI, segremix_exact_init_cells(&s, 0.1, NZ, bad, 32, coef));
    }
    /* nterms */
    CHECK(segremix_exact_nterms(nan, 1.0) == -1 && segremix_exact_nterms(-1.0, 1.0) == -1 &&
              segremix_exact_nterms(0.1, nan) == -1 && segremix_exact_nterms(0.1, -1.0) == -1,
          "exact_nterms: -1 for NaN or negative z0, T (%d %d %d %d)", segremix_exact_nterms(nan, 1.0),
          segremix_exact_nterms(-1.0, 1.0), segremix_exact_nterms(0.1, nan), segremix_exact_nterms(0.1, -1.0));
    CHECK(segremix_exact_nterms(0.1, 1e-300) == -1, "exact_nterms: -1 when T is too small (%d)",
          segremix_exact_nterms(0.1, 1e-300));
    /* point / cells on a good solution */
    rc = segremix_exact_init(&good, SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.1);
    CHECK(rc == SEGREMIX_OK, "exact_init good: %d", rc);
    EX_EXPECT("exact_point s NULL", 0, SEGREMIX_ERR_NULL, segremix_exact_point(NULL, 0.5, NZ, z, phi));
    EX_EXPECT("exact_point z NULL", 0, SEGREMIX_ERR_NULL, segremix_exact_point(&good, 0.5, NZ, NULL, phi));
    EX_EXPECT("exact_point phi NULL", 0, SEGREMIX_ERR_NULL, segremix_exact_point(&good, 0.5, NZ, z, NULL));
    EX_EXPECT("exact_point n 0", 0, SEGREMIX_ERR_SIZE, segremix_exact_point(&good, 0.5, 0, z, phi));
    EX_EXPECT("exact_cells phi NULL", 0, SEGREMIX_ERR_NULL, segremix_exact_cells(&good, 0.5, NZ, NULL));
    EX_EXPECT("exact_cells nz -1", 0, SEGREMIX_ERR_SIZE, segremix_exact_cells(&good, 0.5, -1, phi));
    for (i = 0; i < 4; i++) {
        sprintf(what, "exact_point T %g", badT[i]);
        EX_EXPECT(what, 0, SEGREMIX_ERR_DT, segremix_exact_point(&good, badT[i], NZ, z, phi));
        sprintf(what, "exact_cells T %g", badT[i]);
        EX_EXPECT(what, 0, SEGREMIX_ERR_DT, segremix_exact_cells(&good, badT[i], NZ, phi));
    }
    {
        double zb[4];
        zb[0] = nan; zb[1] = -1e-300; zb[2] = 1.0000000000000002; zb[3] = inf;
        for (i = 0; i < 4; i++) {
            double zz[NZ];
            memcpy(zz, z, sizeof zz);
            zz[NZ - 1] = zb[i];
            sprintf(what, "exact_point z[last] %.17g", zb[i]);
            EX_EXPECT(what, 0, SEGREMIX_ERR_DEPTH, segremix_exact_point(&good, 0.5, NZ, zz, phi));
        }
    }
    /* a struct that was never initialised (filled with a byte pattern) */
    memset(&ssnap, 0xA5, sizeof ssnap);
    for (k = 0; k < NZ; k++) phi[k] = psnap[k] = -5.0;
    rc = segremix_exact_point(&ssnap, 0.5, NZ, z, phi);
    CHECK(rc == SEGREMIX_ERR_PARAMS && memcmp(phi, psnap, sizeof phi) == 0,
          "exact_point on an uninitialised struct: SEGREMIX_ERR_PARAMS, phi untouched (rc %d)", rc);
    /* (a zeroed struct is a valid solution: HOMOGENEOUS, phim = 0, z0 = 0) */
    /* chute */
    EX_EXPECT("exact_chute phi NULL", 0, SEGREMIX_ERR_NULL,
              segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.0, 0.0, 1.0, 0.1, 1.0, 0.5, 1.0, NZ, z, NULL));
    EX_EXPECT("exact_chute S 0", 1, 0,
              segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.0, 0.0, 0.0, 0.1, 1.0, 0.5, 1.0, NZ, z, phi));
    for (i = 0; i < 4; i++) {
        sprintf(what, "exact_chute S %g", badT[i]);
        EX_EXPECT(what, 1, 0, segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.0, 0.0, badT[i], 0.1, 1.0, 0.5, 1.0, NZ, z, phi));
        sprintf(what, "exact_chute D %g", badT[i]);
        EX_EXPECT(what, 1, 0, segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.0, 0.0, 1.0, badT[i], 1.0, 0.5, 1.0, NZ, z, phi));
        sprintf(what, "exact_chute u0 %g", badT[i]);
        EX_EXPECT(what, 1, 0, segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.0, 0.0, 1.0, 0.1, badT[i], 0.5, 1.0, NZ, z, phi));
        sprintf(what, "exact_chute x %g", badT[i]);
        EX_EXPECT(what, 1, 0, segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.0, 0.0, 1.0, 0.1, 1.0, badT[i], 1.0, NZ, z, phi));
        sprintf(what, "exact_chute t %g", badT[i]);
        EX_EXPECT(what, 1, 0, segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.0, 0.0, 1.0, 0.1, 1.0, 0.5, badT[i], NZ, z, phi));
    }
    /* x = 0.5, u0 = 1, t = 0.5 + pi/20: the column entered at t_s = pi/20, phim(t_s) = 1.05 */
    EX_EXPECT("exact_chute inflow mean 1.05 at the column's entry time", 1, 0,
              segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.95, 0.1, 10.0, 1.0, 0.1, 1.0, 0.5,
                                   0.5 + 3.14159265358979323846 / 20.0, NZ, z, phi));
    EX_EXPECT("exact_chute amp NaN", 1, 0,
              segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, nan, 10.0, 1.0, 0.1, 1.0, 0.5, 1.0, NZ, z, phi));
    EX_EXPECT("exact_chute freq Inf", 1, 0,
              segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.4, 0.1, inf, 1.0, 0.1, 1.0, 0.5, 1.0, NZ, z, phi));
#undef EX_FILL
#undef EX_EXPECT
}
#endif

#if !defined(SEGREMIX_NO_HOST) && !defined(__FAST_MATH__)
/* (not in a -ffast-math unit, where the plain statement below would not be IEEE arithmetic)
   The thickness test is one function (segremix__bad_w) behind segremix_step and
   segremix_layer_thickness, and since it runs in blocks on the bits for contiguous faces,
   this holds both to its plain statement below, face by face, on random and extreme w
   (layers of thickness exactly 0, -0, the smallest subnormal, negative; NaN and Inf
   faces; h = 0, subnormal, 1; dt = 0, 1, 1e300), and layer_thickness's t to the
   statement's own expression bit for bit. */
static int ref_bad_w(int nz, double h, double dt, const double *w)
{
    int k, nonfinite = 0, thin = 0;
    for (k = 1; k < nz; k++) nonfinite |= !(w[k] - w[k] == 0.0);
    for (k = 0; k < nz; k++) {
        double wl = k > 0 ? w[k] : 0.0, wr = k + 1 < nz ? w[k + 1] : 0.0;
        thin |= !(h / (double)nz + dt * (wr - wl) > 0.0);
    }
    return nonfinite || (h > 0.0 && thin);
}

static void thickness_agree(void)
{
    static const double hs[4] = {1.0, 0.0, 4.9e-324, 1e-300}, dts[3] = {1.0, 0.0, 1e300};
    double w[42], t[41], tr[41], phi[41], work[41 * 40];
    segremix_params p = segremix_params_default(1.0, 0.1);
    unsigned long long x = 0x9e3779b97f4a7c15ull;
    long n, bad = 0, badw = 0, badt = 0, errs = 0;
    int k;
    CHECK(segremix_work_size(40) <= sizeof work, "thickness_agree: the workspace holds nz = 40");
    for (n = 0; n < 20000; n++) {
        int nz = 1 + (int)(n % 40), rc, rs, want;
        double h = hs[(n / 40) % 4], dt = dts[(n / 160) % 3], dz = h / nz;
        for (k = 0; k <= nz; k++) {
            x ^= x << 13; x ^= x >> 7; x ^= x << 17;
            switch (x % 16) { /* a face a whole layer (or exactly 0, -0, a subnormal) off */
            case 0: w[k] = k > 0 ? w[k - 1] - dz / (dt > 0.0 ? dt : 1.0) : 0.0; break;
            case 1: w[k] = k > 0 ? w[k - 1] : 0.0; break;
            case 2: w[k] = -0.0; break;
            case 3: w[k] = 4.9e-324; break;
            case 4: w[k] = (x >> 8) % 2 ? 1.0 / 0.0 : -1.0 / 0.0; break;
            case 5: w[k] = (x >> 8) % 2 ? (0.0 / 0.0) : -1e308; break;
            case 6: w[k] = k > 0 ? w[k - 1] - 2.0 * dz / (dt > 0.0 ? dt : 1.0) : 0.0; break;
            default: w[k] = (((double)(x >> 11) / 9007199254740992.0) - 0.5) * 0.1 / nz;
            }
        }
        if (n % 2) w[0] = w[nz] = 0.0; /* (the walls' faces are ignored: any value) */
        want = ref_bad_w(nz, h, dt, w);
        rc = segremix_layer_thickness(nz, h, dt, w, t);
        for (k = 0; k < nz; k++) {
            double wl = k > 0 ? w[k] : 0.0, wr = k + 1 < nz ? w[k + 1] : 0.0;
            tr[k] = h / (double)nz + dt * (wr - wl);
            phi[k] = 0.5;
        }
        rs = segremix_step(&p, nz, h, dt, phi, w, work);
        badt += (rc == SEGREMIX_ERR_W) != want || (rc == SEGREMIX_OK && memcmp(t, tr, (size_t)nz * sizeof(double)));
        badw += (rs == SEGREMIX_ERR_W) != want;
        errs += rc != SEGREMIX_OK && rc != SEGREMIX_ERR_W;
        bad += want;
    }
    CHECK(badt == 0 && errs == 0, "layer_thickness agrees with the plain thickness test and formula on 20000 random w (%ld differ, %ld other codes)", badt, errs);
    CHECK(badw == 0, "segremix_step returns ERR_W exactly where the plain thickness test fails (%ld of 20000 differ)", badw);
    CHECK(bad > 2000 && bad < 18000, "the random w are bad about half the time (%ld of 20000)", bad);
}
#endif

int main(int argc, char **argv)
{
    int core_only = 0;
#ifdef STAB_FASTMATH_CORE_ONLY
    core_only = 1;
#endif
    test_init(argc, argv);
    bad_step(1);
    bad_step(0);
    bad_steady();
    misc();
    /* make fastmath links an implementation built with -ffast-math -DSEGREMIX_ALLOW_FAST_MATH;
       the header promises only the core entry points' checks there (see SEGREMIX_ALLOW_FAST_MATH):
       the helpers test NaN by comparisons, which -ffinite-math-only folds away */
#ifndef SEGREMIX_NO_HOST
    if (!core_only) bad_host();
#ifndef __FAST_MATH__
    if (!core_only) thickness_agree();
#endif
#endif
#ifndef SEGREMIX_NO_EXACT
    if (!core_only) bad_exact();
#endif
    return test_summary(argv[0]);
}
