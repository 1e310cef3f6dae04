#ifndef SEGREMIX_SIN
#define SEGREMIX_SIN(x) sin(x)
#endif
#ifndef SEGREMIX_ERFC
#define SEGREMIX_ERFC(x) erfc(x)
#endif

/* Rounding of the closed forms is harmless; the series target is relative to its scale. */
#define SEGREMIX__X_TOL 1e-16
#define SEGREMIX__X_AMAX 4.0

static int segremix__x_zok(int n, const double *z)
{
    int i;
    for (i = 0; i < n; i++)
        if (!segremix__finite(z[i]) || z[i] < 0.0 || z[i] > 1.0) return 0;
    return 1;
}

/* Logistic value 1/(1+e^u) without overflow. */
static double segremix__x_logistic(double u)
{
    if (u > 0.0) { double e = SEGREMIX_EXP(-u); return e / (1.0 + e); }
    return 1.0 / (1.0 + SEGREMIX_EXP(u));
}

/* Point value of the steady state, arguments already checked and clamped. */
static double segremix__x_steady(double z0, double phim, double z)
{
    double a, b;
    if (phim <= 0.0) return 0.0;
    if (phim >= 1.0) return 1.0;
    if (z0 <= 0.0) return z < phim ? 1.0 : 0.0;
    if (!segremix__finite(z0) || z0 > 1e15) return phim;
    /* u = (z - c)/z0 = (z - phim)/z0 - ln(1 - e^-a) + ln(1 - e^-b), a = phim/z0, b = (1-phim)/z0 */
    a = phim / z0;
    b = (1.0 - phim) / z0;
    return segremix__x_logistic((z - phim) / z0 - segremix__log1mexp(a) + segremix__log1mexp(b));
}

SEGREMIX_DEF int segremix_exact_steady_point(double z0, double phim, int n, const double *z,
                                             double *phi)
{
    int i;
    if (!z || !phi) return SEGREMIX_ERR_NULL;
    if (n < 1) return SEGREMIX_ERR_SIZE;
    if (z0 != z0 || z0 < 0.0) return SEGREMIX_ERR_PARAMS;
    if (!segremix__finite(phim) || phim < -SEGREMIX_PHI_TOL || phim > 1.0 + SEGREMIX_PHI_TOL)
        return SEGREMIX_ERR_PHI;
    if (!segremix__x_zok(n, z)) return SEGREMIX_ERR_DEPTH;
    phim = segremix__min(1.0, segremix__max(0.0, phim));
    for (i = 0; i < n; i++) phi[i] = segremix__x_steady(z0, phim, z[i]);
    return SEGREMIX_OK;
}

/* ---- D = 0: shocks and fans (z0 = 0) ---- */

/* Integral over [a,b] of the constant c restricted to [lo,hi]. */
static double segremix__x_piece(double a, double b, double lo, double hi, double c)
{
    double l = segremix__max(a, lo), u = segremix__min(b, hi);
    return u > l ? c * (u - l) : 0.0;
}

/* Integral over [a,b] of the fan (1 + (z - zr)/T)/2 restricted to [lo,hi]. */
static double segremix__x_fan(double a, double b, double lo, double hi, double zr, double T)
{
    double l = segremix__max(a, lo), u = segremix__min(b, hi);
    if (u <= l) return 0.0;
    return 0.5 * (u - l) * (1.0 + (0.5 * (u + l) - zr) / T);
}

/* int_a^b phi(z, T) dz for D = 0; the point value is the limit b -> a from above. */
static double segremix__x_shock_int(int kind, double par, double T, double a, double b)
{
    if (kind == SEGREMIX_EXACT_HOMOGENEOUS) {
        if (T >= 1.0) return segremix__x_piece(a, b, 0.0, par, 1.0);
        {   /* (5.47)-(5.48): fines below z1 = phim T, coarse above z2 = 1 - (1-phim) T */
            double z1 = par * T, z2 = 1.0 - (1.0 - par) * T;
            return segremix__x_piece(a, b, 0.0, z1, 1.0) + segremix__x_piece(a, b, z1, z2, par);
        }
    }
    if (kind == SEGREMIX_EXACT_REVERSE) return segremix__x_piece(a, b, 0.0, par, 1.0);
    {   /* NORMAL, (5.64)-(5.66) with the time ranges of ERRATA item 4 */
        double zr = par, tp, lo, hi, r = 0.0;
        double sq = SEGREMIX_SQRT(zr) + SEGREMIX_SQRT(1.0 - zr);
        tp = sq * sq;
        if (T >= tp || zr <= 0.0 || zr >= 1.0) return segremix__x_piece(a, b, 0.0, 1.0 - zr, 1.0);
        if (T <= 0.0) return segremix__x_piece(a, b, zr, 1.0, 1.0);
        if (T <= zr) {
            lo = zr - T;                      /* coarse 0 < z < zr - T: nothing to add */
        } else {
            lo = zr + T - 2.0 * SEGREMIX_SQRT(zr * T);        /* shock z1, fines below */
            r += segremix__x_piece(a, b, 0.0, lo, 1.0);
        }
        if (T <= 1.0 - zr) {
            hi = zr + T;                      /* fines zr + T < z < 1 */
            r += segremix__x_piece(a, b, hi, 1.0, 1.0);
        } else {
            hi = zr - T + 2.0 * SEGREMIX_SQRT((1.0 - zr) * T); /* shock z2, coarse above */
        }
        return r + segremix__x_fan(a, b, lo, hi, zr, T);
    }
}

static double segremix__x_shock_point(int kind, double par, double T, double z)
{
    if (kind == SEGREMIX_EXACT_HOMOGENEOUS) {
        if (T >= 1.0) return z < par ? 1.0 : 0.0;
        if (z < par * T) return 1.0;
        return z < 1.0 - (1.0 - par) * T ? par : 0.0;
    }
    if (kind == SEGREMIX_EXACT_REVERSE) return z < par ? 1.0 : 0.0;
    {
        double zr = par, sq = SEGREMIX_SQRT(zr) + SEGREMIX_SQRT(1.0 - zr), lo, hi;
        if (T >= sq * sq || zr <= 0.0 || zr >= 1.0) return z < 1.0 - zr ? 1.0 : 0.0;
        if (T <= 0.0) return z < zr ? 0.0 : 1.0;
        if (T <= zr) {
            lo = zr - T;
            if (z < lo) return 0.0;
        } else {
            lo = zr + T - 2.0 * SEGREMIX_SQRT(zr * T);
            if (z < lo) return 1.0;
        }
        if (T <= 1.0 - zr) {
            hi = zr + T;
            if (z >= hi) return 1.0;
        } else {
            hi = zr - T + 2.0 * SEGREMIX_SQRT((1.0 - zr) * T);
            if (z >= hi) return 0.0;
        }
        return segremix__min(1.0, segremix__max(0.0, 0.5 * (1.0 + (z - zr) / T)));
    }
}

/* ---- Cole-Hopf (z0 > 0) ---- */

/* Scaled Fourier coefficient a_n = A_n e^{-K}. */
static double segremix__x_coef(const segremix_exact *s, int n)
{
    double z0 = s->z0, k = (double)n * SEGREMIX__PI * z0; /* n pi / zeta0 */
    switch (s->kind) {
    case SEGREMIX_EXACT_HOMOGENEOUS: {
        /* (5.46) multiplied through by z0^4 so that nothing overflows */
        double psi = 2.0 * s->par - 1.0;
        double sgn = (n & 1) ? -1.0 : 1.0;
        return 8.0 * k * z0 * (1.0 - psi * psi) / ((psi * psi + 4.0 * k * k) * (1.0 + 4.0 * k * k)) *
               (SEGREMIX_EXP(-s->log_scale) - sgn * SEGREMIX_EXP(s->log_chi1 - s->log_scale));
    }
    case SEGREMIX_EXACT_REVERSE: /* (5.57), K = -zeta_r/2 */
        return -8.0 * z0 / (1.0 + 4.0 * k * k) * SEGREMIX_SIN((double)n * SEGREMIX__PI * s->par);
    case SEGREMIX_EXACT_NORMAL: /* (5.63), K = +zeta_r/2 */
        return 8.0 * z0 / (1.0 + 4.0 * k * k) * SEGREMIX_SIN((double)n * SEGREMIX__PI * s->par);
    default:
        return n <= s->nterms ? s->coef[n - 1] : 0.0;
    }
}

SEGREMIX_DEF int segremix_exact_nterms(double z0, double T)
{
    double beta, nn;
    int N;
    if (z0 != z0 || z0 < 0.0 || T != T || T < 0.0) return -1;
    if (z0 == 0.0 || !segremix__finite(T)) return 0;
    beta = SEGREMIX__PI * SEGREMIX__PI * z0 * T;
    if (!(beta > 0.0)) return -1;
    /* first guess from the leading term, then walk up until the tail bound holds */
    nn = SEGREMIX_SQRT(40.0 / beta);
    if (nn > (double)SEGREMIX_EXACT_MAX_TERMS) return -1;
    N = (int)nn;
    if (N > 1) N -= 1;
    for (;;) {
        double m = (double)(N + 1);
        double first = SEGREMIX__X_AMAX * (1.0 + m * SEGREMIX__PI * z0) * SEGREMIX_EXP(-m * m * beta);
        double q = SEGREMIX_EXP(-(2.0 * m + 1.0) * beta) * (1.0 + 1.0 / m);
        if (q < 1.0 && first / (1.0 - q) <= SEGREMIX__X_TOL) return N;
        N++;
        if (N > SEGREMIX_EXACT_MAX_TERMS) return -1;
    }
}

/* omega and omega' (d/dzeta) at z as omega = e^E w, omega' = e^E wd; N series terms. */
static void segremix__x_omega(const segremix_exact *s, double T, int N, double z, double *E,
                              double *w, double *wd)
{
    double z0 = s->z0, L0 = s->log_chi1;
    double zeta = z / z0, zeta0 = 1.0 / z0;
    double p = L0 + (z - 1.0) / (2.0 * z0), q = -z / (2.0 * z0), M = segremix__max(p, q);
    double d0 = -SEGREMIX_EXPM1(-zeta0);
    double ep = SEGREMIX_EXP(p - M), eq = SEGREMIX_EXP(q - M);
    double e1 = SEGREMIX_EXP(-zeta), e2 = SEGREMIX_EXP(-(zeta0 - zeta));
    /* (5.37)-(5.38) with e^{zeta0/2} and e^{M} factored out of every term */
    double ws = (ep * (-SEGREMIX_EXPM1(-zeta)) + eq * (-SEGREMIX_EXPM1(-(zeta0 - zeta)))) / d0;
    double wsd = 0.5 * (ep * (1.0 + e1) - eq * (1.0 + e2)) / d0;
    double wt = 0.0, wtd = 0.0, Kt, EE;
    if (N > 0) {
        /* (5.39)-(5.40): sum of a_n g_n sin(n pi z), g_n = exp(-n^2 beta), by rotation and
           ratio recurrences, re-anchored every 32 terms to keep the rounding at O(32 eps) */
        double beta = SEGREMIX__PI * SEGREMIX__PI * z0 * T, th = SEGREMIX__PI * z;
        double c1 = SEGREMIX_COS(th), s1 = SEGREMIX_SIN(th);
        double sn = 0.0, cn = 1.0, g = 1.0, r = SEGREMIX_EXP(-beta), r2 = r * r;
        int n;
        for (n = 1; n <= N; n++) {
            double a, t;
            if ((n & 31) == 1) {
                double dn = (double)n;
                sn = SEGREMIX_SIN(dn * th);
                cn = SEGREMIX_COS(dn * th);
                g = SEGREMIX_EXP(-dn * dn * beta);
                r = SEGREMIX_EXP(-(2.0 * dn + 1.0) * beta);
            } else {
                t = sn * c1 + cn * s1;
                cn = cn * c1 - sn * s1;
                sn = t;
                g *= r;
                r *= r2;
            }
            if (g == 0.0) break;
            a = segremix__x_coef(s, n) * g;
            wt += a * sn;
            wtd += a * cn * ((double)n * SEGREMIX__PI * z0);
        }
    }
    Kt = s->log_scale - T / (4.0 * z0);
    EE = N > 0 ? segremix__max(M, Kt) : M;
    {
        double fs = SEGREMIX_EXP(M - EE), ft = N > 0 ? SEGREMIX_EXP(Kt - EE) : 0.0;
        *E = EE;
        *w = fs * ws + ft * wt;
        *wd = fs * wsd + ft * wtd;
    }
}

/* ln erfc(x) for any x, without underflow: libm below 5, the continued fraction
   erfc(x) = e^{-x^2}/sqrt(pi) / (x + (1/2)/(x + 1/(x + (3/2)/(x + ...)))) above. */
static double segremix__x_lerfc(double x)
{
    if (x < 5.0) return SEGREMIX_LOG(SEGREMIX_ERFC(x));
    {
        double f = x;
        int k;
        for (k = 60; k >= 1; k--) f = x + 0.5 * (double)k / f;
        return -x * x - SEGREMIX_LOG(f) - 0.5723649429247001; /* ln sqrt(pi) */
    }
}

/* ln(erfc(A) - erfc(B)) for A < B; -1e300 if A >= B. */
static double segremix__x_lerfcdiff(double A, double B)
{
    if (!(A < B)) return -1e300;
    if (A >= 0.0) {
        double la = segremix__x_lerfc(A), lb = segremix__x_lerfc(B);
        return la + segremix__log1mexp(la - lb);
    }
    if (B <= 0.0) return segremix__x_lerfcdiff(-B, -A);
    /* erf(B) + erf(-A), both positive */
    return SEGREMIX_LOG(2.0 - SEGREMIX_ERFC(-A) - SEGREMIX_ERFC(B));
}

/* One exponential piece sigma e^{l + g zeta} of the initial Dirichlet data on [a,b]. */
typedef struct segremix__x_piece_t { double a, b, g, l, sgn; } segremix__x_piece_t;

#define SEGREMIX__X_IMAX 8   /* image pairs on each side at most */
#define SEGREMIX__X_NPIECE 6
#define SEGREMIX__X_NTERM (2 * SEGREMIX__X_NPIECE * (2 * SEGREMIX__X_IMAX + 1))

/* Signed sum of e^{x_i} (sign s_i) as e^{M} * value. */
static double segremix__x_lsum(int n, const double *x, const double *sg, double *M)
{
    int i;
    double m = -1e300, v = 0.0;
    for (i = 0; i < n; i++) m = segremix__max(m, x[i]);
    for (i = 0; i < n; i++) v += sg[i] * SEGREMIX_EXP(x[i] - m);
    *M = m;
    return v;
}

/* Pieces of omega_tau(., 0) = chi0 - omega_s for a closed-form kind; returns their number. */
static int segremix__x_pieces(const segremix_exact *s, segremix__x_piece_t *pc)
{
    double z0 = s->z0, L = 1.0 / z0, L1 = s->log_chi1, lr = s->par / z0;
    double ld0 = segremix__log1mexp(L); /* ln(1 - e^{-L}) */
    int n = 0;
    if (s->kind == SEGREMIX_EXACT_HOMOGENEOUS) {
        pc[n].a = 0.0; pc[n].b = L; pc[n].g = 0.5 - s->par; pc[n].l = 0.0; pc[n].sgn = 1.0; n++;
    } else {
        double g = s->kind == SEGREMIX_EXACT_REVERSE ? -0.5 : 0.5;
        pc[n].a = 0.0; pc[n].b = lr; pc[n].g = g; pc[n].l = 0.0; pc[n].sgn = 1.0; n++;
        pc[n].a = lr; pc[n].b = L; pc[n].g = -g; pc[n].l = 2.0 * g * lr; pc[n].sgn = 1.0; n++;
    }
    /* minus omega_s (5.37) as four one-signed exponentials */
    pc[n].a = 0.0; pc[n].b = L; pc[n].g = 0.5; pc[n].l = L1 - 0.5 * L - ld0; pc[n].sgn = -1.0; n++;
    pc[n].a = 0.0; pc[n].b = L; pc[n].g = -0.5; pc[n].l = L1 - 0.5 * L - ld0; pc[n].sgn = 1.0; n++;
    pc[n].a = 0.0; pc[n].b = L; pc[n].g = -0.5; pc[n].l = -ld0; pc[n].sgn = -1.0; n++;
    pc[n].a = 0.0; pc[n].b = L; pc[n].g = 0.5; pc[n].l = -L - ld0; pc[n].sgn = 1.0; n++;
    return n;
}

/* Image pairs needed at tau = T/z0, or -1 if more than SEGREMIX__X_IMAX. The extended data
   are bounded by their maximum e^{K} over the column and the result is at least about
   e^{-L/2} (L = 1/z0), so images at distance d are dropped once d^2/(4 tau) >= 40 + L. */
static int segremix__x_nimages(double z0, double T)
{
    double L = 1.0 / z0, tau = T / z0;
    double d = 2.0 * SEGREMIX_SQRT(tau * (40.0 + L));
    double k = SEGREMIX_CEIL((d + L) / (2.0 * L));
    return k > (double)SEGREMIX__X_IMAX ? -1 : (int)k;
}

/* The image form of omega_tau: the initial data extended oddly about 0 and L and
   2L-periodically, convolved with the heat kernel in closed form (erfc), times e^{-tau/4}.
   Every term is a one-signed exponential in log form, so nothing overflows and the only
   cancellation is local (the kernel is a Gaussian of width 2 sqrt(tau)), unlike the
   Fourier series whose terms carry the global maximum of chi0. Returns e^{E}(w, wd). */
static void segremix__x_images(const segremix_exact *s, double T, int km, double z, double *E,
                               double *w, double *wd)
{
    segremix__x_piece_t pc[SEGREMIX__X_NPIECE];
    double xv[SEGREMIX__X_NTERM], sv[SEGREMIX__X_NTERM];
    double xd[3 * SEGREMIX__X_NTERM], sd[3 * SEGREMIX__X_NTERM];
    double z0 = s->z0, L = 1.0 / z0, tau = T / z0, zeta = z / z0;
    double rt = 2.0 * SEGREMIX_SQRT(tau), lk = -0.5 * SEGREMIX_LOG(4.0 * SEGREMIX__PI * tau);
    int np = segremix__x_pieces(s, pc), i, k, r, nv = 0, nd = 0;
    double Mv, Md, v, d;
    for (i = 0; i < np; i++)
        for (k = -km; k <= km; k++)
            for (r = 0; r < 2; r++) {
                /* r = 0: f(zeta' - 2kL) on [a+2kL, b+2kL]; r = 1: -f(2kL - zeta') on
                   [2kL-b, 2kL-a]; both e^{l' + g' zeta'} */
                double sh = 2.0 * (double)k * L, a, b, g, l, sg, A, B, base;
                if (r == 0) {
                    a = pc[i].a + sh; b = pc[i].b + sh; g = pc[i].g;
                    l = pc[i].l - pc[i].g * sh; sg = pc[i].sgn;
                } else {
                    a = sh - pc[i].b; b = sh - pc[i].a; g = -pc[i].g;
                    l = pc[i].l + pc[i].g * sh; sg = -pc[i].sgn;
                }
                if (b <= a) continue;
                A = (a - zeta - 2.0 * g * tau) / rt;
                B = (b - zeta - 2.0 * g * tau) / rt;
                /* P = e^{g zeta + g^2 tau} (erfc A - erfc B)/2, times e^{-tau/4} */
                base = l + g * zeta + (g * g - 0.25) * tau - 0.6931471805599453;
                xv[nv] = base + segremix__x_lerfcdiff(A, B);
                sv[nv] = sg;
                /* d/dzeta: g P + K(zeta - a) f(a) - K(zeta - b) f(b) */
                xd[nd] = xv[nv];
                sd[nd++] = sg * g;
                xd[nd] = l + g * a + lk - (zeta - a) * (zeta - a) / (4.0 * tau) - 0.25 * tau;
                sd[nd++] = sg;
                xd[nd] = l + g * b + lk - (zeta - b) * (zeta - b) / (4.0 * tau) - 0.25 * tau;
                sd[nd++] = -sg;
                nv++;
            }
    v = segremix__x_lsum(nv, xv, sv, &Mv);
    d = segremix__x_lsum(nd, xd, sd, &Md);
    {
        /* add omega_s, in the same scaled form as the Fourier branch */
        double zeta0 = L, L0 = s->log_chi1;
        double p = L0 + (z - 1.0) / (2.0 * z0), q = -z / (2.0 * z0), M = segremix__max(p, q);
        double d0 = -SEGREMIX_EXPM1(-zeta0);
        double ep = SEGREMIX_EXP(p - M), eq = SEGREMIX_EXP(q - M);
        double e1 = SEGREMIX_EXP(-zeta), e2 = SEGREMIX_EXP(-(zeta0 - zeta));
        double ws = (ep * (-SEGREMIX_EXPM1(-zeta)) + eq * (-SEGREMIX_EXPM1(-(zeta0 - zeta)))) / d0;
        double wsd = 0.5 * (ep * (1.0 + e1) - eq * (1.0 + e2)) / d0;
        double EE = segremix__max(M, segremix__max(Mv, Md));
        *E = EE;
        *w = SEGREMIX_EXP(M - EE) * ws + SEGREMIX_EXP(Mv - EE) * v;
        *wd = SEGREMIX_EXP(M - EE) * wsd + SEGREMIX_EXP(Md - EE) * d;
    }
}

static int segremix__x_kind_ok(const segremix_exact *s)
{
    if (!s || s->kind < SEGREMIX_EXACT_HOMOGENEOUS || s->kind > SEGREMIX_EXACT_CELLS) return 0;
    if (s->z0 != s->z0 || s->z0 < 0.0) return 0;
    if (s->kind == SEGREMIX_EXACT_CELLS && (s->z0 == 0.0 || !s->coef || s->nterms < 1)) return 0;
    return 1;
}

/* How to evaluate at T: km >= 0 image pairs (closed forms, z0 T <= 0.1: few images, and
   no global cancellation) or else N Fourier terms. */
typedef struct segremix__x_plan { int N, km; } segremix__x_plan;

#ifndef SEGREMIX__X_SWITCH
#define SEGREMIX__X_SWITCH 0.1
#endif

static int segremix__x_check(const segremix_exact *s, double T, segremix__x_plan *pl)
{
    if (!segremix__x_kind_ok(s)) return SEGREMIX_ERR_PARAMS;
    if (T != T || T < 0.0) return SEGREMIX_ERR_DT;
    pl->N = 0;
    pl->km = -1;
    if (T == 0.0 && s->kind != SEGREMIX_EXACT_CELLS) return SEGREMIX_OK;
    if (s->z0 > 0.0 && segremix__finite(T)) {
        if (s->kind != SEGREMIX_EXACT_CELLS && s->z0 * T <= SEGREMIX__X_SWITCH) {
            pl->km = segremix__x_nimages(s->z0, T);
            if (pl->km >= 0) return SEGREMIX_OK;
        }
        pl->N = segremix_exact_nterms(s->z0, T);
        if (pl->N < 0) return SEGREMIX_ERR_DT;
        if (s->kind == SEGREMIX_EXACT_CELLS && pl->N > s->nterms) return SEGREMIX_ERR_DT;
    }
    return SEGREMIX_OK;
}

static void segremix__x_eval(const segremix_exact *s, double T, const segremix__x_plan *pl,
                             double z, double *E, double *w, double *wd)
{
    if (pl->km >= 0) segremix__x_images(s, T, pl->km, z, E, w, wd);
    else segremix__x_omega(s, T, pl->N, z, E, w, wd);
}

/* Initial value of a closed-form kind at z. */
static double segremix__x_initial(const segremix_exact *s, double z)
{
    if (s->kind == SEGREMIX_EXACT_HOMOGENEOUS) return s->par;
    if (s->kind == SEGREMIX_EXACT_REVERSE) return z < s->par ? 1.0 : 0.0;
    return z < s->par ? 0.0 : 1.0;
}

SEGREMIX_DEF int segremix_exact_point(const segremix_exact *s, double T, int n, const double *z,
                                      double *phi)
{
    int i, rc;
    segremix__x_plan pl;
    if (!s || !z || !phi) return SEGREMIX_ERR_NULL;
    if (n < 1) return SEGREMIX_ERR_SIZE;
    if (!segremix__x_zok(n, z)) return SEGREMIX_ERR_DEPTH;
    rc = segremix__x_check(s, T, &pl);
    if (rc != SEGREMIX_OK) return rc;
    for (i = 0; i < n; i++) {
        double v;
        if (T == 0.0) v = segremix__x_initial(s, z[i]);
        else if (!segremix__finite(T)) v = segremix__x_steady(s->z0, s->phim, z[i]);
        else if (s->z0 == 0.0) v = segremix__x_shock_point(s->kind, s->par, T, z[i]);
        else {
            double E, w, wd;
            segremix__x_eval(s, T, &pl, z[i], &E, &w, &wd);
            v = w > 0.0 ? 0.5 - wd / w : (wd > 0.0 ? 0.0 : 1.0);
        }
        phi[i] = segremix__min(1.0, segremix__max(0.0, v));
    }
    return SEGREMIX_OK;
}

SEGREMIX_DEF int segremix_exact_cells(const segremix_exact *s, double T, int nz, double *phi)
{
    int k, rc;
    segremix__x_plan pl;
    double dz;
    if (!s || !phi) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    rc = segremix__x_check(s, T, &pl);
    if (rc != SEGREMIX_OK) return rc;
    dz = 1.0 / (double)nz;
    if (!segremix__finite(T)) {
        segremix__steady(nz, s->z0, s->phim, phi);
        return SEGREMIX_OK;
    }
    if (s->z0 == 0.0 || T == 0.0) {
        /* T == 0 (closed forms) is the D = 0 solution at T = 0 for every kind */
        for (k = 0; k < nz; k++) {
            double a = (double)k * dz, b = (k + 1 == nz) ? 1.0 : (double)(k + 1) * dz;
            double v = segremix__x_shock_int(s->kind, s->par, T, a, b) / (b - a);
            phi[k] = segremix__min(1.0, segremix__max(0.0, v));
        }
        return SEGREMIX_OK;
    }
    {
        /* int_a^b phi dz = (b-a)/2 - z0 [ln omega]_a^b, ln omega(0) = 0 exactly */
        double lo = 0.0;
        for (k = 0; k < nz; k++) {
            double b = (k + 1 == nz) ? 1.0 : (double)(k + 1) * dz, E, w, wd, lb, v;
            segremix__x_eval(s, T, &pl, b, &E, &w, &wd);
            lb = E + SEGREMIX_LOG(w > 0.0 ? w : 1e-300);
            v = 0.5 - s->z0 * (lb - lo) / dz;
            phi[k] = segremix__min(1.0, segremix__max(0.0, v));
            lo = lb;
        }
    }
    return SEGREMIX_OK;
}

static int segremix__x_z0ok(double z0)
{
    return z0 == 0.0 || (z0 >= SEGREMIX_EXACT_Z0_MIN && z0 <= 1e6);
}

SEGREMIX_DEF int segremix_exact_init(segremix_exact *s, int kind, double par, double z0)
{
    segremix_exact r;
    if (!s) return SEGREMIX_ERR_NULL;
    if (kind < SEGREMIX_EXACT_HOMOGENEOUS || kind > SEGREMIX_EXACT_NORMAL) return SEGREMIX_ERR_PARAMS;
    if (z0 != z0 || !segremix__x_z0ok(z0)) return SEGREMIX_ERR_PARAMS;
    if (!segremix__finite(par)) return kind == SEGREMIX_EXACT_HOMOGENEOUS ? SEGREMIX_ERR_PHI
                                                                          : SEGREMIX_ERR_PARAMS;
    if (kind == SEGREMIX_EXACT_HOMOGENEOUS) {
        if (par < -SEGREMIX_PHI_TOL || par > 1.0 + SEGREMIX_PHI_TOL) return SEGREMIX_ERR_PHI;
    } else if (par < 0.0 || par > 1.0) return SEGREMIX_ERR_PARAMS;
    par = segremix__min(1.0, segremix__max(0.0, par));
    r.kind = kind;
    r.par = par;
    r.z0 = z0;
    r.nterms = 0;
    r.coef = NULL;
    r.phim = kind == SEGREMIX_EXACT_HOMOGENEOUS ? par
           : kind == SEGREMIX_EXACT_REVERSE ? par : 1.0 - par;
    r.log_chi1 = 0.0;
    r.log_scale = 0.0;
    if (z0 > 0.0) {
        r.log_chi1 = (0.5 - r.phim) / z0;
        r.log_scale = kind == SEGREMIX_EXACT_HOMOGENEOUS ? segremix__max(0.0, r.log_chi1)
                    : kind == SEGREMIX_EXACT_REVERSE ? -par / (2.0 * z0) : par / (2.0 * z0);
    }
    *s = r;
    return SEGREMIX_OK;
}

SEGREMIX_DEF int segremix_exact_init_cells(segremix_exact *s, double z0, int nc,
                                           const double *phi0, int nterms, double *coef)
{
    int j, n;
    double dz, G, K, mass;
    if (!s || !phi0 || !coef) return SEGREMIX_ERR_NULL;
    if (nc < 1 || nterms < 1) return SEGREMIX_ERR_SIZE;
    if (z0 != z0 || z0 < SEGREMIX_EXACT_CELLS_Z0_MIN || z0 > 1e6) return SEGREMIX_ERR_PARAMS;
    for (j = 0; j < nc; j++)
        if (!segremix__finite(phi0[j]) || phi0[j] < -SEGREMIX_PHI_TOL ||
            phi0[j] > 1.0 + SEGREMIX_PHI_TOL)
            return SEGREMIX_ERR_PHI;
    dz = 1.0 / (double)nc;
    /* G(z) = int_0^z (1/2 - phi0): ln chi0 = G/z0, piecewise linear; K = max G/z0 */
    G = 0.0;
    K = 0.0;
    mass = 0.0;
    for (j = 0; j < nc; j++) {
        double f = segremix__min(1.0, segremix__max(0.0, phi0[j]));
        mass += f;
        G += (0.5 - f) * dz;
        K = segremix__max(K, G / z0);
    }
    for (n = 1; n <= nterms; n++) {
        double beta = (double)n * SEGREMIX__PI, b = 0.0, k = beta * z0, sgn = (n & 1) ? -1.0 : 1.0;
        double Ga = 0.0, za = 0.0, fa = SEGREMIX_EXP(-K), sa = 0.0, ca = 1.0;
        for (j = 0; j < nc; j++) {
            double f = segremix__min(1.0, segremix__max(0.0, phi0[j]));
            double al = (0.5 - f) / z0, zb = (j + 1 == nc) ? 1.0 : (double)(j + 1) * dz;
            double Gb = Ga + (0.5 - f) * dz, fb = SEGREMIX_EXP(Gb / z0 - K);
            double sb = SEGREMIX_SIN(beta * zb), cb = SEGREMIX_COS(beta * zb);
            /* (5.44) on one layer, e^{(G - K)/z0} folded into the end values */
            b += (fb * (al * sb - beta * cb) - fa * (al * sa - beta * ca)) / (al * al + beta * beta);
            Ga = Gb;
            za = zb;
            fa = fb;
            sa = sb;
            ca = cb;
        }
        (void)za;
        b *= 2.0;
        /* minus C_n (5.34), scaled */
        b -= 8.0 * k * z0 / (1.0 + 4.0 * k * k) *
             (SEGREMIX_EXP(-K) - sgn * SEGREMIX_EXP(G / z0 - K));
        coef[n - 1] = b;
    }
    s->kind = SEGREMIX_EXACT_CELLS;
    s->par = 0.0;
    s->z0 = z0;
    s->phim = segremix__min(1.0, segremix__max(0.0, mass * dz));
    s->log_chi1 = G / z0;
    s->log_scale = K;
    s->nterms = nterms;
    s->coef = coef;
    return SEGREMIX_OK;
}

SEGREMIX_DEF int segremix_exact_chute(int kind, double par, double amp, double freq, double S,
                                      double D, double u0, double x, double t, int n,
                                      const double *z, double *phi)
{
    segremix_exact s;
    double tc, pm = par;
    int rc;
    if (!z || !phi) return SEGREMIX_ERR_NULL;
    if (n < 1) return SEGREMIX_ERR_SIZE;
    if (!segremix__finite(S) || !segremix__finite(D) || !segremix__finite(u0) || S <= 0.0 ||
        D < 0.0 || u0 <= 0.0 || !segremix__finite(amp) || !segremix__finite(freq))
        return SEGREMIX_ERR_PARAMS;
    if (!segremix__finite(x) || x < 0.0) return SEGREMIX_ERR_DEPTH;
    if (!segremix__finite(t) || t < 0.0) return SEGREMIX_ERR_DT;
    if (x < u0 * t) {
        double ts = t - x / u0;   /* entry time of the column now at x */
        tc = x / u0;
        if (kind == SEGREMIX_EXACT_HOMOGENEOUS) pm = par + amp * SEGREMIX_SIN(freq * ts);
    } else {
        tc = t;
    }
    rc = segremix_exact_init(&s, kind, pm, D / S);
    if (rc != SEGREMIX_OK) return rc;
    return segremix_exact_point(&s, S * tc, n, z, phi);
}
