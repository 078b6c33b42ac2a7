/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Concurrency: a solver created on one thread, evaluated by 16 threads at
 * once (100,000 evaluations each, every result bit-identical to a serial
 * run), and freed on yet another thread; each thread keeps its own
 * last-error message. */
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define THREADS 16
#define INPUTS 100000

static float elevations[INPUTS];
static float planes[INPUTS];
static SikShoulderPose serial[INPUTS];

typedef struct Work {
    SikSolver *solver;
    int index;
    long mismatches;
    int failures;
} Work;

static void *create(void *argument) {
    Work *work = (Work *)argument;
    if (sik_solver_new(NULL, &work->solver) != SIK_OK) work->failures++;
    return NULL;
}

static void *destroy(void *argument) {
    Work *work = (Work *)argument;
    sik_solver_free(work->solver);
    return NULL;
}

static void *evaluate_all(void *argument) {
    Work *work = (Work *)argument;
    int i;
    for (i = 0; i < INPUTS; ++i) {
        /* Each thread walks the inputs from another starting point. */
        int k = (i + work->index * (INPUTS / THREADS)) % INPUTS;
        SikShoulderPose pose;
        if (sik_solver_evaluate(work->solver, elevations[k], planes[k], &pose) != SIK_OK) {
            work->failures++;
        } else if (memcmp(&pose, &serial[k], sizeof pose) != 0) {
            work->mismatches++;
        }
    }
    /* An error on this thread sets this thread's message only. */
    if (sik_solver_evaluate(work->solver, INFINITY, 0.0f, &serial[0]) != SIK_ERROR_NOT_FINITE) work->failures++;
    if (strstr(sik_last_error_message(), "not finite") == NULL) work->failures++;
    return NULL;
}

int main(void) {
    pthread_t threads[THREADS], creator, freer;
    Work work[THREADS], owner = {NULL, 0, 0, 0};
    uint32_t state = 12345u;
    long mismatches = 0;
    int i, t;
    for (i = 0; i < INPUTS; ++i) {
        /* Inside and outside the table, a fixed pseudo-random sequence. */
        state = state * 1664525u + 1013904223u;
        elevations[i] = 10.0f + (float)(state >> 8) / (float)(1u << 24) * 130.0f;
        state = state * 1664525u + 1013904223u;
        planes[i] = -20.0f + (float)(state >> 8) / (float)(1u << 24) * 130.0f;
    }
    CHECK(pthread_create(&creator, NULL, create, &owner) == 0);
    CHECK(pthread_join(creator, NULL) == 0);
    CHECK(owner.failures == 0 && owner.solver != NULL);
    for (i = 0; i < INPUTS; ++i) {
        CHECK(sik_solver_evaluate(owner.solver, elevations[i], planes[i], &serial[i]) == SIK_OK);
    }
    for (t = 0; t < THREADS; ++t) {
        work[t].solver = owner.solver;
        work[t].index = t;
        work[t].mismatches = 0;
        work[t].failures = 0;
        CHECK(pthread_create(&threads[t], NULL, evaluate_all, &work[t]) == 0);
    }
    for (t = 0; t < THREADS; ++t) {
        CHECK(pthread_join(threads[t], NULL) == 0);
        CHECK(work[t].failures == 0);
        mismatches += work[t].mismatches;
    }
    CHECK(mismatches == 0);
    /* The main thread's message is untouched by the other threads' errors. */
    CHECK(sik_last_error_message()[0] == '\0');
    CHECK(pthread_create(&freer, NULL, destroy, &owner) == 0);
    CHECK(pthread_join(freer, NULL) == 0);
    printf("threads: created on one thread, %d threads x %d evaluations bit-identical to serial (%ld mismatches), "
           "freed on another\n",
           THREADS, INPUTS, mismatches);
    return check_report("threads");
}
