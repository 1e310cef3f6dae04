/* tests/test_core.c - the seven guarantees of segremix_step (issue 2), each proven on
   many columns: mass, bounds, pure phases, symmetry, stability for every dt, bad input,
   and statelessness. Tolerances are multiples of the double epsilon scaled by what the
   scheme adds up (nz values per call), never tuned to the measured figure. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "test.h"
#include <stdlib.h>
#include <float.h>

static unsigned long long rng_state = 88172645463325252ULL;
static double urand(void)
{
    rng_state ^= rng_state << 13; rng_state ^= rng_state >> 7; rng_state ^= rng_state << 17;
    return (double)(rng_state >> 11) * (1.0 / 9007199254740992.0);
}

/* the scheme under test: every guarantee is proven for order 1 and for order 2 */
static int g_order = 1;
static segremix_params P(double S, double D)
{
    segremix_params p = segremix_params_default(S, D);
    p.order = g_order;
    return p;
}

/* the kinds of column a host throws at us */
static void fill(double *phi, int nz, int kind)
{
    int k;
    for (k = 0; k < nz; k++) {
        double z = (k + 0.5) / nz;
        switch (kind % 6) {
        case 0: phi[k] = 0.55; break;                       /* homogeneous */
        case 1: phi[k] = z > 0.5 ? 1.0 : 0.0; break;        /* reverse graded: fines on top */
        case 2: phi[k] = z < 0.3 ? 1.0 : 0.0; break;        /* normally graded */
        case 3: phi[k] = urand(); break;                    /* random */
        case 4: phi[k] = (double)(k % 2); break;            /* alternating layers */
        default: phi[k] = k == nz / 2 ? 1.0 : 0.0; break;   /* single-cell spike */
        }
    }
}

/* Neumaier's compensated sum, so that the mass check measures the step's round-off and
   not the round-off of adding nz numbers up */
static double sum(const double *x, int n)
{
    double s = 0.0, c = 0.0;
    int k;
    for (k = 0; k < n; k++) {
        double t = s + x[k];
        c += fabs(s) >= fabs(x[k]) ? (s - t) + x[k] : (x[k] - t) + s;
        s = t;
    }
    return s + c;
}

static int in_bounds(const double *x, int n)
{
    int k;
    for (k = 0; k < n; k++)
        if (!(x[k] >= 0.0 && x[k] <= 1.0)) return 0;
    return 1;
}

/* random face velocities for which every intermediate thickness is > 0 */
static void random_w(double *w, int nz, double h, double dt, double wmax)
{
    int k;
    double dz = h / nz;
    w[0] = w[nz] = 0.0;
    for (k = 1; k < nz; k++) w[k] = wmax * (2.0 * urand() - 1.0);
    /* limit so that dz + dt (w[k+1]-w[k]) >= dz/4 */
    for (k = 1; k < nz; k++) {
        double lim = 0.375 * dz / dt;
        if (w[k] > lim) w[k] = lim;
        if (w[k] < -lim) w[k] = -lim;
    }
}

static const double dts[] = {1e-6, 1e-3, 1e-2, 0.1, 1.0, 10.0, 1e3, 1e6};
static const double Ds[] = {0.0, 1e-4, 0.02, 0.1, 0.5, 10.0};
static const int nzs[] = {2, 3, 7, 50, 200};

static void test_mass_bounds(void *work)
{
    double phi[200], w[201], thick[200];
    int i, j, l, kind, worst_kind = 0;
    double worst = 0.0, worst_w = 0.0;
    int all_bounded = 1, all_ok = 1;
    for (i = 0; i < (int)(sizeof nzs / sizeof nzs[0]); i++)
        for (j = 0; j < (int)(sizeof dts / sizeof dts[0]); j++)
            for (l = 0; l < (int)(sizeof Ds / sizeof Ds[0]); l++)
                for (kind = 0; kind < 6; kind++) {
                    int nz = nzs[i], k;
                    double h = 0.7, dt = dts[j], m0, m1, rel;
                    segremix_params p = P(1.3, Ds[l]);
                    fill(phi, nz, kind);
                    m0 = sum(phi, nz);
                    if (segremix_step(&p, nz, h, dt, phi, NULL, work) != SEGREMIX_OK) all_ok = 0;
                    m1 = sum(phi, nz);
                    rel = fabs(m1 - m0) / (nz * DBL_EPSILON);
                    if (rel > worst) { worst = rel; worst_kind = kind; }
                    if (!in_bounds(phi, nz)) all_bounded = 0;
                    /* with w: sum(thickness * phi) on entry equals dz * sum(phi) on return */
                    fill(phi, nz, kind);
                    random_w(w, nz, h, dt, 5.0);
                    for (k = 0; k < nz; k++) {
                        double wb = k == 0 ? 0.0 : w[k], wt = k == nz - 1 ? 0.0 : w[k + 1];
                        thick[k] = (h / nz + dt * (wt - wb)) * phi[k];
                    }
                    m0 = sum(thick, nz);
                    if (segremix_step(&p, nz, h, dt, phi, w, work) != SEGREMIX_OK) all_ok = 0;
                    m1 = h / nz * sum(phi, nz);
                    rel = fabs(m1 - m0) / (nz * h * DBL_EPSILON);
                    if (rel > worst_w) worst_w = rel;
                    if (!in_bounds(phi, nz)) all_bounded = 0;
                }
    CHECK(all_ok, "every call on valid input returns SEGREMIX_OK");
    /* round-off: each of the ~nz additions of a call rounds by at most eps/2 of an O(1)
       value; a few such passes per call give a few nz eps; 8 is the bound we promise */
    CHECK(worst <= 8.0, "mass, w = NULL: worst |change| = %.2f nz eps (kind %d), bound 8", worst, worst_kind);
    CHECK(worst_w <= 8.0, "mass with w: worst |change| = %.2f nz h eps, bound 8", worst_w);
    CHECK(all_bounded, "0 <= phi <= 1 after every call (nz 2..200, dt 1e-6..1e6, D 0..10, 6 profiles, with and without w)");
}

static void test_big_diffusion_mass(void *work)
{
    /* the plain Thomas solve loses mass ~ eps * D dt nz^2/h^2; ours must not */
    double phi[100];
    double worst = 0.0, r;
    int kind;
    for (r = 1e-3; r <= 1e12; r *= 10.0)
        for (kind = 1; kind < 6; kind++) {
            segremix_params p = P(0.0, 1.0);
            double m0, m1;
            int nz = 100;
            double dt = r / (nz * nz); /* h = 1: D dt nz^2/h^2 = r */
            fill(phi, nz, kind);
            m0 = sum(phi, nz);
            segremix_step(&p, nz, 1.0, dt, phi, NULL, work);
            m1 = sum(phi, nz);
            if (fabs(m1 - m0) / (nz * DBL_EPSILON) > worst) worst = fabs(m1 - m0) / (nz * DBL_EPSILON);
        }
    CHECK(worst <= 8.0, "pure diffusion, D dt nz^2/h^2 from 1e-3 to 1e12: worst mass change %.2f nz eps, bound 8", worst);
}

static void test_pure_phases(void *work)
{
    double phi[50], w[51];
    int i, j, l, v, all = 1, ident = 1;
    for (v = 0; v <= 1; v++)
        for (j = 0; j < (int)(sizeof dts / sizeof dts[0]); j++)
            for (l = 0; l < (int)(sizeof Ds / sizeof Ds[0]); l++)
                for (i = 0; i < 2; i++) {
                    segremix_params p = P(2.0, Ds[l]);
                    int k, nz = 50;
                    for (k = 0; k < nz; k++) phi[k] = (double)v;
                    random_w(w, nz, 1.0, dts[j], 3.0);
                    segremix_step(&p, nz, 1.0, dts[j], phi, i ? w : NULL, work);
                    for (k = 0; k < nz; k++) {
                        double want = (double)v;
                        if (memcmp(&phi[k], &want, sizeof(double)) != 0) all = 0;
                    }
                }
    CHECK(all, "phi == 0 and phi == 1 stay pure bit for bit, with and without w, every dt and D");
    {
        /* S = D = 0 with w = NULL is the identity */
        segremix_params p = P(0.0, 0.0);
        double a[50], b[50];
        int k;
        for (k = 0; k < 50; k++) a[k] = b[k] = urand();
        for (k = 0; k < 10; k++) segremix_step(&p, 50, 1.0, 10.0, a, NULL, work);
        ident = memcmp(a, b, sizeof a) == 0;
        CHECK(ident, "S = D = 0, w = NULL: identity bit for bit");
    }
    {
        /* uniform non-pure column under a pure remap (S = D = 0) stays uniform bit for bit */
        segremix_params p = P(0.0, 0.0);
        int k, same = 1;
        for (k = 0; k < 50; k++) phi[k] = 0.3;
        random_w(w, 50, 1.0, 0.01, 10.0);
        segremix_step(&p, 50, 1.0, 0.01, phi, w, work);
        for (k = 0; k < 50; k++) if (phi[k] != 0.3) same = 0;
        CHECK(same, "remap alone keeps a uniform column uniform bit for bit");
    }
}

static void test_symmetry(void *work)
{
    double a[64], b[64], w[65], wf[65];
    int j, l, kind;
    double worst = 0.0;
    for (j = 0; j < (int)(sizeof dts / sizeof dts[0]); j++)
        for (l = 0; l < (int)(sizeof Ds / sizeof Ds[0]); l++)
            for (kind = 0; kind < 12; kind++) {
                int nz = 64, k;
                segremix_params p = P(1.0, Ds[l]);
                int usew = kind >= 6;
                fill(a, nz, kind);
                for (k = 0; k < nz; k++) b[nz - 1 - k] = 1.0 - a[k];
                random_w(w, nz, 1.0, dts[j], 2.0);
                for (k = 0; k <= nz; k++) wf[nz - k] = -w[k];
                segremix_step(&p, nz, 1.0, dts[j], a, usew ? w : NULL, work);
                segremix_step(&p, nz, 1.0, dts[j], b, usew ? wf : NULL, work);
                for (k = 0; k < nz; k++) {
                    double e = fabs(b[nz - 1 - k] - (1.0 - a[k]));
                    if (e > worst) worst = e;
                }
            }
    /* 1 - phi itself rounds by eps/2; the sweeps add at most a few nz eps in the worst
       layer. 64 layers: bound 1e-12 (about 70 nz eps) */
    CHECK(worst <= 1e-12, "symmetry phi -> 1-phi, flipped column, w -> -w: worst difference %.3g, bound 1e-12", worst);
}

static void test_stiff(void *work)
{
    double phi[100], ref[100];
    double cour;
    int kind, bounded = 1, capped = 1, cons = 1;
    double worst_eq = 0.0;
    for (cour = 1e-3; cour <= 1e6; cour *= 10.0)
        for (kind = 0; kind < 6; kind++) {
            int nz = 100;
            double h = 1e-3, S = 1.0, dt = cour * h / (S * nz), m0, m1;
            segremix_params p = P(S, 0.05 * S * h);
            segremix_stats st = {0, 0, 0};
            fill(phi, nz, kind);
            m0 = sum(phi, nz);
            segremix_step_ex(&p, nz, h, dt, phi, NULL, work, segremix_work_size(nz), &st);
            m1 = sum(phi, nz);
            if (!in_bounds(phi, nz)) bounded = 0;
            if (st.substeps > p.max_substeps) capped = 0;
            if (fabs(m1 - m0) > 8.0 * nz * DBL_EPSILON) cons = 0;
            if (cour >= 1e4) {
                int k;
                segremix_steady_state(nz, 0.05, m0 / nz, ref);
                for (k = 0; k < nz; k++)
                    if (fabs(phi[k] - ref[k]) > worst_eq) worst_eq = fabs(phi[k] - ref[k]);
            }
        }
    CHECK(bounded, "S dt nz/h from 1e-3 to 1e6: bounded");
    CHECK(cons, "S dt nz/h from 1e-3 to 1e6: mass within 8 nz eps");
    CHECK(capped, "S dt nz/h from 1e-3 to 1e6: sub-steps never exceed max_substeps");
    CHECK(worst_eq <= 1e-13, "S dt/h >= 100: the column is the steady state (3.4) with its own mean, worst %.3g", worst_eq);
    {
        /* the coarse regime: S dt/h = 1.5 on 100 layers needs 167 sub-steps (334 at order
           2), more than max_substeps = 64, so the call steps on nz/m layers. Against a fine
           run that was allowed every sub-step, the difference is the scheme's own error on
           the coarser grid: for these data at 25-50 layers that is 1-2e-2 in L1 (the
           first-order error at dz = 1/25 measured in check_plain), so 3e-2 is the bound. */
        segremix_params p = P(1.0, 0.02), pf;
        segremix_stats st = {0, 0, 0};
        int nz = 100, k, kind;
        for (kind = 1; kind <= 2; kind++) {
            double e = 0.0, rise = 0.0;
            fill(phi, nz, kind);
            memcpy(ref, phi, sizeof phi);
            pf = p;
            pf.max_substeps = 100000;
            segremix_step_ex(&p, nz, 1.0, 1.5, phi, NULL, work, segremix_work_size(nz), &st);
            segremix_step(&pf, nz, 1.0, 1.5, ref, NULL, work);
            for (k = 0; k < nz; k++) e += fabs(phi[k] - ref[k]) / nz;
            for (k = 1; k < nz; k++) if (phi[k] - phi[k - 1] > rise) rise = phi[k] - phi[k - 1];
            CHECK(st.regime == SEGREMIX_REGIME_COARSE && st.substeps <= p.max_substeps && st.coarsen > 1,
                  "kind %d, S dt/h = 1.5: coarse regime (regime %d, %d sub-steps on nz/%d layers)",
                  kind, st.regime, st.substeps, st.coarsen);
            CHECK(e <= 3e-2, "kind %d: coarse-regime result within 3e-2 (L1) of the fully sub-stepped one: %.3g", kind, e);
            if (kind == 1)
                CHECK(rise <= 1e-15, "reverse graded start: the coarse-regime result is non-increasing in z (largest rise %.3g)", rise);
        }
        /* and with relax_after = +Inf the coarsening runs out at m > nz/2: equilibrium */
        p.relax_after = (double)INFINITY;
        fill(phi, nz, 4);
        segremix_step_ex(&p, nz, 1.0, 1e3, phi, NULL, work, segremix_work_size(nz), &st);
        segremix_steady_state(nz, 0.02, 0.5, ref);
        {
            double e = 0.0;
            for (k = 0; k < nz; k++) if (fabs(phi[k] - ref[k]) > e) e = fabs(phi[k] - ref[k]);
            CHECK(st.regime == SEGREMIX_REGIME_EQUILIBRIUM && e <= 1e-13,
                  "relax_after = +Inf, S dt/h = 1e3: coarsening gives way to the steady state (regime %d, worst %.3g)", st.regime, e);
        }
    }
}

static void test_bad_input(void *work)
{
    double phi[10], copy[10], w[11];
    segremix_params p = segremix_params_default(1.0, 0.1);
    int k;
    for (k = 0; k < 10; k++) phi[k] = 0.5;
    for (k = 0; k <= 10; k++) w[k] = 0.0;
    memcpy(copy, phi, sizeof phi);
#define BAD(call, code) do { int rc_ = (call); CHECK(rc_ == (code) && memcmp(phi, copy, sizeof phi) == 0, \
        "%s returns %d (%s), phi untouched", #call, rc_, segremix_result_string(rc_)); } while (0)
    BAD(segremix_step(NULL, 10, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_NULL);
    BAD(segremix_step(&p, 10, 1.0, 0.1, NULL, NULL, work), SEGREMIX_ERR_NULL);
    BAD(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, NULL), SEGREMIX_ERR_NULL);
    BAD(segremix_step(&p, 0, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_SIZE);
    BAD(segremix_step(&p, -3, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_SIZE);
    BAD(segremix_step(&p, 10, -1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_DEPTH);
    BAD(segremix_step(&p, 10, (double)NAN, 0.1, phi, NULL, work), SEGREMIX_ERR_DEPTH);
    BAD(segremix_step(&p, 10, (double)INFINITY, 0.1, phi, NULL, work), SEGREMIX_ERR_DEPTH);
    BAD(segremix_step(&p, 10, 1.0, -0.1, phi, NULL, work), SEGREMIX_ERR_DT);
    BAD(segremix_step(&p, 10, 1.0, (double)NAN, phi, NULL, work), SEGREMIX_ERR_DT);
    p.S = -1.0; BAD(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_PARAMS);
    p.S = (double)NAN; BAD(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_PARAMS);
    p.S = 1.0; p.D = -0.1; BAD(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_PARAMS);
    p.D = (double)INFINITY; BAD(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_PARAMS);
    p = segremix_params_default(1.0, 0.1);
    phi[3] = (double)NAN; memcpy(copy, phi, sizeof phi);
    BAD(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_PHI);
    phi[3] = 1.0 + 1e-6; memcpy(copy, phi, sizeof phi);
    BAD(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work), SEGREMIX_ERR_PHI);
    phi[3] = 0.5; memcpy(copy, phi, sizeof phi);
    w[4] = (double)INFINITY;
    BAD(segremix_step(&p, 10, 1.0, 0.1, phi, w, work), SEGREMIX_ERR_W);
    w[4] = 2.0; /* dz + dt (w[4]-w[3]) > 0 but dz + dt (w[5] - w[4]) = 0.1 - 0.2 < 0 */
    BAD(segremix_step(&p, 10, 1.0, 0.1, phi, w, work), SEGREMIX_ERR_W);
    w[4] = 0.0;
    BAD(segremix_step_ex(&p, 10, 1.0, 0.1, phi, NULL, work, segremix_work_size(10) - 1, NULL), SEGREMIX_ERR_WORK);
    BAD(segremix_step(&p, 10, 1.0, 0.1, phi, NULL, phi), SEGREMIX_ERR_ALIAS);
    BAD(segremix_step(&p, 10, 1.0, 0.1, phi, phi + 2, work), SEGREMIX_ERR_ALIAS);
#undef BAD
    {
        /* a hair outside [0,1] is accepted and taken as the bound */
        int rc;
        phi[0] = -1e-12; phi[9] = 1.0 + 1e-12;
        rc = segremix_step(&p, 10, 1.0, 0.1, phi, NULL, work);
        CHECK(rc == SEGREMIX_OK && in_bounds(phi, 10), "phi within SEGREMIX_PHI_TOL outside [0,1] is accepted and bounded");
    }
    CHECK(segremix_step(&p, 10, 0.0, 0.1, phi, NULL, work) == SEGREMIX_OK, "h == 0 is OK");
    CHECK(segremix_work_size(0) == 0 && segremix_work_size(-1) == 0, "work size 0 for nz < 1");
    {
        double one = 0.37;
        CHECK(segremix_step(&p, 1, 1.0, 0.1, &one, NULL, work) == SEGREMIX_OK && one == 0.37, "nz == 1: unchanged");
    }
}

static void test_stateless(void)
{
    /* the workspace's contents on entry do not matter, and calls do not talk to each other */
    double a[80], b[80], w[81];
    size_t n = segremix_work_size(80);
    unsigned char *w1 = (unsigned char *)malloc(n), *w2 = (unsigned char *)malloc(n);
    segremix_params p = P(1.0, 0.02);
    int k, s;
    memset(w1, 0, n);
    memset(w2, 0xff, n); /* NaN patterns */
    fill(a, 80, 3);
    memcpy(b, a, sizeof a);
    random_w(w, 80, 1.0, 0.01, 1.0);
    for (s = 0; s < 20; s++) {
        segremix_step(&p, 80, 1.0, 0.01, a, w, w1);
        for (k = 0; k < 3; k++) {
            double junk[80];
            fill(junk, 80, k);
            segremix_step(&p, 80, 0.5, 0.3, junk, NULL, w2); /* another column in between */
        }
        segremix_step(&p, 80, 1.0, 0.01, b, w, w2);
    }
    CHECK(memcmp(a, b, sizeof a) == 0, "no hidden state: results do not depend on the workspace or on other calls");
    free(w1);
    free(w2);
}

int main(int argc, char **argv)
{
    void *work = malloc(segremix_work_size(200));
    test_init(argc, argv);
    for (g_order = 1; g_order <= 2; g_order++) {
        printf("order %d:\n", g_order);
        test_mass_bounds(work);
        test_big_diffusion_mass(work);
        test_pure_phases(work);
        test_symmetry(work);
        test_stiff(work);
        test_stateless();
    }
    g_order = 1;
    test_bad_input(work);
    free(work);
    return test_summary(argv[0]);
}
