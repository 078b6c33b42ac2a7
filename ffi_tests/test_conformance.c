/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Conformance: this test reads the shipped table itself (a small C parser,
 * independent of the library), converts every node with the conventions of
 * docs/conventions.md in double precision, and checks that the library reproduces
 * all 57 nodes of every joint to 1e-5 rad with every interpolation and on
 * both sides, and the golden values at the scapular plane, 90 deg.
 *
 * Usage: test_conformance PATH/TO/data/ludewig2009.csv */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#include "table_reader.h"

static const SikQuat *pose_joint(const SikShoulderPose *pose, int joint) {
    return joint == 0 ? &pose->sc : joint == 1 ? &pose->ac : &pose->gh;
}

static void check_nodes(const Table *table) {
    uint32_t interpolation, side;
    double worst = 0.0;
    int nodes = 0;
    for (interpolation = 0; interpolation <= 2; ++interpolation) {
        for (side = 0; side <= 1; ++side) {
            SikOptions options = sik_options_default();
            SikSolver *solver = NULL;
            int row;
            options.interpolation = interpolation;
            options.side = side;
            CHECK_STATUS(sik_solver_new(&options, &solver), SIK_OK);
            for (row = 0; row < table->rows; ++row) {
                SikShoulderPose pose;
                int joint;
                CHECK_STATUS(sik_solver_evaluate(solver, (float)table->values[row][table->elevation_column],
                                                 (float)table->values[row][table->plane_column], &pose),
                             SIK_OK);
                for (joint = 0; joint < 3; ++joint) {
                    Quatd expected = node_rotation(table, row, joint);
                    double error;
                    if (side == 1) { /* the sagittal mirror: (x, y, z, w) -> (-x, -y, z, w) */
                        expected.x = -expected.x;
                        expected.y = -expected.y;
                    }
                    error = quatd_angle_between(quatd_from_sik(*pose_joint(&pose, joint)), expected);
                    CHECK(error <= 1e-5);
                    if (error > worst) worst = error;
                }
                ++nodes;
            }
            sik_solver_free(solver);
        }
    }
    CHECK(table->rows == 57);
    CHECK(nodes == 6 * 57);
    printf("conformance: %d node evaluations, worst error %.2e rad\n", nodes, worst);
}

static void check_golden(void) {
    /* docs/conventions.md, reference values at scapular 90 deg. */
    static const double golden[3][4] = {
        {-0.1646, -0.2536, 0.0891, 0.9490},
        {-0.0816, 0.5227, 0.1148, 0.8408},
        {-0.3938, -0.3938, 0.2582, 0.7894},
    };
    SikSolver *solver = NULL;
    SikShoulderPose pose;
    int joint;
    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate(solver, 90.0f, 40.0f, &pose), SIK_OK);
    for (joint = 0; joint < 3; ++joint) {
        SikQuat q = *pose_joint(&pose, joint);
        double sign = q.w < 0.0f ? -1.0 : 1.0;
        CHECK(fabs(sign * q.x - golden[joint][0]) <= 1e-4);
        CHECK(fabs(sign * q.y - golden[joint][1]) <= 1e-4);
        CHECK(fabs(sign * q.z - golden[joint][2]) <= 1e-4);
        CHECK(fabs(sign * q.w - golden[joint][3]) <= 1e-4);
    }
    sik_solver_free(solver);
}

int main(int argc, char **argv) {
    static Table table;
    int status;
    if (argc != 2) {
        fprintf(stderr, "usage: %s data/ludewig2009.csv\n", argv[0]);
        return 2;
    }
    status = read_table(argv[1], &table);
    CHECK(status == 0);
    if (status != 0) {
        fprintf(stderr, "could not parse %s (%d)\n", argv[1], status);
        return check_report("conformance");
    }
    check_nodes(&table);
    check_golden();
    return check_report("conformance");
}
