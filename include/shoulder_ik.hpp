// SPDX-License-Identifier: MIT OR Apache-2.0
// shoulder-ik: header-only C++17 wrapper of the C API (shoulder_ik.h).
//
// - sik::Solver owns a SikSolver (RAII, move-only) and is as thread-safe as
//   the C solver: any number of threads may call its const methods at once.
// - Every failing call throws sik::Error, which carries the SikStatus and the
//   library's message; so does a library whose ABI differs from this header's
//   (status SIK_ERROR_INVALID_ARGUMENT).
// - With GLM available (and SIK_NO_GLM not defined), sik::to_glm and
//   sik::from_glm convert quaternions and vectors. They exist because of one
//   pitfall: glm::quat's constructor takes the scalar FIRST, glm::quat(w, x,
//   y, z), while SikQuat stores (x, y, z, w). Never memcpy between the two.
//
// Hand-written (unlike shoulder_ik.h); tested by ffi_tests/test_cpp_wrapper.cpp.
#ifndef SHOULDER_IK_HPP
#define SHOULDER_IK_HPP

#include "shoulder_ik.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#if !defined(SIK_NO_GLM) && defined(__has_include)
#if __has_include(<glm/gtc/quaternion.hpp>)
#include <glm/gtc/quaternion.hpp>
#define SIK_HAS_GLM 1
#endif
#endif

namespace sik {

/// A failed call: the status and the message of sik_last_error_message().
class Error : public std::runtime_error {
public:
    Error(SikStatus status, const std::string &message)
        : std::runtime_error(std::string(sik_status_name(status)) + ": " + message), status_(status) {}
    SikStatus status() const noexcept { return status_; }

private:
    SikStatus status_;
};

/// Throws sik::Error unless status is SIK_OK.
inline void check(SikStatus status) {
    if (status != SIK_OK) throw Error(status, sik_last_error_message());
}

enum class Interpolation : std::uint32_t {
    SeedSquad = SIK_INTERPOLATION_SEED_SQUAD,
    Slerp = SIK_INTERPOLATION_SLERP,
    C1Squad = SIK_INTERPOLATION_C1_SQUAD,
};
enum class Side : std::uint32_t { Right = SIK_SIDE_RIGHT, Left = SIK_SIDE_LEFT };
enum class OutOfRange : std::uint32_t { Clamp = SIK_OUT_OF_RANGE_CLAMP, Reject = SIK_OUT_OF_RANGE_REJECT };
enum class Axes : std::uint32_t {
    Isb = SIK_AXES_ISB,
    Unity = SIK_AXES_UNITY,
    Unreal = SIK_AXES_UNREAL,
    Gltf = SIK_AXES_GLTF,
};

/// Options of a solver; the defaults are sik_options_default()'s.
struct Options {
    Interpolation interpolation = Interpolation::SeedSquad;
    Side side = Side::Right;
    OutOfRange out_of_range = OutOfRange::Clamp;

    SikOptions to_c() const noexcept {
        SikOptions options = sik_options_default();
        options.interpolation = static_cast<std::uint32_t>(interpolation);
        options.side = static_cast<std::uint32_t>(side);
        options.out_of_range = static_cast<std::uint32_t>(out_of_range);
        return options;
    }
};

/// The library's version: (major << 16) | (minor << 8) | patch.
inline std::uint32_t version() noexcept { return sik_version(); }

/// Whether the loaded library keeps the ABI of this header: the same major
/// version and at least its minor (from 1.0 on), the same minor before 1.0
/// (where a minor version may break the ABI).
inline bool library_is_compatible() noexcept {
    const std::uint32_t v = sik_version();
    const std::uint32_t major = v >> 16, minor = (v >> 8) & 0xffu;
    if (major != SIK_VERSION_MAJOR) return false;
    return SIK_VERSION_MAJOR == 0 ? minor == SIK_VERSION_MINOR : minor >= SIK_VERSION_MINOR;
}

/// Throws sik::Error unless library_is_compatible().
inline void check_library_version() {
    if (!library_is_compatible()) {
        const std::uint32_t v = sik_version();
        throw Error(SIK_ERROR_INVALID_ARGUMENT,
                    "the loaded library " + std::to_string(v >> 16) + "." + std::to_string((v >> 8) & 0xffu) + "." +
                        std::to_string(v & 0xffu) + " does not keep the ABI of shoulder_ik.h " +
                        std::to_string(SIK_VERSION_MAJOR) + "." + std::to_string(SIK_VERSION_MINOR) + "." +
                        std::to_string(SIK_VERSION_PATCH));
    }
}

/// A rotation given in `from` axes, expressed in `to` axes (sik_axes_convert_quat).
inline SikQuat convert(SikQuat q, Axes from, Axes to) {
    SikQuat out;
    check(sik_axes_convert_quat(q, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(to), &out));
    return out;
}

/// A vector given in `from` axes, expressed in `to` axes (sik_axes_convert_vec3).
inline SikVec3 convert(SikVec3 v, Axes from, Axes to) {
    SikVec3 out;
    check(sik_axes_convert_vec3(v, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(to), &out));
    return out;
}

/// A pose's three rotations expressed in other axes (sik_axes_convert_pose).
inline SikShoulderPose convert(const SikShoulderPose &pose, Axes from, Axes to) {
    SikShoulderPose out;
    check(sik_axes_convert_pose(&pose, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(to), &out));
    return out;
}

/// An immutable shoulder solver. Angles in degrees, quaternions (x, y, z, w),
/// ISB frames; see shoulder_ik.h for the conventions of every call.
class Solver {
public:
    /// A solver on the embedded table. Throws sik::Error, also when the
    /// loaded library does not keep this header's ABI.
    explicit Solver(const Options &options = Options()) {
        check_library_version();
        const SikOptions c_options = options.to_c();
        check(sik_solver_new(&c_options, &handle_));
    }

    /// A solver on a table in the shoulder-ik text format (data/README.md).
    static Solver from_table(std::string_view text, const Options &options = Options()) {
        check_library_version();
        const SikOptions c_options = options.to_c();
        SikSolver *handle = nullptr;
        check(sik_solver_new_from_table(text.data(), text.size(), &c_options, &handle));
        return Solver(handle);
    }

    Solver(const Solver &) = delete;
    Solver &operator=(const Solver &) = delete;
    Solver(Solver &&other) noexcept : handle_(std::exchange(other.handle_, nullptr)) {}
    Solver &operator=(Solver &&other) noexcept {
        if (this != &other) {
            sik_solver_free(handle_);
            handle_ = std::exchange(other.handle_, nullptr);
        }
        return *this;
    }
    ~Solver() { sik_solver_free(handle_); }

    /// Paper mode: the pose for a humerothoracic elevation and plane of elevation (degrees).
    SikShoulderPose evaluate(float elevation_deg, float plane_deg) const {
        SikShoulderPose pose;
        check(sik_solver_evaluate(handle_, elevation_deg, plane_deg, &pose));
        return pose;
    }

    /// Arm mode: the pose whose chain sc * ac * gh is exactly the humerus orientation.
    SikShoulderPose evaluate_arm(SikQuat humerus_in_thorax) const {
        SikShoulderPose pose;
        check(sik_solver_evaluate_arm(handle_, humerus_in_thorax, &pose));
        return pose;
    }

    /// Arm mode from the GH-to-elbow direction in thorax axes.
    SikShoulderPose evaluate_direction(SikVec3 humerus_axis_in_thorax) const {
        SikShoulderPose pose;
        check(sik_solver_evaluate_direction(handle_, humerus_axis_in_thorax, &pose));
        return pose;
    }

    /// Paper mode for many inputs, all or nothing (sik_solver_evaluate_batch):
    /// `out` gets `count` poses; nothing is written on failure.
    void evaluate_batch(const float *elevation_deg, const float *plane_deg, std::size_t count,
                        SikShoulderPose *out) const {
        check(sik_solver_evaluate_batch(handle_, elevation_deg, plane_deg, count, out));
    }

    /// Paper mode for many inputs into a new vector; throws sik::Error (with
    /// SIK_ERROR_INVALID_ARGUMENT) when the two inputs differ in length.
    std::vector<SikShoulderPose> evaluate_batch(const std::vector<float> &elevation_deg,
                                                const std::vector<float> &plane_deg) const {
        if (elevation_deg.size() != plane_deg.size()) {
            throw Error(SIK_ERROR_INVALID_ARGUMENT, "elevation_deg and plane_deg differ in length");
        }
        std::vector<SikShoulderPose> out(elevation_deg.size());
        evaluate_batch(elevation_deg.data(), plane_deg.data(), out.size(), out.data());
        return out;
    }

    /// Arm mode for many humeri, all or nothing (sik_solver_evaluate_arm_batch).
    void evaluate_arm_batch(const SikQuat *humerus_in_thorax, std::size_t count, SikShoulderPose *out) const {
        check(sik_solver_evaluate_arm_batch(handle_, humerus_in_thorax, count, out));
    }

    /// Arm mode for many humeri into a new vector.
    std::vector<SikShoulderPose> evaluate_arm_batch(const std::vector<SikQuat> &humerus_in_thorax) const {
        std::vector<SikShoulderPose> out(humerus_in_thorax.size());
        evaluate_arm_batch(humerus_in_thorax.data(), out.size(), out.data());
        return out;
    }

    /// Arm mode for many humerus directions, all or nothing
    /// (sik_solver_evaluate_direction_batch).
    void evaluate_direction_batch(const SikVec3 *humerus_axis_in_thorax, std::size_t count,
                                  SikShoulderPose *out) const {
        check(sik_solver_evaluate_direction_batch(handle_, humerus_axis_in_thorax, count, out));
    }

    /// Arm mode for many humerus directions into a new vector.
    std::vector<SikShoulderPose> evaluate_direction_batch(const std::vector<SikVec3> &humerus_axis_in_thorax) const {
        std::vector<SikShoulderPose> out(humerus_axis_in_thorax.size());
        evaluate_direction_batch(humerus_axis_in_thorax.data(), out.size(), out.data());
        return out;
    }

    /// The joint angles of a pose (degrees) in the table's Euler sequences.
    SikJointAngles joint_angles(const SikShoulderPose &pose) const {
        SikJointAngles angles;
        check(sik_solver_joint_angles(handle_, &pose, &angles));
        return angles;
    }

    /// The C handle, still owned by this object (NULL after a move).
    const SikSolver *get() const noexcept { return handle_; }

private:
    explicit Solver(SikSolver *handle) noexcept : handle_(handle) {}

    SikSolver *handle_ = nullptr;
};

/// A rig: a game skeleton's bind pose and its own copy of a solver
/// (sik_rig_new). Move-only; as thread-safe as the C rig. The solver may be
/// destroyed after the rig is made.
class Rig {
public:
    /// A rig for `solver`'s side; start `desc` from rig_desc_default().
    Rig(const Solver &solver, const SikRigDesc &desc) { check(sik_rig_new(solver.get(), &desc, &handle_)); }

    Rig(const Rig &) = delete;
    Rig &operator=(const Rig &) = delete;
    Rig(Rig &&other) noexcept : handle_(std::exchange(other.handle_, nullptr)) {}
    Rig &operator=(Rig &&other) noexcept {
        if (this != &other) {
            sik_rig_free(handle_);
            handle_ = std::exchange(other.handle_, nullptr);
        }
        return *this;
    }
    ~Rig() { sik_rig_free(handle_); }

    /// One frame: the local rotations to write into the skeleton.
    SikRigOutput evaluate(const SikRigInput &input) const {
        SikRigOutput out;
        check(sik_rig_evaluate(handle_, &input, &out));
        return out;
    }

    /// Many frames or characters, all or nothing (sik_rig_evaluate_batch).
    void evaluate_batch(const SikRigInput *inputs, std::size_t count, SikRigOutput *outputs) const {
        check(sik_rig_evaluate_batch(handle_, inputs, count, outputs));
    }

    /// Many frames or characters into a new vector.
    std::vector<SikRigOutput> evaluate_batch(const std::vector<SikRigInput> &inputs) const {
        std::vector<SikRigOutput> out(inputs.size());
        evaluate_batch(inputs.data(), inputs.size(), out.data());
        return out;
    }

    /// The C handle, still owned by this object (NULL after a move).
    const SikRig *get() const noexcept { return handle_; }

private:
    SikRig *handle_ = nullptr;
};

/// A rig description with struct_size set (sik_rig_desc_default).
inline SikRigDesc rig_desc_default() noexcept { return sik_rig_desc_default(); }

#ifdef SIK_HAS_GLM
/// SikQuat (x, y, z, w) to glm::quat, whose constructor takes w first.
inline glm::quat to_glm(const SikQuat &q) { return glm::quat(q.w, q.x, q.y, q.z); }
/// glm::quat to SikQuat (x, y, z, w), field by field.
inline SikQuat from_glm(const glm::quat &q) { return SikQuat{q.x, q.y, q.z, q.w}; }
inline glm::vec3 to_glm(const SikVec3 &v) { return glm::vec3(v.x, v.y, v.z); }
inline SikVec3 from_glm(const glm::vec3 &v) { return SikVec3{v.x, v.y, v.z}; }

/// A pose as GLM quaternions.
struct GlmPose {
    glm::quat sc, ac, gh;
    /// The humerus in the thorax, sc * ac * gh.
    glm::quat humerus_in_thorax() const { return sc * ac * gh; }
};
inline GlmPose to_glm(const SikShoulderPose &pose) { return GlmPose{to_glm(pose.sc), to_glm(pose.ac), to_glm(pose.gh)}; }
#endif

}  // namespace sik

#endif  // SHOULDER_IK_HPP
