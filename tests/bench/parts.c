/* tests/bench/parts.c - where the time of one call goes (issue 9): the pieces of one
   segremix_step call (order 1, S = 1, D = 0.1, h = 1, dt = 1e-3: one sub-step) timed one by
   one on one column, for nz = 20 and 100, beside the whole call. Thread CPU time, best of
   7 runs of about 2e5 calls. It calls the implementation's private functions, so it
   follows them; a benchmark, never a test. `make bench-parts`. */
#define _POSIX_C_SOURCE 199309L
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <math.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

enum { P_PLAN, P_TAKEIN, P_START, P_PIVOTS, P_FLUX, P_UPDATE, P_SOLVE, P_FINISH, P_SUB, P_STEP, NP };
static const char *pname[NP] = {"planner (segremix__plan_call)", "entry bound (take_in)",
                                "start (zero ERR, pads)", "pivots (r = D tau/dz^2)",
                                "flux pass", "compensated update", "diffusion solve",
                                "finish (E given back, bound)",
                                "one sub-step + finish, dispatched", "segremix_step, whole call"};

static volatile double sink;

static double piece(int what, int nz, const segremix_params *p, double *phi, void *work,
                    segremix__ws *ws, const segremix__plan *pl)
{
    enum { N = 200000 };
    double best = 1e30, CB[SEGREMIX__B];
    int rep, n, j;
    segremix__sub_fn sub = segremix__sub_for(1);
    for (j = 0; j < SEGREMIX__B; j++) CB[j] = pl->c;
    for (rep = 0; rep < 7; rep++) {
        double t0 = now();
        for (n = 0; n < N; n++) {
            segremix__plan q;
            switch (what) {
            case P_PLAN: segremix__plan_call(p, nz, 1.0 + 1e-12 * (n & 1), 1e-3, &q); sink = q.c; break;
            case P_TAKEIN: segremix__take_in(nz, ws->X, 1); break;
            case P_START: segremix__k_start(1, nz, ws->X, ws->G, ws->Q, ws->ERR); break;
            case P_PIVOTS: segremix__pivots(nz, pl->r * (1.0 + 1e-9 * (n & 1)), ws->INV); break;
            case P_FLUX: segremix__k_flux(1, nz, CB, 0.0, 0.5, ws->X, ws->G); break;
            case P_UPDATE: segremix__k_update(1, nz, ws->X, ws->Q, ws->ERR); break;
            case P_SOLVE: segremix__k_solve(1, nz, ws->INV, ws->X, ws->Q); break;
            case P_FINISH: sub(nz, 0, CB, 0.0, 0.5, 0, 0, ws->X, ws->G, ws->Q, ws->INV, ws->ERR, 1u); break;
            case P_SUB: sub(nz, 1, CB, 0.0, 0.5, 1, 1, ws->X, ws->G, ws->Q, ws->INV, ws->ERR, 1u); break;
            default: segremix_step(p, nz, 1.0, 1e-3, phi, NULL, work); break;
            }
        }
        t0 = (now() - t0) / N * 1e9;
        if (t0 < best) best = t0;
    }
    sink = ws->X[nz / 2] + phi[nz / 2];
    return best;
}

int main(void)
{
    static const int NZ[2] = {20, 100};
    int a, i, k;
    printf("### ns per piece of one segremix_step call (order 1, dt = 1e-3, one sub-step), gcc -O2\n\n");
    printf("| piece | nz = 20 | nz = 100 |\n|---|---|---|\n");
    {
        double t[2][NP];
        for (a = 0; a < 2; a++) {
            int nz = NZ[a];
            segremix_params p = segremix_params_default(1.0, 0.1);
            double *phi = (double *)malloc((size_t)nz * sizeof(double));
            void *work = malloc(segremix_work_size(nz));
            segremix__ws ws;
            segremix__plan pl;
            segremix__ws_init(nz, (double *)work, &ws);
            segremix__plan_call(&p, nz, 1.0, 1e-3, &pl);
            for (k = 0; k < nz; k++) phi[k] = ws.X[k] = 0.5 + 0.4 * sin(6.0 * (k + 0.5) / nz);
            segremix__k_start(1, nz, ws.X, ws.G, ws.Q, ws.ERR);
            segremix__pivots(nz, pl.r, ws.INV);
            for (i = 0; i < NP; i++) {
                if (i == P_STEP) segremix__ws_init(nz, (double *)work, &ws); /* the step owns work */
                t[a][i] = piece(i, nz, &p, phi, work, &ws, &pl);
                if (i == P_PIVOTS) segremix__pivots(nz, pl.r, ws.INV);
            }
            free(phi);
            free(work);
        }
        for (i = 0; i < NP; i++) printf("| %s | %.1f | %.1f |\n", pname[i], t[0][i], t[1][i]);
        printf("| sum of the pieces (planner to finish) | %.1f | %.1f |\n",
               t[0][P_PLAN] + t[0][P_TAKEIN] + t[0][P_START] + t[0][P_PIVOTS] + t[0][P_FLUX] + 2 * t[0][P_UPDATE] + t[0][P_SOLVE] + t[0][P_FINISH],
               t[1][P_PLAN] + t[1][P_TAKEIN] + t[1][P_START] + t[1][P_PIVOTS] + t[1][P_FLUX] + 2 * t[1][P_UPDATE] + t[1][P_SOLVE] + t[1][P_FINISH]);
    }
    printf("\n(the sum counts the update twice: once after the flux, once after the solve)\n");
    return 0;
}
