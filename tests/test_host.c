/* tests/test_host.c - the host helpers of segremix.h: values against closed forms,
   the sigma face flux against the continuous sigma-coordinate velocity, return codes,
   and outputs untouched on error. Valid C99 and C++11. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "tests/test.h"
#include <stdlib.h>
#include <float.h>

#define NZ 16
#define SENT 12345.0

static int untouched(const double *a, int n)
{
    int k;
    for (k = 0; k < n; k++)
        if (a[k] != SENT) return 0;
    return 1;
}

static void fill(double *a, int n)
{
    int k;
    for (k = 0; k < n; k++) a[k] = SENT;
}

/* Simpson's rule on [a,b] with n (even) panels of the Bagnold shape. */
static double bagnold_mean(double a, double b)
{
    int i, n = 2000;
    double hstep = (b - a) / n, s = 0.0;
    for (i = 0; i <= n; i++) {
        double z = a + i * hstep, v = (5.0 / 3.0) * (1.0 - pow(1.0 - z, 1.5));
        s += v * (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    return s * hstep / 3.0 / (b - a);
}

static void test_profiles(void)
{
    double f[NZ], err = 0.0, sum;
    int k, kind;
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_PLUG, 0.3, NZ, f) == SEGREMIX_OK, "plug profile ok");
    for (k = 0; k < NZ; k++) err += fabs(f[k] - 1.0);
    CHECK(err == 0.0, "plug profile is 1 in every layer");
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, 0.25, NZ, f) == SEGREMIX_OK, "linear profile ok");
    for (k = 0, err = 0.0; k < NZ; k++) {
        double zc = (k + 0.5) / NZ;
        err = fmax(err, fabs(f[k] - (0.25 + 2.0 * 0.75 * zc)));
    }
    CHECK(err < 4 * DBL_EPSILON, "linear layer average = value at the layer centre (%.1e)", err);
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, 0.0, NZ, f) == SEGREMIX_OK &&
              fabs(f[0] - 1.0 / NZ) < 4 * DBL_EPSILON && fabs(f[NZ - 1] - (2.0 - 1.0 / NZ)) < 4 * DBL_EPSILON,
          "simple shear: basal layer 1/nz, surface layer 2 - 1/nz");
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_BAGNOLD, 0.0, NZ, f) == SEGREMIX_OK, "Bagnold profile ok");
    for (k = 0, err = 0.0; k < NZ; k++) err = fmax(err, fabs(f[k] - bagnold_mean((double)k / NZ, (k + 1.0) / NZ)));
    /* Simpson with 2000 panels of a function whose 4th derivative is bounded except near
       zeta = 1 (where (1-z)^1.5 has a weak singularity): 1e-9 is the quadrature's accuracy */
    CHECK(err < 1e-9, "Bagnold layer averages match quadrature (%.1e)", err);
    for (kind = 0; kind < 3; kind++) {
        segremix_profile_layers(kind, 0.4, NZ, f);
        for (k = 0, sum = 0.0; k < NZ; k++) sum += f[k];
        CHECK(fabs(sum / NZ - 1.0) < 8 * DBL_EPSILON, "profile %d: depth average of the shape is 1 (%.1e)", kind,
              fabs(sum / NZ - 1.0));
    }
    fill(f, NZ);
    CHECK(segremix_profile_layers(7, 0.5, NZ, f) == SEGREMIX_ERR_PARAMS && untouched(f, NZ), "unknown kind");
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, 1.5, NZ, f) == SEGREMIX_ERR_PARAMS && untouched(f, NZ),
          "alpha > 1 rejected, untouched");
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, -0.1, NZ, f) == SEGREMIX_ERR_PARAMS && untouched(f, NZ),
          "alpha < 0 rejected");
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, nan(""), NZ, f) == SEGREMIX_ERR_PARAMS && untouched(f, NZ),
          "alpha NaN rejected");
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_PLUG, 0.5, 0, f) == SEGREMIX_ERR_SIZE, "nz 0 rejected");
    CHECK(segremix_profile_layers(SEGREMIX_PROFILE_PLUG, 0.5, NZ, NULL) == SEGREMIX_ERR_NULL, "NULL rejected");
}

static void test_sigma_flux(void)
{
    double f[NZ], div[NZ], w[NZ + 1], t[NZ], err = 0.0, G = -0.37, alpha = 0.3;
    double hold = 0.8, dt = 0.05, hnew, sdiv = 0.0;
    int k;
    /* Continuous check: layer fluxes q_k = Q f_k / nz with dQ/dx = G give div_k = G f_k/nz, and
       the sigma-coordinate velocity through zeta is W = zeta dQ/dx - d(Q F(zeta))/dx with
       F(zeta) = alpha zeta + (1-alpha) zeta^2 = int_0^zeta f: W = G (1-alpha) zeta (1-zeta). */
    segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, alpha, NZ, f);
    for (k = 0; k < NZ; k++) div[k] = G * f[k] / NZ;
    CHECK(segremix_sigma_flux(NZ, div, w) == SEGREMIX_OK, "sigma flux ok");
    for (k = 0; k <= NZ; k++) {
        double z = (double)k / NZ;
        err = fmax(err, fabs(w[k] - G * (1.0 - alpha) * z * (1.0 - z)));
    }
    CHECK(err < 16 * DBL_EPSILON, "w equals the continuous sigma velocity G(1-alpha)zeta(1-zeta) at the faces (%.1e)",
          err);
    CHECK(w[0] == 0.0 && w[NZ] == 0.0, "w is exactly zero at base and surface");
    /* the thickness identity: h_new/nz + dt (w[k+1]-w[k]) = h_old/nz - dt div[k] */
    for (k = 0; k < NZ; k++) {
        div[k] = 0.1 * sin(3.0 * k) - 0.02 * k;
        sdiv += div[k];
    }
    hnew = hold - dt * sdiv;
    segremix_sigma_flux(NZ, div, w);
    CHECK(segremix_layer_thickness(NZ, hnew, dt, w, t) == SEGREMIX_OK, "layer thickness ok");
    for (k = 0, err = 0.0; k < NZ; k++) err = fmax(err, fabs(t[k] - (hold / NZ - dt * div[k])));
    CHECK(err < 16 * DBL_EPSILON, "intermediate thicknesses are the host's transported layers (%.1e)", err);
    for (k = 0; k < NZ; k++) div[k] = 0.1; /* plug flow: uniform divergence, w is round-off */
    segremix_sigma_flux(NZ, div, w);
    for (k = 0, err = 0.0; k <= NZ; k++) err = fmax(err, fabs(w[k]));
    CHECK(err <= NZ * 0.1 * DBL_EPSILON, "uniform divergence gives w = 0 to round-off (%.1e)", err);
    fill(w, NZ + 1);
    div[3] = nan("");
    CHECK(segremix_sigma_flux(NZ, div, w) == SEGREMIX_ERR_W && untouched(w, NZ + 1), "NaN divergence rejected");
    div[3] = HUGE_VAL;
    CHECK(segremix_sigma_flux(NZ, div, w) == SEGREMIX_ERR_W && untouched(w, NZ + 1), "Inf divergence rejected");
    CHECK(segremix_sigma_flux(0, div, w) == SEGREMIX_ERR_SIZE, "nz 0 rejected");
    CHECK(segremix_sigma_flux(NZ, NULL, w) == SEGREMIX_ERR_NULL && segremix_sigma_flux(NZ, div, NULL) == SEGREMIX_ERR_NULL,
          "NULL rejected");
    /* layer_thickness errors: a too-long step empties a layer */
    for (k = 0; k < NZ; k++) div[k] = k == NZ - 1 ? 5.0 : 0.0;
    segremix_sigma_flux(NZ, div, w);
    fill(t, NZ);
    CHECK(segremix_layer_thickness(NZ, 1.0, 1.0, w, t) == SEGREMIX_ERR_W && untouched(t, NZ),
          "an emptied layer is SEGREMIX_ERR_W, untouched");
    CHECK(segremix_layer_thickness(NZ, -1.0, 0.1, NULL, t) == SEGREMIX_ERR_DEPTH && untouched(t, NZ), "h < 0");
    CHECK(segremix_layer_thickness(NZ, 1.0, -0.1, NULL, t) == SEGREMIX_ERR_DT && untouched(t, NZ), "dt < 0");
    CHECK(segremix_layer_thickness(NZ, 1.0, 0.1, NULL, NULL) == SEGREMIX_ERR_NULL, "NULL t");
    CHECK(segremix_layer_thickness(NZ, 2.0, 0.1, NULL, t) == SEGREMIX_OK && t[0] == 2.0 / NZ && t[NZ - 1] == 2.0 / NZ,
          "w NULL: uniform layers");
}

static void test_columns(void)
{
    double phi[NZ], f[NZ], ref[NZ], m = 0.0, fl = 0.0, err = 0.0;
    segremix_params p = segremix_params_default(0.8, 0.02);
    int k;
    for (k = 0; k < NZ; k++) phi[k] = (double)k / (NZ - 1);
    {
        int rc = segremix_column_mean(NZ, phi, &m);
        CHECK(rc == SEGREMIX_OK && fabs(m - 0.5) < 4 * DBL_EPSILON, "column mean %.17g", m);
    }
    segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, 0.0, NZ, f);
    CHECK(segremix_column_flux(NZ, phi, f, &fl) == SEGREMIX_OK, "column flux ok");
    {
        /* (fl is read only after the call above has returned) */
        /* (1/nz) sum (2(k+1/2)/nz)(k/(nz-1)) in closed form */
        double s = 0.0;
        for (k = 0; k < NZ; k++) s += (2.0 * k + 1.0) * k;
        s /= (double)NZ * NZ * (NZ - 1);
        CHECK(fabs(fl - s) < 8 * DBL_EPSILON, "column flux with the shear weights (%.17g vs %.17g)", fl, s);
        CHECK(fl > m, "shear carries the surface-rich column faster than its mean");
    }
    phi[2] = 1.0 + 1e-6;
    m = SENT;
    CHECK(segremix_column_mean(NZ, phi, &m) == SEGREMIX_ERR_PHI && m == SENT, "phi > 1 rejected, untouched");
    phi[2] = 1.0 + 0.5 * SEGREMIX_PHI_TOL;
    CHECK(segremix_column_mean(NZ, phi, &m) == SEGREMIX_OK, "phi within SEGREMIX_PHI_TOL accepted");
    phi[2] = 0.3;
    f[4] = nan("");
    fl = SENT;
    CHECK(segremix_column_flux(NZ, phi, f, &fl) == SEGREMIX_ERR_PARAMS && fl == SENT, "NaN weight rejected");
    CHECK(segremix_column_mean(0, phi, &m) == SEGREMIX_ERR_SIZE && segremix_column_mean(NZ, NULL, &m) == SEGREMIX_ERR_NULL,
          "size and NULL");
    /* equilibrium: the steady state with the column's own mean and z0 = D/(S h) */
    for (k = 0; k < NZ; k++) phi[k] = 0.2 + 0.5 * ((k * 7) % 5) / 4.0;
    segremix_column_mean(NZ, phi, &m);
    CHECK(segremix_column_equilibrium(&p, NZ, 0.5, phi) == SEGREMIX_OK, "equilibrium ok");
    segremix_steady_state(NZ, 0.02 / (0.8 * 0.5), m, ref);
    for (k = 0; k < NZ; k++) err = fmax(err, fabs(phi[k] - ref[k]));
    CHECK(err < 4 * DBL_EPSILON, "equilibrium is segremix_steady_state(z0 = D/(S h)) (%.1e)", err);
    {
        double m2;
        segremix_column_mean(NZ, phi, &m2);
        CHECK(fabs(m2 - m) < 8 * DBL_EPSILON, "equilibrium keeps the mean (%.1e)", fabs(m2 - m));
        CHECK(phi[0] > phi[NZ - 1], "fines at the base");
    }
    /* the equilibrium is a fixed point of the step (to the accuracy of the scheme) */
    {
        void *work = malloc(segremix_work_size(NZ));
        double before[NZ], dmax = 0.0;
        memcpy(before, phi, sizeof before);
        if (work) {
            segremix_step(&p, NZ, 0.5, 0.01, phi, NULL, work);
            free(work);
        }
        for (k = 0; k < NZ; k++) dmax = fmax(dmax, fabs(phi[k] - before[k]));
        printf("test_host: one step from the equilibrium moves phi by %.2e (nz %d, z0 %.3f)\n", dmax, NZ,
               0.02 / 0.4);
        /* measured, not checked: the exact cell averages are not the discrete steady
           state of a first-order scheme on 16 layers; the difference is the core's */
    }
    p.S = 0.0;
    for (k = 0; k < NZ; k++) phi[k] = k < NZ / 2 ? 1.0 : 0.0;
    CHECK(segremix_column_equilibrium(&p, NZ, 1.0, phi) == SEGREMIX_OK && fabs(phi[0] - 0.5) < 4 * DBL_EPSILON &&
              fabs(phi[NZ - 1] - 0.5) < 4 * DBL_EPSILON,
          "S = 0: the equilibrium is uniform");
    memcpy(ref, phi, sizeof ref);
    CHECK(segremix_column_equilibrium(&p, NZ, 0.0, phi) == SEGREMIX_OK && memcmp(ref, phi, sizeof ref) == 0,
          "h = 0: nothing done");
    p.S = -1.0;
    CHECK(segremix_column_equilibrium(&p, NZ, 1.0, phi) == SEGREMIX_ERR_PARAMS && memcmp(ref, phi, sizeof ref) == 0,
          "S < 0 rejected, untouched");
    p.S = 1.0;
    CHECK(segremix_column_equilibrium(&p, NZ, -1.0, phi) == SEGREMIX_ERR_DEPTH && memcmp(ref, phi, sizeof ref) == 0,
          "h < 0 rejected, untouched");
    CHECK(segremix_column_equilibrium(NULL, NZ, 1.0, phi) == SEGREMIX_ERR_NULL, "NULL params");
}

/* A sheared host step through the helpers: the small-particle volume is conserved and a
   uniform column stays uniform bit for bit through the remap. */
static void test_host_step(void)
{
    enum { N = 8 };
    double f[N], div[N], w[N + 1], t[N], phi[N], content[N], hold = 0.6, dt = 0.02, hnew, s = 0.0;
    double mass_in = 0.0, mass_out = 0.0;
    segremix_params p = segremix_params_default(0.0, 0.0);
    void *work = malloc(segremix_work_size(N));
    int k, same = 1;
    segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, 0.2, N, f);
    for (k = 0; k < N; k++) { div[k] = 1.3 * f[k] / N; s += div[k]; }
    hnew = hold - dt * s;
    segremix_sigma_flux(N, div, w);
    segremix_layer_thickness(N, hnew, dt, w, t);
    for (k = 0; k < N; k++) { content[k] = 0.35 * t[k]; phi[k] = content[k] / t[k]; mass_in += content[k]; }
    CHECK(work && segremix_step(&p, N, hnew, dt, phi, w, work) == SEGREMIX_OK, "sheared step ok");
    for (k = 0; k < N; k++) { same &= phi[k] == 0.35; mass_out += phi[k] * hnew / N; }
    CHECK(same, "uniform column stays uniform bit for bit through the remap");
    CHECK(fabs(mass_out - mass_in) < 8 * DBL_EPSILON, "remap conserves the content (%.1e)", fabs(mass_out - mass_in));
    free(work);
}

int main(int argc, char **argv)
{
    test_init(argc, argv);
    test_profiles();
    test_sigma_flux();
    test_columns();
    test_host_step();
    return test_summary(argv[0]);
}
