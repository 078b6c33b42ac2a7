/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* The header compiles as strict C99 (-std=c99 -Wpedantic -Wall -Wextra -Werror),
 * twice (include guard), and the structs have the documented layout. */
#include <stddef.h>

#include "shoulder_ik.h"
#include "shoulder_ik.h"

#include "check.h"

/* C99 has no _Static_assert: a negative array size fails the compilation. */
#define LAYOUT_ASSERT(name, condition) typedef char layout_assert_##name[(condition) ? 1 : -1]

LAYOUT_ASSERT(quat_size, sizeof(SikQuat) == 16);
LAYOUT_ASSERT(quat_x, offsetof(SikQuat, x) == 0);
LAYOUT_ASSERT(quat_y, offsetof(SikQuat, y) == 4);
LAYOUT_ASSERT(quat_z, offsetof(SikQuat, z) == 8);
LAYOUT_ASSERT(quat_w, offsetof(SikQuat, w) == 12);
LAYOUT_ASSERT(vec3_size, sizeof(SikVec3) == 12);
LAYOUT_ASSERT(vec3_x, offsetof(SikVec3, x) == 0);
LAYOUT_ASSERT(vec3_y, offsetof(SikVec3, y) == 4);
LAYOUT_ASSERT(vec3_z, offsetof(SikVec3, z) == 8);
LAYOUT_ASSERT(pose_size, sizeof(SikShoulderPose) == 48);
LAYOUT_ASSERT(pose_sc, offsetof(SikShoulderPose, sc) == 0);
LAYOUT_ASSERT(pose_ac, offsetof(SikShoulderPose, ac) == 16);
LAYOUT_ASSERT(pose_gh, offsetof(SikShoulderPose, gh) == 32);
LAYOUT_ASSERT(options_size, sizeof(SikOptions) == 16);
LAYOUT_ASSERT(options_struct_size, offsetof(SikOptions, struct_size) == 0);
LAYOUT_ASSERT(options_interpolation, offsetof(SikOptions, interpolation) == 4);
LAYOUT_ASSERT(options_side, offsetof(SikOptions, side) == 8);
LAYOUT_ASSERT(options_out_of_range, offsetof(SikOptions, out_of_range) == 12);
LAYOUT_ASSERT(status_size, sizeof(SikStatus) == 4);
LAYOUT_ASSERT(angles_size, sizeof(SikJointAngles) == 36);
LAYOUT_ASSERT(angles_sc, offsetof(SikJointAngles, sc) == 0);
LAYOUT_ASSERT(angles_ac, offsetof(SikJointAngles, ac) == 12);
LAYOUT_ASSERT(angles_gh, offsetof(SikJointAngles, gh) == 24);
LAYOUT_ASSERT(status_values, SIK_OK == 0 && SIK_ERROR_NULL_ARGUMENT == 1 &&
                                 SIK_ERROR_NOT_FINITE == 2 && SIK_ERROR_OUT_OF_RANGE == 3 &&
                                 SIK_ERROR_INVALID_TABLE == 4 &&
                                 SIK_ERROR_INVALID_OPTIONS == 5 &&
                                 SIK_ERROR_INTERNAL_PANIC == 6 &&
                                 SIK_ERROR_ZERO_LENGTH == 7);
LAYOUT_ASSERT(option_values, SIK_INTERPOLATION_SEED_SQUAD == 0 && SIK_INTERPOLATION_SLERP == 1 &&
                                 SIK_INTERPOLATION_C1_SQUAD == 2 && SIK_SIDE_RIGHT == 0 &&
                                 SIK_SIDE_LEFT == 1 && SIK_OUT_OF_RANGE_CLAMP == 0 &&
                                 SIK_OUT_OF_RANGE_REJECT == 1);

int main(void) {
    /* The library agrees with the header it was built with. */
    CHECK(sik_version() == ((SIK_VERSION_MAJOR << 16) | (SIK_VERSION_MINOR << 8) | SIK_VERSION_PATCH));
    return check_report("header_c99");
}
