/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Arm mode through the C API: the arm ends exactly where asked, the girdle is
 * the data's at each node, the girdle is continuous over the whole sphere,
 * inputs are normalised or rejected, the left side mirrors, reject refuses
 * directions outside the data, and the C1 squad gives a C1 girdle.
 *
 * Usage: test_arm PATH/TO/data/ludewig2009.csv */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "table_reader.h"

static const double deg = 3.14159265358979323846 / 180.0;

/* The humerus axis (GH to elbow) of an orientation: q * (0, -1, 0). */
static void humerus_axis(Quatd q, double axis[3]) {
    Quatd v = {0.0, -1.0, 0.0, 0.0};
    Quatd r = quatd_mul(quatd_mul(q, v), quatd_conjugate(q));
    axis[0] = r.x;
    axis[1] = r.y;
    axis[2] = r.z;
}

static double angle_between_vectors(const double a[3], const double b[3]) {
    double cx = a[1] * b[2] - a[2] * b[1], cy = a[2] * b[0] - a[0] * b[2], cz = a[0] * b[1] - a[1] * b[0];
    return atan2(sqrt(cx * cx + cy * cy + cz * cz), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

/* Fibonacci sphere direction i of n. */
static void sphere_direction(int i, int n, double d[3]) {
    double y = 1.0 - 2.0 * (i + 0.5) / n;
    double r = sqrt(1.0 - y * y);
    double a = 2.39996322972865332 * i;
    d[0] = r * cos(a);
    d[1] = y;
    d[2] = r * sin(a);
}

static SikVec3 vec3(double x, double y, double z) {
    SikVec3 v;
    v.x = (float)x;
    v.y = (float)y;
    v.z = (float)z;
    return v;
}

/* An orientation: swing from (0,-1,0) to d (axis-angle), then a twist about y. */
static Quatd orientation(const double d[3], double twist) {
    double down[3] = {0.0, -1.0, 0.0};
    double axis[3] = {down[1] * d[2] - down[2] * d[1], down[2] * d[0] - down[0] * d[2], down[0] * d[1] - down[1] * d[0]};
    double length = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    double angle = angle_between_vectors(down, d);
    Quatd swing = {0.0, 0.0, 0.0, 1.0};
    if (length > 1e-12) {
        swing.x = axis[0] / length * sin(angle / 2);
        swing.y = axis[1] / length * sin(angle / 2);
        swing.z = axis[2] / length * sin(angle / 2);
        swing.w = cos(angle / 2);
    } else if (d[1] > 0.0) {
        swing.x = 1.0;
        swing.w = 0.0;
    }
    return quatd_mul(swing, quatd_axis('Y', twist));
}

static void test_exact_arm(void) {
    uint32_t interpolation;
    double worst_arm = 0.0, worst_direction = 0.0;
    for (interpolation = 0; interpolation <= 2; ++interpolation) {
        SikSolver *solver = make_solver(interpolation, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
        int i;
        for (i = 0; i < 600; ++i) {
            double d[3], axis[3];
            SikShoulderPose pose;
            Quatd h;
            sphere_direction(i, 600, d);
            h = orientation(d, sin(i * 2.399) * 3.0);
            CHECK_STATUS(sik_solver_evaluate_arm(solver, quatd_to_sik(h), &pose), SIK_OK);
            {
                double error = quatd_angle_between(pose_chain(&pose), quatd_from_sik(quatd_to_sik(h)));
                CHECK(error <= 2e-5);
                if (error > worst_arm) worst_arm = error;
            }
            CHECK_STATUS(sik_solver_evaluate_direction(solver, vec3(d[0], d[1], d[2]), &pose), SIK_OK);
            humerus_axis(pose_chain(&pose), axis);
            {
                double error = angle_between_vectors(axis, d);
                CHECK(error <= 2e-5);
                if (error > worst_direction) worst_direction = error;
            }
        }
        sik_solver_free(solver);
    }
    printf("arm: 1800 arms, chain error <= %.1e rad, axis error <= %.1e rad\n", worst_arm, worst_direction);
}

static void test_nodes(const Table *table) {
    uint32_t interpolation;
    double worst = 0.0;
    for (interpolation = 0; interpolation <= 2; ++interpolation) {
        SikSolver *solver = make_solver(interpolation, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_REJECT);
        int row;
        for (row = 0; row < table->rows; ++row) {
            Quatd sc = node_rotation(table, row, 0), ac = node_rotation(table, row, 1);
            Quatd h = quatd_mul(quatd_mul(sc, ac), node_rotation(table, row, 2));
            SikShoulderPose pose;
            double e_sc, e_ac;
            CHECK_STATUS(sik_solver_evaluate_arm(solver, quatd_to_sik(h), &pose), SIK_OK);
            e_sc = quatd_angle_between(quatd_from_sik(pose.sc), sc) / deg;
            e_ac = quatd_angle_between(quatd_from_sik(pose.ac), ac) / deg;
            CHECK(e_sc <= 0.05 && e_ac <= 0.05);
            if (e_sc > worst) worst = e_sc;
            if (e_ac > worst) worst = e_ac;
        }
        sik_solver_free(solver);
    }
    CHECK(table->rows == 57);
    printf("arm: 57 node chains x 3 interpolations, girdle within %.1e deg of the node\n", worst);
}

static void test_whole_sphere(void) {
    SikSolver *solver = make_solver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    const int n = 4000;
    const double step = 0.1 * deg;
    double worst = 0.0;
    int i;
    for (i = 0; i < n + 2; ++i) {
        double d[3], e[3], u[3], helper[3] = {1.0, 0.0, 0.0}, length;
        SikShoulderPose a, b;
        if (i < n) {
            sphere_direction(i, n, d);
        } else { /* both poles */
            d[0] = 0.0;
            d[1] = i == n ? 1.0 : -1.0;
            d[2] = 0.0;
        }
        /* A neighbour 0.1 deg away: e = d cos(step) + u sin(step), u perpendicular to d. */
        if (fabs(d[0]) > 0.9) {
            helper[0] = 0.0;
            helper[2] = 1.0;
        }
        u[0] = d[1] * helper[2] - d[2] * helper[1];
        u[1] = d[2] * helper[0] - d[0] * helper[2];
        u[2] = d[0] * helper[1] - d[1] * helper[0];
        length = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        e[0] = d[0] * cos(step) + u[0] / length * sin(step);
        e[1] = d[1] * cos(step) + u[1] / length * sin(step);
        e[2] = d[2] * cos(step) + u[2] / length * sin(step);
        CHECK_STATUS(sik_solver_evaluate_direction(solver, vec3(d[0], d[1], d[2]), &a), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate_direction(solver, vec3(e[0], e[1], e[2]), &b), SIK_OK);
        CHECK(quat_is_unit(a.sc) && quat_is_unit(a.ac) && quat_is_unit(a.gh));
        {
            double gap_sc = quatd_angle_between(quatd_from_sik(a.sc), quatd_from_sik(b.sc)) / deg;
            double gap_ac = quatd_angle_between(quatd_from_sik(a.ac), quatd_from_sik(b.ac)) / deg;
            CHECK(gap_sc <= 0.3 && gap_ac <= 0.3);
            if (gap_sc > worst) worst = gap_sc;
            if (gap_ac > worst) worst = gap_ac;
        }
    }
    sik_solver_free(solver);
    printf("arm: %d direction pairs 0.1 deg apart, largest girdle change %.4f deg\n", n + 2, worst);
}

static void test_inputs(void) {
    SikSolver *solver = make_solver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    double d[3] = {0.3, -0.2, 0.9};
    Quatd h = orientation(d, 0.4);
    SikQuat q = quatd_to_sik(h), scaled = q, zero = {0.0f, 0.0f, 0.0f, 0.0f}, bad = q;
    SikShoulderPose reference, pose = sentinel_pose();
    const float non_finite[] = {NAN, INFINITY, -INFINITY};
    size_t i;
    CHECK_STATUS(sik_solver_evaluate_arm(solver, q, &reference), SIK_OK);
    scaled.x *= 1000.0f;
    scaled.y *= 1000.0f;
    scaled.z *= 1000.0f;
    scaled.w *= 1000.0f;
    CHECK_STATUS(sik_solver_evaluate_arm(solver, scaled, &pose), SIK_OK);
    CHECK(quatd_angle_between(quatd_from_sik(pose.gh), quatd_from_sik(reference.gh)) < 1e-5);
    pose = sentinel_pose();
    CHECK_STATUS(sik_solver_evaluate_arm(solver, zero, &pose), SIK_ERROR_ZERO_LENGTH);
    CHECK(pose_is_sentinel(&pose));
    CHECK_STATUS(sik_solver_evaluate_direction(solver, vec3(0, 0, 0), &pose), SIK_ERROR_ZERO_LENGTH);
    CHECK(pose_is_sentinel(&pose));
    for (i = 0; i < 3; ++i) {
        bad = q;
        bad.y = non_finite[i];
        CHECK_STATUS(sik_solver_evaluate_arm(solver, bad, &pose), SIK_ERROR_NOT_FINITE);
        CHECK(pose_is_sentinel(&pose));
        CHECK_STATUS(sik_solver_evaluate_direction(solver, vec3(0, non_finite[i], 1), &pose), SIK_ERROR_NOT_FINITE);
        CHECK(pose_is_sentinel(&pose));
    }
    /* Tiny and huge directions are still directions. */
    CHECK_STATUS(sik_solver_evaluate_direction(solver, vec3(1e-30, -1e-30, 0), &pose), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate_direction(solver, vec3(3e38, 3e38, 3e38), &pose), SIK_OK);
    /* NULL pointers. */
    CHECK_STATUS(sik_solver_evaluate_arm(NULL, q, &pose), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_arm(solver, q, NULL), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_direction(NULL, vec3(1, 0, 0), &pose), SIK_ERROR_NULL_ARGUMENT);
    CHECK_STATUS(sik_solver_evaluate_direction(solver, vec3(1, 0, 0), NULL), SIK_ERROR_NULL_ARGUMENT);
    sik_solver_free(solver);
}

static void test_left_side(void) {
    SikSolver *right = make_solver(SIK_INTERPOLATION_C1_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    SikSolver *left = make_solver(SIK_INTERPOLATION_C1_SQUAD, SIK_SIDE_LEFT, SIK_OUT_OF_RANGE_CLAMP);
    int i;
    for (i = 0; i < 200; ++i) {
        double d[3];
        SikShoulderPose r, l;
        SikQuat q, mirrored;
        const SikQuat *rq = &r.sc, *lq = &l.sc;
        int j;
        sphere_direction(i, 200, d);
        q = quatd_to_sik(orientation(d, i * 0.1));
        mirrored = q;
        mirrored.x = -q.x;
        mirrored.y = -q.y;
        CHECK_STATUS(sik_solver_evaluate_arm(right, q, &r), SIK_OK);
        CHECK_STATUS(sik_solver_evaluate_arm(left, mirrored, &l), SIK_OK);
        for (j = 0; j < 3; ++j) {
            Quatd expected = quatd_from_sik(rq[j]);
            expected.x = -expected.x;
            expected.y = -expected.y;
            CHECK(quatd_angle_between(quatd_from_sik(lq[j]), expected) < 1e-5);
        }
    }
    sik_solver_free(right);
    sik_solver_free(left);
}

static void test_reject(void) {
    SikSolver *reject = make_solver(SIK_INTERPOLATION_SEED_SQUAD, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_REJECT);
    SikShoulderPose pose = sentinel_pose();
    /* Straight down, straight up, across the body, behind the back: outside the data. */
    CHECK_STATUS(sik_solver_evaluate_direction(reject, vec3(0, -1, 0), &pose), SIK_ERROR_OUT_OF_RANGE);
    CHECK_STATUS(sik_solver_evaluate_direction(reject, vec3(0, 1, 0), &pose), SIK_ERROR_OUT_OF_RANGE);
    CHECK_STATUS(sik_solver_evaluate_direction(reject, vec3(0.7, 0, -0.7), &pose), SIK_ERROR_OUT_OF_RANGE);
    CHECK_STATUS(sik_solver_evaluate_direction(reject, vec3(-0.7, 0, 0.7), &pose), SIK_ERROR_OUT_OF_RANGE);
    CHECK(pose_is_sentinel(&pose));
    /* Scapular plane, arm horizontal: inside. */
    CHECK_STATUS(sik_solver_evaluate_direction(reject, vec3(sin(40 * deg), 0, cos(40 * deg)), &pose), SIK_OK);
    sik_solver_free(reject);
}

/* Largest change of the girdle's angular velocity between samples along a
 * sweep of the plane at horizontal elevation, across the scapular knot line. */
static double velocity_jump(uint32_t interpolation) {
    SikSolver *solver = make_solver(interpolation, SIK_SIDE_RIGHT, SIK_OUT_OF_RANGE_CLAMP);
    const double h = 0.02, spacing = 0.25;
    double previous[3] = {0, 0, 0}, worst = 0.0;
    int step;
    for (step = 0; step <= 160; ++step) {
        double plane = 15.0 + step * spacing, velocity[3];
        SikShoulderPose a, b;
        Quatd qa, qb, rel;
        double v, s;
        sik_solver_evaluate_direction(solver, vec3(sin((plane - h) * deg), -cos(77 * deg), cos((plane - h) * deg)), &a);
        sik_solver_evaluate_direction(solver, vec3(sin((plane + h) * deg), -cos(77 * deg), cos((plane + h) * deg)), &b);
        qa = quatd_mul(quatd_from_sik(a.sc), quatd_from_sik(a.ac));
        qb = quatd_mul(quatd_from_sik(b.sc), quatd_from_sik(b.ac));
        rel = quatd_mul(quatd_conjugate(qa), qb);
        if (rel.w < 0) {
            rel.x = -rel.x;
            rel.y = -rel.y;
            rel.z = -rel.z;
            rel.w = -rel.w;
        }
        v = sqrt(rel.x * rel.x + rel.y * rel.y + rel.z * rel.z);
        s = v > 0 ? 2.0 * atan2(v, rel.w) / v / (2.0 * h * deg) : 0.0;
        velocity[0] = rel.x * s;
        velocity[1] = rel.y * s;
        velocity[2] = rel.z * s;
        if (step > 0) {
            double dx = velocity[0] - previous[0], dy = velocity[1] - previous[1], dz = velocity[2] - previous[2];
            double jump = sqrt(dx * dx + dy * dy + dz * dz);
            if (jump > worst) worst = jump;
        }
        memcpy(previous, velocity, sizeof previous);
    }
    sik_solver_free(solver);
    return worst;
}

static void test_c1_girdle(void) {
    double c1 = velocity_jump(SIK_INTERPOLATION_C1_SQUAD);
    double slerp = velocity_jump(SIK_INTERPOLATION_SLERP);
    printf("arm: girdle velocity change between samples, C1 squad %.4f, slerp %.4f\n", c1, slerp);
    CHECK(c1 * 10.0 < slerp);
}

int main(int argc, char **argv) {
    static Table table;
    if (argc != 2) {
        fprintf(stderr, "usage: %s data/ludewig2009.csv\n", argv[0]);
        return 2;
    }
    CHECK(read_table(argv[1], &table) == 0);
    test_exact_arm();
    test_nodes(&table);
    test_whole_sphere();
    test_inputs();
    test_left_side();
    test_reject();
    test_c1_girdle();
    return check_report("arm");
}
