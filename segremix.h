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

   HOW TO USE IT
     In exactly one C or C++ file:
         #define SEGREMIX_IMPLEMENTATION
         #include "segremix.h"
     Everywhere else just #include "segremix.h". That file may be built with -ffast-math
     (or -Ofast, -ffinite-math-only) under GCC >= 4.4 and Clang >= 11: the implementation
     compiles itself in precise floating-point mode and keeps every guarantee below (see
     SEGREMIX_ALLOW_FAST_MATH; other compilers stop with #error under -ffast-math).

   TEN LINES (the body of a main; tests/header_example.sh compiles and runs it)
         segremix_params p = segremix_params_default(1.0, 0.1);   // S = 1, D = 0.1
         enum { NZ = 100 };
         double phi[NZ];                                           // phi[0] is the base
         void *work = malloc(segremix_work_size(NZ));              // <stdlib.h>
         int k, n, rc = SEGREMIX_OK;
         for (k = 0; k < NZ; k++) phi[k] = 0.55;                   // homogeneous start
         for (n = 0; n < 2000 && rc == SEGREMIX_OK; n++)           // to t = 2
             rc = segremix_step(&p, NZ, 1.0, 1e-3, phi, NULL, work);
         if (rc != SEGREMIX_OK) fprintf(stderr, "%s\n", segremix_result_string(rc));
         free(work);

   THE FUNCTIONS (each is documented at its declaration below)
     the column step (always present)
       segremix_params_default      the parameters with their defaults, for given S and D
       segremix_work_size           bytes of workspace segremix_step needs for nz layers
       segremix_step                advance one column by one host time step
       segremix_step_ex             the same, checking the workspace size, reporting stats
       segremix_step_var            the same with S and D varying through the depth (faces;
                                    left out by SEGREMIX_NO_VAR)
       segremix_steady_state        exact layer averages of the steady state (3.4)
       segremix_result_string       a sentence for a result code
     many columns (left out by SEGREMIX_NO_COLUMNS)
       segremix_columns_work_size   bytes of workspace segremix_step_columns needs
       segremix_step_columns        ncol columns at once, any strides; bit for bit step's
     host helpers (left out by SEGREMIX_NO_HOST)
       segremix_profile_layers      layer averages of a plug, linear or Bagnold velocity
       segremix_profile_shear       its shear rate at the layer faces (for segremix_step_var)
       segremix_sigma_flux          the face flux w a host's horizontal step implies
       segremix_layer_thickness     the intermediate layer thicknesses segremix_step reads
       segremix_column_flux         depth average of f*phi (the small-particle flux)
       segremix_column_mean         depth average of phi
       segremix_column_equilibrium  set a column to its steady state, keeping its mean
       segremix_mean_flux           the depth-mean closure: downslope flux of fines from phibar
     the paper's exact solutions (left out by SEGREMIX_NO_EXACT)
       segremix_exact_steady_point  point values of the steady state (3.4)
       segremix_exact_init          homogeneous, reverse or normal graded initial state
       segremix_exact_init_cells    the Cole-Hopf solution from any layer averages
       segremix_exact_nterms        Fourier terms an evaluation at time T uses
       segremix_exact_point         phi(z, T) at given heights
       segremix_exact_cells         exact layer averages of phi(., T)
       segremix_exact_chute         plug flow in a semi-infinite chute (section 6)
     (SEGREMIX_NO_ORDER2 leaves out no function: params.order = 2 is then SEGREMIX_ERR_PARAMS.)

   THE EQUATION (any consistent units; index 0 is the base)
       d(phi)/dt + d/dz [ w phi - S phi (1 - phi) - D d(phi)/dz ] = 0,    0 < z < h,
     (with params.kappa > 0 the segregation flux is S phi (1 - phi) (1 - kappa phi))
     with zero total flux at z = 0 and z = h (eq. 2.24 of the paper). phi in [0,1] is the
     small-particle fraction, S >= 0 the segregation velocity (small grains sink), D >= 0 the
     remixing diffusivity, w an optional velocity through the layer faces that a
     sigma-coordinate host supplies (plug flow passes w = NULL). With h = 1, S = S_r,
     D = D_r this is the paper's (5.3); its steady state (3.4) has the length scale
     z0 = D/(S h) (in units of h).

   RUN-TIME KNOBS (segremix_params; bad values give SEGREMIX_ERR_PARAMS)
     field         default               range
     S             (argument)            finite, >= 0     segregation velocity, length/time
     D             (argument)            finite, >= 0     remixing diffusivity, length^2/time
     order         1                     1 or 2           order of the scheme (see THE SCHEME)
     max_substeps  64                    >= 1             sub-steps one call may make
     courant       0.9                   (0, 1]           S tau/dz of a sub-step (order 2: half)
     relax_after   8                     > 0, +Inf ok     S dt/h from which the call sets the
                                                          steady state directly (+Inf: never)
     phi_tol       SEGREMIX_PHI_TOL      finite, >= 0     inputs within phi_tol of [0,1] are
                   (1e-10)                                taken back into it without changing
                                                          the column's mass; beyond it
                                                          SEGREMIX_ERR_PHI
     kappa         0                     [0, 1), finite   asymmetry of the segregation flux
                                                          S phi (1-phi) (1-kappa phi); 0 is
                                                          the paper's symmetric flux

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
     SEGREMIX_NO_VAR          leave out segremix_step_var (face-varying S and D)
     SEGREMIX_NO_DISPATCH     no run-time choice of AVX2 / AVX-512F copies of the sub-step
                              kernel, the lanes' pivots, the sigma remap and the w test
                              (GCC/Clang on x86-64 only): the build's own code, the same
                              bits, slower
                              (SEGREMIX_NO_VECTOR_EXTENSIONS: the same)
     SEGREMIX_KEEP_OPT_LEVEL  with GCC, compile the implementation at the unit's -O level;
                              by default an optimising unit (-O1, -O3, ...; not -Os) builds
                              it at -O2, the level its passes are written for (-O3 ran the
                              step 1.5-1.9x slower, make bench-optlevel): the same bits
     SEGREMIX_ALLOW_FAST_MATH in a -ffast-math unit, build the implementation under the
                              unit's own flags instead of in precise mode (or on a compiler
                              that has no precise mode, instead of the #error): the input
                              checks of segremix_step, segremix_step_ex, segremix_step_columns
                              and segremix_steady_state still hold (bit patterns), those of
                              the exact solutions and host helpers do not; the mass is then
                              kept only to about nz eps per call and pure layers may not
                              stay pure. Without -ffast-math it changes nothing.
     SEGREMIX_EXP, SEGREMIX_LOG, SEGREMIX_LOG1P, SEGREMIX_EXPM1, SEGREMIX_SQRT,
     SEGREMIX_FABS, SEGREMIX_CEIL, SEGREMIX_COS
                              replacements for the libm functions used
     SEGREMIX_SIN, SEGREMIX_ERFC
                              the same, used by the exact solutions only
   A program linked with -ffast-math also turns on flush-to-zero at start-up (crtfastmath):
   the processor then reads subnormal numbers as 0, which no header can undo. Only inputs
   below DBL_MIN (h/nz, S, dt of 1e-308 and less) notice: such a call may then return
   SEGREMIX_ERR_PARAMS, or mix the column, where a precise build steps it.

   THE SCHEME (docs/scheme.md has the reasons and the tests)
     The column has nz uniform layers of thickness dz = h/nz. One call to segremix_step:
     1. Remap (only when w is given): the host's intermediate layers, of thickness
        dz + dt (w[k+1] - w[k]), are averaged exactly onto the uniform layers (the
        conservative remap of piecewise-constant data; any dt, bounded, O(nz)).
     2. Regime. With n = ceil(S dt / (courant dz)) the sub-steps needed:
        - equilibrium: if S dt/h >= relax_after the column is set to the exact cell
          averages of the steady state (3.4) with its own mean (with kappa > 0: that
          of the asymmetric flux): every initial state has then relaxed to within
          e^{-8 pi} (diffusive decay) or has finished segregating (D = 0 needs at most
          2h/S). With kappa > 0 the slowest wave, a coarse grain rising through fines,
          has speed S (1 - kappa), and the times grow with it: relax_after of about
          8/(1 - kappa) keeps the same margin (it is not changed automatically);
        - coarse grid: else if n > max_substeps, m = ceil(n/max_substeps) and the column
          is averaged exactly onto nc uniform layers: nc = nz/f for the smallest f from m
          to 2m that divides nz, so that every coarse layer is a union of whole layers
          (else nc = nz/m rounded down; one layer fewer while the count still rounds above
          the cap). It is stepped there with at most max_substeps sub-steps and remapped
          back as a conservative limited linear reconstruction (monotonized-central slopes,
          second-order one-sided slopes in the two end layers, slopes scaled down where
          two edges would cross): bounded, no new extrema, monotone data stay monotone.
          Where the remixing length is below a quarter layer (D <= S dz/4, D = 0 among
          them), a front the coarse grid smeared (one or two coarse layers strictly between
          two near-flat neighbours) comes back as the step of a shock between those two
          values, at the height that keeps its mass, instead of a ramp over the layer.
          Averaging that reconstruction gives the coarse values back, so on aligned layers
          the coarse state survives from call to call and the error on the column is the
          coarse grid's own plus one O(dz_c^2) reconstruction (not O(dz_c) as a
          piecewise-constant copy would give). Doubling nz keeps the grid stepped or makes it
          finer where nz itself has whole layers (2f divides 2 nz); where it has none (nz/m
          layers), 2 nz's whole layers can be coarser, by less than 2x (S = h = 1, dt = 4,
          order 1: nz = 25 steps 12 layers, nz = 50 steps 10; of all nz <= 1500, dt from
          1e-3 to 7.9, 5.7 % of the pairs, at worst 71 -> 36 layers).
          Order 2 keeps its own sub-steps there only where its grid (half the layers of
          order 1, courant/2) resolves the remixing length, S dz_c <= D (S dz_c <= 2 D
          on a grid of 24 layers or more), and its sub-step stays second order
          (D tau lambda_1 <= 0.25, step 4); otherwise the call makes
          order-1 sub-steps at the full courant, on the column itself when
          ceil(S dt/(courant dz)) <= max_substeps, else on order 1's coarse grid: there
          order 1 on a grid twice as fine is the more accurate (docs/stability.md, the
          map of L1 against the host Courant number S dt nz/h: docs/fig/cap_map.svg);
        - if even two layers would need more than max_substeps (a tiny courant), courant
          rises to its default (0.9; 0.45 at order 2) and, if that is not enough, the call
          takes the equilibrium;
        - explicit: otherwise n sub-steps of tau = dt/n on the column itself.
        The work of one call is therefore capped at max_substeps sub-steps (of the call's
        order; on nz layers at most, fewer when coarse) plus O(nz): the remaps, the
        reconstruction and the plan's divisor search (at most m + 1 trials). As a multiple
        of an ordinary call (one sub-step, the same order) the worst case is max_substeps
        times, plus O(nz); measured (make cap-map, nz = 50 .. 800, max_substeps = 64) the
        most expensive call is the explicit one at the cap, about 27x an ordinary call at
        order 1 and 45-65x at order 2 (110-165x an ordinary order-1 call); a coarse call
        costs less, the equilibrium 1.2-2x (make bench, target T3: within 3x).
        S == 0 and D == 0 do nothing but the remap; h == 0, dt == 0 or nz == 1 nothing but
        take inputs within the tolerance back into [0,1]; layers thinner than DBL_MIN
        (h/nz) are mixed to the column's mean.
     3. Order 1 (the default): each sub-step is an explicit Godunov step of the segregation
        flux f = -S phi (1 - phi) (exact Riemann solution at each interior face, zero flux
        at base and surface; monotone for S tau/dz <= 1), then a backward-Euler (L-stable)
        diffusion step with r = D tau/dz^2 (Lie splitting). The diffusion is solved for the
        face fluxes rather than for phi, by a twisted Thomas sweep whose pivots are built
        once per call, so that mass is conserved however large r is. D == 0 skips it.
        Every update adds to a layer a face flux that leaves its neighbour; both roundings
        of each update are caught (TwoSum) and their total is given back once a call (to
        the largest layer below 1 when positive, then to the smallest layer above 2^20
        times it), so that the mass does not drift: within 1 eps over 1e6 calls
        (make drift). One kernel serves segremix_step and every lane of
        segremix_step_columns, so the two agree bit for bit.
     4. Order 2 (params.order = 2): limited linear reconstruction (MC limiter, flat end
        layers) feeds the same Godunov flux; sub-steps use courant/2 (the bound for the
        reconstruction). Which sub-step is taken depends on r and nz only, so a column and
        its mirror image are treated alike:
        - D == 0 (r == 0): Heun's method (SSP-RK2), bounded;
        - r <= 1e-3 (weak diffusion): Heun's method, then one backward-Euler diffusion
          step; the splitting error is of the size of r, and there is no fallback to decide;
        - D tau lambda_1 > 0.25, lambda_1 = (2 - 2 cos(pi/nz))/dz^2 the column's lowest
          diffusion mode (about D tau/h^2 > 0.025): the sub-step is long against the
          column's own diffusion time and ARS(2,2,2) would amplify its stiff modes by a
          negative factor, so the call is first order (step 3) from the start;
        - otherwise the IMEX Runge-Kutta scheme ARS(2,2,2): explicit segregation, L-stable
          implicit diffusion, unsplit, so the discrete steady state carries no time-step
          error. A sub-step whose result would leave [0,1] (its negative explicit weight, at
          sharp fronts) is redone at first order.
        About 4x the cost of order 1 per call and the more accurate per unit of run time
        (docs/validation.md: 1.2e-5 against 4.2e-4 in 1 ms per column, homogeneous case,
        D_r = 0.1, t = 1); order 1 stays the default as the cheapest call.
     5. Bound: round-off a few ulps outside [0,1] is put back by moving the excess to the
        neighbouring layers, never by deleting it. (The remap of step 1 is a one-pass upwind
        form when no face moves by more than a layer, the same exact averages.)
     Every call conserves sum(phi) (or sum(thickness*phi) with w) to round-off, keeps
     0 <= phi <= 1 without clipping mass away, keeps a pure phase (phi == 0 or 1) pure bit
     for bit, and commutes with the symmetry phi -> 1 - phi, z -> h - z, w -> -w (for
     kappa = 0: the asymmetric flux has no such symmetry).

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
    SEGREMIX_ERR_PARAMS = -5, /* S, D negative or not finite; bad order, max_substeps, courant, relax_after, phi_tol, kappa */
    SEGREMIX_ERR_PHI = -6,    /* phi NaN, Inf, or outside [0,1] by more than params.phi_tol (SEGREMIX_PHI_TOL where there are no params) */
    SEGREMIX_ERR_W = -7,      /* w not finite, or an intermediate layer thickness <= 0 */
    SEGREMIX_ERR_WORK = -8,   /* workspace smaller than segremix_work_size(nz), or not aligned for double */
    SEGREMIX_ERR_ALIAS = -9   /* phi, w and work overlap */
};

/* How a call advanced the column (segremix_stats.regime). */
enum {
    SEGREMIX_REGIME_EXPLICIT = 0,    /* all sub-steps done (or nothing to do) */
    SEGREMIX_REGIME_COARSE = 1,      /* too stiff for max_substeps: stepped on a coarser grid */
    SEGREMIX_REGIME_EQUILIBRIUM = 2  /* set to the steady state (3.4) with the column's own mean
                                        (that of the flux of params.kappa when kappa > 0) */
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
                  > 0, may be +Inf to never do so (default 8)
     phi_tol      how far outside [0,1] an input phi may lie (finite, >= 0; default
                  SEGREMIX_PHI_TOL = 1e-10). Values within it are taken back into [0,1]
                  without changing the column's mass: the excess is moved to the
                  neighbouring layers, as the bound at the end of a call does (the mass
                  changes only when the column's mean itself lies outside [0,1]). A host
                  whose transport overshoots (MUSCL with a loose limiter, WENO, a centred
                  scheme) sets it to its overshoot, 1e-8 .. 1e-4. Beyond it:
                  SEGREMIX_ERR_PHI. Honoured by segremix_step, segremix_step_ex,
                  segremix_step_columns and segremix_column_equilibrium.
     kappa        asymmetry of the segregation flux, 0 <= kappa < 1 (default 0): the flux
                  becomes S f(phi), f = phi (1 - phi) (1 - kappa phi), so that a few fines
                  percolate through many coarse grains faster than a few coarse grains rise
                  through many fines (Gajjar & Gray 2014, JFM 757; van der Vaart et al.
                  2015, PRL 114; docs/validation.md). 0 is the paper's phi (1 - phi), bit
                  for bit. The Godunov flux uses the maximum of f at
                  phi* = 1/((1 + kappa) + sqrt(1 - kappa + kappa^2)) in place of 1/2; the
                  largest |f'| is still 1 (at phi = 0), so the sub-step counts do not
                  change. The equilibrium regime (and segremix_column_equilibrium) sets the
                  steady state of this flux, phi_z = -(S/D) f(phi): G(phi(z)) = c - z/z0,
                  G(phi) = ln phi - ln(1-phi)/(1-kappa) + kappa ln(1-kappa phi)/(1-kappa),
                  c fixed by the column's mean, as exact layer averages. The mirror
                  symmetry phi -> 1 - phi, z -> h - z holds for kappa = 0 only. Honoured by
                  segremix_step, segremix_step_ex, segremix_step_columns,
                  segremix_column_equilibrium and segremix_mean_flux (whose closure then
                  integrates this steady state). */
typedef struct segremix_params {
    double S;
    double D;
    int order;
    int max_substeps;
    double courant;
    double relax_after;
    double phi_tol;
    double kappa;
} segremix_params;

/* What one call did (optional output of segremix_step_ex). */
typedef struct segremix_stats {
    int substeps;   /* segregation sub-steps performed */
    int regime;     /* SEGREMIX_REGIME_* */
    int coarsen;    /* the grid was coarsened by this factor (1: not at all; nz: equilibrium):
                       nz/nc for nc coarse layers of whole layers, else ceil(n/max_substeps).
                       An order-2 call that took order-1 sub-steps (see THE SCHEME) reports
                       those, and their grid */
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
                     layer, phi[nz-1] the surface layer. Values within p->phi_tol
                     outside [0,1] are accepted and taken back into [0,1] with the
                     column's mass kept (the excess moved to the neighbours).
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

#ifndef SEGREMIX_NO_VAR
/* segremix_step_var: segremix_step with a segregation velocity and a diffusivity that vary
   through the depth, given at the layer faces (a shear-rate dependent S and D, say:
   segremix_profile_shear gives the shape of the shear rate). The segregation flux through
   face k is S_k f(phi) (the Godunov expression of segremix_step times the face's S), the
   diffusive flux D_k (phi_k - phi_{k-1})/dz, both zero at the walls.
     p       [in]      parameters as for segremix_step; p->S, p->D stand for a NULL array
     nz, h, dt, phi, w, work   as for segremix_step (work: segremix_work_size(nz) bytes)
     S_face  [in, optional] NULL (p->S everywhere) or nz+1 face values of the segregation
                       velocity (units of S): S_face[k] between layers k-1 and k; faces 0
                       and nz are walls, their values ignored; each other finite, >= 0
     D_face  [in, optional] the same for the diffusivity (units of D)
   Returns as segremix_step; SEGREMIX_ERR_PARAMS also for a face value NaN, Inf or < 0,
   SEGREMIX_ERR_ALIAS when S_face or D_face overlaps phi or work; on every error nothing
   is written.
   Remarks. Every guarantee of segremix_step holds (mass to round-off, 0 <= phi <= 1, pure
   phases kept, stable for any dt, at most max_substeps sub-steps plus O(nz), bad input a
   code) except the mirror symmetry (only for kappa = 0 and mirrored faces). The planner
   sees the largest face values: the sub-steps obey tau max(S_k)/dz <= courant, and the
   equilibrium regime starts at max(S_k) dt/h >= relax_after. It sets the variable-
   coefficient steady state phi_z = -(S/D)(z) f(phi) with S/D constant on each layer (the
   mean of its faces' S over the mean of their D), as exact layer averages; an interior
   face with S = D = 0 closes the column there, and each part keeps its own mass. A face
   with D = 0 and S > 0 lets fines sink through it and none rise, so at rest the regions
   between such faces are filled from the base: pure fines below the region that holds the
   front, pure coarse grains above it, and that region at the steady state of its own mass
   with those faces as its walls (D = 0 everywhere: the sharp state). The coarse-grid
   regime interpolates the face values linearly onto its faces; where an interior face is
   closed, each part is stepped instead as a column of its own depth (its own regime), so
   a closed face stays closed in every regime. The diffusion is a general tridiagonal in
   flux form (one Thomas sweep), so with uniform faces the result equals segremix_step's to
   round-off, not bit for bit. Cost: that of segremix_step plus one pass over the faces
   (make bench-kappa gives the ratio).
   Left out by SEGREMIX_NO_VAR. Thread-safe with distinct phi and work. */
SEGREMIX_DEF int segremix_step_var(const segremix_params *p, int nz, double h, double dt,
                                   double *phi, const double *w, const double *S_face,
                                   const double *D_face, void *work);
#endif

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
/* The paper's exact solutions, for initialising and checking a column. All of them live on
   a column of unit depth: z is the height as a fraction of the depth h (0 base, 1 surface),
   z0 = D/(S h) the remixing length (eq. 3.5) and T = S t / h the time in units of the
   segregation time h/S. With the paper's S_r, D_r (h = 1): z0 = D_r/S_r, T = S_r t.
   Every array has index 0 at the base. Every function validates all its input before it
   writes anything, so on error the output is untouched. All are thread-safe (no state).

   segremix_exact_steady_point: point values of the steady state (3.4), in the logistic
   form phi_s(z) = 1/(1 + exp((z - c)/z0)) with c = phim + z0 [ln(1 - e^{-phim/z0})
   - ln(1 - e^{-(1-phim)/z0})] (ERRATA), evaluated so that nothing overflows for any z0.
     z0    [in]  D/(S h), in [0, +Inf]; 0: the shock at z = phim (phi = 1 below, 0 at and
                 above), +Inf: phi = phim
     phim  [in]  column mean in [0,1] (within SEGREMIX_PHI_TOL)
     n     [in]  number of points, >= 1
     z     [in]  n heights in [0,1] (fraction of the depth)
     phi   [out] n values phi_s(z[i])
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE (n < 1), SEGREMIX_ERR_PARAMS
   (z0 < 0 or NaN), SEGREMIX_ERR_PHI (phim bad), SEGREMIX_ERR_DEPTH (a z outside [0,1]).
   The exact layer averages are segremix_steady_state. */
SEGREMIX_DEF int segremix_exact_steady_point(double z0, double phim, int n, const double *z,
                                             double *phi);

/* Initial states of the paper's time-dependent solutions (section 5). */
enum {
    SEGREMIX_EXACT_HOMOGENEOUS = 0, /* phi0 = par = phim everywhere, (5.41); A_n (5.46) */
    SEGREMIX_EXACT_REVERSE = 1,     /* phi0 = 1 below z = par = z_r, 0 above, (5.49); (5.57) */
    SEGREMIX_EXACT_NORMAL = 2,      /* phi0 = 0 below z = par = z_r, 1 above, (5.58); (5.63) */
    SEGREMIX_EXACT_CELLS = 3        /* any piecewise-constant phi0 given as layer averages */
};

/* A time-dependent exact solution: the Cole-Hopf series (5.35)-(5.40) for z0 > 0, the
   characteristic (shock and fan) solutions for z0 = 0. Filled by segremix_exact_init or
   segremix_exact_init_cells; read-only afterwards (one may be shared between threads).
   The fields are documented for the curious; set them through the init functions only. */
typedef struct segremix_exact {
    int kind;           /* SEGREMIX_EXACT_* */
    double par;         /* phim (HOMOGENEOUS) or z_r (REVERSE, NORMAL); unused for CELLS */
    double z0;          /* D/(S h) */
    double phim;        /* depth mean of the initial state (that of the final steady state) */
    double log_chi1;    /* ln chi0(zeta0) = (1/z0) int_0^1 (1/2 - phi0) dz, eq. (5.20) */
    double log_scale;   /* K: the Fourier coefficients A_n are used as a_n = A_n e^{-K} */
    int nterms;         /* CELLS: number of stored a_n; 0 for the closed forms (any n) */
    const double *coef; /* CELLS: a_1..a_nterms in coef[0..nterms-1] (caller's storage) */
} segremix_exact;

/* Smallest z0 > 0 accepted for the closed-form initial states. They are evaluated in
   log-scaled form, by the image (erfc) form of the Dirichlet heat kernel while z0 T <= 0.1
   and by the Fourier series (5.39)-(5.40) after, so nothing overflows and the residual of
   Burgers' equation (5.7) stays below 1e-6 down to z0 = 1e-5 (tests/test_exact.c). Below
   it nothing has been verified and the functions refuse; use z0 = 0 (the D = 0 solution),
   which is within 3 z0 |ln z0| in L1 of it (measured at T = 0.5: 2.8 z0 for homogeneous
   and reverse graded starts, 1.1 z0 |ln z0| for normal grading). */
#define SEGREMIX_EXACT_Z0_MIN 1e-5

/* Smallest z0 accepted by segremix_exact_init_cells, whose coefficients exist only as a
   Fourier series: its terms are of size max chi0 = e^{K} while the sum, where the profile
   is steep, may be e^{-1/(2 z0)} times smaller, so rounding grows like e^{1/z0} eps. At
   z0 = 0.02 the measured error is below 1e-8 for T >= 1e-3 (4e-5 at z0 = 0.01, useless at
   0.005). */
#define SEGREMIX_EXACT_CELLS_Z0_MIN 0.02

/* Most Fourier terms one evaluation may use. The series needs about
   sqrt(40/(pi^2 z0 T)) terms for its 1e-16 truncation target (see segremix_exact_nterms),
   so this bounds T from below: z0 T >= 4e-9. */
#define SEGREMIX_EXACT_MAX_TERMS 100000

/* segremix_exact_init: one of the paper's three initial states.
     s     [out] the solution
     kind  [in]  SEGREMIX_EXACT_HOMOGENEOUS, _REVERSE or _NORMAL
     par   [in]  phim in [0,1] (HOMOGENEOUS) or z_r in [0,1] (REVERSE, NORMAL)
     z0    [in]  D/(S h): 0 (the D = 0 solutions: the three shocks (5.47)-(5.48); the steady
                 shock z = z_r; the fan and shocks (5.64)-(5.66) with the time ranges of
                 ERRATA item 4) or in [SEGREMIX_EXACT_Z0_MIN, 1e6] (Cole-Hopf)
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_PARAMS (bad kind or z0; z_r outside
   [0,1]) or SEGREMIX_ERR_PHI (phim outside [0,1]); s is untouched on error. O(1). */
SEGREMIX_DEF int segremix_exact_init(segremix_exact *s, int kind, double par, double z0);

/* segremix_exact_init_cells: the Cole-Hopf solution from any initial state given as nc layer
   averages (piecewise constant). chi0 (5.12) is then piecewise exponential and every B_n
   (5.33) is integrated exactly, cell by cell, with (5.44); A_n = B_n - C_n (5.34).
     s      [out] the solution (keeps a pointer to coef)
     z0     [in]  D/(S h) in [SEGREMIX_EXACT_CELLS_Z0_MIN, 1e6]
     nc     [in]  layers of the initial state, >= 1
     phi0   [in]  nc layer averages in [0,1] (within SEGREMIX_PHI_TOL), phi0[0] the base
     nterms [in]  Fourier terms to compute, >= 1 (segremix_exact_nterms(z0, T) tells how
                  many an evaluation at time T needs)
     coef   [out] nterms scaled coefficients; must stay alive and unchanged while s is used
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE, SEGREMIX_ERR_PARAMS (z0) or
   SEGREMIX_ERR_PHI; s and coef untouched on error. Cost O(nc nterms). */
SEGREMIX_DEF int segremix_exact_init_cells(segremix_exact *s, double z0, int nc,
                                           const double *phi0, int nterms, double *coef);

/* segremix_exact_nterms: the number N of Fourier terms an evaluation at time T uses: the
   smallest N whose truncation error, bounded with |a_n| <= 4 by sum_{n>N} 4 (1 + n pi z0)
   exp(-n^2 pi^2 z0 T), is below 1e-16 of the coefficient scale e^{K - T/(4 z0)} (the same
   scale as the rounding error). 0 when z0 = 0 or T = +Inf (no series), -1 when more than
   SEGREMIX_EXACT_MAX_TERMS would be needed (T too small) or the arguments are bad. */
SEGREMIX_DEF int segremix_exact_nterms(double z0, double T);

/* segremix_exact_point: phi(z, T) at n heights.
     s    [in]  an initialised solution
     T    [in]  S t / h >= 0, or +Inf (the steady state with the same mean)
     n    [in]  number of points, >= 1
     z    [in]  n heights in [0,1]
     phi  [out] n values
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE, SEGREMIX_ERR_DEPTH (a z outside
   [0,1]), SEGREMIX_ERR_DT (T < 0 or NaN, or T > 0 so small that more than
   SEGREMIX_EXACT_MAX_TERMS terms, or more than a CELLS solution stores, would be needed),
   SEGREMIX_ERR_PARAMS (s not initialised). T == 0 returns the initial state itself
   (closed forms; for CELLS only if the stored terms suffice, which they never do exactly).
   Accuracy (z0 > 0), measured in tests/test_exact.c: the image form and the Fourier series
   (with A_n from quadrature of the layer data) agree to 3e-13 wherever both are well
   conditioned (z0 >= 0.05, T from 1e-3 to 3); the residual of Burgers' equation (5.7) and
   of the no-flux condition (5.9) is at the finite-difference floor (< 1e-5, mostly < 1e-7)
   for z0 from 0.5 down to 1e-5. On a shock (z0 = 0) the value above it is returned.
   Cost: about 100 erfc per point (image form, z0 T <= 0.1) or O(N) terms with
   N = segremix_exact_nterms(z0, T) (Fourier form, at most a few dozen there). */
SEGREMIX_DEF int segremix_exact_point(const segremix_exact *s, double T, int n, const double *z,
                                      double *phi);

/* segremix_exact_cells: the exact averages of phi(., T) over nz uniform layers of the unit
   column: from int_a^b phi dz = (b - a)/2 - z0 ln(omega(b)/omega(a)) (ERRATA) for z0 > 0,
   from the piecewise-linear primitive for z0 = 0. Their mean equals the initial mean to
   round-off. Arguments and returns as segremix_exact_point (phi gets nz layer values);
   T = +Inf gives segremix_steady_state. Cost O(nz N). */
SEGREMIX_DEF int segremix_exact_cells(const segremix_exact *s, double T, int nz, double *phi);

/* segremix_exact_chute: plug flow in a semi-infinite chute (section 6), the paper's
   non-dimensional variables (depth 1; S = S_r, D = D_r, downstream speed u0). The column
   now at x > 0 entered at time t_s = t - x/u0 when x < u0 t, and has then evolved for
   x/u0; the columns with x >= u0 t were in the chute at t = 0 and have evolved for t. The
   inflow and the initial fill are both of the given kind, (6.10), and for HOMOGENEOUS the
   inflow mean may vary as phim(t_s) = par + amp sin(freq t_s), (6.11) (amp = 0.1,
   freq = 10); amp and freq are ignored for the graded kinds.
     kind        [in] SEGREMIX_EXACT_HOMOGENEOUS, _REVERSE or _NORMAL
     par         [in] phim or z_r of the initial fill (and of the inflow when amp = 0)
     amp, freq   [in] inflow modulation (HOMOGENEOUS only); phim(t_s) must stay in [0,1]
     S, D        [in] S_r > 0 and D_r >= 0 (D/S = 0 or in [SEGREMIX_EXACT_Z0_MIN, 1e6])
     u0          [in] plug speed > 0
     x, t        [in] position >= 0 and time >= 0
     n, z, phi   [in], [in], [out] as in segremix_exact_point
   Returns as segremix_exact_init and segremix_exact_point. */
SEGREMIX_DEF int segremix_exact_chute(int kind, double par, double amp, double freq, double S,
                                      double D, double u0, double x, double t, int n,
                                      const double *z, double *phi);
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

/* segremix_profile_shear: the shear rate d(u/ubar)/d(zeta) of a velocity-profile shape at
   the nz+1 layer faces zeta = k/nz, in units of ubar/h: PLUG 0, LINEAR 2(1-alpha), BAGNOLD
   (5/2) sqrt(1 - zeta) (0 at the surface). For a segregation velocity and diffusivity
   proportional to the shear rate (Trewhela, Ancey & Gray 2021; see docs/validation.md),
   S_face[k] = S0 g[k] and D_face[k] = D0 g[k] are the arrays of segremix_step_var.
   [in]  kind, alpha  as for segremix_profile_layers
   [in]  nz     number of layers, >= 1
   [out] g      nz+1 values, g[k] at the face between layers k-1 and k (g[0] the base)
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE (nz < 1) or
   SEGREMIX_ERR_PARAMS (unknown kind, alpha not in [0,1]). */
SEGREMIX_DEF int segremix_profile_shear(int kind, double alpha, int nz, double *g);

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
   (z0 = +inf when S = 0: uniform). Use it to initialise a settled flow. With
   p->kappa > 0 it is the steady state of the asymmetric flux (the exact layer averages
   of G(phi(z)) = c - z/z0, see params.kappa), the same as a stiff call's equilibrium.
   [in]     p    parameters (S, D, phi_tol and kappa used), h >= 0 the depth (units of S, D)
   [in,out] phi  nz concentrations, within p->phi_tol of [0,1]; untouched when h == 0
                 or nz == 1
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL, SEGREMIX_ERR_SIZE, SEGREMIX_ERR_PARAMS (bad S,
   D, phi_tol or kappa), SEGREMIX_ERR_DEPTH (h < 0 or not finite), SEGREMIX_ERR_PHI (phi not
   finite or beyond phi_tol); phi is untouched on error. */
SEGREMIX_DEF int segremix_column_equilibrium(const segremix_params *p, int nz, double h, double *phi);
/* segremix_mean_flux: the finite-Peclet closure for hosts that carry only the depth mean
   phibar of the small-particle fraction (no sigma layers). It assumes the column is at
   its steady state (3.4) with mean phibar and z0 = D/(S h), and returns
       F  = int_0^1 phi_eq(zeta) u(zeta)/ubar dzeta,
       dF = dF/dphibar at fixed h  (= int u phi(1-phi) / (ubar int phi(1-phi))),
   so that the depth-integrated downslope flux of fines is h ubar F and dF ubar its wave
   speed. F moves from Gray & Kokelaar's complete segregation (D = 0: fines in the bottom
   phibar of the depth; LINEAR gives F = phibar - (1-alpha) phibar (1-phibar)) to plain
   advection F = phibar (S = 0 or z0 -> +Inf). F depends on h only through z0.
   [in]  p        S, D and kappa are used (S, D in any consistent units with h); with
                  kappa > 0 phi_eq is the steady state of the asymmetric flux (params.kappa,
                  the same as segremix_column_equilibrium's); other fields ignored
   [in]  h        depth, >= 0 (h == 0 gives z0 = +Inf when D > 0)
   [in]  phibar   depth mean in [0,1] (within SEGREMIX_PHI_TOL, taken as 0 or 1)
   [in]  profile  SEGREMIX_PROFILE_PLUG, _LINEAR or _BAGNOLD (the shapes above)
   [in]  alpha    LINEAR only: u(0)/ubar in [0,1]; ignored otherwise
   [out] F        the flux factor, in [0,1]; 0 at phibar = 0, 1 at phibar = 1
   [out, optional] dF  dF/dphibar (NULL: not wanted); finite also at phibar = 0 and 1
   Returns SEGREMIX_OK, SEGREMIX_ERR_NULL (p or F), SEGREMIX_ERR_PARAMS (S or D negative
   or not finite, kappa outside [0,1) or not finite, unknown profile, alpha outside [0,1] for
   LINEAR), SEGREMIX_ERR_DEPTH
   (h < 0 or not finite) or SEGREMIX_ERR_PHI (phibar NaN or outside [0,1]); F and dF are
   untouched on error. Exact cases: PLUG (F = phibar, dF = 1), S = 0, D = 0 (F = int_0^phibar
   u/ubar, dF = u(phibar)/ubar), phibar = 0 and 1.
   Method: where the logistic layer lies 28 z0 inside the column and z0 <= 1/56, Sommerfeld's
   expansion (exact for LINEAR: F = G(c) + (pi^2/3)(1-alpha) z0^2, dF = g(c), G = int_0 g,
   c the centre of (3.4); five terms for BAGNOLD). Elsewhere BAGNOLD needs only the
   (1-zeta)^{3/2} parts, in one variable: for z0 >= 0.1 one Gauss-Jacobi rule for that weight
   over the column (8 to 32 nodes); below, where c >= 4.5 z0, the complete Fermi-Dirac
   integrals F_{1/2}, F_{3/2} of (1 - c)/z0 (tabulated polynomials) less a short series for
   their part below the base; else the part above c in closed form (tabulated the same way)
   and the part below by a composite 12-point Gauss-Legendre rule in x = |zeta - c|/z0.
   LINEAR with z0 < 1 in closed form (that of kappa below, at kappa = 0) where its rounding
   bound allows, and otherwise the composite rule on each side of c (at most 96 nodes). No
   iteration.
   kappa > 0 (kappa == 0 takes the path above unchanged): where the layer lies well inside
   the column (the logit of phi beyond +-36 at base and surface, z0/(1 - kappa) <=
   (1 - phibar)/28), Sommerfeld's series about phibar itself, whose moments follow from the
   steady state's closed-form cumulants (LINEAR: F = G(phibar) + (pi^2/3)(1-alpha) z0^2/(1 -
   kappa), dF = g(phibar); BAGNOLD: to z0^14 at most). Elsewhere the centre has a closed form in the
   logit x of phi (omk e^{x_base} = expm1(omk phibar/z0)/(1 - e^{-(1-phibar)/z0}), omk =
   1 - kappa, x_base - x_surface = (1 - kappa phibar)/z0), and the same panels run in |x| on
   each side of phi = 1/2 with the nodes' zeta from G(x) (one log a node), below it also
   around x = -ln(1 - kappa) where 1 - phi turns to its tail; LINEAR, wherever the layer
   lies, for z0 < 1: closed form in dilogarithms, except where its terms would cancel (kappa
   near 1 in columns of nearly pure fines), which the panels take. Where the column is short
   in x (L = (1 - kappa phibar)/z0 <= 1 for LINEAR, <= 10 for BAGNOLD: z0 from about 0.1 up)
   one rule spans it, with no split at the centre (LINEAR: Gauss-Legendre, 6 to 40 nodes;
   BAGNOLD: the Gauss-Jacobi rule of kappa = 0 in the logit, 8 to 32 nodes). D = 0, S = 0
   and phibar = 0, 1 do not depend on kappa except dF at phibar = 1 (z0/(1 - kappa) in place
   of z0).
   Accuracy (tests/test_meanflux.c, against independent long-double adaptive quadratures,
   z0 = 1e-7 .. 1e5 at 6 a decade x 22 phibar from 0 to 1, plus the limits): max error in F
   2.4e-15 (LINEAR), 3.9e-14 (BAGNOLD); in dF 7.4e-14 (LINEAR), 8.4e-13 (BAGNOLD); with
   kappa (a second reference, quadrature in zeta with Newton per point; kappa 1e-8, 0.3, 0.6,
   0.89, 0.99, 0.9999) at most 5.4e-15 (LINEAR) and 3.8e-13 (BAGNOLD) in F, 2.4e-13 and
   3.1e-12 in dF (make check-meanflux).
   Cost (`make bench-meanflux`, gcc -O2, the least of five runs on a Zen 3 core; means over
   phibar and bands of z0, and the dearest single call of a grid; docs/integration.md
   section 10): PLUG 8 ns; LINEAR 16-180 ns, at most 190 ns a call (z0 ~ 1); BAGNOLD 29-164
   ns, 272 ns at most (z0 ~ 0.06, c within 4.5 z0 of the base: the panels below it).
   kappa > 0: LINEAR 43-195 ns, at most 230-240 ns; BAGNOLD 85-212 ns where z0 < 1e-3 and
   kappa <= 0.9 (the series), about 220 ns from z0 = 1 up (the Gauss-Jacobi rule, which
   serves (1 - kappa phibar)/z0 <= 10), 330-450 ns on average from 0.03 to 1 and 590-960 ns
   from 1e-3 to 0.03, up to 1.3 us a call (the split panels: a log1p a node for its
   position, more panels below the centre when kappa > 0.63), over the 300 ns aimed for.
   Thread-safe (pure function). */
SEGREMIX_DEF int segremix_mean_flux(const segremix_params *p, double h, double phibar, int profile,
                                    double alpha, double *F, double *dF);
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
   vectorise; the blocks run the very functions segremix_step runs on one column (one
   source, instantiated for both widths), and the implementation forms no fused
   multiply-add, so results are bit for bit those of segremix_step on every input, with
   any compiler flags and whichever instruction set is chosen at run time (checked by the
   fuzzer tests/fuzz/fuzz_columns.c). Columns that need other treatment (equilibrium,
   coarse grid, order 2) are stepped one by one with segremix_step's own code.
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
#include <float.h>

/* -ffast-math (or -ffinite-math-only, -Ofast) lets the compiler delete NaN tests, assume no
   signed zeros and reassociate the compensated sums that keep the mass to round-off. In
   such a translation unit the implementation compiles itself in precise floating-point
   mode, from here to its last line, and restores the unit's own mode after it:
     GCC >= 4.4   #pragma GCC optimize("no-fast-math", "fp-contract=off")   (push/pop)
     Clang >= 11  #pragma float_control(precise, on, push) and clang fp contract(off)
   (Clang on an FMA target still fuses a*b+c, as its -ffp-contract=fast is a code-generator
   setting no pragma reaches: results are then equal to round-off, not bit for bit, to a
   precise build's.) Tested with GCC 12 and Clang 14 (C and C++, tests/fastmath_host.c).
   Any other compiler stops with #error. SEGREMIX_ALLOW_FAST_MATH skips the precise mode
   and builds the implementation under the unit's flags: the input checks of the core
   entry points still hold (bit patterns), the mass only to about nz eps a call. The
   declarations are fine in any unit. */
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#if defined(SEGREMIX_ALLOW_FAST_MATH)
/* the user's choice: the unit's own floating-point flags */
#elif defined(__clang__) && \
    ((defined(__apple_build_version__) && __clang_major__ >= 13) || \
     (!defined(__apple_build_version__) && __clang_major__ >= 11))
#define SEGREMIX__PRECISE_BEGIN \
    _Pragma("float_control(precise, on, push)") _Pragma("clang fp contract(off)")
#define SEGREMIX__PRECISE_END _Pragma("float_control(pop)")
#elif defined(__GNUC__) && !defined(__clang__) && !defined(__INTEL_COMPILER) && \
    (__GNUC__ > 4 || (__GNUC__ == 4 && __GNUC_MINOR__ >= 4))
#define SEGREMIX__PRECISE_BEGIN \
    _Pragma("GCC push_options") _Pragma("GCC optimize(\"no-fast-math\", \"fp-contract=off\")")
#define SEGREMIX__PRECISE_END _Pragma("GCC pop_options")
#else
#error "segremix: this compiler cannot compile the SEGREMIX_IMPLEMENTATION unit in precise floating-point mode under -ffast-math (mass conservation relies on IEEE rounding): build that unit without it, or define SEGREMIX_ALLOW_FAST_MATH to build anyway"
#endif
#endif
/* (left defined after the implementation, so that tests/fastmath_host.c can probe them) */
#ifdef SEGREMIX__PRECISE_BEGIN
SEGREMIX__PRECISE_BEGIN
#endif
/* no fused multiply-add in the implementation, whatever the unit's flags (GCC's
   -ffp-contract=fast in GNU modes, Clang's default contraction inside expressions):
   otherwise an FMA target would round differently from a plain one */
#if defined(__clang__) && \
    ((defined(__apple_build_version__) && __clang_major__ >= 13) || \
     (!defined(__apple_build_version__) && __clang_major__ >= 11))
#define SEGREMIX__NO_CONTRACT 1
#pragma float_control(push)
#pragma clang fp contract(off)
#elif defined(__GNUC__) && !defined(__clang__) && !defined(__INTEL_COMPILER)
#define SEGREMIX__NO_CONTRACT 1
#pragma GCC push_options
#pragma GCC optimize("fp-contract=off")
#if defined(__OPTIMIZE__) && !defined(__OPTIMIZE_SIZE__) && !defined(SEGREMIX_KEEP_OPT_LEVEL)
/* The kernel's passes are written for -O2's vectoriser (fixed-count inner loops over
   blocks of layers). -O3 re-plans them (unroll-and-jam fuses a pass's outer loop into its
   inner one, and more): gcc 12 -O3 -march=native ran segremix_step 1.5-1.9x slower than
   -O2 on a znver3 machine (nz = 20 and 100, side by side: make bench-optlevel). So an
   optimising GCC build compiles the implementation at -O2 (the same bits: no
   floating-point option depends on the level). SEGREMIX_KEEP_OPT_LEVEL keeps the unit's. */
#pragma GCC optimize("O2")
#endif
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
#define SEGREMIX__SQRT_LIBM 1 /* the library's own: segremix__mf_bag12 may use sqrtpd */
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

#if defined(__cplusplus) && (defined(__GNUC__) || defined(__clang__))
#define SEGREMIX__RESTRICT __restrict__
#elif defined(__cplusplus) && defined(_MSC_VER)
#define SEGREMIX__RESTRICT __restrict
#elif defined(__STDC_VERSION__) && __STDC_VERSION__ >= 199901L
#define SEGREMIX__RESTRICT restrict
#else
#define SEGREMIX__RESTRICT
#endif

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
    p.phi_tol = SEGREMIX_PHI_TOL;
    p.kappa = 0.0;
    return p;
}

/* Workspace of one column: SEGREMIX__NARR arrays of segremix__arr(nz) doubles (values,
   faces, pivots, caught roundings, remap and coarse-grid arrays; order 2 adds its stages).
   The kernel's cell passes go in blocks of SEGREMIX__B layers, so arrays hold nz rounded
   up to a block, and a value array starts SEGREMIX__B doubles in (its guard layer). */
#define SEGREMIX__B 4
#ifdef SEGREMIX_NO_ORDER2
#define SEGREMIX__NARR 9
#else
#define SEGREMIX__NARR 19
#endif

/* layers rounded up to whole blocks */
static int segremix__padded(int nz) { return (nz + SEGREMIX__B - 1) / SEGREMIX__B * SEGREMIX__B; }
static size_t segremix__arr(int nz) { return (size_t)segremix__padded(nz) + 2 * SEGREMIX__B; }

SEGREMIX_DEF size_t segremix_work_size(int nz)
{
    size_t n;
    if (nz < 1 || nz > INT_MAX - 2 * SEGREMIX__B) return 0;
    n = segremix__arr(nz);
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
    case SEGREMIX_ERR_PARAMS: return "a parameter (S, D, order, max_substeps, courant, relax_after, phi_tol, kappa) is out of range";
    case SEGREMIX_ERR_PHI: return "phi holds NaN or Inf, or lies outside [0,1] by more than the tolerance (params.phi_tol, SEGREMIX_PHI_TOL)";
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

/* The steady state is non-increasing in z, but where neighbouring layers differ by less
   than their round-off (huge z0, or deep in a pure region) the closed form can leave a
   rise of a few ulps. Pool adjacent violators: a layer above its lower neighbour is
   averaged with the run of equal values below it (and further runs while needed), which
   keeps the sum to round-off. The violations are ulp-sized, so the runs are short. */
static void segremix__nonincreasing(int n, double *x)
{
    int k, j;
    for (k = 1; k < n; k++) {
        if (x[k] > x[k - 1]) {
            int lo = k - 1;
            double s = 0.0, m;
            while (lo > 0 && x[lo - 1] == x[lo]) lo--;
            for (j = lo; j <= k; j++) s += x[j];
            m = s / (double)(k - lo + 1);
            while (lo > 0 && x[lo - 1] < m) {
                int lo2 = lo - 1;
                while (lo2 > 0 && x[lo2 - 1] == x[lo2]) lo2--;
                for (j = lo2; j < lo; j++) s += x[j];
                lo = lo2;
                m = s / (double)(k - lo + 1);
            }
            for (j = lo; j <= k; j++) x[j] = m;
        }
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
        segremix__nonincreasing(nz, phi);
    }
}

/* ---- the steady state of the asymmetric flux f = phi (1 - phi) (1 - kappa phi) ----
   phi_z = -f(phi)/z0 on the unit column (z0 = D/(S h)), so G(phi(z)) = c - z/z0 with
       G(phi) = ln phi - ln(1 - phi)/(1 - kappa) + kappa ln(1 - kappa phi)/(1 - kappa)
   (1/f in partial fractions), and G = H + K with
       H(phi) = [ln(1 - kappa phi) - ln(1 - phi)]/(1 - kappa),   dH = phi dG,
       K(phi) = ln phi - ln(1 - kappa phi),                     dK = (1 - phi) dG,
   so that the exact layer average between faces a (below) and b is
       phi = (H_a - H_b)/(G_a - G_b),  1 - phi = (K_a - K_b)/(G_a - G_b),  G_a - G_b = dz/z0.
   Everything is computed from the logit x = ln(phi/(1 - phi)): ln phi = -softplus(-x),
   1 - kappa phi = (1 - kappa) + kappa (1 - phi) (no cancellation), H = ln(1 + (1 - kappa)
   e^x)/(1 - kappa) (as ln(r/q) it was a difference of two logs divided by 1 - kappa: all of
   H lost for kappa within 1e-15 of 1, where the fuzzer found the steady state of a column
   of mean 0.126 returned as zeros), and dG/dx = 1/(1 - kappa phi) lies in [1, 1/(1 - kappa)],
   G convex in x: Newton in x converges from any start. */
typedef struct segremix__kst {
    double G, H, K, phi, q, r, s, x; /* q = 1 - phi, r = 1 - kappa phi, s = omk e^x/(1 + omk e^x) */
} segremix__kst;

static void segremix__k_eval(double x, double kappa, segremix__kst *e)
{
    double omk = 1.0 - kappa, lp = -segremix__softplus(-x), ex = SEGREMIX_EXP(x);
    double q = 1.0 / (1.0 + ex), r = omk + kappa * q, lr = SEGREMIX_LOG(r), oe = omk * ex;
    e->x = x;
    e->phi = 1.0 / (1.0 + SEGREMIX_EXP(-x));
    e->q = q;
    e->r = r;
    /* ln(1 + omk e^x); past omk e^x = 1e300 (e^x may be +Inf) ln(omk) + x */
    e->H = (oe <= 1e300 ? SEGREMIX_LOG1P(oe) : SEGREMIX_LOG(omk) + x) / omk;
    e->s = oe <= 1e300 ? oe / (1.0 + oe) : 1.0;
    e->K = lp - lr;
    e->G = e->H + e->K;
}

/* H_a - H_b and K_a - K_b for x_a >= x_b (a the lower face), without the cancellation of
   a difference of values when the two faces are close (a nearly uniform column: the
   values are O(1), their differences O(dz/z0)). With t = x_a - x_b (exact rounding):
       ln(phi_a/phi_b) = log1p(q_a expm1(t)),   ln(q_a/q_b) = -log1p(phi_b expm1(t)),
       ln(r_a/r_b) = log1p(kappa phi_a q_b expm1(-t)/r_b)   (phi_a - phi_b = -phi_a q_b expm1(-t)),
   so dK = ln(phi_a/phi_b) - ln(r_a/r_b) is a sum of two terms >= 0, and with
   u = (1 - kappa) e^x, dH (1 - kappa) = ln((1 + u_a)/(1 + u_b)) = log1p(s_b expm1(t)),
   s = u/(1 + u): one term >= 0 (it was the difference ln(r_a/r_b) - ln(q_a/q_b), whose two
   terms agree to a factor kappa: no digit left as kappa -> 1). Far apart (t > 30) the
   values' own differences are as good. Both results >= 0. */
static void segremix__k_diff(const segremix__kst *a, const segremix__kst *b, double kappa,
                             double *dH, double *dK)
{
    double t = a->x - b->x;
    if (t > 30.0) {
        *dH = a->H - b->H;
        *dK = a->K - b->K;
    } else if (t > 0.0) {
        double e = SEGREMIX_EXPM1(t), lr = SEGREMIX_LOG1P(kappa * a->phi * b->q * SEGREMIX_EXPM1(-t) / b->r);
        *dK = SEGREMIX_LOG1P(a->q * e) - lr;
        *dH = SEGREMIX_LOG1P(b->s * e) / (1.0 - kappa);
    } else {
        *dH = *dK = 0.0;
    }
    *dH = segremix__max(0.0, *dH);
    *dK = segremix__max(0.0, *dK);
}

/* x with G(x) = u, from the guess x (any finite value) */
static void segremix__k_solve_x(double u, double x, double kappa, segremix__kst *e)
{
    int it;
    for (it = 0; it < 100; it++) {
        double dx;
        segremix__k_eval(x, kappa, e);
        dx = (e->G - u) * ((1.0 - kappa) + kappa * (1.0 - e->phi));
        x -= dx;
        if (!(SEGREMIX_FABS(dx) > 1e-15 * (1.0 + SEGREMIX_FABS(x)))) break;
    }
    segremix__k_eval(x, kappa, e);
}

/* a guess for G(x) = u from the two asymptotes G ~ x (x -> -Inf) and
   G ~ (x + kappa ln(1 - kappa))/(1 - kappa) (x -> +Inf) */
static double segremix__k_guess(double u, double kappa)
{
    return u <= 0.0 ? u : (1.0 - kappa) * u - kappa * SEGREMIX_LOG(1.0 - kappa);
}

/* The steady state for 0 < kappa < 1 on nz layers of a unit column with mean phim in (0,1)
   and 0 < z0 (dz/z0 <= 1e15, z0 <= 1e15: the callers take the limits). c is the root of
   R(c) = (1 - phim) dH - phim dK, dH = H(base) - H(top), dK = K(base) - K(top), with
   G(base) = c, G(top) = c - 1/z0 (so dH + dK = 1/z0 and R = 0 is dH = phim/z0, written
   so that the differences are taken accurately); dR/dc = phi(base) - phi(top) > 0, and
   since phi(top) <= phim <= phi(base), c lies in [G(phim), G(phim) + 1/z0]: Newton kept
   inside that bracket (bisection when a step leaves it). */
static void segremix__steady_kappa(int nz, double z0, double kappa, double phim, double *phi)
{
    segremix__kst eb, et, ea;
    double iz = 1.0 / z0, lo, hi, c, d = 1.0 / ((double)nz * z0);
    int it, k;
    segremix__k_eval(SEGREMIX_LOG(phim) - SEGREMIX_LOG1P(-phim), kappa, &ea);
    lo = ea.G;
    hi = ea.G + iz;
    c = lo + phim * iz; /* the sharp limit: the front at z = phim */
    eb.x = segremix__k_guess(c, kappa);
    et.x = segremix__k_guess(c - iz, kappa);
    for (it = 0; it < 200; it++) {
        double R, dR, cn, dH, dK;
        segremix__k_solve_x(c, eb.x, kappa, &eb);
        segremix__k_solve_x(c - iz, et.x, kappa, &et);
        segremix__k_diff(&eb, &et, kappa, &dH, &dK);
        R = (1.0 - phim) * dH - phim * dK;
        if (R > 0.0) hi = c; else lo = c;
        dR = eb.phi - et.phi;
        cn = dR > 0.0 ? c - R / dR : 0.5 * (lo + hi);
        if (!(cn > lo && cn < hi)) cn = 0.5 * (lo + hi);
        if (cn == c || hi - lo <= 4e-16 * (SEGREMIX_FABS(lo) + SEGREMIX_FABS(hi)) || R == 0.0) break;
        c = cn;
    }
    /* faces from the base up, each Newton warm-started from the face below */
    ea = eb;
    for (k = 0; k < nz; k++) {
        double dH, dK;
        segremix__kst e2;
        segremix__k_solve_x(c - (double)(k + 1) * d, ea.x - d * (1.0 - kappa * ea.phi), kappa, &e2);
        segremix__k_diff(&ea, &e2, kappa, &dH, &dK);
        /* the smaller of phi and 1 - phi from its own difference: pure regions come out
           pure; both differences >= 0, so the average lies in [0,1] */
        if (dH + dK <= 0.0) phi[k] = ea.phi;
        else if (dH <= dK) phi[k] = dH / (dH + dK);
        else phi[k] = 1.0 - dK / (dH + dK);
        phi[k] = segremix__min(1.0, segremix__max(0.0, phi[k]));
        ea = e2;
    }
    segremix__nonincreasing(nz, phi);
}

/* The steady state of the flux of kappa (segremix__steady at kappa == 0, bit for bit). A
   column of mean phim has phi <= nz phim in every layer, where the flux's factor 1 - kappa phi
   is 1 to within kappa nz phim: at nz phim <= 1e-20 kappa's steady state is kappa = 0's to
   double precision, and takes it (the solve above lost the mean from phim ~ 1e-73 down, by
   1e-9 relative at 1e-81 and all of it at 1e-265: found by tests/fuzz/fuzz_meanflux.c). */
static void segremix__steady_k(int nz, double z0, double kappa, double phim, double *phi)
{
    double dz = 1.0 / (double)nz;
    if (kappa == 0.0 || phim <= 0.0 || phim * (double)nz <= 1e-20 || phim >= 1.0 || z0 <= 0.0 ||
        dz / z0 > 1e15 || !segremix__finite(z0) || z0 > 1e15) {
        segremix__steady(nz, z0, phim, phi); /* the limits do not depend on kappa */
        return;
    }
    segremix__steady_kappa(nz, z0, kappa, phim, phi);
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

/* ---- bounds, checks, remap ---- */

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
    int k = 0;
    uint64_t acc = 0, K = SEGREMIX__TOP(lim);
    if (s == 1) {
        /* blocks of a fixed length, so that the loop vectorises even at -O2 */
        uint64_t a[SEGREMIX__B] = {0};
        int j;
        for (; k + SEGREMIX__B <= n; k += SEGREMIX__B)
            for (j = 0; j < SEGREMIX__B; j++) {
                uint64_t u;
                memcpy(&u, x + k + j, sizeof u);
                a[j] |= u | (u + K);
            }
        for (j = 0; j < SEGREMIX__B; j++) acc |= a[j];
        for (; k < n; k++) { uint64_t u = segremix__bits(x[k]); acc |= u | (u + K); }
    } else
        for (k = 0; k < n; k++) {
            uint64_t u = segremix__bits(x[(ptrdiff_t)k * s]);
            acc |= u | (u + K);
        }
    return (int)(acc >> 63);
}

/* anything outside [+0, 1]: a negative value (-0 included, which the bound makes +0) */
static int segremix__outside(int n, const double *phi, ptrdiff_t s)
{
    return segremix__above(n, phi, s, 0x3ff0000000000000ull);
}

/* Put round-off excursions outside [0,1] back, moving the excess to a neighbour rather
   than deleting it, so that the column's mass is not changed by the bound. */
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

/* A column taken in at stride s (the input's bound comes after, segremix__take_in). */
static void segremix__load(int nz, const double *SEGREMIX__RESTRICT src, ptrdiff_t s,
                           double *SEGREMIX__RESTRICT x)
{
    int k;
    if (s == 1)
        memcpy(x, src, (size_t)nz * sizeof(double));
    else
        for (k = 0; k < nz; k++) x[k] = src[(ptrdiff_t)k * s];
}

/* segremix__load (stride 1) and then segremix__take_in, in one pass: the copy in blocks of
   a fixed length with segremix__outside's bit test (it vectorises at -O2) */
static void segremix__load_in(int nz, const double *SEGREMIX__RESTRICT src,
                              double *SEGREMIX__RESTRICT x)
{
    uint64_t a[SEGREMIX__B] = {0}, acc = 0, K = SEGREMIX__TOP(0x3ff0000000000000ull);
    int k = 0, j;
    for (; k + SEGREMIX__B <= nz; k += SEGREMIX__B)
        for (j = 0; j < SEGREMIX__B; j++) {
            uint64_t u = segremix__bits(src[k + j]);
            x[k + j] = src[k + j];
            a[j] |= u | (u + K);
        }
    for (j = 0; j < SEGREMIX__B; j++) acc |= a[j];
    for (; k < nz; k++) {
        uint64_t u = segremix__bits(src[k]);
        x[k] = src[k];
        acc |= u | (u + K);
    }
    if (acc >> 63) segremix__bound_carry(nz, x, 1);
}

/* Inputs within phi_tol outside [0,1] taken back into it, the excess moved to the
   neighbours (the column's mass kept unless its mean lies outside [0,1]); the usual case,
   nothing outside, is one integer pass. */
static void segremix__take_in(int nz, double *x, ptrdiff_t s)
{
    if (segremix__outside(nz, x, s)) segremix__bound_carry(nz, x, s);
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

/* Monotonized-central slope (per layer) from the two differences a (below), b (above):
   the central difference, limited to twice the smaller one-sided one; 0 at an extremum. */
static double segremix__mc_slope(double a, double b)
{
    double c = 0.5 * (a + b), m;
    if (a * b <= 0.0) return 0.0;
    m = 2.0 * segremix__min(SEGREMIX_FABS(a), SEGREMIX_FABS(b));
    m = segremix__min(m, SEGREMIX_FABS(c));
    return a > 0.0 ? m : -m;
}

/* Slope of an end layer: the one-sided second-order difference e (per layer) limited as
   the monotonized-central one, to the sign of the difference b towards the interior and
   to 2|b|, and so that the wall edge u - e/2 stays in [0,1]. The surface layer is the
   same seen from above (z -> h - z): its slope is minus the result for its own u and the
   differences taken downwards. */
static double segremix__end_slope(double u, double e, double b)
{
    if (e * b <= 0.0) return 0.0;
    e = b > 0.0 ? segremix__min(e, 2.0 * b) : segremix__max(e, 2.0 * b);
    return e > 0.0 ? segremix__min(e, 2.0 * u) : segremix__max(e, -2.0 * (1.0 - u));
}

/* Conservative remap of nc uniform coarse layers vc back onto nz uniform layers, as a
   limited linear reconstruction instead of piecewise-constant data: minmod slopes inside,
   second-order one-sided slopes in the two end layers (segremix__end_slope). Lengths are
   in fine layers, coarse faces j nz/nc: where each coarse layer is a union of whole fine
   layers (nc divides nz) every offset is an exact half-integer, so uniform data come out
   uniform bit for bit and a mirrored column gives the mirrored values to round-off. The
   fine averages of the reconstruction lie between its edge values, which lie in [0,1]
   and between the neighbouring coarse values: bounded, no new extrema, monotone data
   stay monotone. sl: nc doubles of scratch. O(nz + nc). */
/* A sharp front on the coarse grid: a run of one or two coarse layers, each strictly between
   its neighbours, between two near-plateaus (a layer within 1/20 of the run's jump of its
   outer neighbour, or at a wall; a fan or a resolved logistic has outer differences of about
   half the jump and more). Where the remixing length is below a quarter of a fine layer, such
   a run is a front the coarse grid has smeared, which the linear reconstruction would spread
   as a ramp over the layer. segremix__front: -1 if a..a+n-1 is no such run, else how far
   its plateaus are from flat (the larger outer difference over the jump, below 1/20). */
static double segremix__front(int nc, const double *vc, int a, int n)
{
    int b = a + n - 1, k, ok;
    double lo, hi, j, dl, dh;
    if (a < 1 || b + 1 >= nc) return -1.0;
    lo = vc[a - 1];
    hi = vc[b + 1];
    j = SEGREMIX_FABS(hi - lo);
    dl = a - 1 == 0 ? 0.0 : SEGREMIX_FABS(vc[a - 2] - lo);
    dh = b + 1 == nc - 1 ? 0.0 : SEGREMIX_FABS(vc[b + 2] - hi);
    /* a jump of 1e-3 at least, and strictly between by a margin (1e-9 of the jump plus
       1e-11), so that no decision rests on a difference of round-off, which is not the
       same in a column and its mirror image (tails of 1e-30 near 0 are exact 1s near 1;
       after many sub-steps the two differ by up to about 1e-12): a decision could flip
       only where a difference lies within round-off of a threshold */
    ok = j >= 1e-3 && dl <= 0.05 * j && dh <= 0.05 * j;
    for (k = a; k <= b; k++) {
        double m = 1e-9 * j + 1e-11, u = vc[k] - vc[k - 1], w = vc[k + 1] - vc[k];
        ok = ok && ((u > m && w > m) || (u < -m && w < -m));
        ok = ok && SEGREMIX_FABS(lo - vc[k]) > m && SEGREMIX_FABS(vc[k] - hi) > m &&
             (lo - vc[k]) * (vc[k] - hi) > 0.0;
    }
    return ok ? segremix__max(dl, dh) / j : -1.0;
}

/* The fronts given back as steps: the run's fine layers get the step from the lower plateau
   value to the upper one at the height that keeps the run's mass (the layer averages of an
   exact shock), the two plateau layers their own value, flat. A run is taken only where
   every other candidate run that overlaps it or its plateaus is longer or has less flat
   plateaus, so the choice does not depend on the direction of the scan (mirror-symmetric);
   bounded and monotone (plateau, step, plateau, between the values of the plateaus); mass
   kept to round-off. Only where each coarse layer is q whole fine layers; vb holds the
   linear remap, overwritten on the runs. */
static void segremix__remap_fronts(int nc, const double *vc, int nz, double *vb)
{
    int q = nz / nc, a, n, k;
    if (nc < 3 || q * nc != nz) return;
    for (a = 1; a + 1 < nc; a++)
        for (n = 1; n <= 2; n++) {
            int b = a + n - 1, a2, n2, clash = 0;
            double lo, hi, M = 0.0, th, sc = segremix__front(nc, vc, a, n);
            if (sc < 0.0) continue;
            for (a2 = a - 3; a2 <= b + 3 && !clash; a2++)
                for (n2 = 1; n2 <= 2 && !clash; n2++) {
                    int b2 = a2 + n2 - 1;
                    double sc2;
                    if (a2 == a && n2 == n) continue;
                    sc2 = segremix__front(nc, vc, a2, n2);
                    /* a run's layers must not be another's layers or plateaus: of two such
                       runs the shorter is taken, of two as long the one with the flatter
                       plateaus (neither within 1e-9) */
                    clash = sc2 >= 0.0 && (n2 < n || (n2 == n && sc2 <= sc + 1e-9)) &&
                            ((a <= b2 + 1 && a2 - 1 <= b) || (a2 <= b + 1 && a - 1 <= b2));
                }
            if (clash) continue;
            lo = vc[a - 1];
            hi = vc[b + 1];
            for (k = a; k <= b; k++) M += vc[k];
            th = (double)q * (M - (double)n * hi) / (lo - hi); /* fine layers of lo from a */
            th = segremix__min((double)(q * n), segremix__max(0.0, th));
            for (k = (a - 1) * q; k < a * q; k++) vb[k] = lo;
            for (k = (b + 1) * q; k < (b + 2) * q; k++) vb[k] = hi;
            for (k = a * q; k < (b + 1) * q; k++) {
                double z = (double)(k - a * q), f = segremix__min(1.0, segremix__max(0.0, th - z));
                vb[k] = f >= 1.0 ? lo : f <= 0.0 ? hi : hi + f * (lo - hi);
            }
        }
}

static void segremix__remap_linear(int nc, const double *vc, int nz, double *sl, double *vb)
{
    double q = (double)nz / (double)nc;
    int j, k, i = 0;
    if (nc == 1) {
        for (k = 0; k < nz; k++) vb[k] = vc[0];
        return;
    }
    for (j = 1; j + 1 < nc; j++) sl[j] = segremix__mc_slope(vc[j] - vc[j - 1], vc[j + 1] - vc[j]);
    if (nc >= 3) {
        sl[0] = segremix__end_slope(vc[0], 0.5 * ((4.0 * vc[1] - 3.0 * vc[0]) - vc[2]), vc[1] - vc[0]);
        sl[nc - 1] = -segremix__end_slope(vc[nc - 1],
                                          0.5 * ((4.0 * vc[nc - 2] - 3.0 * vc[nc - 1]) - vc[nc - 3]),
                                          vc[nc - 2] - vc[nc - 1]);
    } else {
        sl[0] = segremix__end_slope(vc[0], vc[1] - vc[0], vc[1] - vc[0]);
        sl[1] = -segremix__end_slope(vc[1], vc[0] - vc[1], vc[0] - vc[1]);
    }
    /* the two edges that meet at a face must not cross (then the fine values are monotone
       wherever the coarse ones are): where their half-slopes together exceed the jump,
       both slopes are scaled down, each by the smaller factor of its two faces. The
       factors go in vb, which is written only afterwards. */
    for (j = 0; j + 1 < nc; j++) {
        double d = vc[j + 1] - vc[j], t = 0.5 * (sl[j] + sl[j + 1]);
        vb[j] = SEGREMIX_FABS(t) > SEGREMIX_FABS(d) ? SEGREMIX_FABS(d) / SEGREMIX_FABS(t) : 1.0;
    }
    for (j = 0; j < nc; j++) {
        double f = segremix__min(j > 0 ? vb[j - 1] : 1.0, j + 1 < nc ? vb[j] : 1.0);
        sl[j] = f < 1.0 ? sl[j] * f / q : sl[j] / q; /* per fine layer */
    }
    for (k = 0; k < nz; k++) {
        double lo = (double)k, hi = (double)(k + 1), best = -1.0, ref, acc = 0.0;
        int jm = i;
        while (i < nc - 1 && (double)(i + 1) * q <= lo) i++;
        for (j = i; j < nc && (double)j * q < hi; j++) {
            double fl = (double)j * q, fh = j + 1 < nc ? (double)(j + 1) * q : (double)nz;
            double ov = segremix__min(fh, hi) - segremix__max(fl, lo);
            if (ov > best) { best = ov; jm = j; }
        }
        ref = vc[jm];
        for (j = i; j < nc && (double)j * q < hi; j++) {
            double fl = (double)j * q, fh = j + 1 < nc ? (double)(j + 1) * q : (double)nz;
            double a = segremix__max(fl, lo), b = segremix__min(fh, hi), ov = b - a;
            double off = 0.5 * ((a + b) - (fl + fh)); /* mid of the overlap - centre */
            acc += ov * ((vc[j] - ref) + sl[j] * off);
        }
        vb[k] = ref + acc;
    }
}

/* Faces k (h/n) of n uniform layers of [0, h]. */
static void segremix__faces(int n, double h, double *f)
{
    int k;
    double d = h / (double)n;
    for (k = 0; k <= n; k++) f[k] = (double)k * d;
}

/* Forced inlining, for the bodies instantiated more than once (per width W, per
   instruction set); and run-time dispatch: where GCC or Clang target x86-64, the bodies
   are also compiled for AVX2 (and the lanes for AVX-512F) and chosen by a CPU check
   (no state kept). No fused multiply-add is formed (the fp-contract pragmas above), so
   every instruction set gives the bits of the plain code. */
#if defined(__GNUC__) || defined(__clang__)
#define SEGREMIX__INLINE static inline __attribute__((always_inline))
#else
#define SEGREMIX__INLINE static
#endif
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && \
    !defined(SEGREMIX_NO_VECTOR_EXTENSIONS) && !defined(SEGREMIX_NO_DISPATCH)
#define SEGREMIX__DISPATCH 1
#endif

/* The host's sigma remap of one column: src (nz values, as given) on the intermediate
   layers of segremix_step's w, averaged onto the uniform layers in x and brought into
   [0,1] there (segremix__take_in's bound: its test made in the same pass).
   When no face moves by more than a layer (|dt w_k| <= dz, the usual case) each uniform
   layer overlaps only its own intermediate layer and the two neighbours, and the exact
   average is the upwind form
       x_k + a_k (x_{k-1} - x_k) + b_{k+1} (x_{k+1} - x_k),
   a_k = max(dt w_k, 0)/dz, b_k = max(-dt w_k, 0)/dz, a convex combination (the own
   overlap dz - a_k dz - b_{k+1} dz is >= 0 when every thickness is > 0): one pass, no
   branch, vectorised, uniform data kept bit for bit (the test |dt w_k| <= dz in the same
   pass: where it fails, x is written again). Otherwise the general remap above.
   tmp: nz+1 doubles, fa: nz+1 doubles; src and x distinct. */
SEGREMIX__INLINE void segremix__sigma_k(int nz, double dz, double dt, const double *w,
                                        ptrdiff_t ws, const double *SEGREMIX__RESTRICT src,
                                        double *SEGREMIX__RESTRICT x,
                                        double *SEGREMIX__RESTRICT tmp, double *fa)
{
    int k, j, far = 0;
    double id = 1.0 / dz;
    uint64_t out = 0, K = SEGREMIX__TOP(0x3ff0000000000000ull);
    if (nz == 1) {
        x[0] = src[0];
        segremix__take_in(1, x, 1);
        return;
    }
    tmp[0] = 0.0;
    tmp[nz] = 0.0;
    {
        /* one pass: the face displacements d_k = dt w_k (kept for the general remap), the
           test |d_k| <= dz, the two-neighbour update and the bound test of its result (as
           segremix__take_in's), in blocks of a fixed length so that it vectorises at -O2 */
        double c0 = src[0], cl = src[nz - 1], d1 = dt * w[ws], dl = dt * w[(ptrdiff_t)(nz - 1) * ws];
        uint64_t a[SEGREMIX__B] = {0}, fr[SEGREMIX__B] = {0}, KD = SEGREMIX__TOP(segremix__bits(dz));
        /* the two end layers: a_0 = 0 and b_nz = 0 (walls) */
        x[0] = c0 + (0.0 * (c0 - c0) + segremix__max(-d1, 0.0) * id * (src[1] - c0));
        x[nz - 1] = cl + (segremix__max(dl, 0.0) * id * (src[nz - 2] - cl) + 0.0 * (cl - cl));
        tmp[1] = d1;
        tmp[nz - 1] = dl;
        for (k = 1; k + SEGREMIX__B <= nz - 1; k += SEGREMIX__B)
            for (j = 0; j < SEGREMIX__B; j++) {
                int i = k + j;
                double c = src[i], cb = src[i - 1], ct = src[i + 1];
                double db = dt * w[(ptrdiff_t)i * ws], du = dt * w[(ptrdiff_t)(i + 1) * ws];
                double ab = segremix__max(db, 0.0) * id, bt = segremix__max(-du, 0.0) * id, v;
                uint64_t u;
                tmp[i] = db;
                v = c + (ab * (cb - c) + bt * (ct - c));
                x[i] = v;
                u = segremix__bits(v);
                a[j] |= u | (u + K);
                fr[j] |= (segremix__bits(db) & 0x7fffffffffffffffull) + KD;
            }
        for (; k < nz - 1; k++) {
            double c = src[k], cb = src[k - 1], ct = src[k + 1];
            double db = dt * w[(ptrdiff_t)k * ws], du = dt * w[(ptrdiff_t)(k + 1) * ws];
            double ab = segremix__max(db, 0.0) * id, bt = segremix__max(-du, 0.0) * id;
            tmp[k] = db;
            x[k] = c + (ab * (cb - c) + bt * (ct - c));
            far |= !(SEGREMIX_FABS(db) <= dz);
            out |= segremix__bits(x[k]) | (segremix__bits(x[k]) + K);
        }
        far |= !(SEGREMIX_FABS(dl) <= dz);
        for (j = 0; j < SEGREMIX__B; j++) {
            out |= a[j];
            far |= (int)(fr[j] >> 63);
        }
        out |= segremix__bits(x[0]) | (segremix__bits(x[0]) + K);
        out |= segremix__bits(x[nz - 1]) | (segremix__bits(x[nz - 1]) + K);
    }
    if (!far) {
        if (out >> 63) segremix__bound_carry(nz, x, 1);
        return;
    }
    segremix__load(nz, src, 1, x);
    for (k = 0; k < nz; k++) fa[k] = (double)k * dz + (k ? tmp[k] : 0.0);
    fa[nz] = (double)nz * dz;
    segremix__remap(nz, fa, x, nz, dz, tmp);
    memcpy(x, tmp, (size_t)nz * sizeof(double));
    segremix__take_in(nz, x, 1);
}

#define SEGREMIX__SIGMA_ARGS int nz, double dz, double dt, const double *w, ptrdiff_t ws, \
    const double *SEGREMIX__RESTRICT src, double *SEGREMIX__RESTRICT x,                  \
    double *SEGREMIX__RESTRICT tmp, double *fa
#ifdef SEGREMIX__DISPATCH
__attribute__((target("avx2"))) static void segremix__sigma_avx2(SEGREMIX__SIGMA_ARGS)
{
    segremix__sigma_k(nz, dz, dt, w, ws, src, x, tmp, fa);
}
#endif
static void segremix__sigma(SEGREMIX__SIGMA_ARGS)
{
#ifdef SEGREMIX__DISPATCH
    if (__builtin_cpu_supports("avx2")) {
        segremix__sigma_avx2(nz, dz, dt, w, ws, src, x, tmp, fa);
        return;
    }
#endif
    segremix__sigma_k(nz, dz, dt, w, ws, src, x, tmp, fa);
}

/* Nonzero when any of n values at stride s is NaN, Inf or outside [0,1] by more than
   tol. The usual case (all in [+0, 1 + tol]) is one integer pass; only otherwise (a
   negative value, even -0 or -1e-12) the exact test runs. */
static int segremix__bad_phi(int n, const double *phi, ptrdiff_t s, double tol)
{
    int k;
    if (!segremix__above(n, phi, s, segremix__bits(1.0 + tol))) return 0;
    for (k = 0; k < n; k++) {
        double v = phi[(ptrdiff_t)k * s];
        if (!segremix__finite(v) || v < -tol || v > 1.0 + tol) return 1;
    }
    return 0;
}

/* Nonzero when w (nz+1 faces at stride s) is bad for a column of depth h: an interior
   face not finite, or an intermediate layer thickness dz + dt (w_{k+1} - w_k) not > 0.
   The one thickness test of every entry point. */
SEGREMIX__INLINE int segremix__bad_w_k(int nz, double h, double dt, const double *w, ptrdiff_t s)
{
    int k, bad = 0;
    double dz = h / (double)nz, wb = 0.0;
    /* one branch-free pass: the bits of each interior face (Inf and NaN have the top
       exponent), and the thickness dz + dt (w_{k+1} - w_k) of every layer below it */
    uint64_t acc = 0;
    k = 1;
    if (s == 1 && nz > SEGREMIX__B + 1) {
        /* contiguous faces: the same tests in blocks of a fixed length, the thickness on its
           bits (t > 0 exactly when bits(t) - 1 < bits(+Inf): NaN, -0 and negatives wrap
           above) and counted only where it counts (h > 0), both into one accumulator so
           that the pass vectorises even at -O2 and keeps it in registers */
        uint64_t K = SEGREMIX__TOP(0x7fefffffffffffffull);
        const uint64_t on = h > 0.0 ? ~(uint64_t)0 : 0;
        int j;
        wb = w[1];
        acc = (segremix__bits(wb) & 0x7ff0000000000000ull) + 0x0010000000000000ull;
        bad = !(dz + dt * (wb - 0.0) > 0.0);
        for (k = 2; k + SEGREMIX__B <= nz; k += SEGREMIX__B)
            for (j = 0; j < SEGREMIX__B; j++) {
                double wt = w[k + j];
                uint64_t t = segremix__bits(dz + dt * (wt - w[k + j - 1])) - 1u;
                acc |= ((segremix__bits(wt) & 0x7ff0000000000000ull) + 0x0010000000000000ull) |
                       ((t | (t + K)) & on);
            }
        wb = w[k - 1];
    }
    for (; k < nz; k++) {
        double wt = w[(ptrdiff_t)k * s];
        acc |= (segremix__bits(wt) & 0x7ff0000000000000ull) + 0x0010000000000000ull;
        bad |= !(dz + dt * (wt - wb) > 0.0);
        wb = wt;
    }
    if (acc >> 63) return 1;
    bad |= !(dz + dt * (0.0 - wb) > 0.0); /* the top layer */
    return h > 0.0 && nz > 1 && bad;
}

#ifdef SEGREMIX__DISPATCH
__attribute__((target("avx2"))) static int segremix__bad_w_avx2(int nz, double h, double dt,
                                                                const double *w, ptrdiff_t s)
{
    return segremix__bad_w_k(nz, h, dt, w, s);
}
#endif
/* (the same test compiled for AVX2 too, as segremix__sigma) */
static int segremix__bad_w(int nz, double h, double dt, const double *w, ptrdiff_t s)
{
#ifdef SEGREMIX__DISPATCH
    if (__builtin_cpu_supports("avx2")) return segremix__bad_w_avx2(nz, h, dt, w, s);
#endif
    return segremix__bad_w_k(nz, h, dt, w, s);
}

/* The tests of one column (depth, phi, w), shared by segremix_step and the columns. */
static int segremix__check_column(int nz, double h, double dt, const double *phi,
                                  ptrdiff_t ls, const double *w, ptrdiff_t wls, double tol)
{
    if (!segremix__finite(h) || h < 0.0) return SEGREMIX_ERR_DEPTH;
    if (segremix__bad_phi(nz, phi, ls, tol)) return SEGREMIX_ERR_PHI;
    if (w && segremix__bad_w(nz, h, dt, w, wls)) return SEGREMIX_ERR_W;
    return SEGREMIX_OK;
}

static int segremix__overlap(const void *a, size_t na, const void *b, size_t nb)
{
    uintptr_t pa = (uintptr_t)a, pb = (uintptr_t)b;
    if (!a || !b || na == 0 || nb == 0) return 0;
    return pa < pb + nb && pb < pa + na;
}

/* kappa of the asymmetric flux outside [0, 1) or not finite */
static int segremix__bad_kappa(double kappa)
{
    return !segremix__finite(kappa) || !(kappa >= 0.0 && kappa < 1.0);
}

/* The tests of p, shared by every stepping entry point. */
static int segremix__check_params(const segremix_params *p)
{
    if (!segremix__finite(p->S) || p->S < 0.0 || !segremix__finite(p->D) || p->D < 0.0)
        return SEGREMIX_ERR_PARAMS;
#ifdef SEGREMIX_NO_ORDER2
    if (p->order != 1) return SEGREMIX_ERR_PARAMS;
#else
    if (p->order != 1 && p->order != 2) return SEGREMIX_ERR_PARAMS;
#endif
    if (p->max_substeps < 1 || !segremix__finite(p->courant) ||
        !(p->courant > 0.0 && p->courant <= 1.0) || segremix__isnan(p->relax_after) ||
        !(p->relax_after > 0.0) || !segremix__finite(p->phi_tol) || !(p->phi_tol >= 0.0) ||
        segremix__bad_kappa(p->kappa))
        return SEGREMIX_ERR_PARAMS;
    return SEGREMIX_OK;
}

static int segremix__bad_dt(double dt) { return !segremix__finite(dt) || dt < 0.0; }

/* Argument checks of segremix_step; nothing is written. */
static int segremix__check(const segremix_params *p, int nz, double h, double dt,
                           const double *phi, const double *w, const void *work)
{
    size_t nphi, nw, nwork;
    int rc;
    if (!p || !phi || !work) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    rc = segremix__check_params(p);
    if (rc != SEGREMIX_OK) return rc;
    if (!segremix__finite(h) || h < 0.0) return SEGREMIX_ERR_DEPTH;
    if (segremix__bad_dt(dt)) return SEGREMIX_ERR_DT;
    nphi = (size_t)nz * sizeof(double);
    nw = ((size_t)nz + 1) * sizeof(double);
    nwork = segremix_work_size(nz);
    if (nwork == 0) return SEGREMIX_ERR_SIZE;
    /* the workspace is used as doubles: an unaligned one is refused, not misused */
    if ((uintptr_t)work % sizeof(double) != 0) return SEGREMIX_ERR_WORK;
    if (segremix__overlap(phi, nphi, work, nwork) || segremix__overlap(w, nw, work, nwork) ||
        segremix__overlap(phi, nphi, w, nw))
        return SEGREMIX_ERR_ALIAS;
    return segremix__check_column(nz, h, dt, phi, 1, w, 1, p->phi_tol);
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

/* Set phi to the steady state of the flux of kappa with its own mean, mass kept to
   round-off. */
static void segremix__equilibrium(int nz, double z0, double kappa, double *phi, double *tmp)
{
    int k;
    double m = segremix__sum(nz, phi), me, s = 0.0;
    segremix__steady_k(nz, z0, kappa, segremix__min(1.0, segremix__max(0.0, m / (double)nz)), tmp);
    me = segremix__sum(nz, tmp);
    for (k = 0; k < nz; k++) s += tmp[k] * (1.0 - tmp[k]);
    /* the closed form's round-off in the mean, handed to the layers that are not pure */
    if (s > 0.0)
        for (k = 0; k < nz; k++) tmp[k] += (m - me) * (tmp[k] * (1.0 - tmp[k]) / s);
    memcpy(phi, tmp, (size_t)nz * sizeof(double));
}

/* ---- the step ---- */

/* The column kernel. Everything that steps a column is written once, for W columns side
   by side: X[k*W + l] is layer k of lane l, and W = 1 is the one column of segremix_step.
   segremix_step_columns runs the same functions with W = SEGREMIX_LANES, so that each of
   its lanes does exactly the operations segremix_step does, in the same order: the bits
   cannot depend on the entry point or on the vector width (nor on the instruction set,
   since no fused multiply-add is formed: see the fp-contract pragmas at the top).
   Cell passes are flat loops over blocks of SEGREMIX__B layers (B W values, a fixed trip
   count, so that compilers vectorise them even at -O2); the recurrences of the
   tridiagonal solve run along k, W of them at once. Arrays that a cell pass reads hold
   SEGREMIX__B*ceil(nz/B) layers (the padding holds zeros, and is never read back), and a
   value array has one guard layer below layer 0. */
#define SEGREMIX__MAXW 16 /* the widest W instantiated */

/* Godunov flux of g(phi) = phi (phi - 1) (f = S g) at a face with phi a below, b above:
   the minimum of g over [a,b] when a <= b, the larger end value otherwise. Both cases are
   max(g(m1), g(m2)) with m1 = max(a, min(b, 1/2)), m2 = min(b, max(a, 1/2)) (for a <= b
   both are the point of [a,b] nearest 1/2; for a > b they are a and b), written with
   min and max only: no branch and no select, so that the passes vectorise as minpd and
   maxpd, and the formula is mirror-symmetric (a, b) -> (1-b, 1-a) by construction. */
static double segremix__godunov(double a, double b)
{
    double m1 = segremix__max(a, segremix__min(b, 0.5));
    double m2 = segremix__min(b, segremix__max(a, 0.5));
    return segremix__max(m1 * (m1 - 1.0), m2 * (m2 - 1.0));
}

/* The maximum of f(phi) = phi (1 - phi) (1 - kappa phi) on [0,1], the root of
   f' = 1 - 2 (1 + kappa) phi + 3 kappa phi^2 in [0, 1/2], in the form without
   cancellation: phi* = 1/((1 + kappa) + sqrt(1 - kappa + kappa^2)); 1/2 at kappa = 0. */
static double segremix__phistar(double kappa)
{
    return 1.0 / ((1.0 + kappa) + SEGREMIX_SQRT(1.0 - kappa + kappa * kappa));
}

/* The same Godunov flux for the cubic g(phi) = phi (phi - 1) (1 - kappa phi) = -f, ps = phi*:
   f is unimodal on [0,1] (its maximum at ps; the inflection at (1+kappa)/(3 kappa) does
   not matter for the face flux), so the minimum of g over [a,b] is at the point of [a,b]
   nearest ps and, for a > b, the maximum of g over [b,a] at an end. Not mirror-symmetric
   for kappa > 0 (the flux itself is not). */
static double segremix__godunov_k(double a, double b, double kappa, double ps)
{
    double m1 = segremix__max(a, segremix__min(b, ps));
    double m2 = segremix__min(b, segremix__max(a, ps));
    return segremix__max(m1 * (m1 - 1.0) * (1.0 - kappa * m1),
                         m2 * (m2 - 1.0) * (1.0 - kappa * m2));
}

/* Face fluxes G[k] = c g(X[k-1], X[k]) for the segregation pass (CB: c of each lane,
   repeated for a block of layers; kap, ps: kappa and phi* of the flux, the same for every
   lane); G[0] and the faces from nz on are zero (walls, pad). kappa == 0 runs the
   quadratic flux's own loop, so its bits and its speed are those of the symmetric model. */
SEGREMIX__INLINE void segremix__k_flux(const int W, int nz, const double *SEGREMIX__RESTRICT CB,
                                       double kap, double ps,
                                       const double *SEGREMIX__RESTRICT X,
                                       double *SEGREMIX__RESTRICT G)
{
    size_t n = (size_t)segremix__padded(nz) * (size_t)W, i, j, w = (size_t)W;
    if (kap == 0.0)
        for (i = 0; i < n; i += SEGREMIX__B * w) {
            const double *SEGREMIX__RESTRICT xa = X + i - w, *SEGREMIX__RESTRICT xb = X + i;
            double *SEGREMIX__RESTRICT g = G + i;
            for (j = 0; j < SEGREMIX__B * w; j++) g[j] = CB[j] * segremix__godunov(xa[j], xb[j]);
        }
    else
        for (i = 0; i < n; i += SEGREMIX__B * w) {
            const double *SEGREMIX__RESTRICT xa = X + i - w, *SEGREMIX__RESTRICT xb = X + i;
            double *SEGREMIX__RESTRICT g = G + i;
            for (j = 0; j < SEGREMIX__B * w; j++)
                g[j] = CB[j] * segremix__godunov_k(xa[j], xb[j], kap, ps);
        }
    for (i = 0; i < w; i++) G[i] = 0.0;
    for (i = (size_t)nz * w; i < n + w; i++) G[i] = 0.0;
}

/* X[k] += F[k] - F[k+1] on every layer, with both roundings caught (TwoSum): the same
   double F[k] leaves one layer and enters the next, so what a call loses is exactly the
   sum of the caught parts, added up in ERR (per cell: no chain) and given back once a
   call by segremix__k_finish. Values below DBL_MIN are set to 0 (mass below 1e-307), so
   no subnormal is ever computed on. Pad cells have F = 0 and stay 0 with no error. */
SEGREMIX__INLINE void segremix__k_update(const int W, int nz, double *SEGREMIX__RESTRICT X,
                                         const double *SEGREMIX__RESTRICT F,
                                         double *SEGREMIX__RESTRICT ERR)
{
    size_t n = (size_t)segremix__padded(nz) * (size_t)W, i, j, w = (size_t)W;
    for (i = 0; i < n; i += SEGREMIX__B * w) {
        const double *SEGREMIX__RESTRICT fa = F + i, *SEGREMIX__RESTRICT fb = F + i + w;
        double *SEGREMIX__RESTRICT x = X + i, *SEGREMIX__RESTRICT er = ERR + i;
        for (j = 0; j < SEGREMIX__B * w; j++) {
            double a = fa[j], b = -fb[j], xv = x[j];
            double d = a + b, bd = d - a, e1 = (a - (d - bd)) + (b - bd);
            double s = xv + d, bs = s - xv, e2 = (xv - (s - bs)) + (d - bs);
            er[j] += e1 + e2;
            x[j] = SEGREMIX_FABS(s) < DBL_MIN ? 0.0 : s;
        }
    }
}

/* The flux-form backward-Euler diffusion step for r = D tau/dz^2: unknowns
   q_k = r (x_k - x_{k-1}) on the nz-1 interior faces, x_k = b_k + q_{k+1} - q_k, giving
       -q_{k-1} + (2 + 1/r) q_k - q_{k+1} = b_k - b_{k-1},   q_0 = q_nz = 0.
   The matrix does not lose mass information as r grows (it tends to the Dirichlet
   Laplacian), and x is formed from fluxes, so sum(x) = sum(b) to round-off.
   It is symmetric Toeplitz, so it is solved from both ends at once (a twisted
   factorisation meeting at face m = nz/2): two independent recurrences, half the latency
   of one Thomas sweep, and the pivots from the top are those from the bottom, so only
   P = nz-1-m of them are needed: inv[k] = 1/e_k, e_1 = d, e_k = d - 1/e_{k-1}. For
   r <= 2 (d >= 2.5) they have the closed form inv[k] = lam (1 - t^k)/(1 - t^(k+1)),
   lam = 2/(d + sqrt(d^2 - 4)) the fixed point, t = lam^2 <= 1/4 (no cancellation): the
   divides are independent (no chain of them), and once t^k < 1e-17, inv[k] = lam.
   Beyond r = 2 the recurrence, which stops at its fixed point in floating point (the
   rest are copies, the bits the recurrence would give). inv[0] is 1 over the pivot of
   the middle face. (The products of the pivots over the solve's blocks are formed by the
   solve itself, off its critical path: storing them here cost more.) segremix__k_pivots
   (W lanes, lane-major, each lane its own r) is the only source; segremix__pivots is its
   W = 1 instance. */
/* The pivots of W lanes at once (R: the r of each lane; INV lane-major, as the solve
   reads it). The closed form's steps are chosen per lane and block, and its last form gives
   lam exactly once t^k < 1e-17, so lanes that got there early may go on; the recurrence
   reproduces its fixed point, so going on past it is the copy: every lane gets the bits of
   W = 1. Where lanes are on both forms, the recurrence runs first for all of them and the
   closed form then overwrites its own lanes. */
/* the closed form's pivot lam (1 - q)/(1 - x) once x = t^(k+1) < 1e-6, without the divide */
SEGREMIX__INLINE double segremix__piv_poly(double lam, double q, double x)
{
    return lam * (1.0 - q) * (1.0 + x * (1.0 + x));
}

SEGREMIX__INLINE void segremix__k_pivots(const int W, int nz, const double *R, double *INV)
{
    const size_t w = (size_t)W;
    int m = nz / 2, P = nz - 1 - m, k, j, l, nclosed = 0;
    double id[SEGREMIX__MAXW], d[SEGREMIX__MAXW], lam[SEGREMIX__MAXW], t[SEGREMIX__MAXW];
    double t4[SEGREMIX__MAXW], pw[4][SEGREMIX__MAXW];
    int closed[SEGREMIX__MAXW];
#define SEGREMIX__A(A, k) (A)[(size_t)(k) * w + (size_t)l]
    for (l = 0; l < W; l++) {
        id[l] = 1.0 / R[l];
        d[l] = 2.0 + id[l];
        closed[l] = id[l] >= 0.5;
        nclosed += closed[l];
    }
    if (P >= 1)
        for (l = 0; l < W; l++) SEGREMIX__A(INV, 1) = 1.0 / d[l];
    if (nclosed < W) /* the recurrence (r > 2) */
        for (k = 2; k <= P; k++) {
            int moved = 0;
            for (l = 0; l < W; l++) {
                SEGREMIX__A(INV, k) = 1.0 / (d[l] - SEGREMIX__A(INV, k - 1));
                moved |= SEGREMIX__A(INV, k) != SEGREMIX__A(INV, k - 1);
            }
            if (!moved) { /* every lane at its fixed point */
                for (k++; k <= P; k++)
                    for (l = 0; l < W; l++) SEGREMIX__A(INV, k) = SEGREMIX__A(INV, k - 1);
                break;
            }
        }
    if (nclosed) { /* the closed form (r <= 2), on its own lanes */
        for (l = 0; l < W; l++) {
            double t2;
            lam[l] = 2.0 / (d[l] + SEGREMIX_SQRT(id[l] * (4.0 + id[l])));
            t[l] = lam[l] * lam[l];
            t2 = t[l] * t[l];
            t4[l] = t2 * t2;
            pw[0][l] = t2; pw[1][l] = t2 * t[l]; pw[2][l] = t4[l]; pw[3][l] = t4[l] * t[l];
        }
        /* the divide while t^(k+1) >= 1e-6 (per block, pw[0]), then 1/(1 - x) =
           1 + x (1 + x) to below half an ulp (x^3 < 1e-18): first the blocks where some
           lane still divides (each lane selects its own form), then those where none does
           (the divide left out: the same bits) */
        for (k = 2; k <= P; k += 4) {
            int more = 0, div = 0;
            for (l = 0; l < W; l++) {
                more |= closed[l] & (pw[0][l] >= 1e-17);
                div |= closed[l] & (pw[0][l] * t[l] >= 1e-6);
            }
            if (!more) break;
            if (div)
                for (j = 0; j < 4 && k + j <= P; j++)
                    for (l = 0; l < W; l++) {
                        double q = pw[j][l], x = q * t[l];
                        double a = lam[l] * (1.0 - q) / (1.0 - x);
                        double v = pw[0][l] * t[l] < 1e-6 ? segremix__piv_poly(lam[l], q, x) : a;
                        SEGREMIX__A(INV, k + j) = closed[l] ? v : SEGREMIX__A(INV, k + j);
                    }
            else
                for (j = 0; j < 4 && k + j <= P; j++)
                    for (l = 0; l < W; l++) {
                        double q = pw[j][l], v = segremix__piv_poly(lam[l], q, q * t[l]);
                        SEGREMIX__A(INV, k + j) = closed[l] ? v : SEGREMIX__A(INV, k + j);
                    }
            for (j = 0; j < 4; j++)
                for (l = 0; l < W; l++) pw[j][l] *= t4[l];
        }
        for (; k <= P; k++)
            for (l = 0; l < W; l++) SEGREMIX__A(INV, k) = closed[l] ? lam[l] : SEGREMIX__A(INV, k);
    }
    for (l = 0; l < W; l++) {
        double lo = m > 1 ? SEGREMIX__A(INV, m - 1) : 0.0, hi = P >= 1 ? SEGREMIX__A(INV, P) : 0.0;
        INV[l] = 1.0 / ((d[l] - lo) - hi);
    }
#undef SEGREMIX__A
}

static void segremix__pivots(int nz, double r, double *inv)
{
    segremix__k_pivots(1, nz, &r, inv);
}

/* Solve the system above for the right-hand side of X, W lanes at once; Q[k] = -q_k
   (the sign that segremix__k_update adds). No divide in either recurrence: the pivots
   were inverted once per call. Top rows 1..m-1 and bottom rows m+1..nz-1 are eliminated
   towards face m together, then substituted back outwards together. Both recurrences
   go in blocks of four faces: within a block the chain starts from zero (independent of
   the blocks before it, so the processor runs ahead), and the carry from the block
   before enters each face once, times the product of the pivots it crossed (formed in
   the block from its pivots, independent of the carry): one multiply-add of latency per
   four faces instead of four (measured: 122 against 282 ns for one column of 100
   layers). INV holds nz pivots, lane-major like X. Q must hold the padded faces (zero
   from nz on). */
SEGREMIX__INLINE void segremix__k_solve(const int W, int nz, const double *SEGREMIX__RESTRICT INV,
                                        const double *SEGREMIX__RESTRICT X,
                                        double *SEGREMIX__RESTRICT Q)
{
    int m = nz / 2, T = m - 1, B = nz - 1 - m, i, l;
    const size_t w = (size_t)W;
    double y[SEGREMIX__MAXW], z[SEGREMIX__MAXW];
#define SEGREMIX__A(A, k) (A)[(size_t)(k) * w + (size_t)l]
    for (i = 1; i < nz; i++) /* the right-hand sides of every face */
        for (l = 0; l < W; l++) SEGREMIX__A(Q, i) = SEGREMIX__A(X, i - 1) - SEGREMIX__A(X, i);
    for (l = 0; l < W; l++) {
        y[l] = T >= 1 ? SEGREMIX__A(Q, 1) : 0.0;
        z[l] = T >= 1 ? SEGREMIX__A(Q, nz - 1) : 0.0;
    }
    /* (the top block and the bottom block as two lane loops: each touches rows of its
       own, so that the lanes vectorise; for W = 1 the processor overlaps the two) */
    for (i = 2; i + 3 <= T; i += 4) {
        const int b = nz - i;
        for (l = 0; l < W; l++) {
            double v0 = SEGREMIX__A(INV, i), v1 = SEGREMIX__A(INV, i + 1), v2 = SEGREMIX__A(INV, i + 2);
            double p0 = SEGREMIX__A(INV, i - 1), p1 = v0 * p0, p2 = v1 * p1, p3 = v2 * p2;
            double a0 = SEGREMIX__A(Q, i), a1 = SEGREMIX__A(Q, i + 1) + v0 * a0;
            double a2 = SEGREMIX__A(Q, i + 2) + v1 * a1;
            double a3 = SEGREMIX__A(Q, i + 3) + v2 * a2;
            double yl = y[l];
            SEGREMIX__A(Q, i) = a0 + p0 * yl;
            SEGREMIX__A(Q, i + 1) = a1 + p1 * yl;
            SEGREMIX__A(Q, i + 2) = a2 + p2 * yl;
            y[l] = a3 + p3 * yl;
            SEGREMIX__A(Q, i + 3) = y[l];
        }
        for (l = 0; l < W; l++) {
            double v0 = SEGREMIX__A(INV, i), v1 = SEGREMIX__A(INV, i + 1), v2 = SEGREMIX__A(INV, i + 2);
            double p0 = SEGREMIX__A(INV, i - 1), p1 = v0 * p0, p2 = v1 * p1, p3 = v2 * p2;
            double b0 = SEGREMIX__A(Q, b), b1 = SEGREMIX__A(Q, b - 1) + v0 * b0;
            double b2 = SEGREMIX__A(Q, b - 2) + v1 * b1;
            double b3 = SEGREMIX__A(Q, b - 3) + v2 * b2;
            double zl = z[l];
            SEGREMIX__A(Q, b) = b0 + p0 * zl;
            SEGREMIX__A(Q, b - 1) = b1 + p1 * zl;
            SEGREMIX__A(Q, b - 2) = b2 + p2 * zl;
            z[l] = b3 + p3 * zl;
            SEGREMIX__A(Q, b - 3) = z[l];
        }
    }
    for (; i <= T; i++) {
        for (l = 0; l < W; l++) {
            y[l] = SEGREMIX__A(Q, i) + y[l] * SEGREMIX__A(INV, i - 1);
            SEGREMIX__A(Q, i) = y[l];
        }
        for (l = 0; l < W; l++) {
            z[l] = SEGREMIX__A(Q, nz - i) + z[l] * SEGREMIX__A(INV, i - 1);
            SEGREMIX__A(Q, nz - i) = z[l];
        }
    }
    if (T >= 1) { /* nz >= 4: the general code below, with its tests hoisted */
        if (B > T)
            for (l = 0; l < W; l++) {
                z[l] = SEGREMIX__A(Q, m + 1) + z[l] * SEGREMIX__A(INV, T);
                SEGREMIX__A(Q, m + 1) = z[l];
            }
        for (l = 0; l < W; l++)
            SEGREMIX__A(Q, m) = ((SEGREMIX__A(Q, m) + y[l] * SEGREMIX__A(INV, T)) +
                                 z[l] * SEGREMIX__A(INV, B)) * INV[l];
        if (B > T)
            for (l = 0; l < W; l++)
                SEGREMIX__A(Q, m + 1) = (SEGREMIX__A(Q, m + 1) + SEGREMIX__A(Q, m)) * SEGREMIX__A(INV, B);
        for (l = 0; l < W; l++) {
            y[l] = SEGREMIX__A(Q, T + 1);
            z[l] = SEGREMIX__A(Q, nz - T - 1);
        }
    } else for (l = 0; l < W; l++) {
        double rhs = SEGREMIX__A(Q, m);
        if (B > T) { /* nz odd: one more bottom row, face m+1 */
            z[l] = SEGREMIX__A(Q, m + 1) + (T >= 1 ? z[l] * SEGREMIX__A(INV, T) : 0.0);
            SEGREMIX__A(Q, m + 1) = z[l];
        }
        if (T >= 1) rhs += y[l] * SEGREMIX__A(INV, T);
        if (B >= 1) rhs += z[l] * SEGREMIX__A(INV, B);
        SEGREMIX__A(Q, m) = rhs * INV[l];
        if (B > T) SEGREMIX__A(Q, m + 1) = (SEGREMIX__A(Q, m + 1) + SEGREMIX__A(Q, m)) * SEGREMIX__A(INV, B);
        /* the carries of the substitution: the faces above t = m-1 and below nz-t */
        y[l] = T >= 1 ? SEGREMIX__A(Q, T + 1) : 0.0;
        z[l] = T >= 1 ? SEGREMIX__A(Q, nz - T - 1) : 0.0;
    }
    for (i = T; i - 3 >= 1; i -= 4) {
        const int b = nz - i;
        for (l = 0; l < W; l++) {
            double v0 = SEGREMIX__A(INV, i), v1 = SEGREMIX__A(INV, i - 1);
            double v2 = SEGREMIX__A(INV, i - 2), v3 = SEGREMIX__A(INV, i - 3);
            double m1 = v1 * v0, m2 = v2 * m1, m3 = v3 * m2;
            double a0 = SEGREMIX__A(Q, i) * v0;
            double a1 = (SEGREMIX__A(Q, i - 1) + a0) * v1;
            double a2 = (SEGREMIX__A(Q, i - 2) + a1) * v2;
            double a3 = (SEGREMIX__A(Q, i - 3) + a2) * v3;
            double ct = y[l];
            SEGREMIX__A(Q, i) = a0 + v0 * ct;
            SEGREMIX__A(Q, i - 1) = a1 + m1 * ct;
            SEGREMIX__A(Q, i - 2) = a2 + m2 * ct;
            y[l] = a3 + m3 * ct;
            SEGREMIX__A(Q, i - 3) = y[l];
        }
        for (l = 0; l < W; l++) {
            double v0 = SEGREMIX__A(INV, i), v1 = SEGREMIX__A(INV, i - 1);
            double v2 = SEGREMIX__A(INV, i - 2), v3 = SEGREMIX__A(INV, i - 3);
            double m1 = v1 * v0, m2 = v2 * m1, m3 = v3 * m2;
            double b0 = SEGREMIX__A(Q, b) * v0;
            double b1 = (SEGREMIX__A(Q, b + 1) + b0) * v1;
            double b2 = (SEGREMIX__A(Q, b + 2) + b1) * v2;
            double b3 = (SEGREMIX__A(Q, b + 3) + b2) * v3;
            double cb = z[l];
            SEGREMIX__A(Q, b) = b0 + v0 * cb;
            SEGREMIX__A(Q, b + 1) = b1 + m1 * cb;
            SEGREMIX__A(Q, b + 2) = b2 + m2 * cb;
            z[l] = b3 + m3 * cb;
            SEGREMIX__A(Q, b + 3) = z[l];
        }
    }
    for (; i >= 1; i--) {
        for (l = 0; l < W; l++) {
            y[l] = (SEGREMIX__A(Q, i) + y[l]) * SEGREMIX__A(INV, i);
            SEGREMIX__A(Q, i) = y[l];
        }
        for (l = 0; l < W; l++) {
            z[l] = (SEGREMIX__A(Q, nz - i) + z[l]) * SEGREMIX__A(INV, i);
            SEGREMIX__A(Q, nz - i) = z[l];
        }
    }
    for (l = 0; l < W; l++) Q[l] = 0.0;
#undef SEGREMIX__A
}

/* nsub order-1 sub-steps (Lie: Godunov segregation, then backward-Euler diffusion) of
   W lanes; CB: c of each lane repeated over a block; seg, dif: whether to do each part
   (the same for every lane); kap, ps: the flux's kappa and phi*. INV holds the pivots
   when dif is set. */
SEGREMIX__INLINE void segremix__k_substeps(const int W, int nz, int nsub, const double *CB,
                                           double kap, double ps, int seg, int dif, double *X,
                                           double *G, double *Q, const double *INV, double *ERR)
{
    int n;
    for (n = 0; n < nsub; n++) {
        if (seg) {
            segremix__k_flux(W, nz, CB, kap, ps, X, G);
            segremix__k_update(W, nz, X, G, ERR);
        }
        if (dif) {
            segremix__k_solve(W, nz, INV, X, Q);
            segremix__k_update(W, nz, X, Q, ERR);
        }
    }
}

/* Zero the caught roundings and the padding (cells and faces) before the sub-steps. */
SEGREMIX__INLINE void segremix__k_start(const int W, int nz, double *X, double *G, double *Q,
                                        double *ERR)
{
    int n = segremix__padded(nz) * W, i;
    for (i = 0; i < n; i++) ERR[i] = 0.0;
    for (i = nz * W; i < n + W; i++) X[i] = 0.0; /* the pad, and a layer the scan reads */
    for (i = -W; i < 0; i++) X[i] = 0.0;
    for (i = nz * W; i < n + W; i++) { G[i] = 0.0; Q[i] = 0.0; }
}

/* Give back what the sub-steps' roundings lost, lanes l0..l1-1. The caught parts are
   summed (four partial sums by k mod 4, the same order for every W) into E, which goes
   back in two places. A positive E first goes to the largest layer below 1, up to 1
   (the rest on); then what is left, with what that addition rounded away, is added to
   the smallest layer v < 1 with v >= 2^20 |E|: there an ulp is fine (the rounding of that
   addition loses about 1e-10 |E|), and the change is relative 1e-6 at most, so it cannot
   keep a decaying tail alive or make a pure layer impure. In a non-increasing column
   the largest layer is the base and the smallest the top, where the additions cannot
   make a rise (E is tens of eps after many sub-steps; what reaches the small layer
   after a positive E is half an ulp at most). A layer qualifies only where the addition
   makes no rise with its neighbour (E > 0: not above the layer below; E < 0: not below
   the layer above), so a column uniform to a few ulps (found by the fuzzer: a dip of one
   ulp deepened by E) stays so; the top and the base always qualify for the sign that
   needs them. A tie goes to the lowest k for the largest layer and to the highest k for
   the smallest (where a search from that end stops soonest in a non-increasing column),
   so the choice is the same for every W; when no layer qualifies (a column pure to within about 1e6 |E|)
   E is dropped. Giving each layer back its own caught part instead was tried: under
   strong diffusion it undoes the solve's smoothing and makes rises of 5 eps. Then the
   bound to [0,1], as every call ends. */
/* E given back to lane l of X (the two additions above), then the bound when anything
   (out: its top bit set when a value before was outside [0, 1]) or an added layer is outside. */
SEGREMIX__INLINE void segremix__give_back(int nz, double *x, ptrdiff_t w, double E, int kx, int kn,
                                uint64_t out)
{
    uint64_t K = SEGREMIX__TOP(0x3ff0000000000000ull);
    /* a positive E first to the largest layer below 1, up to 1 */
    if (kx >= 0 && E > 0.0) {
        double *p = x + kx * w, t = (*p - 1.0) + E, s;
        if (t >= 0.0) {
            *p = 1.0;
            E = t;
        } else {
            s = *p + E;
            E = E - (s - *p);
            *p = s;
        }
    }
    /* the rest to the smallest layer >= 2^20 |E| (not one just filled to 1) */
    if (kn >= 0 && E != 0.0 && x[kn * w] < 1.0) x[kn * w] += E;
    if (kx >= 0) out |= segremix__bits(x[kx * w]) | (segremix__bits(x[kx * w]) + K);
    if (kn >= 0) out |= segremix__bits(x[kn * w]) | (segremix__bits(x[kn * w]) + K);
    if (out >> 63) segremix__bound_carry(nz, x, w);
}

SEGREMIX__INLINE void segremix__k_finish(const int W, int nz, double *X, const double *ERR,
                                         unsigned fin)
{
    const size_t w = (size_t)W, bw = SEGREMIX__B * w;
    const size_t n = (size_t)segremix__padded(nz) * w;
    /* Per cell j of a block of B layers x W lanes (lane j % W, layer j / W of the block):
       the sums of the caught parts, then the best value of each rule among the layers
       of that position, with a fixed count and selects of values only, so that the
       passes vectorise even at -O2 (the lanes for W > 1, the B layers of a block for
       W = 1). Then, per lane, the positions merged, and the layer holding the value: the
       lowest for the largest, the highest for the smallest. W = 1 finds it by a search
       that stops at its first hit (from the base, from the top); for W > 1, where those
       searches would stride across lanes (about 15 % of a call at nz = 100), the passes
       also keep the layer where each position's best was found, with the same tie rules,
       and the merge takes it. Both give the same layer (fuzz_columns holds the lanes to
       segremix_step bit for bit), so every lane gets what W = 1 gives. */
    double acc[SEGREMIX__B * SEGREMIX__MAXW], Eb[SEGREMIX__B * SEGREMIX__MAXW];
    double Tb[SEGREMIX__B * SEGREMIX__MAXW], kb[SEGREMIX__B * SEGREMIX__MAXW];
    double vx[SEGREMIX__B * SEGREMIX__MAXW], vn[SEGREMIX__B * SEGREMIX__MAXW];
    double hv[SEGREMIX__B * SEGREMIX__MAXW], lv[SEGREMIX__B * SEGREMIX__MAXW];
    double ix[SEGREMIX__B * SEGREMIX__MAXW], in[SEGREMIX__B * SEGREMIX__MAXW];
    size_t i, j;
    int l;
    for (j = 0; j < bw; j++) {
        acc[j] = 0.0;
        vx[j] = 0.0;
        vn[j] = 2.0;
        hv[j] = 0.0;
        lv[j] = 1.0;
        ix[j] = in[j] = -1.0;
        kb[j] = (double)(j / w);
    }
    for (i = 0; i < n; i += bw) {
        const double *SEGREMIX__RESTRICT e = ERR + i;
        for (j = 0; j < bw; j++) acc[j] += e[j];
    }
    for (j = 0; j < w; j++) {
        /* four partial sums by k mod 4, the same order for every W */
        double E = (acc[j] + acc[w + j]) + (acc[2 * w + j] + acc[3 * w + j]);
        for (i = 0; i < SEGREMIX__B; i++) {
            Eb[i * w + j] = E;
            /* |E| after the first addition is at most |E|, so T serves both additions */
            Tb[i * w + j] = 1048576.0 * SEGREMIX_FABS(E);
        }
    }
    for (i = 0; i < n; i += bw) {
        const double *SEGREMIX__RESTRICT xk = X + i, *xd = xk - w, *xu = xk + w;
        const double k0 = (double)(i / w);
        for (j = 0; j < bw; j++) {
            double v = xk[j], e = Eb[j], ve = v + e, kd = k0 + kb[j];
            /* no rise made: a positive E not above the layer below, a negative one not
               below the layer above. The base always qualifies (lo = 2 there); so does
               the top, as the layer above it (pad, or the scan's extra layer) holds
               0 <= v + E for every v >= T. Pad layers hold 0, which no rule takes when
               E != 0 (and when E == 0 nothing is given). */
            double below = xd[j], lo = kd == 0.0 ? 2.0 : below, hi = xu[j]; /* (xd: the guard layer at the base, 0) */
            double lim = e < 0.0 ? hi : ve, ref = e < 0.0 ? ve : lo;
            double a = ve <= lo && v < 1.0 ? v : 0.0;     /* the largest layer below 1 */
            double b = lim <= ref && v >= Tb[j] ? v : 2.0; /* the smallest >= T */
            if (W > 1) {
                ix[j] = a > vx[j] ? kd : ix[j];  /* (a lower layer keeps a tie) */
                in[j] = b <= vn[j] ? kd : in[j]; /* (a higher layer takes a tie) */
            }
            vx[j] = a > vx[j] ? a : vx[j];
            vn[j] = b < vn[j] ? b : vn[j];
            hv[j] = v > hv[j] ? v : hv[j]; /* (as doubles, GCC keeps these in registers) */
            lv[j] = v < lv[j] ? v : lv[j];
        }
    }
    for (l = 0; l < W; l++) {
        size_t q;
        double E = Eb[l], bx = vx[l], bn = vn[l], bh = hv[l], bl = lv[l], *x = X + l;
        double kxd = ix[l], knd = in[l];
        int k, kx = -1, kn = -1;
        if (!(fin >> l & 1u)) continue;
        for (q = w + (size_t)l; q < bw; q += w) {
            if (vx[q] > bx || (vx[q] == bx && ix[q] < kxd)) bx = vx[q], kxd = ix[q];
            if (vn[q] < bn || (vn[q] == bn && in[q] > knd)) bn = vn[q], knd = in[q];
            bh = hv[q] > bh ? hv[q] : bh;
            bl = lv[q] < bl ? lv[q] : bl;
        }
        /* the lowest layer holding the largest value, the highest holding the smallest
           (a largest of 0 is no value found, a smallest of 2 neither; E == 0 gives none) */
        if (W > 1) {
            if (E > 0.0 && bx > 0.0) kx = (int)kxd;
            if (E != 0.0 && bn < 2.0) kn = (int)knd;
        } else {
            if (E > 0.0 && bx > 0.0)
                for (k = 0; k < nz; k++)
                    if (x[k] == bx && (k == 0 || bx + E <= x[k - 1])) {
                        kx = k;
                        break;
                    }
            if (E != 0.0 && bn < 2.0)
                for (k = nz - 1; k >= 0; k--)
                    if (x[k] == bn && (E < 0.0 ? k == nz - 1 || x[k + 1] <= bn + E
                                               : k == 0 || bn + E <= x[k - 1])) {
                        kn = k;
                        break;
                    }
        }
        /* outside [0, 1] as doubles: the updates never make -0 (a zero comes back as +0)
           or a NaN from finite data, so this is the bit test of segremix__outside */
        segremix__give_back(nz, x, W, E, kx, kn, bh > 1.0 || bl < 0.0 ? (uint64_t)1 << 63 : 0);
    }
}

#ifndef SEGREMIX_NO_VAR
/* ---- face-varying S and D (segremix_step_var): one column, W = 1 ----
   The segregation pass with a Courant number of its own at each face, CF[k] = S_k tau/dz
   (the same Godunov expression, times the face's S), and the flux-form backward-Euler
   diffusion with r_k = D_k tau/dz^2 at face k: q_k = r_k (x_k - x_{k-1}), x_k = b_k +
   q_{k+1} - q_k gives
       -q_{k-1} + (2 + 1/r_k) q_k - q_{k+1} = b_k - b_{k-1},   q_0 = q_nz = 0,
   a general (not Toeplitz) tridiagonal system, diagonally dominant, solved by one Thomas
   sweep whose inverted pivots are built once per call; r_k == 0 (a face with D = 0) is the
   row q_k = 0 (inverse pivot 0). x is formed from fluxes through segremix__k_update, so
   the mass is kept to round-off for any r_k, as in segremix_step. */
static void segremix__k_flux_var(int nz, const double *SEGREMIX__RESTRICT CF, double kap,
                                 double ps, const double *SEGREMIX__RESTRICT X,
                                 double *SEGREMIX__RESTRICT G)
{
    int k, np = segremix__padded(nz);
    G[0] = 0.0;
    if (kap == 0.0)
        for (k = 1; k < nz; k++) G[k] = CF[k] * segremix__godunov(X[k - 1], X[k]);
    else
        for (k = 1; k < nz; k++) G[k] = CF[k] * segremix__godunov_k(X[k - 1], X[k], kap, ps);
    for (k = nz; k <= np; k++) G[k] = 0.0;
}

/* inverse pivots of the system above for r_k = s RF[k], k = 1..nz-1, in INV[k] */
static void segremix__var_pivots(int nz, const double *RF, double s, double *INV)
{
    int k;
    double prev = 0.0;
    INV[0] = 0.0;
    for (k = 1; k < nz; k++) {
        double r = s * RF[k];
        prev = r > 0.0 ? 1.0 / ((2.0 + 1.0 / r) - prev) : 0.0;
        INV[k] = prev;
    }
}

/* Q[k] = -q_k (the sign segremix__k_update adds) from the right-hand side X; Q[0] and the
   faces from nz on stay zero */
static void segremix__var_solve(int nz, const double *INV, const double *X, double *Q)
{
    int k;
    double y = 0.0;
    for (k = 1; k < nz; k++) {
        y = (X[k - 1] - X[k]) + y * INV[k - 1];
        Q[k] = y;
    }
    for (k = nz - 1; k >= 1; k--) Q[k] = (Q[k] + (k + 1 < nz ? Q[k + 1] : 0.0)) * INV[k];
    Q[0] = 0.0;
}

/* one Lie sub-step (segregation, then diffusion) with the face arrays; roundings in ERR */
static void segremix__var_sub(int nz, const double *CF, double kap, double ps, int seg, int dif,
                              double *X, double *G, double *Q, const double *INV, double *ERR)
{
    if (seg) {
        segremix__k_flux_var(nz, CF, kap, ps, X, G);
        segremix__k_update(1, nz, X, G, ERR);
    }
    if (dif) {
        segremix__var_solve(nz, INV, X, Q);
        segremix__k_update(1, nz, X, Q, ERR);
    }
}
#endif /* SEGREMIX_NO_VAR */

/* ---- the sub-step planner: one source for segremix_step and the columns ---- */

enum {
    SEGREMIX__P_NONE,   /* h == 0, dt == 0 or nz == 1: only the input's bound */
    SEGREMIX__P_MIX,    /* h/nz below DBL_MIN: mixed to the mean */
    SEGREMIX__P_BOUND,  /* S == D == 0: the remap only */
    SEGREMIX__P_EQ,     /* the steady state with the column's mean */
    SEGREMIX__P_EXPL,   /* nsub sub-steps on the column's own layers */
    SEGREMIX__P_COARSE  /* nsub sub-steps on nc coarser layers */
};

typedef struct segremix__plan {
    int kind, nsub, nc, m; /* m: coarsening factor reported */
    int order;             /* of the sub-steps: p->order, or 1 (segremix__o2_coarse_pays) */
    double dz, c, r;       /* layer, S tau/dz and D tau/dz^2 of the grid stepped */
} segremix__plan;

static double segremix__need(double S, double dt, double cour, double dz)
{
    double need = SEGREMIX_CEIL(S * dt / (cour * dz));
    /* !(need >= 1) also catches 0/0: S dt and cour dz both underflowing (subnormal S, dt,
       courant; found by the fuzzer) means c = S dt/dz < 1e-15, so one sub-step is right */
    return need >= 1.0 ? need : 1.0;
}

/* The plan of a call whose sub-steps run at Courant number cour (rising to cdef when
   even two layers would need more than max_substeps). */
static void segremix__plan_steps(const segremix_params *p, int nz, double h, double dt,
                                 double cour, double cdef, segremix__plan *pl)
{
    double dz = h / (double)nz;
    double need, m, tau;
    pl->kind = SEGREMIX__P_NONE;
    pl->nsub = 0;
    pl->nc = nz;
    pl->m = 1;
    pl->dz = dz;
    pl->c = pl->r = 0.0;
    if (h == 0.0 || dt == 0.0 || nz == 1) return;
    if (!(dz >= DBL_MIN)) {
        /* h/nz underflows (h below nz times the smallest double), or is subnormal, with
           too few bits for the remap and the Courant numbers (the fuzzer found 2e-4 of
           the mass lost at h = 5e-320 with w): the layers have no thickness to tell
           apart, so the column is mixed to its mean */
        pl->kind = SEGREMIX__P_MIX;
        return;
    }
    if (p->S == 0.0 && p->D == 0.0) { pl->kind = SEGREMIX__P_BOUND; return; }
    need = p->S > 0.0 ? segremix__need(p->S, dt, cour, dz) : 1.0;
    m = need <= (double)p->max_substeps ? 1.0 : SEGREMIX_CEIL(need / (double)p->max_substeps);
    if (m > 0.5 * (double)nz) {
        /* even two layers would need more than max_substeps at this Courant number: let
           it rise to the default (0.9, or 0.45 at order 2; at the stability limit itself
           round-off grows) before giving up to the steady state */
        cour = cdef;
        need = segremix__need(p->S, dt, cour, dz);
        m = need <= (double)p->max_substeps ? 1.0 : SEGREMIX_CEIL(need / (double)p->max_substeps);
    }
    if ((p->S > 0.0 && p->S * dt / h >= p->relax_after) || m > 0.5 * (double)nz) {
        pl->kind = SEGREMIX__P_EQ;
        pl->m = nz;
        return;
    }
    if (m == 1.0) {
        pl->kind = SEGREMIX__P_EXPL;
    } else {
        /* Too stiff for max_substeps on this grid: the same scheme on nc = nz/m layers,
           where max_substeps are enough, between exact conservative remaps. */
        int nc = nz / (int)m, f;
        double dzc;
        /* coarse layers that are unions of whole fine layers, where a factor from m to 2m
           divides nz: the coarse state then survives the remaps of later calls unchanged
           (averaging the reconstruction gives the coarse values back), instead of being
           remapped across misaligned faces call after call */
        for (f = (int)m; f <= 2 * (int)m && f <= nz / 2; f++)
            if (nz % f == 0) {
                nc = nz / f;
                break;
            }
        dzc = h / (double)nc;
        need = segremix__need(p->S, dt, cour, dzc);
        /* ceil of a quotient that is an integer in exact arithmetic can round up past the
           cap (nz = 45, m = 5: ceil(9/0.9) = 11 > 10; found by the fuzzer): one layer fewer */
        while (need > (double)p->max_substeps && nc > 1) {
            nc--;
            dzc = h / (double)nc;
            need = segremix__need(p->S, dt, cour, dzc);
        }
        pl->kind = SEGREMIX__P_COARSE;
        pl->nc = nc;
        pl->m = nz % nc == 0 ? nz / nc : (int)m;
        dz = dzc;
    }
    pl->nsub = (int)need;
    tau = dt / need;
    pl->c = p->S * tau / dz;
    pl->r = p->D * tau / dz / dz;
}

/* Whether an order-2 call that has to coarsen gains by its own sub-steps on its grid
   (nc layers, half those of order 1 at the same call: courant/2): only where that grid
   resolves the remixing length, S dz_c <= D (the cell Peclet number at most 1; at most 2
   on a grid of 24 layers or more), and where the order-2 sub-step itself stays second
   order (segremix__order2 takes the whole call at first order when D tau lambda_1 >
   0.25). Elsewhere order 1 on its own, twice finer grid is the more accurate
   (tests/bench/capmap.c check: with the bound 2 on every grid, 32 cases of (a) or (b)
   fail against 15 with 1, among them order 2 on 5 layers losing to order 1 on 10;
   with 2 from 24 layers on, 14: D = 0.02, nz = 25 -> 50, dt = 1 went from E x4.2 to
   E x1.3 and, from the reverse-graded start, from x3.6 to x2.2) and the call takes it. */
static int segremix__o2_coarse_pays(const segremix_params *p, double h, const segremix__plan *pl)
{
    if (!(p->S * (h / (double)pl->nc) <= (pl->nc >= 24 ? 2.0 : 1.0) * p->D)) return 0;
    return !(pl->r * (2.0 - 2.0 * SEGREMIX_COS(SEGREMIX__PI / (double)pl->nc)) > 0.25);
}

/* What a call does, from p, nz, h and dt alone (not from phi or w). */
static void segremix__plan_call(const segremix_params *p, int nz, double h, double dt,
                                segremix__plan *pl)
{
    pl->order = p->order;
    if (p->order != 2) {
        segremix__plan_steps(p, nz, h, dt, p->courant, 0.9, pl);
        return;
    }
    segremix__plan_steps(p, nz, h, dt, 0.5 * p->courant, 0.45, pl);
    if (pl->kind == SEGREMIX__P_COARSE && !segremix__o2_coarse_pays(p, h, pl)) {
        segremix__plan_steps(p, nz, h, dt, p->courant, 0.9, pl);
        pl->order = 1;
    }
}

typedef struct segremix__ws {
    double *X, *XC, *G, *Q, *INV, *ERR, *FA, *FB, *TMP;
    double kap, ps;        /* the flux's kappa and phi* (segremix__ws_flux) */
    const double *cf, *rf; /* segremix_step_var: S_k tau/dz, D_k tau/dz^2 at the faces, or NULL */
#ifndef SEGREMIX_NO_ORDER2
    double *save, *a0, *u2, *a2, *b2, *invbe, *e2, *et, *t1, *t2;
#endif
} segremix__ws;

static void segremix__ws_init(int nz, double *base, segremix__ws *w)
{
    /* SEGREMIX__NARR arrays of A doubles, each value array SEGREMIX__B in (its guard);
       a pivot table (INV, invbe) is one of them */
    size_t A = segremix__arr(nz);
    double *p = base + SEGREMIX__B;
    w->X = p; w->XC = p + A; w->G = p + 2 * A; w->Q = p + 3 * A; w->INV = p + 4 * A;
    w->ERR = p + 5 * A; w->FA = p + 6 * A; w->FB = p + 7 * A; w->TMP = p + 8 * A;
#ifndef SEGREMIX_NO_ORDER2
    w->save = p + 9 * A; w->a0 = p + 10 * A; w->u2 = p + 11 * A; w->a2 = p + 12 * A;
    w->b2 = p + 13 * A; w->invbe = p + 14 * A; w->e2 = p + 15 * A; w->et = p + 16 * A;
    w->t1 = p + 17 * A; w->t2 = p + 18 * A;
    SEGREMIX_ASSERT(SEGREMIX__NARR == 19);
#else
    SEGREMIX_ASSERT(SEGREMIX__NARR == 9);
#endif
    w->kap = 0.0;
    w->ps = 0.5;
    w->cf = w->rf = NULL;
}

/* the flux of kappa for the sub-steps that use w */
static void segremix__ws_flux(segremix__ws *w, double kappa)
{
    w->kap = kappa;
    w->ps = kappa == 0.0 ? 0.5 : segremix__phistar(kappa);
}

#ifndef SEGREMIX_NO_ORDER2
static void segremix__order2(int nz, double c, double r, int nsub, double *X,
                             const segremix__ws *w);
#endif

/* The kernel's sub-steps for W = 1 and for W = SEGREMIX__MAXW lanes, compiled for the
   build's instruction set and, where GCC or Clang targets x86-64 (SEGREMIX__DISPATCH),
   also for AVX2 and AVX-512F, chosen at run time by a CPU check (no state kept). No fused
   multiply-add is formed (the fp-contract pragmas above), so every instruction set gives
   the bits of the plain code: the choice changes the speed only. SEGREMIX_NO_DISPATCH (or
   SEGREMIX_NO_VECTOR_EXTENSIONS) keeps the build's own code only. */
typedef void (*segremix__sub_fn)(int nz, int nsub, const double *CB, double kap, double ps,
                                 int seg, int dif, double *X, double *G, double *Q,
                                 const double *INV, double *ERR, unsigned fin);
/* nsub sub-steps, then the lanes l with bit l of fin set finished (segremix__k_finish,
   whose passes over the block serve all of them at once; none if fin == 0) */
#define SEGREMIX__SUB_FN(name, W, attr)                                                    \
    attr static void name(int nz, int nsub, const double *CB, double kap, double ps,        \
                          int seg, int dif, double *X, double *G, double *Q,                \
                          const double *INV, double *ERR, unsigned fin)                     \
    {                                                                                       \
        segremix__k_substeps(W, nz, nsub, CB, kap, ps, seg, dif, X, G, Q, INV, ERR);        \
        if (fin) segremix__k_finish(W, nz, X, ERR, fin);                                    \
    }
SEGREMIX__SUB_FN(segremix__sub1_base, 1, )
SEGREMIX__SUB_FN(segremix__subw_base, SEGREMIX__MAXW, )
#ifdef SEGREMIX__DISPATCH
/* one column: blocks of 4 layers fill an AVX2 register; AVX-512 adds nothing there */
SEGREMIX__SUB_FN(segremix__sub1_avx2, 1, __attribute__((target("avx2"))))
SEGREMIX__SUB_FN(segremix__subw_avx2, SEGREMIX__MAXW, __attribute__((target("avx2"))))
SEGREMIX__SUB_FN(segremix__subw_avx512, SEGREMIX__MAXW, __attribute__((target("avx512f"))))
#endif

#ifndef SEGREMIX_NO_COLUMNS
/* the pivots of SEGREMIX__MAXW lanes (segremix__k_pivots), one per instruction set */
typedef void (*segremix__piv_fn)(int nz, const double *R, double *INV);
#define SEGREMIX__PIV_FN(name, attr) \
    attr static void name(int nz, const double *R, double *INV) \
    { segremix__k_pivots(SEGREMIX__MAXW, nz, R, INV); }
SEGREMIX__PIV_FN(segremix__piv_base, )
#ifdef SEGREMIX__DISPATCH
SEGREMIX__PIV_FN(segremix__piv_avx2, __attribute__((target("avx2"))))
SEGREMIX__PIV_FN(segremix__piv_avx512, __attribute__((target("avx512f"))))
#endif
static segremix__piv_fn segremix__piv_for(void)
{
#ifdef SEGREMIX__DISPATCH
    if (__builtin_cpu_supports("avx512f")) return segremix__piv_avx512;
    if (__builtin_cpu_supports("avx2")) return segremix__piv_avx2;
#endif
    return segremix__piv_base;
}
#endif

/* the sub-step function for width W (1 or SEGREMIX__MAXW) on this CPU */
static segremix__sub_fn segremix__sub_for(int W)
{
#ifdef SEGREMIX__DISPATCH
    if (__builtin_cpu_supports("avx512f")) return W == 1 ? segremix__sub1_avx2 : segremix__subw_avx512;
    if (__builtin_cpu_supports("avx2")) return W == 1 ? segremix__sub1_avx2 : segremix__subw_avx2;
#endif
    return W == 1 ? segremix__sub1_base : segremix__subw_base;
}

/* nsub order-1 sub-steps of one column X (n layers), the W = 1 instance of the kernel:
   the lanes of segremix_step_columns run this sequence too. */
static void segremix__order1(int n, double c, double r, int nsub, double *X,
                             const segremix__ws *w)
{
    double CB[SEGREMIX__B];
    int j;
    for (j = 0; j < SEGREMIX__B; j++) CB[j] = c;
    segremix__k_start(1, n, X, w->G, w->Q, w->ERR);
    if (r > 0.0) segremix__pivots(n, r, w->INV);
    segremix__sub_for(1)(n, nsub, CB, w->kap, w->ps, c > 0.0, r > 0.0, X, w->G, w->Q, w->INV,
                         w->ERR, 1u);
}

static void segremix__substeps(int order, int n, double c, double r, int nsub, double *X,
                               const segremix__ws *w)
{
#ifndef SEGREMIX_NO_ORDER2
    if (order == 2) {
        segremix__order2(n, c, r, nsub, X, w);
        return;
    }
#else
    (void)order;
#endif
    segremix__order1(n, c, r, nsub, X, w);
}

/* The start of a call, shared by segremix_step and segremix_step_var: the regimes that
   need no workspace (nothing to do but the input's bound; layers too thin: the mean), and
   otherwise the column taken into the workspace's X, remapped when w is given and
   brought into [0,1] with its mass. Returns 0 when the call is already done. */
static int segremix__begin(const segremix_params *p, int nz, double dt, const segremix__plan *pl,
                           double *phi, const double *w, double *work, segremix__ws *ws)
{
    int k;
    if (pl->kind == SEGREMIX__P_NONE) {
        segremix__take_in(nz, phi, 1);
        return 0;
    }
    if (pl->kind == SEGREMIX__P_MIX) {
        double mean = segremix__min(1.0, segremix__max(0.0, segremix__sum(nz, phi) / (double)nz));
        for (k = 0; k < nz; k++) phi[k] = mean;
        return 0;
    }
    segremix__ws_init(nz, work, ws);
    segremix__ws_flux(ws, p->kappa);
    if (w)
        segremix__sigma(nz, pl->dz, dt, w, 1, phi, ws->X, ws->TMP, ws->FA);
    else
        segremix__load_in(nz, phi, ws->X);
    return 1;
}

static void segremix__advance(const segremix_params *p, int nz, double h, double dt,
                              double *phi, const double *w, double *work, segremix_stats *st)
{
    segremix__plan pl;
    segremix__ws ws;
    double *X;
    segremix__plan_call(p, nz, h, dt, &pl);
    st->substeps = 0;
    st->regime = SEGREMIX_REGIME_EXPLICIT;
    st->coarsen = 1;
    if (!segremix__begin(p, nz, dt, &pl, phi, w, work, &ws)) return;
    X = ws.X;
    switch (pl.kind) {
    case SEGREMIX__P_EQ:
        st->regime = SEGREMIX_REGIME_EQUILIBRIUM;
        st->coarsen = nz;
        segremix__equilibrium(nz, p->D > 0.0 ? p->D / (p->S * h) : 0.0, p->kappa, X, ws.TMP);
        segremix__bound(nz, X);
        break;
    case SEGREMIX__P_EXPL:
        st->substeps = p->S > 0.0 ? pl.nsub : 0;
        segremix__substeps(pl.order, nz, pl.c, pl.r, pl.nsub, X, &ws);
        break;
    case SEGREMIX__P_COARSE:
        /* bounded, conservative, no new extrema beyond the scheme's own; only resolution
           is lost for the call */
        segremix__faces(nz, h, ws.FA);
        segremix__remap(nz, ws.FA, X, pl.nc, h / (double)pl.nc, ws.XC);
        segremix__substeps(pl.order, pl.nc, pl.c, pl.r, pl.nsub, ws.XC, &ws);
        segremix__remap_linear(pl.nc, ws.XC, nz, ws.FB, X);
        if (p->D <= 0.25 * p->S * (h / (double)nz)) segremix__remap_fronts(pl.nc, ws.XC, nz, X);
        segremix__bound(nz, X);
        st->regime = SEGREMIX_REGIME_COARSE;
        st->substeps = pl.nsub;
        st->coarsen = pl.m;
        break;
    default: /* SEGREMIX__P_BOUND */
        segremix__bound(nz, X);
        break;
    }
    memcpy(phi, X, (size_t)nz * sizeof(double));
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

/* Face fluxes G[k] = c g at limited linear reconstructions (MC) of in, for the
   forward-Euler step out = in + G_k - G_{k+1}. The reconstructed face values stay within
   the neighbours' range, so for c <= 1/2 the step is bounded (a convex combination of
   two monotone first-order steps on the face values, Zhang & Shu). End layers are flat.
   G[0] and the faces from nz on (walls, pad) are zero. */
static void segremix__muscl(int nz, double c, const double *in, double *G,
                            const segremix__ws *w)
{
    int k, np = segremix__padded(nz);
    double sl = 0.0;
    G[0] = 0.0;
    for (k = 1; k < nz; k++) {
        double sr = k < nz - 1 ? segremix__mc(in[k] - in[k - 1], in[k + 1] - in[k]) : 0.0;
        double a = in[k - 1] + 0.5 * sl, b = in[k] - 0.5 * sr;
        G[k] = (w->cf ? w->cf[k] : c) * (w->kap == 0.0 ? segremix__godunov(a, b)
                                                       : segremix__godunov_k(a, b, w->kap, w->ps));
        sl = sr;
    }
    for (k = nz; k <= np; k++) G[k] = 0.0;
}

/* out = in + G_k - G_{k+1} (a stage: no rounding caught) */
static void segremix__euler(int nz, const double *in, const double *G, double *out)
{
    int k;
    for (k = 0; k < nz; k++) out[k] = in[k] + (G[k] - G[k + 1]);
}

/* Heun's method (SSP-RK2) on the reconstructed fluxes, a convex combination of bounded
   steps, written in flux form: phi + F_k - F_{k+1} with F = (G(phi) + G(t1))/2, so that
   the update's roundings are caught as at order 1. t1, g1, g2: scratch. */
static void segremix__seg2(int nz, double c, double *phi, double *t1, double *g1, double *g2,
                           double *err, const segremix__ws *w)
{
    int k, np = segremix__padded(nz);
    segremix__muscl(nz, c, phi, g1, w);
    segremix__euler(nz, phi, g1, t1);
    segremix__muscl(nz, c, t1, g2, w);
    for (k = 0; k <= np; k++) g1[k] = 0.5 * (g1[k] + g2[k]);
    segremix__k_update(1, nz, phi, g1, err);
}

/* One order-1 sub-step (Godunov + backward Euler with the pivots inv) on X, its roundings
   caught in ERR: the fallback of an order-2 sub-step. */
static void segremix__o2_first(int nz, double c, double *X, const double *inv,
                               const segremix__ws *w, double *err)
{
    double CB[SEGREMIX__B];
    int j;
#ifndef SEGREMIX_NO_VAR
    if (w->cf) {
        segremix__var_sub(nz, w->cf, w->kap, w->ps, c > 0.0, 1, X, w->G, w->Q, inv, err);
        return;
    }
#endif
    for (j = 0; j < SEGREMIX__B; j++) CB[j] = c;
    segremix__k_substeps(1, nz, 1, CB, w->kap, w->ps, c > 0.0, 1, X, w->G, w->Q, inv, err);
}

/* the backward-Euler diffusion solve of X in place, roundings caught in err */
static void segremix__o2_solve(int nz, const double *inv, double *X, const segremix__ws *w,
                               double *err)
{
#ifndef SEGREMIX_NO_VAR
    if (w->rf) {
        segremix__var_solve(nz, inv, X, w->Q);
        segremix__k_update(1, nz, X, w->Q, err);
        return;
    }
#endif
    segremix__k_solve(1, nz, inv, X, w->Q);
    segremix__k_update(1, nz, X, w->Q, err);
}

/* the pivots of the diffusion solve for r (uniform) or for s times the faces' r_k */
static void segremix__o2_pivots(int nz, double r, double s, double *inv, const segremix__ws *w)
{
#ifndef SEGREMIX_NO_VAR
    if (w->rf) {
        segremix__var_pivots(nz, w->rf, s, inv);
        return;
    }
#endif
    (void)s;
    (void)w;
    segremix__pivots(nz, r, inv);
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
   explicit combination non-convex at sharp fronts), the sub-step is redone at first
   order (Godunov + backward Euler, pivots invbe built on first use). */
static void segremix__ars222(int nz, double c, double r, double gam, double *u,
                             const double *inv, int *have_be, const segremix__ws *w)
{
    const double del = 1.0 - 1.0 / (2.0 * gam);
    double *save = w->save, *g0 = w->a0, *u2 = w->u2, *g2 = w->a2, *F = w->b2, *Q = w->Q;
    int k, ok = 1, n = segremix__padded(nz);
    memcpy(save, u, (size_t)nz * sizeof(double));
    segremix__muscl(nz, c, save, g0, w);
    for (k = 0; k < nz; k++) u2[k] = save[k] + gam * (g0[k] - g0[k + 1]);
    segremix__o2_solve(nz, inv, u2, w, w->e2);
    /* tau B(U2) from the stage's own fluxes: U2 = Y + gamma tau B(U2), and the solve gave
       U2 - Y = q_{k+1} - q_k (Q holds -q), so tau B(U2) is the flux Q/gamma. Forming it
       as r (U2_{k+1} - U2_k) instead multiplies the round-off of a nearly uniform U2 by
       r (mass lost ~ r eps^2: 2.5e4 nz eps at D tau/dz^2 = 1e21). */
    segremix__muscl(nz, c, u2, g2, w);
    /* u' = u + (F_k - F_{k+1}) + gamma tau B(u'): every stage a face flux, so the
       update's roundings are caught */
    for (k = 0; k <= n; k++) F[k] = del * g0[k] + (1.0 - del) * g2[k] + (1.0 - gam) * (Q[k] / gam);
    for (k = nz; k <= n; k++) F[k] = 0.0;
    F[0] = 0.0;
    for (k = 0; k < n; k++) w->et[k] = 0.0;
    segremix__k_update(1, nz, u, F, w->et);
    segremix__o2_solve(nz, inv, u, w, w->et);
    for (k = 0; k < nz; k++)
        if (!(u[k] >= -1e-14 && u[k] <= 1.0 + 1e-14)) ok = 0;
    if (!ok) {
        if (!*have_be) { segremix__o2_pivots(nz, r, 1.0, w->invbe, w); *have_be = 1; }
        memcpy(u, save, (size_t)nz * sizeof(double));
        segremix__o2_first(nz, c, u, w->invbe, w, w->ERR);
        return;
    }
    for (k = 0; k < n; k++) w->ERR[k] += w->et[k];
}

/* nsub second-order sub-steps on X, c = S tau/dz <= 1/2, r = D tau/dz^2: Heun when
   D == 0, ARS(2,2,2) otherwise; the roundings of the diffusion updates are caught and
   given back at the end as at order 1. */
static void segremix__order2(int nz, double c, double r, int nsub, double *X,
                             const segremix__ws *w)
{
    const double gam = 1.0 - 0.70710678118654752;
    int s, k, have_be = 0, n = segremix__padded(nz);
    segremix__k_start(1, nz, X, w->G, w->Q, w->ERR);
    for (k = 0; k < n; k++) w->e2[k] = w->et[k] = 0.0;
    for (k = nz; k < n; k++) w->u2[k] = 0.0;
    if (r <= 0.0) {
        for (s = 0; s < nsub; s++) segremix__seg2(nz, c, X, w->t1, w->t2, w->a2, w->ERR, w);
    } else if (r <= 1e-3) {
        /* diffusion too weak within a sub-step to need the IMEX coupling: Heun's method
           (convex, bounded, no fallback to decide) and a backward-Euler step; the splitting
           error is of the size of r */
        segremix__o2_pivots(nz, r, 1.0, w->invbe, w);
        for (s = 0; s < nsub; s++) {
            if (c > 0.0) segremix__seg2(nz, c, X, w->t1, w->t2, w->a2, w->ERR, w);
            segremix__o2_solve(nz, w->invbe, X, w, w->ERR);
        }
    } else if (r * (2.0 - 2.0 * SEGREMIX_COS(SEGREMIX__PI / (double)nz)) > 0.25) {
        /* ARS(2,2,2)'s diffusion stages amplify the modes with D tau lambda > 2.41 by a
           negative factor, R(z) = (1 + (1 - 2 gamma) z)/(1 - gamma z)^2: wiggles, or a
           profile that inverts, which the solution never does. When the sub-step is not
           short against the column's own diffusion time (D tau lambda_1 > 0.25, about
           D tau/h^2 > 0.025) such modes carry the solution, and the call is first order
           from the start. The rule depends on r and nz only, so a column and its mirror
           image are treated alike. */
        segremix__o2_pivots(nz, r, 1.0, w->invbe, w);
        for (s = 0; s < nsub; s++) segremix__o2_first(nz, c, X, w->invbe, w, w->ERR);
    } else {
        segremix__o2_pivots(nz, gam * r, gam, w->INV, w);
        for (s = 0; s < nsub; s++) segremix__ars222(nz, c, r, gam, X, w->INV, &have_be, w);
    }
    segremix__k_finish(1, nz, X, w->ERR, 1u);
}
#endif /* SEGREMIX_NO_ORDER2 */

/* ==== face-varying S and D: segremix_step_var ==== */
#ifndef SEGREMIX_NO_VAR

/* face k's value of an optional face array (NULL: v); the walls take their neighbour's */
static double segremix__face(const double *F, double v, int nz, int k)
{
    if (!F) return v;
    if (k < 1) k = 1;
    if (k > nz - 1) k = nz - 1;
    return F[k];
}

/* The variable-coefficient steady state of one part (layers k0..k1-1, between walls or
   closed faces) of a unit column: phi_z = -a(z) f(phi), a = S h/D taken constant on each
   layer (the mean of its two faces' S over the mean of their D), so G(phi) falls by a_k dz
   across layer k and its exact average is dH/(dH + dK) as for constant S and D
   (segremix__k_diff). c, G at the part's base, is the root of the part's mass, by Newton in
   the bracket [G(pm), G(pm) + sum a_k dz] (bisection when a step leaves it). A part with a
   layer thicker than 1e15 remixing lengths is set to its sharp state (fines below, the
   fraction in the layer that holds the front), one with S = 0 throughout to its mean. */
static void segremix__steady_part(int n, const double *a, double dz, double kappa, double pm,
                                  double *phi)
{
    segremix__kst e0, ea, eb;
    double lo, hi, c, P = 0.0;
    int k, it, sharp = 0, flat = 1;
    /* the limits as segremix__steady takes them: sharp when a layer is thicker than 1e15
       remixing lengths, uniform when the whole part is thinner than 1e-15 of one */
    for (k = 0; k < n; k++) {
        if (!(a[k] * dz <= 1e15)) sharp = 1;
        else P += a[k] * dz;
        if (a[k] > 0.0) flat = 0;
    }
    if (P < 1e-15 && !sharp) flat = 1; /* (a part of sharp layers only has P = 0: not flat) */
    if (pm <= 0.0 || pm >= 1.0 || flat) {
        double v = pm <= 0.0 ? 0.0 : pm >= 1.0 ? 1.0 : pm;
        for (k = 0; k < n; k++) phi[k] = v;
        return;
    }
    if (sharp) {
        double m = pm * (double)n;
        for (k = 0; k < n; k++) phi[k] = segremix__min(1.0, segremix__max(0.0, m - (double)k));
        return;
    }
    segremix__k_eval(SEGREMIX_LOG(pm) - SEGREMIX_LOG1P(-pm), kappa, &e0);
    lo = e0.G;
    hi = e0.G + P;
    c = lo + pm * P;
    e0.x = segremix__k_guess(c, kappa);
    for (it = 0; it < 200; it++) {
        double R = -pm * (double)n, dR = 0.0, u = c, cn;
        segremix__k_solve_x(u, e0.x, kappa, &e0);
        ea = e0;
        for (k = 0; k < n; k++) {
            double dH, dK;
            u -= a[k] * dz;
            segremix__k_solve_x(u, ea.x - a[k] * dz * (1.0 - kappa * ea.phi), kappa, &eb);
            segremix__k_diff(&ea, &eb, kappa, &dH, &dK);
            if (dH + dK > 0.0) {
                R += dH / (dH + dK);
                dR += (ea.phi - eb.phi) / (dH + dK);
            } else {
                R += ea.phi;
                dR += ea.phi * ea.q * ea.r;
            }
            ea = eb;
        }
        if (R > 0.0) hi = c; else lo = c;
        cn = dR > 0.0 ? c - R / dR : 0.5 * (lo + hi);
        if (!(cn > lo && cn < hi)) cn = 0.5 * (lo + hi);
        if (cn == c || R == 0.0 || hi - lo <= 4e-16 * (SEGREMIX_FABS(lo) + SEGREMIX_FABS(hi))) break;
        c = cn;
    }
    {
        double u = c;
        segremix__k_solve_x(u, e0.x, kappa, &ea);
        for (k = 0; k < n; k++) {
            double dH, dK;
            u -= a[k] * dz;
            segremix__k_solve_x(u, ea.x - a[k] * dz * (1.0 - kappa * ea.phi), kappa, &eb);
            segremix__k_diff(&ea, &eb, kappa, &dH, &dK);
            if (dH + dK <= 0.0) phi[k] = ea.phi;
            else if (dH <= dK) phi[k] = dH / (dH + dK);
            else phi[k] = 1.0 - dK / (dH + dK);
            phi[k] = segremix__min(1.0, segremix__max(0.0, phi[k]));
            ea = eb;
        }
    }
}

/* nonzero when interior face k closes the column (S = D = 0 there) */
static int segremix__closed(const segremix_params *p, const double *SF, const double *DF, int nz,
                            int k)
{
    return segremix__face(SF, p->S, nz, k) == 0.0 && segremix__face(DF, p->D, nz, k) == 0.0;
}

/* S and D of face k for a layer whose own faces are lo..hi (lo < hi): a face at lo or hi
   is a wall of the layer's region, whose values are ignored (it takes its neighbour's, as
   segremix__face does at the column's walls); a region of one layer has no interior face */
static double segremix__rface(const double *F, double v, int nz, int k, int lo, int hi)
{
    if (k <= lo && k + 1 < hi) k++;
    if (k >= hi && k - 1 > lo) k--;
    return segremix__face(F, v, nz, k);
}

/* The equilibrium of segremix_step_var. Each part between closed faces (S = D = 0) keeps
   its own mass. Within a part, a face with D = 0 and S > 0 (sharp) has no flux at rest only
   where the layer below it is pure fines or the layer above it pure coarse grains: fines
   sink through it until one of the two holds. So the part's regions between sharp faces are
   filled from the base: those below the region that holds the front are pure fines, those
   above it pure coarse, and that region takes the steady state of its own remaining mass
   with its sharp faces as walls (a region of one layer: the fraction left). With D > 0 on
   every face this is the part's steady state; with D = 0 on every face, the sharp state.
   The closed forms' round-off in a part's mass is handed to its layers that are not pure.
   a, tmp: nz doubles of scratch. */
static void segremix__equilibrium_var(const segremix_params *p, int nz, double h,
                                      const double *SF, const double *DF, double *X,
                                      double *a, double *tmp)
{
    int k, k0 = 0;
    double dz = 1.0 / (double)nz;
    for (k = 1; k <= nz; k++) {
        if (k == nz || segremix__closed(p, SF, DF, nz, k)) { /* the part k0..k-1 */
            int n = k - k0, j, r0 = k0, r1;
            double m = segremix__sum(n, X + k0), M = m, me, s = 0.0;
            for (r1 = k0 + 1; r1 <= k; r1++) {
                int nr = r1 - r0;
                if (r1 < k && !(segremix__face(DF, p->D, nz, r1) == 0.0)) continue;
                /* the region r0..r1-1, walls at faces r0 and r1 */
                if (M >= (double)nr || M <= 0.0) {
                    for (j = r0; j < r1; j++) tmp[j] = M > 0.0 ? 1.0 : 0.0;
                } else if (nr == 1) {
                    tmp[r0] = M;
                } else {
                    for (j = r0; j < r1; j++) {
                        double Sl = 0.5 * (segremix__rface(SF, p->S, nz, j, r0, r1) +
                                           segremix__rface(SF, p->S, nz, j + 1, r0, r1));
                        double Dl = 0.5 * (segremix__rface(DF, p->D, nz, j, r0, r1) +
                                           segremix__rface(DF, p->D, nz, j + 1, r0, r1));
                        a[j] = Sl > 0.0 ? (Dl > 0.0 ? Sl * h / Dl : DBL_MAX) : 0.0;
                    }
                    segremix__steady_part(nr, a + r0, dz, p->kappa, M / (double)nr, tmp + r0);
                }
                M -= (double)nr;
                r0 = r1;
            }
            me = segremix__sum(n, tmp + k0);
            for (j = k0; j < k; j++) s += tmp[j] * (1.0 - tmp[j]);
            if (s > 0.0)
                for (j = k0; j < k; j++) tmp[j] += (m - me) * (tmp[j] * (1.0 - tmp[j]) / s);
            k0 = k;
        }
    }
    memcpy(X, tmp, (size_t)nz * sizeof(double));
    segremix__bound(nz, X);
}

/* The face arrays of a grid of n layers for the sub-step length tau: CF[j] = S_j tau/dzn,
   RF[j] = D_j tau/dzn^2 at its faces j = 1..n-1; on a coarse grid (n < nz) a face's S and
   D are interpolated linearly between the fine faces around it (never the walls). */
static void segremix__var_faces(const segremix_params *p, int nz, int n, double dzn, double tau,
                                const double *SF, const double *DF, double *CF, double *RF)
{
    int j;
    CF[0] = RF[0] = 0.0;
    for (j = 1; j < n; j++) {
        double Sj, Dj;
        if (n == nz) {
            Sj = SF ? SF[j] : p->S;
            Dj = DF ? DF[j] : p->D;
        } else {
            double t = (double)j * (double)nz / (double)n, fl = SEGREMIX_CEIL(t) - 1.0, th;
            int i0;
            if (fl < 1.0) fl = 1.0;
            if (fl > (double)(nz - 2)) fl = (double)(nz - 2);
            i0 = (int)fl;
            th = segremix__min(1.0, segremix__max(0.0, t - fl));
            Sj = SF ? SF[i0] + th * (SF[i0 + 1] - SF[i0]) : p->S;
            Dj = DF ? DF[i0] + th * (DF[i0 + 1] - DF[i0]) : p->D;
        }
        CF[j] = Sj * tau / dzn;
        RF[j] = Dj * tau / dzn / dzn;
    }
}

/* the sub-steps of one grid (n layers) with the face arrays in w->cf, w->rf; c and r the
   largest of them (they choose the scheme as in segremix__substeps) */
static void segremix__var_substeps(int order, int n, double c, double r, int nsub, double *X,
                                   segremix__ws *w)
{
    int s;
#ifndef SEGREMIX_NO_ORDER2
    if (order == 2) {
        segremix__order2(n, c, r, nsub, X, w);
        return;
    }
#else
    (void)order;
#endif
    segremix__k_start(1, n, X, w->G, w->Q, w->ERR);
    if (r > 0.0) segremix__var_pivots(n, w->rf, 1.0, w->INV);
    for (s = 0; s < nsub; s++)
        segremix__var_sub(n, w->cf, w->kap, w->ps, c > 0.0, r > 0.0, X, w->G, w->Q, w->INV, w->ERR);
    segremix__k_finish(1, n, X, w->ERR, 1u);
}

static void segremix__advance_var(const segremix_params *p, int nz, double h, double dt,
                                  double *phi, const double *w, const double *SF,
                                  const double *DF, double *work)
{
    segremix_params q = *p;
    segremix__plan pl;
    segremix__ws ws;
    double *X;
    int k;
    /* the planner sees the largest S and D of the faces: the Courant bound is
       tau max(S_k)/dz <= courant, and relax_after compares max(S_k) dt/h */
    if (SF) for (q.S = 0.0, k = 1; k < nz; k++) q.S = segremix__max(q.S, SF[k]);
    if (DF) for (q.D = 0.0, k = 1; k < nz; k++) q.D = segremix__max(q.D, DF[k]);
    if (nz == 1) q.S = q.D = 0.0;
    segremix__plan_call(&q, nz, h, dt, &pl);
    if (!segremix__begin(p, nz, dt, &pl, phi, w, work, &ws)) return;
    X = ws.X;
    if (pl.kind == SEGREMIX__P_COARSE) {
        /* a coarse layer would join layers across a closed face (S = D = 0): then each
           part between closed faces is stepped as a column of its own, of its own depth
           (the face is a wall to it, as it is to the explicit scheme); w was applied to
           the whole column above. A part has no closed face inside, so this recurses once. */
        int k0 = 0, k1 = 1;
        while (k1 < nz && !segremix__closed(p, SF, DF, nz, k1)) k1++;
        if (k1 < nz) {
            memcpy(phi, X, (size_t)nz * sizeof(double));
            for (k = k1; k <= nz; k++)
                if (k == nz || segremix__closed(p, SF, DF, nz, k)) {
                    int n = k - k0;
                    segremix__advance_var(p, n, h * ((double)n / (double)nz), dt, phi + k0, NULL,
                                          SF ? SF + k0 : NULL, DF ? DF + k0 : NULL, work);
                    k0 = k;
                }
            return;
        }
    }
    if (pl.kind == SEGREMIX__P_EQ) {
        segremix__equilibrium_var(p, nz, h, SF, DF, X, ws.FA, ws.TMP);
    } else if (pl.kind == SEGREMIX__P_EXPL || pl.kind == SEGREMIX__P_COARSE) {
        double tau = dt / (double)pl.nsub;
        int n = pl.kind == SEGREMIX__P_EXPL ? nz : pl.nc;
        double dzn = h / (double)n, *Y = X;
        if (n < nz) { /* the coarse grid of the planner, between exact remaps */
            segremix__faces(nz, h, ws.FA);
            segremix__remap(nz, ws.FA, X, n, dzn, ws.XC);
            Y = ws.XC;
        }
        segremix__var_faces(p, nz, n, dzn, tau, SF, DF, ws.FA, ws.TMP);
        ws.cf = ws.FA;
        ws.rf = ws.TMP;
        /* the planner's order (order 2 makes order-1 sub-steps where its own would not
           pay) and, on the coarse grid, the remap back of segremix_step (issue 10) */
        segremix__var_substeps(pl.order, n, pl.c, pl.r, pl.nsub, Y, &ws);
        if (n < nz) {
            /* the fronts as segremix_step, where the largest D is below a quarter layer of
               the smallest S (uniform faces: segremix_step's own test) */
            double smin = p->S;
            if (SF) for (smin = SF[1], k = 2; k < nz; k++) smin = segremix__min(smin, SF[k]);
            segremix__remap_linear(n, ws.XC, nz, ws.FB, X);
            if (q.D <= 0.25 * smin * (h / (double)nz)) segremix__remap_fronts(n, ws.XC, nz, X);
            segremix__bound(nz, X);
        }
    } else { /* SEGREMIX__P_BOUND */
        segremix__bound(nz, X);
    }
    memcpy(phi, X, (size_t)nz * sizeof(double));
}

/* nonzero when an interior face value (1..nz-1) is NaN, Inf or negative */
static int segremix__bad_faces(int nz, const double *F)
{
    int k;
    if (!F) return 0;
    for (k = 1; k < nz; k++)
        if (!segremix__finite(F[k]) || !(F[k] >= 0.0)) return 1;
    return 0;
}

SEGREMIX_DEF int segremix_step_var(const segremix_params *p, int nz, double h, double dt,
                                   double *phi, const double *w, const double *S_face,
                                   const double *D_face, void *work)
{
    size_t nf = ((size_t)nz + 1) * sizeof(double), nphi = (size_t)nz * sizeof(double);
    int rc = segremix__check(p, nz, h, dt, phi, w, work);
    if (rc != SEGREMIX_OK) return rc;
    /* overlap first: face arrays inside phi or work are refused before any is read */
    if (segremix__overlap(S_face, nf, phi, nphi) || segremix__overlap(D_face, nf, phi, nphi) ||
        segremix__overlap(S_face, nf, work, segremix_work_size(nz)) ||
        segremix__overlap(D_face, nf, work, segremix_work_size(nz)))
        return SEGREMIX_ERR_ALIAS;
    if (segremix__bad_faces(nz, S_face) || segremix__bad_faces(nz, D_face)) return SEGREMIX_ERR_PARAMS;
    segremix__advance_var(p, nz, h, dt, phi, w, S_face, D_face, (double *)work);
    return SEGREMIX_OK;
}
#endif /* SEGREMIX_NO_VAR */


/* ==== exact solutions: implementation ==== */
#ifndef SEGREMIX_NO_EXACT
#if !defined(SEGREMIX_SIN) || !defined(SEGREMIX_ERFC)
#include <math.h>
#endif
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

SEGREMIX_DEF int segremix_profile_shear(int kind, double alpha, int nz, double *g)
{
    int k;
    if (!g) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    if (kind != SEGREMIX_PROFILE_PLUG && kind != SEGREMIX_PROFILE_LINEAR &&
        kind != SEGREMIX_PROFILE_BAGNOLD) return SEGREMIX_ERR_PARAMS;
    if (kind == SEGREMIX_PROFILE_LINEAR && !(alpha >= 0.0 && alpha <= 1.0)) return SEGREMIX_ERR_PARAMS;
    for (k = 0; k <= nz; k++) {
        double y = (double)(nz - k) / (double)nz; /* 1 - zeta, exact at the surface */
        g[k] = kind == SEGREMIX_PROFILE_PLUG ? 0.0
             : kind == SEGREMIX_PROFILE_LINEAR ? 2.0 * (1.0 - alpha) : 2.5 * SEGREMIX_SQRT(y);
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
    int k, j;
    double dz;
    if (!t) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    if (segremix__overlap(w, ((size_t)nz + 1) * sizeof(double), t, (size_t)nz * sizeof(double)))
        return SEGREMIX_ERR_ALIAS;
    if (!(h >= 0.0) || !segremix__finite(h)) return SEGREMIX_ERR_DEPTH;
    if (!(dt >= 0.0) || !segremix__finite(dt)) return SEGREMIX_ERR_DT;
    /* the thickness test of segremix_step itself (segremix__bad_w), then the same
       expressions branch-free: the walls' faces enter as 0.0 */
    if (w && segremix__bad_w(nz, h, dt, w, 1)) return SEGREMIX_ERR_W;
    dz = h / (double)nz;
    if (!w || nz == 1) {
        for (k = 0; k < nz; k++) t[k] = dz + dt * (0.0 - 0.0);
        return SEGREMIX_OK;
    }
    t[0] = dz + dt * (w[1] - 0.0);
    for (k = 1; k + SEGREMIX__B < nz; k += SEGREMIX__B) /* (blocks: vectorised at -O2) */
        for (j = 0; j < SEGREMIX__B; j++) t[k + j] = dz + dt * (w[k + j + 1] - w[k + j]);
    for (; k + 1 < nz; k++) t[k] = dz + dt * (w[k + 1] - w[k]);
    t[nz - 1] = dz + dt * (0.0 - w[nz - 1]);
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
    if (!p || !phi) return SEGREMIX_ERR_NULL;
    if (nz < 1) return SEGREMIX_ERR_SIZE;
    if (!(p->S >= 0.0) || !(p->D >= 0.0) || !segremix__finite(p->S) || !segremix__finite(p->D) ||
        !segremix__finite(p->phi_tol) || !(p->phi_tol >= 0.0) || segremix__bad_kappa(p->kappa))
        return SEGREMIX_ERR_PARAMS;
    if (!(h >= 0.0) || !segremix__finite(h)) return SEGREMIX_ERR_DEPTH;
    if (segremix__bad_phi(nz, phi, 1, p->phi_tol)) return SEGREMIX_ERR_PHI;
    if (h == 0.0 || nz == 1) return SEGREMIX_OK;
    m = segremix__sum(nz, phi) / (double)nz;
    if (m < 0.0) m = 0.0; /* within phi_tol of the range */
    if (m > 1.0) m = 1.0;
    /* no segregation: uniform; D = 0: sharp (S h may underflow, and 0/0 is NaN) */
    z0 = p->S > 0.0 ? (p->D > 0.0 ? p->D / (p->S * h) : 0.0) : 1e300;
    if (p->kappa != 0.0) {
        /* the layers are their own scratch: the steady state is written in place, then the
           closed form's round-off in the mean handed to the layers that are not pure */
        double me, s = 0.0, mm = segremix__sum(nz, phi);
        int k;
        segremix__steady_k(nz, z0, p->kappa, m, phi);
        me = segremix__sum(nz, phi);
        for (k = 0; k < nz; k++) s += phi[k] * (1.0 - phi[k]);
        if (s > 0.0 && m > 0.0 && m < 1.0)
            for (k = 0; k < nz; k++) phi[k] += (mm - me) * (phi[k] * (1.0 - phi[k]) / s);
        segremix__bound(nz, phi);
        return SEGREMIX_OK;
    }
    return segremix_steady_state(nz, z0, m, phi);
}
/* ---- the depth-mean closure: segremix_mean_flux ----
   F = int_0^1 g phi dzeta with phi the steady state (3.4), g = u/ubar. Where the layer is
   well inside the column, Sommerfeld's expansion (in segremix_mean_flux); else split at the
   centre c of the logistic: F = G(c) - int_0^c g (1-phi) + int_c^1 g phi, G = int_0 g.
   Both corrections have the integrand g(zeta) sigma(x), sigma(x) = 1/(1+e^x), where
   x = |zeta - c|/z0 grows from the split; sigma is analytic in |Im x| < pi and decays
   like e^-x. Each side is a composite 12-point Gauss-Legendre rule on the x panels
   [0,2], [2,6], [6,16], [16,36] (BAGNOLD: [0,1], [1,3], [3,8], [8,18], [18,36]; beyond
   36, sigma < 2.4e-16), shortened where the side ends; the panels are sized from the
   Bernstein ellipses around the poles at x = +-i pi and from the e^-x growth, and the
   errors are measured in tests/test_meanflux.c against an independent long-double
   quadrature. The same nodes give dF = int g w / int w with
   w = phi (1 - phi), scaled by e^{x_s} so that the limits phibar -> 0, 1 stay finite.
   Bagnold's (1-zeta)^{3/2} is not analytic at the surface: the panel that ends there
   maps y = 1 - zeta = l s^2 (2 - s), which makes it smooth; a panel is extended to the
   surface rather than end within half its length of it, and when c lies within z0/2 of
   the surface the split moves to the surface, so no other panel sees the branch point
   closer than its own length. Unshortened panels take e^-x from a table (no exp). */
static const double segremix__mf_x[12] = {
    0.0092196828766403748, 0.047941371814762573, 0.11504866290284765, 0.20634102285669129,
    0.31608425050090988, 0.43738329574426554, 0.56261670425573451, 0.68391574949909006,
    0.79365897714330869, 0.88495133709715235, 0.95205862818523745, 0.99078031712335968};
static const double segremix__mf_w[12] = {
    0.023587668193255914, 0.053469662997659213, 0.080039164271673111, 0.10158371336153296,
    0.1167462682691774, 0.12457352290670139, 0.12457352290670139, 0.1167462682691774,
    0.10158371336153296, 0.080039164271673111, 0.053469662997659213, 0.023587668193255914};
static const double segremix__mf_sy[12] = {
    0.00016922140811529801, 0.0044865630062144732, 0.024949583153693482, 0.076367932578299866,
    0.16823876534574606, 0.29893505631457151, 0.45498579533727862, 0.61558623756806596,
    0.7598676622785544, 0.87323794877919192, 0.94987044031050427, 0.9906960982675902};
static const double segremix__mf_sw[12] = {
    0.00086386824616400645, 0.0098849559471558112, 0.033655353398902139, 0.070868276493249449,
    0.11261452931337933, 0.14645121728223628, 0.16205198416612404, 0.15555748417327453,
    0.1305302152135831, 0.095277720011940514, 0.058227800955653365, 0.024016594798337447};
static const double segremix__mf_s32[12] = {
    2.201318872022971e-06, 0.00030051811536789135, 0.003940895700776938, 0.021104086118203774,
    0.069006358297243039, 0.16344260366172619, 0.30689990732243116, 0.4829846771828763,
    0.66237959292555415, 0.81601642648642292, 0.92575605046783138, 0.98607665888373108};
/* e^-x at the nodes of the unshortened panels: 4 panels (PLUG, LINEAR), 5 (BAGNOLD) */
static const double segremix__mf_ex4[48] = {
    0.98172959922188852, 0.90857054550744298, 0.79445627764323157, 0.66187269463586207,
    0.53143812647712574, 0.41695933017811715, 0.32457669955196833, 0.25465858863710605,
    0.20447328365928311, 0.17034956742753318, 0.14895407286291346, 0.13785392978257804,
    0.13043519944690238, 0.11171933534016064, 0.085418322534874441, 0.059287066986531037,
    0.038222267972006667, 0.023528726902986234, 0.01425757667576716, 0.0087766280155902564,
    0.0056582766689862217, 0.0039272912174732741, 0.003002726671091467, 0.0025718719281682253,
    0.0022604376618376577, 0.0015347101883478723, 0.00078448223658145763, 0.00031485125765906449,
    0.00010507433509422798, 3.1239321335557999e-05, 8.9293492099453086e-06, 2.6547568351181105e-06,
    8.8596377654920786e-07, 3.5558078472555413e-07, 1.8175862218467508e-07, 1.2340389385483798e-07,
    9.35851932703267e-08, 4.3139471956264762e-08, 1.1271670910795605e-08, 1.8156533580225002e-09,
    2.0221593385108869e-10, 1.7874144030774385e-11, 1.4603659146829737e-12, 1.2908374824656043e-13,
    1.437652764573224e-14, 2.3157871537641084e-15, 6.0507904971902129e-16, 2.78920091785006e-16,
};
#define SEGREMIX__MF_Z0_UNIFORM 1e17 /* above: uniform (F = phibar) */
#define SEGREMIX__MF_Z0_SHARP 1e-200  /* below: sharp */
static const double segremix__mf_ex5[60] = {
    0.99082268808394192, 0.95318966921984782, 0.89132276849816394, 0.81355558792000326,
    0.72899802913116696, 0.64572388075563469, 0.56971633253046938, 0.50463708606988655,
    0.45218722191066291, 0.41273425763744542, 0.38594568641573579, 0.37128685646354093,
    0.36115813634321237, 0.33424442454611064, 0.29226413145453628, 0.24348935702927763,
    0.1955051609856033, 0.15339076537714463, 0.11940509484844924, 0.093683659277326775,
    0.075221517327066875, 0.062668103669037842, 0.054797141085018902, 0.050713626651702058,
    0.047544060216158, 0.03917537732234206, 0.028008610043725082, 0.017744048513771159,
    0.010250577305412022, 0.0055892147333554826, 0.0029882016682187479, 0.0016293424548320438,
    0.00094125648818438855, 0.00059630594892685256, 0.00042633158712987137, 0.00035128890368874162,
    0.00030591697120350595, 0.00020770043802617453, 0.00010616812568184298, 4.2610484132693211e-05,
    1.4220264900876097e-05, 4.2277824010672997e-06, 1.2084560044465721e-06, 3.5928226820504295e-07,
    1.199021586366661e-07, 4.8122626214329869e-08, 2.459835461405948e-08, 1.6700900927345388e-08,
    1.290108666177661e-08, 6.4258000490410734e-09, 1.9201242638395401e-09, 3.7125260410186457e-10,
    5.1496024314452634e-11, 5.8015306768252663e-12, 6.0891319360116606e-13, 6.8600025326797035e-14,
    9.5154310923877643e-15, 1.8397916419934475e-15, 5.4975700227833633e-16, 2.7382410992302629e-16,
};
static const double segremix__mf_brk4[5] = {0.0, 2.0, 6.0, 16.0, 36.0};
static const double segremix__mf_brk5[6] = {0.0, 1.0, 3.0, 8.0, 18.0, 36.0};

static double segremix__mf_g(int kind, double alpha, double z)
{
    if (kind == SEGREMIX_PROFILE_LINEAR) return alpha + 2.0 * (1.0 - alpha) * z;
    if (kind == SEGREMIX_PROFILE_BAGNOLD) {
        /* 1 - y^{3/2} = (1 - y)(1 + y + y^2)/(1 + y^{3/2}) with 1 - y = z itself: no
           cancellation near the base, where 1 - y sqrt(y) lost all of g (the fuzzer found
           dF = -8e-110 at phibar = 1e-17) */
        double zz = segremix__min(1.0, segremix__max(0.0, z)), y = 1.0 - zz;
        return (5.0 / 3.0) * zz * (1.0 + y + y * y) / (1.0 + y * SEGREMIX_SQRT(y));
    }
    return 1.0;
}

/* G(z) = int_0^z g: the flux of the sharp state with fines below z */
static double segremix__mf_G(int kind, double alpha, double z)
{
    if (kind == SEGREMIX_PROFILE_LINEAR) return alpha * z + (1.0 - alpha) * z * z;
    if (kind == SEGREMIX_PROFILE_BAGNOLD) {
        double y = segremix__max(0.0, 1.0 - z);
        return (5.0 / 3.0) * z - (2.0 / 3.0) * (1.0 - y * y * SEGREMIX_SQRT(y));
    }
    return z;
}

/* y^{3/2} for BAGNOLD's u/ubar = (5/3)(1 - y^{3/2}) at depths y >= 0 below the surface:
   two square roots an instruction where GCC or Clang targets SSE2 and SEGREMIX_SQRT is
   libm's, four where the CPU has AVX (SEGREMIX__DISPATCH; the same bits: a square root is
   correctly rounded either way; without -fno-math-errno neither compiler vectorises
   sqrt). The square roots bound the cost of BAGNOLD's split panels (about 1.4 ns a
   double two at a time here, 0.7 four at a time). Measured (make bench-meanflux,
   kappa = 0, z0 0.03..1): 306 -> 274 ns a call with SSE2. */
#if defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(SEGREMIX_NO_VECTOR_EXTENSIONS) && defined(SEGREMIX__SQRT_LIBM)
#define SEGREMIX__SQRTPD 1
typedef double segremix__v2d __attribute__((vector_size(16)));
#endif
/* p[k] = y[k]^{3/2} on n (a multiple of 4) doubles y >= 0 */
#if defined(SEGREMIX__SQRTPD) && defined(SEGREMIX__DISPATCH)
typedef double segremix__v4d __attribute__((vector_size(32)));
__attribute__((target("avx"))) static void segremix__mf_y32_avx(int n, const double *y, double *p)
{
    int k;
    for (k = 0; k < n; k += 4) {
        segremix__v4d a, b;
        memcpy(&a, y + k, sizeof a);
        b = a * __builtin_ia32_sqrtpd256(a);
        memcpy(p + k, &b, sizeof b);
    }
}
#endif
static void segremix__mf_y32(int n, const double *y, double *p)
{
    int k;
#if defined(SEGREMIX__SQRTPD) && defined(SEGREMIX__DISPATCH)
    if (__builtin_cpu_supports("avx")) {
        segremix__mf_y32_avx(n, y, p);
        return;
    }
#endif
#ifdef SEGREMIX__SQRTPD
    for (k = 0; k < n; k += 2) {
        segremix__v2d a, b;
        memcpy(&a, y + k, sizeof a);
        b = a * __builtin_ia32_sqrtpd(a);
        memcpy(p + k, &b, sizeof b);
    }
#else
    for (k = 0; k < n; k++) p[k] = y[k] * SEGREMIX_SQRT(y[k]);
#endif
}

static void segremix__mf_bag12(const double *y, double *gv)
{
    double p[12];
    int k;
    segremix__mf_y32(12, y, p);
    for (k = 0; k < 12; k++) gv[k] = (5.0 / 3.0) * (1.0 - p[k]);
}

/* e^x (x <= 0; 0 below -708), e^x - 1 (0 <= x <= 700) and ln(1 + x) (x >= 0, finite) in place
   on n (even) doubles, for the nodes of segremix_mean_flux's panels: without the calls, two
   an instruction where GCC or Clang target SSE2 (four with AVX2, chosen at run time), and
   the same arithmetic in the plain loop elsewhere; where doubles are evaluated in a wider format
   (FLT_EVAL_METHOD != 0, x87) libm's calls instead (SEGREMIX_EXP, _EXPM1, _LOG1P).
   Cody-Waite reduction by k ln 2, k = nearest integer of x/ln 2 (by adding 1.5 2^52, which
   needs double evaluation), e^r - 1 to r^13/13! (|r| <= ln2/2: the
   remainder is below 5e-18 relative) by Estrin's scheme, 2^k from k's bits; the logarithm of
   u = 1 + x as k ln 2 + 2 atanh((m - 1)/(m + 1)), m in [sqrt(1/2), sqrt(2)), to s^23/23
   (|s| <= 0.172: 3e-18 relative), plus the rounding of 1 + x, (x - (u - 1))/u. Errors
   against long double over 4e6 random points: at most 1.1 ulp (exp), 2.1 (expm1), 1.9
   (log1p). */
#if defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__)) && \
    !defined(SEGREMIX_NO_VECTOR_EXTENSIONS) && defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD == 0
#define SEGREMIX__MFV 1
typedef double segremix__vd __attribute__((vector_size(16)));
typedef unsigned long long segremix__vi __attribute__((vector_size(16)));
#define SEGREMIX__MF_T segremix__vd
#define SEGREMIX__MF_N 2
#else
#define SEGREMIX__MF_T double
#define SEGREMIX__MF_N 1
#if !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#define SEGREMIX__MF_LIBM 1
#endif
#endif
#define SEGREMIX__MF_SHIFT 6755399441055744.0 /* 1.5 2^52 */

/* r (e^r - 1)/r to r^13/13!, Estrin; T: a double or a vector of two */
#define SEGREMIX__MF_EXPPOLY(T, r, p)                                                            \
    do {                                                                                         \
        T r2_ = (r) * (r), r4_ = r2_ * r2_;                                                      \
        T b0_ = (1.0 + (r) * (1.0 / 2)) + r2_ * (1.0 / 6 + (r) * (1.0 / 24));                    \
        T b1_ = (1.0 / 120 + (r) * (1.0 / 720)) + r2_ * (1.0 / 5040 + (r) * (1.0 / 40320));      \
        T b2_ = (1.0 / 362880 + (r) * (1.0 / 3628800)) + r2_ * (1.0 / 39916800 + (r) * (1.0 / 479001600)); \
        (p) = (r) * ((b0_ + r4_ * b1_) + (r4_ * r4_) * (b2_ + r4_ * (1.0 / 6227020800.0)));     \
    } while (0)

/* bits of a T as integers and back */
#ifdef SEGREMIX__MFV
#define SEGREMIX__MF_I segremix__vi
#else
#define SEGREMIX__MF_I unsigned long long
#endif

static SEGREMIX__MF_I segremix__mf_bits(SEGREMIX__MF_T v)
{
    SEGREMIX__MF_I b;
    memcpy(&b, &v, sizeof b);
    return b;
}
static SEGREMIX__MF_T segremix__mf_from(SEGREMIX__MF_I b)
{
    SEGREMIX__MF_T v;
    memcpy(&v, &b, sizeof v);
    return v;
}
/* all ones where c (a comparison's result: -1 or 0 per lane; 1 or 0 in the plain code) */
#ifdef SEGREMIX__MFV
#define SEGREMIX__MF_MASK(c) ((segremix__vi)(c))
#else
#define SEGREMIX__MF_MASK(c) (0 - (unsigned long long)(c))
#endif

/* The loop of segremix__mf_vmath for T (a double or a vector of N of them), I (its bits as
   integers), BITS and FROM (a T as I and back), MASK (all ones where a comparison holds):
   one source for the SSE2 vectors, the plain doubles and the AVX2 vectors. */
#define SEGREMIX__MF_VMATH_LOOP(T_, I_, N_, BITS_, FROM_, MASK_)                                     \
    for (i = 0; i < n; i += N_) {                                                                    \
        T_ x, t, k, r, p, sc, y;                                                                     \
        memcpy(&x, a + i, sizeof x);                                                                 \
        if (which < 2) {                                                                             \
            t = x * 1.4426950408889634 + SEGREMIX__MF_SHIFT;                                         \
            k = t - SEGREMIX__MF_SHIFT;                                                              \
            r = (x - k * ln2hi) - k * ln2lo;                                                         \
            SEGREMIX__MF_EXPPOLY(T_, r, p);                                                          \
            sc = FROM_((BITS_(t) + 1023) << 52);                                                     \
            if (which == 0)                                                                          \
                y = FROM_(BITS_(sc + sc * p) & MASK_(x >= -708.0));                                  \
            else                                                                                     \
                y = (sc - 1.0) + sc * p;                                                             \
        } else {                                                                                     \
            T_ u = 1.0 + x, c = (x - (u - 1.0)) / u, m, f, sv, z, z2, z4, R;                         \
            I_ b = BITS_(u), big;                                                                    \
            /* the exponent of u as a double, exactly: 2^52 + e - 2^52 */                            \
            k = FROM_(((b >> 52) & 0x7ff) | 0x4330000000000000ULL) - (4503599627370496.0 + 1023.0);  \
            m = FROM_((b & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);                          \
            big = MASK_(m > 1.4142135623730951);                                                     \
            m = m * FROM_((big & 0x3fe0000000000000ULL) | (~big & 0x3ff0000000000000ULL));           \
            k = k + FROM_(big & 0x3ff0000000000000ULL);                                              \
            f = m - 1.0;                                                                             \
            sv = f / (2.0 + f);                                                                      \
            z = sv * sv;                                                                             \
            z2 = z * z;                                                                              \
            z4 = z2 * z2;                                                                            \
            R = z * (((1.0 / 3 + z * (1.0 / 5)) + z2 * (1.0 / 7 + z * (1.0 / 9))) +                  \
                     z4 * ((1.0 / 11 + z * (1.0 / 13)) + z2 * (1.0 / 15 + z * (1.0 / 17))) +         \
                     (z4 * z4) * ((1.0 / 19 + z * (1.0 / 21)) + z2 * (1.0 / 23)));                   \
            y = k * ln2hi + ((k * ln2lo + c) + (2.0 * sv + 2.0 * sv * R));                           \
        }                                                                                            \
        memcpy(a + i, &y, sizeof y);                                                                 \
    }

/* which: 0 e^x, 1 e^x - 1, 2 ln(1 + x) */
#ifndef SEGREMIX__MF_LIBM
static void segremix__mf_vmath_k(int which, int n, double *a)
{
    const double ln2hi = 6.93147180369123816490e-01, ln2lo = 1.90821492927058770002e-10;
    int i;
    SEGREMIX__MF_VMATH_LOOP(SEGREMIX__MF_T, SEGREMIX__MF_I, SEGREMIX__MF_N, segremix__mf_bits,
                            segremix__mf_from, SEGREMIX__MF_MASK);
}
#endif
#if defined(SEGREMIX__MFV) && defined(SEGREMIX__DISPATCH)
/* the same with four lanes where the CPU has AVX2 (no fused multiply-add is formed: the
   same bits) */
#define SEGREMIX__MF_AVX2 1
typedef double segremix__vd4 __attribute__((vector_size(32)));
typedef unsigned long long segremix__vi4 __attribute__((vector_size(32)));
__attribute__((target("avx2"))) static inline segremix__vi4 segremix__mf_bits4(segremix__vd4 v)
{
    segremix__vi4 b;
    memcpy(&b, &v, sizeof b);
    return b;
}
__attribute__((target("avx2"))) static inline segremix__vd4 segremix__mf_from4(segremix__vi4 b)
{
    segremix__vd4 v;
    memcpy(&v, &b, sizeof v);
    return v;
}
#define SEGREMIX__MF_MASK4(c) ((segremix__vi4)(c))
__attribute__((target("avx2"))) static void segremix__mf_vmath_avx2(int which, int n, double *a)
{
    const double ln2hi = 6.93147180369123816490e-01, ln2lo = 1.90821492927058770002e-10;
    int i;
    SEGREMIX__MF_VMATH_LOOP(segremix__vd4, segremix__vi4, 4, segremix__mf_bits4,
                            segremix__mf_from4, SEGREMIX__MF_MASK4);
}
#endif
static void segremix__mf_vmath(int which, int n, double *a)
{
#ifdef SEGREMIX__MF_LIBM
    int i;
    for (i = 0; i < n; i++)
        a[i] = which == 0 ? (a[i] >= -708.0 ? SEGREMIX_EXP(a[i]) : 0.0)
                          : (which == 1 ? SEGREMIX_EXPM1(a[i]) : SEGREMIX_LOG1P(a[i]));
    return;
#else
#ifdef SEGREMIX__MF_AVX2
    if (__builtin_cpu_supports("avx2")) {
        int n4 = n / 4 * 4;
        segremix__mf_vmath_avx2(which, n4, a);
        if (n4 < n) segremix__mf_vmath_k(which, n - n4, a + n4);
        return;
    }
#endif
    segremix__mf_vmath_k(which, n, a);
#endif
}

/* BAGNOLD's standard panels (segremix__mf_brk5) of a side that starts at the centre
   (x_s = 0, emxs = 1): the weight times sigma(x) (pa) and times sigma (1 - sigma) (pb) at
   the nodes, from long double: such a panel needs no exp and no divide */
static const double segremix__mf_pa[60] = {
    0.011739466776605516, 0.026094101965219229, 0.037720018325352413, 0.045570148606100792,
    0.049223768935940347, 0.048878247190398717, 0.045212991118208118, 0.039155286795951344,
    0.031631497952367013, 0.023383665306478611, 0.014889750724228202, 0.0063865493448721647,
    0.012517102984440245, 0.026789599282615442, 0.036204017830128062, 0.039782492566140609,
    0.038183855189076542, 0.033134352377336689, 0.026576104373178609, 0.020000696774890074,
    0.01421340799385803, 0.0094402055107180201, 0.0055555415405036329, 0.0022769595215948184,
    0.0053527749310492241, 0.010078636719767164, 0.010903535818710671, 0.0088554010250823621,
    0.0059228703991613275, 0.0034619910367711948, 0.0018557088126587426, 0.00094955111272990536,
    0.00047763207219011638, 0.00023849693187238504, 0.00011393045929192468, 4.1415881561284389e-05,
    7.2136612300393414e-05, 0.00011103366251691713, 8.496705972517095e-05, 4.3283467733801477e-05,
    1.6601392533564934e-05, 5.266675211482292e-06, 1.5054143982895901e-06, 4.1944848998184008e-07,
    1.2180105053955254e-07, 3.8516945993994116e-08, 1.3152656991573038e-08, 3.9393530302358847e-09,
    5.4775178565217406e-09, 6.1845364962856331e-09, 2.7663325394469082e-09, 6.7883792590449632e-10,
    1.0821543604382839e-10, 1.3008908063866144e-11, 1.3653803100819846e-12, 1.4415834528133312e-13,
    1.7399030842809501e-14, 2.6505969382649607e-15, 5.2911578956366799e-16, 1.1625970046720358e-16};
static const double segremix__mf_pb[60] = {
    0.0058967917368392617, 0.013359737856714068, 0.019943723490044283, 0.025127516856743248,
    0.028469534439362908, 0.029700150652220137, 0.028803287690408547, 0.026023077031967219,
    0.021781969621485178, 0.016552062201410589, 0.010743386894716878, 0.0046573401580925653,
    0.0091959212160813118, 0.020078479467305139, 0.028015958153522248, 0.031992628116401273,
    0.031939515139856739, 0.028727776718848758, 0.023741275160782272, 0.018287460551532728,
    0.013219050925609887, 0.0088834938002977093, 0.0052669288947720461, 0.0021670600474182305,
    0.0051098327357654945, 0.0096986869971235571, 0.010606463518089505, 0.0087010098835891541,
    0.0058627735853010714, 0.0034427487745969758, 0.0018501801013932541, 0.00094800648551559869,
    0.00047718292066998501, 0.00023835479948749539, 0.00011388190783741098, 4.1401337730741708e-05,
    7.2114551235299805e-05, 0.00011101060556551563, 8.49580398893143e-05, 4.3281623482870822e-05,
    1.6601156460722398e-05, 5.2666529452196575e-06, 1.5054125790647199e-06, 4.1944833928148935e-07,
    1.2180103593534538e-07, 3.8516944140457613e-08, 1.3152656668039326e-08, 3.9393529644451416e-09,
    5.4775177858558084e-09, 6.1845364565450384e-09, 2.766332534135206e-09, 6.78837925652476e-10,
    1.0821543603825572e-10, 1.3008908063790673e-11, 1.3653803100811532e-12, 1.4415834528132323e-13,
    1.7399030842809337e-14, 2.6505969382649555e-15, 5.291157895636677e-16, 1.1625970046720356e-16};
/* The same for [0,3] as one panel (segremix__mf_side), with its nodes x (qx), in place of
   [0,1] and [1,3] where the side goes on 1.5 past it: sigma's poles at Im x = +-pi lie on the
   Bernstein ellipse of rho = 4.8 of [0,3] (12 nodes: rho^-24 = 5e-17) */
static const double segremix__mf_qx[12] = {
    0.027659048629921124, 0.14382411544428772, 0.34514598870854296, 0.61902306857007383,
    0.9482527515027297, 1.3121498872327966, 1.6878501127672034, 2.0517472484972701,
    2.3809769314299261, 2.6548540112914569, 2.8561758845557121, 2.9723409513700787};
static const double segremix__mf_qa[12] = {
    0.034892224135687315, 0.074446745938200776, 0.099543107573634951, 0.10666401802143247,
    0.09779940320023997, 0.07927633989354449, 0.058322376197566986, 0.039883776821096249,
    0.025792567145329948, 0.015773429674748225, 0.0087203065668040921, 0.0034455338179176895};
static const double segremix__mf_qb[12] = {
    0.017687368118548475, 0.039895577605423338, 0.058276517000620011, 0.069331220062684371,
    0.070490255455805312, 0.062459662961792006, 0.049220657293039517, 0.035341973823598112,
    0.023609617083972741, 0.014737265750215254, 0.0082462449378614931, 0.0032777667288728476};
/* One side of the split: zeta = zs + dir o, o in [0, len], x = xs + o/z0 (xs >= -1/2),
   emxs = e^{-xs}. Adds int g sigma(x) do to s[0], int g w~ do to s[1], int w~ do to s[2],
   w~ = e^{xs} sigma(x)(1 - sigma(x)) = r / (1 + e^-x)^2 with r = e^{-(x - xs)}.
   Per panel: the nodes (o, weight, g, r) first, then one loop of sums without calls. */
static void segremix__mf_side(int kind, double alpha, double z0, double zs, double dir,
                              double len, double emxs, int j0, double *s)
{
    int j, k;
    int surf_end = dir > 0.0 ? 1 : (zs >= 1.0 ? -1 : 0); /* where the surface is, if at all */
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, iz0 = 1.0 / z0;
    double g0 = segremix__mf_g(kind, alpha, zs), g1 = dir * 2.0 * (1.0 - alpha); /* LINEAR */
    /* Bagnold's surface panel needs the finer start (1e-12 at z0 ~ 0.3 with the other) */
    int np = kind == SEGREMIX_PROFILE_BAGNOLD ? 5 : 4;
    const double *brk = np == 5 ? segremix__mf_brk5 : segremix__mf_brk4;
    const double *ex = np == 5 ? segremix__mf_ex5 : segremix__mf_ex4;
    if (np == 5 && j0 == 0 && emxs == 1.0 && surf_end >= 0 && len - 3.0 * z0 >= 1.5 * z0) {
        /* BAGNOLD's [0,1] and [1,3] as one panel where the side goes on 1.5 past it (the
           tables of segremix__mf_qx) */
        double y[12], gv[12], t0 = 0.0, t1 = 0.0, t2 = 0.0;
        for (k = 0; k < 12; k++) y[k] = segremix__max(0.0, (1.0 - zs) - dir * z0 * segremix__mf_qx[k]);
        segremix__mf_bag12(y, gv);
        for (k = 0; k < 12; k++) {
            t0 += segremix__mf_qa[k] * gv[k];
            t1 += segremix__mf_qb[k] * gv[k];
            t2 += segremix__mf_qb[k];
        }
        s0 += z0 * t0;
        s1 += z0 * t1;
        s2 += z0 * t2;
        j0 = 2;
    }
    for (j = j0; j < np; j++) {
        double a = z0 * brk[j], b = z0 * brk[j + 1], l;
        double o[12], wt[12], gv[12], r[12];
        int tab = 1, map = 0;
        if (a >= len) break;
        if (b >= len || (j < np - 1 && len - b < 0.5 * (b - a))) { b = len; tab = 0; }
        l = b - a;
        if (kind == SEGREMIX_PROFILE_BAGNOLD &&
            ((surf_end > 0 && b >= len) || (surf_end < 0 && j == 0))) map = surf_end;
        if (map == 0) {
            for (k = 0; k < 12; k++) {
                o[k] = a + l * segremix__mf_x[k];
                wt[k] = l * segremix__mf_w[k];
            }
            if (kind == SEGREMIX_PROFILE_LINEAR) {
                for (k = 0; k < 12; k++) gv[k] = g0 + g1 * o[k];
            } else {
                double y[12];
                for (k = 0; k < 12; k++) y[k] = segremix__max(0.0, (1.0 - zs) - dir * o[k]);
                segremix__mf_bag12(y, gv);
            }
        } else {
            /* y = distance below the surface = l sy, dy = l sw ds, y^{3/2} = l^{3/2} s32 */
            double l32 = l * SEGREMIX_SQRT(l);
            for (k = 0; k < 12; k++) {
                double y = l * segremix__mf_sy[k];
                o[k] = map > 0 ? len - y : y;
                wt[k] = l * segremix__mf_sw[k];
                gv[k] = (5.0 / 3.0) * (1.0 - l32 * segremix__mf_s32[k]);
            }
        }
        if (tab && !map && emxs == 1.0 && np == 5) {
            /* from the centre: the tabulated weights */
            const double *pa = segremix__mf_pa + 12 * j, *pb = segremix__mf_pb + 12 * j;
            double t0 = 0.0, t1 = 0.0, t2 = 0.0;
            for (k = 0; k < 12; k++) {
                t0 += pa[k] * gv[k];
                t1 += pb[k] * gv[k];
                t2 += pb[k];
            }
            s0 += z0 * t0;
            s1 += z0 * t1;
            s2 += z0 * t2;
            if (b >= len) break;
            continue;
        }
        if (tab && !map)
            for (k = 0; k < 12; k++) r[k] = ex[12 * j + k];
        else if (!map) {
            /* the nodes are symmetric, x_{11-k} = 1 - x_k: e^{-L x_{11-k}} = e^{-L} / e^{-L x_k} */
            double L = l * iz0, ev[8];
            for (k = 0; k < 6; k++) ev[k] = -L * segremix__mf_x[k];
            ev[6] = -a * iz0;
            ev[7] = -L;
            segremix__mf_vmath(0, 8, ev);
            for (k = 0; k < 6; k++) {
                r[k] = ev[6] * ev[k];
                r[11 - k] = ev[6] * (ev[7] / ev[k]);
            }
        } else {
            for (k = 0; k < 12; k++) r[k] = -o[k] * iz0;
            segremix__mf_vmath(0, 12, r);
        }
        for (k = 0; k < 12; k++) {
            double E = emxs * r[k], q = 1.0 / (1.0 + E), wq = wt[k] * r[k] * q * q;
            s0 += wt[k] * gv[k] * (E * q);
            s1 += gv[k] * wq;
            s2 += wq;
        }
        if (b >= len) break;
    }
    s[0] += s0;
    s[1] += s1;
    s[2] += s2;
}

/* BAGNOLD, kappa = 0, in one variable. With x = (zeta - c)/z0, sigma(x) = 1/(1 + e^x) the
   steady state and mu = (1 - c)/z0 the surface's x, the y^{3/2} parts (y = 1 - zeta) of the
   two sides of the split are
     above:  int_c^1 y^{3/2} (phi, w) dzeta = z0^{5/2} int_0^mu (mu - x)^{3/2} (sigma, w) dx
             = cu^{5/2} A_j(mu),  A_j(mu) = int_0^1 (1 - s)^{3/2} (sigma, w)(mu s) ds,
     the whole column, less the part below the base (segremix__mf_bag_fd):
             int_0^1 y^{3/2} phi dzeta = 2/5 - z0^{5/2} (F_{3/2}(mu) - T_0),
             int_0^1 y^{3/2} w dzeta = z0^{5/2} ((3/2) F_{1/2}(mu) - T_1),
   w = sigma (1 - sigma), F_j(mu) = int_0^inf v^j/(1 + e^{v - mu}) dv the complete
   Fermi-Dirac integrals. A_j is analytic
   on [0, inf) (singular only on i[pi, inf) and its mirror) and F_j on the real line (poles of
   the integrand at +-i pi), so each is a polynomial of degree 21 in t in [-1,1] on the pieces
   mu in [0,2], [2,5], [5,10], [10,18], [18,32]; beyond 32, A_j mu as a polynomial in
   t = 64/mu - 1 (its exponentially small part is below e^-32), and F_j for mu <= 0 as e^mu
   times a polynomial in t = 2 e^mu - 1 (no underflow as phibar -> 1). Coefficients from
   Chebyshev interpolation of the integrals at 36 digits (mpmath), truncated where the terms
   fall below 2^-57 of the function, one term spare; in double precision the sums are within
   2e-16 of the function's scale on every piece (the polynomials' coefficients sum to at most
   1.06 times it). Layout: by piece, then the two functions, 22 coefficients each, lowest
   power first; segremix__mf_ta: A_0, A_1 on the five pieces, then A_j mu beyond 32;
   segremix__mf_tf: F_{1/2}, F_{3/2} for mu <= 0 (divided by e^mu), on the five pieces, then
   F_j / mu^{j+1} beyond 32. */
static const double segremix__mf_ta[264] = {
    0.17198326765968697, -0.026950129807840166, 0.0015185125194039262, 0.00037842835197415196,
    -8.284320561014522e-05, -5.07947365496468e-06, 4.205549461967973e-06, -2.890894819524817e-07,
    -1.7964778487151186e-07, 4.0601825843910766e-08, 4.62706428747981e-09, -3.110391279399439e-09,
    1.7091823001732069e-10, 1.732297055815934e-10, -3.609308135787029e-11, -6.0496328896850214e-12,
    2.5805847657018976e-12, 1.6171816196786515e-14, 0.0, 0.0,
    0.0, 0.0, 0.09699196065862271, -0.005703531369989531,
    -0.0022650600232499395, 0.0005150769098081628, 4.880129490416429e-05, -3.593853887883319e-05,
    2.214995231671621e-06, 1.9685344190976336e-06, -4.476517907416059e-07, -6.552972794482688e-08,
    4.1915215359280957e-08, -1.997647960418625e-09, -2.7518058685973807e-09, 5.992377520726942e-10,
    1.0919313940756005e-10, -6.393826266405994e-11, 2.1487904354739863e-12, 4.5866022385441345e-12,
    -8.685723269603798e-13, -1.9717008539644492e-13, 7.119560758430916e-14, 0.0,
    0.11700284589731001, -0.02523480616800229, 0.004263900366155993, -0.000422985727410752,
    -3.902456639234136e-05, 3.090323424353725e-05, -7.974823323313699e-06, 9.753346848774408e-07,
    1.314542056306498e-07, -1.0847823875181268e-07, 3.16212738038302e-08, -4.631966071796142e-09,
    -4.197171987018921e-10, 4.95682779352357e-10, -1.6615528745978038e-10, 2.979484303856834e-11,
    8.425396032607381e-13, -2.77772238352943e-12, 9.474988886592388e-13, -1.1886870259093797e-13,
    0.0, 0.0, 0.07610688561392295, -0.013067631011886977,
    0.0009642271320011245, 0.0003555171683111787, -0.0001829010867896086, 4.406425709230131e-05,
    -4.068815381324e-06, -1.604647924409388e-06, 9.442129263164045e-07, -2.590434044970276e-07,
    3.2053781015891394e-08, 7.488590585526068e-09, -5.767790126499829e-09, 1.8240769353911998e-09,
    -2.94421499699652e-10, -2.8246697632630426e-11, 3.7253404364504124e-11, -1.3924859495237197e-11,
    3.0106211812082977e-12, 2.8210254297580862e-14, -3.545979914257831e-13, 1.0267840966568786e-13,
    0.07224140627463421, -0.018010172620534646, 0.0042297387691915865, -0.0009132936566627257,
    0.0001733336957094422, -2.5787963518878834e-05, 1.5782722721733785e-06, 7.864669457710732e-07,
    -4.4112225477682016e-07, 1.4962579491106087e-07, -4.024775763993235e-08, 8.875541253389452e-09,
    -1.476744119469406e-09, 9.553200707699186e-11, 5.699321260754273e-11, -3.4304974711650444e-11,
    1.2720865954205236e-11, -3.914877674703457e-12, 1.002759336124334e-12, -1.490391594816916e-13,
    0.0, 0.0, 0.049790266956669126, -0.011575799444660143,
    0.0024167089413670577, -0.0004131548787046625, 3.907168365694485e-05, 8.976215510597515e-06,
    -6.982887848531625e-06, 2.7430290597396994e-06, -8.354248052497557e-07, 2.10039609219809e-07,
    -4.198567067049864e-08, 5.108053676810204e-09, 6.548245661730089e-10, -7.357209639496307e-10,
    3.2681565016775504e-10, -1.0925125149401288e-10, 3.0650512585681533e-11, -8.059413642349864e-12,
    1.57628895746868e-12, 2.4149288488264213e-13, -1.8467439058741647e-13, 0.0,
    0.04347305462921266, -0.010772774051871223, 0.0026301977037872164, -0.0006305845803631297,
    0.0001477775557928303, -3.363562801717017e-05, 7.3657371646728535e-06, -1.5287523263586337e-06,
    2.9270223857004395e-07, -4.870520628191522e-08, 5.790872634948326e-09, 1.3750731324712232e-10,
    -4.0674951991795635e-10, 1.8382460291128712e-10, -6.286358062841975e-11, 1.872322836230073e-11,
    -4.942069745960445e-12, 1.2737052027806588e-12, -3.888150996953298e-13, 8.340008217354412e-14,
    0.0, 0.0, 0.03064443375775126, -0.007377457841140451,
    0.001735362842238014, -0.00039586585414655136, 8.653805673096216e-05, -1.775467837899645e-05,
    3.2760271147127096e-06, -4.84044541521507e-07, 2.835848018987145e-08, 1.7428091163482204e-08,
    -1.0528045156038839e-08, 4.096080606871054e-09, -1.3463945036379717e-09, 4.005048054067408e-10,
    -1.1066897608244488e-10, 2.8646208672139075e-11, -6.951034978773569e-12, 1.610999256588239e-12,
    -3.500540796770931e-13, 4.9841963871467906e-14, 0.0, 0.0,
    0.0257962122022173, -0.006695311117679554, 0.0017305897862336767, -0.0004452633470300676,
    0.0001139700773633239, -2.9001318596916687e-05, 7.33053390067851e-06, -1.838648721310235e-06,
    4.5703573579891836e-07, -1.1240375948551519e-07, 2.729417073183635e-08, -6.525294644742839e-09,
    1.5299703560405863e-09, -3.496187112520061e-10, 7.719674568110638e-11, -1.645211477046574e-11,
    3.3034063087301323e-12, -4.878941845821709e-13, 1.9969091831112486e-14, 0.0,
    0.0, 0.0, 0.018376851796589634, -0.004702629171208155,
    0.001196057155143353, -0.00030206382558676354, 7.566087862023456e-05, -1.876796520823138e-05,
    4.601297440271535e-06, -1.1120033105769212e-06, 2.6392510965679496e-07, -6.118503788153702e-08,
    1.3738537357376238e-08, -2.9457596912572418e-09, 5.871181312493895e-10, -1.0233061157048627e-10,
    1.2553025283592709e-11, 7.830981586716559e-13, -1.2655751308687495e-12, 4.672102240052213e-13,
    -1.8628182455701056e-13, 1.2925773567939678e-13, -4.063469233447043e-14, 0.0,
    0.6740370755601303, -0.01894221479206391, 0.00016935126884148652, 1.4996463178527667e-06,
    4.032572209853415e-08, 1.8541051009872876e-09, 1.2352723382282024e-10, 1.102434071084255e-11,
    1.2599141553970215e-12, 1.7570228798230575e-13, 2.9683254992492834e-14, 8.883842043056325e-15,
    2.6124912457270936e-15, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.48390628393543345, -0.01594043778435226,
    0.00015467163292326225, 1.4310210272464562e-06, 3.9388393782108307e-08, 1.8330520405912418e-09,
    1.228678760622351e-10, 1.09977126299087e-11, 1.258589128698335e-12, 1.7562344399087824e-13,
    2.9677760124564607e-14, 8.883386166667959e-15, 2.612449022723703e-15, 0.0,
    0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0};

static const double segremix__mf_tf[308] = {
    0.7619554385909557, -0.09949684509702511, 0.019081121481679068, -0.004278124604919227,
    0.0010453593254885363, -0.00026982756134855384, 7.23538756162652e-05, -1.99544580672971e-05,
    5.623381578495653e-06, -1.6121149807718216e-06, 4.686446873218898e-07, -1.3781952084516215e-07,
    4.093128295683399e-08, -1.2257217104336605e-08, 3.6889512955280877e-09, -1.1189121762747609e-09,
    3.51014978898828e-10, -1.0823864489314294e-10, 2.6247761561647183e-11, -7.859534268527082e-12,
    5.427162641965145e-12, -1.739242039033869e-12, 1.2291022264617861, -0.08616906857535263,
    0.011546434752584, -0.0020058740117444695, 0.00040157728489309064, -8.796948724875093e-05,
    2.0512596998504956e-05, -5.008195039540236e-06, 1.2667335743126304e-06, -3.2950362507400384e-07,
    8.768859812329193e-08, -2.37812232253085e-08, 6.548534427946185e-09, -1.8287781133750894e-09,
    5.23315643954148e-10, -1.4990484461098804e-10, 3.7761298247259117e-11, -1.0743211565211059e-11,
    5.703674385061685e-12, -1.7279483254301652e-12, 0.0, 0.0,
    1.3963752806665641, 0.9102056785734813, 0.1975067216808921, 0.0015640126584020397,
    -0.0037177769352893762, 0.00045051195773969366, 0.00011245506789289558, -4.0734164911075586e-05,
    -4.845328904196047e-07, 2.611435054018214e-06, -3.7707626239564e-07, -1.1644081506135215e-07,
    4.4966788569392184e-08, 9.761437461756244e-10, -3.4319417999774963e-09, 4.915431228288963e-10,
    1.7902400834065925e-10, -6.368396610147246e-11, -4.65702851723614e-12, 4.065818965040742e-12,
    0.0, 0.0, 2.6616826247320042, 2.094562920999846,
    0.6826542589301111, 0.09875336084044764, 0.0005865047468969262, -0.001115333080614953,
    0.00011262798948405869, 2.4097514773597653e-05, -7.637656240205883e-06, -8.075645725673452e-08,
    3.917164504517899e-07, -5.1417007184519585e-08, -1.4557811766891323e-08, 5.184655385455091e-09,
    1.0839853522711403e-10, -3.3970140860982253e-10, 4.2842218277442186e-11, 1.4049850336094616e-11,
    -3.782315063232428e-12, 0.0, 0.0, 0.0,
    4.8370658976225664, 2.693501118488327, 0.3308287580284, -0.02602888507985207,
    0.002559825798985257, 0.00021383028393769077, -0.0002248316027394276, 7.309237767688229e-05,
    -1.3642875758298136e-05, 3.3889472672139554e-07, 8.492807017915952e-07, -3.7338026350935985e-07,
    8.974066491556963e-08, -8.277699541982157e-09, -3.6957590927489304e-09, 2.249931450454889e-09,
    -6.676155900275337e-10, 1.041864434732179e-10, 1.626967991910406e-11, -1.7993061781250983e-11,
    4.402357628733909e-12, 0.0, 13.654201686109149, 10.883398269650776,
    3.030188758299367, 0.24812156852128153, -0.014641247857391309, 0.0011519216098653995,
    8.018635615046587e-05, -7.226730342830064e-05, 2.055723334171627e-05, -3.4107080639102664e-06,
    7.624339849797868e-08, 1.7368941051331099e-07, -6.999081073906107e-08, 1.557237110425874e-08,
    -1.3556473123770168e-09, -5.891760949290838e-10, 3.379039418806203e-10, -7.301837654550578e-11,
    2.9022081821985592e-12, 0.0, 0.0, 0.0,
    13.99909743357599, 6.791092036081075, 0.5863894208469294, -0.03672307516951742,
    0.005514302673236817, -0.0010843974702905244, 0.00021983605462369026, -3.8085116449930426e-05,
    3.5895135164166466e-06, 9.300851257939932e-07, -7.131035183582802e-07, 2.844316993373624e-07,
    -8.935495104517784e-08, 2.381064512933971e-08, -5.3146954890080705e-09, 9.195612652966634e-10,
    -1.1120802275447335e-10, -2.5570490016430577e-11, 4.421676072569011e-11, -1.5235045417962466e-11,
    0.0, 0.0, 68.33812856132877, 52.49661537590996,
    12.73329756765204, 0.7329867760586238, -0.03442788297203295, 0.004135727005595561,
    -0.000677748412756241, 0.00011776930963339866, -1.7852429470103866e-05, 1.4956537873460694e-06,
    3.488693389482782e-07, -2.431624134550863e-07, 8.87429934281224e-08, -2.5684787743815474e-08,
    6.507603952945867e-09, -1.4115802986126867e-09, 1.5762805635006978e-10, 1.6922031690377122e-11,
    0.0, 0.0, 0.0, 0.0,
    35.142970916048796, 14.934460954111435, 1.0761852022208238, -0.052702303574971694,
    0.005939425735204857, -0.000917224332299217, 0.0001705304568872068, -3.598964616898993e-05,
    8.261284495976664e-06, -1.9793024824844996e-06, 4.7530103986811e-07, -1.1006988538770483e-07,
    2.3580363684545922e-08, -4.359237748955277e-09, 5.912616251627991e-10, -3.163526806729197e-11,
    -2.8387416586587864e-11, 3.0371498484167954e-11, -1.0178962654928114e-11, 0.0,
    0.0, 0.0, 302.56425117568574, 210.8578254962928,
    44.80338286233429, 2.152370404441347, -0.07905345536212387, 0.007127310886407835,
    -0.0009172243357249085, 0.00014616893730674707, -2.6992217008900553e-05, 5.50760682722054e-06,
    -1.187632385478394e-06, 2.59102180454937e-07, -5.494857374503806e-08, 1.1037921076930086e-08,
    -1.953664589038984e-09, 1.5956952622485542e-10, 3.3694022201017436e-11, 0.0,
    0.0, 0.0, 0.0, 0.0,
    83.49805748399318, 34.97680737780747, 2.454917574123891, -0.11549669519550516,
    0.012295265111178639, -0.0017555521011113188, 0.00029427999052187003, -5.473219061218364e-05,
    1.0967763807036887e-05, -2.3282959617795704e-06, 5.181938490128734e-07, -1.2017066660175204e-07,
    2.902537456310788e-08, -7.229492173094213e-09, 1.745000492443793e-09, -4.549305151738378e-10,
    1.7927668780098554e-10, -4.853444672850978e-11, 0.0, 0.0,
    0.0, 0.0, 1262.3312868624748, 876.7296035819285,
    183.62823873348924, 8.592211509434996, -0.3031788248891342, 0.025820056714173135,
    -0.0030722161673647054, 0.0004414201071097041, -7.183604944759003e-05, 1.2795320018546141e-05,
    -2.444568426915887e-06, 4.95404310270053e-07, -1.0539086798408039e-07, 2.2620019477924433e-08,
    -5.183238649828775e-09, 1.692101650188242e-09, -4.2595107324516926e-10, 0.0,
    0.0, 0.0, 0.0, 0.0,
    0.6668675067126143, 0.00040176514320220986, 0.00020105305775236596, 1.7125805567477773e-07,
    4.3789176056664465e-08, 5.987397619797974e-10, 1.1179253574497267e-10, 5.546738741635433e-12,
    9.658698056497996e-13, 1.0670478912845196e-13, 2.074255315154373e-14, 5.819751112368269e-15,
    1.7532352441050503e-15, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.40060235047058557, 0.0012046161075424944,
    0.0006021382232552056, -1.701583336535748e-07, -4.2951979080503636e-08, -2.5115902246399673e-10,
    -4.503573539058826e-11, -1.438000922727224e-12, -2.303905020073094e-13, -1.9530129563588814e-14,
    -3.9755723887313606e-15, -7.143380853373202e-16, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0,
    0.0, 0.0, 0.0, 0.0};
/* S(z) = int_0^inf (1 + u/z)^{3/2} e^-u du: for z >= 12 in t = 24/z - 1 (15 coefficients), on
   [6,12] in t = (z - 9)/3 (24); within 2e-16 relative */
static const double segremix__mf_ts[15] = {
    1.0637764972145336, 0.06502881267299593, 0.0012294176666999086, -2.1720610349659247e-05,
    1.0821404048871472e-06, -8.487336729552225e-08, 8.838895508470447e-09, -1.1264325032152171e-09,
    1.6750418934049553e-10, -2.8199651593331557e-11, 5.2558131477538135e-12, -1.0402568421317627e-12,
    2.2465343322005187e-13, -7.000922015567495e-14, 1.8082892879550138e-14};
static const double segremix__mf_tsl[24] = {
    1.1754797577702216, -0.06130060557444617, 0.021330889512794157, -0.007397991600330253,
    0.0025584755280708116, -0.0008826206968446282, 0.0003038263801892922, -0.00010438678674048319,
    3.580357209921063e-05, -1.226156053425311e-05, 4.1934392269506904e-06, -1.4323740341972757e-06,
    4.88697452994405e-07, -1.6656528181080582e-07, 5.6753295459029485e-08, -1.9312624392248926e-08,
    6.510466287212225e-09, -2.207387144906903e-09, 8.067590163127351e-10, -2.766580131358182e-10,
    5.572087651737282e-11, -1.7696986945096756e-11, 2.050061574296354e-11, -7.145751543339342e-12};

static double segremix__mf_S(double z)
{
    /* z >= 6: [6,12] or beyond */
    const double *m = z >= 12.0 ? segremix__mf_ts : segremix__mf_tsl;
    double t = z >= 12.0 ? 24.0 / z - 1.0 : (z - 9.0) / 3.0;
    int j = z >= 12.0 ? 14 : 23;
    double s = m[j];
    for (j--; j >= 0; j--) s = s * t + m[j];
    return s;
}

static const double segremix__mf_tb[6] = {0.0, 2.0, 5.0, 10.0, 18.0, 32.0};

/* The two polynomials of piece m (44 coefficients) at t, in even and odd halves (four
   independent chains of ten steps). */
static void segremix__mf_poly2(const double *m, double t, double *p)
{
    double t2 = t * t, e0 = m[20], o0 = m[21], e1 = m[42], o1 = m[43];
    int k;
    for (k = 18; k >= 0; k -= 2) {
        e0 = e0 * t2 + m[k];
        o0 = o0 * t2 + m[k + 1];
        e1 = e1 * t2 + m[22 + k];
        o1 = o1 * t2 + m[23 + k];
    }
    p[0] = e0 + t * o0;
    p[1] = e1 + t * o1;
}

/* mu in [0, 32): the piece (0..4) and its t */
static int segremix__mf_tpiece(double mu, double *t)
{
    int i = mu < 2.0 ? 0 : mu < 5.0 ? 1 : mu < 10.0 ? 2 : mu < 18.0 ? 3 : 4;
    double a = segremix__mf_tb[i], b = segremix__mf_tb[i + 1];
    *t = (2.0 * mu - (a + b)) / (b - a);
    return i;
}

/* The side above the centre (mu = cu/z0 >= 0), added to s as segremix__mf_side adds it:
   int g phi dzeta, int g w dzeta, int w dzeta, g = (5/3)(1 - y^{3/2}). */
static void segremix__mf_bag_up(double z0, double cu, double mu, double *s)
{
    double E = SEGREMIX_EXP(-mu), h = 0.5 * (1.0 - E) / (1.0 + E), p[2], t, q;
    if (mu < 32.0) {
        int i = segremix__mf_tpiece(mu, &t);
        segremix__mf_poly2(segremix__mf_ta + 44 * i, t, p);
        q = cu * cu * SEGREMIX_SQRT(cu); /* z0^{5/2} mu^{5/2} */
    } else {
        segremix__mf_poly2(segremix__mf_ta + 220, 64.0 / mu - 1.0, p);
        q = z0 * cu * SEGREMIX_SQRT(cu); /* z0^{5/2} mu^{3/2}: the table holds A_j mu */
    }
    /* int_0^mu sigma dx = ln 2 - ln(1 + e^-mu), int_0^mu w dx = 1/2 - sigma(mu) = h */
    s[0] += (5.0 / 3.0) * (z0 * (0.6931471805599453 - SEGREMIX_LOG1P(E)) - q * p[0]);
    s[1] += (5.0 / 3.0) * (z0 * h - q * p[1]);
    s[2] += z0 * h;
}

/* The whole column from F_{1/2}(mu) and F_{3/2}(mu) where the base is X = c/z0 >= 4.5 below the
   centre and L = 1/z0 > 10 (the Gauss-Jacobi rule serves z0 >= 0.1): the part of the
   Fermi-Dirac integrals below the base, T_0 = int_X^inf (mu + x)^{3/2} sigma dx and T_1 the
   same with w, taken off them:
     int_0^1 y^{3/2} phi dzeta = 2/5 - z0^{5/2} (F_{3/2}(mu) - T_0),
     int_0^1 y^{3/2} w dzeta = z0^{5/2} ((3/2) F_{1/2}(mu) - T_1),
     int_0^1 w dzeta = z0 (1 - sigma(mu) - sigma(X)),
   F = (5/3)(phibar - int y^{3/2} phi), dF = (5/3)(1 - int y^{3/2} w / int w). With
   sigma = sum_k (-1)^{k+1} e^{-k x} (x >= X > 0),
     T_0 = L^{3/2} sum_k (-1)^{k+1} e^{-k X} S(k L)/k,  T_1 = the same without the 1/k,
   S(z) = int_0^inf (1 + u/z)^{3/2} e^-u du (segremix__mf_ts). For mu <= 0 every term is taken
   divided by e^mu (the table's F_j e^-mu; e^{-X} e^{-mu} = e^-L), so that nothing underflows
   as phibar -> 1; the sum goes to k = K where the first term left out is below e^-39 of the
   column's own w (K X >= 39 - X, or 39 - L for mu <= 0). */
static void segremix__mf_bag_fd(double z0, double phibar, double mu, double X, double cu, double *F,
                                double *dF)
{
    double E = SEGREMIX_EXP(-SEGREMIX_FABS(mu)), q = SEGREMIX_EXP(-X), p[2], t, zz = z0 * SEGREMIX_SQRT(z0);
    double s = 1.0, base = q, t0 = 0.0, t1 = 0.0, f, r, lb = mu <= 0.0 ? 1.0 / z0 : X, z12, z32;
    /* the first term left out, base e^{-K X} against 1 (base = e^-X, or e^-L for mu <= 0) */
    int k, K = lb >= 39.0 ? 0 : (int)SEGREMIX_CEIL((39.0 - lb) / X);
    /* z12 = z0^{3/2} F_{1/2}, z32 = z0^{5/2} F_{3/2} */
    if (mu <= 0.0) {
        segremix__mf_poly2(segremix__mf_tf, 2.0 * E - 1.0, p);
        s = E;
        base = SEGREMIX_EXP(-1.0 / z0);
    } else if (mu < 32.0) {
        int i = segremix__mf_tpiece(mu, &t);
        segremix__mf_poly2(segremix__mf_tf + 44 * (i + 1), t, p);
    }
    if (mu < 32.0) {
        z12 = zz * p[0];
        z32 = z0 * zz * p[1];
    } else {
        /* the table holds F_j / mu^{j+1}, and z0 mu = cu (mu^{5/2} alone can overflow: with
           z0 = 4.5e-147 it gave 0 times Inf, found by tests/fuzz/fuzz_meanflux.c) */
        double c12 = cu * SEGREMIX_SQRT(cu);
        segremix__mf_poly2(segremix__mf_tf + 264, 64.0 / mu - 1.0, p);
        z12 = c12 * p[0];
        z32 = c12 * cu * p[1];
    }
    /* the tail below the base */
    r = 1.0 / z0;
    for (k = K; k >= 1; k--) {
        double sk = segremix__mf_S((double)k * r);
        if (k % 2 == 0) sk = -sk;
        t0 = sk / (double)k + q * t0;
        t1 = sk + q * t1;
    }
    /* z0^{5/2} L^{3/2} = z0 */
    *F = (5.0 / 3.0) * ((phibar - 0.4) + s * (z32 - z0 * base * t0));
    f = (1.5 * z12 - base * t1) / (1.0 / (1.0 + E) - base / (1.0 + q));
    /* near the base (c ~ 4.5 z0, z0 -> 0) dF -> 0 and 1 - f is round-off: kept >= 0, as it
       is (found by tests/fuzz/fuzz_meanflux.c: -3.7e-16 at z0 = 1.4e-20, phibar = 1.1e-19) */
    *dF = (5.0 / 3.0) * segremix__max(0.0, 1.0 - f);
}

/* BAGNOLD, kappa = 0, a column short in x (L = 1/z0 <= 10): one Gauss-Jacobi rule for the
   weight y^{3/2} on [0,1] (y = 1 - zeta), wherever the centre lies. In the logit
   x = x_t + y/z0 (x_t at the surface) the y^{3/2} parts are sums of the logistic alone,
     int_0^1 y^{3/2} phi dy = sum W_i phi(x_i),  int_0^1 y^{3/2} w~ dy = sum W_i w~(x_i),
   w~ = e^{|x*|} phi (1 - phi) (x* the point of the column nearest x = 0, as segremix__mf_one),
   and int_0^1 w~ dy = z0 (1 - e^-L)/((1 + e^-|x_t|)(1 + e^-|x_b|)) in closed form: one
   exponential a node, no square root (the same function serves kappa > 0, below). Every singularity of phi lies at Im x = +-pi, so N
   follows L: the rules N = 8 .. 32 (nodes s and weights W, from the Jacobi matrix at 40
   digits, exact for degree 2N - 1). Each serves L up to segremix__mf_gj_L: the largest L,
   of those tried (0.01, 0.1, 0.5, 1, 1.5, 2, 2.5, ..., 4, 5, 6, ..., 12), at which F and dF
   agree with N = 96 to 6e-16 and 5e-14 over phibar in (0,1) and at its ends. From L = 10
   up the forms below cost less (N = 40 at L = 14: the dearest calls no cheaper, the mean
   1.2-1.7x, measured interleaved). */
static const unsigned char segremix__mf_gj_n[7] = {8, 12, 16, 20, 24, 28, 32};
static const unsigned char segremix__mf_gj_off[7] = {0, 8, 20, 36, 56, 80, 108};
static const double segremix__mf_gj_L[7] = {1.5, 3.0, 4.0, 6.0, 8.0, 9.0, 10.0};
static const double segremix__mf_gj_s[140] = {
    0.05791174814815122, 0.1646563927194336, 0.30931172351197667, 0.47537027734628423,
    0.6438645194882265, 0.7955468717176367, 0.9130926522684727, 0.9831029576569612,
    0.028493679839790433, 0.08265024157537047, 0.16005817516270754, 0.256394994958856,
    0.3662718776192695, 0.4835412595725345, 0.6016416551199844, 0.7139650102763953,
    0.8142265655323051, 0.8968167385212248, 0.9571160770219719, 0.9917649012701784,
    0.016873595235724983, 0.04932477692603808, 0.09664489474097687, 0.1572739008906192,
    0.2292073256310762, 0.3100661354860229, 0.39717590661265456, 0.4876553975147749,
    0.5785118859345766, 0.6667401725542351, 0.7494219923919722, 0.8238225542479246,
    0.8874810310489483, 0.9382920732494106, 0.9745760679198988, 0.9951412448390269,
    0.011139225901043685, 0.03268570106918851, 0.06440957571099418, 0.10562210623632118,
    0.1554247740778069, 0.2127312251396638, 0.2762912866699015, 0.3447183146973113,
    0.41651946848378946, 0.49012828785414947, 0.5639388719797624, 0.6363409169093733,
    0.7057548486325438, 0.770666285948772, 0.8296590823521287, 0.8814462288152733,
    0.9248979527407845, 0.9590664423845094, 0.9832069320431973, 0.9967982554860154,
    0.007897570674841738, 0.023223219595576973, 0.045910105318061965, 0.07560986194837163,
    0.11186375017706998, 0.1541114015544615, 0.20169970500092177, 0.25389295523048827,
    0.309884242597823, 0.36880793391467104, 0.4297530578152849, 0.4917773897715193,
    0.5539220197419694, 0.615226177544285, 0.6747420868999275, 0.7315496186116324,
    0.7847705164626618, 0.8335819761558011, 0.8772293679929459, 0.9150379084774192,
    0.9464231070357614, 0.9708998562113479, 0.9880902189030905, 0.9977323160004294,
    0.005888961883709159, 0.017339639539628082, 0.03434680178185866, 0.05671621541034594,
    0.08419039565963463, 0.11645280339341696, 0.15313165898533085, 0.19380426495750533,
    0.2380018890520428, 0.28521517051581385, 0.3348999921451037, 0.3864837519287731,
    0.43937196255690275, 0.4929551029582972, 0.5466156430032423, 0.599735160462263,
    0.651701468227547, 0.7019156696783782, 0.7497990609024568, 0.7947998002642224,
    0.8363992685311272, 0.8741180464362421, 0.9075214412519081, 0.9362245000724211,
    0.9598964569616115, 0.9782645849153198, 0.9911175526918091, 0.9983101271374359,
    0.004559198316686421, 0.01343594330418203, 0.02664911470153804, 0.04408221105504122,
    0.06557996321701266, 0.09095067041886842, 0.11996803851229175, 0.15237322796625533,
    0.18787717181188493, 0.22616315758092204, 0.26688965395176417, 0.3096933580542897,
    0.3541924366701847, 0.39998993258490423, 0.44667730577940556, 0.49383807790774786,
    0.5410515475678751, 0.5878965432332766, 0.6339551803735048, 0.6788165892527578,
    0.7220805801575935, 0.7633612133652758, 0.8022902420196735, 0.8385203972283568,
    0.8717284861328007, 0.9016182754506029, 0.9279231351244227, 0.9504084195672248,
    0.9688735690706867, 0.9831539297872166, 0.9931223877284173, 0.9986922558477932};
static const double segremix__mf_gj_w[140] = {
    0.0011610230426352182, 0.008561760496781147, 0.027246077116022494, 0.05589376713874087,
    0.08432026295894175, 0.09737933015550537, 0.08340722240030535, 0.042030556691067804,
    0.00019919367776667182, 0.0015777274154757867, 0.0056152998696684855, 0.013512262566013273,
    0.02541309449886375, 0.03994364398460304, 0.05427261809507331, 0.06472833400069564,
    0.06780522554561355, 0.061249045092475564, 0.044867479219144885, 0.020816076034606053,
    5.3969730789168e-05, 0.00043933804737801953, 0.0016306426609195247, 0.004156984744266766,
    0.008429801142547743, 0.014580853727278464, 0.022349328100604648, 0.03104752399814665,
    0.03961872844633281, 0.04678171189194574, 0.051237806939635484, 0.05190254794137165,
    0.04811731723700088, 0.039798869078677995, 0.027496261128635104, 0.012358315184469356,
    1.9147512702465283e-05, 0.00015796350991452443, 0.0005983029176434909, 0.001567829741139177,
    0.003293516675481378, 0.005951219789622726, 0.009619121287971103, 0.014242460258514705,
    0.019615542961721973, 0.025384726352682893, 0.03107320979193009, 0.03612543766087709,
    0.03996612365155547, 0.042066740018204644, 0.04201107453962101, 0.03955132454537268,
    0.03464720815722178, 0.027482645956402325, 0.018457853196438615, 0.008168551474981845,
    8.11303006705252e-06, 6.743464346186165e-05, 0.00025832832967287114, 0.0006873803545196093,
    0.0014723233002558493, 0.002724541156328615, 0.00453105374041102, 0.0069379671084282704,
    0.009937266864955639, 0.013458531339342895, 0.017366679532141393, 0.021466288555400354,
    0.02551237270477751, 0.029226873401482487, 0.03231952852047644, 0.03451132795081225,
    0.035558465378192704, 0.03527459448020303, 0.03354930285080944, 0.03036102182078996,
    0.025783072079306465, 0.019982188196394402, 0.013209904165946017, 0.005795440495823871,
    3.897976613839147e-06, 3.2549848595157715e-05, 0.00012556560783389103, 0.00033726797564565946,
    0.0007310371173173192, 0.0013724907544335626, 0.002322048573757904, 0.0036274854558161753,
    0.0053170889688233525, 0.0073940012556643455, 0.00983224621875549, 0.012574825311448646,
    0.015534117620193317, 0.018594652832124105, 0.02161815115297825, 0.0244505548938521,
    0.02693062459698539, 0.028899549339466417, 0.030210935360413037, 0.030740495865611735,
    0.030394771114812754, 0.029118261681272004, 0.026898455802875375, 0.023768368050758475,
    0.019806374974900016, 0.015133343547224516, 0.009907503741805929, 0.004323334360021228,
    2.0566350869855295e-06, 1.7226394523888064e-05, 6.675997143605642e-05, 0.00018042839133547152,
    0.0003941428733203316, 0.0007470142256900907, 0.0012780345194770696, 0.0020225885808071078,
    0.0030090159006015567, 0.004255443820376113, 0.005767100245988061, 0.007534289318398981,
    0.00953117777412578, 0.011715495117906156, 0.014029199675312602, 0.01640010793502427,
    0.01874442938501056, 0.02097009639407889, 0.022980731561625008, 0.024680056031035805,
    0.025976513768792932, 0.02678787041518188, 0.02704554201396356, 0.026698419009017954,
    0.0257159739058669, 0.024090475792774634, 0.021838179789310446, 0.01899941254039943,
    0.01563753571912157, 0.01183685124900261, 0.007699778667495421, 0.00334805237791188};

/* With 0 <= kappa < 1 (kappa > 0: segremix__mf_kappa's logit, x_b - x_t = L =
   (1 - kappa phibar)/z0 <= 10). With u = x - x_t, y = z0 u rho(u),
   rho = 1 + kr ln((1 + omk e^x)/(1 + omk e^{x_t}))/u >= 1 (1 at kappa = 0; smooth: its
   singularities, those of the logarithm, lie at Im x = +-pi as sigma's do), phi dzeta =
   z0 H'(x) dx with H' = e^x/(1 + omk e^x), and f(phi) dzeta = z0 sigma (1 - sigma) dx:
     int_0^1 y^{3/2} phi dzeta = (z0 L)^{5/2} sum W_i rho_i^{3/2} H'(x_i),
     int y^{3/2} f dzeta / int f dzeta = (z0 L)^{3/2} L sum W_i rho_i^{3/2} w~(x_i) / int w~ dx.
   kappa > 0 adds an expm1, a log1p and a square root a node (segremix__mf_vmath). */
/* (inline: at kappa = 0 the call site's constant folds the kappa > 0 passes away) */
SEGREMIX__INLINE void segremix__mf_bag_jacobi(double z0, double kappa, double phibar, double xt, double L,
                                              double *F, double *dF)
{
    double omk = 1.0 - kappa, kr = kappa / omk, xb = xt + L, xs = xt > 0.0 ? xt : (xb < 0.0 ? -xb : 0.0);
    double e[36], em[32], rh[32], J = 0.0, J1 = 0.0, W, exs, eml, zl = z0 * L;
    const double *s, *w;
    int r = 0, n, i;
    while (r < 6 && L > segremix__mf_gj_L[r]) r++;
    n = segremix__mf_gj_n[r];
    s = segremix__mf_gj_s + segremix__mf_gj_off[r];
    w = segremix__mf_gj_w + segremix__mf_gj_off[r];
    for (i = 0; i < n; i++) e[i] = -SEGREMIX_FABS(xt + L * s[i]);
    e[n] = -SEGREMIX_FABS(xt);
    e[n + 1] = -SEGREMIX_FABS(xb);
    e[n + 2] = -L;
    e[n + 3] = -segremix__min(xs, 600.0);
    segremix__mf_vmath(0, n + 4, e); /* e^-|x| at the nodes, the ends, e^-L, e^-|x*| */
    if (kappa > 0.0) {
        /* q0 = omk e^x_t/(1 + omk e^x_t), from e^-|x_t| */
        double q0 = xt >= 0.0 ? omk / (e[n] + omk) : omk * e[n] / (1.0 + omk * e[n]);
        for (i = 0; i < n; i++) em[i] = L * s[i];
        segremix__mf_vmath(1, n, em); /* e^u - 1 */
        for (i = 0; i < n; i++) rh[i] = q0 * em[i];
        segremix__mf_vmath(2, n, rh); /* ln((1 + omk e^x)/(1 + omk e^x_t)) */
        for (i = 0; i < n; i++) rh[i] = 1.0 + kr * (rh[i] / (L * s[i]));
        segremix__mf_y32(n, rh, rh); /* rho^{3/2} */
    } else
        for (i = 0; i < n; i++) rh[i] = 1.0;
    exs = 1.0 / e[n + 3];
    eml = L < 0.6931471805599453 ? -SEGREMIX_EXPM1(-L) : 1.0 - e[n + 2];
    if (xs <= 600.0)
        for (i = 0; i < n; i++) {
            double ex = e[i], q = 1.0 / (1.0 + ex), hp;
            if (kappa > 0.0) hp = xt + L * s[i] >= 0.0 ? 1.0 / (ex + omk) : ex / (1.0 + omk * ex);
            else hp = xt + L * s[i] >= 0.0 ? q : ex * q; /* sigma: no second divide */
            J += w[i] * rh[i] * hp;
            J1 += w[i] * rh[i] * ((ex * exs) * (q * q));
        }
    else /* e^-|x| may underflow where the scaled weight does not */
        for (i = 0; i < n; i++) {
            double x = xt + L * s[i], ex = e[i], q = 1.0 / (1.0 + ex), hp;
            if (kappa > 0.0) hp = x >= 0.0 ? 1.0 / (ex + omk) : ex / (1.0 + omk * ex);
            else hp = x >= 0.0 ? q : ex * q;
            J += w[i] * rh[i] * hp;
            J1 += w[i] * rh[i] * (SEGREMIX_EXP(xs - SEGREMIX_FABS(x)) * (q * q));
        }
    W = eml / ((1.0 + e[n]) * (1.0 + e[n + 1])); /* int w~ dx */
    *F = (5.0 / 3.0) * (phibar - zl * zl * SEGREMIX_SQRT(zl) * J);
    /* near the base dF -> 0 and 1 - f is round-off: kept >= 0, as segremix__mf_bag_fd */
    *dF = (5.0 / 3.0) * segremix__max(0.0, 1.0 - zl * SEGREMIX_SQRT(zl) * L * J1 / W);
}

/* ---- segremix_mean_flux with the asymmetric flux, 0 < kappa < 1 ----
   In the logit x = ln(phi/(1-phi)) the steady state G(phi) = c - zeta/z0 has
       G(x) = x + kr ln(1 + omk e^x),  kr = kappa/omk, omk = 1 - kappa,
       dzeta = -z0 G'(x) dx,  G'(x) = (1 + e^x)/(1 + omk e^x) in [1, 1/omk],
   and phi G' = H'(x), H = ln(1 + omk e^x)/omk, so G = x + kappa H. Between the base x_b
   and the surface x_t the mean is phibar = z0 (H_b - H_t) and 1 = z0 (G_b - G_t), hence
   x_b - x_t = (1 - kappa phibar)/z0 exactly and, with y = omk e^{x_b},
   ln((1 + y)/(1 + y e^{-(x_b - x_t)})) = omk phibar/z0: the centre has the closed form
       omk e^{x_b} = expm1(omk a) / (1 - e^-b),  a = phibar/z0, b = (1 - phibar)/z0
   (kappa = 0: x_b = c/z0 of (3.4)). No iteration. F is split at x = 0 (phi = 1/2) as for
   kappa = 0, with t = |x| as the variable of each side:
     above (x = -t): phi dzeta = z0 E/(1 + omk E) dt,     E = e^-t,
     below (x = t):  (1 - phi) dzeta = z0 E/(E + omk) dt,
   and dF = int g f(phi) dzeta / int f(phi) dzeta with f(phi) dzeta = z0 sigma (1 - sigma) dx
   exactly (f G' = sigma (1 - sigma)): the logistic weight of kappa = 0 on both sides. The
   node positions are no longer linear in t: from a side's start t_s (tau = t - t_s)
     above: zeta - zeta_s = z0 [tau + kr log1p(omk e^-t_s (1 - e^-tau)/(1 + omk e^-t))],
     below: zeta_s - zeta = z0 [tau + kr log1p(omk e^t_s expm1(tau)/(1 + omk e^t_s))]
   (G(x) - G(x_s) in differences, no cancellation when the column is nearly uniform; and
   each side's length in t is passed, x_b - x_t = (1 - kappa phibar)/z0 itself, not a
   difference of its ends, which would carry x_b's rounding into a sliver of t). The
   integrands' poles stay at Im t = +-pi: at Re t = -t* above and t* = -ln(omk) below
   (1 + omk e^t = 0), so the panels of kappa = 0 serve above; below, when t* lies more than 1
   past the side's start, [t_s, t*] gets panels that grow from both of its ends and the
   standard panels start again at t*, where the integrand E/(E + omk) is the logistic
   centred at t*. */
typedef struct segremix__mfk {
    int kind, np, fastlog;
    double alpha, z0, omk, kr;
    double ts, tstar, Ls; /* the side's start, t* = -ln(1 - kappa), ln(1 + omk e^{-+ts}) */
    const double *brk, *ex, *em; /* panels, e^-tau and 1 - e^-tau of the first panel */
} segremix__mfk;

/* 1 - e^-tau at the nodes of the first unshortened panel ([0,2]; BAGNOLD [0,1]) */
static const double segremix__mf_em4[12] = {
    0.018270400778111498, 0.09142945449255701, 0.20554372235676844, 0.3381273053641379,
    0.46856187352287426, 0.58304066982188286, 0.67542330044803166, 0.74534141136289397,
    0.7955267163407169, 0.82965043257246683, 0.85104592713708654, 0.86214607021742197};
static const double segremix__mf_em5[12] = {
    0.0091773119160580595, 0.046810330780152134, 0.10867723150183605, 0.18644441207999677,
    0.27100197086883305, 0.3542761192443653, 0.43028366746953064, 0.4953629139301135,
    0.5478127780893371, 0.58726574236255458, 0.61405431358426422, 0.62871314353645909};

/* e^-tau and 1 - e^-tau at the nodes of [0,3], BAGNOLD's first two panels as one (see
   segremix__mfk_run) */
static const double segremix__mf_ex03[12] = {
    0.97271996047260256, 0.86604005773513637, 0.7081169688397112, 0.53847022921267551,
    0.38741734680698448, 0.26924059679988382, 0.18491664689359144, 0.1285101681124991,
    0.092460206092842168, 0.070309102251062863, 0.057488181895496655, 0.0511833522401191};
static const double segremix__mf_em03[12] = {
    0.027280039527397437, 0.13395994226486369, 0.29188303116028885, 0.46152977078732443,
    0.61258265319301552, 0.73075940320011623, 0.81508335310640856, 0.87148983188750095,
    0.90753979390715778, 0.9296908977489371, 0.94251181810450335, 0.94881664775988095};

/* One panel [ra, rb] of a side, in tau = t - t_s (0 <= ra < rb <= len): up = 1 above the
   centre (zeta grows with t), 0 below; the side starts at zeta_s = zs (emxs = e^-t_s) and
   is len long; ett = e^-(t_s + len) (above: the surface). map = 1: the panel ends at the
   surface (BAGNOLD, nodes mapped from it), -1: it starts there, 0: plain Gauss-Legendre.
   j: the standard panel it is (e^-tau from the table; 5: [0,3], BAGNOLD's first two as
   one), or -1. Adds to s as
   segremix__mf_side does: int g (phi or 1 - phi) dzeta/z0, int g w~ dt, int w~ dt. */
SEGREMIX__INLINE void segremix__mfk_panel_k(const segremix__mfk *q, int up, double emxs, double zs,
                                            double len, double ett, int map, double ra, double rb,
                                            int j, double *s)
{
    int k;
    double l = rb - ra, z0 = q->z0, omk = q->omk, kr = q->kr, s0 = 0.0, s1 = 0.0, s2 = 0.0;
    double tau[12], wt[12], r[12], em[12], arg[12], fw[12], iq[12], o[12], gv[12];
    /* the nodes: tau (from ts), weight, r = e^-tau, em = 1 - e^-tau (accurate near ts) */
    if (map > 0) {
        /* above, the panel ending at the surface: sg = t_e - t = l sy; the argument of the
           log1p is that of y = 1 - zeta = z0 [G(x) - G(x_t)], from the surface */
        double eml = SEGREMIX_EXP(-len), ex1[12];
        for (k = 0; k < 12; k++) ex1[k] = l * segremix__mf_sy[k];
        segremix__mf_vmath(1, 12, ex1); /* e^sg - 1, 0 <= sg <= 36 */
        for (k = 0; k < 12; k++) {
            double sg = l * segremix__mf_sy[k], e1 = ex1[k], E = ett * (1.0 + e1);
            double d1 = 1.0 + omk * E, d2 = 1.0 + E, inv = 1.0 / (d1 * d2);
            wt[k] = l * segremix__mf_sw[k];
            r[k] = eml * (1.0 + e1); /* e^{sg - len} */
            tau[k] = sg;
            fw[k] = E * d2 * inv;
            iq[k] = d1 * inv;
            arg[k] = omk * ett * e1 / (1.0 + omk * ett);
        }
    } else {
        /* the table of the standard panel j (j = 5: [0,3], BAGNOLD's panels 0 and 1 as one) */
        const double *ext = j == 5 ? segremix__mf_ex03 : q->ex + 12 * (j >= 0 ? j : 0);
        const double *emt = j == 5 ? segremix__mf_em03 : (j == 0 ? q->em : NULL);
        double a0 = j == 5 ? 0.0 : (j >= 0 ? q->brk[j] : 0.0);
        if (map < 0)
            for (k = 0; k < 12; k++) {
                tau[k] = l * segremix__mf_sy[k]; /* below, from the surface (ra = 0) */
                wt[k] = l * segremix__mf_sw[k];
            }
        else
            for (k = 0; k < 12; k++) {
                tau[k] = ra + l * segremix__mf_x[k];
                wt[k] = l * segremix__mf_w[k];
            }
        if (j >= 0 && ra == a0)
            for (k = 0; k < 12; k++) { /* the standard panel j from ts: its table */
                r[k] = ext[k];
                em[k] = emt ? emt[k] : 1.0 - r[k];
            }
        else if (j >= 0) {
            /* a standard panel j elsewhere (anchored at t*): e^-tau = e^{brk_j - ra} times the
               table, one exp for the panel */
            double c = SEGREMIX_EXP(a0 - ra);
            for (k = 0; k < 12; k++) {
                r[k] = c * ext[k];
                em[k] = tau[k] < 0.6931471805599453 ? -SEGREMIX_EXPM1(-tau[k]) : 1.0 - r[k];
            }
        } else if (map == 0 && ra == 0.0 && l <= 0.6931471805599453) {
            /* a short panel from the side's start (a column that is a sliver of t): seven
               expm1 instead of twenty calls. With the symmetric nodes tau_{11-k} = l - tau_k,
               1 - e^-(l - tau) = (em(l) - em(tau))/(1 - em(tau)), the difference at least
               em(l)/2 (tau_k <= l/2), and r = 1 - em >= 1/2 rounds once */
            double eml = -SEGREMIX_EXPM1(-l);
            for (k = 0; k < 6; k++) {
                em[k] = -SEGREMIX_EXPM1(-tau[k]);
                r[k] = 1.0 - em[k];
                em[11 - k] = (eml - em[k]) / r[k];
                r[11 - k] = 1.0 - em[11 - k];
            }
        } else if (map == 0) {
            /* symmetric nodes: e^{-l x_{11-k}} = e^{-l} / e^{-l x_k} */
            double ev[8];
            for (k = 0; k < 6; k++) ev[k] = -l * segremix__mf_x[k];
            ev[6] = -ra;
            ev[7] = -l;
            segremix__mf_vmath(0, 8, ev); /* as segremix__mf_side */
            for (k = 0; k < 6; k++) {
                r[k] = ev[6] * ev[k];
                r[11 - k] = ev[6] * (ev[7] / ev[k]);
            }
            for (k = 0; k < 12; k++)
                em[k] = tau[k] < 0.6931471805599453 ? -SEGREMIX_EXPM1(-tau[k]) : 1.0 - r[k];
        } else
            /* below, from the surface: one call a node (r = 1 - em >= 1/2 rounds once) */
            for (k = 0; k < 12; k++)
                if (tau[k] < 0.6931471805599453) {
                    em[k] = -SEGREMIX_EXPM1(-tau[k]);
                    r[k] = 1.0 - em[k];
                } else {
                    r[k] = SEGREMIX_EXP(-tau[k]);
                    em[k] = 1.0 - r[k];
                }
        /* one division a node: above 1/((1 + omk E)(1 + E)), below 1/((E + omk)(1 + E) r) */
        if (up) {
            double ce = omk * emxs;
            for (k = 0; k < 12; k++) {
                double E = emxs * r[k], d1 = 1.0 + omk * E, d2 = 1.0 + E, inv = 1.0 / (d1 * d2);
                fw[k] = E * d2 * inv;
                iq[k] = d1 * inv;
                arg[k] = ce * em[k] * d2 * inv;
            }
        } else {
            double c1 = omk / (emxs + omk);
            for (k = 0; k < 12; k++) {
                double E = emxs * r[k], d1 = E + omk, d2 = 1.0 + E, inv = 1.0 / (d1 * d2 * r[k]);
                fw[k] = E * d2 * r[k] * inv;
                iq[k] = d1 * r[k] * inv;
                arg[k] = c1 * em[k] * d1 * d2 * inv;
            }
        }
    }
    /* zeta offsets z0 [tau + kr ln(1 + arg)]: the series below where z0 kr <= 1 and arg is
       small, else segremix__mf_vmath's log1p (within 2 ulp, also where z0 kr is large: the
       column a sliver, offsets tiny) */
    if (q->fastlog && map == 0 && (up ? omk * emxs * r[0] : emxs * r[0] / omk) <= 4e-3) {
        /* far from the centre, no log at all: G(x) - G(x_s) from the side's constant and
           ln(1 + u) = u - u^2/2 + .. - u^6/6 + u^7/7 (u <= 4e-3 at the panel's first node, the
           largest: the rest below 1e-20). Above ln(1 + omk E) with u = omk E; below
           ln(1 + omk e^t) = t - t* + ln(1 + e^-t/omk) with u = E/omk. */
        double cu = up ? omk * emxs : emxs / omk, c0 = up ? q->Ls : (q->ts - q->tstar) - q->Ls;
        double l1[12];
        for (k = 0; k < 12; k++) {
            double u = cu * r[k];
            l1[k] = u * (1.0 + u * (-0.5 + u * (1.0 / 3.0 + u * (-0.25 + u * (0.2 + u * (-1.0 / 6.0 + u / 7.0))))));
        }
        if (up)
            for (k = 0; k < 12; k++) o[k] = z0 * (tau[k] + kr * (c0 - l1[k]));
        else
            for (k = 0; k < 12; k++) o[k] = z0 * (tau[k] + kr * ((c0 + tau[k]) + l1[k]));
    } else {
        segremix__mf_vmath(2, 12, arg); /* ln(1 + arg), arg >= 0 */
        for (k = 0; k < 12; k++) o[k] = z0 * (tau[k] + kr * arg[k]);
    }
    if (q->kind == SEGREMIX_PROFILE_LINEAR) {
        double g0 = q->alpha + 2.0 * (1.0 - q->alpha) * zs, g1 = 2.0 * (1.0 - q->alpha);
        if (map > 0) { g0 = 2.0 - q->alpha; g1 = -g1; } /* zeta = 1 - o */
        else if (!up) g1 = -g1;
        for (k = 0; k < 12; k++) gv[k] = g0 + g1 * o[k];
    } else {
        /* y = 1 - zeta: o itself from the surface, else (1 - zs) -+ o */
        double y0 = map > 0 || (!up && zs >= 1.0) ? 0.0 : 1.0 - zs, sg = map > 0 || !up ? 1.0 : -1.0;
        double y[12];
        for (k = 0; k < 12; k++) y[k] = segremix__max(0.0, y0 + sg * o[k]);
        segremix__mf_bag12(y, gv);
    }
    for (k = 0; k < 12; k++) {
        double ww = wt[k] * r[k] * iq[k] * iq[k];
        s0 += wt[k] * gv[k] * fw[k];
        s1 += gv[k] * ww;
        s2 += ww;
    }
    s[0] += s0;
    s[1] += s1;
    s[2] += s2;
}

/* the panel compiled also for AVX2, chosen at run time (no fused multiply-add is formed and
   its sums keep their order: the same bits, four lanes an instruction in its node loops) */
#define SEGREMIX__MFK_PANEL_ARGS const segremix__mfk *q, int up, double emxs, double zs, double len, \
    double ett, int map, double ra, double rb, int j, double *s
#ifdef SEGREMIX__DISPATCH
__attribute__((target("avx2"))) static void segremix__mfk_panel_avx2(SEGREMIX__MFK_PANEL_ARGS)
{
    segremix__mfk_panel_k(q, up, emxs, zs, len, ett, map, ra, rb, j, s);
}
#endif
static void segremix__mfk_panel(SEGREMIX__MFK_PANEL_ARGS)
{
#ifdef SEGREMIX__DISPATCH
    if (__builtin_cpu_supports("avx2")) {
        segremix__mfk_panel_avx2(q, up, emxs, zs, len, ett, map, ra, rb, j, s);
        return;
    }
#endif
    segremix__mfk_panel_k(q, up, emxs, zs, len, ett, map, ra, rb, j, s);
}

/* Standard panels anchored at u (relative to ts, as all here: brk from u, up when dn = 0,
   down when dn = 1) over the part between u and w (|w - u| > 0), the last one stretched to
   w rather than end within half its length of it; tabulated nodes when anchored at ts going
   up. len: the side's length (BAGNOLD maps the panel that touches the surface). */
static void segremix__mfk_run(const segremix__mfk *q, int up, double emxs, double zs, double len,
                              double ett, int sur, double u, double w, int dn, double *s)
{
    int jj = 0, n = q->np;
    double span = dn ? u - w : w - u;
    if (n == 5 && span <= 3.0) {
        /* BAGNOLD: a run at most 3 long is one panel, as [0,3] below, where it does not
           touch the surface */
        double ra = dn ? w : u, rb = dn ? u : w;
        if (!((sur > 0 && rb >= len) || (sur < 0 && ra <= 0.0))) {
            segremix__mfk_panel(q, up, emxs, zs, len, ett, 0, ra, rb, -1, s);
            return;
        }
    }
    if (n == 5 && span >= 4.5) {
        /* BAGNOLD: [0,1] and [1,3] as one panel [0,3] where it ends 1.5 before w and does
           not touch the surface: the integrands' poles at Im t = +-pi, at Re t = the anchor
           or farther, lie outside its Bernstein ellipse of rho = 4.8 (12 nodes: 5e-17) */
        double ra = dn ? u - 3.0 : u, rb = dn ? u : u + 3.0;
        if (!((sur > 0 && rb >= len) || (sur < 0 && ra <= 0.0))) { /* (n = 5: BAGNOLD) */
            segremix__mfk_panel(q, up, emxs, zs, len, ett, 0, ra, rb, 5, s);
            jj = 2;
        }
    }
    for (; jj < n; jj++) {
        double a = q->brk[jj], b = q->brk[jj + 1], ra, rb;
        int tab = 1, map = 0, last = 0; /* tab: a standard panel (its nodes' e^-tau tabulated) */
        if (a >= span) break;
        if (b >= span || (jj < n - 1 && span - b < 0.5 * (b - a))) { b = span; tab = 0; last = 1; }
        ra = dn ? (last ? w : u - b) : u + a;
        rb = dn ? u - a : (last ? w : u + b);
        if (q->kind == SEGREMIX_PROFILE_BAGNOLD) {
            if (sur > 0 && rb >= len) map = 1;
            if (sur < 0 && ra <= 0.0) map = -1;
        }
        segremix__mfk_panel(q, up, emxs, zs, len, ett, map, ra, rb, tab && !map ? jj : -1, s);
        if (last) break;
    }
}

/* One side: t from ts over the length len (given, not a difference of ends: at large z0
   the column is a sliver of t, and ts + len rounds at the scale of ts) */
static void segremix__mfk_side(segremix__mfk *q, int up, double ts, double len, double zs,
                               int sur, double tstar, double *s)
{
    double emxs = SEGREMIX_EXP(-ts), ett = up ? SEGREMIX_EXP(-ts - len) : 0.0, rs = tstar - ts;
    q->ts = ts;
    q->tstar = tstar;
    q->Ls = up ? SEGREMIX_LOG1P(q->omk * emxs) : segremix__softplus(ts - tstar);
    if (up || !(rs > 1.0)) {
        segremix__mfk_run(q, up, emxs, zs, len, ett, sur, 0.0, segremix__min(len, 36.0), 0, s);
        return;
    }
    {
        /* below with t* well past the start: [ts, t*] from both ends, then from t*; at most
           3 long, one panel (the poles at Im t = +-pi at its two ends lie outside its
           ellipse of rho = 4.8, as for [0,3]) unless BAGNOLD's side starts at the surface */
        double e1 = segremix__min(len, rs), m = 0.5 * e1;
        if (e1 <= 3.0 && !(q->kind == SEGREMIX_PROFILE_BAGNOLD && sur < 0))
            segremix__mfk_panel(q, up, emxs, zs, len, ett, 0, 0.0, e1, -1, s);
        else {
            segremix__mfk_run(q, up, emxs, zs, len, ett, sur, 0.0, m, 0, s);
            segremix__mfk_run(q, up, emxs, zs, len, ett, sur, e1, m, 1, s);
        }
        if (len > rs) segremix__mfk_run(q, up, emxs, zs, len, ett, sur, rs, segremix__min(len, rs + 36.0), 0, s);
    }
}

/* The dilogarithm Li2(x) = -int_0^x ln(1 - s)/s ds for x in [-1, 1]: on [0, 1/2] the
   Bernoulli series in u = -ln(1 - x) <= ln 2 (Li2 = sum B_n u^{n+1}/(n+1)!, terms falling
   like (u/2pi)^2 each: to u^19 the rest is below 1e-18); x < 0 by Landen's
   Li2(x) = -Li2(x/(x-1)) - ln^2(1-x)/2, x > 1/2 by Euler's reflection
   Li2(x) = pi^2/6 - ln x ln(1-x) - Li2(1-x). */
static double segremix__li2(double x)
{
    double u, u2;
    if (x < 0.0) {
        double l = SEGREMIX_LOG1P(-x);
        return -segremix__li2(x / (x - 1.0)) - 0.5 * l * l;
    }
    if (x >= 1.0) return 1.6449340668482264;
    if (x > 0.5) return 1.6449340668482264 - SEGREMIX_LOG(x) * SEGREMIX_LOG1P(-x) - segremix__li2(1.0 - x);
    u = -SEGREMIX_LOG1P(-x);
    u2 = u * u;
    return u - 0.25 * u2 +
           u * u2 * (0.027777777777777778 + u2 * (-2.7777777777777778e-4 + u2 * (4.7241118669690098e-6 +
           u2 * (-9.1857730746619636e-8 + u2 * (1.8978869988970999e-9 + u2 * (-4.0647616451442255e-11 +
           u2 * (8.9216910204564526e-13 + u2 * (-1.9939295860721076e-14 +
           u2 * 4.5189800296199182e-16))))))));
}

/* e^-|L| (0 past |L| = 745, without a call to exp there) */
static double segremix__mf_eabs(double L)
{
    double A = SEGREMIX_FABS(L);
    return A > 745.0 ? 0.0 : SEGREMIX_EXP(-A);
}

/* softplus(-|L|) and the Li2 part of Li2(-e^L) (Li2(-e^-|L|), negated for L > 0) from
   e = e^-|L|; past |L| = 36 both are +-e to 1e-32 relative */
static void segremix__mf_ltail(double L, double e, double *sp, double *li)
{
    double A = SEGREMIX_FABS(L);
    if (A > 36.0) {
        *sp = e;
        *li = L <= 0.0 ? -e : e;
        return;
    }
    *sp = SEGREMIX_LOG1P(e);
    *li = L <= 0.0 ? segremix__li2(-e) : -segremix__li2(-e);
}

/* 1/(1 + e^-x), without exp where it is 1 (x > 37) or below the smallest double */
static double segremix__sigmoid(double x)
{
    if (x > 37.0) return 1.0;
    if (x < -745.0) return 0.0;
    return 1.0 / (1.0 + SEGREMIX_EXP(-x));
}

/* LINEAR with kappa in closed form, wherever the layer lies: F = alpha phibar + 2 (1 - alpha) M1,
   M1 = int zeta phi dzeta. With zeta = z0 (G_b - G(x)), phi dzeta = z0 H'(x) dx,
   G' = 1 + kappa H' and int H dx = -Li2(-omk e^x)/omk, by parts
       M1 = -z0 H_t + z0^2 [Li2(-e^L_t) - Li2(-e^L_b)]/omk + kappa z0 phibar (H_b + H_t)/2,
   L = x - t* (omk e^x = e^L, H = softplus(L)/omk, H_b - H_t = phibar/z0), and with
   f(phi) dzeta = z0 sigma'(x) dx, int zeta f dzeta = z0 (phibar - phi_t):
       dF = alpha + 2 (1 - alpha) (phibar - phi_t)/(phi_b - phi_t).
   Where L > 0 the terms grow like L/omk and L^2: their parts polynomial in L are summed
   by hand (L_b - L_t = (1 - kappa phibar)/z0), P below, and M1 = P + R with R made of
   softplus(-|L|) and Li2(-e^-|L|) only. What is left still cancels where omk is small and
   the column rich in fines, and where z0 is large (M1 = phibar/2 + O(1/z0) from terms of
   z0's size): the terms' size T (with both Li2 parts, whose own roundings the difference
   keeps) bounds the rounding to a few T eps, and above T = 8 the call returns 0 for
   another rule to take it (as where dF would cancel; at T = 64 F moved by 1e-13 against
   phibar at kappa = 1 - 1e-15, at T = 16 by 3.4e-14 at kappa = 1 - 3.8e-15, z0 = 2e-13,
   phibar = 1 - 1.1e-15: found by tests/fuzz/fuzz_meanflux.c; not monotone). Measured over
   999 phibar in (0,1): the form takes every call to z0 = 0.11 (kappa = 0.99), 0.63
   (kappa = 0.9) and 1 (kappa <= 0.3); it is tried for
   z0 < 1 only (past it, and where it refuses a column at most 1 wide in x, segremix__mf_one). Errors (test_meanflux
   --full, with the rules that take over) at most 1.2e-14 in F, 2.4e-13 in dF. */
static int segremix__mf_linear_k(double alpha, double z0, double kappa, double phibar, double xb,
                                 double xt, double tstar, double *F, double *dF)
{
    double omk = 1.0 - kappa, Lb = xb - tstar, Lt = xt - tstar, P, R, T, zk = z0 / omk;
    double sb, st, lb, lt, r1, r2, r3;
    double sgn, ref, pb, pt, eb = segremix__mf_eabs(Lb), et = segremix__mf_eabs(Lt);
    /* |Li2(-e)| >= 3e/4 on [0, 1]: where the Li2 parts alone exceed T's bound, no more */
    if (!(z0 * zk * 0.75 * (eb + et) <= 8.0)) return 0;
    segremix__mf_ltail(Lb, eb, &sb, &lb);
    segremix__mf_ltail(Lt, et, &st, &lt);
    r1 = zk * st;
    r2 = z0 * zk * (lt - lb);
    r3 = 0.5 * kappa * phibar * zk * (sb + st);
    if (Lt > 0.0)
        P = 0.5 + 0.5 * kappa * (1.0 - phibar) / omk;
    else if (Lb > 0.0)
        P = z0 * zk * 1.6449340668482264 + 0.5 * (z0 * Lb) * (zk * Lb) + 0.5 * kappa * phibar * zk * Lb;
    else
        P = 0.0;
    R = r2 + r3 - r1;
    T = segremix__max(segremix__max(SEGREMIX_FABS(r1), z0 * zk * (SEGREMIX_FABS(lt) + SEGREMIX_FABS(lb))),
                      segremix__max(r3, P));
    if (!(T <= 8.0)) return 0;
    /* phi_b, phi_t as 1 - sigma(-x) where phibar > 1/2 (1 - phibar exact there) */
    sgn = phibar <= 0.5 ? 1.0 : -1.0;
    ref = phibar <= 0.5 ? phibar : 1.0 - phibar;
    pb = segremix__sigmoid(sgn * xb);
    pt = segremix__sigmoid(sgn * xt);
    /* dF's differences cancel where the column is nearly uniform: with x's own rounding
       (eps |x|, which moves p = sigma(x) by p (1 - p) eps |x|), the panels take the call
       where either difference would be known to less than 1e-12 */
    {
        double ut = pt + pt * (1.0 - pt) * (1.0 + SEGREMIX_FABS(xt));
        double en = 2.3e-16 * (ref + ut);
        double ed = 2.3e-16 * (pb + pb * (1.0 - pb) * (1.0 + SEGREMIX_FABS(xb)) + ut);
        if (!(en <= 1e-12 * SEGREMIX_FABS(ref - pt) && ed <= 1e-12 * SEGREMIX_FABS(pb - pt))) return 0;
    }
    *F = alpha * phibar + 2.0 * (1.0 - alpha) * (P + R);
    *dF = alpha + 2.0 * (1.0 - alpha) * (sgn * (ref - pt)) / (sgn * (pb - pt));
    return 1;
}

/* Sommerfeld's expansion with kappa > 0, where the layer lies well inside the column. By parts
   F = Gam(1) phi_t + int Gam(zeta(phi)) dphi (Gam = int_0 g), and with the tails dropped (phi at
   the surface and 1 - phi at the base below e^-36) F = E[Gam(phibar - z0 V)] with phi uniform
   on (0,1) and V = psi(phi) - E psi, psi = ln phi - ln(1 - phi)/omk + kr ln(1 - kappa phi) the
   steady state's zeta(phi) (dzeta/dphi = -z0/(phi (1 - phi)(1 - kappa phi))); its mean point
   is phibar itself. V's cumulants are closed: k_1 = 0 and, with om = 1/(1 - kappa),
       k_n = (n-1)! zeta(n) [(-1)^n + om^n - (kappa om)^n]      (n >= 2),
   i.e. E e^{sV} ~ Gamma(1+s) Gamma(1-om s)/Gamma(1-kappa om s) (kappa = 0: the logistic's
   2 (n-1)! zeta(n), n even; checked against quadrature of the moments to 7 digits, n <= 12,
   and here by tests/test_meanflux.c's reference). With M_n = r^n E[V^n]/n!, r = z0/(1-phibar),
   from A_j = r^j k_j/j! by M_n = sum_j (j/n) A_j M_{n-j}, Taylor's series of Gam about phibar:
     LINEAR  (Gam quadratic, exact): F = Gam(phibar) + (1 - alpha) z0^2 (pi^2/3) om, dF = g(phibar);
     BAGNOLD (Gam'' = (5/2) y^{1/2}, y = 1 - phibar): F = Gam + (5/2) y^{5/2} sum_n P_n M_n,
             dF = g - (5/2) y^{3/2} sum_n P_{n+1} M_n, P_n = prod_{j<n-2} (1/2 - j), n = 2..14.
   The series is asymptotic (P_n M_n ~ (n-3)! (r om)^n): with r om <= 1/28 the first term left
   out, n = 15, is below 3e-14 in F and 2e-13 in dF. The tails cost at most z0 om e^-36 x_b
   (the mean point's shift). Returns 0 where these bounds do not hold. */
static int segremix__mf_somm_k(int kind, double alpha, double z0, double kappa, double phibar,
                               double xb, double xt, double *F, double *dF)
{
    static const double zn[13] = { /* zeta(n)/n, n = 2..14 */
        0.82246703342411321824, 0.40068563438653142847, 0.27058080842778454788,
        0.20738555102867398527, 0.16955717699740818995, 0.14404989676884611812,
        0.12550966952474304242, 0.11133426586956469049, 0.10009945751278180853,
        0.090954017145829042233, 0.083353840546109004025, 0.076932516411352191473,
        0.071432946295361336059};
    static const double pn[14] = { /* P_n, n = 2..15 */
        1.0, 0.5, -0.25, 0.375, -0.9375, 3.28125, -14.765625, 81.2109375, -527.87109375,
        3959.033203125, -33651.7822265625, 319691.93115234375, -3356765.277099609375,
        38602800.6866455078125};
    static const double inv[15] = {0.0, 1.0, 1.0 / 2, 1.0 / 3, 1.0 / 4, 1.0 / 5, 1.0 / 6,
        1.0 / 7, 1.0 / 8, 1.0 / 9, 1.0 / 10, 1.0 / 11, 1.0 / 12, 1.0 / 13, 1.0 / 14}; /* 1/n */
    double om = 1.0 / (1.0 - kappa), y = 1.0 - phibar, r, ro, A[15], M[15], sf = 0.0, sd = 0.0, sq;
    double kp = 1.0, gs = 1.0, rp, rop;
    int n, j, N;
    if (!(xb >= 36.0 && xt <= -36.0 && z0 * om <= y / 28.0)) return 0;
    if (kind == SEGREMIX_PROFILE_LINEAR) {
        *F = segremix__mf_G(kind, alpha, phibar) + (1.0 - alpha) * z0 * z0 * 3.2898681336964529 * om;
        *dF = segremix__mf_g(kind, alpha, phibar);
        return 1;
    }
    r = z0 / y;
    ro = r * om;
    /* A_n = zeta(n)/n [(-r)^n + r (r om)^{n-1} (1 + kappa + .. + kappa^{n-1})]: om^n - (kappa om)^n
       as om^{n-1} times the geometric sum, which does not cancel as kappa -> 1. Terms to
       n = N only, N the first at which the next term's bound in dF, 5 |P_{N+2}| r (r om)^N
       (|M_n| <= 2 r (r om)^{n-1}: E[V^n]/n! <= 2 om^{n-1}, by the cumulants above for kappa
       from 0 to 1 - 1e-12, n <= 16), is below 1e-17: N = 14 only near r om = 1/28 */
    rp = r;
    rop = 1.0;
    for (N = 2;; N++) {
        kp *= kappa;
        gs += kp;
        rp *= r;
        rop *= ro;
        A[N] = zn[N - 2] * ((N & 1 ? -rp : rp) + r * rop * gs);
        if (N == 14 || (N >= 3 && 5.0 * SEGREMIX_FABS(pn[N]) * (r * rop * ro) <= 1e-17)) break;
    }
    M[0] = 1.0;
    M[1] = 0.0;
    for (n = 2; n <= N; n++) {
        double m = 0.0;
        for (j = 2; j <= n; j++) m += (double)j * A[j] * M[n - j];
        M[n] = m * inv[n];
    }
    for (n = N; n >= 2; n--) {
        sf += pn[n - 2] * M[n];
        sd += pn[n - 1] * M[n];
    }
    sq = SEGREMIX_SQRT(y);
    *F = (5.0 / 3.0) * phibar - (2.0 / 3.0) * (1.0 - y * y * sq) + 2.5 * y * y * sq * sf;
    *dF = segremix__mf_g(kind, alpha, phibar) - 2.5 * y * sq * sd;
    return 1;
}

/* ---- one Gauss panel over the whole column (LINEAR, z0 not small: any kappa) ----
   In the logit x the column is [x_t, x_b], of length L = x_b - x_t = (1 - kappa phibar)/z0
   exactly, and with H'(x) = e^x/(1 + omk e^x) (H of the kappa section; kappa = 0: sigma)
       F  = z0 int g(zeta(x)) H'(x) dx,
       dF = int g sigma (1 - sigma) dx / int sigma (1 - sigma) dx,
       1 - zeta(x) = z0 [(x - x_t) + kr ln((1 + omk e^x)/(1 + omk e^x_t))].
   Every singularity of these integrands lies at Im x = +-pi (the poles of sigma and of H' at
   x = 0 and at t* = -ln(omk), the branch points of the logarithm there), so a single
   N-point Gauss-Legendre rule over [x_t, x_b] converges at a rate set by L alone. N from L:
   the measured need over phibar, kappa = 0 .. 0.99 for |F - ref| < 1e-14,
   |dF - ref| < 1e-12, plus two nodes, rounded up to a tabulated rule (tests/test_meanflux.c
   checks the result against its long-double references on both sides of every step of the
   table). One exponential a node (kappa = 0: e^-|x|; kappa > 0: expm1 and a log1p,
   segremix__mf_vmath): no e^x is formed that can overflow, and sigma (1 - sigma) is scaled
   by e^{|x*|}, x* the point of the column nearest x = 0, so that it stays finite and normal
   as phibar nears 0 or 1. (BAGNOLD takes the Gauss-Jacobi rule of segremix__mf_bag_jacobi
   instead.)
   Gauss-Legendre on [0,1], the lower half of each rule (t_{N-1-i} = 1 - t_i, same weight): */
/* N = 6, 8, 10 */
static const unsigned char segremix__mf1_n[3] = {6, 8, 10};
static const unsigned short segremix__mf1_off[3] = {0, 3, 7};
static const double segremix__mf1_x[12] = {
    0.033765242898423989, 0.16939530676686773, 0.38069040695840156, 0.019855071751231884,
    0.10166676129318664, 0.2372337950418355, 0.40828267875217511, 0.01304673574141414,
    0.067468316655507746, 0.16029521585048781, 0.28330230293537639, 0.42556283050918442};
static const double segremix__mf1_w[12] = {
    0.085662246189585178, 0.1803807865240693, 0.23395696728634552, 0.050614268145188129,
    0.11119051722668724, 0.15685332293894363, 0.181341891689181, 0.033335672154344069,
    0.074725674575290293, 0.10954318125799102, 0.13463335965499817, 0.14776211235737644};

/* LINEAR's rule for a column of length L in x, as an index into segremix__mf1_n (N = 6 .. 10),
   or -1 beyond L = 1, where the panels of segremix__mfk_side cost less (measured,
   interleaved; LINEAR tries its closed form first below z0 = 1). The table gives the largest
   L each rule serves. */
static int segremix__mf1_rule(double L)
{
    static const double lin[3] = {0.1, 0.5, 1.0};
    int i;
    for (i = 0; i < 3; i++)
        if (L <= lin[i]) return i;
    return -1;
}

static void segremix__mf_one(double alpha, double z0, double kappa, double xt, double L, int rule,
                             double *F, double *dF)
{
    int n = segremix__mf1_n[rule], h = n / 2, i;
    const double *tx = segremix__mf1_x + segremix__mf1_off[rule], *tw = segremix__mf1_w + segremix__mf1_off[rule];
    double omk = 1.0 - kappa, kr = kappa / omk, ets = SEGREMIX_EXP(-SEGREMIX_FABS(xt));
    /* q0 = omk e^x_t/(1 + omk e^x_t), from e^-|x_t| */
    double q0 = xt >= 0.0 ? omk / (ets + omk) : omk * ets / (1.0 + omk * ets);
    /* |x*| and e^|x*|: x* = x_t when x_t > 0, x_b when x_b < 0, else 0 */
    double xb = xt + L, xs = xt > 0.0 ? xt : (xb < 0.0 ? -xb : 0.0), exs = SEGREMIX_EXP(segremix__min(xs, 600.0));
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, zl = z0 * L;
    double tau[10], jw[10], e[10], lg[10];
    /* the nodes in [0,1] and their weights */
    for (i = 0; i < h; i++) {
        tau[i] = tx[i];
        tau[n - 1 - i] = 1.0 - tx[i];
        jw[i] = jw[n - 1 - i] = tw[i];
    }
    /* the exponentials and logarithms in passes of their own (segremix__mf_vmath) */
    if (kappa == 0.0) {
        for (i = 0; i < n; i++) e[i] = -SEGREMIX_FABS(xt + L * tau[i]);
        segremix__mf_vmath(0, n, e); /* e^-|x| */
    } else {
        for (i = 0; i < n; i++) e[i] = L * tau[i];
        segremix__mf_vmath(1, n, e); /* expm1 */
        for (i = 0; i < n; i++) lg[i] = q0 * e[i];
        segremix__mf_vmath(2, n, lg); /* log1p */
    }
    for (i = 0; i < n; i++) {
        double x = xt + L * tau[i], y, g, ex, q, hp, sw;
        if (kappa == 0.0) {
            /* 1 - zeta = z0 d; ex = e^-|x|, q = 1/(1 + ex), sigma = q or ex q */
            y = zl * tau[i];
            ex = e[i];
            q = 1.0 / (1.0 + ex);
            hp = x >= 0.0 ? q : ex * q;
        } else {
            double em = e[i];
            y = z0 * (L * tau[i] + kr * lg[i]);
            if (xt >= 0.0) ex = ets / (1.0 + em);
            else ex = x < 0.0 ? ets * (1.0 + em) : 1.0 / (ets * (1.0 + em));
            q = 1.0 / (1.0 + ex);
            hp = x >= 0.0 ? 1.0 / (ex + omk) : ex / (1.0 + omk * ex);
        }
        y = segremix__min(1.0, y);
        g = alpha + 2.0 * (1.0 - alpha) * (1.0 - y);
        sw = (xs > 600.0 ? SEGREMIX_EXP(xs - SEGREMIX_FABS(x)) : ex * exs) * (q * q);
        s0 += jw[i] * g * hp;
        s1 += jw[i] * g * sw;
        s2 += jw[i] * sw;
    }
    *F = zl * s0;
    *dF = s1 / s2;
}

/* F and dF for 0 < kappa < 1, 0 < phibar < 1, z0 in [SHARP, UNIFORM), a = phibar/z0 >= 1e-300 */
static void segremix__mf_kappa(int kind, double alpha, double z0, double kappa, double phibar,
                               double *F, double *dF)
{
    segremix__mfk q;
    double a = phibar / z0, b = (1.0 - phibar) / z0, omk = 1.0 - kappa, A, lA, lB, xb, xt, dl, tstar;
    double s1[3] = {0.0, 0.0, 0.0}, s2[3] = {0.0, 0.0, 0.0}, f;
    int rule;
    q.kind = kind;
    q.alpha = alpha;
    q.z0 = z0;
    q.omk = omk;
    q.kr = kappa / omk;
    q.np = kind == SEGREMIX_PROFILE_BAGNOLD ? 5 : 4;
    q.fastlog = z0 * q.kr <= 1.0;
    q.brk = q.np == 5 ? segremix__mf_brk5 : segremix__mf_brk4;
    q.ex = q.np == 5 ? segremix__mf_ex5 : segremix__mf_ex4;
    q.em = q.np == 5 ? segremix__mf_em5 : segremix__mf_em4;
    tstar = -SEGREMIX_LOG1P(-kappa);
    /* x_b = ln(expm1(omk a)) - ln(1 - e^-b) - ln(omk); ln expm1(A) = A + ln(1 - e^-A) */
    A = omk * a;
    lA = A > 50.0 ? A : SEGREMIX_LOG(SEGREMIX_EXPM1(A));
    lB = b > 50.0 ? 0.0 : segremix__log1mexp(b);
    xb = (lA - lB) + tstar; /* lA - lB = x_b - t* = ln(omk e^{x_b}) */
    /* x_b - x_t; 1 - kappa phibar as omk + kappa (1 - phibar) where that is the exact form
       (kappa near 1 and phibar near 1 leave 1e-4 of it, and 1e-12 of 1e-4 would be lost) */
    dl = (phibar > 0.5 ? omk + kappa * (1.0 - phibar) : 1.0 - kappa * phibar) / z0;
    xt = xb - dl;
    if (segremix__mf_somm_k(kind, alpha, z0, kappa, phibar, xb, xt, F, dF)) return;
    if (kind == SEGREMIX_PROFILE_LINEAR && z0 < 1.0 &&
        segremix__mf_linear_k(alpha, z0, kappa, phibar, xb, xt, tstar, F, dF))
        return;
    if (kind == SEGREMIX_PROFILE_BAGNOLD && dl <= 10.0) {
        segremix__mf_bag_jacobi(z0, kappa, phibar, xt, dl, F, dF);
        return;
    }
    rule = kind == SEGREMIX_PROFILE_LINEAR ? segremix__mf1_rule(dl) : -1;
    if (rule >= 0) {
        segremix__mf_one(alpha, z0, kappa, xt, dl, rule, F, dF);
        return;
    }
    if (xb <= 0.0) {
        /* all of the column above the centre */
        segremix__mfk_side(&q, 1, -xb, dl, 0.0, 1, tstar, s1);
        f = z0 * s1[0];
    } else if (xt >= (kind == SEGREMIX_PROFILE_BAGNOLD ? -0.5 : 0.0)) {
        /* all below (BAGNOLD: also when the centre is within 1/2 in t of the surface, whose
           branch point the panels then start from) */
        segremix__mfk_side(&q, 0, xt, dl, 1.0, -1, tstar, s2);
        f = 1.0 - z0 * s2[0];
    } else {
        /* zeta_c = z0 [G(x_b) - G(0)] = z0 [x_b + kr ln((1 + omk e^x_b)/(2 - kappa))], from the
           x_b the sides use (so that the frame is consistent whatever x_b's rounding) */
        /* (ln(2 - kappa) as log1p(omk): log(2 - kappa) would lose all but ulp/omk of it, and
           kr multiplies it by 1/omk) */
        double zc = xb < 1.0 ? z0 * (xb + q.kr * SEGREMIX_LOG1P(omk * SEGREMIX_EXPM1(xb) / (2.0 - kappa)))
                             : z0 * (xb + q.kr * (segremix__softplus(lA - lB) - SEGREMIX_LOG1P(omk)));
        zc = segremix__min(1.0, segremix__max(0.0, zc));
        segremix__mfk_side(&q, 1, 0.0, dl - xb, zc, 1, tstar, s1);
        segremix__mfk_side(&q, 0, 0.0, xb, zc, 0, tstar, s2);
        f = segremix__mf_G(kind, alpha, zc) + z0 * (s1[0] - s2[0]);
    }
    *F = f;
    *dF = (s1[1] + s2[1]) / (s1[2] + s2[2]);
}

SEGREMIX_DEF int segremix_mean_flux(const segremix_params *p, double h, double phibar, int profile,
                                    double alpha, double *F, double *dF)
{
    double z0, f, df;
    if (!p || !F) return SEGREMIX_ERR_NULL;
    if (!(p->S >= 0.0) || !(p->D >= 0.0) || !segremix__finite(p->S) || !segremix__finite(p->D) ||
        segremix__bad_kappa(p->kappa))
        return SEGREMIX_ERR_PARAMS;
    if (!(h >= 0.0) || !segremix__finite(h)) return SEGREMIX_ERR_DEPTH;
    if (profile != SEGREMIX_PROFILE_PLUG && profile != SEGREMIX_PROFILE_LINEAR &&
        profile != SEGREMIX_PROFILE_BAGNOLD) return SEGREMIX_ERR_PARAMS;
    if (profile == SEGREMIX_PROFILE_LINEAR && !(alpha >= 0.0 && alpha <= 1.0)) return SEGREMIX_ERR_PARAMS;
    if (!(phibar >= -SEGREMIX_PHI_TOL && phibar <= 1.0 + SEGREMIX_PHI_TOL)) return SEGREMIX_ERR_PHI;
    phibar = segremix__min(1.0, segremix__max(0.0, phibar));
    if (profile == SEGREMIX_PROFILE_LINEAR && alpha == 1.0) profile = SEGREMIX_PROFILE_PLUG;
    /* as segremix_column_equilibrium: S = 0 uniform, D = 0 sharp (S h may underflow) */
    z0 = p->S > 0.0 ? (p->D > 0.0 ? p->D / (p->S * h) : 0.0) : SEGREMIX__MF_Z0_UNIFORM;
    if (profile == SEGREMIX_PROFILE_PLUG || !(z0 < SEGREMIX__MF_Z0_UNIFORM)) {
        /* F = phibar int g = phibar; error of the cut O(phibar (1 - phibar)/z0) < 1e-17 */
        f = phibar;
        df = 1.0;
    } else if (z0 < SEGREMIX__MF_Z0_SHARP) {
        /* the sharp state; its distance to the z0 > 0 one is O(z0) */
        f = segremix__mf_G(profile, alpha, phibar);
        df = segremix__mf_g(profile, alpha, phibar);
    } else {
        double a = phibar / z0, b = (1.0 - phibar) / z0, s1[3] = {0.0, 0.0, 0.0}, s2[3] = {0.0, 0.0, 0.0};
        double dL, c;
        int lim = phibar <= 0.0 || a < 1e-300; /* F = phibar dF(0), to O(phibar^2) */
        if (lim || phibar >= 1.0) {
            /* the limit shapes: w proportional to e^{-zeta/z0} or e^{-(1-zeta)/z0}; with
               kappa, e^{-(1 - kappa)(1-zeta)/z0} at phibar = 1 (G ~ -ln(1-phi)/(1-kappa)) */
            if (phibar < 0.5) segremix__mf_side(profile, alpha, z0, 0.0, 1.0, 1.0, 0.0, 0, s1);
            else if (p->kappa == 0.0) segremix__mf_side(profile, alpha, z0, 1.0, -1.0, 1.0, 0.0, 0, s2);
            else segremix__mf_side(profile, alpha, z0 / (1.0 - p->kappa), 1.0, -1.0, 1.0, 0.0, 0, s2);
            df = (s1[1] + s2[1]) / (s1[2] + s2[2]);
            f = phibar < 0.5 ? phibar * df : 1.0;
        } else if (p->kappa != 0.0) {
            segremix__mf_kappa(profile, alpha, z0, p->kappa, phibar, &f, &df);
        } else {
            /* c = phibar + z0 [ln(1 - e^-a) - ln(1 - e^-b)] (ERRATA), x at the base -c/z0 */
            double cu; /* 1 - c */
            int rule;
            /* ln(1 - e^-x) > -e^-50 = -2e-22 for x > 50: 0 there, which spares two libm
               calls (and exp's slow underflow path when z0 is small) */
            dL = (a > 50.0 ? 0.0 : segremix__log1mexp(a)) - (b > 50.0 ? 0.0 : segremix__log1mexp(b));
            c = phibar + z0 * dL;
            cu = (1.0 - phibar) - z0 * dL;
            if (c >= 28.0 * z0 && cu >= 28.0 * z0 && z0 <= 1.0 / 56.0) {
                /* the whole layer is inside the column (both tails below e^-36): Sommerfeld's
                   expansion about c, F = G(c) + sum_k 2 eta(2k) z0^2k g^(2k-1)(c) and
                   dF = g(c) + sum_k 2 eta(2k) z0^2k g^(2k)(c). LINEAR: one term, exact.
                   BAGNOLD: terms to z0^10; the next one is below 1.3e-13 in F and 2.5e-12 in
                   dF while (z0/(1-c))^2 <= 1/28^2, z0 <= 1/56. The tails cut off are below
                   e^-28 (F: z0 e^-28 < 2e-14). */
                if (profile == SEGREMIX_PROFILE_LINEAR) {
                    f = segremix__mf_G(profile, alpha, c) + 3.2898681336964529 * (1.0 - alpha) * z0 * z0;
                    df = segremix__mf_g(profile, alpha, c);
                } else {
                    const double e2 = 1.6449340668482264, e4 = 1.8940656589944915,
                                 e6 = 1.9711021825948698, e8 = 1.992466003705295,
                                 e10 = 1.998079015196543;
                    double sq = SEGREMIX_SQRT(cu), r = (z0 / cu) * (z0 / cu), zz = z0 * z0;
                    f = segremix__mf_G(profile, alpha, c) +
                        sq * zz * (2.5 * e2 - r * (0.625 * e4 + r * ((75.0 / 32.0) * e6 +
                                                                 r * ((4725.0 / 128.0) * e8 + r * (675675.0 / 512.0) * e10))));
                    df = segremix__mf_g(profile, alpha, c) -
                         zz / sq * (1.25 * e2 + r * ((15.0 / 16.0) * e4 + r * ((525.0 / 64.0) * e6 +
                                                                 r * ((51975.0 / 256.0) * e8 + r * (10135125.0 / 1024.0) * e10))));
                }
                *F = segremix__min(1.0, segremix__max(0.0, f));
                if (dF) *dF = df;
                return SEGREMIX_OK;
            }
            if (profile == SEGREMIX_PROFILE_BAGNOLD && z0 >= 0.1) {
                /* (L <= 10: N <= 32; its cost does not depend on phibar, where the forms
                   below cost up to 1.3x more at z0 = 0.1 .. 0.14, measured interleaved) */
                segremix__mf_bag_jacobi(z0, 0.0, phibar, dL - b, 1.0 / z0, &f, &df);
                *F = segremix__min(1.0, segremix__max(0.0, f));
                if (dF) *dF = df;
                return SEGREMIX_OK;
            }
            if (profile == SEGREMIX_PROFILE_BAGNOLD && a + dL >= 4.5) {
                /* (z0 < 0.1) the centre 4.5 or more above the base: the complete Fermi-Dirac
                   integrals (from 3 on, their tail's longer series costs more than the panels at
                   z0 ~ 0.1, measured interleaved: the dearest calls 1.15-1.3x) */
                segremix__mf_bag_fd(z0, phibar, b - dL, a + dL, cu, &f, &df);
                *F = segremix__min(1.0, segremix__max(0.0, f));
                if (dF) *dF = df;
                return SEGREMIX_OK;
            }
            /* LINEAR, a column short in x: one panel (x_t = dL - b, L = 1/z0) */
            rule = profile == SEGREMIX_PROFILE_LINEAR ? segremix__mf1_rule(1.0 / z0) : -1;
            if (rule >= 0) {
                segremix__mf_one(alpha, z0, 0.0, dL - b, 1.0 / z0, rule, &f, &df);
                *F = segremix__min(1.0, segremix__max(0.0, f));
                if (dF) *dF = df;
                return SEGREMIX_OK;
            }
            if (profile == SEGREMIX_PROFILE_LINEAR && z0 < 1.0 &&
                segremix__mf_linear_k(alpha, z0, 0.0, phibar, a + dL, dL - b, 0.0, &f, &df)) {
                /* the closed form of the kappa section at kappa = 0 (x at the base c/z0 =
                   a + dL, at the surface (c - 1)/z0 = dL - b) */
                *F = segremix__min(1.0, segremix__max(0.0, f));
                if (dF) *dF = df;
                return SEGREMIX_OK;
            }
            if (c <= 0.0) {
                segremix__mf_side(profile, alpha, z0, 0.0, 1.0, 1.0, SEGREMIX_EXP(-(-a - dL)), 0, s1);
                f = s1[0];
            } else if (c >= 1.0) {
                /* x at the surface (c - 1)/z0 = -b + dL, >= 0 (BAGNOLD never comes here: the
                   forms above take every c >= 4.5 z0) */
                segremix__mf_side(profile, alpha, z0, 1.0, -1.0, 1.0, SEGREMIX_EXP(-(dL - b)), 0, s2);
                f = 1.0 - s2[0];
            } else {
                if (profile == SEGREMIX_PROFILE_BAGNOLD) segremix__mf_bag_up(z0, cu, b - dL, s1);
                else segremix__mf_side(profile, alpha, z0, c, 1.0, cu, 1.0, 0, s1);
                segremix__mf_side(profile, alpha, z0, c, -1.0, c, 1.0, 0, s2);
                f = segremix__mf_G(profile, alpha, c) + s1[0] - s2[0];
            }
            /* (BAGNOLD's side above the centre in closed form holds its int g w to round-off
               of z0: kept >= 0, as it is, where z0 itself is near that round-off) */
            df = segremix__max(0.0, (s1[1] + s2[1]) / (s1[2] + s2[2]));
        }
    }
    *F = segremix__min(1.0, segremix__max(0.0, f));
    if (dF) *dF = df;
    return SEGREMIX_OK;
}
#endif /* SEGREMIX_NO_HOST */

/* ==== many columns: implementation ==== */
#ifndef SEGREMIX_NO_COLUMNS
#define SEGREMIX__W SEGREMIX_LANES
#define SEGREMIX__CHUNK 64 /* columns per validation chunk */

/* Lane workspace (doubles), W = SEGREMIX_LANES lanes of the kernel: X with its guard layer
   (np+1 layers), G and Q (np+1 faces), INV (the pivots: nz), ERR (np), CB (one block), the r of the
   pivots in INV (W); then one column and one w column (nz+1 each) and
   segremix_work_size(nz) bytes for the columns stepped one by one. */
static size_t segremix__lanes_doubles(int nz)
{
    size_t np = (size_t)segremix__padded(nz);
    return (np + 1) * SEGREMIX__W * 3 + (size_t)nz * SEGREMIX__W + np * SEGREMIX__W +
           SEGREMIX__B * SEGREMIX__W + SEGREMIX__W + 2 * ((size_t)nz + 1);
}

SEGREMIX_DEF size_t segremix_columns_work_size(int nz, int ncol)
{
    size_t a, b;
    if (nz < 1 || ncol < 1) return 0;
    b = segremix_work_size(nz);
    if (b == 0) return 0;
    if ((size_t)nz > ((size_t)-1) / (8 * SEGREMIX__W * sizeof(double)) - 16) return 0;
    a = segremix__lanes_doubles(nz) * sizeof(double);
    if (a > (size_t)-1 - b) return 0;
    return a + b;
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

/* Lane i of the block X written to column dst (stride ls). */
static void segremix__lane_out(int nz, const double *X, int i, double *dst, ptrdiff_t ls)
{
    int k;
    for (k = 0; k < nz; k++) dst[(ptrdiff_t)k * ls] = X[(size_t)k * SEGREMIX__W + (size_t)i];
}

SEGREMIX_DEF int segremix_step_columns(const segremix_params *p, int nz, int ncol,
                                       const double *h, double dt, double *phi,
                                       ptrdiff_t layer_stride, ptrdiff_t col_stride,
                                       const double *w, ptrdiff_t w_layer_stride,
                                       ptrdiff_t w_col_stride, void *work)
{
    const ptrdiff_t ls = layer_stride, cs = col_stride, wls = w_layer_stride, wcs = w_col_stride;
    double *X, *G, *Q, *INV, *ERR, *CB, *RP, *col, *wcol, *ws, ps;
    int j0, k, l, rc, have_piv = 0, np;
    size_t nwork, nphi, nw = 0, nh;
    const void *sphi, *sw = NULL;
    segremix__sub_fn sub;
    if (!p || !h || !phi || !work) return SEGREMIX_ERR_NULL;
    if (nz < 1 || ncol < 1) return SEGREMIX_ERR_SIZE;
    nwork = segremix_columns_work_size(nz, ncol);
    if (nwork == 0) return SEGREMIX_ERR_SIZE;
    if ((uintptr_t)work % sizeof(double) != 0) return SEGREMIX_ERR_WORK; /* used as doubles */
    rc = segremix__check_params(p);
    if (rc != SEGREMIX_OK) return rc;
    if (segremix__bad_dt(dt)) return SEGREMIX_ERR_DT;
    if (!segremix__distinct(nz, ls, ncol, cs)) return SEGREMIX_ERR_ALIAS;
    sphi = segremix__span(phi, nz, ls, ncol, cs, &nphi);
    if (w) sw = segremix__span(w, nz + 1, wls, ncol, wcs, &nw);
    nh = (size_t)ncol * sizeof(double);
    if (segremix__overlap(sphi, nphi, work, nwork) || segremix__overlap(sw, nw, work, nwork) ||
        segremix__overlap(sphi, nphi, sw, nw) || segremix__overlap(h, nh, work, nwork) ||
        segremix__overlap(h, nh, sphi, nphi))
        return SEGREMIX_ERR_ALIAS;
    np = segremix__padded(nz);
    X = (double *)work + SEGREMIX__W; /* after its guard layer */
    G = X + (size_t)np * SEGREMIX__W;
    Q = G + ((size_t)np + 1) * SEGREMIX__W;
    INV = Q + ((size_t)np + 1) * SEGREMIX__W;
    ERR = INV + (size_t)nz * SEGREMIX__W; /* the pivots */
    CB = ERR + (size_t)np * SEGREMIX__W;
    RP = CB + SEGREMIX__B * SEGREMIX__W;
    col = RP + SEGREMIX__W;
    wcol = col + nz + 1;
    ws = wcol + nz + 1;

    /* 1. Validate every column before writing anything: branch-free passes in the order
       of the layout (whole layers, or whole columns), then, only if one found something
       or w is given, each column with segremix_step's own tests. */
    {
        int j, bad = 0;
        for (j = 0; j < ncol; j++) bad |= !segremix__finite(h[j]) || h[j] < 0.0;
        if (!bad) {
            if (ls == 1) /* column-major: each column is contiguous */
                for (j = 0; j < ncol; j++) bad |= segremix__bad_phi(nz, phi + (ptrdiff_t)j * cs, 1, p->phi_tol);
            else
                for (k = 0; k < nz; k++) bad |= segremix__bad_phi(ncol, phi + (ptrdiff_t)k * ls, cs, p->phi_tol);
        }
        if (bad || w)
            for (j = 0; j < ncol; j++) {
                rc = segremix__check_column(nz, h[j], dt, phi + (ptrdiff_t)j * cs, ls,
                                            w ? w + (ptrdiff_t)j * wcs : NULL, wls, p->phi_tol);
                if (rc != SEGREMIX_OK)
                    return j < INT_MAX / SEGREMIX_COLUMN_BASE - 1
                               ? rc - SEGREMIX_COLUMN_BASE * (j + 1) : rc;
            }
    }
    SEGREMIX_ASSERT(SEGREMIX__W == SEGREMIX__MAXW);
    sub = segremix__sub_for(SEGREMIX__W);
    ps = p->kappa == 0.0 ? 0.5 : segremix__phistar(p->kappa); /* as segremix__ws_flux */

    /* 2. Step blocks of W consecutive columns. Lanes whose plan is the plain order-1
       regime go through the W-lane kernel together, each with its own c, r and count;
       the others one by one. */
    for (j0 = 0; j0 < ncol; j0 += SEGREMIX__W) {
        int nl = ncol - j0 < SEGREMIX__W ? ncol - j0 : SEGREMIX__W;
        int ns[SEGREMIX__W], lane[SEGREMIX__W];
        double cc[SEGREMIX__W], rr[SEGREMIX__W];
        for (l = 0; l < nl; l++) {
            int j = j0 + l;
            segremix__plan pl;
            segremix__plan_call(p, nz, h[j], dt, &pl);
            ns[l] = 0; /* 0: one by one */
            if (p->order == 1 && pl.kind == SEGREMIX__P_EXPL && (pl.c > 0.0) == (p->S > 0.0) &&
                (pl.r > 0.0) == (p->D > 0.0)) {
                ns[l] = pl.nsub;
                cc[l] = pl.c;
                rr[l] = pl.r;
            }
            if (ns[l] == 0) {
                segremix__one_column(p, nz, j, h[j], dt, phi, ls, cs, w, wls, wcs, col, wcol, ws);
                ns[l] = -1; /* done */
            }
        }
        for (;;) {
            /* a group: the lanes left whose sub-step count is at most twice the smallest;
               all run the largest count, each lane is written out after its own count */
            int nb = 0, nmin = 0, nmax = 0, n, i, whole;
            double r8[SEGREMIX__W];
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
                    int j = j0 + lane[i];
                    segremix__one_column(p, nz, j, h[j], dt, phi, ls, cs, w, wls, wcs, col, wcol, ws);
                    ns[lane[i]] = -1;
                }
                continue;
            }
            for (i = 0; i < SEGREMIX__W; i++) { /* spare lanes repeat the first */
                int li = lane[i < nb ? i : 0];
                for (k = 0; k < SEGREMIX__B; k++) CB[k * SEGREMIX__W + i] = cc[li];
                r8[i] = rr[li];
            }
            whole = nb == SEGREMIX__W && cs == 1 && lane[SEGREMIX__W - 1] == SEGREMIX__W - 1;
            /* gather, bounded to [0,1] as segremix_step does first, and the remap */
            if (whole && !w) {
                for (k = 0; k < nz; k++)
                    memcpy(X + (size_t)k * SEGREMIX__W, phi + (ptrdiff_t)k * ls + j0,
                           SEGREMIX__W * sizeof(double));
                /* one pass over the block; a lane with nothing outside is left as it is */
                if (segremix__outside(nz * SEGREMIX__W, X, 1))
                    for (i = 0; i < SEGREMIX__W; i++) segremix__take_in(nz, X + i, SEGREMIX__W);
            } else {
                for (i = 0; i < SEGREMIX__W; i++) {
                    int j = j0 + lane[i < nb ? i : 0];
                    double *x = col;
                    segremix__load(nz, phi + (ptrdiff_t)j * cs, ls, col);
                    if (w) { /* (remapped and brought into [0,1]) */
                        x = ws;
                        segremix__sigma(nz, h[j] / (double)nz, dt, w + (ptrdiff_t)j * wcs, wls,
                                        col, x, wcol, ws + nz + 1);
                    } else
                        segremix__take_in(nz, x, 1);
                    for (k = 0; k < nz; k++) X[(size_t)k * SEGREMIX__W + (size_t)i] = x[k];
                }
            }
            segremix__k_start(SEGREMIX__W, nz, X, G, Q, ERR);
            if (p->D > 0.0 && !(have_piv && memcmp(RP, r8, sizeof r8) == 0)) {
                segremix__piv_for()(nz, r8, INV);
                memcpy(RP, r8, sizeof r8);
                have_piv = 1;
            }
            /* the sub-steps in stretches up to the next lane's own count; the lanes whose
               count ends there leave the block, finished (the lane goes on being computed,
               and is not used again); the last stretch finishes every lane */
            for (n = 0; n < nmax;) {
                int nn = nmax;
                unsigned fin = 0; /* the lanes that finish after this stretch */
                for (i = 0; i < nb; i++)
                    if (ns[lane[i]] > n && ns[lane[i]] < nn) nn = ns[lane[i]];
                for (i = 0; i < nb; i++)
                    if (ns[lane[i]] == nn) fin |= 1u << i;
                if (nn == nmax) fin = ~0u; /* every lane, the spare ones too */
                sub(nz, nn - n, CB, p->kappa, ps, p->S > 0.0, p->D > 0.0, X, G, Q, INV, ERR, fin);
                if (nn < nmax)
                    for (i = 0; i < nb; i++)
                        if (ns[lane[i]] == nn) {
                            segremix__lane_out(nz, X, i, phi + (ptrdiff_t)(j0 + lane[i]) * cs, ls);
                            ns[lane[i]] = -1;
                        }
                n = nn;
            }
            if (whole && nmin == nmax) {
                for (k = 0; k < nz; k++)
                    memcpy(phi + (ptrdiff_t)k * ls + j0, X + (size_t)k * SEGREMIX__W,
                           SEGREMIX__W * sizeof(double));
            } else {
                for (i = 0; i < nb; i++)
                    if (ns[lane[i]] == nmax)
                        segremix__lane_out(nz, X, i, phi + (ptrdiff_t)(j0 + lane[i]) * cs, ls);
            }
            for (i = 0; i < nb; i++) ns[lane[i]] = -1;
        }
    }
    return SEGREMIX_OK;
}
#endif /* SEGREMIX_NO_COLUMNS */

#ifdef SEGREMIX__NO_CONTRACT
#if defined(__clang__)
#pragma float_control(pop)
#else
#pragma GCC pop_options
#endif
#endif
/* back to the unit's own floating-point mode (see the -ffast-math note at the top) */
#ifdef SEGREMIX__PRECISE_END
SEGREMIX__PRECISE_END
#endif
#endif /* SEGREMIX_IMPLEMENTATION_DONE */
#endif /* SEGREMIX_IMPLEMENTATION */

/*
   REVISION HISTORY
     unreleased          one kernel for segremix_step and every lane of
                         segremix_step_columns (bit for bit on every input, checked by a
                         differential fuzzer), its roundings given back once a call (mass
                         within 1 eps over 1e6 calls), blocked twisted solve, run-time
                         AVX2/AVX-512F dispatch; params.phi_tol; params.kappa (the asymmetric
                         flux) and segremix_step_var, segremix_profile_shear; the coarse
                         regime on whole-layer unions with a limited linear remap back;
                         segremix_mean_flux (with kappa: the asymmetric steady state;
                         BAGNOLD at kappa = 0 in one variable: a Gauss-Jacobi rule
                         for (1-zeta)^{3/2}, the Fermi-Dirac integrals F_1/2 and F_3/2,
                         the side above the centre in closed form;
                         LINEAR in closed form below z0 = 1; one Gauss panel over a
                         column short in the logit, 6 to 40 nodes by its length, with
                         exp, expm1 and log1p inline, two an instruction on SSE2);
                         precise floating-point mode in -ffast-math units; the end of a
                         call vectorised, the lanes' solve and pivots across lanes, the
                         solve forming its pivots' products itself; capped fronts at D = 0
                         come back as steps; segremix_step_var's D = 0 equilibrium is the
                         sharp state, with D = 0 on some faces the regions fill from the
                         base, and a closed face stays closed on the coarse grid; an
                         optimising GCC unit builds the implementation at -O2
                         (SEGREMIX_KEEP_OPT_LEVEL keeps its level; -O3 ran it up to 1.9x
                         slower); step_columns finishes its early lanes in one pass;
                         segremix_mean_flux with kappa > 0 takes Sommerfeld's series
                         where the layer lies well inside (closed-form cumulants); the
                         kappa > 0 steady state keeps its mean for kappa within 1e-15 of
                         1 and for means below 1e-73 (found by fuzz_meanflux); the sigma
                         remap in one pass and, with the w test, dispatched to AVX2 (a
                         shear costs a call 1.22-1.26x the call without, was 1.35-1.45x,
                         make bench-shear);
                         segremix_layer_thickness runs segremix_step's own w test;
                         segremix_mean_flux's square roots, e^x, expm1 and log1p four an
                         instruction with AVX/AVX2 and the kappa > 0 panel dispatched (same
                         bits), kappa = 0 BAGNOLD's whole panels summed in pairs with
                         tabulated weights, [0,1] and [1,3] as one panel, kappa > 0 nodes
                         off libm: BAGNOLD 0.51-0.83x the time where it ran split panels
                         (make bench-meanflux-ab). The
                         workspace sizes changed (ask segremix_work_size).
     0.1.0 (2026-12-14)  first release: the column step, steady state, result codes;
                         segremix_step_columns (blocks of SEGREMIX_LANES columns, bit for
                         bit equal to segremix_step); two-ended sweeps; cheaper steady state.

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
