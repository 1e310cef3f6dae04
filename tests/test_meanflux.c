/* tests/test_meanflux.c - segremix_mean_flux (issue 12), the depth-mean closure, against
   an independent long-double reference: the centre c of the steady state found by
   bisection on its exact mean, then adaptive Simpson quadrature of F = int g phi and of
   dF = int g w / int w (w = phi (1 - phi)) in long double, started from breakpoints at
   c + z0 {0, +-1, +-3, +-8, +-18, +-36}. Also: the exact limits, dF against a central
   difference of the reference, monotonicity in phibar, bad input (outputs untouched,
   memcmp), and the D-Claw-style upwind use. kappa > 0 (the asymmetric flux's steady state)
   against a second long-double reference that does not use the library's closed forms
   (kreference: c by Newton-bisection on the exact mean, adaptive Gauss-Legendre in zeta with
   G(phi) = c - zeta/z0 solved by Newton at each point) for kappa = 1e-8, 0.3, 0.6, 0.89,
   0.99, with its own limits, central differences, monotonicity, the edges of LINEAR's closed
   form and bad kappa. `test_meanflux --full` runs the large grid quoted in
   docs/integration.md and prints the maximum errors. Valid C99 and C++11. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "tests/test.h"
#include <float.h>
#include <stdlib.h>

typedef long double ld;

/* ---- the reference ---- */
typedef struct ref_ctx {
    int kind;
    ld alpha, z0, u; /* u = c / z0 */
    ld xs;           /* normalisation of w: w / w(zeta*), zeta* the point of [0,1] nearest c */
    int limit;       /* 0: logistic; 1: w = e^{-zeta/z0} (phibar = 0); 2: e^{-(1-zeta)/z0} */
    /* kappa > 0 (limit 0 only): phi(zeta) from G(phi) = Gb - zeta/z0 by Newton in the logit */
    ld kap, omk, kr, lomk, Gb, wn; /* wn: f at the point of the column nearest phi = 1/2 */
} ref_ctx;

/* ---- the asymmetric flux's steady state, for the kappa > 0 reference ----
   G(x) = x + kr ln(1 + omk e^x) in the logit x (G(phi) = ln phi - ln(1-phi)/omk +
   kappa ln(1 - kappa phi)/omk); solved per point by Newton, warm-started at the last root
   (G is increasing and convex with G' in [1, 1/omk]). */
static ld kref_sp(ld u) { return u > 0.0L ? u + log1pl(expl(-u)) : log1pl(expl(u)); }
static ld kref_G(const ref_ctx *r, ld x) { return x + r->kr * kref_sp(x + r->lomk); }
static ld kref_xw; /* the last root */
/* G(x) - v and G'(x) from one exponential; *e = e^{-|x|} */
static ld kref_step(const ref_ctx *r, ld x, ld v, ld *e)
{
    if (x > 0.0L) {
        /* ln(1 + omk e^x) = u + ln(1 + e^-u), u = x + ln omk, where u > 0 (else log1p of
           omk e^x: the first form would cancel, by up to kr in G as kappa -> 1) */
        ld m = expl(-x), u = x + r->lomk, L = u > 0.0L ? u + log1pl(m / r->omk) : log1pl(r->omk / m);
        *e = m;
        return (x + r->kr * L - v) * ((m + r->omk) / (m + 1.0L));
    } else {
        ld m = expl(x);
        *e = m;
        return (x + r->kr * log1pl(r->omk * m) - v) * ((1.0L + r->omk * m) / (1.0L + m));
    }
}
static ld kref_solve(const ref_ctx *r, ld v)
{
    ld x = kref_xw, e, xu = v < r->omk * v - r->kap * r->lomk ? v : r->omk * v - r->kap * r->lomk;
    int it;
    /* G lies above its asymptotes x and (x + kappa ln omk)/omk, so xu bounds the root from
       the right, where Newton on the convex G converges monotonically; a warm start far to
       the left (G(x) < v - 1) would overshoot, by up to the ratio of the slopes (1/omk) */
    if (!(x == x) || fabsl(x) > 1e30L || x > xu || kref_G(r, x) < v - 1.0L) x = xu;
    for (it = 0; it < 1000; it++) {
        ld dx = kref_step(r, x, v, &e);
        x -= dx;
        if (!(fabsl(dx) > 1e-10L * (1.0L + fabsl(x)))) {
            x -= kref_step(r, x, v, &e); /* quadratic: the error is now O(1e-20) */
            break;
        }
    }
    kref_xw = x;
    return x;
}

static ld ref_g(const ref_ctx *r, ld z)
{
    if (r->kind == SEGREMIX_PROFILE_LINEAR) return r->alpha + 2.0L * (1.0L - r->alpha) * z;
    if (r->kind == SEGREMIX_PROFILE_BAGNOLD) {
        ld y = 1.0L - z;
        if (y < 0.0L) y = 0.0L;
        return (5.0L / 3.0L) * (1.0L - y * sqrtl(y));
    }
    return 1.0L;
}

/* phi and the normalised w at z */
static void ref_eval(const ref_ctx *r, ld z, ld *phi, ld *w)
{
    if (r->limit == 1) { *phi = 0.0L; *w = expl(-z / r->z0); return; }
    if (r->limit == 2) { *phi = 1.0L; *w = expl(-(1.0L - z) / r->z0); return; }
    if (r->kap > 0.0L) {
        /* w = f(phi) = phi (1 - phi) (1 - kappa phi), 1 - phi and 1 - kappa phi without
           cancellation; long double's range needs no scaling */
        ld x = kref_solve(r, r->Gb - z / r->z0), m = expl(-fabsl(x)), q, p;
        p = x > 0.0L ? 1.0L / (1.0L + m) : m / (1.0L + m);
        q = x > 0.0L ? m / (1.0L + m) : 1.0L / (1.0L + m);
        *phi = p;
        *w = p * q * (r->omk + r->kap * q) / r->wn;
        return;
    }
    {
        ld x = z / r->z0 - r->u, ax = fabsl(x), e = expl(-ax);
        ld s = e / (1.0L + e); /* sigma(|x|) */
        *phi = x > 0.0L ? s : 1.0L - s;
        /* w = e^-|x|/(1+e^-|x|)^2, divided by its value at xs: e^{xs-|x|}(1+e^-xs)^2/(1+e)^2 */
        *w = expl(r->xs - ax) * (1.0L + expl(-r->xs)) * (1.0L + expl(-r->xs)) /
             ((1.0L + e) * (1.0L + e));
    }
}

typedef struct ref_val { ld f, gw, w, m; } ref_val; /* m: int phi, the mean */

static ref_val ref_point(const ref_ctx *r, ld z)
{
    ref_val v;
    ld phi, w, g = ref_g(r, z);
    ref_eval(r, z, &phi, &w);
    v.f = g * phi;
    v.gw = g * w;
    v.w = w;
    v.m = phi;
    return v;
}

static ld ref_tolf, ref_tolw;
static long ref_evals;
static ld gx10[10], gw10[10]; /* Gauss-Legendre 10 on [0,1], long double, by Newton */

static void ref_nodes(void)
{
    int i, j, it, n = 10;
    for (i = 0; i < n; i++) {
        ld z = cosl(3.14159265358979323846264338L * ((ld)i + 0.75L) / ((ld)n + 0.5L)), p1 = 0, p2, p3, pp = 1;
        for (it = 0; it < 100; it++) {
            p1 = 1.0L, p2 = 0.0L;
            for (j = 1; j <= n; j++) { p3 = p2; p2 = p1; p1 = ((2.0L * j - 1.0L) * z * p2 - (j - 1.0L) * p3) / (ld)j; }
            pp = (ld)n * (z * p1 - p2) / (z * z - 1.0L);
            z -= p1 / pp;
        }
        p1 = 1.0L, p2 = 0.0L;
        for (j = 1; j <= n; j++) { p3 = p2; p2 = p1; p1 = ((2.0L * j - 1.0L) * z * p2 - (j - 1.0L) * p3) / (ld)j; }
        pp = (ld)n * (z * p1 - p2) / (z * z - 1.0L);
        gx10[i] = 0.5L * (1.0L - z);
        gw10[i] = 1.0L / ((1.0L - z * z) * pp * pp);
    }
}

static ref_val ref_g10(const ref_ctx *r, ld a, ld b)
{
    ref_val s = {0.0L, 0.0L, 0.0L, 0.0L};
    int i;
    for (i = 0; i < 10; i++) {
        ref_val v = ref_point(r, a + (b - a) * gx10[i]);
        s.f += gw10[i] * v.f, s.gw += gw10[i] * v.gw, s.w += gw10[i] * v.w, s.m += gw10[i] * v.m;
    }
    ref_evals += 10;
    s.f *= b - a, s.gw *= b - a, s.w *= b - a, s.m *= b - a;
    return s;
}

/* adaptive: accept the two halves when they agree with the whole to the tolerance
   (per unit length), else recurse; the 20th-order rule needs few levels */
static void ref_adapt(const ref_ctx *r, ld a, ld b, ref_val whole, int depth, ref_val *acc)
{
    ld m = 0.5L * (a + b);
    ref_val L = ref_g10(r, a, m), R = ref_g10(r, m, b);
    if (depth <= 0 ||
        (fabsl(L.f + R.f - whole.f) <= ref_tolf * (b - a) &&
         fabsl(L.gw + R.gw - whole.gw) <= ref_tolw * (b - a) &&
         fabsl(L.w + R.w - whole.w) <= ref_tolw * (b - a))) {
        acc->f += L.f + R.f, acc->gw += L.gw + R.gw, acc->w += L.w + R.w, acc->m += L.m + R.m;
        return;
    }
    ref_adapt(r, a, m, L, depth - 1, acc);
    ref_adapt(r, m, b, R, depth - 1, acc);
}

static void ref_interval(const ref_ctx *r, ld a, ld b, ref_val *acc)
{
    if (!(b > a)) return;
    ref_adapt(r, a, b, ref_g10(r, a, b), 40, acc);
}

/* The mean of 1/(1 + exp(z/z0 - u)) over [0,1] is z0 [sp(u) - sp(u - d)], sp the softplus,
   d = 1/z0; written without cancellation or underflow as z0 log1p(...), for the mean
   itself (u <= d/2) or for 1 - mean (u > d/2). Returns whether the mean is below phibar. */
static int ref_below(ld u, ld z0, double phibar)
{
    ld d = 1.0L / z0, e1 = -expm1l(-d), v = d - u;
    if (u <= 0.5L * d) {
        if (u <= 0.0L) return z0 * log1pl(expl(u) * e1 / (1.0L + expl(u - d))) < (ld)phibar;
        return z0 * (u + log1pl(expl(-u)) - log1pl(expl(u - d))) < (ld)phibar;
    }
    if (v <= 0.0L) return z0 * log1pl(expl(v) * e1 / (1.0L + expl(-u))) > (ld)(1.0 - phibar);
    return z0 * (v + log1pl(expl(-v)) - log1pl(expl(-u))) > (ld)(1.0 - phibar);
}

/* F and dF of the reference; z0 in (0, Inf) */
static void reference(int kind, double alpha, double z0d, double phibar, ld *F, ld *dF)
{
    ref_ctx r;
    ref_val acc = {0.0L, 0.0L, 0.0L, 0.0L};
    ld z0 = (ld)z0d, cpos, brk[] = {1, 3, 8, 18, 36};
    int i;
    memset(&r, 0, sizeof r);
    r.kind = kind;
    r.alpha = (ld)alpha;
    r.z0 = z0;
    r.limit = phibar <= 0.0 ? 1 : (phibar >= 1.0 ? 2 : 0);
    r.u = 0.0L;
    r.xs = 0.0L;
    if (r.limit == 0) {
        /* bisection for u = c/z0 on the exact mean, which increases with u */
        ld lo = -12000.0L, hi = 1.0L / z0 + 12000.0L;
        for (i = 0; i < 400; i++) {
            ld mid = 0.5L * (lo + hi);
            if (ref_below(mid, z0, phibar)) lo = mid; else hi = mid;
        }
        r.u = 0.5L * (lo + hi);
    }
    cpos = r.limit == 1 ? 0.0L : (r.limit == 2 ? 1.0L : r.u * z0);
    /* where the layer is: c, or the end of the column nearest it */
    cpos = cpos < 0.0L ? 0.0L : (cpos > 1.0L ? 1.0L : cpos);
    r.xs = r.limit ? 0.0L : fabsl(cpos / z0 - r.u);
    /* per unit length; the second term is the rounding of phi(z) where it is steepest */
    ref_tolf = 1e-17L + 1e-18L / z0;
    ref_tolw = ref_tolf;
    {
        /* breakpoints around it, clipped to [0,1] */
        ld pts[16];
        int n = 0, j, k;
        pts[n++] = 0.0L;
        for (j = 4; j >= 0; j--) pts[n++] = cpos - z0 * brk[j];
        pts[n++] = cpos;
        for (j = 0; j < 5; j++) pts[n++] = cpos + z0 * brk[j];
        pts[n++] = 1.0L;
        for (k = 0; k + 1 < n; k++) {
            ld a = pts[k] < 0.0L ? 0.0L : (pts[k] > 1.0L ? 1.0L : pts[k]);
            ld b = pts[k + 1] < 0.0L ? 0.0L : (pts[k + 1] > 1.0L ? 1.0L : pts[k + 1]);
            ref_interval(&r, a, b, &acc);
        }
    }
    *F = acc.f;
    *dF = acc.gw / acc.w;
}

/* F and dF of the kappa > 0 reference, z0 in (0, Inf), 0 < kappa < 1. The base value
   c = G(x_b) by bisection on the exact mean z0 [H(x_b) - H(x_t)], H = ln(1 + omk e^x)/omk,
   x_t from G(x_t) = c - 1/z0 (not the closed form the library uses); then the adaptive
   quadrature in zeta of g phi, g f, f and phi, each point solved by Newton, between
   breakpoints at x = 0, +-1, +-3, +-8, +-18, +-36 and t* + {-3, -1, 0, 1, 3, 8, 18, 36}
   (t* = -ln(1 - kappa), where 1 - phi turns from ~1 to its e^-x tail), mapped to zeta.
   The quadrature's own mean m corrects F to first order, F(phibar) = F(m) + dF (phibar - m):
   the semi-analytic mean loses digits at large z0. *merr = m - phibar. phibar = 0 and 1
   are the limit shapes (kappa = 0's at z0 and at z0/(1 - kappa)). */
static void kreference(int kind, double alpha, double z0d, double kappa, double phibar, ld *F, ld *dF,
                       ld *merr)
{
    ref_ctx r;
    ref_val acc = {0.0L, 0.0L, 0.0L, 0.0L};
    ld z0 = (ld)z0d, lo, hi, xb = 0.0L, xt = 0.0L, iz = 1.0L / z0, pts[40], ts;
    ld X[] = {0, 1, -1, 3, -3, 8, -8, 18, -18, 36, -36};
    ld T[] = {-3, -1, 0, 1, 3, 8, 18, 36};
    int i, n = 0, j;
    *merr = 0.0L;
    if (phibar <= 0.0) { reference(kind, alpha, z0d, 0.0, F, dF); return; }
    if (phibar >= 1.0) { reference(kind, alpha, z0d / (1.0 - kappa), 1.0, F, dF); return; }
    memset(&r, 0, sizeof r);
    r.kind = kind;
    r.alpha = (ld)alpha;
    r.z0 = z0;
    r.kap = (ld)kappa;
    r.omk = 1.0L - r.kap;
    r.kr = r.kap / r.omk;
    r.lomk = log1pl(-r.kap);
    ts = -r.lomk;
    lo = kref_G(&r, logl((ld)phibar) - log1pl(-(ld)phibar)); /* phi(top) <= phibar <= phi(base) */
    hi = lo + iz;
    {
        /* warm starts from the asymptotes G ~ x (x < 0), G ~ (x + kappa ln omk)/omk */
        ld c = 0.5L * (lo + hi), v = c - iz;
        xb = c <= 0.0L ? c : r.omk * c - r.kap * r.lomk;
        xt = v <= 0.0L ? v : r.omk * v - r.kap * r.lomk;
    }
    {
        /* Newton on the mean, dm/dc = z0 (phi_b - phi_t), kept in the bracket (bisection
           when a step leaves it) */
        ld c = 0.5L * (lo + hi);
        for (i = 0; i < 400 && hi > lo; i++) {
            ld m, dm, cn;
            kref_xw = xb;
            xb = kref_solve(&r, c);
            kref_xw = xt;
            xt = kref_solve(&r, c - iz);
            m = z0 * (kref_sp(xb + r.lomk) - kref_sp(xt + r.lomk)) / r.omk;
            if (m == (ld)phibar) break;
            if (m < (ld)phibar) lo = c; else hi = c;
            dm = z0 * (1.0L / (1.0L + expl(-xb)) - 1.0L / (1.0L + expl(-xt)));
            cn = dm > 0.0L ? c - (m - (ld)phibar) / dm : 0.5L * (lo + hi);
            if (fabsl(cn - c) <= 1e-21L * (1.0L + fabsl(c))) break; /* converged: keep c */
            if (!(cn > lo && cn < hi)) cn = 0.5L * (lo + hi);
            c = cn;
        }
        r.Gb = c;
    }
    kref_xw = xb;
    xb = kref_solve(&r, r.Gb);
    pts[n++] = 0.0L;
    pts[n++] = 1.0L;
    for (j = 0; j < 11; j++)
        if (X[j] > xt && X[j] < xb) pts[n++] = z0 * (r.Gb - kref_G(&r, X[j]));
    for (j = 1; j < 11; j += 2) {
        /* near the ends, where the centre lies outside the column */
        /* (X[j] > 0; not where the layer's tails are flat to e^-36 anyway) */
        if (xb - X[j] > xt && xb - X[j] < ts + 36.0L) pts[n++] = z0 * (r.Gb - kref_G(&r, xb - X[j]));
        if (xt + X[j] < xb && xt + X[j] > -36.0L) pts[n++] = z0 * (r.Gb - kref_G(&r, xt + X[j]));
    }
    for (j = 0; j < 8 && ts > 1.0L; j++)
        if (ts + T[j] > xt && ts + T[j] < xb && ts + T[j] > 0.0L) pts[n++] = z0 * (r.Gb - kref_G(&r, ts + T[j]));
    for (i = 1; i < n; i++) /* sort */
        for (j = i; j > 0 && pts[j - 1] > pts[j]; j--) { ld t = pts[j]; pts[j] = pts[j - 1]; pts[j - 1] = t; }
    {
        /* f normalised at the point of the column nearest the centre (phibar -> 0, 1) */
        ld x0 = xb < 0.0L ? xb : (xt > 0.0L ? xt : 0.0L), p = 1.0L / (1.0L + expl(-x0)), q = 1.0L / (1.0L + expl(x0));
        r.wn = p * q * (r.omk + r.kap * q);
    }
    /* as kappa = 0's, plus the rounding of G's kr ln(..) term (kr = kappa/omk times an ulp of
       long double), which is noise the adaptive rule could never beat as kappa -> 1 */
    ref_tolf = 1e-17L + 1e-18L / z0 + 1e-19L * r.kr;
    ref_tolw = ref_tolf;
    kref_xw = xb;
    for (j = 0; j + 1 < n; j++) {
        ld a = pts[j] < 0.0L ? 0.0L : (pts[j] > 1.0L ? 1.0L : pts[j]);
        ld b = pts[j + 1] < 0.0L ? 0.0L : (pts[j + 1] > 1.0L ? 1.0L : pts[j + 1]);
        ref_interval(&r, a, b, &acc);
    }
    *dF = acc.gw / acc.w;
    *F = acc.f + *dF * ((ld)phibar - acc.m);
    *merr = acc.m - (ld)phibar;
}

/* ---- helpers ---- */
static int call(int kind, double alpha, double z0, double phibar, double *F, double *dF)
{
    segremix_params p = segremix_params_default(1.0, z0);
    if (z0 == HUGE_VAL) p = segremix_params_default(0.0, 1.0);
    return segremix_mean_flux(&p, 1.0, phibar, kind, alpha, F, dF);
}

static const int kinds[] = {SEGREMIX_PROFILE_LINEAR, SEGREMIX_PROFILE_LINEAR,
                            SEGREMIX_PROFILE_LINEAR, SEGREMIX_PROFILE_BAGNOLD,
                            SEGREMIX_PROFILE_PLUG};
static const double alphas[] = {0.0, 0.3, 0.8, 0.0, 0.0};
static const char *names[] = {"linear a=0", "linear a=0.3", "linear a=0.8", "bagnold", "plug"};
#define NK 5

static const double phis[] = {0.0, 1e-300, 1e-12, 1e-6, 1e-3, 0.01, 0.05, 0.1, 0.2, 0.3, 0.45,
                              0.5, 0.55, 0.7, 0.8, 0.9, 0.95, 0.99, 0.999, 1.0 - 1e-6,
                              1.0 - 1e-12, 1.0};
#define NPHI ((int)(sizeof phis / sizeof phis[0]))

static void test_reference(int full)
{
    int k, i, j, nz0 = full ? 73 : 25;
    for (k = 0; k < NK; k++) {
        double ef = 0.0, ed = 0.0, wf_z = 0.0, wf_p = 0.0, wd_z = 0.0, wd_p = 0.0;
        for (j = 0; j < nz0; j++) {
            /* z0 from 1e-7 to 1e5: 6 a decade (full) or 2 */
            double z0 = pow(10.0, -7.0 + 12.0 * (double)j / (double)(nz0 - 1));
            for (i = 0; i < NPHI; i++) {
                double F = -1.0, dF = -1.0;
                ld Fr, dFr;
                int rc = call(kinds[k], alphas[k], z0, phis[i], &F, &dF);
                CHECK(rc == SEGREMIX_OK, "%s z0=%g phibar=%g rc=%d", names[k], z0, phis[i], rc);
                reference(kinds[k], alphas[k], z0, phis[i], &Fr, &dFr);
                if (fabs((double)((ld)F - Fr)) > ef) { ef = fabs((double)((ld)F - Fr)); wf_z = z0; wf_p = phis[i]; }
                if (fabs((double)((ld)dF - dFr)) > ed) { ed = fabs((double)((ld)dF - dFr)); wd_z = z0; wd_p = phis[i]; }
                CHECK(fabs((double)((ld)F - Fr)) <= 1e-12, "%s z0=%g phibar=%.17g F=%.17g ref=%.17Lg",
                      names[k], z0, phis[i], F, Fr);
                CHECK(fabs((double)((ld)dF - dFr)) <= 1e-9, "%s z0=%g phibar=%.17g dF=%.17g ref=%.17Lg",
                      names[k], z0, phis[i], dF, dFr);
            }
        }
        {
            /* the edges of the asymptotic (Sommerfeld) branch: z0 <= 1/72, layer 36 z0 inside */
            const double ez[] = {1e-3, 0.005, 0.01, 1.0 / 72.0, 1.0 / 72.0 * (1.0 + 1e-9)};
            int e, q;
            for (e = 0; e < 5; e++)
                for (q = 0; q < 6; q++) {
                    double z0 = ez[e], ph, F = -1.0, dF = -1.0;
                    ld Fr, dFr;
                    /* phibar near c = 36 z0 (c is within e^-36 z0 of phibar there) and mirrors */
                    const double off[] = {-1e-9, 1e-9, 0.01, -0.01, 0.2, 0.5};
                    ph = q < 4 ? 36.0 * z0 + off[q] : off[q];
                    if (ph <= 0.0 || ph >= 1.0) continue;
                    if (e % 2) ph = 1.0 - ph;
                    call(kinds[k], alphas[k], z0, ph, &F, &dF);
                    reference(kinds[k], alphas[k], z0, ph, &Fr, &dFr);
                    if (fabs((double)((ld)F - Fr)) > ef) { ef = fabs((double)((ld)F - Fr)); wf_z = z0; wf_p = ph; }
                    if (fabs((double)((ld)dF - dFr)) > ed) { ed = fabs((double)((ld)dF - dFr)); wd_z = z0; wd_p = ph; }
                    CHECK(fabs((double)((ld)F - Fr)) <= 1e-12 && fabs((double)((ld)dF - dFr)) <= 1e-9,
                          "%s asymptotic edge z0=%.17g phibar=%.17g F=%.17g ref=%.17Lg dF=%.17g ref=%.17Lg",
                          names[k], z0, ph, F, Fr, dF, dFr);
                }
        }
        if (full)
            printf("%-13s max |F - ref| = %.2e (z0 %.3g, phibar %.3g)   max |dF - ref| = %.2e (z0 %.3g, phibar %.3g)\n",
                   names[k], ef, wf_z, wf_p, ed, wd_z, wd_p);
    }
}

/* kappa > 0 (the asymmetric flux's steady state) against kreference: z0 from 1e-7 to 1e5
   (1 a decade, or 6 with --full) x the phibar grid, every profile; plus the continuity
   with kappa = 0 at tiny kappa */
static const double kappas[] = {1e-8, 0.3, 0.6, 0.89, 0.99, 0.9999}; /* the last: --full only */
#define NKAP 5

static int callk(int kind, double alpha, double z0, double kappa, double phibar, double *F, double *dF)
{
    segremix_params p = segremix_params_default(1.0, z0);
    if (z0 == HUGE_VAL) p = segremix_params_default(0.0, 1.0);
    p.kappa = kappa;
    return segremix_mean_flux(&p, 1.0, phibar, kind, alpha, F, dF);
}

static void test_kappa_reference(int full)
{
    int q, k, i, j, nz0 = full ? 73 : 13;
    ld mworst = 0.0L;
    for (q = 0; q < NKAP + full; q++)
        for (k = 0; k < NK - 1; k++) {
            double ef = 0.0, ed = 0.0, wf_z = 0.0, wf_p = 0.0, wd_z = 0.0, wd_p = 0.0, kap = kappas[q];
            /* LINEAR is alpha phibar + (1 - alpha) F(alpha = 0): alpha = 0.8 adds nothing but
               time outside --full */
            if (!full && alphas[k] == 0.8) continue;
            for (j = 0; j < nz0; j++) {
                /* --full: 6 a decade; else 1 a decade, shifted by 0.2 decade from kappa to
                   kappa (together 5 a decade) */
                double z0 = full ? pow(10.0, -7.0 + 12.0 * (double)j / (double)(nz0 - 1))
                                 : pow(10.0, -7.0 + (double)j + 0.2 * (double)q);
                for (i = 0; i < NPHI; i++) {
                    double F = -1.0, dF = -1.0, e1, e2;
                    ld Fr, dFr, me;
                    int rc = callk(kinds[k], alphas[k], z0, kap, phis[i], &F, &dF);
                    CHECK(rc == SEGREMIX_OK, "kappa %g %s z0=%g phibar=%g rc=%d", kap, names[k], z0, phis[i], rc);
                    kreference(kinds[k], alphas[k], z0, kap, phis[i], &Fr, &dFr, &me);
                    if (fabsl(me) > mworst) mworst = fabsl(me);
                    e1 = fabs((double)((ld)F - Fr));
                    e2 = fabs((double)((ld)dF - dFr));
                    if (!(e1 <= ef)) { ef = e1; wf_z = z0; wf_p = phis[i]; }
                    if (!(e2 <= ed)) { ed = e2; wd_z = z0; wd_p = phis[i]; }
                    CHECK(e1 <= 1e-12 && e2 <= 1e-9,
                          "kappa %g %s z0=%g phibar=%.17g F=%.17g ref=%.17Lg dF=%.17g ref=%.17Lg", kap,
                          names[k], z0, phis[i], F, Fr, dF, dFr);
                }
            }
            if (full)
                printf("kappa %-5g %-13s max |F - ref| = %.2e (z0 %.3g, phibar %.3g)   max |dF - ref| = %.2e (z0 %.3g, phibar %.3g)\n",
                       kap, names[k], ef, wf_z, wf_p, ed, wd_z, wd_p);
        }
    {
        /* LINEAR's rules against the reference where they hand over: phibar up to 1 - 1e-12
           at z0 0.01 .. 300. Below z0 = 1 the closed form (segremix__mf_linear_k), whose
           terms for kappa near 1 would cancel (T > 16) or whose dF differences the column is
           too uniform for, so that the panels take the call (an instrumented build takes both
           paths on this grid); from z0 = 1 on the one-panel rule (segremix__mf_one) */
        const double ez[] = {0.01, 0.1, 0.5, 3.0, 30.0, 100.0, 300.0};
        int e, d;
        for (q = 1; q < NKAP + full; q++)
            for (e = 0; e < 7; e++)
                for (d = 1; d <= 12; d++) {
                    double kap = kappas[q], z0 = ez[e], ph = 1.0 - pow(10.0, -(double)d), F = -1.0, dF = -1.0;
                    ld Fr, dFr, me;
                    callk(SEGREMIX_PROFILE_LINEAR, 0.3, z0, kap, ph, &F, &dF);
                    kreference(SEGREMIX_PROFILE_LINEAR, 0.3, z0, kap, ph, &Fr, &dFr, &me);
                    CHECK(fabs((double)((ld)F - Fr)) <= 1e-12 && fabs((double)((ld)dF - dFr)) <= 1e-9,
                          "kappa %g linear closed-form edge z0=%.17g phibar=%.17g F=%.17g ref=%.17Lg dF=%.17g ref=%.17Lg",
                          kap, z0, ph, F, Fr, dF, dFr);
                }
    }
    /* the reference's own quadrature keeps the mean it was bisected for */
    CHECK(mworst < 1e-11L, "kappa reference: quadrature mean off by %.3Lg", mworst);
    if (full) printf("kappa reference: max |int phi - phibar| = %.2Le (corrected to first order)\n", mworst);
}

/* kappa > 0, the layer well inside the column (segremix__mf_somm_k, Sommerfeld's series with
   the moments from V's closed-form cumulants): against kreference on both sides of each of
   its three limits, z0 (1 - kappa)^-1 <= (1 - phibar)/28 (the series), the base's logit
   x_b >= 36 and the surface's x_t <= -36 (the tails), with z0 at 0.97 .. 1.03 of each
   limit's estimate; so the rule is accurate up to its edges and hands over without a jump
   (both sides within the tolerance of the same reference). The short run takes kappa 0.3 and
   0.99 (every kappa with --full). */
static void test_kappa_somm(int full)
{
    const double ph[] = {0.05, 0.2, 0.5, 0.7, 0.9, 0.99}, fac[] = {0.97, 0.995, 1.005, 1.03};
    int q, k, i, l, f, used = 0;
    for (q = 1; q < NKAP + full; q++) {
        double kap = kappas[q], omk = 1.0 - kap, ts = -log1p(-kap);
        if (!full && q != 1 && q != 4) continue;
        for (i = 0; i < 6; i++) {
            double lim[3];
            lim[0] = (1.0 - ph[i]) * omk / 28.0;
            lim[1] = ts < 35.0 ? omk * ph[i] / (36.0 - ts) : 0.0;
            lim[2] = (1.0 - ph[i]) / (36.0 + ts);
            for (l = 0; l < 3; l++)
                for (f = 0; f < 4; f++)
                    for (k = 0; k < 2; k++) {
                        int kind = k ? SEGREMIX_PROFILE_BAGNOLD : SEGREMIX_PROFILE_LINEAR;
                        double z0 = lim[l] * fac[f], F = -1.0, dF = -1.0;
                        ld Fr, dFr, me;
                        if (!(z0 > 0.0)) continue;
                        used++;
                        CHECK(callk(kind, 0.3, z0, kap, ph[i], &F, &dF) == SEGREMIX_OK, "somm rc");
                        kreference(kind, 0.3, z0, kap, ph[i], &Fr, &dFr, &me);
                        CHECK(fabs((double)((ld)F - Fr)) <= 1e-12 && fabs((double)((ld)dF - dFr)) <= 1e-9,
                              "kappa %g %s Sommerfeld edge %d z0=%.17g phibar=%g F=%.17g ref=%.17Lg dF=%.17g ref=%.17Lg",
                              kap, k ? "bagnold" : "linear", l, z0, ph[i], F, Fr, dF, dFr);
                    }
        }
    }
    CHECK(used >= 200, "somm edges: %d points", used);
}

/* z0 not small: the single Gauss panel of segremix__mf_one, whose node count is read off a
   table of the column's length in the logit, L = (1 - kappa phibar)/z0 (kappa = 0 and > 0). On both
   sides of every step of that table (L at 0.999 and 1.001 of it: just below a step the
   smaller rule serves the longest column it is meant for), against kreference (reference
   at kappa = 0), to 1e-13 in F
   and 1e-11 in dF: ten times the errors the table was made for (1e-14, 1e-12, with two nodes
   to spare). Since stop 17 that panel is LINEAR's only; BAGNOLD's points, kept, now test the
   Gauss-Jacobi rule (segremix__mf_bag_jacobi, _k) at the old table's steps. */
static void test_single_panel(int full)
{
    static const double bag[] = {0.01, 0.2, 0.5, 1.0, 2.0, 3.0, 5.0, 6.0, 7.0, 10.0}, lin[] = {0.1, 0.5, 1.0};
    const double ph[] = {0.05, 0.3, 0.6, 0.85, 0.95, 0.999}, fac[] = {0.999, 1.001};
    double ef = 0.0, ed = 0.0;
    int q, k, e, i, f, used = 0;
    for (q = 0; q < NKAP + full; q++) {
        /* q = 0: kappa = 0, whose own code takes the panel for LINEAR and, to L = 3, BAGNOLD */
        double kap = q ? kappas[q] : 0.0;
        if (!full && q != 0 && q != 1 && q != 3 && q != 4) continue;
        for (k = 0; k < 2; k++) {
            int kind = k ? SEGREMIX_PROFILE_BAGNOLD : SEGREMIX_PROFILE_LINEAR, ne = k ? (q ? 10 : 6) : 3;
            for (e = 0; e < ne; e++)
                for (i = 0; i < 6; i++)
                    for (f = 0; f < 2; f++) {
                        double L = (k ? bag[e] : lin[e]) * fac[f], z0 = (1.0 - kap * ph[i]) / L, F = -1.0, dF = -1.0;
                        ld Fr, dFr, me;
                        used++;
                        if (q) {
                            CHECK(callk(kind, 0.3, z0, kap, ph[i], &F, &dF) == SEGREMIX_OK, "single panel rc");
                            kreference(kind, 0.3, z0, kap, ph[i], &Fr, &dFr, &me);
                        } else {
                            CHECK(call(kind, 0.3, z0, ph[i], &F, &dF) == SEGREMIX_OK, "single panel rc");
                            reference(kind, 0.3, z0, ph[i], &Fr, &dFr);
                        }
                        if (fabs((double)((ld)F - Fr)) > ef) ef = fabs((double)((ld)F - Fr));
                        if (fabs((double)((ld)dF - dFr)) > ed) ed = fabs((double)((ld)dF - dFr));
                        CHECK(fabs((double)((ld)F - Fr)) <= 1e-13 && fabs((double)((ld)dF - dFr)) <= 1e-11,
                              "kappa %g %s single panel L=%g z0=%.17g phibar=%g F=%.17g ref=%.17Lg dF=%.17g ref=%.17Lg",
                              kap, k ? "bagnold" : "linear", L, z0, ph[i], F, Fr, dF, dFr);
                    }
        }
    }
    CHECK(used >= 500, "single panel edges: %d points", used);
    if (full) printf("single panel edges: %d points, max |F - ref| = %.2e, max |dF - ref| = %.2e\n", used, ef, ed);
}

/* BAGNOLD's merged panels (stop 16), on both sides of each switch, against the references to
   1e-12 in F and 3e-11 in dF (these columns' errors before the merge, measured against the
   same references: up to 3.0e-13 and 8.0e-12, at kappa = 0.3, z0 = 0.06, and unchanged by
   it): kappa = 0, the centre c (or 1 - c) at
   0.999 and 1.001 of 4.5 z0, where the pairs start to take [0,3] as one panel; kappa > 0,
   t* = -ln(1 - kappa) at 0.999 and 1.001 of 3 and of 6, where [ts, t*] below the centre
   and then its halves become one panel, and a scan of phibar at three z0, whose side
   lengths cross the runs' 3 and 4.5. */
static double centre_c(double z0, double phibar)
{
    double a = phibar / z0, b = (1.0 - phibar) / z0;
    return phibar + z0 * (log(-expm1(-a)) - log(-expm1(-b)));
}

/* F and dF at one point against the reference of its kappa, to tf in F and td in dF; the
   largest errors seen go to ef, ed, and used counts the points */
static void ref_check(const char *what, int kind, double z0, double kap, double phibar, double tf, double td,
                      double *ef, double *ed, int *used)
{
    double F = -1.0, dF = -1.0;
    ld Fr, dFr, me;
    if (kap > 0.0) {
        CHECK(callk(kind, 0.3, z0, kap, phibar, &F, &dF) == SEGREMIX_OK, "%s rc", what);
        kreference(kind, 0.3, z0, kap, phibar, &Fr, &dFr, &me);
    } else {
        CHECK(call(kind, 0.3, z0, phibar, &F, &dF) == SEGREMIX_OK, "%s rc", what);
        reference(kind, 0.3, z0, phibar, &Fr, &dFr);
    }
    (*used)++;
    if (fabs((double)((ld)F - Fr)) > *ef) *ef = fabs((double)((ld)F - Fr));
    if (fabs((double)((ld)dF - dFr)) > *ed) *ed = fabs((double)((ld)dF - dFr));
    CHECK(fabs((double)((ld)F - Fr)) <= tf && fabs((double)((ld)dF - dFr)) <= td,
          "kappa %g %s z0=%.17g phibar=%.17g F=%.17g ref=%.17Lg dF=%.17g ref=%.17Lg",
          kap, what, z0, phibar, F, Fr, dF, dFr);
}

static void merged_check(int kind, double z0, double kap, double phibar, double *ef, double *ed, int *used)
{
    ref_check("merged panels", kind, z0, kap, phibar, 1e-12, 3e-11, ef, ed, used);
}

static void test_merged_panels(int full)
{
    const double z0s[] = {0.005, 0.02, 0.06}, fac[] = {0.999, 1.001}, tst[] = {3.0, 6.0};
    const double kscan[] = {0.3, 0.9, 0.99};
    double ef = 0.0, ed = 0.0;
    int i, f, side, j, q, used = 0, np = full ? 400 : 60;
    for (i = 0; i < 3; i++)
        for (f = 0; f < 2; f++)
            for (side = 0; side < 2; side++) {
                /* the phibar whose c (side 0) or 1 - c (side 1) is 4.5 z0 fac: bisection */
                double lo = 0.0, hi = 1.0, want = 4.5 * z0s[i] * fac[f], m = 0.5;
                for (j = 0; j < 80; j++) {
                    double v;
                    m = 0.5 * (lo + hi);
                    v = side ? 1.0 - centre_c(z0s[i], m) : centre_c(z0s[i], m);
                    if ((v < want) != (side != 0)) lo = m;
                    else hi = m;
                }
                merged_check(SEGREMIX_PROFILE_BAGNOLD, z0s[i], 0.0, m, &ef, &ed, &used);
            }
    for (q = 0; q < 2; q++)
        for (f = 0; f < 2; f++)
            for (i = 0; i < 3; i++)
                for (j = 1; j < 20; j++) {
                    double kap = -expm1(-tst[q] * fac[f]);
                    merged_check(SEGREMIX_PROFILE_BAGNOLD, z0s[i], kap, j / 20.0, &ef, &ed, &used);
                }
    for (q = 0; q < 3; q++)
        for (i = 0; i < 3; i++)
            for (j = 1; j < np; j++)
                merged_check(SEGREMIX_PROFILE_BAGNOLD, z0s[i], kscan[q], (double)j / np, &ef, &ed, &used);
    if (full) printf("merged panels: %d points, max |F - ref| = %.2e, max |dF - ref| = %.2e\n", used, ef, ed);
}

/* BAGNOLD, kappa = 0, in one variable (stop 17), against the references to 2e-13 in F and
   1e-11 in dF (the columns' largest errors before, with the panels: 3.8e-13 and 5.5e-12):
   the Gauss-Jacobi rule over the column (z0 >= 0.1); below that, the Fermi-Dirac form where
   the base is X = c/z0 >= 4.5 below the centre, and elsewhere the side above the centre in
   closed form. On both sides (0.999 and 1.001) of: X = 4.5 at five z0; z0 = 0.1 and 1/12
   (where S(L) changes piece); every piece of mu = (1 - c)/z0 (0, 2, 5, 10, 18, 32) in the
   Fermi-Dirac form (z0 0.004, 0.02) and in the closed-form side (z0 0.03, 0.06, 0.09); the
   points where the number of tail terms changes, X = 39/(K + 1); phibar up to 1 - 1e-15,
   where mu << 0; and the L = 1/z0 up to which each Gauss-Jacobi rule serves, phibar 1e-300
   to 1 - 1e-12, and with kappa = 0.3, 0.9, 0.99 (L = (1 - kappa phibar)/z0; against the
   kappa reference, to merged_check's 1e-12 and 3e-11). */
static double phibar_at(double z0, int upper, double want)
{
    /* the phibar whose X = c/z0 (upper = 0) or mu = (1 - c)/z0 (upper = 1) is want */
    double lo = 1e-300, hi = 1.0 - 1e-16, m = 0.5;
    int j;
    for (j = 0; j < 200; j++) {
        double v;
        m = 0.5 * (lo + hi);
        v = upper ? (1.0 - centre_c(z0, m)) / z0 : centre_c(z0, m) / z0;
        if ((v < want) != (upper != 0)) lo = m;
        else hi = m;
    }
    return m;
}

static void fd_check(double z0, double phibar, double *ef, double *ed, int *used)
{
    if (!(phibar > 0.0 && phibar < 1.0)) return;
    ref_check("bagnold one variable", SEGREMIX_PROFILE_BAGNOLD, z0, 0.0, phibar, 2e-13, 1e-11, ef, ed, used);
}

static void test_bagnold_fd(int full)
{
    const double fac[] = {0.999, 1.001}, xz[] = {0.002, 0.01, 0.04, 0.06, 0.09};
    const double mub[] = {1e-3, 2.0, 5.0, 10.0, 18.0, 32.0}, fdz[] = {0.004, 0.02}, upz[] = {0.03, 0.06, 0.09};
    const double gjl[] = {1.5, 3.0, 4.0, 6.0, 8.0, 9.0, 10.0};
    double ef = 0.0, ed = 0.0;
    int i, f, j, used = 0, np = full ? 400 : 40;
    for (i = 0; i < 5; i++)
        for (f = 0; f < 2; f++) fd_check(xz[i], phibar_at(xz[i], 0, 4.5 * fac[f]), &ef, &ed, &used);
    for (i = 10; i <= 12; i += 2) /* z0 = 0.1, the switch to the rule, and 1/12, where S(L) changes piece */
        for (f = 0; f < 2; f++)
            for (j = 1; j < np; j++) fd_check(fac[f] / i, (double)j / np, &ef, &ed, &used);
    for (i = 0; i < 2; i++)
        for (j = 0; j < 6; j++)
            for (f = 0; f < 2; f++) {
                fd_check(fdz[i], phibar_at(fdz[i], 1, mub[j] * fac[f]), &ef, &ed, &used);
                fd_check(fdz[i], phibar_at(fdz[i], 1, -mub[j] * fac[f]), &ef, &ed, &used);
            }
    for (i = 0; i < 3; i++)
        for (j = 0; j < 6; j++)
            for (f = 0; f < 2; f++) fd_check(upz[i], phibar_at(upz[i], 1, mub[j] * fac[f]), &ef, &ed, &used);
    for (j = 1; j <= 12; j++)
        for (f = 0; f < 2; f++)
            for (i = 0; i < 2; i++) fd_check(fdz[i], phibar_at(fdz[i], 0, 39.0 / (j + 1) * fac[f]), &ef, &ed, &used);
    for (i = 0; i < 5; i++)
        for (j = 1; j <= 15; j++) fd_check(xz[i], 1.0 - pow(10.0, -j), &ef, &ed, &used);
    for (i = 0; i < 7; i++) /* the Gauss-Jacobi rules' L (L = 10: also z0 = 0.1, the switch) */
        for (f = 0; f < 2; f++) {
            double z0 = 1.0 / (gjl[i] * fac[f]);
            for (j = 1; j < np; j++) fd_check(z0, (double)j / np, &ef, &ed, &used);
            fd_check(z0, 1e-300, &ef, &ed, &used);
            fd_check(z0, 1e-12, &ef, &ed, &used);
            fd_check(z0, 1.0 - 1e-12, &ef, &ed, &used);
        }
    CHECK(used == 259 + 18 * (np - 1), "bagnold one variable: %d points", used);
    { /* kappa > 0: the same rules in segremix__mf_kappa's logit, L = (1 - kappa phibar)/z0 */
        const double kk[] = {0.3, 0.9, 0.99};
        double ek = 0.0, edk = 0.0;
        int q, uk = 0;
        for (q = 0; q < 3; q++)
            for (i = 0; i < 7; i++)
                for (f = 0; f < 2; f++)
                    for (j = 1; j < 10; j++) {
                        double ph = (double)j / 10.0;
                        merged_check(SEGREMIX_PROFILE_BAGNOLD, (1.0 - kk[q] * ph) / (gjl[i] * fac[f]), kk[q], ph,
                                     &ek, &edk, &uk);
                    }
        if (full) printf("bagnold rule, kappa > 0: %d points, max |F - ref| = %.2e, max |dF - ref| = %.2e\n", uk, ek, edk);
    }
    if (full) printf("bagnold one variable: %d points, max |F - ref| = %.2e, max |dF - ref| = %.2e\n", used, ef, ed);
}

/* Near the base, where u/ubar -> 0: dF >= 0 and G(phibar) <= F <= phibar for phibar down to
   1e-300 and z0 far below it (Sommerfeld's forms, kappa = 0 and > 0). BAGNOLD's g was
   (5/3)(1 - y sqrt(y)), y = 1 - phibar, which loses all of g below phibar ~ 1e-16: dF came
   out -8e-110 at phibar = 1e-17, kappa = 0.5, z0 = 1.4e-55 (tests/fuzz/fuzz_meanflux.c). */
static void test_tiny_phibar(void)
{
    const double ph[] = {1e-300, 1e-100, 1e-30, 1e-17, 1e-14, 1e-10, 1e-6};
    const double z0s[] = {1e-250, 1e-120, 1e-55, 1e-33, 1e-20, 1e-12, 1e-9};
    const double kaps[] = {0.0, 0.3, 0.5, 0.99};
    int i, j, q, k;
    for (q = 0; q < 4; q++)
        for (k = 0; k < 2; k++)
            for (i = 0; i < 7; i++)
                for (j = 0; j < 7; j++) {
                    int kind = k ? SEGREMIX_PROFILE_BAGNOLD : SEGREMIX_PROFILE_LINEAR;
                    double F = -1.0, dF = -1.0, p = ph[i], y = 1.0 - p, lo;
                    lo = k ? (5.0 / 3.0) * p - (2.0 / 3.0) * (1.0 - y * y * sqrt(y)) : 0.3 * p + 0.7 * p * p;
                    CHECK(callk(kind, 0.3, z0s[j], kaps[q], p, &F, &dF) == SEGREMIX_OK && dF >= 0.0 &&
                              F >= lo - 1e-15 && F <= p + 1e-15,
                          "tiny phibar: kappa %g %s z0=%g phibar=%g F=%.17g dF=%.17g", kaps[q],
                          k ? "bagnold" : "linear", z0s[j], p, F, dF);
                }
    /* phibar a few z0 (the layer at the base; BAGNOLD's Fermi-Dirac form and the closed-form
       side above the centre): dF came out -3.7e-16 at z0 = 1.4e-20, phibar = 7.8 z0, and F NaN
       at z0 = 4.5e-147, phibar = 22 z0 (0 times Inf), both found by tests/fuzz/fuzz_meanflux.c */
    {
        const double mul[] = {0.5, 2.0, 4.4, 4.6, 7.8, 22.0, 40.0};
        const double zt[] = {1e-300, 4.5e-147, 1e-55, 1.4e-20, 1e-9, 1e-4};
        for (k = 0; k < 2; k++)
            for (i = 0; i < 7; i++)
                for (j = 0; j < 6; j++) {
                    int kind = k ? SEGREMIX_PROFILE_BAGNOLD : SEGREMIX_PROFILE_LINEAR;
                    double F = -1.0, dF = -1.0, p = mul[i] * zt[j];
                    CHECK(call(kind, 0.3, zt[j], p, &F, &dF) == SEGREMIX_OK && dF >= 0.0 && dF < 2.0 &&
                              F >= 0.0 && F <= p + 1e-15,
                          "phibar of a few z0: %s z0=%g phibar=%g F=%.17g dF=%.17g",
                          k ? "bagnold" : "linear", zt[j], p, F, dF);
                }
    }
}

/* kappa > 0: the limits (S = 0, z0 -> Inf, D = 0 and z0 -> 0 as for kappa = 0, phibar 0
   and 1), dF against a central difference of kreference, F non-decreasing in phibar,
   tiny kappa continuous with kappa = 0, and kappa outside [0, 1) refused */
static void test_kappa_more(void)
{
    int q, k, i, j;
    for (q = 0; q < NKAP; q++)
        for (k = 0; k < NK; k++) {
            double kap = kappas[q], al = alphas[k];
            for (i = 0; i < NPHI; i++) {
                double ph = phis[i], F = -1.0, dF = -1.0, Fs = -2.0, dFs = -2.0;
                segremix_params p0 = segremix_params_default(0.0, 0.3), pd = segremix_params_default(2.0, 0.0),
                                pd0 = pd;
                p0.kappa = pd.kappa = kap;
                CHECK(segremix_mean_flux(&p0, 1.0, ph, kinds[k], al, &F, &dF) == SEGREMIX_OK && F == ph && dF == 1.0,
                      "kappa %g %s S=0 phibar=%g F=%.17g dF=%g", kap, names[k], ph, F, dF);
                CHECK(callk(kinds[k], al, 1e300, kap, ph, &F, &dF) == SEGREMIX_OK && fabs(F - ph) <= 1e-15,
                      "kappa %g %s z0=1e300 phibar=%g F=%.17g", kap, names[k], ph, F);
                /* D = 0: the sharp state, the same as kappa = 0 bit for bit */
                segremix_mean_flux(&pd, 1.0, ph, kinds[k], al, &F, &dF);
                segremix_mean_flux(&pd0, 1.0, ph, kinds[k], al, &Fs, &dFs);
                CHECK(F == Fs && dF == dFs, "kappa %g %s D=0 phibar=%g F=%.17g kappa=0 %.17g", kap, names[k], ph, F, Fs);
                if (ph > 0.01 && ph < 0.99) {
                    double Fe = -2.0;
                    callk(kinds[k], al, 1e-9, kap, ph, &Fe, NULL);
                    CHECK(fabs(Fe - Fs) <= 1e-15, "kappa %g %s z0=1e-9 phibar=%g F=%.17g sharp %.17g", kap, names[k],
                          ph, Fe, Fs);
                }
            }
            {
                const double z0s[] = {0.0, 1e-7, 1e-3, 0.1, 1.0, 10.0, 1e5, 1e16, HUGE_VAL};
                for (j = 0; j < 9; j++) {
                    double F0 = -1.0, F1 = -1.0, d0 = -1.0, d1 = -1.0;
                    callk(kinds[k], al, z0s[j], kap, 0.0, &F0, &d0);
                    callk(kinds[k], al, z0s[j], kap, 1.0, &F1, &d1);
                    CHECK(F0 == 0.0 && F1 == 1.0 && d0 >= 0.0 && d1 >= 0.0 && d0 <= 2.0 && d1 <= 2.0,
                          "kappa %g %s z0=%g F(0)=%g F(1)=%g dF %g %g", kap, names[k], z0s[j], F0, F1, d0, d1);
                }
            }
        }
    /* dF is dF/dphibar: central differences of the reference (step 1e-5) */
    for (q = 1; q < NKAP; q++)
        for (k = 0; k < NK - 1; k++) {
            const double z0s[] = {1e-3, 0.02, 0.1, 0.5, 3.0};
            const double pts[] = {0.03, 0.2, 0.5, 0.77, 0.97};
            if (alphas[k] == 0.8) continue; /* as above */
            for (j = 0; j < 5; j++)
                for (i = (j + q) % 2; i < 5; i += 2) {
                    ld Fp, Fm, dd, me;
                    double F = -1.0, dF = -1.0, hs = 1e-5, cd;
                    callk(kinds[k], alphas[k], z0s[j], kappas[q], pts[i], &F, &dF);
                    kreference(kinds[k], alphas[k], z0s[j], kappas[q], pts[i] + hs, &Fp, &dd, &me);
                    kreference(kinds[k], alphas[k], z0s[j], kappas[q], pts[i] - hs, &Fm, &dd, &me);
                    cd = (double)((Fp - Fm) / (2.0L * (ld)hs));
                    CHECK(fabs(dF - cd) <= 1e-7 * (z0s[j] < 0.01 ? 10.0 : 1.0),
                          "kappa %g %s z0=%g phibar=%g dF=%.12g central difference %.12g", kappas[q], names[k],
                          z0s[j], pts[i], dF, cd);
                }
        }
    /* non-decreasing in phibar, dF >= 0 */
    for (q = 1; q < NKAP; q += 2)
        for (k = 0; k < NK - 1; k++) {
            const double z0s[] = {1e-6, 1e-3, 0.01, 0.05, 0.2, 1.0, 10.0, 1e6};
            for (j = 0; j < 8; j++) {
                double prev = -1.0;
                int bad = 0;
                for (i = 0; i <= 2000; i++) {
                    double F = -1.0, dF = -1.0;
                    callk(kinds[k], alphas[k], z0s[j], kappas[q], (double)i / 2000.0, &F, &dF);
                    if (F < prev || !(dF >= 0.0)) bad++;
                    prev = F;
                }
                CHECK(bad == 0, "kappa %g %s z0=%g: F decreases or dF < 0 at %d of 2001 points", kappas[q], names[k],
                      z0s[j], bad);
            }
        }
    /* tiny kappa: continuous with kappa = 0 (both paths within their errors of the truth) */
    for (k = 0; k < NK; k++)
        for (j = 0; j < 25; j++) {
            double z0 = pow(10.0, -7.0 + 0.5 * (double)j);
            for (i = 0; i < NPHI; i++) {
                double F0 = -1.0, d0 = -1.0, F1 = -2.0, d1 = -2.0;
                callk(kinds[k], alphas[k], z0, 0.0, phis[i], &F0, &d0);
                callk(kinds[k], alphas[k], z0, 1e-300, phis[i], &F1, &d1);
                CHECK(fabs(F1 - F0) <= 1e-12 && fabs(d1 - d0) <= 1e-10,
                      "kappa 1e-300 %s z0=%g phibar=%g F=%.17g kappa=0 %.17g dF=%.17g %.17g", names[k], z0, phis[i],
                      F1, F0, d1, d0);
            }
        }
    {
        /* kappa outside [0, 1) or not finite: SEGREMIX_ERR_PARAMS, F and dF untouched */
        double bad[5], F = 7.25, dF = -3.5, F0 = 7.25, dF0 = -3.5;
        bad[0] = -1e-300, bad[1] = 1.0, bad[2] = 1.5, bad[3] = HUGE_VAL, bad[4] = sqrt(-1.0 + 0.0 * F);
        for (i = 0; i < 5; i++) {
            segremix_params p = segremix_params_default(1.0, 0.1);
            int rc;
            p.kappa = bad[i];
            rc = segremix_mean_flux(&p, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.5, &F, &dF);
            CHECK(rc == SEGREMIX_ERR_PARAMS && memcmp(&F, &F0, sizeof F) == 0 && memcmp(&dF, &dF0, sizeof dF) == 0,
                  "kappa %g: rc=%d, outputs %s", bad[i], rc, memcmp(&F, &F0, sizeof F) ? "written" : "untouched");
        }
    }
}

/* The exact limits: PLUG, S = 0, z0 -> Inf, D = 0 (Gray & Kokelaar for LINEAR), phibar 0 and 1;
   and dF against a central difference of the long-double reference. */
static void test_limits(void)
{
    int k, i;
    for (k = 0; k < NK; k++) {
        for (i = 0; i < NPHI; i++) {
            double ph = phis[i], F = -1.0, dF = -1.0, al = alphas[k];
            segremix_params p0 = segremix_params_default(0.0, 0.3), pd = segremix_params_default(2.0, 0.0);
            CHECK(segremix_mean_flux(&p0, 1.0, ph, kinds[k], al, &F, &dF) == SEGREMIX_OK && F == ph && dF == 1.0,
                  "%s S=0 phibar=%g F=%.17g dF=%g", names[k], ph, F, dF);
            CHECK(call(kinds[k], al, 1e300, ph, &F, &dF) == SEGREMIX_OK && fabs(F - ph) <= 1e-15,
                  "%s z0=1e300 phibar=%g F=%.17g", names[k], ph, F);
            CHECK(segremix_mean_flux(&pd, 1.0, ph, kinds[k], al, &F, &dF) == SEGREMIX_OK, "D=0");
            if (kinds[k] == SEGREMIX_PROFILE_LINEAR) {
                double gk = ph - (1.0 - al) * ph * (1.0 - ph);
                CHECK(fabs(F - gk) <= 1e-15 && fabs(dF - (al + 2.0 * (1.0 - al) * ph)) <= 1e-15,
                      "%s D=0 phibar=%g F=%.17g Gray-Kokelaar %.17g dF=%.17g", names[k], ph, F, gk, dF);
            } else if (kinds[k] == SEGREMIX_PROFILE_BAGNOLD) {
                double y = 1.0 - ph, G = (5.0 / 3.0) * ph - (2.0 / 3.0) * (1.0 - y * y * sqrt(y));
                CHECK(fabs(F - G) <= 1e-15, "bagnold D=0 phibar=%g F=%.17g sharp %.17g", ph, F, G);
            } else {
                CHECK(F == ph && dF == 1.0, "plug D=0");
            }
            /* very small z0 approaches the sharp state: F - G(phibar) = O(z0^2) inside */
            if (ph > 0.01 && ph < 0.99) {
                double Fs = -1.0, Fe = -2.0;
                segremix_mean_flux(&pd, 1.0, ph, kinds[k], al, &Fs, NULL);
                call(kinds[k], al, 1e-9, ph, &Fe, NULL);
                CHECK(fabs(Fe - Fs) <= 1e-15, "%s z0=1e-9 phibar=%g F=%.17g sharp %.17g", names[k], ph, Fe, Fs);
            }
        }
        {
            double F0 = -1.0, F1 = -1.0, z0s[] = {0.0, 1e-3, 0.1, 1.0, 10.0, 1e5, HUGE_VAL};
            int j;
            for (j = 0; j < 7; j++) {
                call(kinds[k], alphas[k], z0s[j], 0.0, &F0, NULL);
                call(kinds[k], alphas[k], z0s[j], 1.0, &F1, NULL);
                CHECK(F0 == 0.0 && F1 == 1.0, "%s z0=%g F(0)=%g F(1)=%g", names[k], z0s[j], F0, F1);
            }
        }
    }
    /* dF is dF/dphibar: central differences of the reference (step 1e-5; error ~1e-10) */
    for (k = 0; k < NK - 1; k++) {
        const double z0s[] = {1e-3, 0.02, 0.1, 0.5, 3.0};
        const double pts[] = {0.03, 0.2, 0.5, 0.77, 0.97};
        int j;
        for (j = 0; j < 5; j++)
            for (i = 0; i < 5; i++) {
                ld Fp, Fm, dd;
                double F = -1.0, dF = -1.0, hs = 1e-5;
                call(kinds[k], alphas[k], z0s[j], pts[i], &F, &dF);
                reference(kinds[k], alphas[k], z0s[j], pts[i] + hs, &Fp, &dd);
                reference(kinds[k], alphas[k], z0s[j], pts[i] - hs, &Fm, &dd);
                CHECK(fabs(dF - (double)((Fp - Fm) / (2.0L * (ld)hs))) <= 1e-7 * (z0s[j] < 0.01 ? 10.0 : 1.0),
                      "%s z0=%g phibar=%g dF=%.12g central difference %.12g", names[k], z0s[j], pts[i], dF,
                      (double)((Fp - Fm) / (2.0L * (ld)hs)));
            }
    }
}

/* F is non-decreasing in phibar (the flux of fines grows with their amount), dF >= 0 */
static void test_monotone(void)
{
    int k, j, i;
    const double z0s[] = {0.0, 1e-6, 1e-3, 0.01, 0.05, 0.2, 1.0, 10.0, 1e6, HUGE_VAL};
    for (k = 0; k < NK; k++)
        for (j = 0; j < 10; j++) {
            double prev = -1.0;
            int bad = 0;
            for (i = 0; i <= 2000; i++) {
                double F = -1.0, dF = -1.0;
                call(kinds[k], alphas[k], z0s[j], (double)i / 2000.0, &F, &dF);
                if (F < prev || !(dF >= 0.0)) bad++;
                prev = F;
            }
            CHECK(bad == 0, "%s z0=%g: F decreases or dF < 0 at %d of 2001 points", names[k], z0s[j], bad);
        }
}

/* Bad input: a negative code and F, dF untouched (memcmp) */
static void test_bad(void)
{
    segremix_params p = segremix_params_default(1.0, 0.1), q;
    double F = 7.25, dF = -3.5, F0 = 7.25, dF0 = -3.5, nan = sqrt(-1.0 + 0.0 * F);
    struct { double S, D, h, phi; int kind; double alpha; int code; } c[] = {
        {1.0, 0.1, 1.0, -0.1, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_PHI},
        {1.0, 0.1, 1.0, 1.5, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_PHI},
        {1.0, 0.1, 1.0, 0.0, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_PHI},  /* NaN below */
        {1.0, 0.1, -1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_DEPTH},
        {1.0, 0.1, HUGE_VAL, 0.5, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_DEPTH},
        {1.0, 0.1, 0.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_DEPTH},  /* NaN h */
        {-1.0, 0.1, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_PARAMS},
        {1.0, -0.1, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_PARAMS},
        {HUGE_VAL, 0.1, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_PARAMS},
        {1.0, HUGE_VAL, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.5, SEGREMIX_ERR_PARAMS},
        {1.0, 0.1, 1.0, 0.5, 3, 0.5, SEGREMIX_ERR_PARAMS},
        {1.0, 0.1, 1.0, 0.5, -1, 0.5, SEGREMIX_ERR_PARAMS},
        {1.0, 0.1, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, -0.01, SEGREMIX_ERR_PARAMS},
        {1.0, 0.1, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 1.01, SEGREMIX_ERR_PARAMS},
        {1.0, 0.1, 1.0, 0.5, SEGREMIX_PROFILE_LINEAR, 0.0, SEGREMIX_ERR_PARAMS}  /* NaN alpha */
    };
    int i, n = (int)(sizeof c / sizeof c[0]);
    c[2].phi = nan;
    c[5].h = nan;
    c[14].alpha = nan;
    for (i = 0; i < n; i++) {
        int rc;
        q = segremix_params_default(c[i].S, c[i].D);
        rc = segremix_mean_flux(&q, c[i].h, c[i].phi, c[i].kind, c[i].alpha, &F, &dF);
        CHECK(rc == c[i].code && memcmp(&F, &F0, sizeof F) == 0 && memcmp(&dF, &dF0, sizeof dF) == 0,
              "bad input %d: rc=%d (want %d), outputs %s", i, rc, c[i].code,
              memcmp(&F, &F0, sizeof F) || memcmp(&dF, &dF0, sizeof dF) ? "written" : "untouched");
    }
    q = segremix_params_default(nan, 0.1);
    CHECK(segremix_mean_flux(&q, 1.0, 0.5, 0, 0.0, &F, &dF) == SEGREMIX_ERR_PARAMS && F == F0, "NaN S");
    CHECK(segremix_mean_flux(NULL, 1.0, 0.5, 0, 0.0, &F, &dF) == SEGREMIX_ERR_NULL && F == F0, "NULL p");
    CHECK(segremix_mean_flux(&p, 1.0, 0.5, 0, 0.0, NULL, &dF) == SEGREMIX_ERR_NULL && dF == dF0, "NULL F");
    /* alpha is ignored by PLUG and BAGNOLD; phibar within SEGREMIX_PHI_TOL is taken as 0 or 1 */
    CHECK(segremix_mean_flux(&p, 1.0, 0.5, SEGREMIX_PROFILE_BAGNOLD, nan, &F, NULL) == SEGREMIX_OK, "alpha ignored");
    CHECK(segremix_mean_flux(&p, 1.0, -1e-12, SEGREMIX_PROFILE_LINEAR, 0.5, &F, &dF) == SEGREMIX_OK && F == 0.0,
          "phibar -1e-12 taken as 0");
    CHECK(segremix_mean_flux(&p, 0.0, 0.4, SEGREMIX_PROFILE_LINEAR, 0.5, &F, &dF) == SEGREMIX_OK && F == 0.4,
          "h = 0: uniform");
}

/* F depends on h only through z0 = D/(S h) */
static void test_scaling(void)
{
    segremix_params a = segremix_params_default(2.0, 0.05), b = segremix_params_default(0.5, 0.05);
    double Fa = -1.0, Fb = -2.0, da = -1.0, db = -2.0;
    segremix_mean_flux(&a, 0.5, 0.37, SEGREMIX_PROFILE_BAGNOLD, 0.0, &Fa, &da); /* z0 = 0.05 */
    segremix_mean_flux(&b, 2.0, 0.37, SEGREMIX_PROFILE_BAGNOLD, 0.0, &Fb, &db); /* z0 = 0.05 */
    CHECK(Fa == Fb && da == db, "z0 alone: %.17g %.17g", Fa, Fb);
}

/* Random points between the grids above (a fixed seed): kappa with 1 - kappa log-uniform in
   [1e-4, 1] (a fifth at kappa = 0), z0 log-uniform in [1e-7, 1e5], phibar uniform or within
   1e-12 .. 1 of 0 or 1, LINEAR with a random alpha (and a quarter BAGNOLD), against the
   references; 600 points (--full: 6000) */
static void test_random_points(int full)
{
    unsigned long s = 20261215UL;
    int i, n = full ? 6000 : 600;
    double ef = 0.0, ed = 0.0;
    for (i = 0; i < n; i++) {
        double u[6], kap, z0, ph, al, F = -1.0, dF = -1.0;
        int j, kind;
        ld Fr, dFr, me;
        for (j = 0; j < 6; j++) {
            s = s * 6364136223846793005UL + 1442695040888963407UL;
            u[j] = ((double)((s >> 11) & 0xFFFFFFFFFFFFFUL) + 0.5) / 4503599627370496.0;
        }
        kap = u[0] < 0.2 ? 0.0 : 1.0 - pow(10.0, -4.0 * u[1]);
        z0 = pow(10.0, -7.0 + 12.0 * u[2]);
        ph = u[3] < 0.7 ? u[4] : (u[3] < 0.85 ? pow(10.0, -12.0 * u[4]) : 1.0 - pow(10.0, -12.0 * u[4]));
        kind = u[5] < 0.25 ? SEGREMIX_PROFILE_BAGNOLD : SEGREMIX_PROFILE_LINEAR;
        al = u[1];
        if (kap == 0.0) {
            segremix_params p = segremix_params_default(1.0, z0);
            CHECK(segremix_mean_flux(&p, 1.0, ph, kind, al, &F, &dF) == SEGREMIX_OK, "random point %d", i);
            reference(kind, al, z0, ph, &Fr, &dFr);
        } else {
            CHECK(callk(kind, al, z0, kap, ph, &F, &dF) == SEGREMIX_OK, "random point %d", i);
            kreference(kind, al, z0, kap, ph, &Fr, &dFr, &me);
        }
        if (fabs((double)((ld)F - Fr)) > ef) ef = fabs((double)((ld)F - Fr));
        if (fabs((double)((ld)dF - dFr)) > ed) ed = fabs((double)((ld)dF - dFr));
        CHECK(fabs((double)((ld)F - Fr)) <= 1e-12 && fabs((double)((ld)dF - dFr)) <= 1e-9,
              "random point kind %d alpha %.17g kappa %.17g z0 %.17g phibar %.17g: F %.17g ref %.17Lg dF %.17g ref %.17Lg",
              kind, al, kap, z0, ph, F, Fr, dF, dFr);
    }
    if (full) printf("random points: %d, max |F - ref| = %.2e, max |dF - ref| = %.2e\n", n, ef, ed);
}

/* F non-decreasing in phibar at random points (a fixed seed), compared with its value at
   phibar (1 + 1e-7) (or 1 - that of 1 - phibar), and dF >= 0: z0 1e-12 .. 1e10, kappa 0, uniform
   or 1 - 10^-(0..15), phibar uniform or within 1e-15 .. 1 of 0 or 1, LINEAR with a random alpha
   and BAGNOLD; half the points in the corner kappa > 1 - 1e-10, z0 1e-9 .. 1e-6, phibar within
   1e-6 .. 1e-12 of 1, where LINEAR's closed form once moved F by 1e-13 against phibar (T <= 64,
   the bound now 16). The tolerance, 3e-14, is twice the largest error of LINEAR's F in
   test_kappa_reference's grid (and 30 times below the 1e-12 aimed for). 20000 points (--full: 2e5). */
static void test_random_monotone(int full)
{
    unsigned long s = 1215UL;
    int i, n = full ? 200000 : 20000, bad = 0;
    for (i = 0; i < n; i++) {
        double u[6], kap, z0, ph, al, F = -1.0, dF = -1.0, F2 = -1.0, dF2 = -1.0, d;
        int j, kind;
        for (j = 0; j < 6; j++) {
            s = s * 6364136223846793005UL + 1442695040888963407UL;
            u[j] = ((double)((s >> 11) & 0xFFFFFFFFFFFFFUL) + 0.5) / 4503599627370496.0;
        }
        if (i % 2) {
            kap = 1.0 - pow(10.0, -10.0 - 5.0 * u[0]);
            z0 = pow(10.0, -9.0 + 3.0 * u[1]);
            ph = 1.0 - pow(10.0, -6.0 - 6.0 * u[2]);
        } else {
            kap = u[0] < 0.25 ? 0.0 : (u[0] < 0.5 ? u[1] : 1.0 - pow(10.0, -15.0 * u[1]));
            z0 = pow(10.0, -12.0 + 22.0 * u[2]);
            ph = u[3] < 0.5 ? u[4] : (u[3] < 0.75 ? pow(10.0, -15.0 * u[4]) : 1.0 - pow(10.0, -15.0 * u[4]));
        }
        kind = u[5] < 0.3 ? SEGREMIX_PROFILE_BAGNOLD : SEGREMIX_PROFILE_LINEAR;
        al = u[5];
        if (ph >= 1.0) ph = 0.5;
        d = 1e-7 * (ph < 0.5 ? ph : 1.0 - ph);
        if (!(d > 1e-300)) continue;
        if (callk(kind, al, z0, kap, ph, &F, &dF) != SEGREMIX_OK ||
            callk(kind, al, z0, kap, ph + d, &F2, &dF2) != SEGREMIX_OK) {
            bad++;
            continue;
        }
        CHECK(F2 >= F - 3e-14 && dF >= 0.0 && dF2 >= 0.0,
              "monotone: kind %d alpha %.17g kappa %.17g z0 %.17g phibar %.17g: F %.17g, at +%.3g %.17g (dF %.17g)",
              kind, al, kap, z0, ph, F, d, F2, dF);
    }
    CHECK(bad == 0, "monotone: %d calls refused", bad);
}

int main(int argc, char **argv)
{
    int full = argc > 1 && strcmp(argv[1], "--full") == 0;
    test_init(argc, argv);
    ref_nodes();
    test_reference(full);
    test_kappa_reference(full);
    test_kappa_somm(full);
    test_single_panel(full);
    test_merged_panels(full);
    test_bagnold_fd(full);
    test_tiny_phibar();
    test_kappa_more();
    test_random_points(full);
    test_random_monotone(full);
    test_limits();
    test_monotone();
    test_bad();
    test_scaling();
    return test_summary(argv[0]);
}
