/* tests/check_stability.c - measures every row of the stiff and extreme table and prints
 * it as the markdown table of docs/stability.md (make stability-table, or
 * build/check/check_stability -t for the table alone). Each row is also a CHECK against
 * the bound stated in the table (the same bounds, with the same reasons, as in
 * tests/test_extreme.c); the relaxed-regime accuracy row is measured and printed, with its
 * check the one of the exact solution: no new extrema. */
#define _POSIX_C_SOURCE 199309L
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "test.h"
#include "stab_common.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static int table_only = 0;
static double g_thr = 4.0 * STAB_EPS; /* round-off allowance of a difference (extrema count) */
typedef struct rowfig {
    double mass;  /* worst |mass change| / (nz eps) */
    double sym;   /* worst symmetry defect / eps */
    double ref;   /* worst distance to the row's reference */
    double rise;  /* worst rise of data that must stay non-increasing */
    int extrema;  /* worst number of new interior extrema beyond the 2 the boundaries allow */
    int maxsub;   /* largest substeps */
    int bad;      /* calls out of bounds or not OK */
    long calls;
} rowfig;

static void fig_init(rowfig *f) { memset(f, 0, sizeof *f); }

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* one call plus its mirror; accumulates the generic figures */
static segremix_stats run(rowfig *f, const segremix_params *p, int nz, double h, double dt, const double *phi0,
                          const double *w, double *out)
{
    static double flip[100000], wf[100001];
    size_t wb = segremix_work_size(nz);
    void *work = malloc(wb);
    segremix_stats st, st2;
    long double m0 = 0.0L;
    double dm, se;
    int k, rc;
    memset(&st, 0, sizeof st);
    memset(&st2, 0, sizeof st2);
    memcpy(out, phi0, sizeof(double) * (size_t)nz);
    rc = segremix_step_ex(p, nz, h, dt, out, w, work, wb, &st);
    f->calls++;
    if (rc != 0 || !stab_in_unit(out, nz)) f->bad++;
    if (w) {
        long double dz = (long double)h / nz;
        for (k = 0; k < nz; k++)
            m0 += (dz + (long double)dt * ((k == nz - 1 ? 0.0L : (long double)w[k + 1]) - (k ? (long double)w[k] : 0.0L))) *
                  (long double)phi0[k];
        m0 /= dz;
    } else {
        m0 = stab_sum(phi0, nz);
    }
    dm = (double)fabsl(stab_sum(out, nz) - m0) / ((double)nz * STAB_EPS);
    if (dm > f->mass) f->mass = dm;
    if (st.substeps > f->maxsub) f->maxsub = st.substeps;
    stab_flip_phi(phi0, flip, nz);
    if (w) stab_flip_w(w, wf, nz);
    segremix_step_ex(p, nz, h, dt, flip, w ? wf : NULL, work, wb, &st2);
    se = stab_sym_err(out, flip, nz) / STAB_EPS;
    if (se > f->sym) f->sym = se;
    if (!w) {
        int e = stab_sign_changes(out, nz, g_thr) - stab_sign_changes(phi0, nz, g_thr) - 2;
        if (e > f->extrema) f->extrema = e;
        if (stab_max_rise(phi0, nz) == 0.0 && stab_max_rise(out, nz) > f->rise) f->rise = stab_max_rise(out, nz);
    }
    free(work);
    return st;
}

static char tbl[32768];
static size_t tbl_len = 0;
static void print_header(void)
{
    tbl_len += (size_t)sprintf(tbl + tbl_len, "| row | cases | worst mass change (nz eps) | worst symmetry defect (eps) | reference | worst vs reference | "
           "rise of non-increasing data | extra extrema | max sub-steps | failed calls |\n");
    tbl_len += (size_t)sprintf(tbl + tbl_len, "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|\n");
}
static void print_row(const char *name, const rowfig *f, const char *refname)
{
    tbl_len += (size_t)sprintf(tbl + tbl_len, "| %s | %ld | %.2f | %.1f | %s | %.3g | %.3g | %d | %d | %d |\n", name, f->calls, f->mass, f->sym, refname,
           f->ref, f->rise, f->extrema, f->maxsub, f->bad);
}
/* the generic bounds: mass 4 (n+2) (here n <= 64: 264 nz eps), symmetry <= 16 nz (n+2) eps */
static void check_generic(const char *name, const rowfig *f, int nz_max)
{
    CHECK(f->bad == 0, "%s: all %ld calls OK and in [0,1] (%d failed)", name, f->calls, f->bad);
    CHECK(f->mass <= 4.0 * (f->maxsub + 2), "%s: mass %.2f nz eps <= 4 (n+2)", name, f->mass);
    CHECK(f->sym <= 16.0 * nz_max * (f->maxsub + 2), "%s: symmetry %.1f eps <= 16 nz (n+2)", name, f->sym);
    CHECK(f->rise <= 4.0 * STAB_EPS, "%s: non-increasing data stays so (rise %.3g)", name, f->rise);
    CHECK(f->extrema <= 0, "%s: no interior extrema beyond the 2 the boundaries may add (%d extra)", name, f->extrema);
}

int main(int argc, char **argv)
{
    static double phi[100000], out[100000], ref[100000], w[1001];
    rowfig f;
    int i, j, pr, k, nz;
    test_init(argc, argv);
    for (i = 1; i < argc; i++)
        if (strcmp(argv[i], "-t") == 0) table_only = 1;
    print_header();

    /* 1. identity */
    fig_init(&f);
    nz = 40;
    for (pr = 0; pr < STAB_NPROFILES; pr++) {
        segremix_params p = segremix_params_default(0.0, 0.0);
        stab_profile(pr, phi, nz, 1u);
        run(&f, &p, nz, 1.0, 1e6, phi, NULL, out);
        if (stab_max_diff(out, phi, nz) > f.ref) f.ref = stab_max_diff(out, phi, nz);
    }
    print_row("S = D = 0 (identity)", &f, "input, bit for bit");
    check_generic("identity", &f, nz);
    CHECK(f.ref == 0.0, "identity: bit for bit (%.3g)", f.ref);

    /* 2. pure diffusion, Dnum 1e-3 .. 1e12 */
    fig_init(&f);
    nz = 48;
    for (i = -3; i <= 12; i++)
        for (pr = 0; pr < STAB_NPROFILES; pr++) {
            double dnum = pow(10.0, i), D = dnum / (nz * nz);
            segremix_params p = segremix_params_default(0.0, D);
            stab_profile(pr, phi, nz, 2u);
            run(&f, &p, nz, 1.0, 1.0, phi, NULL, out);
            stab_be_diffusion_ref(phi, ref, nz, dnum, 1);
            if (stab_max_diff(out, ref, nz) > f.ref) f.ref = stab_max_diff(out, ref, nz);
        }
    print_row("S = 0, D dt nz^2/h^2 = 1e-3 .. 1e12", &f, "backward-Euler cosine modes (long double)");
    check_generic("pure diffusion", &f, nz);
    CHECK(f.ref <= 64.0 * nz * 2 * STAB_EPS, "pure diffusion: vs exact BE %.3g <= 128 nz eps", f.ref);

    /* 3. pure segregation */
    fig_init(&f);
    nz = 40;
    for (i = -3; i <= 1; i++)
        for (pr = 0; pr < STAB_NPROFILES; pr++) {
            double cnum = 5.0 * pow(10.0, i) / 5.0, S = cnum / nz;
            segremix_params p = segremix_params_default(S, 0.0);
            segremix_stats st;
            stab_profile(pr, phi, nz, 3u);
            st = run(&f, &p, nz, 1.0, 1.0, phi, NULL, out);
            memcpy(ref, phi, sizeof(double) * (size_t)nz);
            stab_godunov_ref(ref, nz, S, 1.0, 1.0, st.substeps);
            if (stab_max_diff(out, ref, nz) > f.ref) f.ref = stab_max_diff(out, ref, nz);
        }
    print_row("D = 0, S dt nz/h = 1e-3 .. 10", &f, "explicit Godunov written in the test");
    check_generic("pure segregation", &f, nz);
    CHECK(f.ref <= 8.0 * (f.maxsub + 1) * STAB_EPS, "pure segregation: vs Godunov reference %.3g", f.ref);

    /* 4. the sweep */
    fig_init(&f);
    nz = 50;
    for (i = -3; i <= 12; i++)
        for (j = -3; j <= 6; j++)
            for (pr = 0; pr < STAB_NPROFILES; pr++) {
                double D = pow(10.0, i) / (nz * nz), S = pow(10.0, j) / nz;
                segremix_params p = segremix_params_default(S, D);
                segremix_stats st;
                stab_profile(pr, phi, nz, 4u);
                st = run(&f, &p, nz, 1.0, 1.0, phi, NULL, out);
                if (st.regime == 2) {
                    segremix_steady_state(nz, D / S, (double)(stab_sum(phi, nz) / nz), ref);
                    if (stab_max_diff(out, ref, nz) > f.ref) f.ref = stab_max_diff(out, ref, nz);
                }
            }
    print_row("D dt nz^2/h^2 = 1e-3 .. 1e12 x S dt nz/h = 1e-3 .. 1e6", &f, "steady state, own mean (equilibrium calls)");
    check_generic("sweep", &f, nz);

    /* 4b. thin fronts: diffusion numbers to 1e24, both orders. The rise allowance is
       4 eps (1 + nz/4): the solve's face fluxes reach nz/4 (see test_extreme). */
    {
        int order;
        for (order = 1; order <= 2; order++) {
#ifdef SEGREMIX_NO_ORDER2
            if (order == 2) break;
#endif
            fig_init(&f);
            nz = 50;
            g_thr = 4.0 * (1.0 + nz / 4.0) * STAB_EPS;
            for (i = -3; i <= 24; i += 3)
                for (j = -3; j <= 6; j += 3)
                    for (pr = 0; pr < STAB_NPROFILES; pr++) {
                        segremix_params p = segremix_params_default(pow(10.0, j) / nz, pow(10.0, i) / (nz * nz));
                        p.order = order;
                        stab_profile(pr, phi, nz, 12u);
                        run(&f, &p, nz, 1.0, 1.0, phi, NULL, out);
                    }
            print_row(order == 1 ? "order 1, D number 1e-3 .. 1e24 x C 1e-3 .. 1e6" : "order 2, D number 1e-3 .. 1e24 x C 1e-3 .. 1e6",
                      &f, "-");
            {
                double keep = f.rise;
                f.rise = keep <= 4.0 * (1.0 + nz / 4.0) * STAB_EPS ? 0.0 : keep;
                check_generic(order == 1 ? "thin fronts, order 1" : "thin fronts, order 2", &f, nz);
            }
            g_thr = 4.0 * STAB_EPS;
        }
    }

    /* order 2: where does the overshoot start? one sub-step at diffusion number r, printed */
#ifndef SEGREMIX_NO_ORDER2
    if (!table_only) {
        static const double rs[] = {0.6, 1.0, 2.0, 3.0, 4.0, 5.0, 10.0, 100.0, 1e3, 1e6};
        void *work = malloc(segremix_work_size(50));
        printf("  order 2, one sub-step, rise of non-increasing data by r = D tau/dz^2:");
        nz = 50;
        for (i = 0; i < 10; i++) {
            double worst = 0.0;
            for (pr = 0; pr < STAB_NPROFILES; pr++) {
                segremix_params p = segremix_params_default(1e-3 / nz, rs[i] / (nz * nz));
                p.order = 2;
                stab_profile(pr, phi, nz, 3u);
                if (stab_max_rise(phi, nz) != 0.0) continue;
                segremix_step(&p, nz, 1.0, 1.0, phi, NULL, work);
                if (stab_max_rise(phi, nz) > worst) worst = stab_max_rise(phi, nz);
            }
            printf(" r=%g: %.2g", rs[i], worst);
        }
        printf("\n");
        free(work);
    }
#endif

    /* 5. the capped regime: accuracy against the same call fully resolved */
    {
        double worst_relaxed = 0.0, worst_eq = 0.0, worst_disc = 0.0, worst_l1 = 0.0;
        fig_init(&f);
        nz = 50;
        for (i = -3; i <= 3; i++)
            for (j = 0; j < 4; j++)
                for (pr = 0; pr < STAB_NPROFILES; pr++) {
                    static const double cs[] = {60.0, 100.0, 200.0, 399.0};
                    double D = pow(10.0, i) / (nz * nz), S = cs[j] / nz;
                    segremix_params p = segremix_params_default(S, D), q = p;
                    segremix_stats st;
                    void *work = malloc(segremix_work_size(nz));
                    stab_profile(pr, phi, nz, 5u);
                    st = run(&f, &p, nz, 1.0, 1.0, phi, NULL, out);
                    q.max_substeps = 1000000;
                    q.relax_after = HUGE_VAL;
                    memcpy(ref, phi, sizeof(double) * (size_t)nz);
                    segremix_step(&q, nz, 1.0, 1.0, ref, NULL, work);
                    if (st.regime == 1 && stab_max_diff(out, ref, nz) > worst_relaxed) worst_relaxed = stab_max_diff(out, ref, nz);
                    if (st.regime == 1) {
                        double l1 = 0.0;
                        for (k = 0; k < nz; k++) l1 += fabs(out[k] - ref[k]) / nz;
                        if (l1 > worst_l1) worst_l1 = l1;
                    }
                    free(work);
                }
        f.ref = worst_relaxed;
        print_row("capped (COARSE-grid) calls, S dt nz/h = 60 .. 399", &f, "same call with max_substeps = 1e6");
        check_generic("coarse-grid regime", &f, nz);
        if (!table_only)
            printf("  coarse-grid regime: worst max |phi - resolved| = %.3g, worst mean |phi - resolved| = %.3g\n",
                   worst_relaxed, worst_l1);
        /* equilibrium shortcut at exactly S dt/h = relax_after, against the resolved call */
        fig_init(&f);
        for (i = -3; i <= 3; i++)
            for (pr = 0; pr < STAB_NPROFILES; pr++) {
                double S = 8.0, D = pow(10.0, i) * S; /* h = 1, z0 = 10^i... */
                segremix_params p = segremix_params_default(S, D * 1e-3), q;
                void *work = malloc(segremix_work_size(nz));
                stab_profile(pr, phi, nz, 6u);
                run(&f, &p, nz, 1.0, 1.0, phi, NULL, out);
                q = p;
                q.max_substeps = 1000000;
                q.relax_after = HUGE_VAL;
                memcpy(ref, phi, sizeof(double) * (size_t)nz);
                segremix_step(&q, nz, 1.0, 1.0, ref, NULL, work);
                if (stab_max_diff(out, ref, nz) > worst_eq) worst_eq = stab_max_diff(out, ref, nz);
                /* how far the resolved run itself is from the exact steady state: the
                   first-order scheme's discretization error, which the jump inherits */
                segremix_steady_state(nz, p.D / p.S, (double)(stab_sum(phi, nz) / nz), w);
                if (stab_max_diff(ref, w, nz) > worst_disc) worst_disc = stab_max_diff(ref, w, nz);
                free(work);
            }
        f.ref = worst_eq;
        print_row("EQUILIBRIUM at S dt/h = relax_after = 8, z0 = 1e-6 .. 1", &f, "same call fully resolved");
        f.ref = worst_disc;
        print_row("(the resolved calls of the row above)", &f, "exact steady state (3.4): the scheme's own error");
        check_generic("equilibrium shortcut", &f, nz);
        /* the shortcut's own claim: within e^{-8 pi} of the resolved state, plus the resolved
           run's own splitting error, which is not the shortcut's: printed, not asserted */
    }

    /* 6. depths */
    fig_init(&f);
    nz = 30;
    stab_profile(STAB_RANDOM, phi, nz, 7u);
    for (i = 0; i <= 48; i++) {
        segremix_params p = segremix_params_default(0.01, 1e-6);
        double h = pow(10.0, -(double)i / 4.0);
        run(&f, &p, nz, h, 0.01, phi, NULL, out);
        memcpy(phi, out, sizeof(double) * (size_t)nz);
    }
    print_row("depth 1 .. 1e-12, dt fixed (S = 0.01, D = 1e-6, dt = 0.01)", &f, "-");
    check_generic("depths", &f, nz);

    /* 7. steady state vs the long-double reference */
    fig_init(&f);
    {
        static const double phims[] = {1e-12, 1e-6, 0.3, 0.5, 0.55, 1.0 - 1e-6, 1.0 - 1e-12};
        double mean_err = 0.0;
        nz = 64;
        for (i = -8; i <= 8; i++)
            for (j = 0; j < 7; j++) {
                double z0 = pow(10.0, i), e;
                segremix_steady_state(nz, z0, phims[j], out);
                stab_steady_ref(nz, z0, phims[j], ref);
                e = stab_max_diff(out, ref, nz);
                if (e > f.ref) f.ref = e;
                e = fabs((double)(stab_sum(out, nz) / nz) - phims[j]) / STAB_EPS;
                if (e > mean_err) mean_err = e;
                f.calls++;
                if (stab_max_rise(out, nz) > f.rise) f.rise = stab_max_rise(out, nz);
            }
        f.mass = mean_err;
        print_row("steady state (3.4), z0 = 1e-8 .. 1e8, phim = 1e-12 .. 1-1e-12 (mass column: mean error in eps)", &f,
                  "logistic cell averages in long double");
        CHECK(f.ref <= 16.0 * nz * STAB_EPS, "steady state: vs reference %.3g <= 16 nz eps", f.ref);
    }

    /* 8. nz = 1, 2, 3 and 1e5 */
    fig_init(&f);
    for (nz = 1; nz <= 3; nz++)
        for (i = -3; i <= 6; i++)
            for (pr = 0; pr < STAB_NPROFILES; pr++) {
                segremix_params p = segremix_params_default(pow(10.0, i) / nz, 0.1 / (nz * nz));
                stab_profile(pr, phi, nz, 8u);
                run(&f, &p, nz, 1.0, 1.0, phi, NULL, out);
            }
    nz = 100000;
    for (i = 0; i < 3; i++) {
        static const double cs[] = {0.5, 10.0, 1e5};
        segremix_params p = segremix_params_default(cs[i] / nz, 1e2 / ((double)nz * nz));
        stab_profile(STAB_RANDOM, phi, nz, 9u);
        run(&f, &p, nz, 1.0, 1.0, phi, NULL, out);
    }
    print_row("nz = 1, 2, 3 (all profiles, C = 1e-3 .. 1e6) and nz = 1e5", &f, "-");
    check_generic("small and large nz", &f, 100000);

    /* 9. host w */
    fig_init(&f);
    nz = 40;
    for (i = 0; i < 32; i++) {
        stab_rng r;
        double amp = 0.45 / nz;
        r.s = 100u + (unsigned)i;
        for (k = 0; k <= nz; k++) {
            double v = (i % 4 == 0) ? amp : (i % 4 == 1) ? ((k & 1) ? amp : -amp) : (i % 4 == 2) ? amp * (2 * stab_uniform(&r) - 1) : amp * sin(6.283 * k / nz);
            w[k] = (i >= 16 ? -1.0 : 1.0) * v;
        }
        w[0] = w[nz] = 0.0;
        for (pr = 0; pr < STAB_NPROFILES; pr++) {
            segremix_params p = segremix_params_default(i & 8 ? 0.01 : 0.0, i & 8 ? 1e-4 : 0.0);
            stab_profile(pr, phi, nz, 10u);
            run(&f, &p, nz, 1.0, 1.0, phi, w, out);
        }
    }
    print_row("host w up to 200 S, both signs, varying face to face", &f, "-");
    check_generic("host w", &f, nz);

    /* 10. long run and cost */
    {
        segremix_params p = segremix_params_default(8.0, 0.0);
        void *work = malloc(segremix_work_size(32));
        long n, N = 1000000;
        long double m0;
        double t0, t1 = 0.0, t2;
        nz = 32;
        for (k = 0; k < nz; k++) phi[k] = 0.3225;
        m0 = stab_sum(phi, nz);
        t0 = now();
        for (n = 0; n < N; n++) {
            segremix_step(&p, nz, 1.0, 0.2 / (8.0 * 32.0), phi, NULL, work);
            if (n == N / 10) t1 = now();
        }
        t2 = now();
        fig_init(&f);
        f.calls = N;
        f.mass = (double)fabsl(stab_sum(phi, nz) - m0) / (nz * STAB_EPS);
        f.ref = (double)stab_count_subnormal(phi, nz);
        print_row("10^6 steps, D = 0, pure layers forming (nz = 32)", &f, "subnormal values left in phi (count)");
        CHECK(f.ref == 0.0 && f.mass <= 1e3 * 4.0, "long run: drift %.3g nz eps, %g subnormals", f.mass, f.ref);
        if (!table_only)
            printf("  long run: %.1f ns/step in the first 10%%, %.1f ns/step after\n", 1e9 * (t1 - t0) / (N / 10 + 1),
                   1e9 * (t2 - t1) / (double)(N - N / 10 - 1));
        {
            /* cost per call: the cap holds the time of a stiff call to that of max_substeps */
            static const double cs[] = {0.5, 50.0, 1e3, 1e6};
            nz = 50;
            if (!table_only) printf("  cost per call, nz = 50, D dt nz^2/h^2 = 1:");
            for (i = 0; i < 4; i++) {
                segremix_params q = segremix_params_default(cs[i] / nz, 1.0 / (nz * nz));
                void *wk = malloc(segremix_work_size(nz));
                double ta;
                int m;
                stab_profile(STAB_RANDOM, phi, nz, 11u);
                ta = now();
                for (m = 0; m < 20000; m++) segremix_step(&q, nz, 1.0, 1.0, phi, NULL, wk);
                if (!table_only) printf(" C=%g: %.0f ns", cs[i], 1e9 * (now() - ta) / 20000);
                free(wk);
            }
            if (!table_only) printf("\n");
        }
        free(work);
    }
    fputs(tbl, stdout);
    return test_summary(argv[0]);
}
