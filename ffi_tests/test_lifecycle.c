/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Lifecycle, NULL for every pointer argument, NaN and infinities, clamp vs
 * reject, options validation, the left side, and the last-error message. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static void test_version_and_names(void) {
    CHECK(sik_version() == ((SIK_VERSION_MAJOR << 16) | (SIK_VERSION_MINOR << 8) | SIK_VERSION_PATCH));
    CHECK(strcmp(sik_status_name(SIK_OK), "SIK_OK") == 0);
    CHECK(strcmp(sik_status_name(SIK_ERROR_INVALID_TABLE), "SIK_ERROR_INVALID_TABLE") == 0);
    CHECK(strcmp(sik_status_name(-1), "SIK_UNKNOWN_STATUS") == 0);
    CHECK(strcmp(sik_status_name(1000), "SIK_UNKNOWN_STATUS") == 0);
}

static void test_defaults_and_lifecycle(void) {
    SikOptions options = sik_options_default();
    SikSolver *solver = NULL;
    SikSolver *with_defaults = NULL;
    SikShoulderPose a, b;
    CHECK(options.interpolation == SIK_INTERPOLATION_SEED_SQUAD);
    CHECK(options.side == SIK_SIDE_RIGHT);
    CHECK(options.out_of_range == SIK_OUT_OF_RANGE_CLAMP);

    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
    CHECK_STATUS(sik_solver_new(&options, &with_defaults), SIK_OK);
    CHECK(solver != NULL && with_defaults != NULL && solver != with_defaults);
    CHECK_STATUS(sik_solver_evaluate(solver, 75.0f, 20.0f, &a), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate(with_defaults, 75.0f, 20.0f, &b), SIK_OK);
    CHECK(memcmp(&a, &b, sizeof a) == 0);
    CHECK(quat_is_unit(a.sc) && quat_is_unit(a.ac) && quat_is_unit(a.gh));
    sik_solver_free(solver);
    sik_solver_free(with_defaults);
    sik_solver_free(NULL);

    /* Many solvers at once, freed in another order. */
    {
        SikSolver *many[16];
        int i;
        for (i = 0; i < 16; ++i) CHECK_STATUS(sik_solver_new(NULL, &many[i]), SIK_OK);
        for (i = 15; i >= 0; --i) sik_solver_free(many[i]);
    }
}

static void test_null_arguments(void) {
    static const char table[] = "shoulder-ik-table,1\n";
    SikSolver *const untouched = (SikSolver *)(uintptr_t)0x1234;
    SikSolver *solver = untouched;
    SikSolver *good = NULL;
    SikShoulderPose pose = sentinel_pose();

    CHECK_STATUS(sik_solver_new(NULL, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK(strstr(sik_last_error_message(), "out_solver") != NULL);
    CHECK_STATUS(sik_solver_new_from_table(NULL, 10, NULL, &solver), SIK_ERROR_NULL_ARGUMENT);
    CHECK(strstr(sik_last_error_message(), "text") != NULL);
    CHECK_STATUS(sik_solver_new_from_table(NULL, 0, NULL, &solver), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_new_from_table(table, sizeof table - 1, NULL, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK(solver == untouched);

    CHECK_STATUS(sik_solver_new(NULL, &good), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate(NULL, 90.0f, 40.0f, &pose), SIK_ERROR_NULL_ARGUMENT);
    CHECK(strstr(sik_last_error_message(), "solver") != NULL);
    CHECK(pose_is_sentinel(&pose));
    CHECK_STATUS(sik_solver_evaluate(good, 90.0f, 40.0f, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK(strstr(sik_last_error_message(), "out_pose") != NULL);
    {
        SikJointAngles angles, untouched_angles;
        SikShoulderPose valid;
        memset(&angles, 0x5a, sizeof angles);
        untouched_angles = angles;
        CHECK_STATUS(sik_solver_evaluate(good, 90.0f, 40.0f, &valid), SIK_OK);
        CHECK_STATUS(sik_solver_joint_angles(NULL, &valid, &angles), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_joint_angles(good, NULL, &angles), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_solver_joint_angles(good, &valid, NULL), SIK_ERROR_NULL_ARGUMENT);
        valid.ac.x = NAN;
        CHECK_STATUS(sik_solver_joint_angles(good, &valid, &angles), SIK_ERROR_NOT_FINITE);
        memset(&valid.gh, 0, sizeof valid.gh);
        valid.ac.x = 0.0f;
        CHECK_STATUS(sik_solver_joint_angles(good, &valid, &angles), SIK_ERROR_ZERO_LENGTH);
        CHECK(memcmp(&angles, &untouched_angles, sizeof angles) == 0);
    }
    sik_solver_free(good);
}

static void test_invalid_options(void) {
    SikSolver *const untouched = (SikSolver *)(uintptr_t)0x5678;
    SikSolver *solver = untouched;
    SikOptions options;
    static const char table[] = "not a table";

    options = sik_options_default();
    options.interpolation = 3;
    CHECK_STATUS(sik_solver_new(&options, &solver), SIK_ERROR_INVALID_OPTIONS);
    CHECK(strstr(sik_last_error_message(), "interpolation") != NULL);
    options = sik_options_default();
    options.side = 2;
    CHECK_STATUS(sik_solver_new(&options, &solver), SIK_ERROR_INVALID_OPTIONS);
    CHECK(strstr(sik_last_error_message(), "side") != NULL);
    options = sik_options_default();
    options.out_of_range = 0xffffffffu;
    CHECK_STATUS(sik_solver_new(&options, &solver), SIK_ERROR_INVALID_OPTIONS);
    CHECK(strstr(sik_last_error_message(), "out_of_range") != NULL);
    /* Options are checked before the table is read. */
    CHECK_STATUS(sik_solver_new_from_table(table, sizeof table - 1, &options, &solver),
                 SIK_ERROR_INVALID_OPTIONS);
    CHECK(solver == untouched);
}

static void test_non_finite_inputs(void) {
    const float bad[] = {NAN, INFINITY, -INFINITY};
    uint32_t policy;
    for (policy = SIK_OUT_OF_RANGE_CLAMP; policy <= SIK_OUT_OF_RANGE_REJECT; ++policy) {
        SikSolver *solver = make_solver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT, policy);
        size_t i;
        for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
            SikShoulderPose pose = sentinel_pose();
            CHECK_STATUS(sik_solver_evaluate(solver, bad[i], 40.0f, &pose), SIK_ERROR_NOT_FINITE);
            CHECK(pose_is_sentinel(&pose));
            CHECK_STATUS(sik_solver_evaluate(solver, 60.0f, bad[i], &pose), SIK_ERROR_NOT_FINITE);
            CHECK(pose_is_sentinel(&pose));
            CHECK_STATUS(sik_solver_evaluate(solver, bad[i], bad[i], &pose), SIK_ERROR_NOT_FINITE);
            CHECK(pose_is_sentinel(&pose));
        }
        sik_solver_free(solver);
    }
}

static void test_clamp_and_reject(void) {
    SikSolver *clamp = make_solver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    SikSolver *reject = make_solver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_REJECT);
    /* outside input, the table edge it clamps to */
    const float cases[][4] = {
        {10.0f, 40.0f, 30.0f, 40.0f},   {0.0f, 0.0f, 30.0f, 0.0f},      {150.0f, 40.0f, 120.0f, 40.0f},
        {60.0f, -30.0f, 60.0f, 0.0f},   {60.0f, 180.0f, 60.0f, 90.0f},  {-1e30f, 1e30f, 30.0f, 90.0f},
        {29.99f, 45.0f, 30.0f, 45.0f},  {120.01f, 45.0f, 120.0f, 45.0f},
    };
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        SikShoulderPose outside, edge, rejected = sentinel_pose();
        CHECK_STATUS(sik_solver_evaluate(clamp, cases[i][0], cases[i][1], &outside), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate(clamp, cases[i][2], cases[i][3], &edge), SIK_OK);
        CHECK(memcmp(&outside, &edge, sizeof edge) == 0);
        CHECK_STATUS(sik_solver_evaluate(reject, cases[i][0], cases[i][1], &rejected), SIK_ERROR_OUT_OF_RANGE);
        CHECK(pose_is_sentinel(&rejected));
        CHECK(strstr(sik_last_error_message(), "outside the table") != NULL);
        CHECK_STATUS(sik_solver_evaluate(reject, cases[i][2], cases[i][3], &rejected), SIK_OK);
        CHECK(memcmp(&rejected, &edge, sizeof edge) == 0);
    }
    sik_solver_free(clamp);
    sik_solver_free(reject);
}

static void test_left_side_mirrors(void) {
    uint32_t interpolation;
    for (interpolation = 0; interpolation <= 2; ++interpolation) {
        SikSolver *right = make_solver(interpolation, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
        SikSolver *left = make_solver(interpolation, SIK_SIDE_LEFT, SIK_OUT_OF_RANGE_CLAMP);
        SikShoulderPose r, l;
        const SikQuat *rq = &r.sc, *lq = &l.sc;
        int j;
        CHECK_STATUS(sik_solver_evaluate(right, 47.0f, 63.0f, &r), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate(left, 47.0f, 63.0f, &l), SIK_OK);
        for (j = 0; j < 3; ++j) {
            CHECK(lq[j].x == -rq[j].x && lq[j].y == -rq[j].y);
            CHECK(lq[j].z == rq[j].z && lq[j].w == rq[j].w);
        }
        sik_solver_free(right);
        sik_solver_free(left);
    }
}

static void test_interpolations_differ(void) {
    SikSolver *squad = make_solver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    SikSolver *slerp = make_solver(SIK_INTERPOLATION_SLERP, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    SikSolver *c1 = make_solver(SIK_INTERPOLATION_C1_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    SikShoulderPose a, b, c;
    CHECK_STATUS(sik_solver_evaluate(squad, 33.0f, 50.0f, &a), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate(slerp, 33.0f, 50.0f, &b), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate(c1, 33.0f, 50.0f, &c), SIK_OK);
    CHECK(quatd_angle_between(quatd_from_sik(a.ac), quatd_from_sik(b.ac)) > 1e-4);
    CHECK(quatd_angle_between(quatd_from_sik(a.ac), quatd_from_sik(c.ac)) > 1e-5);
    sik_solver_free(squad);
    sik_solver_free(slerp);
    sik_solver_free(c1);
}

static void test_last_error_message(void) {
    SikSolver *solver = NULL;
    SikShoulderPose pose;
    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate(solver, NAN, 0.0f, &pose), SIK_ERROR_NOT_FINITE);
    CHECK(strstr(sik_last_error_message(), "not finite") != NULL);
    /* Asking again does not change it. */
    CHECK(strstr(sik_last_error_message(), "not finite") != NULL);
    CHECK_STATUS(sik_solver_evaluate(solver, 60.0f, 0.0f, &pose), SIK_OK);
    CHECK(strcmp(sik_last_error_message(), "") == 0);
    sik_solver_free(solver);
}

int main(void) {
    /* Before any call, there is no message. */
    CHECK(sik_last_error_message() != NULL && sik_last_error_message()[0] == '\0');
    test_version_and_names();
    test_defaults_and_lifecycle();
    test_null_arguments();
    test_invalid_options();
    test_non_finite_inputs();
    test_clamp_and_reject();
    test_left_side_mirrors();
    test_interpolations_differ();
    test_last_error_message();
    return check_report("lifecycle");
}
