/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* A minimal test harness for the C conformance tests, and double-precision
 * quaternion helpers that are independent of the library. */
#ifndef SIK_FFI_CHECK_H
#define SIK_FFI_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "shoulder_ik.h"

static int check_count = 0;
static int check_failures = 0;

#define CHECK(condition)                                                           \
    do {                                                                           \
        ++check_count;                                                             \
        if (!(condition)) {                                                        \
            ++check_failures;                                                      \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__,       \
                    #condition);                                                   \
        }                                                                          \
    } while (0)

/* Checks a status and, on an error status, that a message was set. */
#define CHECK_STATUS(call, expected)                                               \
    do {                                                                           \
        SikStatus check_status_ = (call);                                          \
        ++check_count;                                                             \
        if (check_status_ != (expected)) {                                         \
            ++check_failures;                                                      \
            fprintf(stderr, "%s:%d: %s returned %s, expected %s (message: %s)\n",  \
                    __FILE__, __LINE__, #call, sik_status_name(check_status_),     \
                    sik_status_name(expected), sik_last_error_message());          \
        } else if ((expected) != SIK_OK) {                                         \
            CHECK(sik_last_error_message()[0] != '\0');                            \
        } else {                                                                   \
            CHECK(sik_last_error_message()[0] == '\0');                            \
        }                                                                          \
    } while (0)

/* Prints the summary line and gives the process exit code. */
static inline int check_report(const char *suite) {
    printf("%s: %d checks, %d failed\n", suite, check_count, check_failures);
    return check_failures == 0 ? 0 : 1;
}

typedef struct Quatd {
    double x, y, z, w;
} Quatd;

static inline Quatd quatd_from_sik(SikQuat q) {
    Quatd r;
    r.x = q.x;
    r.y = q.y;
    r.z = q.z;
    r.w = q.w;
    return r;
}

static inline SikQuat quatd_to_sik(Quatd q) {
    SikQuat r;
    r.x = (float)q.x;
    r.y = (float)q.y;
    r.z = (float)q.z;
    r.w = (float)q.w;
    return r;
}

static inline Quatd quatd_mul(Quatd a, Quatd b) {
    Quatd r;
    r.w = a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z;
    r.x = a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y;
    r.y = a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x;
    r.z = a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w;
    return r;
}

static inline Quatd quatd_conjugate(Quatd q) {
    Quatd r;
    r.x = -q.x;
    r.y = -q.y;
    r.z = -q.z;
    r.w = q.w;
    return r;
}

/* Rotation about axis 'X', 'Y' or 'Z' by angle_rad. */
static inline Quatd quatd_axis(char axis, double angle_rad) {
    Quatd r = {0.0, 0.0, 0.0, cos(angle_rad / 2.0)};
    double s = sin(angle_rad / 2.0);
    if (axis == 'X') r.x = s;
    if (axis == 'Y') r.y = s;
    if (axis == 'Z') r.z = s;
    return r;
}

/* The humerus in the thorax of a pose, sc * ac * gh, in double. */
static inline Quatd pose_chain(const SikShoulderPose *pose) {
    return quatd_mul(quatd_mul(quatd_from_sik(pose->sc), quatd_from_sik(pose->ac)), quatd_from_sik(pose->gh));
}

/* The angle (radians) of the rotation from a to b; q and -q are the same. */
static inline double quatd_angle_between(Quatd a, Quatd b) {
    Quatd d = quatd_mul(quatd_conjugate(a), b);
    double v = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return 2.0 * atan2(v, fabs(d.w));
}

static inline int quat_is_unit(SikQuat q) {
    double n = sqrt((double)q.x * q.x + (double)q.y * q.y + (double)q.z * q.z + (double)q.w * q.w);
    return fabs(n - 1.0) < 1e-5;
}

/* A solver with the given options (CHECKed). */
static inline SikSolver *make_solver(uint32_t interpolation, uint32_t side, uint32_t out_of_range) {
    SikOptions options = sik_options_default();
    SikSolver *solver = NULL;
    options.interpolation = interpolation;
    options.side = side;
    options.out_of_range = out_of_range;
    CHECK_STATUS(sik_solver_new(&options, &solver), SIK_OK);
    CHECK(solver != NULL);
    return solver;
}

/* A pose filled with a recognisable pattern, to check that failures write nothing. */
static inline SikShoulderPose sentinel_pose(void) {
    SikShoulderPose pose;
    memset(&pose, 0x5a, sizeof pose);
    return pose;
}

static inline int pose_is_sentinel(const SikShoulderPose *pose) {
    SikShoulderPose expected = sentinel_pose();
    return memcmp(pose, &expected, sizeof expected) == 0;
}

#endif
