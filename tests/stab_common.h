/* tests/stab_common.h - shared helpers of the stiff/extreme suite (issue 4).
 *
 * Independent references and invariant measures used by test_extreme.c,
 * test_badinput.c, check_stability.c and the fuzz harness. Nothing here
 * calls into the library except through its public API, and nothing here
 * copies the library's formulas: the references are derived separately
 *   - backward-Euler pure diffusion: the discrete cosine (DCT-II) modes of the
 *     Neumann Laplacian, each multiplied by 1/(1 + D dt mu_m) per step,
 *   - pure segregation: explicit Godunov fluxes of f = S(phi^2 - phi), written
 *     out here from the convex-flux formula,
 *   - steady state (3.4): the logistic form from docs ERRATA, integrated in
 *     long double (closed form for sharp cells, Gauss-Legendre otherwise).
 * All helpers are static inline so a unit that uses only some of them
 * compiles warning-free. Valid C99 and C++11. */
#ifndef SEGREMIX_STAB_COMMON_H
#define SEGREMIX_STAB_COMMON_H
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define STAB_EPS DBL_EPSILON
#define STAB_PI 3.14159265358979323846264338327950288L

/* ---- small array helpers ---- */
static inline double *stab_alloc(size_t n)
{
    double *p = (double *)malloc((n ? n : 1) * sizeof(double));
    if (!p) abort();
    return p;
}

/* Sum of the cell values (mass divided by the layer thickness): Neumaier-compensated in
 * long double, so the measurement stays far below the library's round-off even where
 * long double is double (valgrind computes x87 long double in 64 bits). */
static inline long double stab_sum(const double *phi, int nz)
{
    long double s = 0.0L, c = 0.0L;
    int k;
    for (k = 0; k < nz; k++) {
        long double x = (long double)phi[k], t = s + x;
        c += fabsl(s) >= fabsl(x) ? (s - t) + x : (x - t) + s;
        s = t;
    }
    return s + c;
}

static inline int stab_in_unit(const double *phi, int nz)
{
    int k;
    for (k = 0; k < nz; k++)
        if (!(phi[k] >= 0.0 && phi[k] <= 1.0)) return 0;
    return 1;
}

static inline int stab_count_subnormal(const double *phi, int nz)
{
    int k, c = 0;
    for (k = 0; k < nz; k++)
        if (fpclassify(phi[k]) == FP_SUBNORMAL) c++;
    return c;
}

/* phi -> 1 - phi with the column flipped (k -> nz-1-k). */
static inline void stab_flip_phi(const double *phi, double *out, int nz)
{
    int k;
    for (k = 0; k < nz; k++) out[k] = 1.0 - phi[nz - 1 - k];
}

/* Faces reversed and the velocity reversed: w'[k] = -w[nz-k]. */
static inline void stab_flip_w(const double *w, double *out, int nz)
{
    int k;
    for (k = 0; k <= nz; k++) out[k] = -w[nz - k];
}

/* max_k |a[k] - (1 - b[nz-1-k])| : the symmetry defect of two results. */
static inline double stab_sym_err(const double *a, const double *b, int nz)
{
    double e = 0.0;
    int k;
    for (k = 0; k < nz; k++) {
        double d = fabs(a[k] - (1.0 - b[nz - 1 - k]));
        if (!(d <= e)) e = d;
    }
    return e;
}

static inline double stab_max_diff(const double *a, const double *b, int nz)
{
    double e = 0.0;
    int k;
    for (k = 0; k < nz; k++) {
        double d = fabs(a[k] - b[k]);
        if (!(d <= e)) e = d; /* NaN propagates as "large" */
    }
    return e;
}

/* Largest increase phi[k+1] - phi[k] (0 for a non-increasing column). */
static inline double stab_max_rise(const double *phi, int nz)
{
    double r = 0.0;
    int k;
    for (k = 0; k + 1 < nz; k++)
        if (phi[k + 1] - phi[k] > r) r = phi[k + 1] - phi[k];
    return r;
}

/* Number of sign changes of the differences phi[k+1]-phi[k], ignoring
 * differences of magnitude <= thr: the number of interior local extrema. */
static inline int stab_sign_changes(const double *phi, int nz, double thr)
{
    int k, last = 0, c = 0;
    for (k = 0; k + 1 < nz; k++) {
        double d = phi[k + 1] - phi[k];
        int s = d > thr ? 1 : (d < -thr ? -1 : 0);
        if (s == 0) continue;
        if (last != 0 && s != last) c++;
        last = s;
    }
    return c;
}

static inline double stab_total_variation(const double *phi, int nz)
{
    double tv = 0.0;
    int k;
    for (k = 0; k + 1 < nz; k++) tv += fabs(phi[k + 1] - phi[k]);
    return tv;
}

/* Deterministic generator (xorshift64*), so the suite is reproducible. */
typedef struct stab_rng { unsigned long long s; } stab_rng;
static inline double stab_uniform(stab_rng *r)
{
    unsigned long long x = r->s;
    x ^= x >> 12; x ^= x << 25; x ^= x >> 27;
    r->s = x;
    return (double)((x * 2685821657736338717ULL) >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- initial profiles ---- */
enum {
    STAB_UNIFORM = 0,   /* phi = 0.4 */
    STAB_REVERSE,       /* fines below (phi = 1 for z < 0.5), reverse graded (steady for D = 0) */
    STAB_NORMAL,        /* fines above: normally graded, the unstable arrangement */
    STAB_SPIKE,         /* one cell of fines in the middle, coarse elsewhere */
    STAB_HOLE,          /* one coarse cell in the middle, fines elsewhere */
    STAB_ALTERNATE,     /* 0/1 alternating layers */
    STAB_RANDOM,        /* uniform random in [0,1] */
    STAB_DECREASING,    /* smooth, strictly decreasing in z */
    STAB_NPROFILES
};
static inline const char *stab_profile_name(int which)
{
    static const char *names[] = {"uniform", "reverse-step", "normal-step", "spike", "hole",
                                  "alternating", "random", "decreasing"};
    return (which >= 0 && which < STAB_NPROFILES) ? names[which] : "?";
}
static inline void stab_profile(int which, double *phi, int nz, unsigned long long seed)
{
    stab_rng r;
    int k;
    r.s = seed * 2654435761ULL + 88172645463325252ULL;
    for (k = 0; k < nz; k++) {
        double z = ((double)k + 0.5) / (double)nz;
        switch (which) {
        case STAB_UNIFORM: phi[k] = 0.4; break;
        case STAB_REVERSE: phi[k] = z < 0.5 ? 1.0 : 0.0; break;
        case STAB_NORMAL: phi[k] = z < 0.5 ? 0.0 : 1.0; break;
        case STAB_SPIKE: phi[k] = (k == nz / 2) ? 1.0 : 0.0; break;
        case STAB_HOLE: phi[k] = (k == nz / 2) ? 0.0 : 1.0; break;
        case STAB_ALTERNATE: phi[k] = (double)(k & 1); break;
        case STAB_RANDOM: phi[k] = stab_uniform(&r); break;
        default: phi[k] = 0.5 + 0.45 * cos(3.14159265358979323846 * z); break;
        }
    }
}

/* ---- reference 1: backward-Euler diffusion, exactly, by cosine modes ----
 * The layer-averaged Neumann problem (I + lam L) u = u_old with
 * lam = D dt / dz^2 and L the 1,-2,1 Laplacian with reflecting ends has
 * eigenvectors cos(pi m (k+1/2)/nz) and eigenvalues 4 sin^2(pi m/(2 nz)).
 * nsub steps of dt/nsub multiply mode m by (1 + lam/nsub * ev_m)^(-nsub).
 * O(nz^2) long-double DCT: for nz <= a few hundred. */
static inline void stab_be_diffusion_ref(const double *u0, double *out, int nz, double lam,
                                         int nsub)
{
    long double *c = (long double *)malloc((size_t)nz * sizeof(long double));
    int m, k;
    if (!c) abort();
    if (nsub < 1) nsub = 1;
    for (m = 0; m < nz; m++) {
        long double s = 0.0L, ev, g;
        for (k = 0; k < nz; k++)
            s += (long double)u0[k] * cosl(STAB_PI * (long double)m * ((long double)k + 0.5L) /
                                           (long double)nz);
        ev = 2.0L * sinl(STAB_PI * (long double)m / (2.0L * (long double)nz));
        ev = ev * ev;
        g = powl(1.0L + (long double)lam / (long double)nsub * ev, -(long double)nsub);
        c[m] = s * g * (m == 0 ? 1.0L : 2.0L) / (long double)nz;
    }
    for (k = 0; k < nz; k++) {
        long double s = 0.0L;
        for (m = 0; m < nz; m++)
            s += c[m] * cosl(STAB_PI * (long double)m * ((long double)k + 0.5L) / (long double)nz);
        out[k] = (double)s;
    }
    free(c);
}

/* ---- reference 2: explicit Godunov steps for D = 0 ----
 * Flux up through a face, f(u) = S (u^2 - u) = -S u (1-u), convex with its
 * minimum at u* = 1/2. Godunov flux for a convex flux, lower state a, upper b:
 *   F(a,b) = max( f(max(a,u*)), f(min(b,u*)) ).  Zero flux at base and surface. */
static inline double stab_godunov_flux(double S, double a, double b)
{
    double ua = a > 0.5 ? a : 0.5, ub = b < 0.5 ? b : 0.5;
    double fa = S * ua * (ua - 1.0), fb = S * ub * (ub - 1.0);
    return fa > fb ? fa : fb;
}
static inline void stab_godunov_ref(double *phi, int nz, double S, double h, double dt, int nsub)
{
    double *F = stab_alloc((size_t)nz + 1);
    double r = (dt / (double)nsub) / (h / (double)nz);
    int n, k;
    for (n = 0; n < nsub; n++) {
        F[0] = 0.0;
        F[nz] = 0.0;
        for (k = 1; k < nz; k++) F[k] = stab_godunov_flux(S, phi[k - 1], phi[k]);
        for (k = 0; k < nz; k++) phi[k] -= r * (F[k + 1] - F[k]);
    }
    free(F);
}

/* ---- reference 3: steady state (3.4) cell averages in long double ----
 * phi_s(z) = 1/(1 + exp((z - c)/z0)),
 *   c = phim + z0 [ ln(1 - e^{-phim/z0}) - ln(1 - e^{-(1-phim)/z0}) ]   (ERRATA, derived).
 * Work with s = c/z0 to stay finite for large z0. The cell average over
 * [za, zb] is 1 - (z0/dz) [sp((zb-c)/z0) - sp((za-c)/z0)], sp = softplus:
 * used where z0 <= dz (no cancellation); otherwise 24-point Gauss-Legendre
 * (the integrand's poles are pi z0 >= pi dz away: error << 1e-19).
 * z0 == 0: sharp step at phim; z0 == inf: phim. */
static inline long double stab__softplus(long double x)
{
    return x > 0 ? x + log1pl(expl(-x)) : log1pl(expl(x));
}
static inline void stab_steady_ref(int nz, double z0d, double phimd, double *out)
{
    long double z0 = (long double)z0d, phim = (long double)phimd, dz = 1.0L / (long double)nz;
    int k;
    if (z0d == 0.0 || phimd <= 0.0 || phimd >= 1.0) {
        for (k = 0; k < nz; k++) {
            long double za = (long double)k * dz, zb = za + dz, f;
            if (phimd <= 0.0) f = 0.0L;
            else if (phimd >= 1.0) f = 1.0L;
            else f = (phim <= za) ? 0.0L : (phim >= zb ? 1.0L : (phim - za) / dz);
            out[k] = (double)f;
        }
        return;
    }
    if (isinf(z0d)) {
        for (k = 0; k < nz; k++) out[k] = phimd;
        return;
    }
    {
        long double s = phim / z0 + logl(-expm1l(-phim / z0)) - logl(-expm1l(-(1.0L - phim) / z0));
        /* Gauss-Legendre nodes/weights on [-1,1], 24 points, by Newton in long double */
        enum { NG = 24 };
        long double x[NG], wq[NG];
        int i, j;
        for (i = 0; i < NG; i++) {
            long double t = cosl(STAB_PI * ((long double)i + 0.75L) / ((long double)NG + 0.5L));
            long double p0 = 1, p1 = t, dp = 1;
            int it;
            for (it = 0; it < 100; it++) {
                long double dt;
                p0 = 1.0L; p1 = t;
                for (j = 2; j <= NG; j++) {
                    long double p2 = ((2.0L * j - 1.0L) * t * p1 - (j - 1.0L) * p0) / (long double)j;
                    p0 = p1; p1 = p2;
                }
                dp = (long double)NG * (t * p1 - p0) / (t * t - 1.0L);
                dt = p1 / dp;
                t -= dt;
                if (fabsl(dt) < 1e-21L) break;
            }
            x[i] = t;
            wq[i] = 2.0L / ((1.0L - t * t) * dp * dp);
        }
        for (k = 0; k < nz; k++) {
            long double za = (long double)k * dz, zb = za + dz, f;
            if (z0 <= dz) {
                f = 1.0L - (z0 / dz) * (stab__softplus(zb / z0 - s) - stab__softplus(za / z0 - s));
            } else {
                long double acc = 0.0L, mid = 0.5L * (za + zb);
                for (i = 0; i < NG; i++) {
                    long double z = mid + 0.5L * dz * x[i];
                    acc += wq[i] / (1.0L + expl(z / z0 - s));
                }
                f = 0.5L * acc;
            }
            out[k] = (double)f;
        }
    }
}
#endif
