// shoulder-ik: header-only C++17 wrapper of the C API (shoulder_ik.h).
//
// - sik::Solver owns a SikSolver (RAII, move-only) and is as thread-safe as
//   the C solver: any number of threads may call its const methods at once.
// - Every failing call throws sik::Error, which carries the SikStatus and the
//   library's message.
// - With GLM available (and SIK_NO_GLM not defined), sik::to_glm and
//   sik::from_glm convert quaternions and vectors. They exist because of one
//   pitfall: glm::quat's constructor takes the scalar FIRST, glm::quat(w, x,
//   y, z), while SikQuat stores (x, y, z, w). Never memcpy between the two.
//
// Hand-written (unlike shoulder_ik.h); tested by ffi_tests/test_cpp_wrapper.cpp.
#ifndef SHOULDER_IK_HPP
#define SHOULDER_IK_HPP

#include "shoulder_ik.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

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

/// An immutable shoulder solver. Angles in degrees, quaternions (x, y, z, w),
/// ISB frames; see shoulder_ik.h for the conventions of every call.
class Solver {
public:
    /// A solver on the embedded table. Throws sik::Error, also when the
    /// loaded library's major version differs from this header's.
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

    static void check_library_version() {
        if ((sik_version() >> 16) != SIK_VERSION_MAJOR) {
            throw std::runtime_error("shoulder-ik: the loaded library's major version differs from shoulder_ik.h");
        }
    }

    SikSolver *handle_ = nullptr;
};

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
