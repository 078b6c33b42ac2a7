/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* The second hardening round's reproducers: half-turn tables, statuses of
 * impossible batches, alignment, overlapping buffers, message limits, table
 * text details, and calls from a thread-exit destructor. */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static const char half_turns[] =
    "shoulder-ik-table,1\nunit,deg\n"
    "joint,SC,Y-X'-Z'',a,b,c\njoint,AC,X-Z'-Y'',d,e,f\njoint,GH,X-Z'-Y'',g,h,i\n"
    "columns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n"
    "0,30,0,0,0,0,0,0,0,0,0\n0,40,0,0,0,180,0,0,0,0,0\n0,50,0,0,0,0,0,0,0,0,0\n"
    "0,60,0,0,0,180,0,0,0,0,0\n"
    "90,30,0,0,0,0,0,0,0,0,0\n90,40,0,0,0,180,0,0,0,0,0\n90,50,0,0,0,0,0,0,0,0,0\n"
    "90,60,0,0,0,180,0,0,0,0,0\n";

static int unit_quat(SikQuat q) {
    const double n = sqrt((double)q.x * q.x + (double)q.y * q.y + (double)q.z * q.z +
                          (double)q.w * q.w);
    return isfinite(q.x) && isfinite(q.y) && isfinite(q.z) && isfinite(q.w) &&
           fabs(n - 1.0) < 1e-4;
}

static int unit_pose(const SikShoulderPose *p) {
    return unit_quat(p->sc) && unit_quat(p->ac) && unit_quat(p->gh);
}

static void test_half_turn_tables_stay_finite(void) {
    uint32_t method;
    for (method = SIK_INTERPOLATION_SEED_SQUAD; method <= SIK_INTERPOLATION_C1_SQUAD; ++method) {
        SikOptions options = sik_options_default();
        SikSolver *solver = NULL;
        SikShoulderPose pose;
        int a, b, finite = 0, tried = 0;
        options.interpolation = method;
        CHECK_STATUS(sik_solver_new_from_table(half_turns, sizeof half_turns - 1, &options, &solver),
                     SIK_OK);
        if (!solver) continue;
        /* The reproducer: SIK_OK with NaN in AC before the fix. */
        CHECK_STATUS(sik_solver_evaluate(solver, 41.75f, 45.0f, &pose), SIK_OK);
        CHECK(unit_pose(&pose));
        for (a = 0; a <= 40; ++a) {
            for (b = 0; b <= 40; ++b) {
                ++tried;
                if (sik_solver_evaluate(solver, 30.0f + 0.75f * (float)a, 2.25f * (float)b, &pose) ==
                        SIK_OK &&
                    unit_pose(&pose))
                    ++finite;
            }
        }
        for (a = 0; a < 2000; ++a) {
            const double z = 1.0 - 2.0 * (a + 0.5) / 2000.0, r = sqrt(1.0 - z * z);
            const double phi = a * 2.399963;
            SikVec3 d;
            d.x = (float)(r * cos(phi));
            d.y = (float)z;
            d.z = (float)(r * sin(phi));
            ++tried;
            if (sik_solver_evaluate_direction(solver, d, &pose) == SIK_OK && unit_pose(&pose))
                ++finite;
        }
        CHECK(finite == tried);
        printf("half-turn table, interpolation %u: %d of %d evaluations finite\n", method, finite,
               tried);
        sik_solver_free(solver);
    }
}

static SikShoulderPose sentinel(void) {
    SikShoulderPose p;
    memset(&p, 0x5a, sizeof p);
    return p;
}

static int is_sentinel(const SikShoulderPose *p, size_t count) {
    const SikShoulderPose s = sentinel();
    size_t i;
    for (i = 0; i < count; ++i)
        if (memcmp(&p[i], &s, sizeof s) != 0) return 0;
    return 1;
}

static void test_batch_statuses(SikSolver *solver) {
    float elevations[4] = {30, 60, 90, 120}, planes[4] = {0, 20, 40, 90};
    SikQuat humeri[4];
    SikShoulderPose out[4];
    /* Room for misaligned views: bytes with slack, aligned for floats. */
    static union {
        unsigned char bytes[sizeof(SikShoulderPose) * 8 + 16];
        float align;
    } storage;
    unsigned char *const bytes = storage.bytes;
    size_t i;
    for (i = 0; i < 4; ++i) {
        humeri[i].x = 0.1f * (float)i;
        humeri[i].y = 0.0f;
        humeri[i].z = 0.0f;
        humeri[i].w = 1.0f;
        out[i] = sentinel();
    }
    /* count 0: the solver is still checked; the arrays are not read. */
    CHECK_STATUS(sik_solver_evaluate_batch(NULL, NULL, NULL, 0, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_batch(solver, NULL, NULL, 0, NULL), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate_arm_batch(NULL, NULL, 0, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, NULL, 0, NULL), SIK_OK);
    /* A count no array can have: an argument error, not an out-of-range angle. */
    CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, planes, SIZE_MAX / 2, out),
                 SIK_ERROR_INVALID_ARGUMENT);
    CHECK(strstr(sik_last_error_message(), "count") != NULL);
    CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, humeri, SIZE_MAX / 8, out),
                 SIK_ERROR_INVALID_ARGUMENT);
    CHECK(is_sentinel(out, 4));
    /* A table length no object can have (over PTRDIFF_MAX): an argument
       error before the text is read, and no solver handed out. */
    {
        SikSolver *never = (SikSolver *)(void *)&storage;
        CHECK_STATUS(sik_solver_new_from_table("x", (size_t)PTRDIFF_MAX + 1u, NULL, &never),
                     SIK_ERROR_INVALID_ARGUMENT);
        CHECK(strstr(sik_last_error_message(), "larger than any object") != NULL);
        CHECK(never == (SikSolver *)(void *)&storage);
    }
    /* Misaligned arrays and outputs: a status, no undefined behaviour. */
    {
        const float *misaligned_floats = (const float *)(const void *)(bytes + 1);
        SikShoulderPose *misaligned_out = (SikShoulderPose *)(void *)(bytes + 2);
        CHECK_STATUS(sik_solver_evaluate_batch(solver, misaligned_floats, planes, 2, out),
                     SIK_ERROR_INVALID_ARGUMENT);
        CHECK(strstr(sik_last_error_message(), "aligned") != NULL);
        CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, planes, 2, misaligned_out),
                     SIK_ERROR_INVALID_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate(solver, 60.0f, 40.0f, misaligned_out),
                     SIK_ERROR_INVALID_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, (const SikQuat *)(const void *)(bytes + 3),
                                                   2, out),
                     SIK_ERROR_INVALID_ARGUMENT);
        CHECK(is_sentinel(out, 4));
    }
    /* Overlapping input and output: refused before anything is written,
     * also by a rejecting arm batch (which used to write, then fail). */
    {
        SikOptions options = sik_options_default();
        SikSolver *reject = NULL;
        SikShoulderPose *poses = (SikShoulderPose *)(void *)bytes; /* aligned: static storage */
        SikQuat *inputs = (SikQuat *)(void *)(bytes + sizeof(SikShoulderPose));
        const SikShoulderPose s = sentinel();
        options.out_of_range = SIK_OUT_OF_RANGE_REJECT;
        CHECK_STATUS(sik_solver_new(&options, &reject), SIK_OK);
        for (i = 0; i < 4; ++i) poses[i] = s;
        for (i = 0; i < 4; ++i) inputs[i] = humeri[i];
        CHECK_STATUS(sik_solver_evaluate_arm_batch(reject, inputs, 4, poses),
                     SIK_ERROR_INVALID_ARGUMENT);
        CHECK(strstr(sik_last_error_message(), "overlaps") != NULL);
        CHECK(memcmp(&poses[0], &s, sizeof s) == 0);
        CHECK_STATUS(sik_solver_evaluate_batch(solver, (const float *)(const void *)bytes, planes, 4,
                                               poses),
                     SIK_ERROR_INVALID_ARGUMENT);
        sik_solver_free(reject);
    }
}

static void test_messages_and_table_text(void) {
    SikSolver *solver = NULL;
    /* A table with one enormous bad field: the message quotes 80 characters. */
    {
        static const char head[] =
            "shoulder-ik-table,1\nunit,deg\n"
            "joint,SC,Y-X'-Z'',a,b,c\njoint,AC,Y-X'-Z'',d,e,f\njoint,GH,X-Z'-Y'',g,h,i\n"
            "columns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n0,30,";
        const size_t junk = 1u << 20;
        char *text = malloc(sizeof head + junk + 64);
        size_t len = sizeof head - 1;
        const char *message;
        memcpy(text, head, len);
        memset(text + len, 'x', junk);
        len += junk;
        memcpy(text + len, ",0,0,0,0,0,0,0,0\n", 17);
        len += 17;
        CHECK_STATUS(sik_solver_new_from_table(text, len, NULL, &solver), SIK_ERROR_INVALID_TABLE);
        message = sik_last_error_message();
        CHECK(strlen(message) < 200);
        CHECK(strstr(message, "\xe2\x80\xa6") != NULL); /* the ellipsis */
        CHECK(solver == NULL);
        free(text);
    }
    /* One terminating NUL counted in len (sizeof of a literal) is accepted. */
    {
        static const char table[] =
            "shoulder-ik-table,1\nunit,deg\n"
            "joint,SC,Y-X'-Z'',a,b,c\njoint,AC,Y-X'-Z'',d,e,f\njoint,GH,X-Z'-Y'',g,h,i\n"
            "columns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n"
            "0,30,1,2,3,4,5,6,7,8,9\n0,60,1,2,3,4,5,6,7,8,9\n"
            "90,30,1,2,3,4,5,6,7,8,9\n90,60,1,2,3,4,5,6,7,8,9\n";
        CHECK_STATUS(sik_solver_new_from_table(table, sizeof table, NULL, &solver), SIK_OK);
        sik_solver_free(solver);
        solver = NULL;
    }
    /* A number that underflows is an error, not a silent 0. */
    {
        static const char table[] =
            "shoulder-ik-table,1\nunit,deg\n"
            "joint,SC,Y-X'-Z'',a,b,c\njoint,AC,Y-X'-Z'',d,e,f\njoint,GH,X-Z'-Y'',g,h,i\n"
            "columns,plane_deg,elevation_deg,a,b,c,d,e,f,g,h,i\n"
            "0,30,1e-400,2,3,4,5,6,7,8,9\n0,60,1,2,3,4,5,6,7,8,9\n"
            "90,30,1,2,3,4,5,6,7,8,9\n90,60,1,2,3,4,5,6,7,8,9\n";
        CHECK_STATUS(sik_solver_new_from_table(table, sizeof table - 1, NULL, &solver),
                     SIK_ERROR_INVALID_TABLE);
        CHECK(strstr(sik_last_error_message(), "line 7, column 3") != NULL);
        CHECK(strstr(sik_last_error_message(), "too small") != NULL);
    }
    /* Options of an unknown size. */
    {
        SikOptions options = sik_options_default();
        CHECK(options.struct_size == sizeof(SikOptions));
        options.struct_size = 12;
        CHECK_STATUS(sik_solver_new(&options, &solver), SIK_ERROR_INVALID_OPTIONS);
        CHECK(strstr(sik_last_error_message(), "struct_size") != NULL);
        CHECK(solver == NULL);
    }
}

/* A sik_ call from a pthread-key destructor, on a thread that already made
 * calls: it must return a status, not abort. */
static pthread_key_t exit_key;
static SikSolver *exit_solver;
static volatile int destructor_status = -1;
static volatile int destructor_message_ok = 0;

static void call_at_thread_exit(void *value) {
    SikShoulderPose pose;
    (void)value;
    destructor_status = (int)sik_solver_evaluate(exit_solver, NAN, 40.0f, &pose);
    destructor_message_ok = strstr(sik_last_error_message(), "not finite") != NULL;
}

static void *thread_with_destructor(void *unused) {
    SikShoulderPose pose;
    (void)unused;
    pthread_setspecific(exit_key, &exit_key);
    sik_solver_evaluate(exit_solver, 60.0f, 40.0f, &pose);
    sik_solver_evaluate(exit_solver, NAN, 40.0f, &pose);
    return NULL;
}

static void test_calls_from_thread_exit(SikSolver *solver) {
    pthread_t thread;
    exit_solver = solver;
    CHECK(pthread_key_create(&exit_key, call_at_thread_exit) == 0);
    CHECK(pthread_create(&thread, NULL, thread_with_destructor, NULL) == 0);
    CHECK(pthread_join(thread, NULL) == 0);
    CHECK(destructor_status == (int)SIK_ERROR_NOT_FINITE);
    CHECK(destructor_message_ok);
    pthread_key_delete(exit_key);
}

int main(void) {
    SikSolver *solver = NULL;
    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
    test_half_turn_tables_stay_finite();
    test_batch_statuses(solver);
    test_messages_and_table_text();
    test_calls_from_thread_exit(solver);
    sik_solver_free(solver);
    return check_report("hardening");
}
