/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* No allocation on a fresh thread: the first calls of a new thread (paper
 * and arm mode, single and batch, and a success that clears the thread's
 * message) allocate nothing. The allocator is interposed: this executable
 * defines malloc and its relatives, which glibc lets a program do, and counts
 * the calls made while a thread-local flag is set. Not run under the
 * sanitizers or valgrind, which bring their own allocators. */
#define _GNU_SOURCE
#include <pthread.h>
#include <stddef.h>
#include <stdint.h>

#include "check.h"

extern void *__libc_malloc(size_t size);
extern void *__libc_calloc(size_t count, size_t size);
extern void *__libc_realloc(void *pointer, size_t size);
extern void *__libc_memalign(size_t alignment, size_t size);
extern void __libc_free(void *pointer);

static __thread int counting = 0;
static __thread int allocations = 0;

void *malloc(size_t size) {
    if (counting) ++allocations;
    return __libc_malloc(size);
}
void *calloc(size_t count, size_t size) {
    if (counting) ++allocations;
    return __libc_calloc(count, size);
}
void *realloc(void *pointer, size_t size) {
    if (counting) ++allocations;
    return __libc_realloc(pointer, size);
}
void *memalign(size_t alignment, size_t size) {
    if (counting) ++allocations;
    return __libc_memalign(alignment, size);
}
void *aligned_alloc(size_t alignment, size_t size) {
    if (counting) ++allocations;
    return __libc_memalign(alignment, size);
}
int posix_memalign(void **out, size_t alignment, size_t size) {
    void *pointer;
    if (counting) ++allocations;
    pointer = __libc_memalign(alignment, size);
    if (!pointer) return 12; /* ENOMEM */
    *out = pointer;
    return 0;
}
void free(void *pointer) { __libc_free(pointer); }

static SikSolver *solver;
static int thread_allocations = -1;
static int thread_statuses_ok = 0;

static void *first_calls(void *unused) {
    SikShoulderPose pose, poses[3];
    SikQuat humerus = {0.2f, 0.1f, 0.3f, 0.9f};
    SikQuat humeri[3] = {{0.2f, 0.1f, 0.3f, 0.9f}, {0.0f, 0.0f, 0.5f, 0.8f}, {0.0f, 0.0f, 0.0f, 1.0f}};
    SikVec3 direction = {0.3f, -0.8f, 0.4f};
    float elevations[3] = {35.0f, 70.0f, 110.0f}, planes[3] = {10.0f, 40.0f, 80.0f};
    int ok = 1;
    (void)unused;
    counting = 1;
    ok &= sik_solver_evaluate(solver, 60.0f, 40.0f, &pose) == SIK_OK;
    ok &= sik_solver_evaluate_arm(solver, humerus, &pose) == SIK_OK;
    ok &= sik_solver_evaluate_direction(solver, direction, &pose) == SIK_OK;
    ok &= sik_solver_evaluate_batch(solver, elevations, planes, 3, poses) == SIK_OK;
    ok &= sik_solver_evaluate_arm_batch(solver, humeri, 3, poses) == SIK_OK;
    ok &= sik_last_error_message()[0] == '\0';
    counting = 0;
    thread_allocations = allocations;
    thread_statuses_ok = ok;
    return NULL;
}

int main(void) {
    pthread_t thread;
    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
    /* The counter itself works: an allocation while counting is seen. */
    counting = 1;
    free(malloc(16));
    counting = 0;
    CHECK(allocations == 1);
    CHECK(pthread_create(&thread, NULL, first_calls, NULL) == 0);
    CHECK(pthread_join(thread, NULL) == 0);
    CHECK(thread_statuses_ok);
    CHECK(thread_allocations == 0);
    printf("first calls on a new thread: %d allocations\n", thread_allocations);
    sik_solver_free(solver);
    return check_report("allocation");
}
