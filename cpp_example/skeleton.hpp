// SPDX-License-Identifier: MIT OR Apache-2.0
// The shoulder skeleton drawn by the viewer: default landmark positions and
// the forward kinematics that place them with a shoulder pose.
//
// Landmarks are rounded, typical adult dimensions (clavicle 15 cm, scapular
// spine AC-TS 10 cm, medial border TS-AI 12 cm, humerus 30 cm, thorax about
// 29 cm wide and 19 cm deep), placed in the ISB segment frames of Wu et al.
// (2005) that the library's rotations act on. They are illustrative and
// anatomically plausible, not one measured subject; a rig supplies its own.
#ifndef SHOULDER_VIEWER_SKELETON_HPP
#define SHOULDER_VIEWER_SKELETON_HPP

#include <array>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace viewer {

/// Landmarks in their own segment frames (metres, right side; x anterior, y superior, z lateral).
struct Landmarks {
    /// Sternoclavicular joint in the thorax frame (origin IJ, the jugular notch).
    glm::vec3 sc_in_thorax{0.0f, 0.005f, 0.025f};
    /// Acromioclavicular joint in the clavicle frame: z runs from SC to AC.
    glm::vec3 ac_in_clavicle{0.0f, 0.0f, 0.15f};
    /// Trigonum spinae and inferior angle in the scapula frame (origin AC, z from TS to AC,
    /// x normal to the AI-TS-AC plane, so both lie in its y-z plane).
    glm::vec3 ts_in_scapula{0.0f, 0.0f, -0.10f};
    glm::vec3 ai_in_scapula{0.0f, -0.12f, -0.075f};
    /// Glenohumeral rotation centre in the scapula frame: below the acromion.
    glm::vec3 gh_in_scapula{-0.005f, -0.04f, 0.005f};
    /// Elbow (midpoint of the epicondyles) in the humerus frame: y runs from the elbow to GH.
    glm::vec3 elbow_in_humerus{0.0f, -0.30f, 0.0f};
};

/// Joint and landmark positions in the thorax frame for one pose.
struct PosedShoulder {
    glm::vec3 sc, ac, ts, ai, gh, elbow;
};

/// Places the landmarks: each joint rotation maps child to parent coordinates,
/// so a point p of the scapula is at ac_position + (SC * AC) p in the thorax.
/// For the left side the landmarks are mirrored (z -> -z) and the pose must
/// come from a left solver, whose rotations are the mirrored ones.
inline PosedShoulder place(const Landmarks &landmarks, const glm::quat &sc, const glm::quat &ac,
                           const glm::quat &gh, bool left) {
    const glm::vec3 mirror = left ? glm::vec3(1.0f, 1.0f, -1.0f) : glm::vec3(1.0f);
    const glm::quat clavicle = sc;
    const glm::quat scapula = sc * ac;
    const glm::quat humerus = sc * ac * gh;
    PosedShoulder posed;
    posed.sc = mirror * landmarks.sc_in_thorax;
    posed.ac = posed.sc + clavicle * (mirror * landmarks.ac_in_clavicle);
    posed.ts = posed.ac + scapula * (mirror * landmarks.ts_in_scapula);
    posed.ai = posed.ac + scapula * (mirror * landmarks.ai_in_scapula);
    posed.gh = posed.ac + scapula * (mirror * landmarks.gh_in_scapula);
    posed.elbow = posed.gh + humerus * (mirror * landmarks.elbow_in_humerus);
    return posed;
}

/// The thorax outline: rib rings, sternum and spine, as line strips in the thorax frame.
inline std::vector<std::vector<glm::vec3>> thorax_outline() {
    std::vector<std::vector<glm::vec3>> strips;
    const float centre_x = -0.065f;
    const std::array<std::array<float, 3>, 6> rings = {{
        // height, half width (z), half depth (x)
        {-0.01f, 0.08f, 0.055f},
        {-0.07f, 0.115f, 0.075f},
        {-0.13f, 0.135f, 0.085f},
        {-0.19f, 0.145f, 0.09f},
        {-0.25f, 0.14f, 0.09f},
        {-0.31f, 0.13f, 0.085f},
    }};
    for (const auto &ring : rings) {
        std::vector<glm::vec3> strip;
        for (int i = 0; i <= 48; ++i) {
            const float a = 2.0f * 3.14159265f * static_cast<float>(i) / 48.0f;
            strip.emplace_back(centre_x + ring[2] * std::cos(a), ring[0], ring[1] * std::sin(a));
        }
        strips.push_back(strip);
    }
    strips.push_back({{0.0f, 0.0f, 0.0f}, {0.02f, -0.17f, 0.0f}});      // sternum: IJ to PX
    strips.push_back({{-0.11f, 0.05f, 0.0f}, {-0.15f, -0.32f, 0.0f}});  // spine: C7 to T8 and below
    strips.push_back({{-0.11f, 0.05f, 0.0f}, {-0.06f, 0.16f, 0.0f}});   // neck
    return strips;
}

}  // namespace viewer

#endif
