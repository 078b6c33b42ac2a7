// SPDX-License-Identifier: MIT OR Apache-2.0
// The header compiles as C++17 (-Wall -Wextra -Werror -Wpedantic), twice, and
// its types are what C++ callers (Unreal, engines) can rely on.
#include "shoulder_ik.h"
#include "shoulder_ik.h"

#include <cstddef>
#include <cstdio>
#include <type_traits>

static_assert(sizeof(SikQuat) == 16 && offsetof(SikQuat, w) == 12, "SikQuat layout");
static_assert(sizeof(SikVec3) == 12 && offsetof(SikVec3, z) == 8, "SikVec3 layout");
static_assert(sizeof(SikShoulderPose) == 48 && offsetof(SikShoulderPose, gh) == 32, "pose layout");
static_assert(sizeof(SikOptions) == 16 && offsetof(SikOptions, out_of_range) == 12, "options layout");
static_assert(sizeof(SikStatus) == 4, "SikStatus is an int32_t");
static_assert(std::is_standard_layout<SikShoulderPose>::value && std::is_trivially_copyable<SikShoulderPose>::value,
              "SikShoulderPose is plain data");
static_assert(std::is_same<std::underlying_type<SikStatus>::type, int32_t>::value, "int32_t status");
static_assert(std::is_same<decltype(&sik_solver_evaluate),
                           SikStatus (*)(const SikSolver *, float, float, SikShoulderPose *)>::value,
              "sik_solver_evaluate has its documented signature");

int main() {
    SikSolver *solver = nullptr;
    SikStatus status = sik_solver_new(nullptr, &solver);
    SikShoulderPose pose{};
    if (status == SIK_OK) status = sik_solver_evaluate(solver, 90.0f, 40.0f, &pose);
    sik_solver_free(solver);
    int failed = status != SIK_OK || pose.gh.w == 0.0f;
    std::printf("header_cxx17: 1 checks, %d failed\n", failed);
    return failed;
}
