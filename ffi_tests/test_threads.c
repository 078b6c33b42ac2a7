/* Concurrency: 8 threads evaluating one solver give bit-identical results to
 * a serial run, and each thread keeps its own last-error message. */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define THREADS 8
#define INPUTS 4000

static float elevations[INPUTS];
static float planes[INPUTS];
static SikShoulderPose serial[INPUTS];
static SikShoulderPose parallel[THREADS][INPUTS];

typedef struct Work {
    const SikSolver *solver;
    int index;
    int failures;
} Work;

static void *evaluate_all(void *argument) {
    Work *work = (Work *)argument;
    int i;
    for (i = 0; i < INPUTS; ++i) {
        /* Each thread walks the inputs from another starting point. */
        int k = (i + work->index * (INPUTS / THREADS)) % INPUTS;
        if (sik_solver_evaluate(work->solver, elevations[k], planes[k], &parallel[work->index][k]) != SIK_OK) {
            work->failures++;
        }
    }
    /* An error on this thread sets this thread's message only. */
    if (sik_solver_evaluate(work->solver, INFINITY, 0.0f, &parallel[work->index][0]) != SIK_ERROR_NOT_FINITE)
        work->failures++;
    if (strstr(sik_last_error_message(), "not finite") == NULL) work->failures++;
    return NULL;
}

int main(void) {
    SikSolver *solver = NULL;
    pthread_t threads[THREADS];
    Work work[THREADS];
    uint32_t state = 12345u;
    int i, t;
    for (i = 0; i < INPUTS; ++i) {
        /* Inside and outside the table, a fixed pseudo-random sequence. */
        state = state * 1664525u + 1013904223u;
        elevations[i] = 10.0f + (float)(state >> 8) / (float)(1u << 24) * 130.0f;
        state = state * 1664525u + 1013904223u;
        planes[i] = -20.0f + (float)(state >> 8) / (float)(1u << 24) * 130.0f;
    }
    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
    for (i = 0; i < INPUTS; ++i) {
        CHECK(sik_solver_evaluate(solver, elevations[i], planes[i], &serial[i]) == SIK_OK);
    }
    for (t = 0; t < THREADS; ++t) {
        work[t].solver = solver;
        work[t].index = t;
        work[t].failures = 0;
        CHECK(pthread_create(&threads[t], NULL, evaluate_all, &work[t]) == 0);
    }
    for (t = 0; t < THREADS; ++t) {
        CHECK(pthread_join(threads[t], NULL) == 0);
        CHECK(work[t].failures == 0);
    }
    /* The main thread's message is untouched by the other threads' errors. */
    CHECK(sik_last_error_message()[0] == '\0');
    for (t = 0; t < THREADS; ++t) {
        /* The failed call at the end of each thread wrote nothing over index 0. */
        CHECK(memcmp(parallel[t], serial, sizeof serial) == 0);
    }
    sik_solver_free(solver);
    printf("threads: %d threads x %d evaluations compared bit for bit\n", THREADS, INPUTS);
    return check_report("threads");
}
