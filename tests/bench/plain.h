/* tests/bench/plain.h - the plain per-column scheme the benchmark compares against:
   what a careful engineer writes first from the textbook. Same splitting as segremix
   order 1 (sub-steps at Courant 0.9, Lie: explicit Godunov segregation then backward-Euler
   diffusion), but the flux is the branchy textbook Godunov and the diffusion is the
   textbook Thomas algorithm for phi, rebuilt on every sub-step (a divide and a
   multiply-subtract in the loop-carried chain of the forward sweep). No remap (w = NULL). */
#ifndef PLAIN_H
#define PLAIN_H
#include <math.h>

static double plain_godunov(double a, double b)
{
    double ga = a * (a - 1.0), gb = b * (b - 1.0);
    if (a <= b) {
        if (a <= 0.5 && 0.5 <= b) return -0.25;
        return ga < gb ? ga : gb;
    }
    return ga > gb ? ga : gb;
}

/* work: 3 nz doubles */
static void plain_step(double S, double D, int nz, double h, double dt, double *phi, double *work)
{
    double dz = h / nz, *cp = work, *dp = work + nz, *f = work + 2 * nz;
    int n = (int)ceil(S * dt / (0.9 * dz)), s, k;
    double tau, c, r;
    if (n < 1) n = 1;
    tau = dt / n;
    c = S * tau / dz;
    r = D * tau / (dz * dz);
    for (s = 0; s < n; s++) {
        /* explicit Godunov step */
        f[0] = 0.0;
        for (k = 1; k < nz; k++) f[k] = S * plain_godunov(phi[k - 1], phi[k]);
        for (k = 0; k < nz - 1; k++) phi[k] -= (c / S) * (f[k + 1] - f[k]);
        phi[nz - 1] += (c / S) * f[nz - 1];
        /* backward Euler: -r x[k-1] + (1 + 2r) x[k] - r x[k+1] = phi[k], Neumann ends */
        {
            double a = -r, b0 = 1.0 + r, m;
            cp[0] = a / b0;
            dp[0] = phi[0] / b0;
            for (k = 1; k < nz; k++) {
                double bk = k == nz - 1 ? 1.0 + r : 1.0 + 2.0 * r;
                m = bk - a * cp[k - 1];
                cp[k] = a / m;
                dp[k] = (phi[k] - a * dp[k - 1]) / m;
            }
            phi[nz - 1] = dp[nz - 1];
            for (k = nz - 2; k >= 0; k--) phi[k] = dp[k] - cp[k] * phi[k + 1];
        }
        for (k = 0; k < nz; k++) phi[k] = phi[k] < 0.0 ? 0.0 : phi[k] > 1.0 ? 1.0 : phi[k];
    }
}
#endif
