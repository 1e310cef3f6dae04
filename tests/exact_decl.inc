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
