/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Batch calls (paper, arm and direction): equal to the single calls bit for
 * bit, all or nothing on a bad element (nothing written, the index in the
 * message), count 0, NULL pointers, overlap, misalignment. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define COUNT 2000

static float elevations[COUNT], planes[COUNT];
static SikShoulderPose batch[COUNT], single[COUNT];
static SikQuat humeri[COUNT];
static SikVec3 directions[COUNT];

/* A direction over the whole sphere (a Fibonacci spiral), scaled by 0.5-2. */
static SikVec3 sphere_direction(int i) {
    const double y = 1.0 - 2.0 * (i + 0.5) / COUNT;
    const double r = sqrt(1.0 - y * y), a = 2.39996322972865332 * i;
    const double scale = 0.5 + 1.5 * (double)(i % 5) / 4.0;
    SikVec3 v;
    v.x = (float)(scale * r * cos(a));
    v.y = (float)(scale * y);
    v.z = (float)(scale * r * sin(a));
    return v;
}

static void fill_sentinel(SikShoulderPose *poses, size_t count) {
    size_t i;
    for (i = 0; i < count; ++i) poses[i] = sentinel_pose();
}

static int all_sentinel(const SikShoulderPose *poses, size_t count) {
    size_t i;
    for (i = 0; i < count; ++i)
        if (!pose_is_sentinel(&poses[i])) return 0;
    return 1;
}

int main(void) {
    uint32_t interpolation;
    int i;
    for (i = 0; i < COUNT; ++i) {
        elevations[i] = 20.0f + 110.0f * (float)((i * 0.6180339887) - (int)(i * 0.6180339887));
        planes[i] = -10.0f + 110.0f * (float)((i * 0.7548776662) - (int)(i * 0.7548776662));
    }
    for (interpolation = 0; interpolation <= 2; ++interpolation) {
        SikOptions options = sik_options_default();
        SikSolver *solver = NULL;
        options.interpolation = interpolation;
        CHECK_STATUS(sik_solver_new(&options, &solver), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, planes, COUNT, batch), SIK_OK);
        for (i = 0; i < COUNT; ++i) {
            CHECK(sik_solver_evaluate(solver, elevations[i], planes[i], &single[i]) == SIK_OK);
            humeri[i] = quatd_to_sik(pose_chain(&single[i]));
        }
        CHECK(memcmp(batch, single, sizeof batch) == 0);
        CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, humeri, COUNT, batch), SIK_OK);
        for (i = 0; i < COUNT; ++i) {
            SikShoulderPose one;
            CHECK(sik_solver_evaluate_arm(solver, humeri[i], &one) == SIK_OK);
            CHECK(memcmp(&one, &batch[i], sizeof one) == 0);
        }
        /* Directions over the sphere, both sides' solvers. */
        {
            SikSolver *left = make_solver(interpolation, SIK_SIDE_LEFT, SIK_OUT_OF_RANGE_CLAMP);
            SikSolver *both[2];
            int s;
            both[0] = solver;
            both[1] = left;
            for (i = 0; i < COUNT; ++i) directions[i] = sphere_direction(i);
            for (s = 0; s < 2; ++s) {
                CHECK_STATUS(sik_solver_evaluate_direction_batch(both[s], directions, COUNT - 1, batch), SIK_OK);
                for (i = 0; i < COUNT - 1; ++i) {
                    SikShoulderPose one;
                    CHECK(sik_solver_evaluate_direction(both[s], directions[i], &one) == SIK_OK);
                    CHECK(memcmp(&one, &batch[i], sizeof one) == 0);
                }
            }
            sik_solver_free(left);
        }
        sik_solver_free(solver);
    }
    {
        SikSolver *solver = NULL;
        SikOptions reject_options = sik_options_default();
        SikSolver *reject = NULL;
        float saved;
        SikQuat zero = {0.0f, 0.0f, 0.0f, 0.0f}, saved_q;
        CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
        /* One NaN among 2000: nothing written, the index named. */
        saved = elevations[1234];
        elevations[1234] = NAN;
        fill_sentinel(batch, COUNT);
        CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, planes, COUNT, batch), SIK_ERROR_NOT_FINITE);
        CHECK(strstr(sik_last_error_message(), "element 1234") != NULL);
        CHECK(all_sentinel(batch, COUNT));
        elevations[1234] = saved;
        /* A zero quaternion in an arm batch. */
        saved_q = humeri[777];
        humeri[777] = zero;
        CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, humeri, COUNT, batch), SIK_ERROR_ZERO_LENGTH);
        CHECK(strstr(sik_last_error_message(), "element 777") != NULL);
        CHECK(all_sentinel(batch, COUNT));
        humeri[777] = saved_q;
        /* A rejecting solver refuses out-of-range elements, still writing nothing. */
        reject_options.out_of_range = SIK_OUT_OF_RANGE_REJECT;
        CHECK_STATUS(sik_solver_new(&reject_options, &reject), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate_batch(reject, elevations, planes, COUNT, batch), SIK_ERROR_OUT_OF_RANGE);
        CHECK(all_sentinel(batch, COUNT));
        {
            SikQuat hanging = {0.0f, 0.0f, 0.0f, 1.0f};
            SikQuat two[2];
            two[0] = humeri[0];
            two[1] = hanging;
            CHECK_STATUS(sik_solver_evaluate_arm_batch(reject, two, 2, batch), SIK_ERROR_OUT_OF_RANGE);
            CHECK(strstr(sik_last_error_message(), "element 1") != NULL);
            CHECK(all_sentinel(batch, 2));
        }
        /* A zero and a NaN direction in a direction batch; a hanging arm for a
         * rejecting solver. */
        {
            const SikVec3 saved_d = directions[555];
            SikVec3 bad = {0.0f, 0.0f, 0.0f};
            CHECK_STATUS(sik_solver_evaluate_direction_batch(solver, directions, COUNT, batch), SIK_OK);
            directions[555] = bad;
            fill_sentinel(batch, COUNT);
            CHECK_STATUS(sik_solver_evaluate_direction_batch(solver, directions, COUNT, batch),
                         SIK_ERROR_ZERO_LENGTH);
            CHECK(strstr(sik_last_error_message(), "element 555") != NULL);
            CHECK(all_sentinel(batch, COUNT));
            bad.y = NAN;
            directions[555] = bad;
            CHECK_STATUS(sik_solver_evaluate_direction_batch(solver, directions, COUNT, batch),
                         SIK_ERROR_NOT_FINITE);
            CHECK(all_sentinel(batch, COUNT));
            directions[555] = saved_d;
            bad.x = 0.3f;
            bad.y = -0.9f;
            bad.z = 0.2f;
            directions[0] = bad; /* hanging, below the table */
            CHECK_STATUS(sik_solver_evaluate_direction_batch(reject, directions, 8, batch), SIK_ERROR_OUT_OF_RANGE);
            CHECK(strstr(sik_last_error_message(), "element 0") != NULL);
            CHECK(all_sentinel(batch, COUNT));
            /* Overlap, misalignment and an impossible count: refused, nothing written. */
            CHECK_STATUS(sik_solver_evaluate_direction_batch(solver, (const SikVec3 *)(const void *)batch, 4,
                                                             batch),
                         SIK_ERROR_INVALID_ARGUMENT);
            CHECK(strstr(sik_last_error_message(), "overlaps") != NULL);
            CHECK_STATUS(sik_solver_evaluate_direction_batch(
                             solver, (const SikVec3 *)(const void *)((const char *)directions + 1), 2, batch),
                         SIK_ERROR_INVALID_ARGUMENT);
            CHECK_STATUS(sik_solver_evaluate_direction_batch(solver, directions, SIZE_MAX / 8, batch),
                         SIK_ERROR_INVALID_ARGUMENT);
            CHECK(all_sentinel(batch, COUNT));
        }
        /* count 0 touches nothing, even NULL. */
        CHECK_STATUS(sik_solver_evaluate_batch(solver, NULL, NULL, 0, NULL), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, NULL, 0, NULL), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate_direction_batch(solver, NULL, 0, NULL), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate_direction_batch(NULL, NULL, 0, NULL), SIK_ERROR_NULL_ARGUMENT);
        /* NULL pointers otherwise. */
        CHECK_STATUS(sik_solver_evaluate_batch(NULL, elevations, planes, 4, batch), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_batch(solver, NULL, planes, 4, batch), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, NULL, 4, batch), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, planes, 4, NULL), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_arm_batch(NULL, humeri, 4, batch), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, NULL, 4, batch), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, humeri, 4, NULL), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_direction_batch(NULL, directions, 4, batch), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_direction_batch(solver, NULL, 4, batch), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_evaluate_direction_batch(solver, directions, 4, NULL), SIK_ERROR_NULL_ARGUMENT);
        /* An impossible count is refused before anything is read. */
        CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, planes, SIZE_MAX, batch), SIK_ERROR_INVALID_ARGUMENT);
        sik_solver_free(reject);
        sik_solver_free(solver);
    }
    printf("batch: %d elements x 3 interpolations compared bit for bit with single calls "
           "(paper, arm; directions on both sides)\n", COUNT);
    return check_report("batch");
}
