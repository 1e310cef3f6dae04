/* examples/chute.c - plug flow in a semi-infinite chute (Gray & Chugunov 2006, section 6).
 *
 * The host a chute modeller would write: the flow has constant depth h = 1 and moves
 * downslope at u0 = 1 (non-dimensional, eq. 2.19), each of the nz layers is advected by a
 * first-order upwind finite-volume step, and segremix_step is called once per column per
 * time step (Lie splitting; w = NULL, since plug flow over a flat bed keeps the sigma
 * layers where they are). At x = 0 a hopper feeds material of the prescribed inflow
 * profile; at x = X it leaves. S_r = 1, D_r = 0.1 as in figures 9-11:
 *   homogeneous   phi_m = 0.55 initially and at the inflow (figure 9)
 *   graded        normally graded, fines above z_r = 0.5, initially and at the inflow
 *                 (figure 10, "reverse graded" in the text: ERRATA item 5)
 *   sinusoidal    phi_m = 0.55 initially, inflow phi_m = 0.55 + 0.1 sin(10 t) (figure 11)
 * In plug flow every column evolves alone (eq. 6.3), so the exact solution in the column
 * at x at time t is the laterally uniform one of section 5 at the column's age min(x, t)
 * (u0 = 1), started from the profile it entered with. That is computed here from the
 * Cole-Hopf series (5.35)-(5.40) with the ERRATA's corrected scaling (zeta = z/z0,
 * tau = S t/z0) and the exact layer averages int phi dz = dz/2 - z0 ln(omega_b/omega_a).
 *
 * Checks: at three resolutions (nx, nz, dt refined together) the L1 error against the
 * exact solution at t = 2 falls for every inflow, and the small-particle mass in the chute
 * changes by exactly what came in minus what went out, to round-off. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "tests/test.h"
#include <stdlib.h>

#define PI 3.14159265358979323846

enum { HOMOGENEOUS = 0, GRADED = 1, SINUSOIDAL = 2 };
static const char *case_name[] = {"homogeneous", "graded", "sinusoidal"};

static const double S_r = 1.0, D_r = 0.1, PHI_M = 0.55, Z_R = 0.5, X_LEN = 3.0, T_END = 2.0;

/* ---- the exact laterally uniform solution (section 5), unit depth ---- */

typedef struct exact1d {
    int graded;  /* 0: homogeneous phi_m; 1: fines above z_r */
    double phim; /* homogeneous mean */
    double z0, zeta0, chi_top;
} exact1d;

/* int_lo^hi e^{a s} sin(b s) ds, eq. (5.44) */
static double int_exp_sin(double a, double b, double lo, double hi)
{
    double fh = exp(a * hi) * (a * sin(b * hi) - b * cos(b * hi));
    double fl = exp(a * lo) * (a * sin(b * lo) - b * cos(b * lo));
    return (fh - fl) / (a * a + b * b);
}

static double coef_A(const exact1d *e, int n)
{
    double z0 = e->zeta0, b = n * PI / z0, sgn = (n % 2) ? -1.0 : 1.0, Bn;
    double Cn = 8.0 * n * PI / (z0 * z0 + 4.0 * n * n * PI * PI) * (1.0 - sgn * e->chi_top);
    if (!e->graded) {
        double psi = 2.0 * e->phim - 1.0;
        Bn = 8.0 * n * PI / (psi * psi * z0 * z0 + 4.0 * n * n * PI * PI) * (1.0 - sgn * exp(-psi * z0 / 2.0));
    } else {
        double zr = Z_R / e->z0;
        Bn = 2.0 / z0 * (int_exp_sin(0.5, b, 0.0, zr) + exp(zr) * int_exp_sin(-0.5, b, zr, z0));
    }
    return Bn - Cn;
}

/* omega(zeta, tau), eqs. (5.36), (5.37), (5.39) */
static double omega(const exact1d *e, double zeta, double tau)
{
    double z0 = e->zeta0, sh = sinh(z0 / 2.0);
    double w = e->chi_top * sinh(zeta / 2.0) / sh - sinh((zeta - z0) / 2.0) / sh;
    int n;
    for (n = 1; n < 100000; n++) {
        double lam = n * n * PI * PI / (z0 * z0) + 0.25, decay = exp(-lam * tau);
        if (decay < 1e-18 && n > 3) break;
        w += coef_A(e, n) * decay * sin(n * PI * zeta / z0);
    }
    return w;
}

static void exact_init(exact1d *e, int graded, double phim)
{
    e->graded = graded;
    e->phim = phim;
    e->z0 = D_r / S_r;
    e->zeta0 = 1.0 / e->z0;
    e->chi_top = graded ? exp(Z_R / e->z0 - e->zeta0 / 2.0) : exp(-(2.0 * phim - 1.0) * e->zeta0 / 2.0);
}

/* Exact layer averages at age t on nz layers. */
static void exact_layers(const exact1d *e, double t, int nz, double *phi)
{
    int k;
    double tau = S_r * t / e->z0, dz = 1.0 / nz;
    if (t <= 0.0) {
        for (k = 0; k < nz; k++) {
            double za = k * dz, zb = za + dz;
            phi[k] = !e->graded ? e->phim : (zb <= Z_R ? 0.0 : za >= Z_R ? 1.0 : (zb - Z_R) / dz);
        }
        return;
    }
    {
        double wa = omega(e, 0.0, tau);
        for (k = 0; k < nz; k++) {
            double wb = omega(e, (k + 1) * dz / e->z0, tau);
            phi[k] = (dz / 2.0 - e->z0 * log(wb / wa)) / dz;
            wa = wb;
        }
    }
}

/* ---- the host ---- */

/* Inflow mean of the sinusoidal case at time t (eq. 6.11). */
static double inflow_mean(int kase, double t)
{
    return kase == SINUSOIDAL ? PHI_M + 0.1 * sin(10.0 * t) : PHI_M;
}

/* Exact solution in the column at x, time t (plug flow, u0 = 1). */
static void exact_column(int kase, double x, double t, int nz, double *phi)
{
    exact1d e;
    if (x >= t) { exact_init(&e, kase == GRADED, PHI_M); exact_layers(&e, t, nz, phi); }
    else { exact_init(&e, kase == GRADED, inflow_mean(kase, t - x)); exact_layers(&e, x, nz, phi); }
}

typedef struct result { double l1, linf, balance, mass_scale; long calls, steps; int rc_bad; } result;

static result run_chute(int kase, int nx, int nz)
{
    result res;
    double dx = X_LEN / nx, dt = 0.5 * dx, lam = dt / dx, t = 0.0, h = 1.0;
    double *phi = (double *)malloc(sizeof(double) * (size_t)nx * nz);
    double *old = (double *)malloc(sizeof(double) * (size_t)nx * nz);
    double *in = (double *)malloc(sizeof(double) * (size_t)nz);
    double *ex = (double *)malloc(sizeof(double) * (size_t)nz);
    size_t wb = segremix_work_size(nz);
    void *work = malloc(wb);
    segremix_params p = segremix_params_default(S_r, D_r);
    double m0 = 0.0, m1 = 0.0, inflow = 0.0, outflow = 0.0;
    long nsteps = (long)(T_END / dt + 0.5), n;
    int i, k;
    exact1d e;
    memset(&res, 0, sizeof res);
    if (!phi || !old || !in || !ex || !work) { res.rc_bad = 1; return res; }
    exact_init(&e, kase == GRADED, PHI_M);
    exact_layers(&e, 0.0, nz, in);
    for (i = 0; i < nx; i++) memcpy(phi + (size_t)i * nz, in, sizeof(double) * (size_t)nz);
    for (i = 0; i < nx * nz; i++) m0 += phi[i];
    for (n = 0; n < nsteps; n++) {
        /* the hopper: the profile that enters during this step (its mid-time mean) */
        exact1d ei;
        exact_init(&ei, kase == GRADED, inflow_mean(kase, t + 0.5 * dt));
        exact_layers(&ei, 0.0, nz, in);
        memcpy(old, phi, sizeof(double) * (size_t)nx * nz);
        for (k = 0; k < nz; k++) {
            inflow += lam * in[k];
            outflow += lam * old[(size_t)(nx - 1) * nz + k];
        }
        for (i = 0; i < nx; i++) {
            const double *up = i > 0 ? old + (size_t)(i - 1) * nz : in;
            double *c = phi + (size_t)i * nz;
            for (k = 0; k < nz; k++) c[k] = old[(size_t)i * nz + k] + lam * (up[k] - old[(size_t)i * nz + k]);
            if (segremix_step(&p, nz, h, dt, c, NULL, work) != SEGREMIX_OK) res.rc_bad++;
            res.calls++;
        }
        t += dt;
    }
    res.steps = nsteps;
    for (i = 0; i < nx * nz; i++) m1 += phi[i];
    /* masses in units of dx h/nz per layer cell */
    res.balance = fabs((m1 - m0) - (inflow - outflow)) / (m0 > 1 ? m0 : 1);
    res.mass_scale = m0;
    for (i = 0; i < nx; i++) {
        exact_column(kase, (i + 0.5) * dx, t, nz, ex);
        for (k = 0; k < nz; k++) {
            double d = fabs(phi[(size_t)i * nz + k] - ex[k]);
            res.l1 += d * dx / nz / X_LEN;
            if (d > res.linf) res.linf = d;
        }
    }
    free(phi); free(old); free(in); free(ex); free(work);
    return res;
}

int main(int argc, char **argv)
{
    static const int NX[3] = {60, 120, 240}, NZ[3] = {20, 40, 80};
    int kase, r;
    test_init(argc, argv);
    {
        /* the reference itself: at large age it is the steady state (3.4), and the series
           keeps the mean of the initial profile */
        exact1d e;
        double a[40], b[40], ma = 0, err = 0;
        int k;
        exact_init(&e, 0, PHI_M);
        exact_layers(&e, 20.0, 40, a);
        segremix_steady_state(40, D_r / S_r, PHI_M, b);
        for (k = 0; k < 40; k++) { err = fabs(a[k] - b[k]) > err ? fabs(a[k] - b[k]) : err; }
        CHECK(err < 1e-12, "exact series at t = 20 equals segremix_steady_state (max diff %.2e)", err);
        exact_init(&e, 1, PHI_M);
        exact_layers(&e, 0.05, 40, a);
        for (k = 0; k < 40; k++) ma += a[k] / 40;
        CHECK(fabs(ma - (1 - Z_R)) < 1e-12, "graded series at t = 0.05 keeps the mean %.2f (%.2e)", 1 - Z_R,
              fabs(ma - (1 - Z_R)));
    }
#ifdef SEGREMIX_EXACT_Z0_MIN
    {
        /* the library's exact solutions (segremix_exact_*, independent code: image/Fourier
           forms with scaled coefficients) against the series above */
        static const double ts[4] = {0.01, 0.1, 0.5, 2.0};
        double a[40], b[40], diff = 0.0;
        int kind, j, k, rc = 0;
        for (kind = 0; kind < 2; kind++)
            for (j = 0; j < 4; j++) {
                segremix_exact s;
                exact1d e;
                exact_init(&e, kind == 1, PHI_M);
                exact_layers(&e, ts[j], 40, a);
                rc |= segremix_exact_init(&s, kind == 1 ? SEGREMIX_EXACT_NORMAL : SEGREMIX_EXACT_HOMOGENEOUS,
                                          kind == 1 ? Z_R : PHI_M, D_r / S_r);
                rc |= segremix_exact_cells(&s, S_r * ts[j], 40, b);
                for (k = 0; k < 40; k++) diff = fabs(a[k] - b[k]) > diff ? fabs(a[k] - b[k]) : diff;
            }
        printf("chute: this file's series against segremix_exact_cells: max difference %.2e\n", diff);
        /* both evaluate the same convergent series to ~1e-13 (tests/test_exact.c); 1e-11
           leaves room for the ln(omega_b/omega_a) cancellation in thin layers */
        CHECK(rc == 0 && diff < 1e-11, "reference agrees with segremix_exact_cells (%.2e)", diff);
    }
#endif
    printf("chute: plug flow u0 = 1, S_r = %g, D_r = %g, x in [0, %g], t = %g; first-order upwind + segremix_step, "
           "dt = dx/2\n", S_r, D_r, X_LEN, T_END);
    for (kase = 0; kase < 3; kase++) {
        double l1[3];
        for (r = 0; r < 3; r++) {
            result res = run_chute(kase, NX[r], NZ[r]);
            l1[r] = res.l1;
            printf("  %-11s nx %3d nz %2d  L1 error %.3e  max error %.3e  |dM - (in - out)| / M %.1e\n",
                   case_name[kase], NX[r], NZ[r], res.l1, res.linf, res.balance);
            CHECK(res.rc_bad == 0, "%s: every segremix_step call succeeded", case_name[kase]);
            /* round-off: each step may shift the total by a few ulps (the column steps'
               rounding is not unbiased), accumulated linearly: 16 eps per step */
            CHECK(res.balance < 16.0 * res.steps * 2.220446e-16,
                  "%s nx %d: mass in + mass out balance to round-off (%.1e < 16 eps x %ld steps)", case_name[kase],
                  NX[r], res.balance, res.steps);
        }
        printf("  %-11s observed order %.2f, %.2f\n", case_name[kase], log(l1[0] / l1[1]) / log(2.0),
               log(l1[1] / l1[2]) / log(2.0));
        CHECK(l1[1] < l1[0] && l1[2] < l1[1], "%s: L1 error falls with resolution (%.3e, %.3e, %.3e)",
              case_name[kase], l1[0], l1[1], l1[2]);
    }
    return test_summary(argv[0]);
}
