/* tests/test_extreme.c - the stiff and extreme table of issue 4, fast rows.
 *
 * Every row states what it checks and measures it; -v prints every check with
 * its measured figure. The slow sweeps (10^6-step runs, the printed table for
 * docs/stability.md) are in tests/check_stability.c and tests/check_longrun.c.
 *
 * Tolerances, and why:
 *  - mass: one explicit Godunov sub-step updates each cell as phi += r(F_k - F_k+1)
 *    and one flux-form diffusion solve does the same with its fluxes; each update
 *    rounds by at most eps*|phi| <= eps, so a call with n sub-steps may change
 *    sum(phi) by at most about 2 n nz eps. We allow MASS_C*(n+2)*nz*eps, MASS_C=4.
 *  - bounds: exact. 0 <= phi <= 1 is a guarantee, not an approximation.
 *  - monotone data: a column that is non-increasing in z stays non-increasing
 *    for the PDE (phi_z solves a linear parabolic equation whose boundary values
 *    -S phi(1-phi)/D are <= 0), and for the discrete scheme (monotone Godunov
 *    step; the backward-Euler matrix on differences is an M-matrix). We allow a
 *    rise of 4 eps for the rounding of each difference.
 *  - interior extrema: for the PDE the number of sign changes of phi_z never
 *    grows, except that each boundary may add one; we allow initial + 2.
 *  - symmetry: the flipped problem is the same computation on 1 - phi; 1 - phi
 *    rounds by eps per cell and each sub-step is a contraction up to O(1)
 *    factors, so SYM_C*(n+2)*eps with SYM_C = 16; at equilibrium the profile's
 *    sensitivity to its mean is up to nz (a sharp front moves by d(mean)/dz),
 *    so 16*nz*eps there.
 *  - backward-Euler reference: the cosine-mode solution computed in long double;
 *    the step's solve is a diagonally dominant (M-matrix) tridiagonal solve,
 *    backward stable componentwise; we allow 64*nz*eps*(n+1). */
#ifndef STAB_EXTERNAL_IMPL /* make fastmath links an implementation built with -ffast-math */
#define SEGREMIX_IMPLEMENTATION
#endif
#include "segremix.h"
#include "test.h"
#include "stab_common.h"
#include <stdlib.h>

#define MASS_C 4.0
#define SYM_C 16.0

static double mass_tol(int n, int nz) { return MASS_C * (double)(n + 2) * (double)nz * STAB_EPS; }

/* Worst figures per row, printed at the end (the table in docs/ comes from check_stability). */
static double worst_mass = 0.0, worst_sym = 0.0, worst_rise = 0.0;

/* One call with every generic guarantee checked:
 * rc OK, finite, in [0,1], mass, substeps <= cap, symmetry against the
 * flipped problem. Returns the stats; out receives the result. */
static segremix_stats call_checked(const char *row, const segremix_params *p, int nz, double h,
                                   double dt, const double *phi0, const double *w, double *out)
{
    size_t wb = segremix_work_size(nz);
    void *work = malloc(wb ? wb : 1);
    double *flip = stab_alloc((size_t)nz), *wf = w ? stab_alloc((size_t)nz + 1) : NULL;
    segremix_stats st, st2;
    long double m0, m1;
    double dm, tol, se, stol;
    int rc, rc2, k;
    memset(&st, 0, sizeof st);
    memset(&st2, 0, sizeof st2);
    memcpy(out, phi0, (size_t)nz * sizeof(double));
    rc = segremix_step_ex(p, nz, h, dt, out, w, work, wb, &st);
    CHECK(rc == SEGREMIX_OK, "%s: rc %d (%s) nz=%d h=%g dt=%g S=%g D=%g", row, rc,
          segremix_result_string(rc), nz, h, dt, p->S, p->D);
    CHECK(stab_in_unit(out, nz), "%s: result finite and in [0,1] (nz=%d)", row, nz);
    CHECK(st.substeps >= 0 && st.substeps <= p->max_substeps,
          "%s: substeps %d within cap %d", row, st.substeps, p->max_substeps);
    /* mass: sum over the host's intermediate layers of thickness*phi */
    if (w) {
        long double dz = (long double)h / nz;
        m0 = 0.0L;
        for (k = 0; k < nz; k++) {
            long double wl = k == 0 ? 0.0L : (long double)w[k];
            long double wu = k == nz - 1 ? 0.0L : (long double)w[k + 1];
            m0 += (dz + (long double)dt * (wu - wl)) * (long double)phi0[k];
        }
        m0 /= dz;
    } else {
        m0 = stab_sum(phi0, nz);
    }
    m1 = stab_sum(out, nz);
    dm = (double)fabsl(m1 - m0);
    tol = mass_tol(st.substeps, nz);
    if (dm / ((double)nz * STAB_EPS) > worst_mass)
        worst_mass = dm / ((double)nz * STAB_EPS);
    CHECK(dm <= tol, "%s: |mass change| %.3g <= %.3g (= %.1f nz eps, substeps %d, regime %d)", row,
          dm, tol, dm / ((double)nz * STAB_EPS), st.substeps, st.regime);
    /* symmetry */
    stab_flip_phi(phi0, flip, nz);
    if (w) stab_flip_w(w, wf, nz);
    rc2 = segremix_step_ex(p, nz, h, dt, flip, wf, work, wb, &st2);
    se = stab_sym_err(out, flip, nz);
    stol = st.regime == 2 ? 16.0 * (double)nz * STAB_EPS
                          : SYM_C * (double)(st.substeps + 2) * STAB_EPS * (st.regime == 1 ? (double)nz : 1.0);
    if (se / STAB_EPS > worst_sym) worst_sym = se / STAB_EPS;
    CHECK(rc2 == rc && st2.substeps == st.substeps && st2.regime == st.regime,
          "%s: flipped call rc %d substeps %d regime %d (direct %d %d %d)", row, rc2, st2.substeps,
          st2.regime, rc, st.substeps, st.regime);
    CHECK(se <= stol, "%s: symmetry phi->1-phi flipped: %.3g <= %.3g (%.1f eps)", row, se, stol,
          se / STAB_EPS);
    free(work);
    free(flip);
    free(wf);
    return st;
}

/* ---- row: S = D = 0 is the identity, bit for bit ---- */
static void row_identity(void)
{
    int nz = 37, pr;
    double *phi = stab_alloc(37), *out = stab_alloc(37);
    segremix_params p = segremix_params_default(0.0, 0.0);
    for (pr = 0; pr < STAB_NPROFILES; pr++) {
        stab_profile(pr, phi, nz, 7u + (unsigned)pr);
        call_checked("S=D=0", &p, nz, 1.0, 1e3, phi, NULL, out);
        CHECK(memcmp(phi, out, (size_t)nz * sizeof(double)) == 0,
              "S=D=0 %s: identity bit for bit", stab_profile_name(pr));
    }
    free(phi);
    free(out);
}

/* ---- row: S = 0, pure diffusion, against the exact backward-Euler cosine modes ---- */
static void row_pure_diffusion(void)
{
    static const double dnum[] = {1e-3, 1e-2, 1e-1, 1, 10, 1e2, 1e3, 1e4, 1e6, 1e8, 1e10, 1e12};
    int nz = 48, i, pr;
    double h = 0.7, dt = 0.25, worst = 0.0;
    double *phi = stab_alloc(48), *out = stab_alloc(48), *ref = stab_alloc(48);
    for (i = 0; i < (int)(sizeof dnum / sizeof dnum[0]); i++) {
        double D = dnum[i] * h * h / (dt * (double)nz * (double)nz);
        double lam = D * dt / ((h / nz) * (h / nz));
        segremix_params p = segremix_params_default(0.0, D);
        for (pr = 0; pr < STAB_NPROFILES; pr++) {
            segremix_stats st;
            double err, tol, rise0, g1, dev0 = 0.0, dev1 = 0.0;
            long double mean;
            int k, n;
            char row[96];
            sprintf(row, "S=0 Dnum=%g %s", dnum[i], stab_profile_name(pr));
            stab_profile(pr, phi, nz, 11u + (unsigned)pr);
            st = call_checked(row, &p, nz, h, dt, phi, NULL, out);
            n = st.substeps < 1 ? 1 : st.substeps;
            stab_be_diffusion_ref(phi, ref, nz, lam, n);
            err = stab_max_diff(out, ref, nz);
            tol = 64.0 * (double)nz * STAB_EPS * (double)(n + 1);
            if (err > worst) worst = err;
            CHECK(err <= tol, "%s: |phi - exact BE cosine modes (%d step)| %.3g <= %.3g", row, n, err,
                  tol);
            /* pure diffusion of monotone data stays monotone (both directions) */
            rise0 = stab_max_rise(phi, nz);
            if (rise0 == 0.0) {
                double r = stab_max_rise(out, nz);
                if (r > worst_rise) worst_rise = r;
                CHECK(r <= 4.0 * STAB_EPS, "%s: non-increasing stays non-increasing (rise %.3g)", row, r);
            }
            CHECK(stab_total_variation(out, nz) <= stab_total_variation(phi, nz) + 4.0 * nz * STAB_EPS,
                  "%s: total variation does not grow (%.17g -> %.17g)", row,
                  stab_total_variation(phi, nz), stab_total_variation(out, nz));
            /* large-dt limit: the deviation from the mean shrinks at least by the
             * slowest nonzero mode's factor g1 = 1/(1 + lam 4 sin^2(pi/2nz)) */
            mean = stab_sum(phi, nz) / nz;
            g1 = 1.0 / (1.0 + lam / n * 4.0 * pow(sin(3.14159265358979323846 / (2.0 * nz)), 2.0));
            for (k = 0; k < nz; k++) {
                double a = fabs(phi[k] - (double)mean), b = fabs(out[k] - (double)mean);
                if (a > dev0) dev0 = a;
                if (b > dev1) dev1 = b;
            }
            /* L-inf of the mean-free part is bounded by sqrt(nz) * its L2, which decays by g1^n */
            CHECK(dev1 <= sqrt((double)nz) * pow(g1, (double)n) * dev0 * 2.0 + tol,
                  "%s: distance to the uniform steady state %.3g <= decay bound %.3g", row, dev1,
                  sqrt((double)nz) * pow(g1, (double)n) * dev0 * 2.0 + tol);
        }
    }
    if (test__verbose) printf("  pure diffusion: worst |phi - BE reference| = %.3g\n", worst);
    free(phi);
    free(out);
    free(ref);
}

/* ---- row: D = 0, pure segregation: explicit Godunov reference and the sharp steady state ---- */
static void row_pure_segregation(void)
{
    static const double cnum[] = {1e-3, 0.1, 0.5, 0.9, 1.0, 5.0, 30.0};
    int nz = 40, i, pr, k;
    double h = 1.0, dt = 1.0;
    double *phi = stab_alloc(40), *out = stab_alloc(40), *ref = stab_alloc(40);
    for (i = 0; i < (int)(sizeof cnum / sizeof cnum[0]); i++) {
        double S = cnum[i] * h / (dt * nz);
        segremix_params p = segremix_params_default(S, 0.0);
        for (pr = 0; pr < STAB_NPROFILES; pr++) {
            segremix_stats st;
            double err;
            char row[96];
            sprintf(row, "D=0 C=%g %s", cnum[i], stab_profile_name(pr));
            stab_profile(pr, phi, nz, 21u + (unsigned)pr);
            st = call_checked(row, &p, nz, h, dt, phi, NULL, out);
            if (st.regime != 0) continue;
            memcpy(ref, phi, sizeof(double) * 40);
            stab_godunov_ref(ref, nz, S, h, dt, st.substeps < 1 ? 1 : st.substeps);
            err = stab_max_diff(out, ref, nz);
            CHECK(err <= 8.0 * (double)(st.substeps + 1) * STAB_EPS,
                  "%s: equals %d explicit Godunov sub-steps (reference here): %.3g", row, st.substeps,
                  err);
            if (stab_max_rise(phi, nz) == 0.0)
                CHECK(stab_max_rise(out, nz) <= 4.0 * STAB_EPS,
                      "%s: non-increasing data stays non-increasing (%.3g)", row,
                      stab_max_rise(out, nz));
            CHECK(stab_sign_changes(out, nz, 4.0 * STAB_EPS) <=
                      stab_sign_changes(phi, nz, 4.0 * STAB_EPS) + 2,
                  "%s: no new interior extrema (%d -> %d)", row, stab_sign_changes(phi, nz, 4.0 * STAB_EPS),
                  stab_sign_changes(out, nz, 4.0 * STAB_EPS));
        }
    }
    /* Homogeneous phim with D = 0: shocks meet at t = 1/S at z = phim (5.47); after
     * t = 3/S the column is the sharp steady state (z0 = 0): 1 below, 0 above, one
     * partial cell. Small steps, so all explicit. */
    {
        double S = 1.0, phim = 0.3125 + 0.01, dtt = 0.2 / (S * nz), t = 0.0;
        segremix_params p = segremix_params_default(S, 0.0);
        int rc = SEGREMIX_OK;
        void *work = malloc(segremix_work_size(nz));
        for (k = 0; k < nz; k++) phi[k] = phim;
        while (t < 3.0 / S && rc == SEGREMIX_OK) {
            rc = segremix_step(&p, nz, 1.0, dtt, phi, NULL, work);
            t += dtt;
        }
        segremix_steady_state(nz, 0.0, (double)(stab_sum(phi, nz) / nz), ref);
        CHECK(rc == SEGREMIX_OK && stab_max_diff(phi, ref, nz) <= 64.0 * STAB_EPS,
              "D=0 homogeneous phim=%g, t=3/S: sharp steady state reached (%.3g)", phim,
              stab_max_diff(phi, ref, nz));
        for (k = 0; k < nz; k++) ref[k] = (double)k < phim * nz - 1.0 ? 1.0 : ((double)k > phim * nz ? 0.0 : -1.0);
        /* The layers that are pure in the sharp state: within a few ulps of 0 or 1. Not bit
         * for bit: a layer at 1 - delta gains c delta per sub-step, which rounds away once it
         * is below half an ulp, so the approach to 1 stalls 1-2 ulps short (measured: 1 ulp,
         * 2.2e-16); the mass that holds is kept by the compensated update. */
        for (k = 0; k < nz; k++)
            if (ref[k] >= 0.0 && fabs(phi[k] - ref[k]) > 4.0 * STAB_EPS) break;
        CHECK(k == nz, "D=0: the layers of the sharp steady state are pure to 4 eps (first impure %d: %.3g)", k,
              k < nz ? phi[k] - ref[k] : 0.0);
        free(work);
    }
    free(phi);
    free(out);
    free(ref);
}

/* ---- row: diffusion numbers 1e-3..1e12 x Courant numbers 1e-3..1e6 ---- */
static void row_sweep(void)
{
    int nz = 50, i, j, pr, k;
    double h = 1.0, dt = 1.0;
    double *phi = stab_alloc(50), *out = stab_alloc(50), *ref = stab_alloc(50);
    for (i = -3; i <= 12; i++) {
        for (j = -3; j <= 6; j++) {
            double dnum = pow(10.0, (double)i), cnum = pow(10.0, (double)j);
            double D = dnum * h * h / (dt * nz * nz), S = cnum * h / (dt * nz);
            segremix_params p = segremix_params_default(S, D);
            double sdt_h = S * dt / h;
            int need = (int)ceil(cnum / p.courant);
            for (pr = 0; pr < STAB_NPROFILES; pr++) {
                segremix_stats st;
                char row[128];
                sprintf(row, "Dnum=1e%d C=1e%d %s", i, j, stab_profile_name(pr));
                stab_profile(pr, phi, nz, 31u + (unsigned)pr);
                st = call_checked(row, &p, nz, h, dt, phi, NULL, out);
                if (sdt_h >= p.relax_after) {
                    CHECK(st.regime == 2, "%s: S dt/h = %g >= relax_after: regime %d == 2", row, sdt_h, st.regime);
                } else if (need <= p.max_substeps) {
                    CHECK(st.regime == 0 && st.substeps == need,
                          "%s: explicit with ceil(C/courant) = %d sub-steps (got %d, regime %d)", row,
                          need, st.substeps, st.regime);
                } else {
                    CHECK(st.regime == 1 && st.substeps <= p.max_substeps,
                          "%s: coarse grid after max_substeps (regime %d, substeps %d)", row, st.regime, st.substeps);
                    CHECK(st.coarsen == (int)ceil((double)need / p.max_substeps),
                          "%s: coarsened by ceil(n/max_substeps) (got %d)", row, st.coarsen);
                }
                /* uniform initial data: phi_z starts 0 and its boundary values are <= 0,
                 * so the exact solution is non-increasing in z; so is any monotone data
                 * that starts non-increasing. */
                if (stab_max_rise(phi, nz) == 0.0) {
                    double r = stab_max_rise(out, nz);
                    if (r > worst_rise) worst_rise = r;
                    CHECK(r <= 4.0 * STAB_EPS, "%s: non-increasing stays non-increasing (rise %.3g)", row, r);
                }
                CHECK(stab_sign_changes(out, nz, 4.0 * STAB_EPS) <=
                          stab_sign_changes(phi, nz, 4.0 * STAB_EPS) + 2,
                      "%s: no new interior extrema (%d -> %d)", row,
                      stab_sign_changes(phi, nz, 4.0 * STAB_EPS), stab_sign_changes(out, nz, 4.0 * STAB_EPS));
                /* large-dt limit: the steady state (3.4) with the column's own mean */
                if (st.regime == 2) {
                    double mean = (double)(stab_sum(phi, nz) / nz), e;
                    segremix_steady_state(nz, D / (S * h), mean, ref);
                    e = stab_max_diff(out, ref, nz);
                    CHECK(e <= 8.0 * nz * STAB_EPS, "%s: equals segremix_steady_state(z0=%g, mean): %.3g",
                          row, D / (S * h), e);
                }
                for (k = 0; k < nz; k++)
                    if (phi[k] != 0.0) break;
                if (k == nz)
                    CHECK(stab_max_diff(out, phi, nz) == 0.0, "%s: pure coarse stays pure", row);
            }
            /* pure phases stay pure bit for bit */
            for (k = 0; k < nz; k++) phi[k] = 1.0;
            call_checked("pure fines", &p, nz, h, dt, phi, NULL, out);
            for (k = 0; k < nz; k++)
                if (out[k] != 1.0) break;
            CHECK(k == nz, "Dnum=1e%d C=1e%d: pure fines stay pure (first bad %d)", i, j, k);
            for (k = 0; k < nz; k++) phi[k] = 0.0;
            call_checked("pure coarse", &p, nz, h, dt, phi, NULL, out);
            for (k = 0; k < nz; k++)
                if (out[k] != 0.0 || signbit(out[k])) break;
            CHECK(k == nz, "Dnum=1e%d C=1e%d: pure coarse stays +0 (first bad %d)", i, j, k);
        }
    }
    free(phi);
    free(out);
    free(ref);
}

/* ---- row: many steps at the extremes of the sweep: still bounded and conservative ---- */
static void row_sweep_repeated(void)
{
    static const double dn[] = {1e-3, 1.0, 1e12}, cn[] = {1e-3, 1.0, 60.0, 1e6};
    int nz = 24, i, j, s, pr = STAB_RANDOM;
    double *phi = stab_alloc(24), *out = stab_alloc(24);
    void *work = malloc(segremix_work_size(24));
    for (i = 0; i < 3; i++)
        for (j = 0; j < 4; j++) {
            double D = dn[i] / (nz * nz), S = cn[j] / nz;
            segremix_params p = segremix_params_default(S, D);
            long double m0;
            int rc = 0, bad = 0, subs = 0;
            segremix_stats st;
            memset(&st, 0, sizeof st);
            stab_profile(pr, phi, nz, 99u);
            m0 = stab_sum(phi, nz);
            for (s = 0; s < 2000; s++) {
                rc |= segremix_step_ex(&p, nz, 1.0, 1.0, phi, NULL, work, segremix_work_size(nz), &st);
                subs += st.substeps + 2;
                if (!stab_in_unit(phi, nz)) bad++;
            }
            CHECK(rc == 0 && bad == 0, "2000 steps Dnum=%g C=%g: rc %d, %d out-of-bounds steps", dn[i], cn[j], rc, bad);
            CHECK((double)fabsl(stab_sum(phi, nz) - m0) <= MASS_C * (double)subs * nz * STAB_EPS,
                  "2000 steps Dnum=%g C=%g: mass drift %.3g <= %.3g", dn[i], cn[j],
                  (double)fabsl(stab_sum(phi, nz) - m0), MASS_C * (double)subs * nz * STAB_EPS);
            (void)out;
        }
    free(work);
    free(phi);
    free(out);
}

/* ---- row: depths 1 .. 1e-12 with a fixed dt, one thinning column ---- */
static void row_depths(void)
{
    int nz = 30, i, k;
    double S = 0.01, D = 1e-6, dt = 0.01; /* m/s, m^2/s, s: a laboratory chute */
    double *phi = stab_alloc(30), *out = stab_alloc(30), *ref = stab_alloc(30);
    segremix_params p = segremix_params_default(S, D);
    long double mean0;
    stab_profile(STAB_NORMAL, phi, nz, 1u);
    for (k = 0; k < nz; k++) phi[k] = 0.2 + 0.6 * phi[k];
    mean0 = stab_sum(phi, nz) / nz;
    for (i = 0; i <= 48; i++) {
        double h = pow(10.0, -(double)i / 4.0);
        segremix_stats st;
        char row[64];
        sprintf(row, "depth h=%.3g", h);
        st = call_checked(row, &p, nz, h, dt, phi, NULL, out);
        if (S * dt / h >= p.relax_after) {
            segremix_steady_state(nz, D / (S * h), (double)(stab_sum(phi, nz) / nz), ref);
            CHECK(st.regime == 2 && stab_max_diff(out, ref, nz) <= 8.0 * nz * STAB_EPS,
                  "%s: S dt/h=%g: regime %d and steady state (%.3g)", row, S * dt / h, st.regime,
                  stab_max_diff(out, ref, nz));
        }
        memcpy(phi, out, sizeof(double) * 30);
    }
    CHECK((double)fabsl(stab_sum(phi, nz) / nz - mean0) <= 49.0 * MASS_C * 66.0 * STAB_EPS,
          "thinning column 1..1e-12: mean drift %.3g over 49 calls",
          (double)fabsl(stab_sum(phi, nz) / nz - mean0));
    free(phi);
    free(out);
    free(ref);
}

/* ---- row: z0 = D/(S h) from 1e-8 to 1e8 and phim near 0 and 1, through the step ---- */
static void row_z0_phim(void)
{
    static const double phims[] = {1e-12, 1e-6, 0.3, 0.5, 1.0 - 1e-6, 1.0 - 1e-12};
    int nz = 32, i, j, k;
    double *phi = stab_alloc(32), *out = stab_alloc(32), *ref = stab_alloc(32);
    for (i = -8; i <= 8; i++)
        for (j = 0; j < 6; j++) {
            double z0 = pow(10.0, (double)i), S = 1.0, D = z0 * S * 1.0;
            segremix_params p = segremix_params_default(S, D);
            static const double dts[] = {1e-3, 0.05, 1.0, 100.0};
            int d;
            for (d = 0; d < 4; d++) {
                segremix_stats st;
                char row[96];
                sprintf(row, "z0=1e%d phim=%.17g dt=%g", i, phims[j], dts[d]);
                for (k = 0; k < nz; k++) phi[k] = phims[j];
                st = call_checked(row, &p, nz, 1.0, dts[d], phi, NULL, out);
                CHECK(stab_max_rise(out, nz) <= 4.0 * STAB_EPS, "%s: homogeneous start stays non-increasing (%.3g)",
                      row, stab_max_rise(out, nz));
                if (st.regime == 2) {
                    segremix_steady_state(nz, z0, phims[j], ref);
                    CHECK(stab_max_diff(out, ref, nz) <= 8.0 * nz * STAB_EPS, "%s: steady state (%.3g)", row,
                          stab_max_diff(out, ref, nz));
                }
            }
        }
    free(phi);
    free(out);
    free(ref);
}

/* ---- row: segremix_steady_state itself against the long-double reference ---- */
static void row_steady_state(void)
{
    static const double phims[] = {0.0, 1e-12, 1e-6, 0.3, 0.5, 0.55, 1.0 - 1e-6, 1.0 - 1e-12, 1.0};
    static const int nzs[] = {1, 2, 3, 17, 64};
    int a, i, j, k;
    double worst = 0.0;
    double *phi = stab_alloc(64), *ref = stab_alloc(64), *fl = stab_alloc(64);
    for (a = 0; a < 5; a++)
        for (i = -8; i <= 9; i++)
            for (j = 0; j < 9; j++) {
                int nz = nzs[a], rc;
                double z0 = i == 9 ? HUGE_VAL : pow(10.0, (double)i), e, mean_err, tol;
                if (i == -8 && a == 0) z0 = 0.0;
                rc = segremix_steady_state(nz, z0, phims[j], phi);
                CHECK(rc == SEGREMIX_OK && stab_in_unit(phi, nz), "steady nz=%d z0=%g phim=%.17g: rc %d, in [0,1]",
                      nz, z0, phims[j], rc);
                stab_steady_ref(nz, z0, phims[j], ref);
                e = stab_max_diff(phi, ref, nz);
                /* cell averages of a function with values in [0,1]: a few eps absolute,
                 * times nz where a front sits inside one cell (the average moves by
                 * nz * (error in the front position)) */
                tol = 16.0 * nz * STAB_EPS;
                if (e > worst) worst = e;
                CHECK(e <= tol, "steady nz=%d z0=%g phim=%.17g: |phi - long-double reference| %.3g <= %.3g", nz, z0,
                      phims[j], e, tol);
                mean_err = fabs((double)(stab_sum(phi, nz) / nz) - phims[j]);
                CHECK(mean_err <= 4.0 * nz * STAB_EPS, "steady nz=%d z0=%g phim=%.17g: mean error %.3g", nz, z0,
                      phims[j], mean_err);
                CHECK(stab_max_rise(phi, nz) <= 0.0, "steady nz=%d z0=%g phim=%.17g: non-increasing (rise %.3g)",
                      nz, z0, phims[j], stab_max_rise(phi, nz));
                segremix_steady_state(nz, z0, 1.0 - phims[j], fl);
                CHECK(stab_sym_err(phi, fl, nz) <= 16.0 * nz * STAB_EPS,
                      "steady nz=%d z0=%g phim=%.17g: symmetric to 1-phim flipped (%.3g)", nz, z0, phims[j],
                      stab_sym_err(phi, fl, nz));
                if (phims[j] == 0.0 || phims[j] == 1.0)
                    for (k = 0; k < nz; k++)
                        CHECK(phi[k] == phims[j], "steady phim=%g: pure, bit for bit", phims[j]);
                (void)k;
            }
    if (test__verbose) printf("  steady state: worst |phi - reference| = %.3g\n", worst);
    free(phi);
    free(ref);
    free(fl);
}

/* ---- row: sharp data at nz = 1, 2, 3 and nz = 1e5 ---- */
static void row_small_and_large_nz(void)
{
    static const int nzs[] = {1, 2, 3};
    int a, pr, k;
    double *phi = stab_alloc(100000), *out = stab_alloc(100000);
    for (a = 0; a < 3; a++) {
        int nz = nzs[a];
        double cn;
        for (cn = 1e-3; cn <= 1e6; cn *= 10.0) {
            segremix_params p = segremix_params_default(cn / nz, 0.1 / (nz * nz));
            for (pr = 0; pr < STAB_NPROFILES; pr++) {
                char row[64];
                sprintf(row, "nz=%d C=%g %s", nz, cn, stab_profile_name(pr));
                stab_profile(pr, phi, nz, 5u + (unsigned)pr);
                call_checked(row, &p, nz, 1.0, 1.0, phi, NULL, out);
                if (nz == 1)
                    CHECK(memcmp(phi, out, sizeof(double)) == 0, "%s: nz=1 unchanged bit for bit", row);
            }
        }
    }
    {
        int nz = 100000;
        double cnums[] = {0.5, 10.0, 1e5};
        int c;
        for (c = 0; c < 3; c++) {
            segremix_params p = segremix_params_default(cnums[c] / nz, 1e2 / ((double)nz * nz));
            segremix_stats st;
            char row[64];
            sprintf(row, "nz=1e5 C=%g random", cnums[c]);
            stab_profile(STAB_RANDOM, phi, nz, 3u);
            st = call_checked(row, &p, nz, 1.0, 1.0, phi, NULL, out);
            (void)st;
            for (k = 0; k < nz; k++) phi[k] = 0.45;
            sprintf(row, "nz=1e5 C=%g uniform", cnums[c]);
            call_checked(row, &p, nz, 1.0, 1.0, phi, NULL, out);
            CHECK(stab_max_rise(out, nz) <= 4.0 * STAB_EPS, "%s: stays non-increasing (%.3g)", row,
                  stab_max_rise(out, nz));
        }
    }
    free(phi);
    free(out);
}

/* ---- row: host velocities w: remap conserves sum(thickness*phi), uniform stays uniform ---- */
static void row_host_w(void)
{
    int nz = 40, k, kind, pr;
    double h = 1.0, dt = 1.0, S = 0.01;
    double *phi = stab_alloc(40), *out = stab_alloc(40), *w = stab_alloc(41), *ref = stab_alloc(40);
    static const double mult[] = {1.0, 5.0, 20.0, 200.0};
    for (kind = 0; kind < 4 * 4 * 2; kind++) {
        double m = mult[kind % 4], sgn = (kind / 16) ? -1.0 : 1.0, amp;
        int pattern = (kind / 4) % 4;
        stab_rng r;
        r.s = 1234567u + (unsigned)kind;
        /* amplitude m*S, but capped so every layer keeps a positive thickness:
         * |dt (w[k+1]-w[k])| <= 0.9 h/nz */
        amp = m * S;
        if (2.0 * amp * dt > 0.9 * h / nz) amp = 0.45 * h / (nz * dt);
        for (k = 0; k <= nz; k++) {
            double v = 0.0;
            switch (pattern) {
            case 0: v = amp; break;                                   /* uniform upward/downward flux */
            case 1: v = (k & 1) ? amp : -amp; break;                  /* alternating face to face */
            case 2: v = amp * (2.0 * stab_uniform(&r) - 1.0); break;  /* random */
            default: v = amp * sin(6.283185307179586 * k / nz); break; /* smooth, both signs */
            }
            w[k] = sgn * v;
        }
        w[0] = 0.0;
        w[nz] = 0.0;
        for (pr = 0; pr < STAB_NPROFILES; pr++) {
            double lo = 1.0, hi = 0.0;
            segremix_params p0 = segremix_params_default(0.0, 0.0);
            segremix_params p1 = segremix_params_default(S, 1e-4);
            char row[96];
            sprintf(row, "w=%gS pattern %d sign %+g %s", m, pattern, sgn, stab_profile_name(pr));
            stab_profile(pr, phi, nz, 77u + (unsigned)pr);
            for (k = 0; k < nz; k++) {
                if (phi[k] < lo) lo = phi[k];
                if (phi[k] > hi) hi = phi[k];
            }
            call_checked(row, &p0, nz, h, dt, phi, w, out); /* remap only: mass & symmetry in here */
            for (k = 0; k < nz; k++)
                if (out[k] < lo || out[k] > hi) break;
            CHECK(k == nz, "%s: remap stays within the data's [min,max] (first bad %d)", row, k);
            /* exact overlap remap, layer edges e_k = k h/nz + dt w[k] */
            {
                int j;
                for (j = 0; j < nz; j++) {
                    long double a = (long double)j * h / nz, b = (long double)(j + 1) * h / nz, s = 0.0L;
                    for (k = 0; k < nz; k++) {
                        long double ea = (long double)k * h / nz + (k ? (long double)dt * w[k] : 0.0L);
                        long double eb = (long double)(k + 1) * h / nz + (k + 1 < nz ? (long double)dt * w[k + 1] : 0.0L);
                        long double lo2 = ea > a ? ea : a, hi2 = eb < b ? eb : b;
                        if (hi2 > lo2) s += (hi2 - lo2) * (long double)phi[k];
                    }
                    ref[j] = (double)(s / (b - a));
                }
                CHECK(stab_max_diff(out, ref, nz) <= 16.0 * nz * STAB_EPS,
                      "%s: equals the exact overlap remap (%.3g)", row, stab_max_diff(out, ref, nz));
            }
            call_checked(row, &p1, nz, h, dt, phi, w, out);
        }
        /* uniform stays uniform, exactly (every layer has the same phi) */
        for (k = 0; k < nz; k++) phi[k] = 0.3;
        {
            segremix_params p0 = segremix_params_default(0.0, 0.0);
            call_checked("uniform under w", &p0, nz, h, dt, phi, w, out);
            CHECK(stab_max_diff(out, phi, nz) <= 2.0 * STAB_EPS, "w pattern %d m=%g: uniform 0.3 stays uniform (%.3g)",
                  pattern, m, stab_max_diff(out, phi, nz));
            for (k = 0; k < nz; k++) phi[k] = 1.0;
            call_checked("pure under w", &p0, nz, h, dt, phi, w, out);
            CHECK(stab_max_diff(out, phi, nz) == 0.0, "w pattern %d m=%g: pure fines stay pure bit for bit", pattern, m);
        }
    }
    free(phi);
    free(out);
    free(w);
    free(ref);
}


/* ---- row: extreme but valid finite arguments (found by the fuzzer: a subnormal depth
 * made dz = h/nz underflow to 0 and the sub-step Courant number 0/0 = NaN) ---- */
static void row_extreme_finite(void)
{
    static const double hs[] = {4.9406564584124654e-324, 1e-320, 2.2250738585072014e-308, 1e-300, 1e300};
    static const double vals[] = {0.0, 1e-319, 1e-300, 1e-12, 1.0, 1e12, 1e300};
    int nz = 50, a, i, j, pr;
    double *phi = stab_alloc(50), *out = stab_alloc(50);
    for (a = 0; a < 5; a++)
        for (i = 0; i < 7; i++)
            for (j = 0; j < 7; j++) {
                segremix_params p = segremix_params_default(vals[i], vals[j]);
                for (pr = STAB_UNIFORM; pr <= STAB_RANDOM; pr += 3) {
                    char row[96];
                    double dt = a == 4 ? 1e300 : 1e-12;
                    sprintf(row, "h=%g S=%g D=%g dt=%g %s", hs[a], vals[i], vals[j], dt, stab_profile_name(pr));
                    stab_profile(pr, phi, nz, 3u);
                    call_checked(row, &p, nz, hs[a], dt, phi, NULL, out);
                }
            }
    {
        /* found by the fuzzer: h = 5e-320 with w; the subnormal layer edges lost 2e-4 of the
         * mass in the remap. Layers thinner than DBL_MIN are now mixed to the mean, as
         * when h/nz underflows to 0. */
        double wv[51], h = 5.0612084759977296e-320, dt = 2.3713737056616554e-12;
        segremix_params p = segremix_params_default(115.47819846894582, 115.47819846894582);
        int rc;
        void *work = malloc(segremix_work_size(49));
        for (i = 0; i <= 49; i++) wv[i] = (h / 49.0 / dt) * 0.4 * sin(1.0 + i);
        stab_profile(STAB_RANDOM, phi, 49, 3u);
        memcpy(out, phi, 49 * sizeof(double));
        rc = segremix_step(&p, 49, h, dt, out, wv, work);
        for (i = 1; i < 49; i++)
            if (out[i] != out[0]) break;
        CHECK(rc == SEGREMIX_OK && i == 49 && fabs(out[0] - (double)(stab_sum(phi, 49) / 49)) <= 4.0 * STAB_EPS,
              "h = 5e-320 (h/nz < DBL_MIN) with w: OK and mixed to the mean (rc %d, %.17g vs %.17g)", rc, out[0],
              (double)(stab_sum(phi, 49) / 49));
        free(work);
    }
    {
        /* found by the fuzzer: coarse grid nz = 45 -> 9 layers needed ceil(9/0.9) = 11 sub-steps
         * (the quotient rounds to 10.000000000000002) with max_substeps = 10 */
        segremix_params p = segremix_params_default(1.0, 0.0930572040929699);
        segremix_stats st;
        p.max_substeps = 10;
        stab_profile(STAB_RANDOM, phi, 45, 3u);
        st = call_checked("nz=45 coarse-grid cap", &p, 45, 0.00080584218776148179, 0.00080584218776148179, phi, NULL, out);
        CHECK(st.substeps <= 10, "coarse grid: %d sub-steps within max_substeps = 10 (regime %d, coarsen %d)", st.substeps,
              st.regime, st.coarsen);
    }
    {
        /* found by the fuzzer: subnormal S, dt and courant make S dt and courant dz both
         * underflow, the sub-step count 0/0 = NaN, and its conversion to int undefined */
        segremix_params p = segremix_params_default(3.2593855349226583e-311, 3.5025699826949212e-310);
        int order;
        p.courant = 2.0771962422851861e-317;
        p.max_substeps = 28;
        for (order = 1; order <= 2; order++) {
            char row[64];
#ifdef SEGREMIX_NO_ORDER2
            if (order == 2) break;
#endif
            p.order = order;
            sprintf(row, "subnormal S, dt, courant (order %d)", order);
            stab_profile(STAB_RANDOM, phi, nz, 3u);
            call_checked(row, &p, nz, 1.9936661814829574e-305, 4.4990130391849221e-312, phi, NULL, out);
        }
    }
    {
        /* a tiny Courant number: the sub-step count overflows any int. Even two layers
           would need more than max_substeps, so the call lets the Courant number rise to
           its stability limit (1 sub-step at S dt nz/h = 0.5) instead of jumping to the
           steady state, which would be wrong at S dt/h = 0.01 */
        segremix_params p = segremix_params_default(1.0, 1e-3);
        segremix_stats st;
        p.courant = 1e-300;
        stab_profile(STAB_RANDOM, phi, nz, 3u);
        st = call_checked("courant=1e-300", &p, nz, 1.0, 0.01, phi, NULL, out);
        CHECK(st.regime == 0 && st.substeps >= 1 && st.substeps <= p.max_substeps,
              "courant=1e-300: capped at the stability limit, not the steady state (regime %d, %d sub-steps)",
              st.regime, st.substeps);
    }
    free(phi);
    free(out);
}

/* ---- row: thin fronts give diffusion numbers far beyond 1e12 (h = 1e-9 m, D = 1e-6 m^2/s,
 * dt = 0.01 s, nz = 50: 2.5e13; the depth row reaches 1e19). Both orders, Dnum up to 1e24:
 * bounded, conservative, monotone data stay monotone, symmetric. Found with order 2: the
 * ARS(2,2,2) stage formed tau B(U2) explicitly as r (u_{k+1} - u_k), which multiplies the
 * round-off of a nearly uniform U2 by r. ---- */
static void row_thin_front_orders(void)
{
    int nz = 50, i, j, pr, order;
    double *phi = stab_alloc(50), *out = stab_alloc(50);
    for (order = 1; order <= 2; order++) {
#ifdef SEGREMIX_NO_ORDER2
        if (order == 2) break;
#endif
        for (i = -3; i <= 24; i += 3)
            for (j = -3; j <= 6; j += 3)
                for (pr = 0; pr < STAB_NPROFILES; pr++) {
                    segremix_params p = segremix_params_default(pow(10.0, (double)j) / nz, pow(10.0, (double)i) / (nz * nz));
                    char row[96];
                    p.order = order;
                    sprintf(row, "order %d Dnum=1e%d C=1e%d %s", order, i, j, stab_profile_name(pr));
                    stab_profile(pr, phi, nz, 41u + (unsigned)pr);
                    call_checked(row, &p, nz, 1.0, 1.0, phi, NULL, out);
                    /* Round-off allowance for the rise: at r = D tau/dz^2 >> 1 the solve forms
                     * x_k = b_k + q_{k+1} - q_k with face fluxes |q| up to the mass that must move,
                     * at most nz/4 for data in [0,1]; each x_k then rounds by about (1 + nz/4) eps.
                     * (The other rows, r <= 1e12, meet 4 eps; here order 1 shows 8 eps at r >= 1e18.) */
                    if (stab_max_rise(phi, nz) == 0.0)
                        CHECK(stab_max_rise(out, nz) <= 4.0 * (1.0 + nz / 4.0) * STAB_EPS,
                              "%s: non-increasing stays non-increasing (rise %.3g <= %.3g)", row, stab_max_rise(out, nz),
                              4.0 * (1.0 + nz / 4.0) * STAB_EPS);
                }
    }
    free(phi);
    free(out);
}

int main(int argc, char **argv)
{
    test_init(argc, argv);
    row_identity();
    row_pure_diffusion();
    row_pure_segregation();
    row_sweep();
    row_sweep_repeated();
    row_depths();
    row_z0_phim();
    row_steady_state();
    row_small_and_large_nz();
    row_host_w();
    row_extreme_finite();
    row_thin_front_orders();
    printf("  worst mass change %.2f nz eps, worst symmetry %.2f eps, worst rise %.3g\n", worst_mass, worst_sym,
           worst_rise);
    return test_summary(argv[0]);
}
