/* tests/bench/bench.c - how fast is the step (issue 6). Built twice by tests/bench/bench.mk
   (gcc -O2, and gcc -O3 -march=native) and run by `make bench`; never part of make test.
     bench speed  [svg]   ns per cell-update: segremix_step, segremix_step_columns
                          (layer-major and column-major), the plain scheme, the
                          read-and-write pass; the three target ratios; the stiff and the
                          late-run (subnormal) checks
     bench error  [svg]   L1 error against a reference against run time
   Timings are thread CPU time (CLOCK_THREAD_CPUTIME_ID), so other processes on the
   machine cost us less than in wall time; each figure is the median of REPS trials run
   interleaved with the figures it is compared with, the spread (max-min)/median beside. */
#define _POSIX_C_SOURCE 199309L
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "plain.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <math.h>

#define REPS 7
#define TRIAL_S 0.004 /* seconds of work per trial, at least one call */

static double cpu_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

enum { M_STEP, M_COLS_LM, M_COLS_CM, M_PLAIN, M_RW, M_STEPW, NM };
static const char *mname[NM] = {"segremix_step", "step_columns LM", "step_columns CM", "plain", "read+write",
                                "segremix_step, shear w"};

typedef struct scene {
    int nz, ncol;
    double dt, S, D;
    double *cm, *lm, *h; /* column-major and layer-major copies of the state, depths */
    void *work, *cwork;
    double *pw;          /* plain scheme work */
    double *w;           /* a shear's face flux for M_STEPW (nz+1) */
} scene;

static double S_DEF = 1.0, D_DEF = 0.1;

static void scene_init(scene *s, int nz, int ncol, double dt, int vary_h)
{
    int j, k;
    size_t n = (size_t)nz * (size_t)ncol;
    s->nz = nz; s->ncol = ncol; s->dt = dt; s->S = S_DEF; s->D = D_DEF;
    s->cm = (double *)malloc(n * sizeof(double));
    s->lm = (double *)malloc(n * sizeof(double));
    s->h = (double *)malloc((size_t)ncol * sizeof(double));
    s->work = malloc(segremix_work_size(nz));
    s->cwork = malloc(segremix_columns_work_size(nz, ncol));
    s->pw = (double *)malloc(3 * (size_t)nz * sizeof(double));
    s->w = (double *)malloc(((size_t)nz + 1) * sizeof(double));
    for (k = 0; k <= nz; k++) /* the face flux of a linear shear's divergence, small against dz/dt */
        s->w[k] = 0.2 * ((double)k / nz) * (1.0 - (double)k / nz);
    for (j = 0; j < ncol; j++) {
        s->h[j] = vary_h ? 1.0 + 0.1 * sin(0.37 * j) : 1.0;
        for (k = 0; k < nz; k++) {
            double z = (k + 0.5) / nz, v = 0.5 + 0.4 * sin(6.0 * z + 0.1 * j);
            s->cm[(size_t)j * nz + k] = v;
            s->lm[(size_t)k * ncol + j] = v;
        }
    }
}

static void scene_free(scene *s)
{
    free(s->cm); free(s->lm); free(s->h); free(s->work); free(s->cwork); free(s->pw); free(s->w);
}

static volatile double sink;

static void run(scene *s, int m, int calls)
{
    segremix_params p = segremix_params_default(s->S, s->D);
    int c, j, nz = s->nz, ncol = s->ncol;
    size_t n = (size_t)nz * (size_t)ncol, i;
    for (c = 0; c < calls; c++) {
        switch (m) {
        case M_STEP:
            for (j = 0; j < ncol; j++)
                segremix_step(&p, nz, s->h[j], s->dt, s->cm + (size_t)j * nz, NULL, s->work);
            break;
        case M_STEPW:
            for (j = 0; j < ncol; j++)
                segremix_step(&p, nz, s->h[j], s->dt, s->cm + (size_t)j * nz, s->w, s->work);
            break;
        case M_COLS_LM:
            segremix_step_columns(&p, nz, ncol, s->h, s->dt, s->lm, ncol, 1, NULL, 0, 0, s->cwork);
            break;
        case M_COLS_CM:
            segremix_step_columns(&p, nz, ncol, s->h, s->dt, s->cm, 1, nz, NULL, 0, 0, s->cwork);
            break;
        case M_PLAIN:
            for (j = 0; j < ncol; j++) plain_step(s->S, s->D, nz, s->h[j], s->dt, s->cm + (size_t)j * nz, s->pw);
            break;
        default: /* the floor: read every value and write it back */
            for (i = 0; i < n; i++) s->lm[i] = s->lm[i] + 0.0;
            sink = s->lm[n / 2];
            break;
        }
    }
}

/* median and spread of REPS interleaved trials of each method in ms[], ns per cell-update */
static void measure(scene *s, const int *ms, int nms, double *med, double *spread)
{
    double t[NM][REPS];
    int calls[NM], a, r;
    double cells = (double)s->nz * (double)s->ncol;
    for (a = 0; a < nms; a++) { /* calibrate (and warm up) */
        double t0 = cpu_now(), el;
        run(s, ms[a], 1);
        el = cpu_now() - t0;
        calls[a] = el >= TRIAL_S ? 1 : (int)(TRIAL_S / (el > 1e-7 ? el : 1e-7)) + 1;
    }
    for (r = 0; r < REPS; r++)
        for (a = 0; a < nms; a++) {
            double t0 = cpu_now();
            run(s, ms[a], calls[a]);
            t[a][r] = (cpu_now() - t0) / (calls[a] * cells) * 1e9;
        }
    for (a = 0; a < nms; a++) {
        qsort(t[a], REPS, sizeof(double), cmp_d);
        med[a] = t[a][REPS / 2];
        spread[a] = (t[a][REPS - 1] - t[a][0]) / med[a];
    }
}

/* ---- SVG, written by hand: log-log axes, polylines, labels ---- */
typedef struct svgplot {
    FILE *f;
    double x0, x1, y0, y1; /* log10 ranges */
    int w, hgt;
} svgplot;

static double sx(const svgplot *g, double x) { return 70 + (log10(x) - g->x0) / (g->x1 - g->x0) * (g->w - 280); }
static double sy(const svgplot *g, double y) { return g->hgt - 50 - (log10(y) - g->y0) / (g->y1 - g->y0) * (g->hgt - 90); }

static int svg_open(svgplot *g, const char *path, const char *title, const char *xl, const char *yl,
                    double x0, double x1, double y0, double y1)
{
    int e;
    g->f = fopen(path, "w");
    if (!g->f) return 0;
    g->w = 820; g->hgt = 480;
    g->x0 = floor(log10(x0)); g->x1 = ceil(log10(x1)); g->y0 = floor(log10(y0)); g->y1 = ceil(log10(y1));
    if (g->x1 <= g->x0) g->x1 = g->x0 + 1;
    if (g->y1 <= g->y0) g->y1 = g->y0 + 1;
    fprintf(g->f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" font-family=\"sans-serif\" font-size=\"12\">\n", g->w, g->hgt);
    fprintf(g->f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n<text x=\"70\" y=\"22\" font-size=\"14\">%s</text>\n", title);
    for (e = (int)g->x0; e <= (int)g->x1; e++) {
        double X = sx(g, pow(10.0, e));
        fprintf(g->f, "<line x1=\"%.1f\" y1=\"40\" x2=\"%.1f\" y2=\"%d\" stroke=\"#ddd\"/><text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">1e%d</text>\n",
                X, X, g->hgt - 50, X, g->hgt - 32, e);
    }
    for (e = (int)g->y0; e <= (int)g->y1; e++) {
        double Y = sy(g, pow(10.0, e));
        fprintf(g->f, "<line x1=\"70\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"#ddd\"/><text x=\"64\" y=\"%.1f\" text-anchor=\"end\">1e%d</text>\n",
                Y, g->w - 210, Y, Y + 4, e);
    }
    fprintf(g->f, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">%s</text>\n", (g->w - 210 + 70) / 2, g->hgt - 12, xl);
    fprintf(g->f, "<text x=\"16\" y=\"%d\" transform=\"rotate(-90 16 %d)\" text-anchor=\"middle\">%s</text>\n", g->hgt / 2, g->hgt / 2, yl);
    return 1;
}

static const char *colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

static void svg_line(svgplot *g, int idx, const char *label, const double *x, const double *y, int n, int dashed)
{
    int i;
    const char *c = colours[idx % 8];
    if (!g->f) return;
    fprintf(g->f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"2\"%s points=\"", c, dashed ? " stroke-dasharray=\"6 4\"" : "");
    for (i = 0; i < n; i++) fprintf(g->f, "%.1f,%.1f ", sx(g, x[i]), sy(g, y[i]));
    fprintf(g->f, "\"/>\n");
    for (i = 0; i < n; i++) fprintf(g->f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"/>\n", sx(g, x[i]), sy(g, y[i]), c);
    if (label[0])
        fprintf(g->f, "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"%s\" stroke-width=\"2\"/><text x=\"%d\" y=\"%d\">%s</text>\n",
                g->w - 200, 50 + 18 * idx, g->w - 175, 50 + 18 * idx, c, g->w - 170, 54 + 18 * idx, label);
}

static void svg_close(svgplot *g)
{
    if (!g->f) return;
    fprintf(g->f, "</svg>\n");
    fclose(g->f);
}

/* ---- the speed tables ---- */
static const int NZS[] = {25, 50, 100, 200, 400};
static const int NCOLS[] = {1, 1000, 100000};
static const double DTS[] = {1e-3, 0.05};

static void speed(const char *svgpath, const char *build)
{
    int a, b, c, i;
    static double fig[2][3][5][NM]; /* dt, ncol, nz, method */
    printf("### ns per cell-update (%s), S = %g, D = %g, depths 1 +- 0.1 (varying by column)\n\n", build, S_DEF, D_DEF);
    printf("median of %d interleaved trials (spread = (max-min)/median); x plain = plain / method, x r+w = method / read-and-write pass\n\n", REPS);
    for (a = 0; a < 2; a++)
        for (c = 0; c < 3; c++) {
            printf("dt = %g, ncol = %d\n\n| nz |", DTS[a], NCOLS[c]);
            for (i = 0; i < NM; i++) printf(" %s |", mname[i]);
            printf(" step x plain | cols LM x plain | cols LM x r+w |\n|---|");
            for (i = 0; i < NM + 3; i++) printf("---|");
            printf("\n");
            for (b = 0; b < 5; b++) {
                scene s;
                double med[NM], spr[NM];
                int ms[NM] = {M_STEP, M_COLS_LM, M_COLS_CM, M_PLAIN, M_RW};
                if ((double)NCOLS[c] * NZS[b] > 2e7) { /* 100000 x 400: 320 MB a copy; as time allows */
                    printf("| %d | (not run: %g MB a copy) |\n", NZS[b], 16e-6 * NCOLS[c] * NZS[b] / 2);
                    for (i = 0; i < NM; i++) fig[a][c][b][i] = 0.0;
                    continue;
                }
                scene_init(&s, NZS[b], NCOLS[c], DTS[a], 1);
                measure(&s, ms, NM, med, spr);
                printf("| %d |", NZS[b]);
                for (i = 0; i < NM; i++) printf(" %.3f (%.0f%%) |", med[i], 100 * spr[i]);
                printf(" %.2f | %.2f | %.2f |\n", med[M_PLAIN] / med[M_STEP], med[M_PLAIN] / med[M_COLS_LM], med[M_COLS_LM] / med[M_RW]);
                for (i = 0; i < NM; i++) fig[a][c][b][i] = med[i];
                scene_free(&s);
                fflush(stdout);
            }
            printf("\n");
        }
    if (svgpath) {
        svgplot g;
        double x[5], y[5];
        char title[200];
        sprintf(title, "ns per cell-update, ncol = 1000, dt = 1e-3 (solid) and 0.05 (dashed), %s", build);
        if (svg_open(&g, svgpath, title, "layers nz", "ns per cell-update", 20, 500, 0.01, 200)) {
            for (a = 0; a < 2; a++)
                for (i = 0; i < NM; i++) {
                    for (b = 0; b < 5; b++) { x[b] = NZS[b]; y[b] = fig[a][1][b][i]; }
                    svg_line(&g, i, a == 0 ? mname[i] : "", x, y, 5, a);
                }
            svg_close(&g);
        }
    }
}

/* the least of n alternated trials of calls calls each, methods ms[0..nms-1], ns per
   cell-update: on a shared machine the least of many short alternated trials moves by a few
   per cent where the median of a few long ones moves by tens (T5's ratio, stop 15) */
static void least(scene *s, const int *ms, int nms, int n, int calls, double *best)
{
    int a, r;
    double cells = (double)s->nz * (double)s->ncol;
    for (a = 0; a < nms; a++) best[a] = 1e30;
    for (r = 0; r < n; r++)
        for (a = 0; a < nms; a++) {
            double t0 = cpu_now(), e;
            run(s, ms[a], calls);
            e = (cpu_now() - t0) / (calls * cells) * 1e9;
            if (e < best[a]) best[a] = e;
        }
}

/* the three targets, each ratio measured side by side in one run */
static void targets(const char *build)
{
    double med[NM], spr[NM];
    printf("### targets (%s)\n\n", build);
    {
        scene s;
        int ms[2] = {M_STEP, M_PLAIN};
        scene_init(&s, 100, 1, 1e-3, 0);
        measure(&s, ms, 2, med, spr);
        printf("T1 segremix_step vs plain, nz = 100, dt = 1e-3, one column: step %.3f ns (%.0f%%), plain %.3f ns (%.0f%%): plain/step = %.2f (target >= 3)\n",
               med[0], 100 * spr[0], med[1], 100 * spr[1], med[1] / med[0]);
        scene_free(&s);
    }
    {
        scene s;
        int ms[2] = {M_STEP, M_PLAIN};
        scene_init(&s, 20, 1, 1e-3, 0);
        measure(&s, ms, 2, med, spr);
        printf("T1b segremix_step vs plain, nz = 20, dt = 1e-3, one column: step %.3f ns (%.0f%%), plain %.3f ns (%.0f%%): plain/step = %.2f (target >= 2)\n",
               med[0], 100 * spr[0], med[1], 100 * spr[1], med[1] / med[0]);
        {
            int m5[2] = {M_STEP, M_STEPW};
            double b5[2];
            least(&s, m5, 2, 401, 1000, b5);
            printf("T5 segremix_step with a shear w against w = NULL, nz = 20: %.3f ns against %.3f ns (the least of 401 alternated trials of 1000 calls): ratio %.2f (target <= 1.3)\n",
                   b5[1], b5[0], b5[1] / b5[0]);
        }
        scene_free(&s);
    }
    {
        int vh;
        for (vh = 0; vh < 2; vh++) {
            scene s;
            int ms[1] = {M_COLS_LM};
            scene_init(&s, 100, 1000, 1e-3, vh);
            measure(&s, ms, 1, med, spr);
            printf("T2 step_columns layer-major, ncol = 1000, nz = 100, dt = 1e-3, %s depths: %.3f ns per cell-update (%.0f%%) (target <= 0.6)\n",
                   vh ? "varying" : "equal", med[0], 100 * spr[0]);
            scene_free(&s);
        }
    }
    {
        int vh;
        for (vh = 0; vh < 2; vh++) {
            scene s;
            int ms[2] = {M_COLS_LM, M_RW};
            scene_init(&s, 100, 100000, 1e-3, vh);
            measure(&s, ms, 2, med, spr);
            printf("T2' step_columns layer-major, ncol = 100000, nz = 100, %s depths: %.3f ns (%.0f%%), read+write pass %.3f ns (%.0f%%): ratio %.2f (target <= 3)\n",
                   vh ? "varying" : "equal", med[0], 100 * spr[0], med[1], 100 * spr[1], med[0] / med[1]);
            scene_free(&s);
        }
    }
    {
        /* stiff: S dt nz/h = 1e4 with the same z0 = D/(S h) = 0.1 as the ordinary call */
        scene o, st;
        double mo[NM], so[NM], ms2[NM], ss2[NM];
        int m1[1] = {M_STEP}, m2[1] = {M_COLS_LM}, j;
        scene_init(&o, 100, 1000, 1e-3, 0);
        scene_init(&st, 100, 1000, 1e-3, 0);
        for (j = 0; j < 1000; j++) st.h[j] = 1e-5;
        st.D = D_DEF * 1e-5;
        measure(&o, m1, 1, mo, so);
        measure(&st, m1, 1, ms2, ss2);
        printf("T3 stiff (S dt nz/h = 1e4, z0 = 0.1), segremix_step per column, nz = 100: stiff %.3f ns (%.0f%%), ordinary %.3f ns (%.0f%%): ratio %.2f (target <= 3)\n",
               ms2[0], 100 * ss2[0], mo[0], 100 * so[0], ms2[0] / mo[0]);
        measure(&o, m2, 1, mo, so);
        measure(&st, m2, 1, ms2, ss2);
        printf("T3' stiff, step_columns layer-major, ncol = 1000: stiff %.3f ns (%.0f%%), ordinary %.3f ns (%.0f%%): ratio %.2f\n",
               ms2[0], 100 * ss2[0], mo[0], 100 * so[0], ms2[0] / mo[0]);
        scene_free(&o);
        scene_free(&st);
    }
    {
        /* subnormals: a sharp front (z0 = 1e-4) run long, so that the pure regions hold
           values that decay towards and below the smallest normal double */
        segremix_params p = segremix_params_default(1.0, 1e-5);
        double phi[100], *work = (double *)malloc(segremix_work_size(100));
        double t0, early, late, tiny = 1.0;
        int k, n;
        for (k = 0; k < 100; k++) phi[k] = 0.5;
        t0 = cpu_now();
        for (n = 0; n < 2000; n++) segremix_step(&p, 100, 1.0, 1e-3, phi, NULL, work);
        early = cpu_now() - t0;
        for (n = 0; n < 60000; n++) segremix_step(&p, 100, 1.0, 1e-3, phi, NULL, work);
        for (k = 0; k < 100; k++) if (phi[k] > 0.0 && phi[k] < tiny) tiny = phi[k];
        t0 = cpu_now();
        for (n = 0; n < 2000; n++) segremix_step(&p, 100, 1.0, 1e-3, phi, NULL, work);
        late = cpu_now() - t0;
        printf("T4 late run (S = 1, D = 1e-5, t = 62): smallest nonzero phi %.3g; 2000 calls late %.3f ms, early %.3f ms: ratio %.2f\n",
               tiny, 1e3 * late, 1e3 * early, late / early);
        free(work);
    }
    printf("\n");
}

/* ---- error against run time ---- */
/* reference: the default scheme on NREF layers with one sub-step per host step at
   courant 0.9 (dt_ref = 0.9 dz/S), averaged onto the coarse layers */
#define NREF 12800
static void run_to(int which, const segremix_params *p, int nz, double T, double dt, double *phi, void *work, double *pw)
{
    int n = (int)floor(T / dt + 0.5), i;
    for (i = 0; i < n; i++) {
        if (which == 0) segremix_step(p, nz, 1.0, dt, phi, NULL, work);
        else plain_step(p->S, p->D, nz, 1.0, dt, phi, pw);
    }
}

static void error_table(const char *svgpath, const char *build)
{
    static const double T[2] = {0.5, 5.0};
    const int nopt = 5;
    const char *oname[5] = {"order 1, courant 0.9", "order 1, courant 0.5", "order 1, courant 0.25", "order 2", "plain"};
    double *ref = (double *)malloc(NREF * sizeof(double)), *rw = (double *)malloc(segremix_work_size(NREF));
    double *pw = (double *)malloc(3 * NREF * sizeof(double));
    static double err[2][2][5][5], tim[2][2][5][5]; /* case, dt, option, nz */
    int cse, a, o, b, k;
    double S = 1.0, D = 0.02;
    printf("### L1 error against run time (%s), S = %g, D = %g, h = 1, phi(0) = 0.5\n\n", build, S, D);
    printf("case t = 0.5 (segregating; reference: default scheme on %d layers, dt = 0.9 dz/S), case t = 5 (steady; reference: the exact cell averages of (3.4), segremix_steady_state).\n", NREF);
    printf("error = mean over layers of |phi - ref|; time = CPU microseconds for the whole run of one column.\n\n");
    for (cse = 0; cse < 2; cse++) {
        segremix_params pr = segremix_params_default(S, D);
        if (cse == 0) {
            double dtr = 0.9 * (1.0 / NREF) / S;
            int n = (int)ceil(T[0] / dtr);
            for (k = 0; k < NREF; k++) ref[k] = 0.5;
            dtr = T[0] / n;
            for (k = 0; k < n; k++) segremix_step(&pr, NREF, 1.0, dtr, ref, NULL, rw);
        }
        for (a = 0; a < 2; a++) {
            printf("t = %g, dt = %g\n\n| option |", T[cse], DTS[a]);
            for (b = 0; b < 5; b++) printf(" nz = %d: L1 / us |", NZS[b]);
            printf("\n|---|");
            for (b = 0; b < 5; b++) printf("---|");
            printf("\n");
            for (o = 0; o < nopt; o++) {
                printf("| %s |", oname[o]);
                for (b = 0; b < 5; b++) {
                    int nz = NZS[b], i, q;
                    double phi[400], cref[400], e = 0.0, t0, best = 1e30;
                    void *work = malloc(segremix_work_size(nz));
                    segremix_params p = segremix_params_default(S, D);
                    if (o == 1) p.courant = 0.5;
                    if (o == 2) p.courant = 0.25;
                    if (o == 3) p.order = 2;
                    for (k = 0; k < nz; k++) phi[k] = 0.5;
                    if (o == 3 && segremix_step(&p, nz, 1.0, DTS[a], phi, NULL, work) != SEGREMIX_OK) {
                        printf(" n/a |");
                        err[cse][a][o][b] = tim[cse][a][o][b] = 0.0;
                        free(work);
                        continue;
                    }
                    for (q = 0; q < 3; q++) { /* best of three: run time of the whole run */
                        for (k = 0; k < nz; k++) phi[k] = 0.5;
                        t0 = cpu_now();
                        run_to(o == 4, &p, nz, T[cse], DTS[a], phi, work, pw);
                        t0 = cpu_now() - t0;
                        if (t0 < best) best = t0;
                    }
                    if (cse == 0)
                        for (k = 0; k < nz; k++) {
                            int f = NREF / nz;
                            double s2 = 0.0;
                            for (i = 0; i < f; i++) s2 += ref[k * f + i];
                            cref[k] = s2 / f;
                        }
                    else
                        segremix_steady_state(nz, D / S, 0.5, cref);
                    for (k = 0; k < nz; k++) e += fabs(phi[k] - cref[k]);
                    e /= nz;
                    err[cse][a][o][b] = e;
                    tim[cse][a][o][b] = best * 1e6;
                    printf(" %.2e / %.0f |", e, best * 1e6);
                    free(work);
                }
                printf("\n");
                fflush(stdout);
            }
            printf("\n");
        }
    }
    if (svgpath) {
        svgplot g;
        double x[5], y[5];
        char title[200];
        int idx = 0;
        sprintf(title, "L1 error at t = 0.5 against run time, nz = 25..400, dt = 1e-3 solid, 0.05 dashed (%s)", build);
        if (svg_open(&g, svgpath, title, "CPU microseconds per column run", "L1 error", 1, 1e6, 1e-5, 1e-1)) {
            for (a = 0; a < 2; a++)
                for (o = 0; o < nopt; o++) {
                    if (tim[0][a][o][0] == 0.0) continue;
                    for (b = 0; b < 5; b++) { x[b] = tim[0][a][o][b]; y[b] = err[0][a][o][b] > 0 ? err[0][a][o][b] : 1e-16; }
                    svg_line(&g, o, a == 0 ? oname[o] : "", x, y, 5, a);
                }
            svg_close(&g);
        }
        (void)idx;
    }
    free(ref); free(rw); free(pw);
}

int main(int argc, char **argv)
{
    const char *what = argc > 1 ? argv[1] : "speed";
    const char *svg = argc > 2 ? argv[2] : NULL;
    const char *build = argc > 3 ? argv[3] : "this build";
    if (strcmp(what, "speed") == 0) { targets(build); speed(svg, build); }
    else if (strcmp(what, "targets") == 0) targets(build);
    else if (strcmp(what, "error") == 0) error_table(svg, build);
    else { fprintf(stderr, "usage: %s speed|targets|error [svg] [label]\n", argv[0]); return 2; }
    return 0;
}
