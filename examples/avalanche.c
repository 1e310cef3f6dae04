/* examples/avalanche.c - a Savage-Hutter avalanche host that carries segremix columns.
 *
 * The showcase behind `make demo`. A granular dam break down an inclined chute:
 *   h_t + (h u)_x = 0
 *   (h u)_t + (h u^2 + K g cos(theta) h^2 / 2)_x = g h (sin(theta) - mu sgn(u) cos(theta))
 * (Savage & Hutter 1989, flat inclined bed, no curvature), K the active/passive
 * earth-pressure coefficient from the internal and basal friction angles, mu = tan(delta)
 * Coulomb basal friction. Finite volumes: HLL fluxes with Toro's wet/dry wave speeds,
 * first order, CFL time step, walls at both ends (a closed box, so every species' mass
 * is an invariant to check). Units: g = 1, reservoir depth h0 = 1 (lengths in h0, times
 * in sqrt(h0/g)); S and D are in those units (S_r, D_r of eq. 2.21 for L = H = h0).
 *
 * Each column carries nz sigma layers of the small-particle fraction phi (layer 0 = base).
 * Layer k moves downslope at ubar f_k, f_k the layer average of the velocity profile:
 * plug flow (f = 1) or the linear shear u = ubar (alpha + 2 (1 - alpha) zeta) of
 * Gray & Kokelaar (2010). The host stores the small-particle volume c_k = phi_k h/nz of
 * each layer, advects it upwind with the layer fluxes q_k = F f_k / nz (F the HLL mass
 * flux), and passes segremix_step the face flux w that keeps the sigma layers uniform
 * (segremix_sigma_flux of the layer divergences) with phi = c_k / t_k on the intermediate
 * layers t_k = h_new/nz + dt (w[k+1] - w[k]). Surface grains outrun the front, are
 * pushed down into the thin front by w, overrun, and segregate up again: the breaking
 * size-segregation wave that makes a coarse-rich front.
 *
 * The column step takes the host's own dt everywhere, also in the thin front where
 * S dt / h is huge (segremix coarsens its grid or sets the equilibrium there); dry cells (h == 0) are skipped.
 *
 * Usage: avalanche [--plug] [--alpha A] [--bagnold] [--fingering] [--nx N] [--nz N] [--tend T]
 *                  [--kappa K] [--shear] [--out DIR] [--quiet]
 * --kappa K: the asymmetric segregation flux phi (1-phi) (1-K phi) (params.kappa, issue 11);
 * --shear: S and D proportional to the profile's shear rate (segremix_profile_shear,
 * segremix_step_var), scaled to depth means S and D; with --bagnold (the Bagnold profile)
 * they vary through the depth, with the linear profile the shear rate is uniform.
 * Writes DIR/avalanche_phi.svg, DIR/avalanche_front.svg, DIR/avalanche_NNN.vtk
 * (default DIR = build/demo) and prints its checks (tests/test.h summary line).
 * Without --plug it also runs the plug-flow twin for comparison and the resolution
 * study of the front. It also prints the CPU time spent in the column step (the
 * segremix calls) against the time of its own layer transport. */
#if !defined(_POSIX_C_SOURCE) && !defined(_WIN32)
#define _POSIX_C_SOURCE 199309L
#endif
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "tests/test.h"
#include <stdlib.h>
#include <time.h>

#define NFRAME 4
#define NHIST 400

typedef struct cfg {
    int nx, nz, fingering, profile, quiet, passive, shear;
    double kappa; /* asymmetry of the segregation flux (params.kappa) */
    double L, xgate, h0, theta, delta, phi_int, dlarge, alpha, S, D, phi0, tend, cfl;
    double hthr;  /* depth that marks the front */
    double fcfl;  /* the time step is cfl dx / (fcfl (|u| + 2c)); 0: the profile's max f */
    const char *out;
} cfg;

typedef struct run {
    cfg c;
    double dx, g_sin, g_cos, Kact, Kpas;
    double *h, *hu, *cc, *f, *phi, *w, *t, *div, *fl, *ql, *hn, *hun, *ccn;
    double *sface, *dface; /* --shear: S and D at the layer faces (segremix_step_var) */
    double *frame_h[NFRAME], *frame_phi[NFRAME], frame_t[NFRAME];
    double hist_t[NHIST], hist_xf[NHIST];
    int nhist;
    void *work;
    size_t work_bytes;
    /* diagnostics */
    long steps, rejected, calls, substeps_total, regime_count[3], negative_h;
    int substeps_max, bad_phi;
    double mass0[3], massdev[3], t_final;
    double t_transport, t_column; /* CPU seconds in the layer transport and in segremix */
} run;

/* thread CPU time in seconds where POSIX has it, else clock() */
static double cpu_seconds(void)
{
#if defined(CLOCK_THREAD_CPUTIME_ID)
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#else
    return (double)clock() / CLOCKS_PER_SEC;
#endif
}

static double *dalloc(size_t n)
{
    double *p = (double *)calloc(n ? n : 1, sizeof(double));
    if (!p) { fprintf(stderr, "out of memory\n"); exit(2); }
    return p;
}

/* Savage & Hutter's earth-pressure coefficients (active: extending flow). */
static void earth_pressure(double phi_int, double delta, double *kact, double *kpas)
{
    double c2 = cos(phi_int) * cos(phi_int), d2 = cos(delta) * cos(delta);
    double r = sqrt(1.0 - c2 / d2);
    *kact = 2.0 / c2 * (1.0 - r) - 1.0;
    *kpas = 2.0 / c2 * (1.0 + r) - 1.0;
}

/* The dam break extends everywhere, where Savage-Hutter's K is K_act. With --passive,
   K_pas where the flow compresses (du/dx < 0), as in the original model; a dry neighbour
   has no velocity, so the cell's own stands in for it. (That switch reacts to round-off
   differences of u in the uniformly accelerating reservoir and sends spurious waves:
   the dam-break study below then stops converging, which is why it is not the default.) */
static double cell_K(const run *r, int i)
{
    const double *u = r->hn; /* velocities are stashed in hn before the step */
    int n = r->c.nx, ir = i < n - 1 && r->h[i + 1] > 0.0 ? i + 1 : i, il = i > 0 && r->h[i - 1] > 0.0 ? i - 1 : i;
    if (!r->c.passive) return r->Kact;
    return u[ir] - u[il] >= 0.0 ? r->Kact : r->Kpas;
}

/* HLL flux at a face between states (hl, ul, Kl) and (hr, ur, Kr); Toro's dry-bed speeds. */
static void hll(const run *r, double hl, double ul, double kl, double hr, double ur, double kr,
                double *fh, double *fm)
{
    double bl = kl * r->g_cos, br = kr * r->g_cos;
    double cl = sqrt(bl * hl), cr = sqrt(br * hr), sl, sr;
    double fhl = hl * ul, fml = hl * ul * ul + 0.5 * bl * hl * hl;
    double fhr = hr * ur, fmr = hr * ur * ur + 0.5 * br * hr * hr;
    if (hl <= 0.0 && hr <= 0.0) { *fh = 0.0; *fm = 0.0; return; }
    if (hl <= 0.0) { sl = ur - 2.0 * cr; sr = ur + cr; }
    else if (hr <= 0.0) { sl = ul - cl; sr = ul + 2.0 * cl; }
    else { sl = fmin(ul - cl, ur - cr); sr = fmax(ul + cl, ur + cr); }
    if (sl >= 0.0) { *fh = fhl; *fm = fml; }
    else if (sr <= 0.0) { *fh = fhr; *fm = fmr; }
    else {
        *fh = (sr * fhl - sl * fhr + sl * sr * (hr - hl)) / (sr - sl);
        *fm = (sr * fml - sl * fmr + sl * sr * (hr * ur - hl * ul)) / (sr - sl);
    }
}

static double velocity(double h, double hu) { return h > 1e-12 ? hu / h : 0.0; }

static void run_init(run *r, const cfg *c)
{
    int i, k, nx = c->nx, nz = c->nz;
    memset(r, 0, sizeof *r);
    r->c = *c;
    r->dx = c->L / nx;
    r->g_sin = sin(c->theta);
    r->g_cos = cos(c->theta);
    earth_pressure(c->phi_int, c->delta, &r->Kact, &r->Kpas);
    r->h = dalloc((size_t)nx); r->hu = dalloc((size_t)nx);
    r->hn = dalloc((size_t)nx); r->hun = dalloc((size_t)nx);
    r->cc = dalloc((size_t)nx * nz); r->ccn = dalloc((size_t)nx * nz);
    r->fl = dalloc((size_t)nx + 1); r->ql = dalloc((size_t)nx + 1);
    r->f = dalloc((size_t)nz); r->phi = dalloc((size_t)nz); r->t = dalloc((size_t)nz);
    r->div = dalloc((size_t)nz); r->w = dalloc((size_t)nz + 1);
    r->sface = dalloc((size_t)nz + 1); r->dface = dalloc((size_t)nz + 1);
    if (c->shear) {
        /* S and D proportional to the shear rate (Trewhela, Ancey & Gray 2021), scaled so
           that their depth means are c->S and c->D: the shear rate's mean is 2(1 - alpha)
           for LINEAR (uniform: the same as constant S), 5/3 for BAGNOLD */
        double gbar = c->profile == SEGREMIX_PROFILE_BAGNOLD ? 5.0 / 3.0 : 2.0 * (1.0 - c->alpha);
        if (segremix_profile_shear(c->profile, c->alpha, nz, r->sface) != SEGREMIX_OK || !(gbar > 0.0)) {
            fprintf(stderr, "--shear needs a sheared profile (not plug flow)\n");
            exit(2);
        }
        for (k = 0; k <= nz; k++) {
            r->dface[k] = c->D * r->sface[k] / gbar;
            r->sface[k] = c->S * r->sface[k] / gbar;
        }
    }
    for (k = 0; k < NFRAME; k++) {
        r->frame_h[k] = dalloc((size_t)nx);
        r->frame_phi[k] = dalloc((size_t)nx * nz);
    }
    r->work_bytes = segremix_work_size(nz);
    r->work = malloc(r->work_bytes);
    if (!r->work) exit(2);
    if (segremix_profile_layers(c->profile, c->alpha, nz, r->f) != SEGREMIX_OK) {
        fprintf(stderr, "bad profile\n");
        exit(2);
    }
    /* the hopper: a homogeneous mix at rest behind a gate at x = xgate */
    for (i = 0; i < nx; i++) {
        double x = (i + 0.5) * r->dx;
        r->h[i] = x < c->xgate ? c->h0 : 0.0;
        r->hu[i] = 0.0;
        for (k = 0; k < nz; k++) r->cc[(size_t)i * nz + k] = r->h[i] / nz * c->phi0;
    }
}

static void run_free(run *r)
{
    int k;
    free(r->h); free(r->hu); free(r->hn); free(r->hun); free(r->cc); free(r->ccn);
    free(r->fl); free(r->ql); free(r->f); free(r->phi); free(r->t); free(r->div); free(r->w);
    free(r->sface); free(r->dface);
    for (k = 0; k < NFRAME; k++) { free(r->frame_h[k]); free(r->frame_phi[k]); }
    free(r->work);
}

/* phi of cell i, layer k, for output (0.5 stands in for a dry cell's undefined value). */
static double cell_phi(const run *r, const double *h, const double *cc, int i, int k)
{
    int nz = r->c.nz;
    return h[i] > 0.0 ? cc[(size_t)i * nz + k] / (h[i] / nz) : r->c.phi0;
}

/* Masses per unit width: 0 bulk, 1 small, 2 large. */
static void masses(const run *r, double m[3])
{
    int i, k, nz = r->c.nz;
    double b = 0.0, s = 0.0;
    for (i = 0; i < r->c.nx; i++) {
        b += r->h[i];
        for (k = 0; k < nz; k++) s += r->cc[(size_t)i * nz + k];
    }
    m[0] = b * r->dx;
    m[1] = s * r->dx;
    m[2] = (b - s) * r->dx;
}

/* Front: where h falls through hthr, linearly interpolated between cell centres. */
static double front(const run *r)
{
    int i;
    for (i = r->c.nx - 1; i >= 0; i--)
        if (r->h[i] >= r->c.hthr) {
            double x = (i + 0.5) * r->dx;
            if (i + 1 < r->c.nx && r->h[i] > r->h[i + 1])
                x += r->dx * (r->h[i] - r->c.hthr) / (r->h[i] - r->h[i + 1]);
            return x;
        }
    return 0.0;
}

/* The exact front of the dam break on an incline in the frame that accelerates with
   m = g (sin(theta) - mu cos(theta)) (Mangeney et al. 2000): the Ritter fan
   h = (2 c0 - xi)^2 / (9 beta), xi = (x - xgate - m t^2/2)/t, beta = K g cos(theta). The
   reflection from the back wall never reaches the tip, so this holds for all t (while
   u > 0 everywhere, i.e. tan(theta) > mu, and the flow stays active). */
static double exact_front(const run *r, double t)
{
    double beta = r->Kact * r->g_cos, c0 = sqrt(beta * r->c.h0);
    double m = r->g_sin - tan(r->c.delta) * r->g_cos;
    return r->c.xgate + 0.5 * m * t * t + t * (2.0 * c0 - 3.0 * sqrt(beta * r->c.hthr));
}

/* The exact depth of that fan, valid ahead of the rarefaction that leaves the back wall
   (whose head is at m t^2/2 + c0 t): h0 behind the fan, zero beyond its tip. */
static double exact_depth(const run *r, double x, double t)
{
    double beta = r->Kact * r->g_cos, c0 = sqrt(beta * r->c.h0);
    double m = r->g_sin - tan(r->c.delta) * r->g_cos, xi;
    if (t <= 0.0) return x < r->c.xgate ? r->c.h0 : 0.0;
    xi = (x - r->c.xgate - 0.5 * m * t * t) / t;
    if (xi <= -c0) return r->c.h0;
    if (xi >= 2.0 * c0) return 0.0;
    return (2.0 * c0 - xi) * (2.0 * c0 - xi) / (9.0 * beta);
}

/* L1 error of h against exact_depth over the part of the chute the wall has not reached. */
static double depth_error(const run *r, double t)
{
    double beta = r->Kact * r->g_cos, c0 = sqrt(beta * r->c.h0);
    double m = r->g_sin - tan(r->c.delta) * r->g_cos, xw = 0.5 * m * t * t + c0 * t + 0.5, e = 0.0;
    int i;
    for (i = 0; i < r->c.nx; i++) {
        double x = (i + 0.5) * r->dx;
        if (x > xw) e += fabs(r->h[i] - exact_depth(r, x, t)) * r->dx;
    }
    return e;
}

static double max_speed(const run *r)
{
    int i;
    double fmax = 1.0, s = 0.0;
    for (i = 0; i < r->c.nz; i++) fmax = fmax > r->f[i] ? fmax : r->f[i];
    if (r->c.fcfl > 0.0) fmax = r->c.fcfl;
    for (i = 0; i < r->c.nx; i++) {
        double u = velocity(r->h[i], r->hu[i]);
        double c = sqrt((r->c.passive ? r->Kpas : r->Kact) * r->g_cos * r->h[i]);
        double v = fmax * (fabs(u) + 2.0 * c);
        s = s > v ? s : v;
    }
    return s;
}

/* One host step of length dt: hydraulics, layer transport, then segremix per column.
   Returns 0, or -1 when some layer would be emptied (the caller halves dt). */
static int host_step(run *r, double dt)
{
    int i, k, nx = r->c.nx, nz = r->c.nz;
    double lam = dt / r->dx, tc;
    segremix_params p = segremix_params_default(r->c.S, r->c.D);
    p.kappa = r->c.kappa;
    /* velocities for K */
    for (i = 0; i < nx; i++) r->hn[i] = velocity(r->h[i], r->hu[i]);
    /* face fluxes; walls at both ends (zero mass flux, pressure from the inside) */
    r->fl[0] = 0.0;
    r->ql[0] = 0.5 * cell_K(r, 0) * r->g_cos * r->h[0] * r->h[0];
    r->fl[nx] = 0.0;
    r->ql[nx] = 0.5 * cell_K(r, nx - 1) * r->g_cos * r->h[nx - 1] * r->h[nx - 1];
    for (i = 1; i < nx; i++)
        hll(r, r->h[i - 1], r->hn[i - 1], cell_K(r, i - 1), r->h[i], r->hn[i], cell_K(r, i),
            &r->fl[i], &r->ql[i]);
    /* new depth; momentum with gravity and Coulomb friction (friction can stop, never reverse) */
    for (i = 0; i < nx; i++) {
        double hn = r->h[i] - lam * (r->fl[i + 1] - r->fl[i]);
        /* gravity with the new depth, like the friction below: per unit mass the source
           is then exactly dt g (sin - mu cos); with the old depth a cell that is filling at
           the front would feel friction on mass that gravity never accelerated */
        double mom = r->hu[i] - lam * (r->ql[i + 1] - r->ql[i]) + dt * r->g_sin * hn;
        if (hn < 0.0) { r->negative_h++; return -1; }
        r->hn[i] = hn;
        if (hn > 1e-12) {
            double mu = tan(r->c.delta), u = mom / hn, dec;
            if (r->c.fingering) { /* coarse grains at the base are more frictional */
                double phib = cell_phi(r, r->h, r->cc, i, 0);
                mu = tan(r->c.delta) * phib + tan(r->c.delta + r->c.dlarge) * (1.0 - phib);
            }
            dec = dt * r->g_cos * mu;
            u = fabs(u) <= dec ? 0.0 : (u > 0.0 ? u - dec : u + dec);
            r->hun[i] = hn * u;
        } else r->hun[i] = 0.0;
    }
    /* layer transport of the small-particle volume, upwind with the layer fluxes */
    tc = cpu_seconds();
    for (i = 0; i < nx; i++)
        for (k = 0; k < nz; k++) r->ccn[(size_t)i * nz + k] = r->cc[(size_t)i * nz + k];
    for (i = 1; i < nx; i++) {
        double F = r->fl[i];
        int up = F >= 0.0 ? i - 1 : i;
        for (k = 0; k < nz; k++) {
            double q = F * r->f[k] / nz;
            double g = q * cell_phi(r, r->h, r->cc, up, k);
            r->ccn[(size_t)(i - 1) * nz + k] -= lam * g;
            r->ccn[(size_t)i * nz + k] += lam * g;
        }
    }
    r->t_transport += cpu_seconds() - tc;
    /* the column step, one call per wet column, with the host's dt */
    tc = cpu_seconds();
    for (i = 0; i < nx; i++) {
        double hn = r->hn[i], *ci = r->ccn + (size_t)i * nz;
        segremix_stats st;
        int rc;
        double dq;
        if (hn <= 0.0) { for (k = 0; k < nz; k++) ci[k] = 0.0; continue; } /* dry */
        /* one divide a column, not two a layer: layer k carries the share f[k]/nz of the
           depth-integrated flux */
        dq = (r->fl[i + 1] - r->fl[i]) / ((double)nz * r->dx);
        for (k = 0; k < nz; k++) r->div[k] = dq * r->f[k];
        segremix_sigma_flux(nz, r->div, r->w);
        if (segremix_layer_thickness(nz, hn, dt, r->w, r->t) != SEGREMIX_OK) return -1;
        for (k = 0; k < nz; k++) {
            double v = ci[k] / r->t[k];
            if (v < -SEGREMIX_PHI_TOL || v > 1.0 + SEGREMIX_PHI_TOL) r->bad_phi++;
            r->phi[k] = v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
        }
        if (r->c.shear) { /* the variable-coefficient step reports no stats */
            rc = segremix_step_var(&p, nz, hn, dt, r->phi, r->w, r->sface, r->dface, r->work);
            st.substeps = 0;
            st.regime = -1;
        } else
            rc = segremix_step_ex(&p, nz, hn, dt, r->phi, r->w, r->work, r->work_bytes, &st);
        if (rc != SEGREMIX_OK) {
            fprintf(stderr, "segremix_step: %s (cell %d, h %g)\n", segremix_result_string(rc), i, hn);
            return -1;
        }
        r->calls++;
        r->substeps_total += st.substeps;
        if (st.substeps > r->substeps_max) r->substeps_max = st.substeps;
        if (st.regime >= 0 && st.regime < 3) r->regime_count[st.regime]++;
        for (k = 0; k < nz; k++) ci[k] = r->phi[k] * (hn / nz);
    }
    r->t_column += cpu_seconds() - tc;
    /* accept */
    memcpy(r->h, r->hn, (size_t)nx * sizeof(double));
    memcpy(r->hu, r->hun, (size_t)nx * sizeof(double));
    memcpy(r->cc, r->ccn, (size_t)nx * nz * sizeof(double));
    return 0;
}

static void snapshot(run *r, int j, double t)
{
    int i, k, nz = r->c.nz;
    r->frame_t[j] = t;
    for (i = 0; i < r->c.nx; i++) {
        r->frame_h[j][i] = r->h[i];
        for (k = 0; k < nz; k++) r->frame_phi[j][(size_t)i * nz + k] = cell_phi(r, r->h, r->cc, i, k);
    }
}

static void run_all(run *r)
{
    double t = 0.0, tout[NFRAME], m[3];
    int j = 0, k;
    for (k = 0; k < NFRAME; k++) tout[k] = r->c.tend * k / (NFRAME - 1);
    masses(r, r->mass0);
    snapshot(r, j++, 0.0);
    r->hist_t[0] = 0.0;
    r->hist_xf[0] = front(r);
    r->nhist = 1;
    while (j < NFRAME) {
        double dt = r->c.cfl * r->dx / max_speed(r);
        if (t + dt >= tout[j]) dt = tout[j] - t;
        while (host_step(r, dt) != 0) { dt *= 0.5; r->rejected++; }
        t += dt;
        r->steps++;
        masses(r, m);
        for (k = 0; k < 3; k++) {
            double dev = fabs(m[k] - r->mass0[k]) / r->mass0[k];
            if (dev > r->massdev[k]) r->massdev[k] = dev;
        }
        if (r->nhist < NHIST && t >= r->c.tend * r->nhist / (NHIST - 1)) {
            r->hist_t[r->nhist] = t;
            r->hist_xf[r->nhist] = front(r);
            r->nhist++;
        }
        if (t >= tout[j]) {
            if (!r->c.quiet)
                printf("  t = %6.3f  front %8.4f (exact fan %8.4f)  mass bulk %.15g small %.15g large %.15g\n",
                       t, front(r), exact_front(r, t), m[0], m[1], m[2]);
            snapshot(r, j++, t);
        }
    }
    r->t_final = t;
}

/* ---- output: SVG by hand, legacy VTK ---- */

static void grey(double phi, char *buf)
{
    /* coarse (phi = 0) dark, fine (phi = 1) light, as in the paper's figures */
    int v = (int)(40 + 200 * (phi < 0 ? 0 : phi > 1 ? 1 : phi) + 0.5);
    sprintf(buf, "#%02x%02x%02x", v, (v * 9) / 10, (v * 7) / 10);
}

static int write_phi_svg(const run *r, const char *path)
{
    FILE *fp = fopen(path, "w");
    int j, i, k, nz = r->c.nz, W = 1000, ph = 110, top = 30;
    double sx = W / r->c.L, sz;
    if (!fp) return -1;
    fprintf(fp, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                "font-family=\"sans-serif\" font-size=\"12\">\n", W + 20, top + NFRAME * ph + 40);
    fprintf(fp, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    fprintf(fp, "<text x=\"10\" y=\"18\">Small-particle fraction phi(x, z) in a Savage-Hutter dam break "
                "(%s, S=%g, D=%g, nx=%d, nz=%d). Light: fines, dark: coarse.</text>\n",
            r->c.profile == SEGREMIX_PROFILE_PLUG ? "plug flow" : "linear shear", r->c.S, r->c.D,
            r->c.nx, nz);
    for (j = 0; j < NFRAME; j++) {
        double base = top + (j + 1) * ph - 10, hmax = 0.0;
        for (i = 0; i < r->c.nx; i++) hmax = hmax > r->frame_h[j][i] ? hmax : r->frame_h[j][i];
        sz = 80.0 / (hmax > 0.0 ? hmax : 1.0); /* each panel fills its height: exaggeration printed */
        fprintf(fp, "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">t = %.2f, max depth %.3f h0, "
                    "vertical scale x%.0f</text>\n", W + 10, base - 85, r->frame_t[j], hmax, sz / sx);
        fprintf(fp, "<line x1=\"10\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"black\"/>\n",
                base, W + 10, base);
        for (i = 0; i < r->c.nx; i++) {
            double h = r->frame_h[j][i];
            if (h < r->c.hthr) continue;
            /* merge vertical runs of one colour: a segregated column is a few rectangles */
            for (k = 0; k < nz;) {
                char col[8], col2[8];
                int k2 = k + 1;
                grey(r->frame_phi[j][(size_t)i * nz + k], col);
                while (k2 < nz) {
                    grey(r->frame_phi[j][(size_t)i * nz + k2], col2);
                    if (strcmp(col, col2) != 0) break;
                    k2++;
                }
                fprintf(fp, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"/>\n",
                        10 + i * r->dx * sx, base - h * k2 / nz * sz, r->dx * sx + 0.3,
                        h * (k2 - k) / nz * sz + 0.3, col);
                k = k2;
            }
        }
    }
    /* colour bar */
    for (k = 0; k <= 10; k++) {
        char col[8];
        grey(k / 10.0, col);
        fprintf(fp, "<rect x=\"%d\" y=\"%d\" width=\"30\" height=\"12\" fill=\"%s\"/>\n",
                10 + 30 * k, top + NFRAME * ph + 5, col);
    }
    fprintf(fp, "<text x=\"350\" y=\"%d\">phi = 0 (coarse) ... 1 (fine); x from 0 to %g</text>\n",
            top + NFRAME * ph + 15, r->c.L);
    fprintf(fp, "</svg>\n");
    return fclose(fp);
}

static int write_front_svg(const run *r, const char *path)
{
    FILE *fp = fopen(path, "w");
    int j, i, W = 900, H = 360, ml = 60, mb = 40;
    double tmax = r->c.tend, xmax = r->c.L;
    if (!fp) return -1;
    fprintf(fp, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                "font-family=\"sans-serif\" font-size=\"12\">\n", 2 * W / 2 + ml + 20, 2 * H + 2 * mb);
    fprintf(fp, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    /* panel 1: front position against time, numerical and exact */
    fprintf(fp, "<text x=\"%d\" y=\"16\">Front x_f(t) where h = %g h0: computed (solid), exact Ritter fan on the "
                "incline (dashed)</text>\n", ml, r->c.hthr);
    fprintf(fp, "<rect x=\"%d\" y=\"25\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"black\"/>\n",
            ml, W - ml, H - 50);
    fprintf(fp, "<polyline fill=\"none\" stroke=\"#1b6ca8\" stroke-width=\"2\" points=\"");
    for (j = 0; j < r->nhist; j++)
        fprintf(fp, "%.1f,%.1f ", ml + (W - ml) * r->hist_t[j] / tmax,
                25 + (H - 50) * (1 - r->hist_xf[j] / xmax));
    fprintf(fp, "\"/>\n<polyline fill=\"none\" stroke=\"#c0392b\" stroke-dasharray=\"6,4\" points=\"");
    for (j = 0; j <= 50; j++) {
        double t = tmax * j / 50.0;
        fprintf(fp, "%.1f,%.1f ", ml + (W - ml) * t / tmax, 25 + (H - 50) * (1 - exact_front(r, t) / xmax));
    }
    fprintf(fp, "\"/>\n<text x=\"%d\" y=\"%d\">t = 0 ... %g</text><text x=\"5\" y=\"35\">x=%g</text>"
                "<text x=\"5\" y=\"%d\">x=0</text>\n", ml, H - 8, tmax, xmax, H - 25);
    /* panel 2: depth profiles at the frame times */
    fprintf(fp, "<text x=\"%d\" y=\"%d\">Depth h(x) at t = ", ml, H + 16);
    for (j = 0; j < NFRAME; j++) fprintf(fp, "%.2f%s", r->frame_t[j], j + 1 < NFRAME ? ", " : "");
    fprintf(fp, " (x from 0 to %g, h from 0 to %g)</text>\n", xmax, r->c.h0);
    fprintf(fp, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"black\"/>\n",
            ml, H + 25, W - ml, H - 50);
    for (j = 0; j < NFRAME; j++) {
        static const char *cols[] = {"#444444", "#1b6ca8", "#27ae60", "#c0392b"};
        fprintf(fp, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\" points=\"", cols[j % 4]);
        for (i = 0; i < r->c.nx; i++)
            fprintf(fp, "%.1f,%.1f ", ml + (W - ml) * (i + 0.5) * r->dx / xmax,
                    H + 25 + (H - 50) * (1 - r->frame_h[j][i] / r->c.h0));
        fprintf(fp, "\"/>\n");
    }
    fprintf(fp, "</svg>\n");
    return fclose(fp);
}

/* Legacy VTK structured grid in (x, z): nx+1 by nz+1 points on the sigma surfaces
   (z = zeta h at the faces, h averaged to the nodes), phi and h as cell data. */
static int write_vtk(const run *r, int j, const char *path)
{
    FILE *fp = fopen(path, "w");
    int i, k, nx = r->c.nx, nz = r->c.nz;
    if (!fp) return -1;
    fprintf(fp, "# vtk DataFile Version 3.0\nsegremix avalanche t=%g\nASCII\nDATASET STRUCTURED_GRID\n",
            r->frame_t[j]);
    fprintf(fp, "DIMENSIONS %d %d 1\nPOINTS %d double\n", nx + 1, nz + 1, (nx + 1) * (nz + 1));
    for (k = 0; k <= nz; k++)
        for (i = 0; i <= nx; i++) {
            double hl = i > 0 ? r->frame_h[j][i - 1] : r->frame_h[j][0];
            double hr = i < nx ? r->frame_h[j][i] : r->frame_h[j][nx - 1];
            fprintf(fp, "%.9g %.9g 0\n", i * r->dx, 0.5 * (hl + hr) * k / nz);
        }
    fprintf(fp, "CELL_DATA %d\nSCALARS phi double 1\nLOOKUP_TABLE default\n", nx * nz);
    for (k = 0; k < nz; k++)
        for (i = 0; i < nx; i++) fprintf(fp, "%.9g\n", r->frame_phi[j][(size_t)i * nz + k]);
    fprintf(fp, "SCALARS h double 1\nLOOKUP_TABLE default\n");
    for (k = 0; k < nz; k++)
        for (i = 0; i < nx; i++) fprintf(fp, "%.9g\n", r->frame_h[j][i]);
    return fclose(fp);
}

/* Read a VTK file back and count what a reader would see. */
static int vtk_count(const char *path, int *npts, int *ncell_vals)
{
    FILE *fp = fopen(path, "r");
    char line[256];
    int state = 0, n = 0, np = 0, nv = 0;
    if (!fp) return -1;
    while (fgets(line, sizeof line, fp)) {
        if (strncmp(line, "POINTS", 6) == 0) { sscanf(line + 6, "%d", &np); state = 1; n = 0; continue; }
        if (strncmp(line, "CELL_DATA", 9) == 0) { state = 2; continue; }
        if (strncmp(line, "SCALARS", 7) == 0 || strncmp(line, "LOOKUP", 6) == 0) continue;
        if (state == 1) n++;
        if (state == 2) nv++;
    }
    fclose(fp);
    *npts = n == np ? n : -1;
    *ncell_vals = nv;
    return 0;
}

/* Depth-mean phi over the wet cells in [xa, xb] weighted by h (small volume / bulk). */
static double zone_mean(const run *r, double xa, double xb, double *basal)
{
    int i, k, nz = r->c.nz;
    double s = 0.0, b = 0.0, sb = 0.0, bb = 0.0;
    for (i = 0; i < r->c.nx; i++) {
        double x = (i + 0.5) * r->dx;
        if (x < xa || x > xb || r->h[i] < r->c.hthr) continue;
        for (k = 0; k < nz; k++) s += r->cc[(size_t)i * nz + k];
        b += r->h[i];
        sb += r->cc[(size_t)i * nz];
        bb += r->h[i] / nz;
    }
    if (basal) *basal = bb > 0 ? sb / bb : -1.0;
    return b > 0 ? s / b : -1.0;
}

static void default_cfg(cfg *c)
{
    const double deg = 3.14159265358979323846 / 180.0;
    c->nx = 400; c->nz = 20; c->fingering = 0; c->passive = 0; c->profile = SEGREMIX_PROFILE_LINEAR; c->quiet = 0;
    c->L = 40.0; c->xgate = 4.0; c->h0 = 1.0;
    c->theta = 32.0 * deg; c->delta = 24.0 * deg; c->phi_int = 30.0 * deg; c->dlarge = 4.0 * deg;
    c->kappa = 0.0; c->shear = 0;
    c->alpha = 0.0; c->S = 0.5; c->D = 0.01; c->phi0 = 0.5; c->tend = 12.0; c->cfl = 0.45;
    c->hthr = 1e-3;
    c->fcfl = 0.0;
    c->out = "build/demo";
}

static void report_run(const run *r, const char *name)
{
    printf("%s: %ld steps (%ld rejected and halved), %ld column calls, substeps mean %.2f max %d; "
           "regimes explicit %ld coarse %ld equilibrium %ld\n",
           name, r->steps, r->rejected, r->calls, r->calls ? (double)r->substeps_total / r->calls : 0.0,
           r->substeps_max, r->regime_count[0], r->regime_count[1], r->regime_count[2]);
    printf("%s: CPU time in the column step (segremix_sigma_flux, _layer_thickness, _step_ex and "
           "their copies) %.3f s, in the host's own layer transport %.3f s: ratio %.2f\n", name,
           r->t_column, r->t_transport, r->t_transport > 0.0 ? r->t_column / r->t_transport : 0.0);
    printf("%s: max relative mass change over the run: bulk %.3e small %.3e large %.3e\n", name,
           r->massdev[0], r->massdev[1], r->massdev[2]);
}

int main(int argc, char **argv)
{
    cfg c;
    run *r = (run *)malloc(sizeof(run));
    int a, only_plug = 0, j;
    char path[512];
    clock_t t0 = clock();
    double xf, xe, relerr, steps_budget;
    test_init(argc, argv);
    default_cfg(&c);
    for (a = 1; a < argc; a++) {
        if (!strcmp(argv[a], "--plug")) only_plug = 1;
        else if (!strcmp(argv[a], "--fingering")) c.fingering = 1;
        else if (!strcmp(argv[a], "--passive")) c.passive = 1;
        else if (!strcmp(argv[a], "--quiet")) c.quiet = 1;
        else if (!strcmp(argv[a], "--alpha") && a + 1 < argc) c.alpha = atof(argv[++a]);
        else if (!strcmp(argv[a], "--kappa") && a + 1 < argc) c.kappa = atof(argv[++a]);
        else if (!strcmp(argv[a], "--shear")) c.shear = 1;
        else if (!strcmp(argv[a], "--bagnold")) c.profile = SEGREMIX_PROFILE_BAGNOLD;
        else if (!strcmp(argv[a], "--nx") && a + 1 < argc) c.nx = atoi(argv[++a]);
        else if (!strcmp(argv[a], "--nz") && a + 1 < argc) c.nz = atoi(argv[++a]);
        else if (!strcmp(argv[a], "--tend") && a + 1 < argc) c.tend = atof(argv[++a]);
        else if (!strcmp(argv[a], "--theta") && a + 1 < argc) c.theta = atof(argv[++a]) * 3.14159265358979323846 / 180;
        else if (!strcmp(argv[a], "--delta") && a + 1 < argc) c.delta = atof(argv[++a]) * 3.14159265358979323846 / 180;
        else if (!strcmp(argv[a], "--hthr") && a + 1 < argc) c.hthr = atof(argv[++a]);
        else if (!strcmp(argv[a], "--out") && a + 1 < argc) c.out = argv[++a];
        else if (strcmp(argv[a], "-v")) { fprintf(stderr, "unknown option %s\n", argv[a]); return 2; }
    }
    if (!r) return 2;
    if (only_plug) c.profile = SEGREMIX_PROFILE_PLUG;
    if (only_plug) c.shear = 0; /* no shear, no shear-rate S */
    earth_pressure(c.phi_int, c.delta, &xf, &xe);
    printf("avalanche: Savage-Hutter dam break, theta %.0f deg, delta %.0f deg, K_act %.4f K_pas %.4f, "
           "nx %d nz %d, S %g D %g, %s%s\n",
           c.theta * 180 / 3.14159265358979, c.delta * 180 / 3.14159265358979, xf, xe, c.nx, c.nz, c.S,
           c.D, c.profile == SEGREMIX_PROFILE_PLUG ? "plug flow" : c.profile == SEGREMIX_PROFILE_BAGNOLD ? "Bagnold" : "linear shear",
           c.fingering ? ", coarse-dependent friction" : "");
    if (c.kappa != 0.0 || c.shear)
        printf("avalanche: asymmetric flux kappa %g%s\n", c.kappa,
               c.shear ? ", S and D proportional to the shear rate (segremix_step_var)" : "");

    /* the main run */
    run_init(r, &c);
    run_all(r);
    report_run(r, "main run");
    /* masses: round-off only. The transport's fluxes cancel in pairs and each column step
       keeps its content to a few ulps, so the total may move by a few ulps per step,
       accumulated linearly: 16 eps per step (the rule examples/chute.c uses too). */
    steps_budget = 16.0 * (double)r->steps * 2.220446e-16;
    for (a = 0; a < 3; a++)
        CHECK(r->massdev[a] <= steps_budget, "mass of %s conserved: max relative change %.3e <= %.1e",
              a == 0 ? "bulk" : a == 1 ? "small grains" : "large grains", r->massdev[a], steps_budget);
    CHECK(r->bad_phi == 0, "phi = content / intermediate thickness stayed in [0,1] (%d excursions)", r->bad_phi);
    CHECK(r->negative_h == 0 && r->rejected == 0, "host CFL step never emptied a layer (%ld rejections)",
          r->rejected);
    if (c.nz > 1 && !c.shear) /* one layer has nothing to segregate (step_var has no stats) */
        CHECK(r->regime_count[1] + r->regime_count[2] > 0,
              "thin front cells took the host dt through the stiff regimes (%ld coarse-grid, %ld equilibrium calls)",
              r->regime_count[1], r->regime_count[2]);
    xf = front(r);
    xe = exact_front(r, r->t_final);
    relerr = fabs(xf - xe) / (xe - c.xgate);
    printf("front at t = %g: computed %.4f, exact %.4f, relative error of the run-out %.4f\n", r->t_final, xf,
           xe, relerr);
    CHECK(xe < c.L - 1.0, "the front stayed inside the closed chute (exact %.2f < %.2f)", xe, c.L - 1.0);
    {
        double xt = c.xgate + 0.85 * (xf - c.xgate), basal, basal_tail;
        double mf = zone_mean(r, xt, xf, &basal), mt = zone_mean(r, 0.0, xt, &basal_tail);
        printf("depth-mean phi: front zone [%.2f, %.2f] %.4f (basal layer %.4f), body [0, %.2f] %.4f (basal %.4f)\n",
               xt, xf, mf, basal, xt, mt, basal_tail);
        {
            /* flux-weighted against volume-weighted phi: with the shear the (coarse) surface
               layers move fastest, so the fines' share of the downslope flux is smaller than
               their share of the volume in segregated columns */
            double fsum = 0.0, vsum = 0.0, qsum = 0.0;
            int i;
            for (i = 0; i < c.nx; i++) {
                double u = velocity(r->h[i], r->hu[i]), fphi, mean;
                if (r->h[i] < c.hthr) continue;
                for (j = 0; j < c.nz; j++) r->phi[j] = cell_phi(r, r->h, r->cc, i, j);
                segremix_column_flux(c.nz, r->phi, r->f, &fphi);
                segremix_column_mean(c.nz, r->phi, &mean);
                fsum += r->h[i] * u * fphi;
                vsum += r->h[i] * u * mean;
                qsum += r->h[i] * u;
            }
            printf("downslope flux at t = %g: fines' share of the flux %.4f, flux-weighted depth-mean phi %.4f\n",
                   r->t_final, fsum / qsum, vsum / qsum);
            if (c.profile == SEGREMIX_PROFILE_LINEAR && c.alpha < 1.0 && c.nz > 1)
                CHECK(fsum < vsum, "shear carries the coarse surface ahead: fines' flux share %.4f < %.4f", fsum / qsum,
                      vsum / qsum);
        }
        if (c.profile == SEGREMIX_PROFILE_LINEAR && c.alpha < 1.0 && c.nz > 1) {
            CHECK(mf < c.phi0 - 0.05 && mt > c.phi0,
                  "breaking size-segregation wave: coarse-rich front (%.4f < %.2f), fines left in the body (%.4f)",
                  mf, c.phi0 - 0.05, mt);
            /* segregation alone would put fines at the base everywhere; coarse grains at the
               base of the front got there by being overrun (recirculation) */
            CHECK(basal < 0.5 && basal_tail > 0.5, "coarse grains overrun into the base of the front (basal phi "
                  "%.4f there, %.4f in the body)", basal, basal_tail);
        }
    }
    for (j = 0; j < NFRAME; j++) {
        int np, nv;
        sprintf(path, "%s/avalanche_%03d.vtk", c.out, j);
        CHECK(write_vtk(r, j, path) == 0, "wrote %s", path);
        CHECK(vtk_count(path, &np, &nv) == 0 && np == (c.nx + 1) * (c.nz + 1) && nv == 2 * c.nx * c.nz,
              "VTK %s has its %d points and 2 x %d cell values", path, (c.nx + 1) * (c.nz + 1), c.nx * c.nz);
    }
    sprintf(path, "%s/avalanche_phi.svg", c.out);
    CHECK(write_phi_svg(r, path) == 0, "wrote %s", path);
    sprintf(path, "%s/avalanche_front.svg", c.out);
    CHECK(write_front_svg(r, path) == 0, "wrote %s", path);

    if (!only_plug && c.profile != SEGREMIX_PROFILE_PLUG) {
        /* the plug-flow twin: with no shear the depth-mean concentration is only advected,
           so a homogeneous release stays at phi0 in every column to round-off */
        cfg cp = c;
        cp.shear = 0;
        run *rp = (run *)malloc(sizeof(run));
        double dev = 0.0;
        int i, k;
        if (!rp) return 2;
        cp.profile = SEGREMIX_PROFILE_PLUG;
        cp.quiet = 1;
        cp.fcfl = 0.0;
        cp.fingering = 0;
        for (k = 0; k < c.nz; k++) cp.fcfl = cp.fcfl > r->f[k] ? cp.fcfl : r->f[k]; /* the sheared run's steps */
        run_init(rp, &cp);
        run_all(rp);
        report_run(rp, "plug twin");
        for (i = 0; i < cp.nx; i++) {
            double s = 0.0;
            if (rp->h[i] <= 0.0) continue;
            for (k = 0; k < cp.nz; k++) s += rp->cc[(size_t)i * cp.nz + k];
            s /= rp->h[i];
            if (fabs(s - cp.phi0) > dev) dev = fabs(s - cp.phi0);
        }
        CHECK(dev < 1e-12, "plug flow: depth-mean phi stays %.2f in every wet column (max dev %.2e)", cp.phi0, dev);
        if (!c.fingering)
            CHECK(fabs(front(rp) - xf) < 1e-12, "segregation does not feed back on the flow without --fingering");
        else /* basal friction tan(delta) phi_b + tan(delta + dlarge)(1 - phi_b) >= tan(delta) */
            CHECK(xf < front(rp), "coarse-dependent friction holds the front back: %.3f < %.3f (constant friction)",
                  xf, front(rp));
        run_free(rp);
        free(rp);
        /* The hydraulics against the exact dam break on the incline (the Ritter fan in the
           frame accelerating with m): a long reservoir so the back wall does not reach the
           fan by t = 4; the L1 error of h must fall with resolution. The front where
           h = hthr is printed too: a first-order scheme smears the h ~ (x_tip - x)^2 tip,
           so that contour converges slowly and not monotonically (measured, not checked). */
        {
            double e[3], ef[3];
            int n;
            for (n = 0; n < 3; n++) {
                cfg cr = c;
                run *rr = (run *)malloc(sizeof(run));
                if (!rr) return 2;
                cr.nx = 100 << n;
                cr.nz = 4;
                cr.xgate = 20.0;
                cr.tend = 4.0;
                cr.quiet = 1;
                cr.profile = SEGREMIX_PROFILE_PLUG;
                cr.shear = 0;
                run_init(rr, &cr);
                run_all(rr);
                e[n] = depth_error(rr, rr->t_final);
                ef[n] = front(rr) - exact_front(rr, rr->t_final);
                printf("dam-break study: nx %4d  dx %.3f  L1 error of h %.5f  front (h = %g) error %+.4f\n",
                       cr.nx, cr.L / cr.nx, e[n], cr.hthr, ef[n]);
                run_free(rr);
                free(rr);
            }
            printf("dam-break study: observed order of the L1 depth error %.2f, %.2f\n", log(e[0] / e[1]) / log(2.0),
                   log(e[1] / e[2]) / log(2.0));
            if (c.passive) printf("dam-break study: --passive switches K on the sign of du/dx, which round-off "
                                  "in the reservoir flips; expect this check to fail (see cell_K)\n");
            CHECK(e[1] < e[0] && e[2] < e[1], "L1 depth error against the exact fan falls with resolution "
                  "(%.5f, %.5f, %.5f)", e[0], e[1], e[2]);
        }
    }
    run_free(r);
    free(r);
    printf("avalanche: pictures in %s/ (avalanche_phi.svg, avalanche_front.svg, avalanche_000..%03d.vtk); "
           "cpu %.2f s\n", c.out, NFRAME - 1, (double)(clock() - t0) / CLOCKS_PER_SEC);
    return test_summary(argv[0]);
}
