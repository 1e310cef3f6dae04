/* tests/threads.c - columns stepped from several threads at once, each thread with its
   own workspace, give bit for bit the results of stepping them one after another: the
   library keeps no global or thread-local state. Built with -pthread (and once with
   ThreadSanitizer when it works here); see tests/threads.mk. */
#define _POSIX_C_SOURCE 200112L
#define SEGREMIX_IMPLEMENTATION
#include "segremix.h"
#include "test.h"
#include <pthread.h>
#include <stdlib.h>

enum { NZ = 64, NCOL = 64, NT = 4, STEPS = 200 };

typedef struct job { double *cols; int first, last, order; } job;

static void init(double *cols)
{
    int j, k;
    for (j = 0; j < NCOL; j++)
        for (k = 0; k < NZ; k++)
            cols[j * NZ + k] = (double)((j * 7 + k * 13) % 17) / 16.0;
}

static void *run(void *arg)
{
    job *jb = (job *)arg;
    void *work = malloc(segremix_work_size(NZ));
    int j, s;
    for (s = 0; s < STEPS; s++)
        for (j = jb->first; j < jb->last; j++) {
            segremix_params p = segremix_params_default(1.0 + 0.01 * j, 0.05);
            p.order = jb->order;
            segremix_step(&p, NZ, 1.0 + 0.1 * (j % 5), 2e-3 * (1 + j % 3), jb->cols + j * NZ, NULL, work);
        }
    free(work);
    return NULL;
}

int main(int argc, char **argv)
{
    double *a = (double *)malloc(sizeof(double) * NZ * NCOL), *b = (double *)malloc(sizeof(double) * NZ * NCOL);
    int order;
    test_init(argc, argv);
    for (order = 1; order <= 2; order++) {
        pthread_t th[NT];
        job jobs[NT], all;
        int t;
        init(a);
        init(b);
        all.cols = a; all.first = 0; all.last = NCOL; all.order = order;
        run(&all);
        for (t = 0; t < NT; t++) {
            jobs[t].cols = b;
            jobs[t].first = t * NCOL / NT;
            jobs[t].last = (t + 1) * NCOL / NT;
            jobs[t].order = order;
            pthread_create(&th[t], NULL, run, &jobs[t]);
        }
        for (t = 0; t < NT; t++) pthread_join(th[t], NULL);
        CHECK(memcmp(a, b, sizeof(double) * NZ * NCOL) == 0,
              "order %d: %d threads stepping %d columns match the sequential run bit for bit", order, NT, NCOL);
    }
    free(a);
    free(b);
    return test_summary(argv[0]);
}
