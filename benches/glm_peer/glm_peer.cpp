// SPDX-License-Identifier: MIT OR Apache-2.0
// The peer: what an engine programmer would write without shoulder-ik — paper
// mode straight from the seed paper with GLM's own glm::squad,
// glm::intermediate and glm::mix on the same table — measured in the same run
// as the library's single and batch calls through the C ABI, on the same
// random inputs; then arm mode, rig mode and direction calls on four sets of
// humeri. Prints ns per evaluation and the ratios, and fails when the peer and the library
// disagree by more than 1e-4 rad (same method, same data) or an arm does not
// land where it was asked.
//
// Every candidate is timed once per round and the rounds interleave (best of
// R per candidate): a machine whose speed drifts during the run slows every
// candidate of a round alike, so the ratios are same-run ratios.
//
// Usage: glm_peer data/ludewig2009.csv [--count N] [--repeats R]
#include <shoulder_ik.hpp>

#include <glm/gtc/quaternion.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/quaternion.hpp>  // glm::squad, glm::intermediate

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

/// The table as the peer reads it: knots and, per plane and elevation, three joint quaternions.
struct PeerTable {
    std::vector<float> planes, elevations;
    std::vector<std::array<glm::quat, 3>> nodes;  // [plane * elevations + elevation]
    const std::array<glm::quat, 3> &node(size_t plane, size_t elevation) const {
        return nodes[plane * elevations.size() + elevation];
    }
};

glm::vec3 axis_of(char letter) {
    return letter == 'X' ? glm::vec3(1, 0, 0) : letter == 'Y' ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, 1);
}

std::vector<std::string> split(const std::string &line) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    return fields;
}

bool read_table(const char *path, PeerTable &table) {
    std::ifstream file(path);
    if (!file) return false;
    std::string line;
    std::map<std::string, std::pair<std::string, std::vector<std::string>>> joints;  // name -> sequence, columns
    std::vector<std::string> columns;
    const char *order[3] = {"SC", "AC", "GH"};
    while (std::getline(file, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        const auto fields = split(line);
        if (fields[0] == "shoulder-ik-table" || fields[0] == "unit") continue;
        if (fields[0] == "joint") {
            joints[fields[1]] = {fields[2], {fields[3], fields[4], fields[5]}};
            continue;
        }
        if (fields[0] == "columns") {
            columns.assign(fields.begin() + 1, fields.end());
            continue;
        }
        auto value = [&](const std::string &name) {
            const size_t index = std::find(columns.begin(), columns.end(), name) - columns.begin();
            return std::stof(fields.at(index));
        };
        const float plane = value("plane_deg"), elevation = value("elevation_deg");
        if (table.planes.empty() || table.planes.back() != plane) table.planes.push_back(plane);
        if (table.planes.size() == 1) table.elevations.push_back(elevation);
        std::array<glm::quat, 3> node;
        for (int j = 0; j < 3; ++j) {
            const auto &joint = joints.at(order[j]);
            const std::string &sequence = joint.first;  // "A-B'-C''"
            glm::quat q(1, 0, 0, 0);
            const char axes[3] = {sequence[0], sequence[2], sequence[5]};
            for (int k = 0; k < 3; ++k) {
                q = q * glm::angleAxis(glm::radians(value(joint.second[k])), axis_of(axes[k]));
            }
            node[j] = q;
        }
        table.nodes.push_back(node);
    }
    // Neighbours along elevation in one hemisphere.
    for (size_t p = 0; p < table.planes.size(); ++p) {
        for (size_t e = 1; e < table.elevations.size(); ++e) {
            for (int j = 0; j < 3; ++j) {
                auto &q = table.nodes[p * table.elevations.size() + e][j];
                if (glm::dot(q, table.nodes[p * table.elevations.size() + e - 1][j]) < 0.0f) q = -q;
            }
        }
    }
    return table.planes.size() >= 2 && table.nodes.size() == table.planes.size() * table.elevations.size();
}

/// Cell index and weight among ascending knots, clamped.
void locate(const std::vector<float> &knots, float value, size_t &index, float &t) {
    value = glm::clamp(value, knots.front(), knots.back());
    index = 0;
    while (index + 2 < knots.size() && value >= knots[index + 1]) ++index;
    t = (value - knots[index]) / (knots[index + 1] - knots[index]);
}

/// Squad through a sequence with GLM's controls (s = q at both ends).
glm::quat squad_in(const glm::quat *q, size_t count, size_t index, float t) {
    auto control = [&](size_t k) {
        if (k == 0 || k + 1 == count) return q[k];
        return glm::intermediate(q[k - 1], q[k], q[k + 1]);
    };
    return glm::squad(q[index], q[index + 1], control(index), control(index + 1), t);
}

/// The seed method, straightforwardly: along elevation in every plane column, then across.
std::array<glm::quat, 3> peer_evaluate(const PeerTable &table, float elevation, float plane) {
    size_t e_index, p_index;
    float e_t, p_t;
    locate(table.elevations, elevation, e_index, e_t);
    locate(table.planes, plane, p_index, p_t);
    std::array<glm::quat, 3> result;
    for (int j = 0; j < 3; ++j) {
        glm::quat columns[16];
        glm::quat column[64];
        const size_t planes = table.planes.size();
        for (size_t p = 0; p < planes; ++p) {
            for (size_t e = 0; e < table.elevations.size(); ++e) column[e] = table.node(p, e)[j];
            columns[p] = squad_in(column, table.elevations.size(), e_index, e_t);
            if (p > 0 && glm::dot(columns[p], columns[p - 1]) < 0.0f) columns[p] = -columns[p];
        }
        result[j] = glm::normalize(squad_in(columns, planes, p_index, p_t));
    }
    return result;
}

float angle_between(const glm::quat &a, const glm::quat &b) {
    const glm::quat d = glm::conjugate(a) * b;
    return 2.0f * std::atan2(glm::length(glm::vec3(d.x, d.y, d.z)), std::fabs(d.w));
}

/// Candidates timed in interleaved rounds: each runs once per round, and
/// each keeps its best time per item.
class Race {
public:
    /// Adds a candidate of `items` evaluations per run; returns its index.
    size_t add(std::function<void()> run, size_t items) {
        candidates_.push_back({std::move(run), items, 1e300});
        return candidates_.size() - 1;
    }
    void run(int rounds) {
        for (int r = 0; r < rounds; ++r) {
            for (Candidate &c : candidates_) {
                const auto start = std::chrono::steady_clock::now();
                c.run();
                const auto stop = std::chrono::steady_clock::now();
                c.best_ns = std::min(c.best_ns, std::chrono::duration<double, std::nano>(stop - start).count() / c.items);
            }
        }
    }
    double best_ns(size_t index) const { return candidates_[index].best_ns; }

private:
    struct Candidate {
        std::function<void()> run;
        size_t items;
        double best_ns;
    };
    std::vector<Candidate> candidates_;
};

volatile float sink;

}  // namespace

int main(int argc, char **argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: glm_peer data/ludewig2009.csv [--count N] [--repeats R]\n");
        return 2;
    }
    size_t count = 200000;
    int repeats = 5;
    for (int i = 2; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--count") == 0) count = std::strtoul(argv[i + 1], nullptr, 10);
        if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::atoi(argv[i + 1]);
    }
    PeerTable table;
    if (!read_table(argv[1], table)) {
        std::fprintf(stderr, "glm_peer: cannot read %s\n", argv[1]);
        return 2;
    }
    std::mt19937 random(20261214u);
    std::uniform_real_distribution<float> elevation_of(table.elevations.front(), table.elevations.back());
    std::uniform_real_distribution<float> plane_of(table.planes.front(), table.planes.back());
    std::vector<float> elevations(count), planes(count);
    for (size_t i = 0; i < count; ++i) {
        elevations[i] = elevation_of(random);
        planes[i] = plane_of(random);
    }

    const sik::Solver solver;
    std::vector<SikShoulderPose> single(count), batch(count);
    std::vector<std::array<glm::quat, 3>> peer(count);
    std::vector<SikQuat> humeri(count);

    Race race;
    const size_t peer_run = race.add(
        [&] {
            for (size_t i = 0; i < count; ++i) peer[i] = peer_evaluate(table, elevations[i], planes[i]);
        },
        count);
    const size_t single_run = race.add(
        [&] {
            for (size_t i = 0; i < count; ++i) sik_solver_evaluate(solver.get(), elevations[i], planes[i], &single[i]);
        },
        count);
    const size_t batch_run = race.add(
        [&] { sik::check(sik_solver_evaluate_batch(solver.get(), elevations.data(), planes.data(), count, batch.data())); },
        count);
    for (size_t i = 0; i < count; ++i) {
        SikShoulderPose pose;
        sik::check(sik_solver_evaluate(solver.get(), elevations[i], planes[i], &pose));
        humeri[i] = sik::from_glm(sik::to_glm(pose).humerus_in_thorax());
    }
    // Arm mode on four sets of humeri, single calls and batches, beside paper
    // mode in the same run: the data's own chain, uniformly random
    // rotations (most in the extension), hanging arms (elevation 5-25 deg,
    // every plane) and overhead arms (125-175 deg, every plane).
    const size_t arm_count = std::min<size_t>(count, 20000);
    std::normal_distribution<float> gaussian;
    std::uniform_real_distribution<float> unit_interval(0.0f, 1.0f);
    const auto band = [&](float low, float high) {
        std::vector<SikQuat> out(arm_count);
        for (auto &q : out) {
            const float elevation = glm::radians(low + unit_interval(random) * (high - low));
            const float plane = glm::radians(unit_interval(random) * 360.0f);
            const glm::vec3 d(std::sin(elevation) * std::sin(plane), -std::cos(elevation),
                              std::sin(elevation) * std::cos(plane));
            q = sik::from_glm(glm::rotation(glm::vec3(0.0f, -1.0f, 0.0f), d));
        }
        return out;
    };
    // Rig mode on the same humeri: an ISB-axes rig whose upper arm bone is
    // the humerus frame (bind rotations identity, elbow straight down), so
    // that the rig's upper arm input is the humerus; the data's clavicle
    // (weight 1) and a blend with the animation's (0.5).
    SikRigDesc desc = sik::rig_desc_default();
    desc.axes = SIK_AXES_ISB;
    const SikQuat identity{0.0f, 0.0f, 0.0f, 1.0f};
    desc.thorax = SikBone{identity, SikVec3{0.0f, 0.0f, 0.0f}};
    desc.clavicle = SikBone{identity, SikVec3{0.02f, 0.0f, 0.025f}};
    desc.upper_arm = SikBone{identity, SikVec3{-0.02f, 0.01f, 0.19f}};
    desc.elbow = SikVec3{-0.02f, -0.28f, 0.19f};
    const sik::Rig rig(solver, desc);
    const float weights[2] = {1.0f, 0.5f};
    struct ArmSet {
        const char *name;
        std::vector<SikQuat> humeri;
        std::vector<SikRigInput> rig_inputs[2];
        std::vector<SikVec3> directions;
        size_t single_run = 0, batch_run = 0, rig_run[2] = {0, 0}, rig_batch_run = 0;
        size_t direction_run = 0, direction_batch_run = 0;
        float worst_chain = 0.0f, worst_rig_arm = 0.0f;
        bool batch_identical = true;
    };
    std::vector<ArmSet> sets;
    sets.push_back({"data chain", std::vector<SikQuat>(humeri.begin(), humeri.begin() + arm_count), {}, {}});
    {
        std::vector<SikQuat> random_humeri(arm_count);
        for (auto &q : random_humeri) {
            q = sik::from_glm(glm::normalize(glm::quat(gaussian(random), gaussian(random), gaussian(random), gaussian(random))));
        }
        sets.push_back({"uniformly random", random_humeri, {}, {}});
    }
    sets.push_back({"hanging (5-25 deg)", band(5.0f, 25.0f), {}, {}});
    sets.push_back({"overhead (125-175 deg)", band(125.0f, 175.0f), {}, {}});
    std::vector<SikShoulderPose> arm(arm_count), arm_batch(arm_count);
    std::vector<SikRigOutput> rig_out(arm_count), rig_batch(arm_count);
    for (ArmSet &set : sets) {
        // The humeri's directions (GH to elbow) for direction calls.
        for (const SikQuat &h : set.humeri) {
            const glm::vec3 d = sik::to_glm(h) * glm::vec3(0.0f, -1.0f, 0.0f);
            set.directions.push_back(SikVec3{d.x, d.y, d.z});
        }
        for (int w = 0; w < 2; ++w) {
            for (const SikQuat &h : set.humeri) set.rig_inputs[w].push_back(SikRigInput{identity, h, identity, weights[w]});
        }
        set.single_run = race.add(
            [&] {
                for (size_t i = 0; i < arm_count; ++i) sik_solver_evaluate_arm(solver.get(), set.humeri[i], &arm[i]);
            },
            arm_count);
        set.batch_run = race.add(
            [&] { sik::check(sik_solver_evaluate_arm_batch(solver.get(), set.humeri.data(), arm_count, arm_batch.data())); },
            arm_count);
        for (int w = 0; w < 2; ++w) {
            set.rig_run[w] = race.add(
                [&, w] {
                    for (size_t i = 0; i < arm_count; ++i) sik_rig_evaluate(rig.get(), &set.rig_inputs[w][i], &rig_out[i]);
                },
                arm_count);
        }
        set.rig_batch_run = race.add(
            [&] { rig.evaluate_batch(set.rig_inputs[0].data(), arm_count, rig_batch.data()); }, arm_count);
        set.direction_run = race.add(
            [&] {
                for (size_t i = 0; i < arm_count; ++i)
                    sik_solver_evaluate_direction(solver.get(), set.directions[i], &arm[i]);
            },
            arm_count);
        set.direction_batch_run = race.add(
            [&] {
                sik::check(sik_solver_evaluate_direction_batch(solver.get(), set.directions.data(), arm_count,
                                                               arm_batch.data()));
            },
            arm_count);
    }
    race.run(repeats);
    for (ArmSet &set : sets) {
        sik::check(sik_solver_evaluate_arm_batch(solver.get(), set.humeri.data(), arm_count, arm_batch.data()));
        rig.evaluate_batch(set.rig_inputs[0].data(), arm_count, rig_batch.data());
        for (size_t i = 0; i < arm_count; ++i) {
            sik::check(sik_solver_evaluate_arm(solver.get(), set.humeri[i], &arm[i]));
            const sik::GlmPose a = sik::to_glm(arm[i]);
            set.worst_chain = std::max(set.worst_chain, angle_between(a.humerus_in_thorax(), sik::to_glm(set.humeri[i])));
            set.batch_identical = set.batch_identical && std::memcmp(&arm[i], &arm_batch[i], sizeof arm[i]) == 0;
            // Thorax identity, no scapula bone: the upper arm's model rotation
            // is clavicle_local * upper_arm_local.
            const SikRigOutput o = rig.evaluate(set.rig_inputs[0][i]);
            set.worst_rig_arm = std::max(
                set.worst_rig_arm, angle_between(sik::to_glm(o.clavicle_local) * sik::to_glm(o.upper_arm_local),
                                                 sik::to_glm(set.humeri[i])));
            set.batch_identical = set.batch_identical && std::memcmp(&o, &rig_batch[i], sizeof o) == 0;
        }
        sik::check(sik_solver_evaluate_direction_batch(solver.get(), set.directions.data(), arm_count, arm_batch.data()));
        for (size_t i = 0; i < arm_count; ++i) {
            sik::check(sik_solver_evaluate_direction(solver.get(), set.directions[i], &arm[i]));
            set.batch_identical = set.batch_identical && std::memcmp(&arm[i], &arm_batch[i], sizeof arm[i]) == 0;
        }
    }
    const double peer_ns = race.best_ns(peer_run), single_ns = race.best_ns(single_run),
                 batch_ns = race.best_ns(batch_run);

    // Same method, same data: the peer and the library agree.
    float worst = 0.0f, worst_batch = 0.0f, worst_arm = 0.0f;
    for (size_t i = 0; i < count; ++i) {
        const sik::GlmPose library = sik::to_glm(single[i]);
        const glm::quat mine[3] = {library.sc, library.ac, library.gh};
        for (int j = 0; j < 3; ++j) worst = std::max(worst, angle_between(mine[j], peer[i][j]));
        worst_batch = std::max(worst_batch, std::memcmp(&single[i], &batch[i], sizeof batch[i]) == 0 ? 0.0f : 1.0f);
    }
    float worst_rig_arm = 0.0f;
    for (const ArmSet &set : sets) {
        worst_arm = std::max(worst_arm, set.worst_chain);
        worst_rig_arm = std::max(worst_rig_arm, set.worst_rig_arm);
        if (!set.batch_identical) worst_batch = 1.0f;
    }
    sink = worst;

    std::printf("paper mode, seed squad, %zu random inputs in the table, best of %d rounds:\n", count, repeats);
    std::printf("  %-40s %9.1f ns/evaluation\n", "GLM peer (glm::squad, glm::intermediate)", peer_ns);
    std::printf("  %-40s %9.1f ns/evaluation   %6.1fx faster than the peer\n", "sik_solver_evaluate", single_ns,
                peer_ns / single_ns);
    std::printf("  %-40s %9.1f ns/evaluation   %6.1fx faster than the peer\n", "sik_solver_evaluate_batch", batch_ns,
                peer_ns / batch_ns);
    std::printf("arm mode, %zu humeri per set, best of %d rounds (single calls: ratio to sik_solver_evaluate, "
                "batches: to sik_solver_evaluate_batch, in this run):\n",
                arm_count, repeats);
    for (const ArmSet &set : sets) {
        const double arm_single = race.best_ns(set.single_run), arm_batch_ns = race.best_ns(set.batch_run);
        std::printf("  %-24s single %7.1f ns (%4.2fx paper)   batch %7.1f ns (%4.2fx paper batch)\n", set.name,
                    arm_single, arm_single / single_ns, arm_batch_ns, arm_batch_ns / batch_ns);
    }
    std::printf("rig mode, same humeri, best of %d rounds (ratio to sik_solver_evaluate_arm on the set in this run):\n",
                repeats);
    for (const ArmSet &set : sets) {
        const double arm_single = race.best_ns(set.single_run);
        const double w1 = race.best_ns(set.rig_run[0]), half = race.best_ns(set.rig_run[1]),
                     batch1 = race.best_ns(set.rig_batch_run);
        std::printf("  %-24s weight 1 %7.1f ns (%4.2fx arm)   weight 0.5 %7.1f ns (%4.2fx arm)   batch %7.1f ns (%4.2fx arm)\n",
                    set.name, w1, w1 / arm_single, half, half / arm_single, batch1, batch1 / race.best_ns(set.batch_run));
    }
    std::printf("direction calls, the same humeri's directions, best of %d rounds (ratios as for arm mode):\n",
                repeats);
    for (const ArmSet &set : sets) {
        const double single = race.best_ns(set.direction_run), batch1 = race.best_ns(set.direction_batch_run);
        std::printf("  %-24s single %7.1f ns (%4.2fx paper)   batch %7.1f ns (%4.2fx paper batch)\n", set.name, single,
                    single / single_ns, batch1, batch1 / batch_ns);
    }
    std::printf("agreement: library vs GLM peer <= %.2e rad (limit 1e-4); batches identical to single calls: %s; "
                "arm chain vs input <= %.2e rad; rig upper arm vs input <= %.2e rad\n",
                worst, worst_batch == 0.0f ? "yes" : "NO", worst_arm, worst_rig_arm);
    const bool ok = worst <= 1e-4f && worst_batch == 0.0f && worst_arm <= 1e-6f && worst_rig_arm <= 1e-5f;
    std::printf("glm_peer: %s\n", ok ? "agreement holds" : "DISAGREEMENT");
    return ok ? 0 : 1;
}
