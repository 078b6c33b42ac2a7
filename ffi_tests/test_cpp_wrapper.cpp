// SPDX-License-Identifier: MIT OR Apache-2.0
// The header-only C++ wrapper: RAII, exceptions with status and message,
// moves, and GLM conversions that get glm::quat's (w, x, y, z) constructor right.
#include "shoulder_ik.hpp"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>
#include <string>
#include <type_traits>
#include <utility>

static int checks = 0;
static int failures = 0;
#define CHECK(condition)                                                                   \
    do {                                                                                   \
        ++checks;                                                                          \
        if (!(condition)) {                                                                \
            ++failures;                                                                    \
            std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #condition); \
        }                                                                                  \
    } while (0)

template <typename F>
static void check_throws(F &&call, SikStatus expected, const char *fragment) {
    ++checks;
    try {
        call();
        ++failures;
        std::fprintf(stderr, "expected sik::Error %s\n", sik_status_name(expected));
    } catch (const sik::Error &error) {
        if (error.status() != expected || std::string(error.what()).find(fragment) == std::string::npos) {
            ++failures;
            std::fprintf(stderr, "got %s (%s), expected %s with `%s`\n", sik_status_name(error.status()),
                         error.what(), sik_status_name(expected), fragment);
        }
    }
}

static_assert(!std::is_copy_constructible<sik::Solver>::value, "a solver is not copyable");
static_assert(std::is_nothrow_move_constructible<sik::Solver>::value, "a solver moves without throwing");

// v rotated by the unit quaternion (x, y, z, w), written out independently of GLM.
static glm::vec3 rotate(const SikQuat &q, const glm::vec3 &v) {
    const glm::vec3 u(q.x, q.y, q.z);
    const glm::vec3 t = 2.0f * glm::cross(u, v);
    return v + q.w * t + glm::cross(u, t);
}

int main() {
    const sik::Solver solver;
    const SikShoulderPose pose = solver.evaluate(90.0f, 40.0f);
    // docs/conventions.md's reference GH at scapular 90 deg.
    CHECK(std::fabs(pose.gh.x + 0.3938f) <= 1e-4f && std::fabs(pose.gh.w - 0.7894f) <= 1e-4f);

    // The angles come back in the table's sequences: SC -32.0, -15.5, 15.2; GH -56.0, 5.6, -56.0.
    const SikJointAngles angles = solver.joint_angles(pose);
    CHECK(std::fabs(angles.sc[0] + 32.0f) < 1e-3f && std::fabs(angles.sc[1] + 15.5f) < 1e-3f &&
          std::fabs(angles.sc[2] - 15.2f) < 1e-3f);
    CHECK(std::fabs(angles.gh[0] + 56.0f) < 1e-3f && std::fabs(angles.gh[1] - 5.6f) < 1e-3f &&
          std::fabs(angles.gh[2] + 56.0f) < 1e-3f);

    // Errors carry status and message.
    check_throws([&] { solver.evaluate(std::nanf(""), 40.0f); }, SIK_ERROR_NOT_FINITE, "not finite");
    check_throws([] { sik::Solver::from_table("shoulder-ik-table,1\nunit,deg\n"); }, SIK_ERROR_INVALID_TABLE,
                 "line 2");
    check_throws(
        [] {
            sik::Options options;
            options.interpolation = static_cast<sik::Interpolation>(9);
            sik::Solver bad(options);
        },
        SIK_ERROR_INVALID_OPTIONS, "interpolation");
    check_throws([&] { solver.evaluate_direction(SikVec3{0.0f, 0.0f, 0.0f}); }, SIK_ERROR_ZERO_LENGTH, "zero");
    {
        sik::Options options;
        options.out_of_range = sik::OutOfRange::Reject;
        const sik::Solver reject(options);
        check_throws([&] { reject.evaluate(10.0f, 40.0f); }, SIK_ERROR_OUT_OF_RANGE, "outside the table");
    }

    // Moves transfer ownership; the moved-from solver holds nothing.
    sik::Solver first;
    const SikSolver *handle = first.get();
    sik::Solver second(std::move(first));
    CHECK(first.get() == nullptr && second.get() == handle);
    sik::Solver third;
    third = std::move(second);
    CHECK(third.get() == handle && second.get() == nullptr);
    CHECK(third.evaluate(60.0f, 10.0f).ac.w != 0.0f);

    // GLM: to_glm puts w where glm::quat's constructor wants it.
    const SikQuat q = pose.ac;
    const glm::quat g = sik::to_glm(q);
    CHECK(g.x == q.x && g.y == q.y && g.z == q.z && g.w == q.w);
    const SikQuat back = sik::from_glm(g);
    CHECK(back.x == q.x && back.y == q.y && back.z == q.z && back.w == q.w);
    const glm::vec3 v(0.3f, -0.5f, 0.8f);
    CHECK(glm::length(g * v - rotate(q, v)) < 1e-5f);
    // The pitfall the wrapper avoids: the (x, y, z, w) order in glm's constructor is another rotation.
    const glm::quat wrong(q.x, q.y, q.z, q.w);
    CHECK(glm::length(wrong * v - rotate(q, v)) > 1e-2f);

    // A humerus built in GLM goes through arm mode and comes back exactly.
    const glm::quat humerus = glm::angleAxis(glm::radians(70.0f), glm::normalize(glm::vec3(0.4f, 0.1f, -0.9f)));
    const sik::GlmPose arm = sik::to_glm(solver.evaluate_arm(sik::from_glm(humerus)));
    const glm::quat chain = arm.humerus_in_thorax();
    CHECK(std::fabs(std::fabs(glm::dot(chain, humerus)) - 1.0f) < 1e-5f);
    const SikShoulderPose direction_pose = solver.evaluate_direction(sik::from_glm(glm::vec3(1.0f, 0.0f, 0.0f)));
    const glm::vec3 axis = sik::to_glm(direction_pose).humerus_in_thorax() * glm::vec3(0.0f, -1.0f, 0.0f);
    CHECK(glm::length(axis - glm::vec3(1.0f, 0.0f, 0.0f)) < 1e-5f);

    // Batches equal the single calls and are all or nothing.
    {
        const std::vector<float> elevations{35.0f, 60.0f, 90.0f}, planes{0.0f, 40.0f, 85.0f};
        const std::vector<SikShoulderPose> poses = solver.evaluate_batch(elevations, planes);
        CHECK(poses.size() == 3);
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const SikShoulderPose single = solver.evaluate(elevations[i], planes[i]);
            CHECK(std::memcmp(&single, &poses[i], sizeof single) == 0);
        }
        check_throws([&] { solver.evaluate_batch(elevations, std::vector<float>{1.0f}); },
                     SIK_ERROR_INVALID_ARGUMENT, "differ in length");
        check_throws([&] { solver.evaluate_batch({30.0f, std::nanf("")}, {0.0f, 0.0f}); }, SIK_ERROR_NOT_FINITE,
                     "element 1");
        const std::vector<SikQuat> humeri{sik::from_glm(humerus), SikQuat{0.0f, 0.0f, 0.0f, 1.0f}};
        const std::vector<SikShoulderPose> arms = solver.evaluate_arm_batch(humeri);
        const SikShoulderPose single = solver.evaluate_arm(humeri[1]);
        CHECK(arms.size() == 2 && std::memcmp(&single, &arms[1], sizeof single) == 0);
        const std::vector<SikVec3> directions{SikVec3{0.0f, 0.0f, 2.0f}, SikVec3{0.3f, -0.9f, 0.2f}};
        const std::vector<SikShoulderPose> pointed = solver.evaluate_direction_batch(directions);
        const SikShoulderPose one = solver.evaluate_direction(directions[0]);
        CHECK(pointed.size() == 2 && std::memcmp(&one, &pointed[0], sizeof one) == 0);
        check_throws([&] { solver.evaluate_direction_batch({SikVec3{0.0f, 0.0f, 0.0f}}); }, SIK_ERROR_ZERO_LENGTH,
                     "element 0");
    }

    // Axes: Unity's x is ISB's z (right), Unreal's z is ISB's y (up).
    {
        const SikVec3 right = sik::convert(SikVec3{0.0f, 0.0f, 1.0f}, sik::Axes::Isb, sik::Axes::Unity);
        CHECK(right.x == 1.0f && right.y == 0.0f && right.z == 0.0f);
        const SikVec3 up = sik::convert(SikVec3{0.0f, 1.0f, 0.0f}, sik::Axes::Isb, sik::Axes::Unreal);
        CHECK(up.z == 1.0f);
        const SikShoulderPose there = sik::convert(pose, sik::Axes::Isb, sik::Axes::Gltf);
        const SikShoulderPose back_again = sik::convert(there, sik::Axes::Gltf, sik::Axes::Isb);
        CHECK(std::fabs(back_again.sc.x - pose.sc.x) < 1e-6f && std::fabs(back_again.gh.w - pose.gh.w) < 1e-6f);
        const SikQuat unity = sik::convert(pose.sc, sik::Axes::Isb, sik::Axes::Unity);
        CHECK(unity.w == pose.sc.w);
        check_throws([&] { sik::convert(pose.sc, static_cast<sik::Axes>(7), sik::Axes::Isb); },
                     SIK_ERROR_INVALID_OPTIONS, "from_axes");
    }

    // sik::Rig: an ISB-axes T-pose rig; the bind replays, errors throw.
    {
        SikRigDesc desc = sik::rig_desc_default();
        const SikQuat identity{0.0f, 0.0f, 0.0f, 1.0f};
        desc.thorax = SikBone{identity, SikVec3{0.0f, 0.0f, 0.0f}};
        desc.clavicle = SikBone{identity, SikVec3{0.02f, 0.1f, 0.02f}};
        desc.upper_arm = SikBone{identity, SikVec3{-0.02f, 0.12f, 0.19f}};
        desc.elbow = SikVec3{-0.02f, 0.12f, 0.48f};
        sik::Rig rig(solver, desc);
        const SikRigInput bind{identity, identity, identity, 1.0f};
        const SikRigOutput out = rig.evaluate(bind);
        CHECK(std::fabs(std::fabs(out.clavicle_local.w) - 1.0f) < 1e-5f);
        CHECK(std::fabs(std::fabs(out.upper_arm_local.w) - 1.0f) < 1e-5f);
        const std::vector<SikRigOutput> outs = rig.evaluate_batch({bind, bind});
        CHECK(outs.size() == 2 && std::memcmp(&outs[1], &out, sizeof out) == 0);
        SikRigInput bad = bind;
        bad.weight = 2.0f;
        check_throws([&] { rig.evaluate(bad); }, SIK_ERROR_OUT_OF_RANGE, "weight");
        desc.struct_size = 4;
        check_throws([&] { sik::Rig broken(solver, desc); }, SIK_ERROR_INVALID_RIG, "struct_size");
        sik::Rig moved(std::move(rig));
        CHECK(rig.get() == nullptr && moved.get() != nullptr);
    }

    // The version check: this header and the loaded library agree.
    CHECK(sik::library_is_compatible());
    sik::check_library_version();

    std::printf("cpp_wrapper: %d checks, %d failed\n", checks, failures);
    return failures == 0 ? 0 : 1;
}
