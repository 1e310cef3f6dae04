/* tests/test_exact.c - the exact solutions of segremix.h against independent references:
   the printed formulas, quadrature, the PDE residual, the boundary condition, mass, two
   independent evaluations of the same series (images against Fourier, closed-form A_n
   against A_n integrated from cell data), the D = 0 limit and ERRATA item 4.
   Tolerances are a few times what double precision and the finite differences allow;
   each is explained where it is used. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "test.h"
#include <stdlib.h>

#ifndef SEGREMIX_NO_EXACT

static double absd(double x) { return x < 0.0 ? -x : x; }

/* 5-point Gauss-Legendre average of the point values over [a,b], on m sub-intervals. */
static double gauss_avg(const segremix_exact *s, double T, double a, double b, int m)
{
    static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                                0.5384693101056831, 0.9061798459386640};
    static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                                0.4786286704993665, 0.2369268850561891};
    double sum = 0.0, h = (b - a) / (double)m;
    int i, j;
    for (i = 0; i < m; i++) {
        double zq[5], pq[5], c = a + ((double)i + 0.5) * h;
        for (j = 0; j < 5; j++) zq[j] = c + 0.5 * h * x[j];
        segremix_exact_point(s, T, 5, zq, pq);
        for (j = 0; j < 5; j++) sum += 0.5 * h * w[j] * pq[j];
    }
    return sum / (b - a);
}

static double point1(const segremix_exact *s, double T, double z)
{
    double p = -1.0;
    segremix_exact_point(s, T, 1, &z, &p);
    return p;
}

/* Residual of Burgers' equation (5.7), Psi_tau + Psi Psi_zeta - Psi_zetazeta with
   Psi = 2 phi - 1, zeta = z/z0, tau = T/z0: O(1)-scaled whatever z0 is. Fourth-order
   differences with step h in zeta and tau: truncation ~ h^4 |Psi^(5)|, rounding
   ~ eps/h^2. */
static double burgers_res(const segremix_exact *s, double T, double z, double h)
{
    double z0 = s->z0, zz[5], p[5], pt[4], tt[4], Pt, Pz, Pzz;
    int i;
    for (i = 0; i < 5; i++) zz[i] = z + (double)(i - 2) * h * z0;
    segremix_exact_point(s, T, 5, zz, p);
    tt[0] = T - 2.0 * h * z0; tt[1] = T - h * z0; tt[2] = T + h * z0; tt[3] = T + 2.0 * h * z0;
    for (i = 0; i < 4; i++) pt[i] = 2.0 * point1(s, tt[i], z) - 1.0;
    for (i = 0; i < 5; i++) p[i] = 2.0 * p[i] - 1.0;
    Pt = (pt[0] - 8.0 * pt[1] + 8.0 * pt[2] - pt[3]) / (12.0 * h);
    Pz = (p[0] - 8.0 * p[1] + 8.0 * p[3] - p[4]) / (12.0 * h);
    Pzz = (-p[0] + 16.0 * p[1] - 30.0 * p[2] + 16.0 * p[3] - p[4]) / (12.0 * h * h);
    return Pt + p[2] * Pz - Pzz;
}

/* No-flux condition (5.9) in Burgers form, (1 - Psi^2)/2 + Psi_zeta, one-sided 4th order. */
static double burgers_bc(const segremix_exact *s, double T, int top, double h)
{
    double z0 = s->z0, zz[5], p[5], Pz;
    int i;
    for (i = 0; i < 5; i++) zz[i] = top ? 1.0 - (double)i * h * z0 : (double)i * h * z0;
    segremix_exact_point(s, T, 5, zz, p);
    for (i = 0; i < 5; i++) p[i] = 2.0 * p[i] - 1.0;
    Pz = (-25.0 * p[0] + 48.0 * p[1] - 36.0 * p[2] + 16.0 * p[3] - 3.0 * p[4]) / (12.0 * h);
    if (top) Pz = -Pz;
    return 0.5 * (1.0 - p[0] * p[0]) + Pz;
}

static const int kinds[6] = {SEGREMIX_EXACT_HOMOGENEOUS, SEGREMIX_EXACT_HOMOGENEOUS,
                             SEGREMIX_EXACT_REVERSE, SEGREMIX_EXACT_REVERSE,
                             SEGREMIX_EXACT_NORMAL, SEGREMIX_EXACT_NORMAL};
static const double pars[6] = {0.55, 0.35, 0.5, 0.3, 0.5, 0.7};

/* Initial layer averages of a closed-form state on nc layers (z_r on a face). */
static void initial_cells(int kind, double par, int nc, double *p)
{
    int j;
    for (j = 0; j < nc; j++) {
        double zc = ((double)j + 0.5) / (double)nc;
        p[j] = kind == SEGREMIX_EXACT_HOMOGENEOUS ? par
             : kind == SEGREMIX_EXACT_REVERSE ? (zc < par ? 1.0 : 0.0) : (zc < par ? 0.0 : 1.0);
    }
}

static void test_steady(void)
{
    static const double z0s[6] = {0.02, 0.1, 0.25, 0.5, 2.0, 50.0};
    static const double pms[4] = {0.3, 0.5, 0.55, 0.9};
    double zs[101], p[101], cells[40];
    int i, a, b, k;
    for (i = 0; i <= 100; i++) zs[i] = (double)i / 100.0;
    for (a = 0; a < 6; a++)
        for (b = 0; b < 4; b++) {
            double z0 = z0s[a], pm = pms[b], e = 0.0, mass = 0.0, eb = 0.0;
            CHECK(segremix_exact_steady_point(z0, pm, 101, zs, p) == SEGREMIX_OK, "steady rc");
            /* the printed (3.4), fine where it does not overflow */
            for (i = 0; i <= 100; i++) {
                double E = exp((pm - zs[i]) / z0), A = 1.0 - exp(-pm / z0);
                double r = A * E / (1.0 - exp(-(1.0 - pm) / z0) + A * E);
                e = fmax(e, absd(r - p[i]));
            }
            CHECK(e < 1e-13, "steady z0=%g phim=%g: logistic vs printed (3.4) %.2e", z0, pm, e);
            /* its layer averages are the core's segremix_steady_state (Gauss, 5 x 8 points) */
            segremix_steady_state(40, z0, pm, cells);
            for (k = 0; k < 40; k++) {
                segremix_exact s;
                double v;
                /* T = +Inf of a homogeneous start is the steady state */
                segremix_exact_init(&s, SEGREMIX_EXACT_HOMOGENEOUS, pm, z0);
                v = gauss_avg(&s, HUGE_VAL, (double)k / 40.0, (double)(k + 1) / 40.0, 8);
                eb = fmax(eb, absd(v - cells[k]));
                mass += cells[k] / 40.0;
            }
            CHECK(eb < 1e-12, "steady z0=%g phim=%g: points vs segremix_steady_state %.2e", z0, pm, eb);
            CHECK(absd(mass - pm) < 1e-14, "steady mean %.17g vs %g", mass, pm);
        }
    /* no overflow anywhere, the limits */
    {
        static const double zx[7] = {1e-300, 1e-8, 1e-3, 1e3, 1e8, 1e300, 0.0};
        int ok = 1;
        for (a = 0; a < 7; a++)
            for (b = 0; b < 4; b++) {
                segremix_exact_steady_point(zx[a], pms[b], 101, zs, p);
                for (i = 0; i <= 100; i++)
                    if (!(p[i] >= 0.0 && p[i] <= 1.0)) ok = 0;
            }
        CHECK(ok, "steady point values finite and in [0,1] for z0 from 1e-300 to 1e300");
        segremix_exact_steady_point(HUGE_VAL, 0.3, 101, zs, p);
        CHECK(p[0] == 0.3 && p[100] == 0.3, "z0 = Inf: uniform");
        segremix_exact_steady_point(0.0, 0.3, 101, zs, p);
        CHECK(p[29] == 1.0 && p[30] == 0.0 && p[31] == 0.0, "z0 = 0: shock at phim");
        segremix_exact_steady_point(1e-3, 0.0, 101, zs, p);
        CHECK(p[0] == 0.0 && p[50] == 0.0, "phim = 0 pure coarse");
        segremix_exact_steady_point(1e-3, 1.0, 101, zs, p);
        CHECK(p[100] == 1.0, "phim = 1 pure fines");
        segremix_exact_steady_point(1e8, 0.3, 101, zs, p);
        CHECK(absd(p[0] - 0.3) < 1e-8 && absd(p[100] - 0.3) < 1e-8, "z0 = 1e8: within 1e-8 of uniform");
    }
}

/* The same Cole-Hopf solution two independent ways. For the closed forms with z0 T <= 0.1
   the library uses the image (erfc) form; a CELLS solution built from the same initial state
   uses the Fourier series with A_n integrated from the layer data. Where the Fourier series
   is well conditioned (z0 >= 0.05) they must agree to round-off. For z0 T > 0.1 both use
   Fourier, so the comparison checks (5.46), (5.57), (5.63) against quadrature of (5.33). */
static void test_two_ways(void)
{
    static const double z0s[4] = {1.0, 0.5, 0.1, 0.05};
    static const double Ts[6] = {1e-3, 0.01, 0.1, 0.5, 1.0, 3.0};
    static double coef[20000];
    int ik, iz, it, i;
    for (ik = 0; ik < 6; ik++)
        for (iz = 0; iz < 4; iz++) {
            segremix_exact s, c;
            double p0[10], e = 0.0;
            int nt = segremix_exact_nterms(z0s[iz], 1e-3);
            initial_cells(kinds[ik], pars[ik], 10, p0);
            segremix_exact_init(&s, kinds[ik], pars[ik], z0s[iz]);
            CHECK(nt > 0 && nt <= 20000, "nterms %d", nt);
            CHECK(segremix_exact_init_cells(&c, z0s[iz], 10, p0, nt, coef) == SEGREMIX_OK, "init_cells");
            for (it = 0; it < 6; it++)
                for (i = 0; i <= 100; i++) {
                    double z = (double)i / 100.0;
                    e = fmax(e, absd(point1(&s, Ts[it], z) - point1(&c, Ts[it], z)));
                }
            CHECK(e < 1e-12, "kind %d par %g z0 %g: images/closed vs Fourier/quadrature %.2e",
                  kinds[ik], pars[ik], z0s[iz], e);
        }
}

/* PDE residual, boundary condition, mass, cells against quadrature, long-time limit. */
static void test_cole_hopf(void)
{
    static const double z0s[5] = {0.5, 0.1, 0.02, 0.01, 1e-3};
    static const double Ts[5] = {0.05, 0.3, 1.0, 2.0, 5.0};
    int ik, iz, it, i, k;
    for (ik = 0; ik < 6; ik++)
        for (iz = 0; iz < 5; iz++) {
            segremix_exact s;
            double z0 = z0s[iz], res = 0.0, bc = 0.0, mass = 0.0, cq = 0.0, cells[50];
            segremix_exact_init(&s, kinds[ik], pars[ik], z0);
            for (it = 0; it < 5; it++) {
                double T = Ts[it], m = 0.0, hh = 0.02 * fmin(1.0, T / z0);
                /* truncation ~ h^4 times the 5th derivative, O(tau^{-5/2}) at small tau
                   (the smoothed initial jumps), so h shrinks with tau = T/z0 below 1 */
                for (i = 1; i < 60; i++) {
                    double z = (double)i / 60.0;
                    if (z < 0.04 * z0 || z > 1.0 - 0.04 * z0) continue; /* stencil inside */
                    res = fmax(res, absd(burgers_res(&s, T, z, hh)));
                }
                bc = fmax(bc, absd(burgers_bc(&s, T, 0, 0.02)));
                bc = fmax(bc, absd(burgers_bc(&s, T, 1, 0.02)));
                segremix_exact_cells(&s, T, 50, cells);
                for (k = 0; k < 50; k++) m += cells[k] / 50.0;
                mass = fmax(mass, absd(m - s.phim));
                if (z0 >= 0.01)
                    for (k = 0; k < 50; k += 7) {
                        double g = gauss_avg(&s, T, (double)k / 50.0, (double)(k + 1) / 50.0, 16);
                        cq = fmax(cq, absd(g - cells[k]));
                    }
            }
            CHECK(res < 1e-5, "kind %d par %g z0 %g: Burgers residual %.2e", kinds[ik], pars[ik], z0, res);
            CHECK(bc < 1e-5, "kind %d par %g z0 %g: no-flux residual %.2e", kinds[ik], pars[ik], z0, bc);
            CHECK(mass < 1e-13, "kind %d par %g z0 %g: mass %.2e", kinds[ik], pars[ik], z0, mass);
            CHECK(cq < 1e-11, "kind %d par %g z0 %g: cell averages vs Gauss %.2e", kinds[ik], pars[ik], z0, cq);
            /* long time: the steady state (3.4) with the initial mean */
            {
                double ss[50], lt[50], e = 0.0;
                segremix_steady_state(50, z0, s.phim, ss);
                segremix_exact_cells(&s, 60.0, 50, lt);
                for (k = 0; k < 50; k++) e = fmax(e, absd(ss[k] - lt[k]));
                CHECK(e < 1e-10, "kind %d z0 %g: T = 60 vs steady %.2e", kinds[ik], z0, e);
                segremix_exact_cells(&s, HUGE_VAL, 50, lt);
                e = 0.0;
                for (k = 0; k < 50; k++) e = fmax(e, absd(ss[k] - lt[k]));
                CHECK(e == 0.0, "T = Inf is segremix_steady_state");
            }
        }
    /* tiny z0: residual with a small point set (the image form carries these) */
    {
        static const double tz[2] = {1e-4, 1e-5};
        for (ik = 0; ik < 6; ik++)
            for (iz = 0; iz < 2; iz++) {
                segremix_exact s;
                double res = 0.0;
                segremix_exact_init(&s, kinds[ik], pars[ik], tz[iz]);
                for (it = 0; it < 4; it++)
                    for (i = 1; i < 200; i++)
                        res = fmax(res, absd(burgers_res(&s, Ts[it], (double)i / 200.0, 0.02)));
                CHECK(res < 1e-5, "kind %d z0 %g: Burgers residual %.2e", kinds[ik], tz[iz], res);
            }
    }
}

/* A non-closed-form start: a smooth profile from layer averages. */
static void test_cells_profile(void)
{
    static double coef[4000];
    double p0[64], c[64], ss[64], mean = 0.0, res = 0.0, mass = 0.0, e = 0.0;
    segremix_exact s;
    int j, i, nt;
    for (j = 0; j < 64; j++) {
        double a = (double)j / 64.0, b = (double)(j + 1) / 64.0;
        /* exact averages of 0.5 + 0.4 cos(pi z) */
        p0[j] = 0.5 + 0.4 * (sin(3.141592653589793 * b) - sin(3.141592653589793 * a)) /
                          (3.141592653589793 / 64.0);
        mean += p0[j] / 64.0;
    }
    nt = segremix_exact_nterms(0.1, 0.05);
    CHECK(segremix_exact_init_cells(&s, 0.1, 64, p0, nt, coef) == SEGREMIX_OK, "cells init");
    CHECK(absd(s.phim - mean) < 1e-15, "cells mean");
    for (i = 1; i < 40; i++) res = fmax(res, absd(burgers_res(&s, 0.2, (double)i / 40.0, 0.02)));
    CHECK(res < 1e-5, "cells profile: Burgers residual %.2e", res);
    segremix_exact_cells(&s, 0.2, 64, c);
    for (j = 0; j < 64; j++) mass += c[j] / 64.0;
    CHECK(absd(mass - mean) < 1e-13, "cells profile mass %.2e", mass - mean);
    segremix_exact_cells(&s, 40.0, 64, c);
    segremix_steady_state(64, 0.1, mean, ss);
    for (j = 0; j < 64; j++) e = fmax(e, absd(c[j] - ss[j]));
    CHECK(e < 1e-12, "cells profile: long time vs steady %.2e", e);
    CHECK(segremix_exact_point(&s, 0.01, 1, &mean, &e) == SEGREMIX_ERR_DT,
          "too few stored terms for T = 0.01: SEGREMIX_ERR_DT");
}

/* D = 0: (5.47)-(5.48), the steady shock, (5.64)-(5.66) with ERRATA item 4. */
static void test_shocks(void)
{
    segremix_exact s;
    double c[200], z, p;
    int k, it;
    static const double Ts[8] = {0.05, 0.1, 0.3, 0.5, 0.9, 1.2, 1.9, 2.5};
    /* homogeneous: three shocks, meeting at T = 1 at z = phim */
    segremix_exact_init(&s, SEGREMIX_EXACT_HOMOGENEOUS, 0.55, 0.0);
    z = 0.1; CHECK(point1(&s, 0.1, 0.05) == 1.0 && point1(&s, 0.1, 0.06) == 0.55, "z1 = phim T");
    CHECK(point1(&s, 0.1, 0.954) == 0.55 && point1(&s, 0.1, 0.956) == 0.0, "z2 = 1 - (1-phim) T");
    CHECK(point1(&s, 1.5, 0.549) == 1.0 && point1(&s, 1.5, 0.551) == 0.0, "z3 = phim");
    (void)z;
    /* cells: mass, and the shock fraction */
    for (it = 0; it < 8; it++) {
        double m = 0.0;
        segremix_exact_cells(&s, Ts[it], 200, c);
        for (k = 0; k < 200; k++) m += c[k] / 200.0;
        CHECK(absd(m - 0.55) < 1e-14, "homogeneous D=0 mass at T=%g: %.2e", Ts[it], m - 0.55);
    }
    segremix_exact_cells(&s, 0.105, 200, c);
    CHECK(absd(c[11] - (0.55 * 1.0 + 0.45 * 0.55)) < 1e-13 && c[10] == 1.0 && c[12] == 0.55,
          "cell holding z1 = 0.05775: %.15g", c[11]);
    /* normally graded, ERRATA item 4: no fines at the base while T < z_r */
    segremix_exact_init(&s, SEGREMIX_EXACT_NORMAL, 0.5, 0.0);
    CHECK(point1(&s, 0.1, 0.2) == 0.0 && point1(&s, 0.1, 0.39) == 0.0, "no fines below z_r - T");
    CHECK(absd(point1(&s, 0.1, 0.45) - 0.25) < 1e-15, "fan (1 + (z - z_r)/T)/2");
    CHECK(point1(&s, 0.1, 0.61) == 1.0, "fines above z_r + T");
    for (it = 0; it < 8; it++) {
        double m = 0.0;
        segremix_exact_cells(&s, Ts[it], 200, c);
        for (k = 0; k < 200; k++) m += c[k] / 200.0;
        CHECK(absd(m - 0.5) < 1e-14, "normal D=0 mass at T=%g: %.2e (ERRATA: 0.15 if z1 from T=0)",
              Ts[it], m - 0.5);
    }
    {
        /* shock z1 after T = z_r, Rankine-Hugoniot dz1/dT = phi+ + phi- - 1 (5.50) */
        double zr = 0.3, T = 0.6, z1, dz, fan;
        segremix_exact_init(&s, SEGREMIX_EXACT_NORMAL, zr, 0.0);
        z1 = zr + T - 2.0 * sqrt(zr * T);
        CHECK(point1(&s, T, z1 - 1e-9) == 1.0 && point1(&s, T, z1 + 1e-9) < 1.0, "z1 position");
        fan = point1(&s, T, z1 + 1e-12);
        dz = ((zr + (T + 1e-6) - 2.0 * sqrt(zr * (T + 1e-6))) - (zr + (T - 1e-6) - 2.0 * sqrt(zr * (T - 1e-6)))) / 2e-6;
        CHECK(absd(dz - (fan + 1.0 - 1.0)) < 1e-6, "Rankine-Hugoniot at z1: %.3e vs %.3e", dz, fan);
        /* triple point t_p = (sqrt zr + sqrt(1-zr))^2, final shock at 1 - z_r */
        {
            double tp = pow(sqrt(zr) + sqrt(1.0 - zr), 2.0), a[200], b[200], e = 0.0;
            segremix_exact_cells(&s, tp * (1.0 - 1e-9), 200, a);
            segremix_exact_cells(&s, tp * (1.0 + 1e-9), 200, b);
            for (k = 0; k < 200; k++) e = fmax(e, absd(a[k] - b[k]));
            CHECK(e < 1e-6, "continuous through the triple point: %.2e", e);
            CHECK(point1(&s, tp + 0.1, 0.69) == 1.0 && point1(&s, tp + 0.1, 0.71) == 0.0, "z3 = 1 - z_r");
        }
    }
    /* D = 0 layer averages against the midpoint rule on 2000 points per layer: each jump
       inside a layer costs at most 1/2000 of it, the fan is linear (exact) */
    {
        static const int kk[3] = {SEGREMIX_EXACT_HOMOGENEOUS, SEGREMIX_EXACT_NORMAL, SEGREMIX_EXACT_NORMAL};
        static const double pp[3] = {0.35, 0.3, 0.7};
        double e = 0.0, zq[2000], pq[2000];
        int a, j, q;
        for (a = 0; a < 3; a++) {
            segremix_exact_init(&s, kk[a], pp[a], 0.0);
            for (it = 0; it < 8; it++) {
                segremix_exact_cells(&s, Ts[it], 20, c);
                for (j = 0; j < 20; j++) {
                    double m = 0.0;
                    for (q = 0; q < 2000; q++) zq[q] = ((double)j + ((double)q + 0.5) / 2000.0) / 20.0;
                    segremix_exact_point(&s, Ts[it], 2000, zq, pq);
                    for (q = 0; q < 2000; q++) m += pq[q] / 2000.0;
                    e = fmax(e, absd(m - c[j]));
                }
            }
        }
        CHECK(e <= 1e-3, "D = 0 layer averages vs midpoint rule: %.2e (bound 2 jumps x 1/2000)", e);
    }
    segremix_exact_init(&s, SEGREMIX_EXACT_REVERSE, 0.3, 0.0);
    p = point1(&s, 7.0, 0.29);
    CHECK(p == 1.0 && point1(&s, 7.0, 0.31) == 0.0, "reverse graded D=0: steady shock");
}

/* z0 -> 0: the Cole-Hopf solution approaches the D = 0 solution in L1. */
static void test_continuity(void)
{
    static const double z0s[5] = {0.04, 0.02, 0.01, 0.005, 0.0025};
    int ik, iz;
    for (ik = 0; ik < 6; ik++) {
        double prev = 1.0;
        int mono = 1;
        for (iz = 0; iz < 5; iz++) {
            segremix_exact s, d;
            double a[400], b[400], l1 = 0.0;
            int k;
            segremix_exact_init(&s, kinds[ik], pars[ik], z0s[iz]);
            segremix_exact_init(&d, kinds[ik], pars[ik], 0.0);
            segremix_exact_cells(&s, 0.5, 400, a);
            segremix_exact_cells(&d, 0.5, 400, b);
            for (k = 0; k < 400; k++) l1 += absd(a[k] - b[k]) / 400.0;
            if (!(l1 < prev)) mono = 0;
            prev = l1;
            /* a smoothed shock of the logistic shape costs 2 ln2 z0 in L1 (measured 2.8 z0
               for homogeneous and reverse starts); the fan corners add a log: measured
               <= 1.1 z0 |ln z0| for normal grading. 3 z0 |ln z0| bounds all with margin. */
            CHECK(l1 < 3.0 * z0s[iz] * fabs(log(z0s[iz])),
                  "kind %d par %g z0 %g: L1 to D=0 at T=0.5 = %.3e", kinds[ik], pars[ik], z0s[iz], l1);
        }
        CHECK(mono, "kind %d: L1 distance to D=0 falls with z0", kinds[ik]);
    }
}

static void test_chute(void)
{
    double zs[11], a[11], b[11], e = 0.0;
    segremix_exact s;
    int i;
    for (i = 0; i <= 10; i++) zs[i] = (double)i / 10.0;
    /* (6.10) behind the transition: steady in x, the column at time x/u0 */
    segremix_exact_chute(SEGREMIX_EXACT_HOMOGENEOUS, 0.55, 0.0, 0.0, 1.0, 0.1, 1.0, 0.7, 1.5, 11, zs, a);
    segremix_exact_init(&s, SEGREMIX_EXACT_HOMOGENEOUS, 0.55, 0.1);
    segremix_exact_point(&s, 0.7, 11, zs, b);
    for (i = 0; i <= 10; i++) e = fmax(e, absd(a[i] - b[i]));
    CHECK(e == 0.0, "chute x < u0 t: column at x/u0");
    segremix_exact_chute(SEGREMIX_EXACT_NORMAL, 0.5, 0.0, 0.0, 1.0, 0.1, 1.0, 2.5, 1.5, 11, zs, a);
    segremix_exact_init(&s, SEGREMIX_EXACT_NORMAL, 0.5, 0.1);
    segremix_exact_point(&s, 1.5, 11, zs, b);
    e = 0.0;
    for (i = 0; i <= 10; i++) e = fmax(e, absd(a[i] - b[i]));
    CHECK(e == 0.0, "chute x > u0 t: column at t");
    /* (6.11): the PDE phi_t + u0 phi_x = S (phi(1-phi))_z + D phi_zz away from x = u0 t,
       central differences (h = 1e-3: truncation ~1e-6 of terms of size ~10) */
    {
        double h = 1e-3, x = 0.6, t = 1.3, S = 1.0, D = 0.1, u0 = 1.0, r = 0.0;
        for (i = 1; i < 10; i++) {
            double z = zs[i], zz[3], p[3], pt[2], px[2], f0, f2;
            zz[0] = z - h; zz[1] = z; zz[2] = z + h;
            segremix_exact_chute(0, 0.55, 0.1, 10.0, S, D, u0, x, t, 3, zz, p);
            segremix_exact_chute(0, 0.55, 0.1, 10.0, S, D, u0, x, t + h, 1, &z, &pt[0]);
            segremix_exact_chute(0, 0.55, 0.1, 10.0, S, D, u0, x, t - h, 1, &z, &pt[1]);
            segremix_exact_chute(0, 0.55, 0.1, 10.0, S, D, u0, x + h, t, 1, &z, &px[0]);
            segremix_exact_chute(0, 0.55, 0.1, 10.0, S, D, u0, x - h, t, 1, &z, &px[1]);
            f0 = p[0] * (1.0 - p[0]);
            f2 = p[2] * (1.0 - p[2]);
            r = fmax(r, absd((pt[0] - pt[1]) / (2.0 * h) + u0 * (px[0] - px[1]) / (2.0 * h) -
                             S * (f2 - f0) / (2.0 * h) - D * (p[0] - 2.0 * p[1] + p[2]) / (h * h)));
        }
        CHECK(r < 1e-4, "chute (6.11): PDE residual %.2e", r);
        /* a column that entered at t_s has the mean 0.55 + 0.1 sin(10 t_s) */
        {
            double c[100], m = 0.0;
            int k;
            segremix_exact_init(&s, SEGREMIX_EXACT_HOMOGENEOUS, 0.55 + 0.1 * sin(10.0 * (t - x)), 0.1);
            segremix_exact_cells(&s, x, 100, c);
            for (k = 0; k < 100; k++) m += c[k] / 100.0;
            CHECK(absd(m - (0.55 + 0.1 * sin(10.0 * 0.7))) < 1e-13, "chute column mean %.15g", m);
        }
    }
}

static void test_errors(void)
{
    segremix_exact s;
    double z = 0.5, bad = 1.5, out[3] = {-7.0, -7.0, -7.0}, coef[4], p0[2] = {0.2, 0.3};
    CHECK(segremix_exact_steady_point(0.1, 0.5, 1, NULL, out) == SEGREMIX_ERR_NULL, "null z");
    CHECK(segremix_exact_steady_point(0.1, 0.5, 0, &z, out) == SEGREMIX_ERR_SIZE, "n = 0");
    CHECK(segremix_exact_steady_point(-0.1, 0.5, 1, &z, out) == SEGREMIX_ERR_PARAMS, "z0 < 0");
    CHECK(segremix_exact_steady_point(0.1, 1.5, 1, &z, out) == SEGREMIX_ERR_PHI, "phim > 1");
    CHECK(segremix_exact_steady_point(0.1, 0.5, 1, &bad, out) == SEGREMIX_ERR_DEPTH, "z > 1");
    CHECK(segremix_exact_init(&s, 7, 0.5, 0.1) == SEGREMIX_ERR_PARAMS, "bad kind");
    CHECK(segremix_exact_init(&s, 0, 0.5, 1e-7) == SEGREMIX_ERR_PARAMS, "z0 below Z0_MIN");
    CHECK(segremix_exact_init(&s, 1, 1.5, 0.1) == SEGREMIX_ERR_PARAMS, "z_r > 1");
    CHECK(segremix_exact_init(&s, 0, -0.5, 0.1) == SEGREMIX_ERR_PHI, "phim < 0");
    CHECK(segremix_exact_init_cells(&s, 0.01, 2, p0, 4, coef) == SEGREMIX_ERR_PARAMS, "cells z0 too small");
    segremix_exact_init(&s, 0, 0.5, 0.1);
    CHECK(segremix_exact_point(&s, -1.0, 1, &z, out) == SEGREMIX_ERR_DT, "T < 0");
    CHECK(segremix_exact_point(&s, 1.0, 1, &bad, out) == SEGREMIX_ERR_DEPTH, "z outside");
    CHECK(segremix_exact_cells(&s, 1.0, 0, out) == SEGREMIX_ERR_SIZE, "nz = 0");
    CHECK(segremix_exact_chute(0, 0.55, 0.5, 10.0, 1.0, 0.1, 1.0, 0.1, 0.257, 1, &z, out) == SEGREMIX_ERR_PHI,
          "chute inflow mean leaves [0,1]");
    CHECK(segremix_exact_chute(0, 0.55, 0.0, 0.0, 0.0, 0.1, 1.0, 0.1, 1.0, 1, &z, out) == SEGREMIX_ERR_PARAMS,
          "chute S = 0");
    CHECK(out[0] == -7.0 && out[1] == -7.0 && out[2] == -7.0, "outputs untouched on error");
    CHECK(segremix_exact_point(&s, 0.0, 1, &z, out) == SEGREMIX_OK && out[0] == 0.5, "T = 0 initial state");
    CHECK(segremix_exact_nterms(0.1, 1e-12) == -1, "nterms beyond MAX_TERMS: -1");
}

int main(int argc, char **argv)
{
    test_init(argc, argv);
    test_steady();
    test_two_ways();
    test_cole_hopf();
    test_cells_profile();
    test_shocks();
    test_continuity();
    test_chute();
    test_errors();
    return test_summary(argv[0]);
}
#else
int main(int argc, char **argv)
{
    test_init(argc, argv);
    CHECK(1, "SEGREMIX_NO_EXACT: nothing to test");
    return test_summary(argv[0]);
}
#endif
