/* tests/check_plain.c - at equal nz and dt the default scheme is no less accurate than
   the plain scheme a user would write (first-order Godunov with sub-steps at Courant 0.9,
   then one backward-Euler diffusion step over dt by a textbook Thomas solve: Lie
   splitting), on the paper's initial states. The reference is a fine order-2 run
   (nz = 3200, averaged onto the coarse layers), whose own error is far below the
   differences compared here. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "test.h"
#include <stdlib.h>

static void init(double *phi, int nz, int kind)
{
    int k;
    for (k = 0; k < nz; k++) {
        double z = (k + 0.5) / nz;
        phi[k] = kind == 0 ? 0.55 : kind == 1 ? (z > 0.5 ? 1.0 : 0.0) : (z < 0.5 ? 1.0 : 0.0);
    }
}

/* the plain scheme, as a user would write it */
static void plain_step(int nz, double S, double D, double dt, double *phi, double *a, double *b, double *c, double *d)
{
    double dz = 1.0 / nz, cfl = S * dt / dz;
    int n = (int)ceil(cfl / 0.9), s, k;
    double lam = dt / n / dz, r = D * dt / (dz * dz);
    if (n < 1) n = 1;
    for (s = 0; s < n; s++) {
        double fl = 0.0, prev = phi[0];
        for (k = 0; k < nz; k++) {
            double fr = 0.0;
            if (k < nz - 1) {
                double L = k == 0 ? prev : prev, R = phi[k + 1];
                if (L <= R) {
                    double m = L > 0.5 ? L : (R < 0.5 ? R : 0.5);
                    fr = S * m * (m - 1.0);
                } else {
                    double f1 = S * L * (L - 1.0), f2 = S * R * (R - 1.0);
                    fr = f1 > f2 ? f1 : f2;
                }
            }
            prev = phi[k + 1 < nz ? k + 1 : k];
            phi[k] = phi[k] - lam * (fr - fl);
            fl = fr;
        }
    }
    if (D > 0.0) {
        for (k = 0; k < nz; k++) {
            a[k] = k > 0 ? -r : 0.0;
            c[k] = k < nz - 1 ? -r : 0.0;
            b[k] = 1.0 - a[k] - c[k];
            d[k] = phi[k];
        }
        for (k = 1; k < nz; k++) {
            double m = a[k] / b[k - 1];
            b[k] -= m * c[k - 1];
            d[k] -= m * d[k - 1];
        }
        phi[nz - 1] = d[nz - 1] / b[nz - 1];
        for (k = nz - 2; k >= 0; k--) phi[k] = (d[k] - c[k] * phi[k + 1]) / b[k];
    }
}

int main(int argc, char **argv)
{
    enum { NREF = 3200 };
    static const double Ds[] = {0.02, 0.1, 0.5}, dts[] = {1e-3, 1e-2, 0.05};
    static const int nzs[] = {50, 100};
    double *ref = (double *)malloc(NREF * sizeof(double));
    double *phi = (double *)malloc(100 * sizeof(double)), *pl = (double *)malloc(100 * sizeof(double));
    double *a = (double *)malloc(400 * sizeof(double));
    void *work = malloc(segremix_work_size(NREF));
    int kind, i, j, l;
    double T = 0.5;
    test_init(argc, argv);
    for (kind = 0; kind < 3; kind++)
        for (l = 0; l < 3; l++) {
            segremix_params pr = segremix_params_default(1.0, Ds[l]);
            int n, nref = (int)(T / 2e-4 + 0.5);
            pr.order = 2;
            init(ref, NREF, kind);
            for (n = 0; n < nref; n++) segremix_step(&pr, NREF, 1.0, 2e-4, ref, NULL, work);
            for (i = 0; i < 2; i++)
                for (j = 0; j < 3; j++) {
                    int nz = nzs[i], k, m, steps = (int)(T / dts[j] + 0.5), agg = NREF / nz;
                    segremix_params p = segremix_params_default(1.0, Ds[l]);
                    double e1 = 0.0, e2 = 0.0;
                    init(phi, nz, kind);
                    init(pl, nz, kind);
                    for (n = 0; n < steps; n++) {
                        segremix_step(&p, nz, 1.0, dts[j], phi, NULL, work);
                        plain_step(nz, 1.0, Ds[l], dts[j], pl, a, a + 100, a + 200, a + 300);
                    }
                    for (k = 0; k < nz; k++) {
                        double avg = 0.0;
                        for (m = 0; m < agg; m++) avg += ref[k * agg + m];
                        avg /= agg;
                        e1 += fabs(phi[k] - avg) / nz;
                        e2 += fabs(pl[k] - avg) / nz;
                    }
                    CHECK(e1 <= e2 * (1.0 + 1e-9) + 1e-15,
                          "kind %d D %.2f nz %d dt %.3g: L1 default %.4e <= plain %.4e", kind, Ds[l], nz, dts[j], e1, e2);
                }
        }
    free(ref); free(phi); free(pl); free(a); free(work);
    return test_summary(argv[0]);
}
