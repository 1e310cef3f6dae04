/* tests/test_cap.c - accuracy under the cost cap (issue 10), against the paper's exact layer
   averages (segremix_exact_cells), default parameters, S = 1, h = 1:
     (a) order 2 is never less accurate than order 1 at the same (nz, dt);
     (b) at a fixed dt, doubling nz never makes the error more than 2x worse,
         E(2 nz) <= 2 E(nz) + 1e-13, and where both calls are explicit (uncapped) it
         gets better at the scheme's order;
   on homogeneous, reverse- and normally-graded starts, nz = 50 .. 1600, host Courant
   numbers S dt nz/h from 1 to 200, D = 0.1 and 0.05 (z0 = D/(S h) the paper's 0.1 and
   half of it), runs to t = 1 (one call of dt when dt > 1). The calls of the grid take all three paths of a capped
   call: explicit, the coarse grid with order-2 sub-steps, and order 2 falling back to
   order-1 sub-steps; the test checks it does. D = 0 on the two shock starts, one call of
   dt = 1, 2, 4 (C up to 6400): (a) and (b) too. And the planner under doubling nz (the grid
   stepped, check_doubling). tests/bench/capmap.c draws the map. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "test.h"
#include <stdlib.h>

#define NNZ 6
#define NDT 7
#define NKIND 3
#define ND 2
static const int nzs[NNZ] = {50, 100, 200, 400, 800, 1600};
static const double dts[NDT] = {0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 4.0};
static const int kinds[NKIND] = {SEGREMIX_EXACT_HOMOGENEOUS, SEGREMIX_EXACT_REVERSE, SEGREMIX_EXACT_NORMAL};
static const double pars[NKIND] = {0.55, 0.5, 0.5};
static const char *names[NKIND] = {"homogeneous", "reverse graded", "normally graded"};
static const double Ds[ND] = {0.1, 0.05};

typedef struct outcome {
    double l1;
    int regime, coarsen, substeps, run;
} outcome;

static double phi[1600], ex1[1600], exT[1600];

/* The planner under doubling (the rule quoted in THE SCHEME): at the same sub-step order,
   2 nz steps at least as many layers as nz where nz's coarse layers are whole layers (or nz
   is explicit), and more than half as many where they are not. nz = 2 .. 300 against 2 nz,
   dt = 1e-3 .. 7.9 in steps of 10 %, both orders. Returns the number of pairs compared. */
static int nc_of(int order, int nz, double dt, int *sub)
{
    segremix_params p = segremix_params_default(1.0, 0.1);
    segremix__plan pl;
    p.order = order;
    segremix__plan_call(&p, nz, 1.0, dt, &pl);
    *sub = pl.order;
    return pl.kind == SEGREMIX__P_COARSE ? pl.nc : (pl.kind == SEGREMIX__P_EXPL ? nz : -1);
}

static int check_doubling(void)
{
    int o, nz, q, pairs = 0, bad_whole = 0, bad_half = 0;
    for (o = 1; o <= 2; o++)
        for (nz = 2; nz <= 300; nz++)
            for (q = 0; q < 100; q++) {
                double dt = 1e-3 * pow(1.1, (double)q);
                int sa, sb, a, b;
                if (dt > 7.9) break;
                a = nc_of(o, nz, dt, &sa);
                b = nc_of(o, 2 * nz, dt, &sb);
                if (a < 0 || b < 0 || sa != sb) continue;
                pairs++;
                if (nz % a == 0 && b < a) {
                    if (bad_whole++ < 5) CHECK(0, "order %d dt %g: nz %d steps %d layers, 2 nz only %d", o, dt, nz, a, b);
                } else if (!(2 * b > a)) {
                    if (bad_half++ < 5) CHECK(0, "order %d dt %g: nz %d steps %d layers, 2 nz %d (2x coarser)", o, dt, nz, a, b);
                }
            }
    CHECK(bad_whole == 0 && bad_half == 0 && pairs > 20000, "planner under doubling: %d pairs, %d and %d wrong", pairs,
          bad_whole, bad_half);
    return pairs;
}

/* the exact layer averages at T (into ex) */
static void exact(int kind, double D, int nz, double T, double *ex)
{
    segremix_exact s;
    segremix_exact_init(&s, kinds[kind], pars[kind], D);
    segremix_exact_cells(&s, T, nz, ex);
}

/* the run to t = N dt >= 1 in calls of dt from the exact initial layer averages, against
   the exact averages ex at that time */
static outcome run(int order, int kind, double D, int nz, double dt, const double *ex, void *work)
{
    segremix_params p = segremix_params_default(1.0, D);
    segremix_stats st = {0, 0, 0};
    outcome o;
    int n, k, N = dt < 1.0 ? (int)floor(1.0 / dt + 0.5) : 1;
    p.order = order;
    exact(kind, D, nz, 0.0, phi);
    for (n = 0; n < N; n++) segremix_step_ex(&p, nz, 1.0, dt, phi, NULL, work, segremix_work_size(nz), &st);
    o.l1 = 0.0;
    for (k = 0; k < nz; k++) o.l1 += fabs(phi[k] - ex[k]) / nz;
    o.regime = st.regime;
    o.coarsen = st.coarsen;
    o.substeps = st.substeps;
    o.run = 1;
    return o;
}

int main(int argc, char **argv)
{
    static outcome E[ND][NKIND][NNZ][NDT][2];
    void *work = malloc(segremix_work_size(1600));
    int d, c, i, j, o, bad_a = 0, bad_b = 0, bad_rate = 0, cases = 0, pairs = 0, rated = 0;
    int seen_coarse2 = 0, seen_fallback = 0, seen_coarse1 = 0;
    double worst_a = 0.0, worst_b = 0.0, worst_rate[2] = {0.0, 0.0};
    test_init(argc, argv);
    check_doubling();
    for (d = 0; d < ND; d++)
        for (c = 0; c < NKIND; c++)
            for (i = 0; i < NNZ; i++) {
                /* every dt <= 1 runs to t = 1 (1/dt is an integer) */
                exact(c, Ds[d], nzs[i], 1.0, ex1);
                for (j = 0; j < NDT; j++) {
                    double C = dts[j] * nzs[i];
                    const double *ex = ex1;
                    E[d][c][i][j][0].run = E[d][c][i][j][1].run = 0;
                    if (C < 1.0 || C > 200.0) continue;
                    if (dts[j] > 1.0) {
                        exact(c, Ds[d], nzs[i], dts[j], exT);
                        ex = exT;
                    }
                    for (o = 0; o < 2; o++) E[d][c][i][j][o] = run(o + 1, c, Ds[d], nzs[i], dts[j], ex, work);
                    cases++;
                    {
                        const outcome *a = &E[d][c][i][j][0], *b = &E[d][c][i][j][1];
                        /* the order-2 call's own sub-steps are at courant/2: where it took
                           more than half those of order 1 on fewer layers, it kept them */
                        if (b->regime == SEGREMIX_REGIME_COARSE && b->coarsen > a->coarsen) seen_coarse2++;
                        if (a->regime == SEGREMIX_REGIME_COARSE) seen_coarse1++;
                        if (b->regime != SEGREMIX_REGIME_EQUILIBRIUM && b->coarsen == a->coarsen &&
                            b->substeps == a->substeps && a->substeps * 2 > 64 && b->l1 == a->l1)
                            seen_fallback++;
                        if (b->l1 > a->l1 + 1e-13) {
                            bad_a++;
                            CHECK(0, "(a) D %g, %s, nz %d, dt %g (C %g): order 2 %.3e (regime %d, /%d) worse than order 1 %.3e (regime %d, /%d)",
                                  Ds[d], names[c], nzs[i], dts[j], C, b->l1, b->regime, b->coarsen, a->l1, a->regime,
                                  a->coarsen);
                        }
                        if (b->l1 - a->l1 > worst_a) worst_a = b->l1 - a->l1;
                    }
                }
            }
    for (d = 0; d < ND; d++)
        for (c = 0; c < NKIND; c++)
            for (i = 0; i + 1 < NNZ; i++)
                for (j = 0; j < NDT; j++)
                    for (o = 0; o < 2; o++) {
                        const outcome *e1 = &E[d][c][i][j][o], *e2 = &E[d][c][i + 1][j][o];
                        if (!e1->run || !e2->run) continue;
                        pairs++;
                        if (e2->l1 > 2.0 * e1->l1 + 1e-13) {
                            bad_b++;
                            CHECK(0, "(b) D %g, %s, order %d, dt %g: nz %d -> %d: %.3e -> %.3e (x%.2f, regimes %d -> %d)",
                                  Ds[d], names[c], o + 1, dts[j], nzs[i], nzs[i + 1], e1->l1, e2->l1, e2->l1 / e1->l1,
                                  e1->regime, e2->regime);
                        }
                        if (e2->l1 / e1->l1 > worst_b) worst_b = e2->l1 / e1->l1;
                        /* both explicit, the uncapped regime: from the smooth homogeneous
                           start first order halves the error (bound 0.6), second order
                           quarters it (bound 0.35) */
                        if (e1->regime == SEGREMIX_REGIME_EXPLICIT && e2->regime == SEGREMIX_REGIME_EXPLICIT &&
                            e1->coarsen == 1 && e2->coarsen == 1) {
                            /* graded starts begin with a jump, which converges at first
                               order in L1 whatever the scheme: there only "better" */
                            double bound = c != 0 ? 0.95 : o == 0 ? 0.6 : 0.35, q = e2->l1 / e1->l1;
                            /* an order-2 call that fell back to order-1 sub-steps is first order */
                            if (o == 1 && c == 0 && E[d][c][i + 1][j][0].l1 == e2->l1) bound = 0.6;
                            rated++;
                            if (q > worst_rate[o]) worst_rate[o] = q;
                            if (q > bound) {
                                bad_rate++;
                                CHECK(0, "(b) explicit: D %g, %s, order %d, dt %g: nz %d -> %d: ratio %.3f > %.2f", Ds[d],
                                      names[c], o + 1, dts[j], nzs[i], nzs[i + 1], q, bound);
                            }
                        }
                    }
    CHECK(bad_a == 0, "(a) order 2 never less accurate than order 1: %d cases, worst excess %.3g", cases, worst_a);
    CHECK(bad_b == 0, "(b) E(2 nz) <= 2 E(nz) + 1e-13: %d pairs, worst ratio %.3f", pairs, worst_b);
    CHECK(bad_rate == 0 && rated > 0,
          "(b) explicit pairs converge at the scheme's order: %d pairs, worst ratio %.3f (order 1), %.3f (order 2)", rated,
          worst_rate[0], worst_rate[1]);
    CHECK(seen_coarse1 > 0 && seen_coarse2 > 0 && seen_fallback > 0,
          "the grid takes every capped path: order 1 coarse %d, order 2 on its own coarser grid %d, order 2 as order-1 sub-steps %d",
          seen_coarse1, seen_coarse2, seen_fallback);
    /* D = 0, the shock starts (homogeneous, reverse graded), one call of dt = 1, 2, 4
       (C = 50 .. 6400, every regime of a capped call up to the equilibrium at S dt/h = 8):
       (a) and (b) hold there too, now that a front the coarse grid smeared comes back as a
       step (segremix__remap_fronts); the linear remap alone made it a ramp over the coarse
       layer (nz 50 -> 100 at dt 1: 6.4e-4 -> 8.0e-3) */
    {
        static const double dt0[3] = {1.0, 2.0, 4.0};
        outcome Z[2][3][NNZ][2];
        int zb = 0, za = 0, zpairs = 0, zcoarse = 0;
        double zworst = 0.0;
        for (c = 0; c < 2; c++)
            for (j = 0; j < 3; j++)
                for (i = 0; i < NNZ; i++) {
                    exact(c, 0.0, nzs[i], dt0[j], exT);
                    for (o = 0; o < 2; o++) {
                        Z[c][j][i][o] = run(o + 1, c, 0.0, nzs[i], dt0[j], exT, work);
                        zcoarse += Z[c][j][i][o].regime == SEGREMIX_REGIME_COARSE;
                    }
                    if (Z[c][j][i][1].l1 > Z[c][j][i][0].l1 + 1e-13) {
                        za++;
                        CHECK(0, "(a) D 0, %s, nz %d, dt %g: order 2 %.3e worse than order 1 %.3e", names[c], nzs[i],
                              dt0[j], Z[c][j][i][1].l1, Z[c][j][i][0].l1);
                    }
                    for (o = 0; o < 2 && i > 0; o++) {
                        const outcome *e1 = &Z[c][j][i - 1][o], *e2 = &Z[c][j][i][o];
                        zpairs++;
                        if (e2->l1 / (e1->l1 + 1e-300) > zworst && e2->l1 > 1e-13) zworst = e2->l1 / (e1->l1 + 1e-300);
                        if (e2->l1 > 2.0 * e1->l1 + 1e-13) {
                            zb++;
                            CHECK(0, "(b) D 0, %s, order %d, dt %g: nz %d -> %d: %.3e -> %.3e (regimes %d -> %d)", names[c],
                                  o + 1, dt0[j], nzs[i - 1], nzs[i], e1->l1, e2->l1, e1->regime, e2->regime);
                        }
                    }
                }
        CHECK(za == 0 && zb == 0 && zcoarse > 0,
              "D = 0 shocks, one call of dt 1, 2, 4: (a) and (b) on %d pairs (worst ratio %.3f), %d coarse calls", zpairs,
              zworst, zcoarse);
    }
    /* the table, one row: nz 400, dt 0.1 (C 40) had order 2 at 1.21e-3 */
    CHECK(E[0][0][3][1][1].l1 < 1e-5 && E[0][0][3][1][1].l1 < 0.05 * E[0][0][3][1][0].l1,
          "issue 10 table, nz 400, dt 0.1: order 2 %.3e (was 1.21e-3), order 1 %.3e", E[0][0][3][1][1].l1,
          E[0][0][3][1][0].l1);
    free(work);
    return test_summary(argv[0]);
}
