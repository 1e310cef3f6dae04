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
        (default 64) would be needed, max_substeps are done and the rest of the step is an
        exponential relaxation towards that steady state, phi <- phi_s + theta (phi - phi_s)
        with theta = exp(-(pi S/h + pi^2 D/h^2) t_rest). The work of one call is therefore
        capped at max_substeps flux passes and tridiagonal solves plus O(nz).
     Every call conserves sum(phi) (or sum(thickness*phi) with w) to round-off, keeps
     0 <= phi <= 1 without clipping mass away, keeps a pure phase (phi == 0 or 1) pure bit
     for bit, and commutes with the symmetry phi -> 1 - phi, z -> h - z, w -> -w.
     Order 2 (params.order = 2) is described at segremix_params.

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
#define SEGREMIX_DEF static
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
    SEGREMIX_ERR_WORK = -8,   /* workspace smaller than segremix_work_size(nz) */
    SEGREMIX_ERR_ALIAS = -9   /* phi, w and work overlap */
};

/* How a call advanced the column (segremix_stats.regime). */
enum {
    SEGREMIX_REGIME_EXPLICIT = 0,    /* all sub-steps done (or nothing to do) */
    SEGREMIX_REGIME_RELAXED = 1,     /* max_substeps done, then relaxed towards the steady state */
    SEGREMIX_REGIME_EQUILIBRIUM = 2  /* set to the steady state (3.4) with the column's own mean */
};

/* Parameters of the step. Get them from segremix_params_default and change what you need;
   fields added in later versions get their defaults there, so callers never break.
     S            segregation velocity, >= 0, length/time (the units of h and dt)
     D            remixing diffusivity, >= 0, length^2/time
     order        1 (default): first-order Godunov + backward Euler, Lie splitting per sub-step.
                  2: limited linear reconstruction (MC limiter) with Heun's method in each
                  sub-step, and a second-order L-stable TR-BDF2 diffusion stage in Strang
                  splitting; where TR-BDF2 would leave [0,1] that sub-step falls back to
                  backward Euler, so every guarantee still holds. Sub-steps use courant/2.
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
    double relax;   /* theta of the relaxation (1 when none, 0 at equilibrium) */
} segremix_stats;

/* segremix_params_default: the parameters above with segregation velocity S and
   diffusivity D (no check here: segremix_step validates). Thread-safe. */
SEGREMIX_DEF segremix_params segremix_params_default(double S, double D);

/* segremix_work_size: bytes of workspace one call of segremix_step needs for nz layers,
   or 0 when nz < 1 (or so large that the size would overflow). Any alignment that
   malloc gives is enough. */
SEGREMIX_DEF size_t segremix_work_size(int nz);

/* segremix_step: advance one column by one host time step dt.
     p     [in]      parameters (S, D, scheme options)
     nz    [in]      number of layers, >= 1
     h     [in]      column depth, >= 0 (h == 0: nothing to do, returns SEGREMIX_OK)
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
#endif /* SEGREMIX_NO_HOST */

/* ==== many columns: declarations ==== */
#ifndef SEGREMIX_NO_COLUMNS
/* segremix_columns_work_size: bytes of workspace for segremix_step_columns with nz layers
   (any ncol >= 1; the workspace does not grow with ncol), or 0 when nz < 1, ncol < 1 or
   the size would overflow. */
SEGREMIX_DEF size_t segremix_columns_work_size(int nz, int ncol);

/* segremix_step_columns: advance ncol columns of nz layers each by one time step dt; the
   result is that of segremix_step on each column, bit for bit (see Remarks).
     p         [in]     parameters, shared by all columns
     nz, ncol  [in]     layers per column (>= 1) and number of columns (>= 1)
     h         [in]     ncol column depths, h[j] >= 0 (h[j] == 0: column j untouched)
     dt        [in]     time step, >= 0
     phi       [in,out] value of layer k of column j at phi[k*layer_stride + j*col_stride]:
                        layer-major (layer_stride = ncol, col_stride = 1), column-major
                        (layer_stride = 1, col_stride = nz) or a host's padded array.
                        Strides may be negative; they must not map two (k, j) to one place.
     w         [in, optional] NULL, or face k of column j at w[k*w_layer_stride +
                        j*w_col_stride], k = 0..nz, meaning as in segremix_step.
     work      [in]     segremix_columns_work_size(nz, ncol) bytes, overlapping nothing.
   Returns SEGREMIX_OK; or, when the call is bad as a whole (NULL pointer, nz or ncol < 1,
   bad p or dt, overlapping arrays or strides), the SEGREMIX_ERR_* code; or, when column j
   is bad (h[j], its phi or its w), the code segremix_step would return for it encoded
   with its index: rc = code - SEGREMIX_COLUMN_BASE * (j + 1). SEGREMIX_COLUMN_INDEX(rc)
   gives j (or -1 when the error is not a column's) and SEGREMIX_COLUMN_CODE(rc) the
   SEGREMIX_ERR_* code; the lowest bad j is reported. Every column is checked before any
   is written: on any error nothing is written. (For ncol > INT_MAX/16 - 1 a bad column
   beyond that index is reported by its code alone, index -1.)
   Remarks: columns are stepped in blocks of SEGREMIX_LANES, across which the sweeps
   vectorise; the blocks do exactly the operations segremix_step does on each column, so
   results are bit for bit equal as long as the compiler does not contract a*b+c into a
   fused multiply-add differently in the two (GCC's -ffp-contract=fast, its default
   outside ISO C modes, on an FMA target); they are then equal to round-off. Columns that
   need other treatment (equilibrium, relaxation, a different sub-step count than their
   block, order 2) are stepped one by one with the same code as segremix_step.
   Thread-safe with distinct phi and work; different threads may step disjoint column
   ranges of one array. */
SEGREMIX_DEF int segremix_step_columns(const segremix_params *p, int nz, int ncol,
                                       const double *h, double dt, double *phi,
                                       ptrdiff_t layer_stride, ptrdiff_t col_stride,
                                       const double *w, ptrdiff_t w_layer_stride,
                                       ptrdiff_t w_col_stride, void *work);
#define SEGREMIX_LANES 16
#define SEGREMIX_COLUMN_BASE 16
#define SEGREMIX_COLUMN_INDEX(rc) ((rc) <= -SEGREMIX_COLUMN_BASE ? -(rc) / SEGREMIX_COLUMN_BASE - 1 : -1)
#define SEGREMIX_COLUMN_CODE(rc) ((rc) <= -SEGREMIX_COLUMN_BASE ? -(-(rc) % SEGREMIX_COLUMN_BASE) : (rc))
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
#include <limits.h>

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

/* Workspace: four arrays of nz+1 doubles (pivots, face fluxes, scratch, second stage). */
#define SEGREMIX__NARR 4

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
    case SEGREMIX_ERR_WORK: return "the workspace is smaller than segremix_work_size(nz)";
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
   so both pure regions come out exactly 0 or 1 where they should:
     mostly coarse (centre u >= 0):  phi     = log1p(p_top  (e^d - 1))/d,  p_top  = 1/(1+e^u_top)
     mostly fine   (centre u < 0):   1 - phi = log1p(q_base (e^d - 1))/d,  q_base = e^u_base/(1+e^u_base)
   Cost: e^u at the faces by the geometric recurrence E_{k+1} = E_k e^d, seeded with a
   fresh exp every 8 faces (so E carries at most ~10 eps of relative error, an error in u
   of ~10 eps, as the rounding of u itself gives); e^d - 1 once; one log1p a layer, none
   where its argument x is below 2^-54 (log1p(x) rounds to x there). Faces with |u| > 600
   take exp directly (it overflows to Inf or underflows to 0 exactly as before, and no
   subnormal enters the recurrence). For d > 40 the log-sum form never overflows. */
static void segremix__logistic_layers(int nz, double u0, double d, double *phi)
{
    int k;
    if (d <= 40.0) {
        double em1 = SEGREMIX_EXPM1(d), G = SEGREMIX_EXP(d), inv_d = 1.0 / d;
        double E = 0.0, En; /* e^u at the base and at the top of layer k */
        const double tiny = 5.551115123125783e-17; /* 2^-54 */
        for (k = 0; k <= nz; k++) {
            double u = u0 + (double)k * d;
            if ((k & 7) == 0 || SEGREMIX_FABS(u) > 600.0 || SEGREMIX_FABS(u - d) > 600.0)
                En = SEGREMIX_EXP(u);
            else
                En = E * G;
            if (k > 0) {
                double ub = u - d, x, v;
                if (ub + 0.5 * d >= 0.0) {
                    x = em1 / (1.0 + En);
                    v = (x < tiny ? x : SEGREMIX_LOG1P(x)) * inv_d;
                } else {
                    x = em1 * (E / (1.0 + E));
                    v = 1.0 - (x < tiny ? x : SEGREMIX_LOG1P(x)) * inv_d;
                }
                phi[k - 1] = segremix__min(1.0, segremix__max(0.0, v));
            }
            E = En;
        }
        return;
    }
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
    if (z0 != z0 || z0 < 0.0) return SEGREMIX_ERR_PARAMS;
    if (!segremix__finite(phim) || phim < -SEGREMIX_PHI_TOL || phim > 1.0 + SEGREMIX_PHI_TOL)
        return SEGREMIX_ERR_PHI;
    segremix__steady(nz, z0, segremix__min(1.0, segremix__max(0.0, phim)), phi);
    return SEGREMIX_OK;
}

/* ---- the step ---- */

/* Godunov flux of g(phi) = phi (phi - 1) (f = S g) at a face with phi a below, b above:
   the minimum of g over [a,b] when a <= b, the larger end value otherwise. Written with
   selects only (no branch), so that a column's data cannot cost mispredictions and the
   loops over faces or over columns vectorise. */
static double segremix__godunov(double a, double b)
{
    double m = a > 0.5 ? a : (b < 0.5 ? b : 0.5);
    double fm = m * (m - 1.0), fa = a * (a - 1.0), fb = b * (b - 1.0);
    double fx = fa > fb ? fa : fb;
    return a <= b ? fm : fx;
}

/* One explicit Godunov segregation step, c = S tau/dz <= 1: monotone, conservative. */
static void segremix__seg1(int nz, double c, double *phi)
{
    int k;
    double a = phi[0], fb = 0.0;
    for (k = 1; k < nz; k++) {
        double b = phi[k], f = segremix__godunov(a, b);
        phi[k - 1] = a - c * (f - fb);
        fb = f;
        a = b;
    }
    phi[nz - 1] = a - c * (0.0 - fb);
}

/* The flux-form backward-Euler diffusion step for r = D tau/dz^2: unknowns
   q_k = r (x_k - x_{k-1}) on the nz-1 interior faces, x_k = b_k + q_{k+1} - q_k, giving
       -q_{k-1} + (2 + 1/r) q_k - q_{k+1} = b_k - b_{k-1},   q_0 = q_nz = 0.
   The matrix does not lose mass information as r grows (it tends to the Dirichlet
   Laplacian), and x is formed from fluxes, so sum(x) = sum(b) to round-off.
   The matrix is symmetric Toeplitz, so it is solved from both ends at once (a twisted
   factorisation meeting at face m = nz/2): two independent recurrences, half the latency
   of one Thomas sweep, and the pivots from the top are the pivots from the bottom:
   only P = nz-1-m of them are needed, inv[k] = 1/e_k, e_1 = d, e_k = d - 1/e_{k-1}.
   The pivot recurrence is a contraction onto its fixed point; once it reaches it in
   floating point (inv[k] == inv[k-1], about 20 faces for r ~ 1) the rest are copies, the
   same bits the recurrence would give. inv[0] is 1 over the pivot of the middle face. */
static void segremix__be_pivots(int nz, double r, double *inv)
{
    int k, m = nz / 2, P = nz - 1 - m;
    double d = 2.0 + 1.0 / r, lo, hi;
    if (P >= 1) inv[1] = 1.0 / d;
    for (k = 2; k <= P; k++) {
        inv[k] = 1.0 / (d - inv[k - 1]);
        if (inv[k] == inv[k - 1]) {
            for (k++; k <= P; k++) inv[k] = inv[k - 1];
            break;
        }
    }
    lo = m > 1 ? inv[m - 1] : 0.0;
    hi = P >= 1 ? inv[P] : 0.0;
    inv[0] = 1.0 / ((d - lo) - hi);
}

/* Solve the system above for right-hand side b (phi, overwritten by x); q has nz+1 slots.
   No divide in either recurrence: the pivots were inverted once per call. Top rows
   1..m-1 (y_k) and bottom rows m+1..nz-1 (z_k) are eliminated towards face m together,
   then substituted back outwards together. */
static void segremix__be_solve(int nz, const double *inv, double *phi, double *q)
{
    int m = nz / 2, T = m - 1, B = nz - 1 - m, i;
    double y = 0.0, z = 0.0, rhs;
    if (T >= 1) {
        y = phi[1] - phi[0];
        z = phi[nz - 1] - phi[nz - 2];
        q[1] = y;
        q[nz - 1] = z;
        for (i = 2; i <= T; i++) {
            y = (phi[i] - phi[i - 1]) + y * inv[i - 1];
            z = (phi[nz - i] - phi[nz - i - 1]) + z * inv[i - 1];
            q[i] = y;
            q[nz - i] = z;
        }
    }
    if (B > T) { /* nz odd: one more bottom row, face m+1 */
        z = (phi[m + 1] - phi[m]) + (T >= 1 ? z * inv[T] : 0.0);
        q[m + 1] = z;
    }
    rhs = phi[m] - phi[m - 1];
    if (T >= 1) rhs += y * inv[T];
    if (B >= 1) rhs += z * inv[B];
    q[m] = rhs * inv[0];
    if (B > T) q[m + 1] = (q[m + 1] + q[m]) * inv[B];
    for (i = T; i >= 1; i--) {
        int t = m - (T + 1 - i), b = nz - t; /* t = m-1 .. 1, b mirrors t */
        q[t] = (q[t] + q[t + 1]) * inv[t];
        q[b] = (q[b] + q[b - 1]) * inv[t];
    }
    q[0] = 0.0;
    q[nz] = 0.0;
    for (i = 0; i < nz; i++) phi[i] += q[i + 1] - q[i];
}

/* Put round-off excursions outside [0,1] back, moving the excess to a neighbour rather
   than deleting it, so that the column's mass is not changed by the bound. A first
   branch-free scan finds the usual case (nothing to do) without the carry recurrence. */
/* Integer tests on the bit patterns: they vectorise, cost three operations a value, and
   survive -ffast-math (which lets a compiler assume that no NaN exists). For u the bits
   of a double, u | (u + K) has its top bit set exactly when the double is negative
   (-0 included), NaN, or above the double whose bits are 2^63 - K - 1. */
#define SEGREMIX__TOP(lim) (((uint64_t)1 << 63) - (lim) - 1u)
static uint64_t segremix__bits(double x)
{
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    return u;
}

static int segremix__above(int n, const double *x, ptrdiff_t s, uint64_t lim)
{
    int k;
    uint64_t acc = 0, K = SEGREMIX__TOP(lim);
    if (s == 1)
        for (k = 0; k < n; k++) { uint64_t u = segremix__bits(x[k]); acc |= u | (u + K); }
    else
        for (k = 0; k < n; k++) {
            uint64_t u = segremix__bits(x[(ptrdiff_t)k * s]);
            acc |= u | (u + K);
        }
    return (int)(acc >> 63);
}

/* Bound to [0,1] (the input's tolerance) and a test for anything outside [0,1]: flat
   loops without branches, which vectorise. */
static void segremix__clip(int n, double *phi)
{
    int k;
    for (k = 0; k < n; k++) phi[k] = segremix__min(1.0, segremix__max(0.0, phi[k]));
}

/* anything outside [+0, 1]: a negative value (-0 included, which the bound makes +0) */
static int segremix__outside(int n, const double *phi, ptrdiff_t s)
{
    return segremix__above(n, phi, s, 0x3ff0000000000000ull);
}

static void segremix__bound_carry(int nz, double *phi, ptrdiff_t s)
{
    int k;
    double carry = 0.0;
    for (k = 0; k < nz; k++) {
        double v = phi[(ptrdiff_t)k * s] + carry;
        carry = 0.0;
        if (v < 0.0) { carry = v; v = 0.0; }
        else if (v > 1.0) { carry = v - 1.0; v = 1.0; }
        phi[(ptrdiff_t)k * s] = v;
    }
    for (k = nz - 1; k >= 0 && carry != 0.0; k--) {
        double v = phi[(ptrdiff_t)k * s] + carry;
        carry = 0.0;
        if (v < 0.0) { carry = v; v = 0.0; }
        else if (v > 1.0) { carry = v - 1.0; v = 1.0; }
        phi[(ptrdiff_t)k * s] = v;
    }
}

static void segremix__bound(int nz, double *phi)
{
    if (segremix__outside(nz, phi, 1)) segremix__bound_carry(nz, phi, 1);
}

/* Height of face j of the host's intermediate layers: j dz + dt w[j] inside, 0 and
   nz dz at the impermeable ends. */
static double segremix__iface(int nz, double dz, double dt, const double *w, int j)
{
    return j <= 0 ? 0.0 : j >= nz ? (double)nz * dz : (double)j * dz + dt * w[j];
}

/* Conservative remap from the intermediate layers onto the uniform layers, exact for
   piecewise-constant data: new phi_k = phi*_k + (1/dz) sum over the other intermediate
   layers i that overlap layer k of overlap * (phi*_i - phi*_k). Written as deviations so
   that a uniform column stays uniform bit for bit. The two partitions of [0, h] overlap
   in at most 2 nz - 1 pairs, so this is O(nz) for any w. */
static void segremix__remap(int nz, double dz, double dt, const double *w, double *phi,
                            double *out)
{
    int k, i = 0;
    for (k = 0; k < nz; k++) {
        double lo = (double)k * dz, hi = (double)(k + 1) * dz, acc = 0.0;
        int j;
        while (i < nz - 1 && segremix__iface(nz, dz, dt, w, i + 1) <= lo) i++;
        for (j = i; j < nz; j++) {
            double zb = segremix__iface(nz, dz, dt, w, j), zt, ov;
            if (zb >= hi) break;
            if (j == k) continue;
            zt = segremix__iface(nz, dz, dt, w, j + 1);
            ov = segremix__min(zt, hi) - segremix__max(zb, lo);
            if (ov > 0.0) acc += ov * (phi[j] - phi[k]);
        }
        out[k] = phi[k] + acc / dz;
    }
    memcpy(phi, out, (size_t)nz * sizeof(double));
}

/* Nonzero when any of n values at stride s is NaN, Inf or outside [0,1] by more than
   SEGREMIX_PHI_TOL. The usual case (all in [+0, 1 + tol]) is one integer pass; only
   otherwise (a negative value, even -0 or -1e-12) the exact test runs. */
static int segremix__bad_phi(int n, const double *phi, ptrdiff_t s)
{
    int k;
    if (!segremix__above(n, phi, s, segremix__bits(1.0 + SEGREMIX_PHI_TOL))) return 0;
    for (k = 0; k < n; k++) {
        double v = phi[(ptrdiff_t)k * s];
        if (!segremix__finite(v) || v < -SEGREMIX_PHI_TOL || v > 1.0 + SEGREMIX_PHI_TOL) return 1;
    }
    return 0;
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
    if (p->order != 1) return SEGREMIX_ERR_PARAMS;
    if (p->max_substeps < 1 || !(p->courant > 0.0 && p->courant <= 1.0) ||
        !(p->relax_after > 0.0))
        return SEGREMIX_ERR_PARAMS;
    if (!segremix__finite(h) || h < 0.0) return SEGREMIX_ERR_DEPTH;
    if (!segremix__finite(dt) || dt < 0.0) return SEGREMIX_ERR_DT;
    nphi = (size_t)nz * sizeof(double);
    nw = ((size_t)nz + 1) * sizeof(double);
    nwork = segremix_work_size(nz);
    if (nwork == 0) return SEGREMIX_ERR_SIZE;
    if (segremix__overlap(phi, nphi, work, nwork) || segremix__overlap(w, nw, work, nwork) ||
        segremix__overlap(phi, nphi, w, nw))
        return SEGREMIX_ERR_ALIAS;
    if (segremix__bad_phi(nz, phi, 1)) return SEGREMIX_ERR_PHI;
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

static void segremix__advance(const segremix_params *p, int nz, double h, double dt,
                              double *phi, const double *w, double *ws, segremix_stats *st)
{
    int k, nsub = 0;
    double dz = h / (double)nz;
    double *inv = ws, *q = ws + (nz + 1), *tmp = ws + 2 * (nz + 1);
    st->substeps = 0;
    st->regime = SEGREMIX_REGIME_EXPLICIT;
    st->relax = 1.0;
    if (segremix__outside(nz, phi, 1)) segremix__clip(nz, phi); /* usually nothing to bound */
    if (h == 0.0 || dt == 0.0 || nz == 1) return;
    if (w) segremix__remap(nz, dz, dt, w, phi, tmp);
    if (p->S == 0.0 && p->D == 0.0) { segremix__bound(nz, phi); return; }
    if (p->S > 0.0 && p->S * dt / h >= p->relax_after) {
        st->regime = SEGREMIX_REGIME_EQUILIBRIUM;
        st->relax = 0.0;
        segremix__equilibrium(nz, p->D / (p->S * h), phi, tmp);
        segremix__bound(nz, phi);
        return;
    }
    {
        double cour = p->order == 2 ? 0.5 * p->courant : p->courant;
        double need = p->S > 0.0 ? SEGREMIX_CEIL(p->S * dt / (cour * dz)) : 1.0;
        double tau, rest = 0.0;
        if (need < 1.0) need = 1.0;
        if (need <= (double)p->max_substeps) {
            nsub = (int)need;
            tau = dt / (double)nsub;
        } else {
            nsub = p->max_substeps;
            tau = cour * dz / p->S;
            rest = dt - (double)nsub * tau;
        }
        st->substeps = p->S > 0.0 ? nsub : 0;
        {
            double c = p->S * tau / dz, r = p->D * tau / (dz * dz);
            int n;
            if (r > 0.0) segremix__be_pivots(nz, r, inv);
            for (n = 0; n < nsub; n++) {
                if (c > 0.0) segremix__seg1(nz, c, phi);
                if (r > 0.0) segremix__be_solve(nz, inv, phi, q);
            }
        }
        if (rest > 0.0) {
            double theta = SEGREMIX_EXP(-(SEGREMIX__PI * p->S / h +
                                          SEGREMIX__PI * SEGREMIX__PI * p->D / (h * h)) * rest);
            double *eq = ws + 3 * (nz + 1);
            memcpy(eq, phi, (size_t)nz * sizeof(double));
            segremix__equilibrium(nz, p->D / (p->S * h), eq, tmp);
            for (k = 0; k < nz; k++) phi[k] = eq[k] + theta * (phi[k] - eq[k]);
            st->regime = SEGREMIX_REGIME_RELAXED;
            st->relax = theta;
        }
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

/* ==== exact solutions: implementation ==== */
#ifndef SEGREMIX_NO_EXACT
#endif /* SEGREMIX_NO_EXACT */

/* ==== host helpers: implementation ==== */
#ifndef SEGREMIX_NO_HOST
#endif /* SEGREMIX_NO_HOST */

/* ==== many columns: implementation ==== */
#ifndef SEGREMIX_NO_COLUMNS
#define SEGREMIX__W SEGREMIX_LANES
#if defined(__cplusplus) && (defined(__GNUC__) || defined(__clang__))
#define SEGREMIX__RESTRICT __restrict__
#elif defined(__cplusplus) && defined(_MSC_VER)
#define SEGREMIX__RESTRICT __restrict
#elif defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L
#define SEGREMIX__RESTRICT restrict
#else
#define SEGREMIX__RESTRICT
#endif
#define SEGREMIX__CHUNK 64 /* columns per validation chunk */

/* Workspace in doubles: X nz*W (the block, layer-major), Q and INV (nz+1)*W each, the r of
   the pivots in INV (W), depths of a chunk (SEGREMIX__CHUNK), one column and one w column
   (nz and nz+1), then segremix_work_size(nz) bytes for the one-by-one path. */
SEGREMIX_DEF size_t segremix_columns_work_size(int nz, int ncol)
{
    size_t n, a, b;
    if (nz < 1 || ncol < 1) return 0;
    b = segremix_work_size(nz);
    if (b == 0) return 0;
    n = (size_t)nz + 1;
    if (n > ((size_t)-1) / ((3 * SEGREMIX__W + 2) * sizeof(double)) - 1024) return 0;
    a = (n * (3 * SEGREMIX__W + 2) + SEGREMIX__W + SEGREMIX__CHUNK) * sizeof(double);
    if (a > (size_t)-1 - b) return 0;
    return a + b;
}

/* The per-column kernels of the step, each lane doing exactly the operations of its
   scalar twin above (same expressions, same order), W columns side by side: X[k*W + l]
   is layer k of lane l. Loops over l have a fixed trip count and no branch, so
   compilers vectorise them; the recurrences run along k, W of them at once. */
#if (defined(__GNUC__) || defined(__clang__)) && !defined(SEGREMIX_NO_VECTOR_EXTENSIONS) && \
    SEGREMIX_LANES == 16
/* GCC/Clang vector extensions: a lane block is two vectors of 8 doubles (split by the
   compiler into the machine's registers), each pair of recurrences carried in registers,
   four independent chains per loop. Element for element these are the IEEE operations
   of the scalar code, in its order. */
typedef double segremix__v __attribute__((vector_size(64), aligned(8), may_alias));
typedef long long segremix__vi __attribute__((vector_size(64), aligned(8), may_alias));
#define SEGREMIX__L(ptr) (*(const segremix__v *)(const void *)(ptr))
#define SEGREMIX__S(ptr, v) (*(segremix__v *)(void *)(ptr) = (v))
#define SEGREMIX__AT(A, k) ((A) + (size_t)(k) * SEGREMIX__W)
/* m ? x : y element for element (m from a comparison: all ones or all zeros) */
#define SEGREMIX__SEL(m, x, y) \
    ((segremix__v)((((segremix__vi)(x)) & (segremix__vi)(m)) | (((segremix__vi)(y)) & ~(segremix__vi)(m))))
#define SEGREMIX__HAVE_VLANES 1

/* segremix__godunov on 8 lanes, the same selects (a macro: vector arguments would
   change the ABI on some targets); half is a vector of 0.5 */
#define SEGREMIX__GODUNOV_V(f, a, b, half)                                            \
    do {                                                                              \
        segremix__v m_ = SEGREMIX__SEL((a) > (half), (a), SEGREMIX__SEL((b) < (half), (b), (half))); \
        segremix__v fm_ = m_ * (m_ - 1.0), fa_ = (a) * ((a) - 1.0), fb_ = (b) * ((b) - 1.0); \
        (f) = SEGREMIX__SEL((a) <= (b), fm_, SEGREMIX__SEL(fa_ > fb_, fa_, fb_));      \
    } while (0)

/* segremix__seg1 on the lanes: one pass, the flux of the face below carried along */
static void segremix__seg1_lanes(int nz, const double *SEGREMIX__RESTRICT c,
                                 double *SEGREMIX__RESTRICT X, double *SEGREMIX__RESTRICT F)
{
    int k;
    segremix__v c0 = SEGREMIX__L(c), c1 = SEGREMIX__L(c + 8), zero = c0 * 0.0;
    segremix__v fb0 = zero, fb1 = zero, a0 = SEGREMIX__L(X), a1 = SEGREMIX__L(X + 8), half = zero + 0.5;
    (void)F;
    for (k = 1; k < nz; k++) {
        double *hi = SEGREMIX__AT(X, k);
        segremix__v b0 = SEGREMIX__L(hi), b1 = SEGREMIX__L(hi + 8), f0, f1;
        SEGREMIX__GODUNOV_V(f0, a0, b0, half);
        SEGREMIX__GODUNOV_V(f1, a1, b1, half);
        SEGREMIX__S(hi - SEGREMIX__W, a0 - c0 * (f0 - fb0));
        SEGREMIX__S(hi - SEGREMIX__W + 8, a1 - c1 * (f1 - fb1));
        fb0 = f0;
        fb1 = f1;
        a0 = b0;
        a1 = b1;
    }
    SEGREMIX__S(SEGREMIX__AT(X, nz - 1), a0 - c0 * (zero - fb0));
    SEGREMIX__S(SEGREMIX__AT(X, nz - 1) + 8, a1 - c1 * (zero - fb1));
}

/* rows of W consecutive values from src (row stride ls) into X, bounded to [0,1] */
static void segremix__gather_clip(int nz, const double *src, ptrdiff_t ls, double *X)
{
    int k;
    for (k = 0; k < nz; k++) {
        const double *s = src + (ptrdiff_t)k * ls;
        double *x = SEGREMIX__AT(X, k);
        segremix__v v0 = SEGREMIX__L(s), v1 = SEGREMIX__L(s + 8), zero = v0 * 0.0, one = zero + 1.0;
        /* the next block's lines of this layer, so that its gather finds them near */
        __builtin_prefetch(s + SEGREMIX__W);
        __builtin_prefetch(s + SEGREMIX__W + 8);
        v0 = SEGREMIX__SEL(zero > v0, zero, v0);
        v1 = SEGREMIX__SEL(zero > v1, zero, v1);
        SEGREMIX__S(x, SEGREMIX__SEL(one < v0, one, v0));
        SEGREMIX__S(x + 8, SEGREMIX__SEL(one < v1, one, v1));
    }
}

static void segremix__be_pivots_lanes(int nz, const double *SEGREMIX__RESTRICT r,
                                      double *SEGREMIX__RESTRICT inv)
{
    int k, m = nz / 2, P = nz - 1 - m;
    segremix__v d0 = SEGREMIX__L(r), d1 = SEGREMIX__L(r + 8), one = d0 * 0.0 + 1.0, zero = d0 * 0.0;
    segremix__v p0, p1, e0, e1, lo0 = zero, lo1 = zero, hi0 = zero, hi1 = zero;
    d0 = 2.0 + one / d0;
    d1 = 2.0 + one / d1;
    p0 = one / d0;
    p1 = one / d1;
    if (P >= 1) { SEGREMIX__S(inv + SEGREMIX__W, p0); SEGREMIX__S(inv + SEGREMIX__W + 8, p1); }
    for (k = 2; k <= P; k++) {
        double *cur = SEGREMIX__AT(inv, k);
        e0 = one / (d0 - p0);
        e1 = one / (d1 - p1);
        SEGREMIX__S(cur, e0);
        SEGREMIX__S(cur + 8, e1);
        if (memcmp(cur, cur - SEGREMIX__W, SEGREMIX__W * sizeof(double)) == 0) {
            for (k++; k <= P; k++) /* every lane at its fixed point */
                memcpy(SEGREMIX__AT(inv, k), cur, SEGREMIX__W * sizeof(double));
            break;
        }
        p0 = e0;
        p1 = e1;
    }
    if (m > 1) { lo0 = SEGREMIX__L(SEGREMIX__AT(inv, m - 1)); lo1 = SEGREMIX__L(SEGREMIX__AT(inv, m - 1) + 8); }
    if (P >= 1) { hi0 = SEGREMIX__L(SEGREMIX__AT(inv, P)); hi1 = SEGREMIX__L(SEGREMIX__AT(inv, P) + 8); }
    SEGREMIX__S(inv, one / ((d0 - lo0) - hi0));
    SEGREMIX__S(inv + 8, one / ((d1 - lo1) - hi1));
}

static void segremix__be_solve_lanes(int nz, const double *SEGREMIX__RESTRICT inv,
                                     double *SEGREMIX__RESTRICT X, double *SEGREMIX__RESTRICT Q)
{
    int m = nz / 2, T = m - 1, B = nz - 1 - m, i;
    segremix__v zero = SEGREMIX__L(X) * 0.0, y0 = zero, y1 = zero, z0 = zero, z1 = zero, a0, a1;
    if (T >= 1) {
        const double *x1 = SEGREMIX__AT(X, 1), *xn = SEGREMIX__AT(X, nz - 1);
        y0 = SEGREMIX__L(x1) - SEGREMIX__L(X);
        y1 = SEGREMIX__L(x1 + 8) - SEGREMIX__L(X + 8);
        z0 = SEGREMIX__L(xn) - SEGREMIX__L(xn - SEGREMIX__W);
        z1 = SEGREMIX__L(xn + 8) - SEGREMIX__L(xn + 8 - SEGREMIX__W);
        SEGREMIX__S(SEGREMIX__AT(Q, 1), y0);
        SEGREMIX__S(SEGREMIX__AT(Q, 1) + 8, y1);
        SEGREMIX__S(SEGREMIX__AT(Q, nz - 1), z0);
        SEGREMIX__S(SEGREMIX__AT(Q, nz - 1) + 8, z1);
        for (i = 2; i <= T; i++) {
            const double *a = SEGREMIX__AT(inv, i - 1), *xt = SEGREMIX__AT(X, i), *xb = SEGREMIX__AT(X, nz - i);
            double *qt = SEGREMIX__AT(Q, i), *qb = SEGREMIX__AT(Q, nz - i);
            a0 = SEGREMIX__L(a);
            a1 = SEGREMIX__L(a + 8);
            y0 = (SEGREMIX__L(xt) - SEGREMIX__L(xt - SEGREMIX__W)) + y0 * a0;
            y1 = (SEGREMIX__L(xt + 8) - SEGREMIX__L(xt + 8 - SEGREMIX__W)) + y1 * a1;
            z0 = (SEGREMIX__L(xb) - SEGREMIX__L(xb - SEGREMIX__W)) + z0 * a0;
            z1 = (SEGREMIX__L(xb + 8) - SEGREMIX__L(xb + 8 - SEGREMIX__W)) + z1 * a1;
            SEGREMIX__S(qt, y0);
            SEGREMIX__S(qt + 8, y1);
            SEGREMIX__S(qb, z0);
            SEGREMIX__S(qb + 8, z1);
        }
    }
    if (B > T) {
        const double *x = SEGREMIX__AT(X, m + 1);
        segremix__v t0 = zero, t1 = zero;
        if (T >= 1) {
            t0 = z0 * SEGREMIX__L(SEGREMIX__AT(inv, T));
            t1 = z1 * SEGREMIX__L(SEGREMIX__AT(inv, T) + 8);
        }
        z0 = (SEGREMIX__L(x) - SEGREMIX__L(x - SEGREMIX__W)) + t0;
        z1 = (SEGREMIX__L(x + 8) - SEGREMIX__L(x + 8 - SEGREMIX__W)) + t1;
        SEGREMIX__S(SEGREMIX__AT(Q, m + 1), z0);
        SEGREMIX__S(SEGREMIX__AT(Q, m + 1) + 8, z1);
    }
    {
        const double *x = SEGREMIX__AT(X, m);
        segremix__v r0 = SEGREMIX__L(x) - SEGREMIX__L(x - SEGREMIX__W);
        segremix__v r1 = SEGREMIX__L(x + 8) - SEGREMIX__L(x + 8 - SEGREMIX__W);
        if (T >= 1) {
            r0 += y0 * SEGREMIX__L(SEGREMIX__AT(inv, T));
            r1 += y1 * SEGREMIX__L(SEGREMIX__AT(inv, T) + 8);
        }
        if (B >= 1) {
            r0 += z0 * SEGREMIX__L(SEGREMIX__AT(inv, B));
            r1 += z1 * SEGREMIX__L(SEGREMIX__AT(inv, B) + 8);
        }
        y0 = z0 = r0 * SEGREMIX__L(inv);
        y1 = z1 = r1 * SEGREMIX__L(inv + 8);
        SEGREMIX__S(SEGREMIX__AT(Q, m), y0);
        SEGREMIX__S(SEGREMIX__AT(Q, m) + 8, y1);
        if (B > T) {
            double *q = SEGREMIX__AT(Q, m + 1);
            z0 = (SEGREMIX__L(q) + y0) * SEGREMIX__L(SEGREMIX__AT(inv, B));
            z1 = (SEGREMIX__L(q + 8) + y1) * SEGREMIX__L(SEGREMIX__AT(inv, B) + 8);
            SEGREMIX__S(q, z0);
            SEGREMIX__S(q + 8, z1);
        }
    }
    for (i = T; i >= 1; i--) {
        int t = m - (T + 1 - i), b = nz - t;
        const double *a = SEGREMIX__AT(inv, t);
        double *qt = SEGREMIX__AT(Q, t), *qb = SEGREMIX__AT(Q, b);
        a0 = SEGREMIX__L(a);
        a1 = SEGREMIX__L(a + 8);
        y0 = (SEGREMIX__L(qt) + y0) * a0;
        y1 = (SEGREMIX__L(qt + 8) + y1) * a1;
        z0 = (SEGREMIX__L(qb) + z0) * a0;
        z1 = (SEGREMIX__L(qb + 8) + z1) * a1;
        SEGREMIX__S(qt, y0);
        SEGREMIX__S(qt + 8, y1);
        SEGREMIX__S(qb, z0);
        SEGREMIX__S(qb + 8, z1);
    }
    SEGREMIX__S(Q, zero);
    SEGREMIX__S(Q + 8, zero);
    SEGREMIX__S(SEGREMIX__AT(Q, nz), zero);
    SEGREMIX__S(SEGREMIX__AT(Q, nz) + 8, zero);
    y0 = zero;
    y1 = zero;
    for (i = 0; i < nz; i++) {
        double *x = SEGREMIX__AT(X, i);
        const double *q = SEGREMIX__AT(Q, i + 1);
        segremix__v u0 = SEGREMIX__L(q), u1 = SEGREMIX__L(q + 8);
        SEGREMIX__S(x, SEGREMIX__L(x) + (u0 - y0));
        SEGREMIX__S(x + 8, SEGREMIX__L(x + 8) + (u1 - y1));
        y0 = u0;
        y1 = u1;
    }
}
#undef SEGREMIX__AT
#else
static void segremix__seg1_lanes(int nz, const double *SEGREMIX__RESTRICT c,
                                 double *SEGREMIX__RESTRICT X, double *SEGREMIX__RESTRICT F)
{
    int k, l, i, n = nz * SEGREMIX__W;
    /* fluxes of all faces in one flat loop (face k of lane l at F[k*W + l]), so that the
       vectoriser if-converts the selects; then the update, as in segremix__seg1 */
    for (l = 0; l < SEGREMIX__W; l++) F[l] = F[n + l] = 0.0;
    for (i = SEGREMIX__W; i < n; i++) F[i] = segremix__godunov(X[i - SEGREMIX__W], X[i]);
    for (k = 0; k < nz; k++) {
        double *x = X + (size_t)k * SEGREMIX__W;
        const double *f = F + (size_t)k * SEGREMIX__W;
        for (l = 0; l < SEGREMIX__W; l++) x[l] = x[l] - c[l] * (f[l + SEGREMIX__W] - f[l]);
    }
}

static void segremix__be_pivots_lanes(int nz, const double *SEGREMIX__RESTRICT r,
                                      double *SEGREMIX__RESTRICT inv)
{
    int k, l, m = nz / 2, P = nz - 1 - m;
    double d[SEGREMIX__W];
    for (l = 0; l < SEGREMIX__W; l++) d[l] = 2.0 + 1.0 / r[l];
    if (P >= 1)
        for (l = 0; l < SEGREMIX__W; l++) inv[SEGREMIX__W + l] = 1.0 / d[l];
    for (k = 2; k <= P; k++) {
        double *cur = inv + (size_t)k * SEGREMIX__W, *prev = cur - SEGREMIX__W;
        int same = 1;
        for (l = 0; l < SEGREMIX__W; l++) {
            cur[l] = 1.0 / (d[l] - prev[l]);
            same &= cur[l] == prev[l];
        }
        if (same) { /* every lane at its fixed point: the recurrence would copy */
            for (k++; k <= P; k++)
                memcpy(inv + (size_t)k * SEGREMIX__W, inv + (size_t)(k - 1) * SEGREMIX__W,
                       SEGREMIX__W * sizeof(double));
            break;
        }
    }
    for (l = 0; l < SEGREMIX__W; l++) {
        double lo = m > 1 ? inv[(size_t)(m - 1) * SEGREMIX__W + l] : 0.0;
        double hi = P >= 1 ? inv[(size_t)P * SEGREMIX__W + l] : 0.0;
        inv[l] = 1.0 / ((d[l] - lo) - hi);
    }
}

static void segremix__be_solve_lanes(int nz, const double *SEGREMIX__RESTRICT inv,
                                     double *SEGREMIX__RESTRICT X, double *SEGREMIX__RESTRICT Q)
{
    int m = nz / 2, T = m - 1, B = nz - 1 - m, i, l;
    double y[SEGREMIX__W], z[SEGREMIX__W];
#define SEGREMIX__AT(A, k) ((A) + (size_t)(k) * SEGREMIX__W)
    for (l = 0; l < SEGREMIX__W; l++) y[l] = z[l] = 0.0;
    if (T >= 1) {
        for (l = 0; l < SEGREMIX__W; l++) {
            y[l] = SEGREMIX__AT(X, 1)[l] - SEGREMIX__AT(X, 0)[l];
            z[l] = SEGREMIX__AT(X, nz - 1)[l] - SEGREMIX__AT(X, nz - 2)[l];
            SEGREMIX__AT(Q, 1)[l] = y[l];
            SEGREMIX__AT(Q, nz - 1)[l] = z[l];
        }
        for (i = 2; i <= T; i++) {
            const double *a = SEGREMIX__AT(inv, i - 1);
            const double *xt = SEGREMIX__AT(X, i), *xb = SEGREMIX__AT(X, nz - i);
            double *qt = SEGREMIX__AT(Q, i), *qb = SEGREMIX__AT(Q, nz - i);
            for (l = 0; l < SEGREMIX__W; l++) qt[l] = y[l] = (xt[l] - xt[l - SEGREMIX__W]) + y[l] * a[l];
            for (l = 0; l < SEGREMIX__W; l++) qb[l] = z[l] = (xb[l] - xb[l - SEGREMIX__W]) + z[l] * a[l];
        }
    }
    if (B > T)
        for (l = 0; l < SEGREMIX__W; l++) {
            z[l] = (SEGREMIX__AT(X, m + 1)[l] - SEGREMIX__AT(X, m)[l]) +
                   (T >= 1 ? z[l] * SEGREMIX__AT(inv, T)[l] : 0.0);
            SEGREMIX__AT(Q, m + 1)[l] = z[l];
        }
    for (l = 0; l < SEGREMIX__W; l++) {
        double rhs = SEGREMIX__AT(X, m)[l] - SEGREMIX__AT(X, m - 1)[l];
        if (T >= 1) rhs += y[l] * SEGREMIX__AT(inv, T)[l];
        if (B >= 1) rhs += z[l] * SEGREMIX__AT(inv, B)[l];
        SEGREMIX__AT(Q, m)[l] = rhs * inv[l];
    }
    if (B > T)
        for (l = 0; l < SEGREMIX__W; l++)
            SEGREMIX__AT(Q, m + 1)[l] = (SEGREMIX__AT(Q, m + 1)[l] + SEGREMIX__AT(Q, m)[l]) *
                                        SEGREMIX__AT(inv, B)[l];
    for (i = T; i >= 1; i--) {
        int t = m - (T + 1 - i), b = nz - t;
        const double *a = SEGREMIX__AT(inv, t);
        double *qt = SEGREMIX__AT(Q, t), *qb = SEGREMIX__AT(Q, b);
        for (l = 0; l < SEGREMIX__W; l++) qt[l] = (qt[l] + qt[l + SEGREMIX__W]) * a[l];
        for (l = 0; l < SEGREMIX__W; l++) qb[l] = (qb[l] + qb[l - SEGREMIX__W]) * a[l];
    }
    for (l = 0; l < SEGREMIX__W; l++) Q[l] = SEGREMIX__AT(Q, nz)[l] = 0.0;
    for (i = 0; i < nz; i++) {
        double *x = SEGREMIX__AT(X, i);
        const double *q = SEGREMIX__AT(Q, i);
        for (l = 0; l < SEGREMIX__W; l++) x[l] += q[l + SEGREMIX__W] - q[l];
    }
#undef SEGREMIX__AT
}

#endif /* vector extensions */

/* Would segremix_step accept this column? The same tests as segremix__check, in its order. */
static int segremix__check_column(int nz, double h, double dt, const double *phi,
                                  ptrdiff_t ls, const double *w, ptrdiff_t wls)
{
    int k;
    if (!segremix__finite(h) || h < 0.0) return SEGREMIX_ERR_DEPTH;
    if (segremix__bad_phi(nz, phi, ls)) return SEGREMIX_ERR_PHI;
    if (w) {
        double dz = h / (double)nz;
        for (k = 1; k < nz; k++)
            if (!segremix__finite(w[(ptrdiff_t)k * wls])) return SEGREMIX_ERR_W;
        if (h > 0.0 && nz > 1)
            for (k = 0; k < nz; k++) {
                double wb = k == 0 ? 0.0 : w[(ptrdiff_t)k * wls];
                double wt = k == nz - 1 ? 0.0 : w[(ptrdiff_t)(k + 1) * wls];
                if (!(dz + dt * (wt - wb) > 0.0)) return SEGREMIX_ERR_W;
            }
    }
    return SEGREMIX_OK;
}

/* Column j stepped alone, by the code of segremix_step, through contiguous copies. */
static void segremix__one_column(const segremix_params *p, int nz, int j, double hj, double dt,
                                 double *phi, ptrdiff_t ls, ptrdiff_t cs, const double *w,
                                 ptrdiff_t wls, ptrdiff_t wcs, double *col, double *wcol, double *ws)
{
    segremix_stats st;
    int k;
    double *pj = phi + (ptrdiff_t)j * cs;
    for (k = 0; k < nz; k++) col[k] = pj[(ptrdiff_t)k * ls];
    if (w)
        for (k = 0; k <= nz; k++) wcol[k] = w[(ptrdiff_t)k * wls + (ptrdiff_t)j * wcs];
    segremix__advance(p, nz, hj, dt, col, w ? wcol : NULL, ws, &st);
    for (k = 0; k < nz; k++) pj[(ptrdiff_t)k * ls] = col[k];
}

/* A lane that has done its sub-steps: bounded as segremix__advance ends, then written. */
static void segremix__lane_out(int nz, double *x, double *dst, ptrdiff_t ls)
{
    int k;
    if (segremix__outside(nz, x, SEGREMIX__W)) segremix__bound_carry(nz, x, SEGREMIX__W);
    for (k = 0; k < nz; k++) dst[(ptrdiff_t)k * ls] = x[(size_t)k * SEGREMIX__W];
}

/* Bytes from the lowest to past the highest element of an n1 x n2 strided array. */
static const void *segremix__span(const double *a, int n1, ptrdiff_t s1, int n2, ptrdiff_t s2,
                                  size_t *bytes)
{
    ptrdiff_t e1 = (ptrdiff_t)(n1 - 1) * s1, e2 = (ptrdiff_t)(n2 - 1) * s2;
    ptrdiff_t lo = (e1 < 0 ? e1 : 0) + (e2 < 0 ? e2 : 0);
    ptrdiff_t hi = (e1 > 0 ? e1 : 0) + (e2 > 0 ? e2 : 0);
    *bytes = (size_t)(hi - lo + 1) * sizeof(double);
    return a + lo;
}

/* Do the strides keep the n1 x n2 places distinct? (sufficient test: one stride steps
   over the whole extent of the other) */
static int segremix__distinct(int n1, ptrdiff_t s1, int n2, ptrdiff_t s2)
{
    ptrdiff_t a1 = s1 < 0 ? -s1 : s1, a2 = s2 < 0 ? -s2 : s2;
    if (n1 == 1) return n2 == 1 || a2 >= 1;
    if (n2 == 1) return a1 >= 1;
    if (a1 <= a2) return a1 >= 1 && a2 / n1 >= a1;
    return a2 >= 1 && a1 / n2 >= a2;
}

SEGREMIX_DEF int segremix_step_columns(const segremix_params *p, int nz, int ncol,
                                       const double *h, double dt, double *phi,
                                       ptrdiff_t layer_stride, ptrdiff_t col_stride,
                                       const double *w, ptrdiff_t w_layer_stride,
                                       ptrdiff_t w_col_stride, void *work)
{
    const ptrdiff_t ls = layer_stride, cs = col_stride, wls = w_layer_stride, wcs = w_col_stride;
    double *X, *Q, *INV, *RP, *DZ, *col, *wcol, *ws;
    int j0, k, l, rc, have_piv = 0;
    size_t nwork, nphi, nw = 0, nh;
    const void *sphi, *sw = NULL;
    if (!p || !h || !phi || !work) return SEGREMIX_ERR_NULL;
    if (nz < 1 || ncol < 1) return SEGREMIX_ERR_SIZE;
    nwork = segremix_columns_work_size(nz, ncol);
    if (nwork == 0) return SEGREMIX_ERR_SIZE;
    {
        /* p and dt: the checks segremix_step makes, on a harmless one-layer column */
        double one = 0.5, scratch[64];
        SEGREMIX_ASSERT(segremix_work_size(1) <= sizeof scratch);
        rc = segremix__check(p, 1, 0.0, dt, &one, NULL, scratch);
        if (rc != SEGREMIX_OK) return rc;
    }
    if (!segremix__distinct(nz, ls, ncol, cs)) return SEGREMIX_ERR_ALIAS;
    sphi = segremix__span(phi, nz, ls, ncol, cs, &nphi);
    if (w) sw = segremix__span(w, nz + 1, wls, ncol, wcs, &nw);
    nh = (size_t)ncol * sizeof(double);
    if (segremix__overlap(sphi, nphi, work, nwork) || segremix__overlap(sw, nw, work, nwork) ||
        segremix__overlap(sphi, nphi, sw, nw) || segremix__overlap(h, nh, work, nwork) ||
        segremix__overlap(h, nh, sphi, nphi))
        return SEGREMIX_ERR_ALIAS;
    X = (double *)work;
    Q = X + (size_t)nz * SEGREMIX__W;
    INV = Q + ((size_t)nz + 1) * SEGREMIX__W;
    RP = INV + ((size_t)nz + 1) * SEGREMIX__W;
    DZ = RP + SEGREMIX__W;
    col = DZ + SEGREMIX__CHUNK;
    wcol = col + nz;
    ws = wcol + nz + 1;

    /* 1. Validate every column before writing anything: branch-free passes in the order
       of the layout (whole layers, or whole columns), then, only if one found something,
       the lowest bad column with segremix_step's own tests. */
    {
        int j, bad = 0;
        for (j = 0; j < ncol; j++) bad |= !segremix__finite(h[j]) || h[j] < 0.0;
        if (!bad) {
            if (ls == 1) /* column-major: each column is contiguous */
                for (j = 0; j < ncol; j++) bad |= segremix__bad_phi(nz, phi + (ptrdiff_t)j * cs, 1);
            else
                for (k = 0; k < nz; k++) bad |= segremix__bad_phi(ncol, phi + (ptrdiff_t)k * ls, cs);
        }
        if (!bad && w && nz > 1)
            for (j0 = 0; j0 < ncol && !bad; j0 += SEGREMIX__CHUNK) {
                int nc = ncol - j0 < SEGREMIX__CHUNK ? ncol - j0 : SEGREMIX__CHUNK;
                uint64_t acc = 0;
                for (j = 0; j < nc; j++) DZ[j] = h[j0 + j] / (double)nz;
                for (k = 0; k < nz; k++) {
                    const double *wr = w + (ptrdiff_t)k * wls + (ptrdiff_t)j0 * wcs;
                    for (j = 0; j < nc; j++) {
                        double wb = k == 0 ? 0.0 : wr[(ptrdiff_t)j * wcs];
                        double wt = k == nz - 1 ? 0.0 : wr[(ptrdiff_t)j * wcs + wls];
                        acc |= (segremix__bits(wt) & 0x7ff0000000000000ull) + 0x0010000000000000ull;
                        bad |= h[j0 + j] > 0.0 && !(DZ[j] + dt * (wt - wb) > 0.0);
                    }
                }
                bad |= (int)(acc >> 63);
            }
        if (bad)
            for (j = 0; j < ncol; j++) {
                rc = segremix__check_column(nz, h[j], dt, phi + (ptrdiff_t)j * cs, ls,
                                            w ? w + (ptrdiff_t)j * wcs : NULL, wls);
                if (rc != SEGREMIX_OK)
                    return j < INT_MAX / SEGREMIX_COLUMN_BASE - 1
                               ? rc - SEGREMIX_COLUMN_BASE * (j + 1) : rc;
            }
    }

    /* 2. Step blocks of W consecutive columns. Lanes that share a sub-step count go
       through the vector kernels together; the others one by one. */
    for (j0 = 0; j0 < ncol; j0 += SEGREMIX__W) {
        int nl = ncol - j0 < SEGREMIX__W ? ncol - j0 : SEGREMIX__W;
        int ns[SEGREMIX__W], lane[SEGREMIX__W];
        double cc[SEGREMIX__W], rr[SEGREMIX__W];
        for (l = 0; l < nl; l++) {
            int j = j0 + l;
            double hj = h[j];
            ns[l] = 0; /* 0: one by one */
            if (p->order == 1 && hj > 0.0 && dt > 0.0 && nz > 1 && (p->S > 0.0 || p->D > 0.0) &&
                !(p->S > 0.0 && p->S * dt / hj >= p->relax_after)) {
                /* the sub-step arithmetic of segremix__advance, expression for expression */
                double dz = hj / (double)nz, cour = p->courant;
                double need = p->S > 0.0 ? SEGREMIX_CEIL(p->S * dt / (cour * dz)) : 1.0, tau;
                if (need < 1.0) need = 1.0;
                if (need <= (double)p->max_substeps) {
                    tau = dt / need;
                    cc[l] = p->S * tau / dz;
                    rr[l] = p->D * tau / (dz * dz);
                    if ((cc[l] > 0.0) == (p->S > 0.0) && (rr[l] > 0.0) == (p->D > 0.0))
                        ns[l] = (int)need;
                }
            }
            if (ns[l] == 0) {
                segremix__one_column(p, nz, j, hj, dt, phi, ls, cs, w, wls, wcs, col, wcol, ws);
                ns[l] = -1; /* done */
            }
        }
        for (;;) {
            /* a group: the lanes left whose sub-step count is at most twice the smallest;
               all run the largest count, each lane is written out after its own count */
            int nb = 0, nmin = 0, nmax = 0, n, i, whole;
            double c8[SEGREMIX__W], r8[SEGREMIX__W];
            for (l = 0; l < nl; l++)
                if (ns[l] > 0 && (nmin == 0 || ns[l] < nmin)) nmin = ns[l];
            if (nmin == 0) break;
            for (l = 0; l < nl; l++)
                if (ns[l] > 0 && ns[l] / 2 <= nmin) {
                    lane[nb++] = l;
                    if (ns[l] > nmax) nmax = ns[l];
                }
            if (nb <= SEGREMIX__W / 4) { /* too few to fill the vectors: one by one */
                for (i = 0; i < nb; i++) {
                    segremix__one_column(p, nz, j0 + lane[i], h[j0 + lane[i]], dt, phi, ls, cs, w, wls, wcs, col, wcol, ws);
                    ns[lane[i]] = -1;
                }
                continue;
            }
            whole = nb == SEGREMIX__W && cs == 1 && lane[SEGREMIX__W - 1] == SEGREMIX__W - 1;
            for (i = 0; i < SEGREMIX__W; i++) { /* spare lanes repeat the first */
                int li = lane[i < nb ? i : 0];
                c8[i] = cc[li];
                r8[i] = rr[li];
            }
            /* gather and bound to [0,1] as segremix__advance does first */
#ifdef SEGREMIX__HAVE_VLANES
            if (whole) {
                segremix__gather_clip(nz, phi + j0, ls, X);
            } else
#endif
            {
                for (i = 0; i < SEGREMIX__W; i++) {
                    const double *src = phi + (ptrdiff_t)(j0 + lane[i < nb ? i : 0]) * cs;
                    for (k = 0; k < nz; k++) X[(size_t)k * SEGREMIX__W + i] = src[(ptrdiff_t)k * ls];
                }
                segremix__clip(nz * SEGREMIX__W, X);
            }
            if (w)
                for (i = 0; i < nb; i++) {
                    int j = j0 + lane[i];
                    for (k = 0; k < nz; k++) col[k] = X[(size_t)k * SEGREMIX__W + i];
                    for (k = 0; k <= nz; k++) wcol[k] = w[(ptrdiff_t)k * wls + (ptrdiff_t)j * wcs];
                    segremix__remap(nz, h[j] / (double)nz, dt, wcol, col, ws);
                    for (k = 0; k < nz; k++) X[(size_t)k * SEGREMIX__W + i] = col[k];
                }
            if (p->D > 0.0 && !(have_piv && memcmp(RP, r8, sizeof r8) == 0)) {
                segremix__be_pivots_lanes(nz, r8, INV);
                memcpy(RP, r8, sizeof r8);
                have_piv = 1;
            }
            for (n = 1; n <= nmax; n++) {
                if (p->S > 0.0) segremix__seg1_lanes(nz, c8, X, Q);
                if (p->D > 0.0) segremix__be_solve_lanes(nz, INV, X, Q);
                if (n < nmax) /* lanes whose own count ends here leave the block (the lane
                                 goes on being computed, and is not used again) */
                    for (i = 0; i < nb; i++)
                        if (ns[lane[i]] == n) {
                            segremix__lane_out(nz, X + i, phi + (ptrdiff_t)(j0 + lane[i]) * cs, ls);
                            ns[lane[i]] = -1;
                        }
            }
            if (whole && nmin == nmax) {
                if (segremix__outside(nz * SEGREMIX__W, X, 1))
                    for (i = 0; i < nb; i++)
                        if (segremix__outside(nz, X + i, SEGREMIX__W))
                            segremix__bound_carry(nz, X + i, SEGREMIX__W);
                for (k = 0; k < nz; k++)
                    memcpy(phi + (ptrdiff_t)k * ls + j0, X + (size_t)k * SEGREMIX__W,
                           SEGREMIX__W * sizeof(double));
            } else {
                for (i = 0; i < nb; i++)
                    if (ns[lane[i]] == nmax)
                        segremix__lane_out(nz, X + i, phi + (ptrdiff_t)(j0 + lane[i]) * cs, ls);
            }
            for (i = 0; i < nb; i++) ns[lane[i]] = -1;
        }
    }
    return SEGREMIX_OK;
}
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
