// SPDX-License-Identifier: MIT OR Apache-2.0
// shoulder_viewer: a live shoulder complex driven by shoulder-ik.
//
// Draws the thorax, clavicle (SC to AC), scapula (AC-TS-AI) and humerus (GH to
// elbow) from front and back (like the seed paper's Figures 11 and 12) or
// with an orbit camera, animated through elevation sweeps in the frontal,
// scapular and sagittal planes, a protraction sweep and an arm-mode circle.
// The game-rig view (key G, --rig) shows what a game skeleton gets from rig
// mode instead: chest, clavicle (SC to the shoulder), upper arm, forearm.
//
//   shoulder_viewer                      a window (needs a display)
//   shoulder_viewer --headless --frames 120 --screenshot out.png
//                                        renders offscreen (under xvfb-run without a display)
//
// Keys: 1-5 animation, S squad/slerp, L right/left, V views (front+back / orbit),
//       G anatomical / game rig, Space pause, N step one frame, drag to orbit,
//       scroll to zoom, Esc quit.
#include "animation.hpp"
#include "skeleton.hpp"

#include <shoulder_ik.hpp>

#define GLFW_INCLUDE_GLU 0
#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <stb/stb_easy_font.h>
#include <stb/stb_image_write.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

struct Arguments {
    bool headless = false;
    int frames = 120;
    std::string screenshot;
    int animation = 1;
    bool slerp = false;
    bool left = false;
    bool orbit = false;
    bool rig = false;
    int width = 1280;
    int height = 720;
};

void usage(std::FILE *to) {
    std::fprintf(to,
                 "usage: shoulder_viewer [--headless] [--frames N] [--screenshot FILE.png] [--animation 1-%d]\n"
                 "                       [--slerp] [--left] [--orbit] [--rig] [--size WxH]\n",
                 viewer::animation_count);
}

bool parse(int argc, char **argv, Arguments &args) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&](const char *name) -> const char * {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s needs a value\n", name);
                return nullptr;
            }
            return argv[++i];
        };
        if (arg == "--headless") {
            args.headless = true;
        } else if (arg == "--frames") {
            const char *v = value("--frames");
            if (!v) return false;
            args.frames = std::atoi(v);
            if (args.frames < 1) return false;
        } else if (arg == "--screenshot") {
            const char *v = value("--screenshot");
            if (!v) return false;
            args.screenshot = v;
        } else if (arg == "--animation") {
            const char *v = value("--animation");
            if (!v) return false;
            args.animation = std::atoi(v);
            if (args.animation < 1 || args.animation > viewer::animation_count) return false;
        } else if (arg == "--slerp") {
            args.slerp = true;
        } else if (arg == "--left") {
            args.left = true;
        } else if (arg == "--orbit") {
            args.orbit = true;
        } else if (arg == "--rig") {
            args.rig = true;
        } else if (arg == "--size") {
            const char *v = value("--size");
            if (!v || std::sscanf(v, "%dx%d", &args.width, &args.height) != 2 || args.width < 64 ||
                args.height < 64)
                return false;
        } else if (arg == "--help" || arg == "-h") {
            usage(stdout);
            std::exit(0);
        } else {
            std::fprintf(stderr, "unknown argument %s\n", arg.c_str());
            return false;
        }
    }
    return true;
}

/// Everything the viewer shows, and the four solvers it switches between.
struct State {
    int animation = 0;
    double seconds = 0.0;
    bool paused = false;
    bool slerp = false;
    bool left = false;
    bool orbit = false;
    bool rig = false;
    float yaw_deg = 35.0f;
    float pitch_deg = 15.0f;
    /// The orbit camera's distance: far enough that both arms fit whatever
    /// their pose.
    float distance = 2.4f;
    bool dragging = false;
    double last_x = 0.0, last_y = 0.0;
    std::unique_ptr<sik::Solver> solvers[2][2];  // [slerp][left]
    std::unique_ptr<sik::Rig> rigs[2][2];        // [slerp][left], the game skeleton's

    const sik::Solver &solver() const { return *solvers[slerp ? 1 : 0][left ? 1 : 0]; }
};

/// A game skeleton in T-pose, in thorax (ISB) axes and metres, right side:
/// the chest bone, the clavicle from the sternoclavicular joint to the
/// shoulder, the upper arm to the elbow, the forearm (bent 30° forward) to the
/// wrist. Every bone's rotation is the identity in the bind pose.
struct GameSkeleton {
    glm::vec3 chest{-0.06f, -0.12f, 0.0f};
    glm::vec3 sc{0.0f, 0.005f, 0.025f};
    glm::vec3 shoulder{-0.02f, 0.0f, 0.19f};
    glm::vec3 elbow{-0.02f, 0.0f, 0.48f};
    glm::vec3 wrist{0.105f, 0.0f, 0.697f};
};

/// One side of the game skeleton, mirrored for the left side.
glm::vec3 side_point(const glm::vec3 &p, bool left) { return left ? glm::vec3(p.x, p.y, -p.z) : p; }

SikRigDesc game_rig_desc(const GameSkeleton &skeleton, bool left) {
    SikRigDesc desc = sik::rig_desc_default();  // ISB axes, identity rotations
    desc.thorax.position = sik::from_glm(side_point(skeleton.chest, left));
    desc.clavicle.position = sik::from_glm(side_point(skeleton.sc, left));
    desc.upper_arm.position = sik::from_glm(side_point(skeleton.shoulder, left));
    desc.elbow = sik::from_glm(side_point(skeleton.elbow, left));
    return desc;
}

/// The game skeleton's joints for one frame.
struct PosedGameArm {
    glm::vec3 chest, sc, shoulder, elbow, wrist;
    float clavicle_elevation_deg, clavicle_protraction_deg;
};

struct Frame {
    viewer::Posture posture;
    SikShoulderPose pose;
    SikJointAngles angles;
    viewer::PosedShoulder placed;
    /// The other shoulder, its arm hanging (arm mode's resting girdle).
    viewer::PosedShoulder other;
    /// The same arms on the game skeleton, through rig mode.
    PosedGameArm game, game_other;
};

/// Rig mode on the game skeleton for a humerus orientation (thorax axes):
/// the upper arm turns from its bind orientation (the data's humerus for the
/// bind direction) to `humerus`; the clavicle comes from the rig.
PosedGameArm pose_game_arm(const sik::Solver &solver, const sik::Rig &rig, const GameSkeleton &skeleton,
                           const glm::quat &humerus, bool left) {
    const glm::vec3 bind_direction = glm::normalize(side_point(skeleton.elbow - skeleton.shoulder, left));
    const glm::quat bind_humerus = sik::to_glm(solver.evaluate_direction(sik::from_glm(bind_direction))).humerus_in_thorax();
    const glm::quat upper_arm = glm::normalize(humerus * glm::inverse(bind_humerus));
    const SikRigInput input{SikQuat{0.0f, 0.0f, 0.0f, 1.0f}, sik::from_glm(upper_arm), SikQuat{0.0f, 0.0f, 0.0f, 1.0f},
                            1.0f};
    const SikRigOutput out = rig.evaluate(input);
    const glm::quat clavicle = sik::to_glm(out.clavicle_local);
    PosedGameArm arm;
    arm.chest = side_point(skeleton.chest, left);
    arm.sc = side_point(skeleton.sc, left);
    arm.shoulder = arm.sc + clavicle * side_point(skeleton.shoulder - skeleton.sc, left);
    arm.elbow = arm.shoulder + upper_arm * side_point(skeleton.elbow - skeleton.shoulder, left);
    arm.wrist = arm.elbow + upper_arm * side_point(skeleton.wrist - skeleton.elbow, left);
    const glm::vec3 bone = glm::normalize(arm.shoulder - arm.sc);
    arm.clavicle_elevation_deg = glm::degrees(std::asin(bone.y));
    arm.clavicle_protraction_deg = glm::degrees(std::atan2(bone.x, left ? -bone.z : bone.z));
    return arm;
}

Frame compute(const State &state, const viewer::Landmarks &landmarks) {
    Frame frame;
    frame.posture = viewer::animations[state.animation].at(state.seconds);
    const sik::Solver &solver = state.solver();
    if (frame.posture.arm_mode) {
        // A direction given by its own elevation and plane; the left arm mirrors z.
        const float e = glm::radians(frame.posture.elevation_deg), p = glm::radians(frame.posture.plane_deg);
        glm::vec3 direction(std::sin(e) * std::sin(p), -std::cos(e), std::sin(e) * std::cos(p));
        if (state.left) direction.z = -direction.z;
        frame.pose = solver.evaluate_direction(sik::from_glm(direction));
    } else {
        frame.pose = solver.evaluate(frame.posture.elevation_deg, frame.posture.plane_deg);
    }
    frame.angles = solver.joint_angles(frame.pose);
    const sik::GlmPose g = sik::to_glm(frame.pose);
    frame.placed = viewer::place(landmarks, g.sc, g.ac, g.gh, state.left);
    const sik::Solver &other_side = *state.solvers[state.slerp ? 1 : 0][state.left ? 0 : 1];
    const sik::GlmPose hanging = sik::to_glm(other_side.evaluate_direction(SikVec3{0.0f, -1.0f, 0.0f}));
    frame.other = viewer::place(landmarks, hanging.sc, hanging.ac, hanging.gh, !state.left);
    const GameSkeleton skeleton;
    const int slerp = state.slerp ? 1 : 0, side = state.left ? 1 : 0;
    frame.game = pose_game_arm(solver, *state.rigs[slerp][side], skeleton, g.humerus_in_thorax(), state.left);
    frame.game_other = pose_game_arm(other_side, *state.rigs[slerp][1 - side], skeleton,
                                     hanging.humerus_in_thorax(), !state.left);
    return frame;
}

void vertex(const glm::vec3 &p) { glVertex3f(p.x, p.y, p.z); }

/// One shoulder; `dim` draws it in muted colours (the side that is not animated).
void draw_shoulder(const viewer::PosedShoulder &s, float dim) {
    // Scapula: a translucent triangle with its outline.
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.25f * dim, 0.55f * dim, 0.95f * dim, 0.35f);
    glBegin(GL_TRIANGLES);
    vertex(s.ac);
    vertex(s.ts);
    vertex(s.ai);
    glEnd();
    glDisable(GL_BLEND);
    glLineWidth(3.0f);
    glColor3f(0.35f * dim, 0.65f * dim, 1.0f * dim);
    glBegin(GL_LINE_LOOP);
    vertex(s.ac);
    vertex(s.ts);
    vertex(s.ai);
    glEnd();
    glBegin(GL_LINES);
    vertex(s.ac);  // acromion to glenoid
    vertex(s.gh);
    glEnd();
    glColor3f(1.0f * dim, 0.6f * dim, 0.15f * dim);  // clavicle
    glBegin(GL_LINES);
    vertex(s.sc);
    vertex(s.ac);
    glEnd();
    glLineWidth(5.0f);
    glColor3f(0.3f * dim, 0.9f * dim, 0.4f * dim);  // humerus
    glBegin(GL_LINES);
    vertex(s.gh);
    vertex(s.elbow);
    glEnd();
    glPointSize(9.0f);
    glColor3f(dim, dim, dim);
    glBegin(GL_POINTS);
    for (const glm::vec3 &p : {s.sc, s.ac, s.gh, s.elbow, s.ts, s.ai}) vertex(p);
    glEnd();
}

/// One arm of the game skeleton: clavicle orange, upper arm green, forearm teal.
void draw_game_arm(const PosedGameArm &arm, float dim) {
    glLineWidth(6.0f);
    glColor3f(0.8f * dim, 0.8f * dim, 0.85f * dim);  // chest bone up to the clavicle
    glBegin(GL_LINES);
    vertex(arm.chest);
    vertex(arm.sc);
    glEnd();
    glColor3f(1.0f * dim, 0.6f * dim, 0.15f * dim);
    glBegin(GL_LINES);
    vertex(arm.sc);
    vertex(arm.shoulder);
    glEnd();
    glColor3f(0.3f * dim, 0.9f * dim, 0.4f * dim);
    glBegin(GL_LINES);
    vertex(arm.shoulder);
    vertex(arm.elbow);
    glEnd();
    glColor3f(0.2f * dim, 0.75f * dim, 0.8f * dim);
    glBegin(GL_LINES);
    vertex(arm.elbow);
    vertex(arm.wrist);
    glEnd();
    glPointSize(10.0f);
    glColor3f(dim, dim, dim);
    glBegin(GL_POINTS);
    for (const glm::vec3 &p : {arm.sc, arm.shoulder, arm.elbow, arm.wrist}) vertex(p);
    glEnd();
}

void draw_skeleton(const State &state, const Frame &frame, const std::vector<std::vector<glm::vec3>> &thorax) {
    glLineWidth(1.5f);
    glColor3f(0.55f, 0.55f, 0.6f);
    for (const auto &strip : thorax) {
        glBegin(GL_LINE_STRIP);
        for (const auto &p : strip) vertex(p);
        glEnd();
    }
    if (state.rig) {
        draw_game_arm(frame.game_other, 0.5f);
        draw_game_arm(frame.game, 1.0f);
    } else {
        draw_shoulder(frame.other, 0.5f);
        draw_shoulder(frame.placed, 1.0f);
    }
}

void draw_text(float x, float y, const std::string &text, float scale = 1.6f) {
    static char buffer[60000];
    const int quads = stb_easy_font_print(0.0f, 0.0f, const_cast<char *>(text.c_str()), nullptr, buffer,
                                          sizeof buffer);
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glScalef(scale, scale, 1.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 16, buffer);
    glDrawArrays(GL_QUADS, 0, quads * 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
}

void render(const State &state, const Frame &frame, int width, int height,
            const std::vector<std::vector<glm::vec3>> &thorax) {
    glViewport(0, 0, width, height);
    glClearColor(0.11f, 0.11f, 0.13f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LINE_SMOOTH);
    // The middle of both arms' reach, at the shoulders' height.
    const glm::vec3 target(-0.04f, 0.0f, 0.0f);
    // The front and back views are orthographic, like the seed paper's
    // figures, and framed on the arms' whole reach: the anatomical arm
    // (clavicle and humerus, about 0.5 m from the sternum) or the game arm
    // (with the forearm, about 0.75 m), so no pose leaves its panel.
    const float reach = state.rig ? 0.84f : 0.6f;
    struct View {
        int x, width;
        glm::vec3 eye;
        const char *label;
    };
    std::vector<View> views;
    const int top_margin = 150;
    if (state.orbit) {
        const float yaw = glm::radians(state.yaw_deg), pitch = glm::radians(state.pitch_deg);
        const glm::vec3 offset(std::cos(pitch) * std::cos(yaw), std::sin(pitch), std::cos(pitch) * std::sin(yaw));
        views.push_back({0, width, target + state.distance * offset, "orbit view (drag to turn, scroll to zoom)"});
    } else {
        views.push_back({0, width / 2, target + glm::vec3(state.distance, 0.1f, 0.0f), "front view"});
        views.push_back({width / 2, width - width / 2, target + glm::vec3(-state.distance, 0.1f, 0.0f), "back view"});
    }
    for (const View &view : views) {
        const int view_height = height - top_margin;
        glViewport(view.x, 0, view.width, view_height);
        glMatrixMode(GL_PROJECTION);
        const float aspect = static_cast<float>(view.width) / view_height;
        const float half_height = aspect >= 1.0f ? reach : reach / aspect;
        const glm::mat4 projection =
            state.orbit ? glm::perspective(glm::radians(40.0f), aspect, 0.01f, 10.0f)
                        : glm::ortho(-half_height * aspect, half_height * aspect, -half_height, half_height, 0.01f, 10.0f);
        glLoadMatrixf(glm::value_ptr(projection));
        glMatrixMode(GL_MODELVIEW);
        const glm::mat4 camera = glm::lookAt(view.eye, target, glm::vec3(0.0f, 1.0f, 0.0f));
        glLoadMatrixf(glm::value_ptr(camera));
        draw_skeleton(state, frame, thorax);
    }
    // Text in pixels, y down.
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(glm::ortho(0.0f, static_cast<float>(width), static_cast<float>(height), 0.0f)));
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (const View &view : views) {
        glColor3f(0.7f, 0.7f, 0.75f);
        draw_text(static_cast<float>(view.x) + 12.0f, static_cast<float>(top_margin) + 8.0f, view.label);
    }
    char line[256];
    glColor3f(1.0f, 1.0f, 1.0f);
    std::snprintf(line, sizeof line, "[%d/%d] %s   interpolation: %s   side: %s   %s%s", state.animation + 1,
                  viewer::animation_count, viewer::animations[state.animation].name,
                  state.slerp ? "slerp" : "seed squad", state.left ? "left" : "right",
                  state.rig ? "game rig (rig mode)" : "anatomical", state.paused ? "   PAUSED" : "");
    draw_text(12.0f, 10.0f, line);
    std::snprintf(line, sizeof line, "%s elevation %6.1f deg   plane of elevation %6.1f deg",
                  frame.posture.arm_mode ? "humerus direction:" : "arm (paper mode): ", frame.posture.elevation_deg,
                  frame.posture.plane_deg);
    draw_text(12.0f, 34.0f, line);
    const SikJointAngles &a = frame.angles;
    std::snprintf(line, sizeof line, "SC  protraction %6.1f  elevation %6.1f  rotation %6.1f   (Y-X'-Z'', deg)",
                  a.sc[0], a.sc[1], a.sc[2]);
    draw_text(12.0f, 58.0f, line);
    std::snprintf(line, sizeof line, "AC  internal rot %6.1f  upward rot %6.1f  tilt %6.1f   (Y-X'-Z'')", a.ac[0],
                  a.ac[1], a.ac[2]);
    draw_text(12.0f, 78.0f, line);
    if (state.rig) {
        std::snprintf(line, sizeof line, "game clavicle (SC to shoulder)  elevation %6.1f  protraction %6.1f deg",
                      frame.game.clavicle_elevation_deg, frame.game.clavicle_protraction_deg);
    } else {
        std::snprintf(line, sizeof line, "GH  abduction %6.1f  flexion %6.1f  rotation %6.1f   (X-Z'-Y'')", a.gh[0],
                      a.gh[1], a.gh[2]);
    }
    draw_text(12.0f, 98.0f, line);
    glColor3f(0.6f, 0.6f, 0.65f);
    draw_text(12.0f, 122.0f,
              "keys: 1-5 animation  S squad/slerp  L left/right  V views  G anatomical/game rig  Space pause  N step  Esc "
              "quit",
              1.3f);
}

void print_pose(const Frame &frame, int frame_number) {
    const SikShoulderPose &p = frame.pose;
    std::printf("frame %d: %s elevation %.2f deg, plane %.2f deg\n", frame_number,
                frame.posture.arm_mode ? "direction" : "arm", frame.posture.elevation_deg, frame.posture.plane_deg);
    const SikQuat *q[3] = {&p.sc, &p.ac, &p.gh};
    const float *angles[3] = {frame.angles.sc, frame.angles.ac, frame.angles.gh};
    const char *names[3] = {"SC", "AC", "GH"};
    for (int j = 0; j < 3; ++j) {
        std::printf("  %s quaternion (x, y, z, w) = (%8.5f, %8.5f, %8.5f, %8.5f)  angles %7.2f %7.2f %7.2f deg\n",
                    names[j], q[j]->x, q[j]->y, q[j]->z, q[j]->w, angles[j][0], angles[j][1], angles[j][2]);
    }
    std::printf("  game rig: clavicle (SC to shoulder) elevation %.2f deg, protraction %.2f deg\n",
                frame.game.clavicle_elevation_deg, frame.game.clavicle_protraction_deg);
}

State *state_of(GLFWwindow *window) { return static_cast<State *>(glfwGetWindowUserPointer(window)); }

void on_key(GLFWwindow *window, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    State &state = *state_of(window);
    if (key >= GLFW_KEY_1 && key < GLFW_KEY_1 + viewer::animation_count) {
        state.animation = key - GLFW_KEY_1;
        state.seconds = 0.0;
    } else if (key == GLFW_KEY_S) {
        state.slerp = !state.slerp;
    } else if (key == GLFW_KEY_L) {
        state.left = !state.left;
    } else if (key == GLFW_KEY_V) {
        state.orbit = !state.orbit;
    } else if (key == GLFW_KEY_G) {
        state.rig = !state.rig;
    } else if (key == GLFW_KEY_SPACE) {
        state.paused = !state.paused;
    } else if (key == GLFW_KEY_N) {
        state.paused = true;
        state.seconds += 1.0 / 60.0;
    } else if (key == GLFW_KEY_ESCAPE) {
        glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
}

void on_button(GLFWwindow *window, int button, int action, int) {
    State &state = *state_of(window);
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        state.dragging = action == GLFW_PRESS;
        glfwGetCursorPos(window, &state.last_x, &state.last_y);
    }
}

void on_cursor(GLFWwindow *window, double x, double y) {
    State &state = *state_of(window);
    if (!state.dragging) return;
    state.orbit = true;
    state.yaw_deg += static_cast<float>(x - state.last_x) * 0.4f;
    state.pitch_deg = glm::clamp(state.pitch_deg + static_cast<float>(y - state.last_y) * 0.4f, -85.0f, 85.0f);
    state.last_x = x;
    state.last_y = y;
}

void on_scroll(GLFWwindow *window, double, double dy) {
    State &state = *state_of(window);
    state.distance = glm::clamp(state.distance * static_cast<float>(std::pow(0.9, dy)), 0.3f, 3.0f);
}

bool write_png(const std::string &path, int width, int height) {
    std::vector<unsigned char> pixels(static_cast<size_t>(width) * height * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
    stbi_flip_vertically_on_write(1);
    return stbi_write_png(path.c_str(), width, height, 3, pixels.data(), width * 3) != 0;
}

}  // namespace

int main(int argc, char **argv) {
    Arguments args;
    if (!parse(argc, argv, args)) {
        usage(stderr);
        return 2;
    }
    const bool has_display = std::getenv("DISPLAY") != nullptr || std::getenv("WAYLAND_DISPLAY") != nullptr;
    if (!has_display) {
        std::fprintf(stderr,
                     "shoulder_viewer: no display (DISPLAY and WAYLAND_DISPLAY are unset).\n"
                     "Run it headless under a virtual display, for example:\n"
                     "  xvfb-run -a %s --headless --frames 120 --screenshot shoulder.png\n",
                     argv[0]);
        return 2;
    }

    State state;
    state.animation = args.animation - 1;
    state.slerp = args.slerp;
    state.left = args.left;
    state.orbit = args.orbit;
    state.rig = args.rig;
    try {
        for (int slerp = 0; slerp < 2; ++slerp) {
            for (int left = 0; left < 2; ++left) {
                sik::Options options;
                options.interpolation = slerp ? sik::Interpolation::Slerp : sik::Interpolation::SeedSquad;
                options.side = left ? sik::Side::Left : sik::Side::Right;
                state.solvers[slerp][left] = std::make_unique<sik::Solver>(options);
                state.rigs[slerp][left] =
                    std::make_unique<sik::Rig>(*state.solvers[slerp][left], game_rig_desc(GameSkeleton{}, left != 0));
            }
        }
    } catch (const std::exception &error) {
        std::fprintf(stderr, "shoulder_viewer: %s\n", error.what());
        return 1;
    }

    if (!glfwInit()) {
        std::fprintf(stderr, "shoulder_viewer: GLFW could not start (is the display reachable?)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
    glfwWindowHint(GLFW_SAMPLES, 4);
    if (args.headless) glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow *window = glfwCreateWindow(args.width, args.height, "shoulder-ik viewer", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "shoulder_viewer: could not open an OpenGL 2.1 window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    glfwSetWindowUserPointer(window, &state);
    glfwSetKeyCallback(window, on_key);
    glfwSetMouseButtonCallback(window, on_button);
    glfwSetCursorPosCallback(window, on_cursor);
    glfwSetScrollCallback(window, on_scroll);
    std::printf("shoulder-ik %u.%u.%u viewer, %s\n", sik::version() >> 16, (sik::version() >> 8) & 0xff,
                sik::version() & 0xff, reinterpret_cast<const char *>(glGetString(GL_RENDERER)));

    const viewer::Landmarks landmarks;
    const auto thorax = viewer::thorax_outline();
    int exit_code = 0;
    try {
        if (args.headless) {
            Frame frame{};
            int width = args.width, height = args.height;
            for (int i = 0; i < args.frames; ++i) {
                state.seconds = i / 60.0;
                frame = compute(state, landmarks);
                glfwGetFramebufferSize(window, &width, &height);
                render(state, frame, width, height, thorax);
                if (i + 1 < args.frames) glfwSwapBuffers(window);
            }
            print_pose(frame, args.frames);
            if (!args.screenshot.empty()) {
                if (write_png(args.screenshot, width, height)) {
                    std::printf("wrote %s (%dx%d)\n", args.screenshot.c_str(), width, height);
                } else {
                    std::fprintf(stderr, "shoulder_viewer: could not write %s\n", args.screenshot.c_str());
                    exit_code = 1;
                }
            }
        } else {
            double previous = glfwGetTime();
            int frame_number = 0;
            while (!glfwWindowShouldClose(window)) {
                const double now = glfwGetTime();
                if (!state.paused) state.seconds += now - previous;
                previous = now;
                const Frame frame = compute(state, landmarks);
                int width = 0, height = 0;
                glfwGetFramebufferSize(window, &width, &height);
                render(state, frame, width, height, thorax);
                glfwSwapBuffers(window);
                glfwPollEvents();
                if (++frame_number % 120 == 0) print_pose(frame, frame_number);
            }
        }
    } catch (const std::exception &error) {
        std::fprintf(stderr, "shoulder_viewer: %s\n", error.what());
        exit_code = 1;
    }
    glfwDestroyWindow(window);
    glfwTerminate();
    return exit_code;
}
