/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/*
 * The Windows DLL through its MSVC-style import library (shoulder_ik.lib),
 * as an MSVC-built program (an Unreal module, say) links it: compiled for
 * the MSVC ABI (clang, --target=x86_64-pc-windows-msvc) and linked by
 * lld-link, LLVM's link.exe, against shoulder_ik.lib alone; run under Wine.
 * Without the MSVC runtime (not on this machine), so freestanding: its own
 * entry point, memcpy and memset, and the exit code is the result (0: every
 * check held; otherwise the number of the first that failed).
 */
#include "shoulder_ik.h"

/* What the MSVC ABI expects of a program that uses floating point or copies structs. */
int _fltused = 0;

void *memcpy(void *to, const void *from, size_t count) {
    unsigned char *out = (unsigned char *)to;
    const unsigned char *in = (const unsigned char *)from;
    while (count--) *out++ = *in++;
    return to;
}

void *memset(void *to, int value, size_t count) {
    unsigned char *out = (unsigned char *)to;
    while (count--) *out++ = (unsigned char)value;
    return to;
}

static float absolute(float value) { return value < 0 ? -value : value; }

static int near(SikQuat q, float x, float y, float z, float w, float tolerance) {
    return absolute(q.x - x) < tolerance && absolute(q.y - y) < tolerance && absolute(q.z - z) < tolerance &&
           absolute(q.w - w) < tolerance;
}

static int same_quat(SikQuat a, SikQuat b) { return near(a, b.x, b.y, b.z, b.w, 1e-5f); }

/* a * b (Hamilton), quaternions (x, y, z, w). */
static SikQuat product(SikQuat a, SikQuat b) {
    SikQuat q = {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
                 a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
    return q;
}

static int run(void) {
    /* Scalars returned. */
    if (sik_version() != ((SIK_VERSION_MAJOR << 16) | (SIK_VERSION_MINOR << 8) | SIK_VERSION_PATCH)) return 1;

    /* Structs returned by value (the MSVC ABI's hidden pointer), pointers in and out. */
    SikOptions options = sik_options_default();
    if (options.struct_size != sizeof(SikOptions) || options.interpolation != SIK_INTERPOLATION_SEED_SQUAD) return 2;
    SikSolver *solver = NULL;
    if (sik_solver_new(&options, &solver) != SIK_OK || solver == NULL) return 3;

    /* Paper mode's golden values (docs/conventions.md): the scapular plane at 90 degrees. */
    SikShoulderPose pose;
    if (sik_solver_evaluate(solver, 90.0f, 40.0f, &pose) != SIK_OK) return 4;
    if (!near(pose.sc, -0.1646f, -0.2536f, 0.0891f, 0.9490f, 2e-4f)) return 5;
    if (!near(pose.ac, -0.0816f, 0.5227f, 0.1148f, 0.8408f, 2e-4f)) return 6;
    if (!near(pose.gh, -0.3938f, -0.3938f, 0.2582f, 0.7894f, 2e-4f)) return 7;

    /* A struct passed by value (16 bytes: by reference in the MSVC ABI): arm mode gives back its chain. */
    SikQuat humerus = product(product(pose.sc, pose.ac), pose.gh);
    SikShoulderPose arm;
    if (sik_solver_evaluate_arm(solver, humerus, &arm) != SIK_OK) return 8;
    if (!same_quat(product(product(arm.sc, arm.ac), arm.gh), humerus)) return 9;

    /* Errors: a status, a message, the output untouched. */
    SikShoulderPose untouched = pose;
    volatile float zero = 0.0f;
    if (sik_solver_evaluate(solver, zero / zero, 40.0f, &untouched) != SIK_ERROR_NOT_FINITE) return 10;
    const char *message = sik_last_error_message();
    if (message == NULL || message[0] == '\0') return 11;
    if (!same_quat(untouched.sc, pose.sc)) return 12;
    if (sik_solver_evaluate(NULL, 90.0f, 40.0f, &pose) != SIK_ERROR_NULL_ARGUMENT) return 13;

    /* Rig mode: a Unity-axes T-pose; the bind replays. */
    SikRigDesc desc = sik_rig_desc_default();
    if (desc.struct_size != sizeof(SikRigDesc)) return 14;
    desc.axes = SIK_AXES_UNITY;
    SikQuat identity = {0.0f, 0.0f, 0.0f, 1.0f};
    SikQuat along_x = {0.0f, 0.0f, -0.70710678f, 0.70710678f}; /* local +y turned onto +x */
    desc.thorax.rotation = identity;
    desc.thorax.position.y = 1.35f;
    desc.clavicle.rotation = along_x;
    desc.clavicle.position.x = 0.02f;
    desc.clavicle.position.y = 1.45f;
    desc.upper_arm.rotation = along_x;
    desc.upper_arm.position.x = 0.18f;
    desc.upper_arm.position.y = 1.45f;
    desc.elbow.x = 0.48f;
    desc.elbow.y = 1.45f;
    SikRig *rig = NULL;
    if (sik_rig_new(solver, &desc, &rig) != SIK_OK || rig == NULL) return 15;
    SikRigInput input = {identity, along_x, identity, 1.0f};
    SikRigOutput output;
    if (sik_rig_evaluate(rig, &input, &output) != SIK_OK) return 16;
    if (!same_quat(output.clavicle_local, along_x) || !same_quat(output.upper_arm_local, identity)) return 17;

    sik_rig_free(rig);
    sik_solver_free(solver);
    sik_solver_free(NULL);
    return 0;
}

/* The entry point (no C runtime): its return value is the process's exit code. */
int entry(void) { return run(); }
