/* examples/docs/snippets.c - runs the C snippets of docs/integration.md (extracted into
   build/snippets by examples/docs/docs.mk) and checks what the guide says they do. */
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "tests/test.h"
#include <stdlib.h>
#include <float.h>
#include "host_step.c"
#include "layer_major.c"
#include "threads.c"

enum { NX = 40, NZ = 12 };

/* A wall-bounded flow that thins towards the right: F rises then falls, zero at the walls. */
static void flow(double *h, double *F, double dx, double dt)
{
    int i;
    for (i = 0; i < NX; i++) h[i] = 0.2 + 0.8 * exp(-0.01 * (i - 10) * (i - 10));
    for (i = 0; i <= NX; i++) F[i] = (i == 0 || i == NX) ? 0.0 : 0.3 * sin(3.14159265358979 * i / NX);
    (void)dx; (void)dt;
}

int main(int argc, char **argv)
{
    double h[NX], hn[NX], F[NX + 1], f[NZ], c[NX * NZ], cold[NX * NZ], col[3 * NZ + 1];
    double dx = 1.0, dt = 0.2, m0 = 0.0, m1 = 0.0, dev = 0.0;
    void *work = malloc(segremix_work_size(NZ));
    segremix_params p0 = segremix_params_default(0.0, 0.0), p = segremix_params_default(1.0, 0.01);
    int i, k, rc;
    test_init(argc, argv);
    flow(h, F, dx, dt);
    for (i = 0; i < NX; i++) hn[i] = h[i] - dt / dx * (F[i + 1] - F[i]);
    segremix_profile_layers(SEGREMIX_PROFILE_LINEAR, 0.0, NZ, f);
    /* S = D = 0: a uniform mixture stays uniform through transport, w and remap */
    for (i = 0; i < NX * NZ; i++) c[i] = 0.4 * h[i / NZ] / NZ;
    rc = host_layers_and_columns(&p0, NX, NZ, dx, dt, h, hn, F, f, c, cold, col, work);
    CHECK(rc == SEGREMIX_OK, "host_step.c: %s", segremix_result_string(rc));
    for (i = 0; i < NX * NZ; i++) dev = fmax(dev, fabs(c[i] / (hn[i / NZ] / NZ) - 0.4));
    CHECK(dev < 64 * DBL_EPSILON, "host_step.c: uniform phi stays uniform with shear and w (%.1e)", dev);
    /* S = 1, D = 0.01: the content is conserved (walls) and phi stays in [0,1] */
    for (i = 0; i < NX * NZ; i++) { c[i] = (i % NZ < NZ / 2 ? 0.9 : 0.1) * h[i / NZ] / NZ; m0 += c[i]; }
    rc = host_layers_and_columns(&p, NX, NZ, dx, dt, h, hn, F, f, c, cold, col, work);
    CHECK(rc == SEGREMIX_OK, "host_step.c with segregation: %s", segremix_result_string(rc));
    for (i = 0, dev = 0.0; i < NX * NZ; i++) {
        double ph = c[i] / (hn[i / NZ] / NZ);
        m1 += c[i];
        if (ph < 0.0 || ph > 1.0) dev = 1.0;
    }
    CHECK(fabs(m1 - m0) < 64 * DBL_EPSILON * m0, "host_step.c: content conserved (%.1e)", fabs(m1 - m0) / m0);
    CHECK(dev == 0.0, "host_step.c: phi in [0,1]");
    /* an overlong step empties a layer: the code comes back, the host halves dt */
    for (i = 0; i < NX; i++) hn[i] = h[i] - 20.0 * dt / dx * (F[i + 1] - F[i]);
    rc = host_layers_and_columns(&p, NX, NZ, dx, 20.0 * dt, h, hn, F, f, c, cold, col, work);
    CHECK(rc == SEGREMIX_ERR_W || rc == SEGREMIX_ERR_PHI,
          "host_step.c: a 20x too long dt comes back as an error for the host to halve dt (%s)",
          segremix_result_string(rc));
    {
        /* layer-major gather/scatter = column-major, bit for bit */
        double a[NX * NZ], lm[NX * NZ];
        for (i = 0; i < NX; i++)
            for (k = 0; k < NZ; k++) a[i * NZ + k] = lm[k * NX + i] = 0.5 + 0.4 * sin(0.3 * i + k);
        CHECK(step_layer_major(&p, NX, NZ, h, dt, lm, col, work) == SEGREMIX_OK, "layer_major.c ok");
        CHECK(step_all_columns(&p, NX, NZ, h, dt, a) == 0, "threads.c: every column stepped");
        for (i = 0, dev = 0.0; i < NX; i++)
            for (k = 0; k < NZ; k++) dev = fmax(dev, fabs(a[i * NZ + k] - lm[k * NX + i]));
        CHECK(dev == 0.0, "layer-major and (threaded) column-major results agree bit for bit");
    }
#ifdef _OPENMP
    printf("snippets: built with OpenMP\n");
#endif
    free(work);
    return test_summary(argv[0]);
}
