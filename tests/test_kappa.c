/* tests/test_kappa.c - the asymmetric segregation flux f = phi (1 - phi) (1 - kappa phi)
 * (issue 11, params.kappa):
 *   - the default is 0; kappa outside [0,1) or not finite is SEGREMIX_ERR_PARAMS from every
 *     entry point that steps or sets a steady state, phi untouched, and from
 *     segremix_mean_flux (F untouched); the closure of segremix_mean_flux with kappa > 0
 *     integrates segremix_column_equilibrium's steady state (tests/test_meanflux.c checks it
 *     against its own reference);
 *   - phi* is the maximum of f, and the Godunov face flux equals the brute-force
 *     min / max of f over the states between the two layers;
 *   - the steady state (exact layer averages of G(phi(z)) = c - z/z0) for kappa = 0, 0.3,
 *     0.6, 0.89 against an independent quadrature (G inverted by bisection in long
 *     double, Gauss-Legendre on each layer, c by bisection on the mean), mean and bounds,
 *     from segremix_column_equilibrium and from the equilibrium regime of a stiff call;
 *   - both schemes run to their discrete steady state converge to it, order 1 at about
 *     first and order 2 at about second order in dz;
 *   - D = 0 Riemann problems of the non-convex flux (kappa = 0.89: shocks, fans,
 *     semi-shocks) against the exact solution (Osher's formula, the convex-hull
 *     construction), L1 error falling with dz;
 *   - mass to round-off, bounds, pure phases kept, step_columns bit for bit step. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "test.h"
#include <stdlib.h>
#include <float.h>

static const double kaps[4] = {0.0, 0.3, 0.6, 0.89};

static long double Gl(long double p, long double k)
{
    return logl(p) - logl(1.0L - p) / (1.0L - k) + k * logl(1.0L - k * p) / (1.0L - k);
}

/* phi with G(phi) = u, by bisection in phi (G increases from -Inf to +Inf on (0,1)) */
static long double phi_of(long double u, long double k)
{
    long double lo = 0.0L, hi = 1.0L;
    int i;
    for (i = 0; i < 70; i++) {
        long double m = 0.5L * (lo + hi);
        if (m <= 0.0L || m >= 1.0L) break;
        if (Gl(m, k) < u) lo = m; else hi = m;
    }
    return 0.5L * (lo + hi);
}

static const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                             -0.1834346424956498, 0.1834346424956498, 0.5255324099163290,
                             0.7966664774136267, 0.9602898564975363};
static const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                             0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                             0.2223810344533745, 0.1012285362903763};

/* layer averages of phi with G(phi(z)) = c - z/z0 (two 8-point panels a layer) */
static void ref_layers(int nz, double z0, double k, long double c, double *out)
{
    int j, i, s;
    for (j = 0; j < nz; j++) {
        long double acc = 0.0L, za = (long double)j / nz, hw = 0.25L / nz;
        for (s = 0; s < 2; s++)
            for (i = 0; i < 8; i++) {
                long double z = za + hw * (2 * s + 1) + hw * gx[i];
                acc += 0.5L * gw[i] * phi_of(c - z / z0, k);
            }
        out[j] = (double)(acc * 0.5L);
    }
}

static void ref_steady(int nz, double z0, double k, double pm, double *out)
{
    long double lo = -200.0L, hi = 200.0L + 1.0L / z0;
    int it, j;
    for (it = 0; it < 60; it++) {
        long double c = 0.5L * (lo + hi), m = 0.0L;
        ref_layers(nz, z0, k, c, out);
        for (j = 0; j < nz; j++) m += out[j];
        if (m / nz > pm) hi = c; else lo = c;
    }
    ref_layers(nz, z0, k, 0.5L * (lo + hi), out);
}

static long double lsum(const double *x, int n)
{
    long double s = 0.0L;
    int k;
    for (k = 0; k < n; k++) s += (long double)x[k];
    return s;
}

static int bounded(const double *x, int n)
{
    int k;
    for (k = 0; k < n; k++)
        if (!(x[k] >= 0.0 && x[k] <= 1.0)) return 0;
    return 1;
}

static double fk(double p, double k) { return p * (1.0 - p) * (1.0 - k * p); }

static void test_params(void)
{
    segremix_params p = segremix_params_default(1.0, 0.1);
    const double bad[5] = {-1e-300, 1.0, 1.5, NAN, INFINITY};
    double phi[10], save[10], h[2] = {1.0, 1.0}, F;
    void *work = malloc(segremix_work_size(10)), *cw = malloc(segremix_columns_work_size(5, 2));
    int i, k;
    CHECK(p.kappa == 0.0, "kappa defaults to 0");
    for (i = 0; i < 5; i++) {
        p.kappa = bad[i];
        for (k = 0; k < 10; k++) save[k] = phi[k] = 0.1 * k;
        F = -7.0;
        CHECK(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work) == SEGREMIX_ERR_PARAMS &&
                  segremix_step_ex(&p, 10, 1.0, 0.1, phi, NULL, work, segremix_work_size(10), NULL) ==
                      SEGREMIX_ERR_PARAMS &&
                  segremix_step_columns(&p, 5, 2, h, 0.1, phi, 1, 5, NULL, 0, 0, cw) == SEGREMIX_ERR_PARAMS &&
                  segremix_column_equilibrium(&p, 10, 1.0, phi) == SEGREMIX_ERR_PARAMS &&
                  segremix_mean_flux(&p, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.0, &F, NULL) == SEGREMIX_ERR_PARAMS &&
                  F == -7.0 && memcmp(phi, save, sizeof phi) == 0,
              "kappa = %g refused by every entry, phi untouched", bad[i]);
    }
    {
        /* segremix_mean_flux with kappa > 0 is the velocity-weighted mean of the column's
           steady state: against the midpoint sum of 2000 exact layer averages of
           segremix_column_equilibrium (LINEAR, alpha = 0: error O(dz^2)) */
        static double col[2000];
        const double ks[3] = {0.3, 0.6, 0.89}, z0s[3] = {0.01, 0.1, 1.0}, pb[3] = {0.2, 0.5, 0.9};
        int a, b, c;
        for (a = 0; a < 3; a++)
            for (b = 0; b < 3; b++)
                for (c = 0; c < 3; c++) {
                    segremix_params pk = segremix_params_default(1.0, z0s[b]);
                    double sum = 0.0;
                    pk.kappa = ks[a];
                    for (k = 0; k < 2000; k++) col[k] = pb[c];
                    segremix_column_equilibrium(&pk, 2000, 1.0, col);
                    for (k = 0; k < 2000; k++) sum += 2.0 * ((k + 0.5) / 2000.0) * col[k] / 2000.0;
                    CHECK(segremix_mean_flux(&pk, 1.0, pb[c], SEGREMIX_PROFILE_LINEAR, 0.0, &F, NULL) == SEGREMIX_OK &&
                              fabs(F - sum) < 1e-6,
                          "kappa %g z0 %g phibar %g: segremix_mean_flux %.12g, layers %.12g", ks[a], z0s[b], pb[c], F,
                          sum);
                }
    }
    p.kappa = 0.999999;
    CHECK(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work) == SEGREMIX_OK, "kappa just below 1 accepted");
    free(work);
    free(cw);
}

static void test_flux(void)
{
    int i, a, b, n = 0;
    double worst = 0.0;
    for (i = 0; i < 4; i++) {
        double k = kaps[i], ps = k == 0.0 ? 0.5 : segremix__phistar(k);
        double d = 1.0 - 2.0 * (1.0 + k) * ps + 3.0 * k * ps * ps;
        CHECK(fabs(d) < 1e-15 && ps > 0.0 && ps <= 0.5, "kappa %g: f'(phi*) = %.1e, phi* = %.6f", k, d, ps);
        for (a = 0; a <= 40; a++)
            for (b = 0; b <= 40; b++) {
                double ua = a / 40.0, ub = b / 40.0, g = -segremix__godunov_k(ua, ub, k, ps);
                double lo = segremix__min(ua, ub), hi = segremix__max(ua, ub), e = ua <= ub ? -1.0 : 2.0;
                int j;
                for (j = 0; j <= 4000; j++) {
                    double u = lo + (hi - lo) * j / 4000.0, v = fk(u, k);
                    if (ua <= ub) e = segremix__max(e, v); else e = segremix__min(e, v);
                }
                if (ua <= ub) e = segremix__max(e, fk(segremix__min(hi, segremix__max(lo, ps)), k));
                worst = segremix__max(worst, fabs(g - e));
                n++;
            }
    }
    CHECK(worst < 1e-15, "Godunov flux = brute-force max/min of f over %d face pairs: %.1e", n, worst);
    CHECK(segremix__godunov_k(0.3, 0.7, 0.0, 0.5) == segremix__godunov(0.3, 0.7), "kappa 0: the quadratic");
}

static void test_steady(void)
{
    const double z0s[3] = {0.05, 0.2, 1.0};
    enum { NZ = 16 };
    int i, j, k;
    void *work = malloc(segremix_work_size(NZ));
    for (i = 0; i < 4; i++)
        for (j = 0; j < 3; j++) {
            double ref[NZ], phi[NZ], st[NZ], err = 0.0, err2 = 0.0, pm;
            segremix_params p = segremix_params_default(1.0, z0s[j]);
            segremix_stats s;
            int mono = 1;
            p.kappa = kaps[i];
            for (k = 0; k < NZ; k++) phi[k] = st[k] = 0.37 + 0.3 * sin(1.7 * k);
            pm = (double)(lsum(phi, NZ) / NZ);
            ref_steady(NZ, z0s[j], kaps[i], pm, ref);
            segremix_column_equilibrium(&p, NZ, 1.0, phi);
            segremix_step_ex(&p, NZ, 1.0, 100.0, st, NULL, work, segremix_work_size(NZ), &s);
            for (k = 0; k < NZ; k++) {
                err = segremix__max(err, fabs(phi[k] - ref[k]));
                err2 = segremix__max(err2, fabs(st[k] - phi[k]));
                if (k && phi[k] > phi[k - 1]) mono = 0;
            }
            CHECK(err < 4e-15 && mono && bounded(phi, NZ) && fabs((double)(lsum(phi, NZ) / NZ) - pm) < 4e-16,
                  "kappa %.2f z0 %.2f: steady state against the quadrature %.1e, mean %.1e",
                  kaps[i], z0s[j], err, (double)(lsum(phi, NZ) / NZ) - pm);
            CHECK(s.regime == SEGREMIX_REGIME_EQUILIBRIUM && err2 < 1e-15 &&
                      fabs((double)(lsum(st, NZ) / NZ) - pm) < 4e-16,
                  "kappa %.2f z0 %.2f: a stiff call's equilibrium is the same state (%.1e)", kaps[i], z0s[j], err2);
        }
    free(work);
}

/* extremes: sharp, nearly uniform, nearly pure columns: bounded, non-increasing, the mean */
static void test_steady_extremes(void)
{
    const double z0s[6] = {1e-9, 1e-3, 0.02, 30.0, 1e6, 1e12}, pms[5] = {1e-13, 0.01, 0.5, 0.99, 1.0 - 1e-12};
    enum { NZ = 40 };
    int i, j, m, k, bad = 0, n = 0;
    double worst = 0.0;
    for (i = 1; i < 4; i++)
        for (j = 0; j < 6; j++)
            for (m = 0; m < 5; m++) {
                segremix_params p = segremix_params_default(1.0, z0s[j]);
                double phi[NZ], pm;
                p.kappa = kaps[i];
                for (k = 0; k < NZ; k++) phi[k] = pms[m];
                pm = (double)(lsum(phi, NZ) / NZ);
                if (segremix_column_equilibrium(&p, NZ, 1.0, phi) != SEGREMIX_OK || !bounded(phi, NZ)) bad++;
                for (k = 1; k < NZ; k++)
                    if (phi[k] > phi[k - 1]) bad++;
                worst = segremix__max(worst, fabs((double)(lsum(phi, NZ) / NZ) - pm) / pm);
                n++;
            }
    CHECK(bad == 0 && worst < 1e-14, "%d extreme steady states (z0 1e-9 .. 1e12, mean 1e-13 .. 1 - 1e-12): "
          "bounded, non-increasing, mean to %.1e relative", n, worst);
}

/* kappa within an ulp or two of 1: H = ln(1 + (1 - kappa) e^x)/(1 - kappa) and its differences
   were taken as differences of logs over 1 - kappa, all digits lost (a fuzzer found a column
   of mean 0.126 returned as zeros at kappa = 1 - 2^-52). The steady state there is within
   1e-7 of kappa = 1 - 1e-10's (the flux moves by O(1 - kappa) away from pure fines), keeps its
   mean to round-off, is bounded and non-increasing, and a stiff call gives it too. */
static void test_kappa_near_one(void)
{
    const double k1[2] = {1.0 - DBL_EPSILON, 1.0 - 0.5 * DBL_EPSILON};
    const double z0s[3] = {1e-3, 0.19, 3.0}, pms[3] = {0.126, 0.5, 0.9};
    enum { NZ = 24 };
    int a, i, j, k;
    void *work = malloc(segremix_work_size(NZ));
    for (a = 0; a < 2; a++)
        for (i = 0; i < 3; i++)
            for (j = 0; j < 3; j++) {
                segremix_params p = segremix_params_default(1.0, z0s[i]), q = p;
                segremix_stats st;
                double phi[NZ], ref[NZ], stf[NZ], d = 0.0, d2 = 0.0;
                int mono = 1;
                p.kappa = k1[a];
                q.kappa = 1.0 - 1e-10;
                for (k = 0; k < NZ; k++) phi[k] = ref[k] = stf[k] = k < NZ / 2 ? pms[j] + 0.05 : pms[j] - 0.05;
                CHECK(segremix_column_equilibrium(&p, NZ, 1.0, phi) == SEGREMIX_OK &&
                          segremix_column_equilibrium(&q, NZ, 1.0, ref) == SEGREMIX_OK,
                      "near 1: rc");
                segremix_step_ex(&p, NZ, 1.0, 1e4, stf, NULL, work, segremix_work_size(NZ), &st);
                for (k = 0; k < NZ; k++) {
                    d = segremix__max(d, fabs(phi[k] - ref[k]));
                    d2 = segremix__max(d2, fabs(stf[k] - phi[k]));
                    if (k && phi[k] > phi[k - 1]) mono = 0;
                }
                CHECK(d < 1e-7 && mono && bounded(phi, NZ) && fabs((double)(lsum(phi, NZ) / NZ) - pms[j]) < 4e-16,
                      "kappa 1 - %.3g z0 %g mean %g: %.2e from kappa = 1 - 1e-10's, mean off by %.2e", 1.0 - k1[a],
                      z0s[i], pms[j], d, (double)(lsum(phi, NZ) / NZ) - pms[j]);
                CHECK(st.regime == SEGREMIX_REGIME_EQUILIBRIUM && d2 < 1e-15 &&
                          fabs((double)(lsum(stf, NZ) / NZ) - pms[j]) < 4e-16,
                      "kappa 1 - %.3g z0 %g mean %g: the stiff call's equilibrium (%.1e)", 1.0 - k1[a], z0s[i], pms[j], d2);
            }
    free(work);
}

/* max error against the exact layer averages after running to the discrete steady state */
static double run_steady(int order, double kappa, int nz)
{
    segremix_params p = segremix_params_default(1.0, 0.2);
    double phi[200], ex[200], e = 0.0, m0;
    void *work = malloc(segremix_work_size(nz));
    int k, n;
    p.order = order;
    p.kappa = kappa;
    for (k = 0; k < nz; k++) ex[k] = phi[k] = 0.45;
    m0 = (double)lsum(phi, nz);
    segremix_column_equilibrium(&p, nz, 1.0, ex);
    for (n = 0; n < 400; n++) segremix_step(&p, nz, 1.0, 0.05, phi, NULL, work);
    for (k = 0; k < nz; k++) e = segremix__max(e, fabs(phi[k] - ex[k]));
    CHECK(fabs((double)lsum(phi, nz) - m0) < 1e-13 && bounded(phi, nz), "order %d kappa %g nz %d: mass, bounds",
          order, kappa, nz);
    free(work);
    return e;
}

static void test_orders(void)
{
    int i, o;
    for (o = 1; o <= 2; o++)
        for (i = 0; i < 4; i++) {
            double e1 = run_steady(o, kaps[i], 25), e2 = run_steady(o, kaps[i], 50), e3 = run_steady(o, kaps[i], 100);
            double q = log(e2 / e3) / log(2.0);
            CHECK(o == 1 ? (q > 0.8 && q < 1.3) : (q > 1.7 && q < 2.5),
                  "order %d kappa %.2f: steady errors %.2e %.2e %.2e at nz 25 50 100, order %.2f",
                  o, kaps[i], e1, e2, e3, q);
        }
}

/* Osher: phi(xi) = argmin_{[a,b]} (F - xi u) for a <= b, argmax_{[b,a]} for a > b, with the
   upward flux F = -f (S = 1); a below, b above. */
static double osher(double a, double b, double k, double xi)
{
    double lo = segremix__min(a, b), hi = segremix__max(a, b), best = a, bv = 0.0;
    int j, first = 1;
    for (j = 0; j <= 4000; j++) {
        double u = lo + (hi - lo) * j / 4000.0, v = -fk(u, k) - xi * u;
        if (first || (a <= b ? v < bv : v > bv)) { bv = v; best = u; first = 0; }
    }
    return best;
}

static double riemann_l1(double a, double b, double k, int nz, int order, const double *exact)
{
    segremix_params p = segremix_params_default(1.0, 0.0);
    double phi[400], e = 0.0;
    void *work = malloc(segremix_work_size(nz));
    int j, n;
    p.kappa = k;
    p.order = order;
    for (j = 0; j < nz; j++) phi[j] = (j < nz / 2) ? a : b;
    for (n = 0; n < 20; n++) segremix_step(&p, nz, 1.0, 0.01, phi, NULL, work);
    /* the middle half only: the walls send their own waves in (a layer of fines at the
       base, of coarse grains at the surface), which stay below z = 1/4 and above 3/4 */
    for (j = nz / 4; j < 3 * nz / 4; j++) e += fabs(phi[j] - exact[j]) / nz;
    free(work);
    return e;
}

static void test_riemann(void)
{
    /* (below, above): fan + semi-shock (contact at the inflection side), shock + fan, shocks */
    const double cs[5][2] = {{0.0, 1.0}, {0.2, 0.95}, {0.95, 0.2}, {0.6, 0.1}, {0.05, 0.5}};
    const double k = 0.89, t = 0.2;
    int c, j, s, r, o;
    for (c = 0; c < 5; c++) {
        double a = cs[c][0], b = cs[c][1];
        for (o = 1; o <= 2; o++) {
            double e[3];
            for (r = 0; r < 3; r++) {
                int nz = 100 << r;
                double ex[400];
                for (j = nz / 4; j < 3 * nz / 4; j++) {
                    double acc = 0.0;
                    for (s = 0; s < 16; s++) {
                        double z = (j + (s + 0.5) / 16.0) / nz;
                        acc += osher(a, b, k, (z - 0.5) / t);
                    }
                    ex[j] = acc / 16.0;
                }
                e[r] = riemann_l1(a, b, k, nz, o, ex);
            }
            CHECK(e[2] < e[0] && e[2] < 4e-3, "Riemann (%.2f below, %.2f above), kappa 0.89, order %d: L1 %.2e %.2e %.2e at nz 100 200 400",
                  a, b, o, e[0], e[1], e[2]);
        }
    }
}

/* the many-column lanes run the flux of kappa too: bit for bit segremix_step */
static void test_columns(void)
{
    enum { NZ = 30, NC = 40 };
    static double A[NZ * NC], B[NZ * NC];
    double h[NC];
    void *work = malloc(segremix_work_size(NZ)), *cw = malloc(segremix_columns_work_size(NZ, NC));
    int i, j, k, n, o, same = 1, pure = 1;
    for (o = 1; o <= 2; o++)
        for (i = 1; i < 4; i++) {
            segremix_params p = segremix_params_default(1.0, 0.03);
            p.kappa = kaps[i];
            p.order = o;
            for (j = 0; j < NC; j++) {
                h[j] = 0.5 + 0.01 * j;
                for (k = 0; k < NZ; k++) A[j * NZ + k] = B[j * NZ + k] = j == 7 ? 1.0 : j == 8 ? 0.0 : fmod(0.37 * (j + 3 * k), 1.0);
            }
            for (n = 0; n < 10; n++) {
                segremix_step_columns(&p, NZ, NC, h, 0.01, A, 1, NZ, NULL, 0, 0, cw);
                for (j = 0; j < NC; j++) segremix_step(&p, NZ, h[j], 0.01, B + j * NZ, NULL, work);
            }
            if (memcmp(A, B, sizeof A) != 0) same = 0;
            for (k = 0; k < NZ; k++)
                if (A[7 * NZ + k] != 1.0 || A[8 * NZ + k] != 0.0) pure = 0;
        }
    CHECK(same, "segremix_step_columns = segremix_step bit for bit with kappa 0.3 .. 0.89, both orders");
    CHECK(pure, "pure columns stay pure with kappa > 0");
    free(work);
    free(cw);
}

int main(int argc, char **argv)
{
    test_init(argc, argv);
    test_params();
    test_flux();
    test_steady();
    test_steady_extremes();
    test_kappa_near_one();
    test_orders();
    test_riemann();
    test_columns();
    return test_summary(argv[0]);
}
