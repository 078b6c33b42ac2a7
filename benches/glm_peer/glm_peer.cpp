// SPDX-License-Identifier: MIT OR Apache-2.0
// The peer: what an engine programmer would write without shoulder-ik — paper
// mode straight from the seed paper with GLM's own glm::squad,
// glm::intermediate and glm::mix on the same table — measured in the same run
// as the library's single and batch calls through the C ABI, on the same
// random inputs. Prints ns per evaluation and the ratios, and fails when the
// peer and the library disagree by more than 1e-4 rad (same method, same data).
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

template <typename F>
double best_ns_per_item(F &&run, size_t items, int repeats) {
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        run();
        const auto stop = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::nano>(stop - start).count() / items);
    }
    return best;
}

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

    const double peer_ns = best_ns_per_item(
        [&] {
            for (size_t i = 0; i < count; ++i) peer[i] = peer_evaluate(table, elevations[i], planes[i]);
        },
        count, repeats);
    const double single_ns = best_ns_per_item(
        [&] {
            for (size_t i = 0; i < count; ++i) sik_solver_evaluate(solver.get(), elevations[i], planes[i], &single[i]);
        },
        count, repeats);
    const double batch_ns = best_ns_per_item(
        [&] { sik::check(sik_solver_evaluate_batch(solver.get(), elevations.data(), planes.data(), count, batch.data())); },
        count, repeats);
    for (size_t i = 0; i < count; ++i) {
        const sik::GlmPose pose = sik::to_glm(single[i]);
        humeri[i] = sik::from_glm(pose.humerus_in_thorax());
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
    struct ArmSet {
        const char *name;
        std::vector<SikQuat> humeri;
        double single_ns = 0.0, batch_ns = 0.0;
        float worst_chain = 0.0f;
        bool batch_identical = true;
    };
    std::vector<ArmSet> sets;
    sets.push_back({"data chain", std::vector<SikQuat>(humeri.begin(), humeri.begin() + arm_count)});
    {
        std::vector<SikQuat> random_humeri(arm_count);
        for (auto &q : random_humeri) {
            q = sik::from_glm(glm::normalize(glm::quat(gaussian(random), gaussian(random), gaussian(random), gaussian(random))));
        }
        sets.push_back({"uniformly random", random_humeri});
    }
    sets.push_back({"hanging (5-25 deg)", band(5.0f, 25.0f)});
    sets.push_back({"overhead (125-175 deg)", band(125.0f, 175.0f)});
    std::vector<SikShoulderPose> arm(arm_count), arm_batch(arm_count);
    for (ArmSet &set : sets) {
        set.single_ns = best_ns_per_item(
            [&] {
                for (size_t i = 0; i < arm_count; ++i) sik_solver_evaluate_arm(solver.get(), set.humeri[i], &arm[i]);
            },
            arm_count, repeats);
        set.batch_ns = best_ns_per_item(
            [&] { sik::check(sik_solver_evaluate_arm_batch(solver.get(), set.humeri.data(), arm_count, arm_batch.data())); },
            arm_count, repeats);
        for (size_t i = 0; i < arm_count; ++i) {
            const sik::GlmPose a = sik::to_glm(arm[i]);
            set.worst_chain = std::max(set.worst_chain, angle_between(a.humerus_in_thorax(), sik::to_glm(set.humeri[i])));
            set.batch_identical = set.batch_identical && std::memcmp(&arm[i], &arm_batch[i], sizeof arm[i]) == 0;
        }
    }

    // Same method, same data: the peer and the library agree.
    float worst = 0.0f, worst_batch = 0.0f, worst_arm = 0.0f;
    for (size_t i = 0; i < count; ++i) {
        const sik::GlmPose library = sik::to_glm(single[i]);
        const glm::quat mine[3] = {library.sc, library.ac, library.gh};
        for (int j = 0; j < 3; ++j) worst = std::max(worst, angle_between(mine[j], peer[i][j]));
        worst_batch = std::max(worst_batch, std::memcmp(&single[i], &batch[i], sizeof batch[i]) == 0 ? 0.0f : 1.0f);
    }
    for (const ArmSet &set : sets) {
        worst_arm = std::max(worst_arm, set.worst_chain);
        if (!set.batch_identical) worst_batch = 1.0f;
    }
    sink = worst;

    std::printf("paper mode, seed squad, %zu random inputs in the table, best of %d runs:\n", count, repeats);
    std::printf("  %-40s %9.1f ns/evaluation\n", "GLM peer (glm::squad, glm::intermediate)", peer_ns);
    std::printf("  %-40s %9.1f ns/evaluation   %6.1fx faster than the peer\n", "sik_solver_evaluate", single_ns,
                peer_ns / single_ns);
    std::printf("  %-40s %9.1f ns/evaluation   %6.1fx faster than the peer\n", "sik_solver_evaluate_batch", batch_ns,
                peer_ns / batch_ns);
    std::printf("arm mode, %zu humeri per set, best of %d runs (ratio to sik_solver_evaluate in this run):\n",
                arm_count, repeats);
    for (const ArmSet &set : sets) {
        std::printf("  %-24s single %7.1f ns (%4.2fx paper)   batch %7.1f ns (%4.2fx paper)\n", set.name,
                    set.single_ns, set.single_ns / single_ns, set.batch_ns, set.batch_ns / single_ns);
    }
    std::printf("agreement: library vs GLM peer <= %.2e rad (limit 1e-4); batches identical to single calls: %s; "
                "arm chain vs input <= %.2e rad\n",
                worst, worst_batch == 0.0f ? "yes" : "NO", worst_arm);
    const bool ok = worst <= 1e-4f && worst_batch == 0.0f && worst_arm <= 1e-6f;
    std::printf("glm_peer: %s\n", ok ? "agreement holds" : "DISAGREEMENT");
    return ok ? 0 : 1;
}
