/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Engine axes: rotating a converted vector by the converted quaternion equals
 * converting the vector rotated in ISB axes, for every pair of axes; named
 * directions land where each engine expects them; bad arguments fail cleanly. */
#include <string.h>

#include "check.h"

static void rotate(SikQuat q, const float v[3], float out[3]) {
    /* v' = v + 2w (u x v) + 2 u x (u x v), components as given. */
    float u[3] = {q.x, q.y, q.z}, t[3], c[3];
    t[0] = 2.0f * (u[1] * v[2] - u[2] * v[1]);
    t[1] = 2.0f * (u[2] * v[0] - u[0] * v[2]);
    t[2] = 2.0f * (u[0] * v[1] - u[1] * v[0]);
    c[0] = u[1] * t[2] - u[2] * t[1];
    c[1] = u[2] * t[0] - u[0] * t[2];
    c[2] = u[0] * t[1] - u[1] * t[0];
    out[0] = v[0] + q.w * t[0] + c[0];
    out[1] = v[1] + q.w * t[1] + c[1];
    out[2] = v[2] + q.w * t[2] + c[2];
}

static SikVec3 vec3(const float v[3]) {
    SikVec3 r;
    r.x = v[0];
    r.y = v[1];
    r.z = v[2];
    return r;
}

int main(void) {
    SikSolver *solver = NULL;
    uint32_t from, to;
    int i, pairs = 0;
    SikShoulderPose pose, converted;
    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
    for (i = 0; i < 50; ++i) {
        const float v[3] = {0.3f + 0.01f * i, -0.5f, 0.8f - 0.02f * i};
        CHECK_STATUS(sik_solver_evaluate(solver, 30.0f + 1.7f * i, 1.8f * i, &pose), SIK_OK);
        for (from = 0; from <= 3; ++from) {
            for (to = 0; to <= 3; ++to) {
                const SikQuat *q = &pose.sc;
                SikQuat qc;
                SikVec3 vc, rc;
                float rotated[3], converted_rotated[3], vcv[3];
                int j;
                CHECK_STATUS(sik_axes_convert_pose(&pose, from, to, &converted), SIK_OK);
                for (j = 0; j < 3; ++j) {
                    CHECK_STATUS(sik_axes_convert_quat(q[j], from, to, &qc), SIK_OK);
                    CHECK(memcmp(&qc, &(&converted.sc)[j], sizeof qc) == 0);
                    rotate(q[j], v, rotated);
                    CHECK_STATUS(sik_axes_convert_vec3(vec3(rotated), from, to, &rc), SIK_OK);
                    CHECK_STATUS(sik_axes_convert_vec3(vec3(v), from, to, &vc), SIK_OK);
                    vcv[0] = vc.x;
                    vcv[1] = vc.y;
                    vcv[2] = vc.z;
                    rotate(qc, vcv, converted_rotated);
                    CHECK(fabsf(converted_rotated[0] - rc.x) < 1e-5f && fabsf(converted_rotated[1] - rc.y) < 1e-5f &&
                          fabsf(converted_rotated[2] - rc.z) < 1e-5f);
                }
                ++pairs;
            }
        }
    }
    {
        /* ISB forward (+x) is Unity +z, Unreal +x, glTF +z; ISB right (+z) is Unity +x, Unreal +y, glTF -x. */
        const float forward[3] = {1, 0, 0}, right[3] = {0, 0, 1};
        SikVec3 out;
        CHECK_STATUS(sik_axes_convert_vec3(vec3(forward), SIK_AXES_ISB, SIK_AXES_UNITY, &out), SIK_OK);
        CHECK(out.x == 0 && out.y == 0 && out.z == 1);
        CHECK_STATUS(sik_axes_convert_vec3(vec3(right), SIK_AXES_ISB, SIK_AXES_UNITY, &out), SIK_OK);
        CHECK(out.x == 1 && out.y == 0 && out.z == 0);
        CHECK_STATUS(sik_axes_convert_vec3(vec3(right), SIK_AXES_ISB, SIK_AXES_UNREAL, &out), SIK_OK);
        CHECK(out.x == 0 && out.y == 1 && out.z == 0);
        CHECK_STATUS(sik_axes_convert_vec3(vec3(right), SIK_AXES_ISB, SIK_AXES_GLTF, &out), SIK_OK);
        CHECK(out.x == -1 && out.y == 0 && out.z == 0);
        /* Bad arguments. */
        CHECK_STATUS(sik_axes_convert_vec3(vec3(right), 4, SIK_AXES_ISB, &out), SIK_ERROR_INVALID_OPTIONS);
        CHECK_STATUS(sik_axes_convert_vec3(vec3(right), SIK_AXES_ISB, SIK_AXES_UNITY, NULL), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_axes_convert_quat(pose.sc, SIK_AXES_ISB, 9, &pose.ac), SIK_ERROR_INVALID_OPTIONS);
        CHECK_STATUS(sik_axes_convert_pose(NULL, SIK_AXES_ISB, SIK_AXES_UNITY, &converted), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_axes_convert_pose(&pose, SIK_AXES_ISB, SIK_AXES_UNITY, NULL), SIK_ERROR_NULL_ARGUMENT);
        pose.gh.y = NAN;
        CHECK_STATUS(sik_axes_convert_pose(&pose, SIK_AXES_ISB, SIK_AXES_UNITY, &converted), SIK_ERROR_NOT_FINITE);
        /* In place. */
        pose.gh.y = 0.0f;
        converted = pose;
        CHECK_STATUS(sik_axes_convert_pose(&converted, SIK_AXES_ISB, SIK_AXES_UNREAL, &converted), SIK_OK);
    }
    sik_solver_free(solver);
    printf("axes: %d pairs of axes x 50 poses x 3 joints\n", pairs / 50);
    return check_report("axes");
}
