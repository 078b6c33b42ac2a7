/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Every exported function with each of its pointer arguments NULL, in one
 * place: a status (never a crash), a message, and no output written. */
#include <stdint.h>
#include <string.h>

#include "check.h"

int main(void) {
    static const char table[] = "shoulder-ik-table,1\n";
    SikSolver *solver = NULL;
    SikSolver *untouched = (SikSolver *)(uintptr_t)0x99;
    SikShoulderPose pose = sentinel_pose(), poses[2];
    SikQuat q = {0.0f, 0.0f, 0.0f, 1.0f}, humeri[2];
    SikVec3 d = {1.0f, 0.0f, 0.0f};
    SikJointAngles angles;
    float elevations[2] = {60.0f, 70.0f}, planes[2] = {10.0f, 20.0f};
    SikOptions options = sik_options_default();
    humeri[0] = q;
    humeri[1] = q;

    /* Functions without pointers. */
    CHECK(sik_version() != 0);
    CHECK(sik_status_name(SIK_OK) != NULL);
    CHECK(sik_last_error_message() != NULL);
    CHECK(options.interpolation == SIK_INTERPOLATION_SEED_SQUAD);

    CHECK_STATUS(sik_solver_new(&options, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK); /* options NULL = defaults */

    CHECK_STATUS(sik_solver_new_from_table(NULL, sizeof table - 1, &options, &untouched), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_new_from_table(table, sizeof table - 1, &options, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK(untouched == (SikSolver *)(uintptr_t)0x99);

    sik_solver_free(NULL);

    CHECK_STATUS(sik_solver_evaluate(NULL, 60.0f, 10.0f, &pose), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate(solver, 60.0f, 10.0f, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_arm(NULL, q, &pose), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_arm(solver, q, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_direction(NULL, d, &pose), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_direction(solver, d, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK(pose_is_sentinel(&pose));

    poses[0] = sentinel_pose();
    poses[1] = sentinel_pose();
    CHECK_STATUS(sik_solver_evaluate_batch(NULL, elevations, planes, 2, poses), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_batch(solver, NULL, planes, 2, poses), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, NULL, 2, poses), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_batch(solver, elevations, planes, 2, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_arm_batch(NULL, humeri, 2, poses), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, NULL, 2, poses), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_arm_batch(solver, humeri, 2, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK(pose_is_sentinel(&poses[0]) && pose_is_sentinel(&poses[1]));

    CHECK_STATUS(sik_solver_evaluate(solver, 60.0f, 10.0f, &pose), SIK_OK);
    memset(&angles, 0x5a, sizeof angles);
    CHECK_STATUS(sik_solver_joint_angles(NULL, &pose, &angles), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_joint_angles(solver, NULL, &angles), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_joint_angles(solver, &pose, NULL), SIK_ERROR_NULL_ARGUMENT);

    CHECK_STATUS(sik_axes_convert_quat(q, SIK_AXES_ISB, SIK_AXES_UNITY, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_axes_convert_vec3(d, SIK_AXES_ISB, SIK_AXES_UNITY, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_axes_convert_pose(NULL, SIK_AXES_ISB, SIK_AXES_UNITY, &pose), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_axes_convert_pose(&pose, SIK_AXES_ISB, SIK_AXES_UNITY, NULL), SIK_ERROR_NULL_ARGUMENT);

    {
        /* The rig calls; rig mode's own suite (test_rig.c) checks the rest. */
        SikRigDesc desc = sik_rig_desc_default();
        SikRig *rig = (SikRig *)(uintptr_t)0x77;
        SikRigInput input;
        SikRigOutput out;
        memset(&input, 0, sizeof input);
        memset(&out, 0x5a, sizeof out);
        CHECK(desc.struct_size == sizeof(SikRigDesc));
        CHECK_STATUS(sik_rig_new(NULL, &desc, &rig), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_rig_new(solver, NULL, &rig), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_rig_new(solver, &desc, NULL), SIK_ERROR_NULL_ARGUMENT);
        CHECK(rig == (SikRig *)(uintptr_t)0x77);
        CHECK_STATUS(sik_rig_evaluate(NULL, &input, &out), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_rig_evaluate_batch(NULL, &input, 1, &out), SIK_ERROR_NULL_ARGUMENT);
        sik_rig_free(NULL);
    }

    sik_solver_free(solver);
    return check_report("null");
}
