/* tests/bench/meanflux_ab_unit.c - one header's segremix_mean_flux behind a name of its own,
   for tests/bench/meanflux_ab.c (built twice: -DHDR="..." -DNAME=...). */
#define SEGREMIX_IMPLEMENTATION
#define SEGREMIX_STATIC
#include HDR

double NAME(int kind, double kappa, int n, const double *z0, const double *phibar);
double NAME(int kind, double kappa, int n, const double *z0, const double *phibar)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        segremix_params p = segremix_params_default(1.0, z0[i]);
        double F = 0.0, dF = 0.0;
        p.kappa = kappa;
        segremix_mean_flux(&p, 1.0, phibar[i], kind, 0.3, &F, &dF);
        s += F + dF;
    }
    return s;
}
