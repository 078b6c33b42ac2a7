/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Rig mode through the C ABI: a Unity-axes humanoid (x right, y up, z
 * forward; bones along their local +y) in T-pose, both sides; the bind
 * replays, the arm goes where it is asked, weight 0 keeps the animation's
 * clavicle, batches equal single calls and are all or nothing, and every
 * malformed description is SIK_ERROR_INVALID_RIG with the field named and
 * nothing written. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "check.h"

/* A rotation matrix's columns to a quaternion (x, y, z, w), in double. */
static Quatd quat_from_columns(const double c0[3], const double c1[3], const double c2[3]) {
    const double m00 = c0[0], m10 = c0[1], m20 = c0[2];
    const double m01 = c1[0], m11 = c1[1], m21 = c1[2];
    const double m02 = c2[0], m12 = c2[1], m22 = c2[2];
    Quatd q;
    const double trace = m00 + m11 + m22;
    if (trace > 0.0) {
        const double s = sqrt(trace + 1.0) * 2.0;
        q.w = 0.25 * s;
        q.x = (m21 - m12) / s;
        q.y = (m02 - m20) / s;
        q.z = (m10 - m01) / s;
    } else if (m00 > m11 && m00 > m22) {
        const double s = sqrt(1.0 + m00 - m11 - m22) * 2.0;
        q.w = (m21 - m12) / s;
        q.x = 0.25 * s;
        q.y = (m01 + m10) / s;
        q.z = (m02 + m20) / s;
    } else if (m11 > m22) {
        const double s = sqrt(1.0 + m11 - m00 - m22) * 2.0;
        q.w = (m02 - m20) / s;
        q.x = (m01 + m10) / s;
        q.y = 0.25 * s;
        q.z = (m12 + m21) / s;
    } else {
        const double s = sqrt(1.0 + m22 - m00 - m11) * 2.0;
        q.w = (m10 - m01) / s;
        q.x = (m02 + m20) / s;
        q.y = (m12 + m21) / s;
        q.z = 0.25 * s;
    }
    return q;
}

static void normalize3(double v[3]) {
    const double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= n;
    v[1] /= n;
    v[2] /= n;
}

static void cross3(const double a[3], const double b[3], double out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* A Unity bone: local y along `along`, local z as close to `toward` as it can be. */
static SikQuat bone_rotation(const double along_in[3], const double toward[3]) {
    double along[3] = {along_in[0], along_in[1], along_in[2]}, z[3], x[3];
    double d;
    normalize3(along);
    d = along[0] * toward[0] + along[1] * toward[1] + along[2] * toward[2];
    z[0] = toward[0] - d * along[0];
    z[1] = toward[1] - d * along[1];
    z[2] = toward[2] - d * along[2];
    normalize3(z);
    cross3(along, z, x);
    return quatd_to_sik(quat_from_columns(x, along, z));
}

static SikVec3 vec(double x, double y, double z) {
    SikVec3 v;
    v.x = (float)x;
    v.y = (float)y;
    v.z = (float)z;
    return v;
}

/* The T-pose humanoid; `sign` +1 for the right side (Unity +x), -1 for the left. */
static SikRigDesc humanoid(double sign) {
    SikRigDesc desc = sik_rig_desc_default();
    const double spine[3] = {0.0, 1.0, 0.1}, forward[3] = {0.0, 0.0, 1.0}, up[3] = {0.0, 1.0, 0.0};
    const double clavicle[3] = {sign * 0.165, 0.01, -0.04};
    const double arm[3] = {sign * 1.0, 0.0, 0.0};
    desc.axes = SIK_AXES_UNITY;
    desc.thorax.rotation = bone_rotation(spine, forward);
    desc.thorax.position = vec(0.0, 1.30, -0.06);
    desc.clavicle.rotation = bone_rotation(clavicle, up);
    desc.clavicle.position = vec(sign * 0.025, 1.42, 0.02);
    desc.upper_arm.rotation = bone_rotation(arm, forward);
    desc.upper_arm.position = vec(sign * 0.19, 1.43, -0.02);
    desc.elbow = vec(sign * 0.48, 1.43, -0.02);
    return desc;
}

static SikRigOutput sentinel_output(void) {
    SikRigOutput out;
    memset(&out, 0x5a, sizeof out);
    return out;
}

static int output_is_sentinel(const SikRigOutput *out, size_t count) {
    const SikRigOutput s = sentinel_output();
    size_t i;
    for (i = 0; i < count; ++i)
        if (memcmp(&out[i], &s, sizeof s) != 0) return 0;
    return 1;
}

static double angle_sik(SikQuat a, SikQuat b) {
    return quatd_angle_between(quatd_from_sik(a), quatd_from_sik(b));
}

/* The upper arm's model rotation after applying the outputs. */
static Quatd applied_upper_arm(const SikRigInput *input, const SikRigOutput *out) {
    return quatd_mul(quatd_mul(quatd_mul(quatd_from_sik(input->thorax), quatd_from_sik(out->clavicle_local)),
                               quatd_from_sik(out->scapula_local)),
                     quatd_from_sik(out->upper_arm_local));
}

static void test_one_side(uint32_t side) {
    const double sign = side == SIK_SIDE_RIGHT ? 1.0 : -1.0;
    SikSolver *solver = make_solver(SIK_INTERPOLATION_SEED_SQUAD, side, SIK_OUT_OF_RANGE_CLAMP);
    SikRigDesc desc = humanoid(sign);
    SikRig *rig = NULL;
    SikRigInput input, inputs[64];
    SikRigOutput out, outputs[64];
    Quatd bind_local;
    int frame;
    double worst_arm = 0.0, worst_bind = 0.0;
    CHECK_STATUS(sik_rig_new(solver, &desc, &rig), SIK_OK);
    /* The rig keeps what it needs: the solver may go first. */
    sik_solver_free(solver);
    if (!rig) return;

    /* The bind replays. */
    bind_local = quatd_mul(quatd_conjugate(quatd_from_sik(desc.thorax.rotation)),
                           quatd_from_sik(desc.clavicle.rotation));
    input.thorax = desc.thorax.rotation;
    input.upper_arm = desc.upper_arm.rotation;
    input.clavicle_local = quatd_to_sik(bind_local);
    input.weight = 1.0f;
    CHECK_STATUS(sik_rig_evaluate(rig, &input, &out), SIK_OK);
    worst_bind = angle_sik(out.clavicle_local, input.clavicle_local);
    CHECK(worst_bind < 1e-5);
    CHECK(angle_sik(out.scapula_local, quatd_to_sik(quatd_axis('X', 0.0))) < 1e-6);
    CHECK(quatd_angle_between(quatd_from_sik(out.upper_arm_local),
                              quatd_mul(quatd_conjugate(quatd_from_sik(desc.clavicle.rotation)),
                                        quatd_from_sik(desc.upper_arm.rotation))) < 1e-5);

    /* A frontal raise from the T-pose to overhead and down to the side, the
     * chest swaying: the arm goes where asked, the clavicle moves. */
    for (frame = 0; frame < 64; ++frame) {
        const double t = frame / 63.0;
        /* Swing about Unity's forward axis (z): + raises the right arm. */
        const Quatd swing = quatd_axis('Z', sign * (-1.5 + 3.3 * t));
        const Quatd sway = quatd_axis('X', 0.1 * sin(6.0 * t));
        SikRigInput *in = &inputs[frame];
        in->thorax = quatd_to_sik(quatd_mul(sway, quatd_from_sik(desc.thorax.rotation)));
        in->upper_arm =
            quatd_to_sik(quatd_mul(quatd_mul(sway, swing), quatd_from_sik(desc.upper_arm.rotation)));
        in->clavicle_local = input.clavicle_local;
        in->weight = 1.0f;
        outputs[frame] = sentinel_output();
    }
    CHECK_STATUS(sik_rig_evaluate_batch(rig, inputs, 64, outputs), SIK_OK);
    for (frame = 0; frame < 64; ++frame) {
        double arm;
        CHECK_STATUS(sik_rig_evaluate(rig, &inputs[frame], &out), SIK_OK);
        CHECK(memcmp(&out, &outputs[frame], sizeof out) == 0);
        arm = quatd_angle_between(applied_upper_arm(&inputs[frame], &out),
                                  quatd_from_sik(inputs[frame].upper_arm));
        if (arm > worst_arm) worst_arm = arm;
    }
    CHECK(worst_arm < 1e-5);
    /* Between arm down (frame 0) and overhead (frame 63) the clavicle turns. */
    CHECK(angle_sik(outputs[0].clavicle_local, outputs[63].clavicle_local) > 0.1);

    /* Weight 0: the animation's clavicle exactly, and the arm still where asked. */
    input = inputs[40];
    input.clavicle_local = quatd_to_sik(quatd_axis('Y', 0.2));
    input.weight = 0.0f;
    CHECK_STATUS(sik_rig_evaluate(rig, &input, &out), SIK_OK);
    CHECK(memcmp(&out.clavicle_local, &input.clavicle_local, sizeof out.clavicle_local) == 0);
    CHECK(quatd_angle_between(applied_upper_arm(&input, &out), quatd_from_sik(input.upper_arm)) < 1e-5);

    /* Bad inputs: a status and a message naming the field; nothing written. */
    {
        const SikRigInput good = inputs[10];
        SikRigInput bad = good;
        out = sentinel_output();
        bad.thorax.x = NAN;
        CHECK_STATUS(sik_rig_evaluate(rig, &bad, &out), SIK_ERROR_NOT_FINITE);
        CHECK(strstr(sik_last_error_message(), "input.thorax") != NULL);
        bad = good;
        memset(&bad.upper_arm, 0, sizeof bad.upper_arm);
        CHECK_STATUS(sik_rig_evaluate(rig, &bad, &out), SIK_ERROR_ZERO_LENGTH);
        CHECK(strstr(sik_last_error_message(), "input.upper_arm") != NULL);
        bad = good;
        bad.weight = NAN;
        CHECK_STATUS(sik_rig_evaluate(rig, &bad, &out), SIK_ERROR_NOT_FINITE);
        CHECK(strstr(sik_last_error_message(), "weight") != NULL);
        bad.weight = 1.25f;
        CHECK_STATUS(sik_rig_evaluate(rig, &bad, &out), SIK_ERROR_OUT_OF_RANGE);
        CHECK(strstr(sik_last_error_message(), "weight") != NULL);
        CHECK(output_is_sentinel(&out, 1));
        /* Batches: all or nothing. */
        inputs[30] = bad;
        for (frame = 0; frame < 64; ++frame) outputs[frame] = sentinel_output();
        CHECK_STATUS(sik_rig_evaluate_batch(rig, inputs, 64, outputs), SIK_ERROR_OUT_OF_RANGE);
        CHECK(strstr(sik_last_error_message(), "element 30") != NULL);
        CHECK(output_is_sentinel(outputs, 64));
        CHECK_STATUS(sik_rig_evaluate_batch(rig, NULL, 0, NULL), SIK_OK);
        CHECK_STATUS(sik_rig_evaluate_batch(NULL, NULL, 0, NULL), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_rig_evaluate_batch(rig, inputs, 4, (SikRigOutput *)(void *)inputs),
                     SIK_ERROR_INVALID_ARGUMENT);
        CHECK_STATUS(sik_rig_evaluate(NULL, &good, &out), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_rig_evaluate(rig, NULL, &out), SIK_ERROR_NULL_ARGUMENT);
        CHECK_STATUS(sik_rig_evaluate(rig, &good, NULL), SIK_ERROR_NULL_ARGUMENT);
    }
    printf("rig, side %u: bind within %.1e rad, arm within %.1e rad over 64 frames\n", side, worst_bind,
           worst_arm);
    sik_rig_free(rig);
}

/* Every malformed description: SIK_ERROR_INVALID_RIG (or the status of a bad
 * number), the field in the message, *out untouched. */
static void test_malformed_descriptions(void) {
    SikSolver *right = make_solver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    SikRig *const untouched = (SikRig *)(uintptr_t)0x1234;
    SikRig *rig = untouched;
    const SikRigDesc good = humanoid(1.0);
    SikRigDesc d;
    struct {
        const char *field;
        SikStatus status;
    } cases[12];
    size_t count = 0, i;
    SikRigDesc descs[12];

    d = good; d.struct_size = 156; descs[count] = d; cases[count].field = "struct_size"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = good; d.struct_size = 0; descs[count] = d; cases[count].field = "struct_size"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = good; d.axes = 4; descs[count] = d; cases[count].field = "axes"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = good; d.flags = 2; descs[count] = d; cases[count].field = "flags"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = good; d.up = vec(0.0, 0.3, 1.0); descs[count] = d; cases[count].field = "forward"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = good; d.upper_arm.position = d.clavicle.position; descs[count] = d; cases[count].field = "upper_arm.position"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = good; d.elbow = d.upper_arm.position; descs[count] = d; cases[count].field = "elbow"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = humanoid(-1.0); descs[count] = d; cases[count].field = "upper_arm.position"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = good; d.flags = SIK_RIG_HAS_SCAPULA; d.scapula = d.clavicle; descs[count] = d; cases[count].field = "scapula.position"; cases[count++].status = SIK_ERROR_INVALID_RIG;
    d = good; d.clavicle.rotation.w = NAN; descs[count] = d; cases[count].field = "clavicle.rotation"; cases[count++].status = SIK_ERROR_NOT_FINITE;
    d = good; memset(&d.thorax.rotation, 0, sizeof d.thorax.rotation); descs[count] = d; cases[count].field = "thorax.rotation"; cases[count++].status = SIK_ERROR_ZERO_LENGTH;
    d = good; d.elbow.y = INFINITY; descs[count] = d; cases[count].field = "elbow"; cases[count++].status = SIK_ERROR_NOT_FINITE;

    for (i = 0; i < count; ++i) {
        CHECK_STATUS(sik_rig_new(right, &descs[i], &rig), cases[i].status);
        if (strstr(sik_last_error_message(), cases[i].field) == NULL) {
            fprintf(stderr, "case %zu: message `%s` does not name `%s`\n", i, sik_last_error_message(),
                    cases[i].field);
            CHECK(0);
        }
        CHECK(rig == untouched);
    }
    CHECK_STATUS(sik_rig_new(NULL, &good, &rig), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_rig_new(right, NULL, &rig), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_rig_new(right, &good, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK(rig == untouched);
    sik_rig_free(NULL);
    printf("rig: %zu malformed descriptions refused\n", count);
    sik_solver_free(right);
}

int main(void) {
    test_one_side(SIK_SIDE_RIGHT);
    test_one_side(SIK_SIDE_LEFT);
    test_malformed_descriptions();
    return check_report("rig");
}
