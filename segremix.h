/* segremix.h - v0.1.0 - particle-size segregation and diffusive remixing in a column
   SPDX-License-Identifier: MIT OR Unlicense   (licence text at the end of this file)

   WHAT IT DOES
     segremix advances the small-particle volume fraction phi(z,t) in one column of a
     shallow granular avalanche by one host time step, following Gray & Chugunov (2006),
     "Particle-size segregation and diffusive remixing in shallow granular avalanches",
     J. Fluid Mech. 569. The host code (a Savage-Hutter / shallow-water solver) does the
     horizontal transport; segremix does the vertical segregation, remixing and the
     sigma-coordinate remap, column by column. It is one C99 header (also valid C++),
     uses libm only, never allocates, and keeps no global state.

   THE EQUATION (any consistent units; index 0 is the base)
       d(phi)/dt + d/dz [ w phi - S phi (1 - phi) - D d(phi)/dz ] = 0,    0 < z < h,
     with zero total flux at z = 0 and z = h (eq. 2.24 of the paper). phi in [0,1] is the
     small-particle fraction, S >= 0 the segregation velocity (small grains sink), D >= 0 the
     remixing diffusivity, w an optional velocity through the layer faces that a
     sigma-coordinate host supplies. With h = 1, S = S_r, D = D_r this is the paper's (5.3);
     its steady state (3.4) has the length scale z0 = D/(S h) (in units of h).

   HOW TO USE IT
     In exactly one C or C++ file:
         #define SEGREMIX_IMPLEMENTATION
         #include "segremix.h"
     Everywhere else just #include "segremix.h".

   TEN LINES
         segremix_params p = segremix_params_default(1.0, 0.1);   (S = 1, D = 0.1)
         enum { NZ = 100 };
         double phi[NZ];
         void *work = malloc(segremix_work_size(NZ));
         int k, n, rc = SEGREMIX_OK;
         for (k = 0; k < NZ; k++) phi[k] = 0.55;                  (homogeneous start)
         for (n = 0; n < 2000 && rc == SEGREMIX_OK; n++)            (to t = 2)
             rc = segremix_step(&p, NZ, 1.0, 1e-3, phi, NULL, work);
         if (rc != SEGREMIX_OK) fprintf(stderr, "%s\n", segremix_result_string(rc));
         free(work);

   CONFIGURATION MACROS (define before including the implementation)
     SEGREMIX_IMPLEMENTATION  compile the implementation in this translation unit
     SEGREMIX_STATIC          make every function static (SEGREMIX_DEF) for a private copy
     SEGREMIX_DEF             storage class of the API functions (default extern)
     SEGREMIX_ASSERT(x)       internal invariants only (default assert); bad input is a code
     SEGREMIX_PHI_TOL         how far outside [0,1] an input phi may lie and still be taken
                              as 0 or 1, for a host's round-off (default 1e-10)
     SEGREMIX_NO_ORDER2       leave out the second-order scheme (params.order = 2)
     SEGREMIX_NO_EXACT        leave out the paper's exact solutions
     SEGREMIX_NO_HOST         leave out the host helpers (profiles, face fluxes)
     SEGREMIX_NO_COLUMNS      leave out the many-column step
     SEGREMIX_ALLOW_FAST_MATH build the implementation under -ffast-math anyway (it stops
                              with #error otherwise): the input checks still hold, the mass
                              is then kept only to about nz eps per call
     SEGREMIX_EXP, SEGREMIX_LOG, SEGREMIX_LOG1P, SEGREMIX_EXPM1, SEGREMIX_SQRT,
     SEGREMIX_FABS, SEGREMIX_CEIL, SEGREMIX_COS
                              replacements for the libm functions used

   THE SCHEME (order 1, the default)
     The column has nz uniform layers of thickness dz = h/nz. One call to segremix_step:
     1. Remap (only when w is given): the host's intermediate layers, of thickness
        dz + dt (w[k+1] - w[k]), are averaged exactly onto the uniform layers (the
        conservative remap of piecewise-constant data; any dt, bounded, O(nz)).
     2. n = ceil(S dt / (courant dz)) sub-steps of tau = dt/n, each an explicit Godunov
        step of the segregation flux f = -S phi (1 - phi) (exact Riemann solution at each
        interior face, zero flux at base and surface; monotone for courant <= 1), followed
        by a backward-Euler (L-stable) diffusion step. The diffusion is solved for the face
        fluxes rather than for phi, by a Thomas sweep whose pivots are built once per call,
        so that mass is conserved to round-off however large D tau/dz^2 is (a plain Thomas
        solve for phi loses mass in proportion to that number). D == 0 skips the solve.
     3. Stiff calls. If S dt/h >= params.relax_after (default 8) the column is set to the
        exact cell averages of the steady state (3.4) with its own mean: every initial
        state has then relaxed to within e^{-8 pi} (diffusive decay) or has finished
        segregating (D = 0 needs at most 2h/S). If more than params.max_substeps sub-steps
        (default 64) would be needed below that, the column is remapped exactly onto
        nz/m layers, m = ceil(n/max_substeps), stepped there by the same scheme with at
        most max_substeps sub-steps, and remapped back: bounded, conservative, no new
        extrema, only coarser for that call. The work of one call is therefore capped at
        max_substeps flux passes and tridiagonal solves plus O(nz).
     Every call conserves sum(phi) (or sum(thickness*phi) with w) to round-off, keeps
     0 <= phi <= 1 without clipping mass away, keeps a pure phase (phi == 0 or 1) pure bit
     for bit, and commutes with the symmetry phi -> 1 - phi, z -> h - z, w -> -w.
     Order 2 (params.order = 2) is described at segremix_params; order 1 stays the
     default because it is the cheapest per call (docs/validation.md compares them).

   THREADS
     Every function is reentrant: columns may be stepped from many threads at once, each
     with its own workspace.

   LICENCE: MIT or public domain (Unlicense), your choice; full text at the end.
*/
#ifndef SEGREMIX_H
#define SEGREMIX_H

#include <stddef.h>

#define SEGREMIX_VERSION_MAJOR 0
#define SEGREMIX_VERSION_MINOR 1
#define SEGREMIX_VERSION_PATCH 0
#define SEGREMIX_VERSION_STRING "0.1.0"

#ifndef SEGREMIX_DEF
#ifdef SEGREMIX_STATIC
#if defined(__GNUC__) || defined(__clang__)
/* a private copy need not use every function: no -Wunused-function for the rest */
#define SEGREMIX_DEF static __attribute__((unused))
#else
#define SEGREMIX_DEF static
#endif
#else
#define SEGREMIX_DEF extern
#endif
#endif

#ifndef SEGREMIX_PHI_TOL
#define SEGREMIX_PHI_TOL 1e-10
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Result codes: SEGREMIX_OK or a negative error. On every error nothing is written. */
enum {
    SEGREMIX_OK = 0,
    SEGREMIX_ERR_NULL = -1,   /* a required pointer is NULL */
    SEGREMIX_ERR_SIZE = -2,   /* nz (or another count) < 1 */
    SEGREMIX_ERR_DEPTH = -3,  /* h negative or not finite */
    SEGREMIX_ERR_DT = -4,     /* dt negative or not finite */
    SEGREMIX_ERR_PARAMS = -5, /* S, D negative or not finite; bad order, max_substeps, courant, relax_after */
    SEGREMIX_ERR_PHI = -6,    /* phi NaN, Inf, or outside [0,1] by more than SEGREMIX_PHI_TOL */
    SEGREMIX_ERR_W = -7,      /* w not finite, or an intermediate layer thickness <= 0 */
    SEGREMIX_ERR_WORK = -8,   /* workspace smaller than segremix_work_size(nz), or not aligned for double */
    SEGREMIX_ERR_ALIAS = -9   /* phi, w and work overlap */
};

/* How a call advanced the column (segremix_stats.regime). */
enum {
    SEGREMIX_REGIME_EXPLICIT = 0,    /* all sub-steps done (or nothing to do) */
    SEGREMIX_REGIME_COARSE = 1,      /* too stiff for max_substeps: stepped on a coarser grid */
    SEGREMIX_REGIME_EQUILIBRIUM = 2  /* set to the steady state (3.4) with the column's own mean */
};

/* Parameters of the step. Get them from segremix_params_default and change what you need;
   fields added in later versions get their defaults there, so callers never break.
     S            segregation velocity, >= 0, length/time (the units of h and dt)
     D            remixing diffusivity, >= 0, length^2/time
     order        1 (default): first-order Godunov + backward Euler, Lie splitting per sub-step.
                  2: second order in z and t. Limited linear reconstruction (MC limiter)
                  feeds the Godunov flux; each sub-step is the IMEX Runge-Kutta scheme
                  ARS(2,2,2) (explicit segregation, L-stable implicit diffusion, no
                  splitting, so the discrete steady state carries no time-step error), or
                  Heun's method when D == 0. A sub-step whose result would leave [0,1]
                  (possible at sharp fronts) is redone at first order, so every guarantee
                  still holds. Sub-steps use courant/2 (the bound for the reconstruction).
                  About 4x the cost of order 1 per call; 10-100x smaller errors.
     max_substeps cap on the sub-steps of one call, >= 1 (default 64)
     courant      Courant number S tau/dz of a sub-step, in (0, 1] (default 0.9)
     relax_after  S dt/h at or above which the call sets the steady state directly,
                  > 0, may be +Inf to never do so (default 8) */
typedef struct segremix_params {
    double S;
    double D;
    int order;
    int max_substeps;
    double courant;
    double relax_after;
} segremix_params;

/* What one call did (optional output of segremix_step_ex). */
typedef struct segremix_stats {
    int substeps;   /* segregation sub-steps performed */
    int regime;     /* SEGREMIX_REGIME_* */
    int coarsen;    /* the grid was coarsened by this factor (1: not at all; nz: equilibrium) */
} segremix_stats;

/* segremix_params_default: the parameters above with segregation velocity S and
   diffusivity D (no check here: segremix_step validates). Thread-safe. */
SEGREMIX_DEF segremix_params segremix_params_default(double S, double D);

/* segremix_work_size: bytes of workspace one call of segremix_step needs for nz layers,
   or 0 when nz < 1 (or so large that the size would overflow). The workspace must be
   aligned for double (malloc's alignment is enough); an unaligned one gives
   SEGREMIX_ERR_WORK. */
SEGREMIX_DEF size_t segremix_work_size(int nz);

/* segremix_step: advance one column by one host time step dt.
     p     [in]      parameters (S, D, scheme options)
     nz    [in]      number of layers, >= 1
     h     [in]      column depth, >= 0 (h == 0: nothing to do, returns SEGREMIX_OK; so
                     also when h/nz < DBL_MIN, a layer too thin to represent)
     dt    [in]      time step, >= 0 (dt == 0: nothing to do, returns SEGREMIX_OK)
     phi   [in,out]  nz layer averages of the small-particle fraction; phi[0] is the basal
                     layer, phi[nz-1] the surface layer. Values within SEGREMIX_PHI_TOL
                     outside [0,1] are accepted and taken as 0 or 1.
     w     [in, optional] NULL, or nz+1 face velocities (length/time, upward positive):
                     w[k] is the volume flux per unit area through the face between layers
                     k-1 and k during the step; w[0] and w[nz] are ignored (the base and
                     the surface are impermeable). On entry phi is then the concentration
                     on the host's intermediate layers of thickness h/nz + dt (w[k+1]-w[k]),
                     on return it is on the uniform layers h/nz. Each of those thicknesses
                     must be > 0.
     work  [in]      scratch of at least segremix_work_size(nz) bytes, not overlapping
                     phi or w; its contents on entry do not matter.
   Returns SEGREMIX_OK, or a negative SEGREMIX_ERR_* code when any argument is bad, in
   which case phi and work are not written at all.
   Cost: at most max_substeps flux passes and tridiagonal solves, plus O(nz) for the
   remap and the steady state. Thread-safe with distinct phi and work. */
SEGREMIX_DEF int segremix_step(const segremix_params *p, int nz, double h, double dt,
                               double *phi, const double *w, void *work);

/* segremix_step_ex: segremix_step that also checks the workspace size and reports what
   it did. work_bytes is the size of work (SEGREMIX_ERR_WORK when it is too small);
   stats [out, optional] may be NULL and is written only on success. */
SEGREMIX_DEF int segremix_step_ex(const segremix_params *p, int nz, double h, double dt,
                                  double *phi, const double *w, void *work,
                                  size_t work_bytes, segremix_stats *stats);

/* segremix_steady_state: the exact layer averages of the steady state (3.4),
       phi_s(z) = 1 / (1 + exp((z - c)/z0)),  c such that the mean is phim,
   on nz uniform layers of a column of unit depth (z in units of h).
     nz    [in]  layers, >= 1
     z0    [in]  D/(S h), in [0, +Inf]: 0 gives the sharp shock at z = phim, +Inf uniform
     phim  [in]  column mean, in [0,1] (within SEGREMIX_PHI_TOL)
     phi   [out] nz values, phi[0] the basal layer; their mean is phim to round-off
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE, SEGREMIX_ERR_PARAMS (z0 < 0
   or NaN) or SEGREMIX_ERR_PHI (phim bad); phi is untouched on error. No overflow for any
   z0 (logistic and log-sum forms). Thread-safe. */
SEGREMIX_DEF int segremix_steady_state(int nz, double z0, double phim, double *phi);

/* segremix_result_string: a sentence for a result code (never NULL). */
SEGREMIX_DEF const char *segremix_result_string(int code);

/* ==== exact solutions: declarations ==== */
#ifndef SEGREMIX_NO_EXACT
#endif /* SEGREMIX_NO_EXACT */

/* ==== host helpers: declarations ==== */
#ifndef SEGREMIX_NO_HOST
/* What every shallow-flow host writes around segremix_step, so it need not.
   Conventions as in the core: layer 0 is the base, nz uniform sigma layers,
   zeta = z/h in [0,1]; velocities are the host's (any consistent units).
   All return SEGREMIX_OK or a negative SEGREMIX_ERR_* code; on error no
   output is written. Pure functions of their arguments: thread-safe. */

/* Shapes u(zeta)/ubar of the downslope velocity through the depth. */
#define SEGREMIX_PROFILE_PLUG    0  /* u = ubar                                  */
#define SEGREMIX_PROFILE_LINEAR  1  /* u = ubar (alpha + 2(1-alpha) zeta), Gray & Kokelaar (2010) */
#define SEGREMIX_PROFILE_BAGNOLD 2  /* u = ubar (5/3)(1 - (1-zeta)^(3/2)), no slip                */

/* segremix_profile_layers: layer averages of a velocity-profile shape.
   [in]  kind   SEGREMIX_PROFILE_PLUG, _LINEAR or _BAGNOLD
   [in]  alpha  LINEAR only: basal slip u(0)/ubar, in [0,1] (1 = plug,
                0 = simple shear); ignored by the other kinds
   [in]  nz     number of layers, >= 1
   [out] f      nz values: f[k] = average of u/ubar over layer k (exact for
                each shape), so layer k moves at ubar*f[k]; sum(f)/nz = 1 to
                round-off, hence sum over layers of (h/nz) ubar f[k] = h ubar.
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE (nz < 1) or
   SEGREMIX_ERR_PARAMS (unknown kind, alpha not in [0,1]). */
SEGREMIX_DEF int segremix_profile_layers(int kind, double alpha, int nz, double *f);

/* segremix_sigma_flux: the sigma-coordinate face flux w that a host's
   horizontal step implies, in the form segremix_step takes.
   A host that moves layer k horizontally with volume flux q_k (per unit
   width: thickness times velocity) changes its thickness at the rate
   -div[k], div[k] = dq_k/dx (1-D: (q_k(x+dx/2) - q_k(x-dx/2))/dx; 2-D: add
   the y part). The sigma layers must stay uniform, h_new/nz each, so mass
   crosses the layer interfaces with the upward volume flux
       w[0] = 0,  w[k+1] = w[k] + (mean(div) - div[k]),  w[nz] = 0,
   the discrete form of the flux through the sigma surface zeta,
   W(zeta) = zeta d(h ubar)/dx - d(h ubar F(zeta))/dx with F = int_0^zeta f:
   exact at the faces when div comes from exact layer averages f[k]. After a host step of length dt, h_new = h_old -
   dt*sum_k div[k], and layer k of the host's transported state has the
   thickness h_old/nz - dt*div[k] = h_new/nz + dt*(w[k+1]-w[k]): exactly the
   intermediate layers on which segremix_step(..., h_new, dt, phi, w, ...)
   expects phi (w does not depend on dt).
   [in]  nz   number of layers, >= 1
   [in]  div  nz values, horizontal divergence of the layer volume fluxes
              (length/time: flux per unit width over length), layer 0 = base
   [out] w    nz+1 face values (length/time), w[0] = w[nz] = 0 exactly.
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE,
   SEGREMIX_ERR_W (a non-finite div), SEGREMIX_ERR_ALIAS (div and w overlap). Plug flow with a flat surface gives
   w = 0 (pass NULL to segremix_step instead). */
SEGREMIX_DEF int segremix_sigma_flux(int nz, const double *div, double *w);

/* segremix_layer_thickness: the intermediate layer thicknesses
   t[k] = h/nz + dt*(w[k+1]-w[k]) (w[0], w[nz] taken as 0) on which
   segremix_step reads phi. A conservative host divides its transported
   small-particle content of layer k by t[k] to get the phi to pass.
   [in]  nz, h, dt  as for segremix_step (h >= 0, dt >= 0, finite)
   [in, optional] w nz+1 face fluxes, or NULL (then t[k] = h/nz)
   [out] t          nz thicknesses (units of h)
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE,
   SEGREMIX_ERR_DEPTH, SEGREMIX_ERR_DT, SEGREMIX_ERR_W (non-finite w or
   some t[k] <= 0 while h > 0: the host's step is too long for its shear), or
   SEGREMIX_ERR_ALIAS (w and t overlap). */
SEGREMIX_DEF int segremix_layer_thickness(int nz, double h, double dt, const double *w, double *t);

/* segremix_column_flux: depth average of f*phi, (1/nz) sum_k f[k] phi[k].
   With f from segremix_profile_layers, the depth-integrated downslope flux
   of small particles is h*ubar*(*fphi); with f = NULL it is the column
   mean of phi (the small-particle volume per unit area is h*(*fphi)).
   [in]  nz    number of layers, >= 1
   [in]  phi   nz concentrations in [0,1], layer 0 = base
   [in, optional] f  nz profile weights, or NULL for 1 (plug)
   [out] fphi  the average (dimensionless, times ubar for a velocity)
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE,
   SEGREMIX_ERR_PHI (phi not finite or outside [0,1] beyond SEGREMIX_PHI_TOL),
   SEGREMIX_ERR_PARAMS (non-finite f). */
SEGREMIX_DEF int segremix_column_flux(int nz, const double *phi, const double *f, double *fphi);

/* segremix_column_mean: (1/nz) sum_k phi[k], the depth-averaged small-
   particle fraction. Same as segremix_column_flux with f = NULL. */
SEGREMIX_DEF int segremix_column_mean(int nz, const double *phi, double *mean);

/* segremix_column_equilibrium: set phi to the steady state of eq. (3.4)
   that the column relaxes to, keeping its mean: z0 = D/(S h) from p
   (z0 = +inf when S = 0: uniform). Use it to initialise a settled flow.
   [in]     p    parameters (S, D used), h >= 0 the depth (units of S, D)
   [in,out] phi  nz concentrations; untouched when h == 0 or nz == 1
   Returns SEGREMIX_OK or the codes of segremix_column_mean and
   segremix_steady_state; SEGREMIX_ERR_PARAMS for bad S, D;
   SEGREMIX_ERR_DEPTH for h < 0 or not finite. */
SEGREMIX_DEF int segremix_column_equilibrium(const segremix_params *p, int nz, double h, double *phi);
#endif /* SEGREMIX_NO_HOST */

/* ==== many columns: declarations ==== */
#ifndef SEGREMIX_NO_COLUMNS
#endif /* SEGREMIX_NO_COLUMNS */

#ifdef __cplusplus
}
#endif
#endif /* SEGREMIX_H */

/* ------------------------- Nothing below this line is API ------------------------- */

#ifdef SEGREMIX_IMPLEMENTATION
#ifndef SEGREMIX_IMPLEMENTATION_DONE
#define SEGREMIX_IMPLEMENTATION_DONE

#include <string.h>
#include <stdint.h>
#include <float.h>

/* -ffast-math (or -ffinite-math-only / -fassociative-math) would let the compiler delete
   NaN tests and reassociate the compensated sums that keep the mass to round-off. The
   input checks use bit patterns and survive, but the mass guarantee does not: refuse,
   unless the user accepts that with SEGREMIX_ALLOW_FAST_MATH. Only the translation unit
   holding the implementation matters; the declarations are fine anywhere. */
#if (defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)) && \
    !defined(SEGREMIX_ALLOW_FAST_MATH)
#error "segremix: compile the SEGREMIX_IMPLEMENTATION unit without -ffast-math (mass conservation relies on IEEE rounding); define SEGREMIX_ALLOW_FAST_MATH to build anyway"
#endif

#ifndef SEGREMIX_ASSERT
#include <assert.h>
#define SEGREMIX_ASSERT(x) assert(x)
#endif

#if !defined(SEGREMIX_EXP) || !defined(SEGREMIX_LOG) || !defined(SEGREMIX_LOG1P) || \
    !defined(SEGREMIX_EXPM1) || !defined(SEGREMIX_SQRT) || !defined(SEGREMIX_FABS) || \
    !defined(SEGREMIX_CEIL) || !defined(SEGREMIX_COS)
#include <math.h>
#endif
#ifndef SEGREMIX_EXP
#define SEGREMIX_EXP(x) exp(x)
#endif
#ifndef SEGREMIX_LOG
#define SEGREMIX_LOG(x) log(x)
#endif
#ifndef SEGREMIX_LOG1P
#define SEGREMIX_LOG1P(x) log1p(x)
#endif
#ifndef SEGREMIX_EXPM1
#define SEGREMIX_EXPM1(x) expm1(x)
#endif
#ifndef SEGREMIX_SQRT
#define SEGREMIX_SQRT(x) sqrt(x)
#endif
#ifndef SEGREMIX_FABS
#define SEGREMIX_FABS(x) fabs(x)
#endif
#ifndef SEGREMIX_CEIL
#define SEGREMIX_CEIL(x) ceil(x)
#endif
#ifndef SEGREMIX_COS
#define SEGREMIX_COS(x) cos(x)
#endif

#define SEGREMIX__PI 3.14159265358979323846

/* Finite test on the bit pattern, so that -ffast-math (which lets the compiler assume
   there is no NaN or Inf) cannot remove the input checks. */
static int segremix__finite(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return ((u >> 52) & 0x7ffu) != 0x7ffu;
}

/* NaN test on the bit pattern, for the same reason (+Inf is a valid relax_after). */
static int segremix__isnan(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return ((u >> 52) & 0x7ffu) == 0x7ffu && (u << 12) != 0;
}

static double segremix__min(double a, double b) { return a < b ? a : b; }
static double segremix__max(double a, double b) { return a > b ? a : b; }

SEGREMIX_DEF segremix_params segremix_params_default(double S, double D)
{
    segremix_params p;
    p.S = S;
    p.D = D;
    p.order = 1;
    p.max_substeps = 64;
    p.courant = 0.9;
    p.relax_after = 8.0;
    return p;
}

/* Workspace: arrays of nz+1 doubles: three for the call (values, two face lists) and
   SEGREMIX__NINNER for the sub-steps (pivots and fluxes; order 2 needs its stages). */
#ifdef SEGREMIX_NO_ORDER2
#define SEGREMIX__NINNER 2
#else
#define SEGREMIX__NINNER 8
#endif
#define SEGREMIX__NARR (3 + SEGREMIX__NINNER)

SEGREMIX_DEF size_t segremix_work_size(int nz)
{
    size_t n;
    if (nz < 1) return 0;
    n = (size_t)nz + 1;
    if (n > ((size_t)-1) / (SEGREMIX__NARR * sizeof(double))) return 0;
    return SEGREMIX__NARR * n * sizeof(double);
}

SEGREMIX_DEF const char *segremix_result_string(int code)
{
    switch (code) {
    case SEGREMIX_OK: return "success";
    case SEGREMIX_ERR_NULL: return "a required pointer argument is NULL";
    case SEGREMIX_ERR_SIZE: return "a size argument (nz) is less than 1";
    case SEGREMIX_ERR_DEPTH: return "the depth h is negative or not finite";
    case SEGREMIX_ERR_DT: return "the time step dt is negative or not finite";
    case SEGREMIX_ERR_PARAMS: return "a parameter (S, D, order, max_substeps, courant, relax_after) is out of range";
    case SEGREMIX_ERR_PHI: return "phi holds NaN or Inf, or lies outside [0,1] by more than SEGREMIX_PHI_TOL";
    case SEGREMIX_ERR_W: return "w holds NaN or Inf, or makes an intermediate layer thickness <= 0";
    case SEGREMIX_ERR_WORK: return "the workspace is smaller than segremix_work_size(nz) or not aligned for double";
    case SEGREMIX_ERR_ALIAS: return "phi, w and work must not overlap";
    default: return "unknown result code";
    }
}

/* ---- steady state (3.4) ---- */

/* log(1 - exp(-x)) for x > 0, accurate at both ends (Maechler's log1mexp). */
static double segremix__log1mexp(double x)
{
    return x < 0.6931471805599453 ? SEGREMIX_LOG(-SEGREMIX_EXPM1(-x))
                                  : SEGREMIX_LOG1P(-SEGREMIX_EXP(-x));
}

/* softplus log(1 + exp(x)) without overflow. */
static double segremix__softplus(double x)
{
    return x > 0.0 ? x + SEGREMIX_LOG1P(SEGREMIX_EXP(-x)) : SEGREMIX_LOG1P(SEGREMIX_EXP(x));
}

/* log(1 + p (e^d - 1)) for p in [0,1], d >= 0, given lp = log p; never overflows. */
static double segremix__log1p_pexpm1(double p, double lp, double d)
{
    if (d > 40.0) return segremix__softplus(lp + d); /* e^-40 is below half an ulp of 1 */
    return p > 0.0 ? SEGREMIX_LOG1P(p * SEGREMIX_EXPM1(d)) : 0.0;
}

/* Layer averages of 1/(1+exp(u)), u = u0 + k d on layer k from u at its base to u + d at
   its top, d = dz/z0 > 0. Each layer evaluates whichever of phi and 1-phi is the smaller,
   so both pure regions come out exactly 0 or 1 where they should. */
static void segremix__logistic_layers(int nz, double u0, double d, double *phi)
{
    int k;
    for (k = 0; k < nz; k++) {
        double ub = u0 + (double)k * d, ut = ub + d;
        if (ub + 0.5 * d >= 0.0) {
            /* mostly coarse: phi = log(1 + phi_top (e^d - 1))/d */
            double lp = -segremix__softplus(ut);
            double pt = 1.0 / (1.0 + SEGREMIX_EXP(ut));
            phi[k] = segremix__log1p_pexpm1(pt, lp, d) / d;
        } else {
            /* mostly fine: 1 - phi = log(1 + psi_base (e^d - 1))/d */
            double lq = -segremix__softplus(-ub);
            double qb = 1.0 / (1.0 + SEGREMIX_EXP(-ub));
            phi[k] = 1.0 - segremix__log1p_pexpm1(qb, lq, d) / d;
        }
        phi[k] = segremix__min(1.0, segremix__max(0.0, phi[k]));
    }
}

/* The steady state on nz layers of a unit column, no argument checks. */
static void segremix__steady(int nz, double z0, double phim, double *phi)
{
    int k;
    double dz = 1.0 / (double)nz;
    if (phim <= 0.0 || phim >= 1.0) {
        double v = phim <= 0.0 ? 0.0 : 1.0;
        for (k = 0; k < nz; k++) phi[k] = v;
        return;
    }
    if (z0 <= 0.0 || dz / z0 > 1e15) {
        /* sharp shock at z = phim: layers below are 1, the one holding it the fraction */
        double m = phim * (double)nz;
        for (k = 0; k < nz; k++) phi[k] = segremix__min(1.0, segremix__max(0.0, m - (double)k));
        return;
    }
    if (!segremix__finite(z0) || z0 > 1e15) {
        for (k = 0; k < nz; k++) phi[k] = phim;
        return;
    }
    {
        /* u(z) = (z - c)/z0 = z/z0 - a - L(a) + L(b), a = phim/z0, b = (1-phim)/z0 */
        double a = phim / z0, b = (1.0 - phim) / z0;
        double u0 = -a - segremix__log1mexp(a) + segremix__log1mexp(b);
        segremix__logistic_layers(nz, u0, dz / z0, phi);
    }
}

SEGREMIX_DEF int segremix_steady_state(int nz, double z0, double phim, double *phi)
{
    if (!phi) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    if (segremix__isnan(z0) || z0 < 0.0) return SEGREMIX_ERR_PARAMS;
    if (!segremix__finite(phim) || phim < -SEGREMIX_PHI_TOL || phim > 1.0 + SEGREMIX_PHI_TOL)
        return SEGREMIX_ERR_PHI;
    segremix__steady(nz, z0, segremix__min(1.0, segremix__max(0.0, phim)), phi);
    return SEGREMIX_OK;
}

/* ---- the step ---- */

/* Godunov flux of g(phi) = phi (phi - 1) (f = S g) at a face with phi a below, b above:
   the minimum of g over [a,b] when a <= b, the larger end value otherwise. */
static double segremix__godunov(double a, double b)
{
    if (a <= b) {
        double m = a > 0.5 ? a : (b < 0.5 ? b : 0.5);
        return m * (m - 1.0);
    }
    return segremix__max(a * (a - 1.0), b * (b - 1.0));
}

/* One explicit Godunov segregation step, c = S tau/dz <= 1: monotone, conservative. */
static void segremix__seg1(int nz, double c, double *phi)
{
    int k;
    double a = phi[0], fb = 0.0, carry = 0.0;
    for (k = 1; k < nz; k++) {
        double b = phi[k], f = segremix__godunov(a, b);
        double u = carry - c * (f - fb), s = a + u, bv = s - a;
        /* the part of the update that the rounding of a + u dropped (TwoSum), handed to
           the next layer: near phi = 1 the updates are below half an ulp of phi, and
           dropping them loses mass steadily (one ulp per step in a pure layer). */
        carry = (a - (s - bv)) + (u - bv);
        /* no subnormals: a tail that has decayed below DBL_MIN is 0 (mass < 1e-307) */
        phi[k - 1] = SEGREMIX_FABS(s) < DBL_MIN ? 0.0 : s;
        fb = f;
        a = b;
    }
    a = a + (c * fb + carry);
    phi[nz - 1] = SEGREMIX_FABS(a) < DBL_MIN ? 0.0 : a;
}

/* Pivots of the flux-form backward-Euler system for diffusion number r = D tau/dz^2:
   unknowns q_k = r (x_k - x_{k-1}) on the nz-1 interior faces, x_k = b_k + q_{k+1} - q_k,
   giving  -q_{k-1} + (2 + 1/r) q_k - q_{k+1} = b_k - b_{k-1}.  The matrix does not lose
   mass information as r grows (it tends to the Dirichlet Laplacian), and x is formed from
   fluxes, so sum(x) = sum(b) to round-off. inv[k] = 1/e_k for k = 1..nz-1. */
static void segremix__be_pivots(int nz, double r, double *inv)
{
    int k;
    double d = 2.0 + 1.0 / r, e = d;
    for (k = 1; k < nz; k++) {
        if (k > 1) e = d - inv[k - 1];
        inv[k] = 1.0 / e;
    }
}

/* Solve the system above for right-hand side b (phi, overwritten by x); q has nz+1 slots.
   The recurrences hold no divide: the pivots were inverted once per call. */
static void segremix__be_solve(int nz, const double *inv, double *phi, double *q)
{
    int k;
    double y = phi[1] - phi[0];
    q[0] = 0.0;
    q[1] = y;
    for (k = 2; k < nz; k++) {
        y = (phi[k] - phi[k - 1]) + y * inv[k - 1];
        q[k] = y;
    }
    q[nz] = 0.0;
    for (k = nz - 1; k >= 1; k--) q[k] = (q[k] + q[k + 1]) * inv[k];
    for (k = 0; k < nz; k++) phi[k] += q[k + 1] - q[k];
}

/* Put round-off excursions outside [0,1] back, moving the excess to a neighbour rather
   than deleting it, so that the column's mass is not changed by the bound. */
static void segremix__bound(int nz, double *phi)
{
    int k;
    double carry = 0.0;
    for (k = 0; k < nz; k++) {
        double v = phi[k] + carry;
        carry = 0.0;
        if (v < 0.0) { carry = v; v = 0.0; }
        else if (v > 1.0) { carry = v - 1.0; v = 1.0; }
        phi[k] = v;
    }
    for (k = nz - 1; k >= 0 && carry != 0.0; k--) {
        double v = phi[k] + carry;
        carry = 0.0;
        if (v < 0.0) { carry = v; v = 0.0; }
        else if (v > 1.0) { carry = v - 1.0; v = 1.0; }
        phi[k] = v;
    }
}

/* Conservative remap of piecewise-constant data from na layers with faces fa[0..na]
   and values va onto nb uniform layers of thickness db (faces k db, fa[na] = nb db).
   Exact layer averages, written as deviations from the value of largest overlap (a
   choice that mirrors under z -> h - z, so the symmetry holds to round-off), so that
   uniform data come out uniform bit for bit. The partitions overlap in at most
   na + nb - 1 pieces: O(na + nb). */
static void segremix__remap(int na, const double *fa, const double *va, int nb, double db,
                            double *vb)
{
    int k, i = 0;
    for (k = 0; k < nb; k++) {
        double lo = (double)k * db, hi = (double)(k + 1) * db, best = -1.0, ref, acc = 0.0;
        int j, jm = i;
        while (i < na - 1 && fa[i + 1] <= lo) i++;
        for (j = i; j < na && fa[j] < hi; j++) {
            double ov = segremix__min(fa[j + 1], hi) - segremix__max(fa[j], lo);
            if (ov > best) { best = ov; jm = j; }
        }
        ref = va[jm];
        for (j = i; j < na && fa[j] < hi; j++)
            if (j != jm) acc += (segremix__min(fa[j + 1], hi) - segremix__max(fa[j], lo)) * (va[j] - ref);
        vb[k] = ref + acc / db;
    }
}

/* Faces k (h/n) of n uniform layers of [0, h]. */
static void segremix__faces(int n, double h, double *f)
{
    int k;
    double d = h / (double)n;
    for (k = 0; k <= n; k++) f[k] = (double)k * d;
}

static int segremix__overlap(const void *a, size_t na, const void *b, size_t nb)
{
    uintptr_t pa = (uintptr_t)a, pb = (uintptr_t)b;
    if (!a || !b || na == 0 || nb == 0) return 0;
    return pa < pb + nb && pb < pa + na;
}

/* Argument checks shared by the entry points; nothing is written. */
static int segremix__check(const segremix_params *p, int nz, double h, double dt,
                           const double *phi, const double *w, const void *work)
{
    int k;
    size_t nphi, nw, nwork;
    if (!p || !phi || !work) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    if (!segremix__finite(p->S) || p->S < 0.0 || !segremix__finite(p->D) || p->D < 0.0)
        return SEGREMIX_ERR_PARAMS;
#ifdef SEGREMIX_NO_ORDER2
    if (p->order != 1) return SEGREMIX_ERR_PARAMS;
#else
    if (p->order != 1 && p->order != 2) return SEGREMIX_ERR_PARAMS;
#endif
    if (p->max_substeps < 1 || !segremix__finite(p->courant) ||
        !(p->courant > 0.0 && p->courant <= 1.0) || segremix__isnan(p->relax_after) ||
        !(p->relax_after > 0.0))
        return SEGREMIX_ERR_PARAMS;
    if (!segremix__finite(h) || h < 0.0) return SEGREMIX_ERR_DEPTH;
    if (!segremix__finite(dt) || dt < 0.0) return SEGREMIX_ERR_DT;
    nphi = (size_t)nz * sizeof(double);
    nw = ((size_t)nz + 1) * sizeof(double);
    nwork = segremix_work_size(nz);
    if (nwork == 0) return SEGREMIX_ERR_SIZE;
    /* the workspace is used as doubles: an unaligned one is refused, not misused */
    if ((uintptr_t)work % sizeof(double) != 0) return SEGREMIX_ERR_WORK;
    if (segremix__overlap(phi, nphi, work, nwork) || segremix__overlap(w, nw, work, nwork) ||
        segremix__overlap(phi, nphi, w, nw))
        return SEGREMIX_ERR_ALIAS;
    for (k = 0; k < nz; k++)
        if (!segremix__finite(phi[k]) || phi[k] < -SEGREMIX_PHI_TOL ||
            phi[k] > 1.0 + SEGREMIX_PHI_TOL)
            return SEGREMIX_ERR_PHI;
    if (w) {
        double dz = h / (double)nz;
        for (k = 1; k < nz; k++)
            if (!segremix__finite(w[k])) return SEGREMIX_ERR_W;
        if (h > 0.0 && nz > 1)
            for (k = 0; k < nz; k++) {
                double wb = k == 0 ? 0.0 : w[k], wt = k == nz - 1 ? 0.0 : w[k + 1];
                if (!(dz + dt * (wt - wb) > 0.0)) return SEGREMIX_ERR_W;
            }
    }
    return SEGREMIX_OK;
}

/* Neumaier's compensated sum: the steady state is fitted to the column's mass, which
   must not carry the nz eps error of a plain sum. */
static double segremix__sum(int n, const double *x)
{
    double s = 0.0, c = 0.0;
    int k;
    for (k = 0; k < n; k++) {
        double t = s + x[k];
        c += SEGREMIX_FABS(s) >= SEGREMIX_FABS(x[k]) ? (s - t) + x[k] : (x[k] - t) + s;
        s = t;
    }
    return s + c;
}

/* Set phi to the steady state with its own mean, mass kept to round-off. */
static void segremix__equilibrium(int nz, double z0, double *phi, double *tmp)
{
    int k;
    double m = segremix__sum(nz, phi), me, s = 0.0;
    segremix__steady(nz, z0, segremix__min(1.0, segremix__max(0.0, m / (double)nz)), tmp);
    me = segremix__sum(nz, tmp);
    for (k = 0; k < nz; k++) s += tmp[k] * (1.0 - tmp[k]);
    /* the closed form's round-off in the mean, handed to the layers that are not pure */
    if (s > 0.0)
        for (k = 0; k < nz; k++) tmp[k] += (m - me) * (tmp[k] * (1.0 - tmp[k]) / s);
    memcpy(phi, tmp, (size_t)nz * sizeof(double));
}

#ifndef SEGREMIX_NO_ORDER2
static void segremix__order2(int nz, double c, double r, int nsub, double *phi, double *ws);
#endif

/* nsub sub-steps of the chosen order on n uniform layers; c = S tau/dz, r = D tau/dz^2.
   ws: SEGREMIX__NINNER arrays of n+1 doubles. */
static void segremix__substeps(int order, int n, double c, double r, int nsub, double *phi,
                               double *ws)
{
    int s;
#ifndef SEGREMIX_NO_ORDER2
    if (order == 2) {
        segremix__order2(n, c, r, nsub, phi, ws);
        return;
    }
#else
    (void)order;
#endif
    if (r > 0.0) segremix__be_pivots(n, r, ws);
    for (s = 0; s < nsub; s++) {
        if (c > 0.0) segremix__seg1(n, c, phi);
        if (r > 0.0) segremix__be_solve(n, ws, phi, ws + (n + 1));
    }
}

static void segremix__advance(const segremix_params *p, int nz, double h, double dt,
                              double *phi, const double *w, double *ws, segremix_stats *st)
{
    int k, nsub;
    double dz = h / (double)nz;
    double cour = p->order == 2 ? 0.5 * p->courant : p->courant, need, m;
    /* outer arrays: values and two face lists; the sub-steps get the rest */
    double *vals = ws, *fa = ws + (nz + 1), *fb = ws + 2 * (nz + 1), *inner = ws + 3 * (nz + 1);
    st->substeps = 0;
    st->regime = SEGREMIX_REGIME_EXPLICIT;
    st->coarsen = 1;
    for (k = 0; k < nz; k++) phi[k] = segremix__min(1.0, segremix__max(0.0, phi[k]));
    if (h == 0.0 || dt == 0.0 || nz == 1) return;
    if (!(dz >= DBL_MIN)) {
        /* h/nz underflows (h below nz times the smallest double), or is subnormal, with
           too few bits for the remap and the Courant numbers (the fuzzer found 2e-4 of
           the mass lost at h = 5e-320 with w): the layers have no thickness to tell
           apart, so the column is mixed to its mean */
        double mean = segremix__min(1.0, segremix__max(0.0, segremix__sum(nz, phi) / (double)nz));
        for (k = 0; k < nz; k++) phi[k] = mean;
        return;
    }
    if (w) {
        for (k = 0; k < nz; k++) fa[k] = (double)k * dz + (k ? dt * w[k] : 0.0);
        fa[nz] = (double)nz * dz;
        segremix__remap(nz, fa, phi, nz, dz, vals);
        memcpy(phi, vals, (size_t)nz * sizeof(double));
    }
    if (p->S == 0.0 && p->D == 0.0) { segremix__bound(nz, phi); return; }
    need = p->S > 0.0 ? SEGREMIX_CEIL(p->S * dt / (cour * dz)) : 1.0;
    /* !(need >= 1) also catches 0/0: S dt and cour dz both underflowing (subnormal S, dt,
       courant; found by the fuzzer) means c = S dt/dz < 1e-15, so one sub-step is right */
    if (!(need >= 1.0)) need = 1.0;
    m = need <= (double)p->max_substeps ? 1.0 : SEGREMIX_CEIL(need / (double)p->max_substeps);
    if (m > 0.5 * (double)nz) {
        /* even two layers would need more than max_substeps at this Courant number: let
           it rise to the scheme's stability limit before giving up to the steady state */
        cour = p->order == 2 ? 0.5 : 1.0;
        need = SEGREMIX_CEIL(p->S * dt / (cour * dz));
        if (!(need >= 1.0)) need = 1.0;
        m = need <= (double)p->max_substeps ? 1.0 : SEGREMIX_CEIL(need / (double)p->max_substeps);
    }
    if ((p->S > 0.0 && p->S * dt / h >= p->relax_after) || m > 0.5 * (double)nz) {
        st->regime = SEGREMIX_REGIME_EQUILIBRIUM;
        st->coarsen = nz;
        segremix__equilibrium(nz, p->D > 0.0 ? p->D / (p->S * h) : 0.0, phi, vals);
    } else if (m == 1.0) {
        double tau = dt / need;
        nsub = (int)need;
        st->substeps = p->S > 0.0 ? nsub : 0;
        segremix__substeps(p->order, nz, p->S * tau / dz, p->D * tau / dz / dz, nsub, phi, inner);
    } else {
        /* Too stiff for max_substeps on this grid: the same scheme on nc = nz/m layers,
           where max_substeps are enough, between exact conservative remaps. Bounded,
           conservative, no new extrema beyond the scheme's own; only resolution is lost. */
        int nc = nz / (int)m;
        double dzc = h / (double)nc, tau;
        need = SEGREMIX_CEIL(p->S * dt / (cour * dzc));
        if (!(need >= 1.0)) need = 1.0;
        /* ceil of a quotient that is an integer in exact arithmetic can round up past the
           cap (nz = 45, m = 5: ceil(9/0.9) = 11 > 10; found by the fuzzer): one layer fewer */
        while (need > (double)p->max_substeps && nc > 1) {
            nc--;
            dzc = h / (double)nc;
            need = SEGREMIX_CEIL(p->S * dt / (cour * dzc));
            if (!(need >= 1.0)) need = 1.0;
        }
        nsub = (int)need;
        tau = dt / need;
        segremix__faces(nz, h, fa);
        segremix__faces(nc, h, fb);
        segremix__remap(nz, fa, phi, nc, dzc, vals);
        segremix__substeps(p->order, nc, p->S * tau / dzc, p->D * tau / dzc / dzc, nsub, vals, inner);
        segremix__remap(nc, fb, vals, nz, dz, phi);
        st->regime = SEGREMIX_REGIME_COARSE;
        st->substeps = nsub;
        st->coarsen = (int)m;
    }
    segremix__bound(nz, phi);
}

SEGREMIX_DEF int segremix_step_ex(const segremix_params *p, int nz, double h, double dt,
                                  double *phi, const double *w, void *work,
                                  size_t work_bytes, segremix_stats *stats)
{
    segremix_stats st;
    int rc = segremix__check(p, nz, h, dt, phi, w, work);
    if (rc != SEGREMIX_OK) return rc;
    if (work_bytes < segremix_work_size(nz)) return SEGREMIX_ERR_WORK;
    segremix__advance(p, nz, h, dt, phi, w, (double *)work, &st);
    if (stats) *stats = st;
    return SEGREMIX_OK;
}

SEGREMIX_DEF int segremix_step(const segremix_params *p, int nz, double h, double dt,
                               double *phi, const double *w, void *work)
{
    segremix_stats st;
    int rc = segremix__check(p, nz, h, dt, phi, w, work);
    if (rc != SEGREMIX_OK) return rc;
    segremix__advance(p, nz, h, dt, phi, w, (double *)work, &st);
    return SEGREMIX_OK;
}

/* ==== order 2: MUSCL-Godunov reconstruction, Heun or IMEX ARS(2,2,2) ==== */
#ifndef SEGREMIX_NO_ORDER2

/* Monotonized-central limited slope from the two one-sided differences (odd, symmetric). */
static double segremix__mc(double a, double b)
{
    double m;
    if (a * b <= 0.0) return 0.0;
    m = segremix__min(2.0 * SEGREMIX_FABS(a), segremix__min(2.0 * SEGREMIX_FABS(b), 0.5 * SEGREMIX_FABS(a + b)));
    return a > 0.0 ? m : -m;
}

/* out = in - c (G_{k+1} - G_k): one forward-Euler step of the Godunov flux evaluated at
   limited linear reconstructions. The reconstructed face values stay within the
   neighbours' range, so for c <= 1/2 the step is bounded (a convex combination of two
   monotone first-order steps on the face values, Zhang & Shu). End layers are flat. */
static void segremix__muscl(int nz, double c, const double *in, double *out)
{
    int k;
    double gb = 0.0, sl = 0.0;
    for (k = 1; k < nz; k++) {
        double sr = k < nz - 1 ? segremix__mc(in[k] - in[k - 1], in[k + 1] - in[k]) : 0.0;
        double g = segremix__godunov(in[k - 1] + 0.5 * sl, in[k] - 0.5 * sr);
        out[k - 1] = in[k - 1] - c * (g - gb);
        gb = g;
        sl = sr;
    }
    out[nz - 1] = in[nz - 1] + c * gb;
}

/* Heun's method (SSP-RK2) on segremix__muscl: a convex combination of bounded steps. */
static void segremix__seg2(int nz, double c, double *phi, double *t1, double *t2)
{
    int k;
    segremix__muscl(nz, c, phi, t1);
    segremix__muscl(nz, c, t1, t2);
    for (k = 0; k < nz; k++) phi[k] = 0.5 * (phi[k] + t2[k]);
}

/* One sub-step of the IMEX Runge-Kutta scheme ARS(2,2,2) (Ascher, Ruuth & Spiteri 1997):
   explicit MUSCL-Godunov segregation, implicit L-stable diffusion, second order, unsplit,
   and a steady state of the full discrete operator is a fixed point (no splitting error
   at steady state). gamma = 1 - 1/sqrt 2, delta = 1 - 1/(2 gamma):
       U2 = u + gamma E(u) + gamma tau B(U2)
       u' = u + delta E(u) + (1-delta) E(U2) + (1-gamma) tau B(U2) + gamma tau B(u')
   E the explicit segregation increment (c = S tau/dz), B the diffusion. Both implicit
   stages use the same pivots (inv, for gamma r). Every stage is in flux form, so mass is
   conserved; pure phases stay pure. Where u' leaves [0,1] (delta < 0 makes the
   explicit combination non-convex at sharp fronts), the sub-step is redone at first order
   (Godunov + backward Euler, pivots inv_be built on first use). */
static void segremix__ars222(int nz, double c, double r, double *u, const double *inv,
                             double *inv_be, int *have_be, double *ws)
{
    const double gam = 1.0 - 0.70710678118654752, del = 1.0 - 1.0 / (2.0 * gam);
    double *q = ws, *save = ws + (nz + 1), *a0 = ws + 2 * (nz + 1), *u2 = ws + 3 * (nz + 1);
    double *a2 = ws + 4 * (nz + 1), *b2 = ws + 5 * (nz + 1);
    int k, ok = 1;
    memcpy(save, u, (size_t)nz * sizeof(double));
    segremix__muscl(nz, c, save, a0);
    for (k = 0; k < nz; k++) a0[k] -= save[k];
    for (k = 0; k < nz; k++) u2[k] = save[k] + gam * a0[k];
    segremix__be_solve(nz, inv, u2, q);
    /* tau B(U2) from the stage's own fluxes: U2 = Y + gamma tau B(U2), and the solve gave
       U2 - Y = q_{k+1} - q_k. Forming it as r (U2_{k+1} - U2_k) instead multiplies the
       round-off of a nearly uniform U2 by r (mass lost ~ r eps^2: 2.5e4 nz eps at
       D tau/dz^2 = 1e21). */
    for (k = 0; k < nz; k++) b2[k] = (q[k + 1] - q[k]) / gam;
    segremix__muscl(nz, c, u2, a2);
    for (k = 0; k < nz; k++) a2[k] -= u2[k];
    for (k = 0; k < nz; k++)
        u[k] = save[k] + del * a0[k] + (1.0 - del) * a2[k] + (1.0 - gam) * b2[k];
    segremix__be_solve(nz, inv, u, q);
    for (k = 0; k < nz; k++)
        if (!(u[k] >= -1e-14 && u[k] <= 1.0 + 1e-14)) ok = 0;
    if (!ok) {
        if (!*have_be) { segremix__be_pivots(nz, r, inv_be); *have_be = 1; }
        memcpy(u, save, (size_t)nz * sizeof(double));
        segremix__seg1(nz, c, u);
        segremix__be_solve(nz, inv_be, u, q);
    }
}

/* nsub second-order sub-steps, c = S tau/dz <= 1/2, r = D tau/dz^2: Heun when D == 0,
   ARS(2,2,2) otherwise. */
static void segremix__order2(int nz, double c, double r, int nsub, double *phi, double *ws)
{
    const double gam = 1.0 - 0.70710678118654752;
    double *inv = ws, *inv_be = ws + (nz + 1), *rest = ws + 2 * (nz + 1);
    int n, have_be = 0;
    if (r <= 0.0) {
        for (n = 0; n < nsub; n++) segremix__seg2(nz, c, phi, rest, rest + (nz + 1));
        return;
    }
    segremix__be_pivots(nz, gam * r, inv);
    for (n = 0; n < nsub; n++) segremix__ars222(nz, c, r, phi, inv, inv_be, &have_be, rest);
}
#endif /* SEGREMIX_NO_ORDER2 */

/* ==== exact solutions: implementation ==== */
#ifndef SEGREMIX_NO_EXACT
#endif /* SEGREMIX_NO_EXACT */

/* ==== host helpers: implementation ==== */
#ifndef SEGREMIX_NO_HOST
SEGREMIX_DEF int segremix_profile_layers(int kind, double alpha, int nz, double *f)
{
    int k;
    if (!f) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    if (kind != SEGREMIX_PROFILE_PLUG && kind != SEGREMIX_PROFILE_LINEAR &&
        kind != SEGREMIX_PROFILE_BAGNOLD) return SEGREMIX_ERR_PARAMS;
    if (kind == SEGREMIX_PROFILE_LINEAR && !(alpha >= 0.0 && alpha <= 1.0)) return SEGREMIX_ERR_PARAMS;
    for (k = 0; k < nz; k++) {
        double za = (double)k / (double)nz, zb = (double)(k + 1) / (double)nz;
        if (kind == SEGREMIX_PROFILE_PLUG) f[k] = 1.0;
        else if (kind == SEGREMIX_PROFILE_LINEAR) f[k] = alpha + (1.0 - alpha) * (za + zb);
        else { /* mean of (5/3)(1-(1-z)^1.5) over [za,zb]: its integral is (5/3)(z + 0.4 (1-z)^2.5) */
            double a = 1.0 - za, b = 1.0 - zb;
            f[k] = (5.0 / 3.0) * (1.0 - 0.4 * (a * a * SEGREMIX_SQRT(a) - b * b * SEGREMIX_SQRT(b)) * (double)nz);
        }
    }
    return SEGREMIX_OK;
}

SEGREMIX_DEF int segremix_sigma_flux(int nz, const double *div, double *w)
{
    int k;
    double mean = 0.0;
    if (!div || !w) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    /* w[k+1] is written before div[k+1] is read: overlapping arrays give a wrong w */
    if (segremix__overlap(div, (size_t)nz * sizeof(double), w, ((size_t)nz + 1) * sizeof(double)))
        return SEGREMIX_ERR_ALIAS;
    for (k = 0; k < nz; k++) {
        if (!segremix__finite(div[k])) return SEGREMIX_ERR_W;
        mean += div[k];
    }
    if (!segremix__finite(mean)) return SEGREMIX_ERR_W;
    mean /= (double)nz;
    w[0] = 0.0;
    for (k = 0; k + 1 < nz; k++) w[k + 1] = w[k] + (mean - div[k]);
    w[nz] = 0.0; /* the telescoped sum is round-off here; the surface is a material surface */
    return SEGREMIX_OK;
}

SEGREMIX_DEF int segremix_layer_thickness(int nz, double h, double dt, const double *w, double *t)
{
    int k;
    if (!t) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    if (segremix__overlap(w, ((size_t)nz + 1) * sizeof(double), t, (size_t)nz * sizeof(double)))
        return SEGREMIX_ERR_ALIAS;
    if (!(h >= 0.0) || !segremix__finite(h)) return SEGREMIX_ERR_DEPTH;
    if (!(dt >= 0.0) || !segremix__finite(dt)) return SEGREMIX_ERR_DT;
    if (w) {
        for (k = 1; k < nz; k++) if (!segremix__finite(w[k])) return SEGREMIX_ERR_W;
        for (k = 0; k < nz && h > 0.0; k++) {
            double wl = k > 0 ? w[k] : 0.0, wr = k + 1 < nz ? w[k + 1] : 0.0;
            if (!(h / (double)nz + dt * (wr - wl) > 0.0)) return SEGREMIX_ERR_W;
        }
    }
    for (k = 0; k < nz; k++) {
        double wl = (w && k > 0) ? w[k] : 0.0, wr = (w && k + 1 < nz) ? w[k + 1] : 0.0;
        t[k] = h / (double)nz + dt * (wr - wl);
    }
    return SEGREMIX_OK;
}

SEGREMIX_DEF int segremix_column_flux(int nz, const double *phi, const double *f, double *fphi)
{
    int k;
    double s = 0.0;
    if (!phi || !fphi) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    for (k = 0; k < nz; k++) {
        if (!(phi[k] >= -SEGREMIX_PHI_TOL && phi[k] <= 1.0 + SEGREMIX_PHI_TOL)) return SEGREMIX_ERR_PHI;
        if (f && !segremix__finite(f[k])) return SEGREMIX_ERR_PARAMS;
        s += (f ? f[k] : 1.0) * phi[k];
    }
    *fphi = s / (double)nz;
    return SEGREMIX_OK;
}

SEGREMIX_DEF int segremix_column_mean(int nz, const double *phi, double *mean)
{
    return segremix_column_flux(nz, phi, (const double *)0, mean);
}

SEGREMIX_DEF int segremix_column_equilibrium(const segremix_params *p, int nz, double h, double *phi)
{
    double m, z0;
    int rc;
    if (!p || !phi) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    if (!(p->S >= 0.0) || !(p->D >= 0.0) || !segremix__finite(p->S) || !segremix__finite(p->D))
        return SEGREMIX_ERR_PARAMS;
    if (!(h >= 0.0) || !segremix__finite(h)) return SEGREMIX_ERR_DEPTH;
    rc = segremix_column_mean(nz, phi, &m);
    if (rc != SEGREMIX_OK) return rc;
    if (h == 0.0 || nz == 1) return SEGREMIX_OK;
    if (m < 0.0) m = 0.0; /* within SEGREMIX_PHI_TOL of the range */
    if (m > 1.0) m = 1.0;
    /* no segregation: uniform; D = 0: sharp (S h may underflow, and 0/0 is NaN) */
    z0 = p->S > 0.0 ? (p->D > 0.0 ? p->D / (p->S * h) : 0.0) : 1e300;
    return segremix_steady_state(nz, z0, m, phi);
}
#endif /* SEGREMIX_NO_HOST */

/* ==== many columns: implementation ==== */
#ifndef SEGREMIX_NO_COLUMNS
#endif /* SEGREMIX_NO_COLUMNS */

#endif /* SEGREMIX_IMPLEMENTATION_DONE */
#endif /* SEGREMIX_IMPLEMENTATION */

/*
   REVISION HISTORY
     0.1.0 (2026-12-14)  first release: the column step, steady state, result codes.

   LICENCE
   ------------------------------------------------------------------------------
   This software is available under 2 licenses -- choose whichever you prefer.
   ------------------------------------------------------------------------------
   ALTERNATIVE A - MIT License
   Copyright (c) 2026 the segremix authors
   Permission is hereby granted, free of charge, to any person obtaining a copy of
   this software and associated documentation files (the "Software"), to deal in
   the Software without restriction, including without limitation the rights to
   use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies
   of the Software, and to permit persons to whom the Software is furnished to do
   so, subject to the following conditions:
   The above copyright notice and this permission notice shall be included in all
   copies or substantial portions of the Software.
   THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
   IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
   FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
   AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
   LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
   OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
   SOFTWARE.
   ------------------------------------------------------------------------------
   ALTERNATIVE B - Public Domain (www.unlicense.org)
   This is free and unencumbered software released into the public domain.
   Anyone is free to copy, modify, publish, use, compile, sell, or distribute this
   software, either in source code form or as a compiled binary, for any purpose,
   commercial or non-commercial, and by any means.
   In jurisdictions that recognize copyright laws, the author or authors of this
   software dedicate any and all copyright interest in the software to the public
   domain. We make this dedication for the benefit of the public at large and to
   the detriment of our heirs and successors. We intend this dedication to be an
   overt act of relinquishment in perpetuity of all present and future rights to
   this software under copyright law.
   THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
   IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
   FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
   AUTHORS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN
   ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN CONNECTION
   WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE SOFTWARE.
*/
