// SPDX-License-Identifier: MIT OR Apache-2.0
// The viewer's animations: arm postures over time.
#ifndef SHOULDER_VIEWER_ANIMATION_HPP
#define SHOULDER_VIEWER_ANIMATION_HPP

#include <cmath>
#include <string>

namespace viewer {

/// An arm posture: paper mode (elevation, plane) or arm mode (a humerus direction).
struct Posture {
    bool arm_mode = false;
    float elevation_deg = 0.0f;
    float plane_deg = 0.0f;
    /// In arm mode: elevation and plane of the direction itself (not nominal).
};

struct Animation {
    const char *name;
    Posture (*at)(double seconds);
};

/// 0 -> 1 -> 0 over one period, smooth at both ends.
inline float cycle(double seconds, double period) {
    return static_cast<float>(0.5 - 0.5 * std::cos(2.0 * 3.14159265358979 * seconds / period));
}

inline Posture elevation_sweep(double seconds, float plane_deg) {
    return Posture{false, 30.0f + 90.0f * cycle(seconds, 4.0), plane_deg};
}

inline const Animation animations[] = {
    {"frontal plane (abduction), elevation 30-120", [](double s) { return elevation_sweep(s, 0.0f); }},
    {"scapular plane, elevation 30-120", [](double s) { return elevation_sweep(s, 40.0f); }},
    {"sagittal plane (flexion), elevation 30-120", [](double s) { return elevation_sweep(s, 90.0f); }},
    {"protraction sweep, plane 0-90 at elevation 90",
     [](double s) { return Posture{false, 90.0f, 90.0f * cycle(s, 4.0)}; }},
    {"arm mode: circling the arm (evaluate_direction)",
     [](double s) {
         const double a = 2.0 * 3.14159265358979 * s / 5.0;
         return Posture{true, static_cast<float>(75.0 + 45.0 * std::sin(a)),
                        static_cast<float>(40.0 + 70.0 * std::cos(a))};
     }},
};
inline constexpr int animation_count = sizeof(animations) / sizeof(animations[0]);

}  // namespace viewer

#endif
