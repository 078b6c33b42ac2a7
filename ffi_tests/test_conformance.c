/* Conformance: this test reads the shipped table itself (a small C parser,
 * independent of the library), converts every node with the conventions of
 * CONVENTIONS.md in double precision, and checks that the library reproduces
 * all 57 nodes of every joint to 1e-5 rad with every interpolation and on
 * both sides, and the golden values at the scapular plane, 90 deg.
 *
 * Usage: test_conformance PATH/TO/data/ludewig2009.csv */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define MAX_ROWS 256
#define MAX_COLUMNS 32
#define MAX_LINE 1024

typedef struct Joint {
    char axes[3];            /* e.g. 'Y', 'X', 'Z' */
    int columns[3];          /* field index of each angle */
    char names[3][64];
} Joint;

typedef struct Table {
    Joint joints[3];         /* SC, AC, GH */
    int plane_column, elevation_column;
    int rows;
    double values[MAX_ROWS][MAX_COLUMNS];
} Table;

static int split(char *line, char **fields, int max_fields) {
    int count = 0;
    char *cursor = line;
    while (count < max_fields) {
        char *comma = strchr(cursor, ',');
        fields[count++] = cursor;
        if (comma == NULL) break;
        *comma = '\0';
        cursor = comma + 1;
    }
    return count;
}

static int joint_index(const char *name) {
    if (strcmp(name, "SC") == 0) return 0;
    if (strcmp(name, "AC") == 0) return 1;
    if (strcmp(name, "GH") == 0) return 2;
    return -1;
}

/* Returns 0 on success. Only what the shipped file uses is supported: degrees,
 * sequences written A-B'-C''. */
static int read_table(const char *path, Table *table) {
    FILE *file = fopen(path, "r");
    char line[MAX_LINE];
    char *fields[MAX_COLUMNS];
    int have_columns = 0;
    memset(table, 0, sizeof *table);
    if (file == NULL) {
        fprintf(stderr, "cannot open %s\n", path);
        return 1;
    }
    while (fgets(line, sizeof line, file) != NULL) {
        int count, i, j;
        line[strcspn(line, "\r\n")] = '\0';
        if (line[0] == '\0' || line[0] == '#') continue;
        count = split(line, fields, MAX_COLUMNS);
        if (strcmp(fields[0], "shoulder-ik-table") == 0) {
            if (count != 2 || strcmp(fields[1], "1") != 0) return 2;
        } else if (strcmp(fields[0], "unit") == 0) {
            if (strcmp(fields[1], "deg") != 0) return 3;
        } else if (strcmp(fields[0], "joint") == 0) {
            int index = joint_index(fields[1]);
            if (count != 6 || index < 0 || strlen(fields[2]) != 8) return 4;
            table->joints[index].axes[0] = fields[2][0];
            table->joints[index].axes[1] = fields[2][2];
            table->joints[index].axes[2] = fields[2][5];
            for (i = 0; i < 3; ++i) {
                size_t length = strlen(fields[3 + i]);
                if (length >= sizeof table->joints[index].names[i]) return 4;
                memcpy(table->joints[index].names[i], fields[3 + i], length + 1);
            }
        } else if (strcmp(fields[0], "columns") == 0) {
            for (i = 1; i < count; ++i) {
                if (strcmp(fields[i], "plane_deg") == 0) table->plane_column = i - 1;
                if (strcmp(fields[i], "elevation_deg") == 0) table->elevation_column = i - 1;
                for (j = 0; j < 3; ++j) {
                    int k;
                    for (k = 0; k < 3; ++k) {
                        if (strcmp(fields[i], table->joints[j].names[k]) == 0) {
                            table->joints[j].columns[k] = i - 1;
                        }
                    }
                }
            }
            have_columns = 1;
        } else {
            if (!have_columns || table->rows >= MAX_ROWS) return 5;
            for (i = 0; i < count; ++i) {
                char *end = NULL;
                table->values[table->rows][i] = strtod(fields[i], &end);
                if (end == fields[i]) return 6;
            }
            table->rows++;
        }
    }
    fclose(file);
    return have_columns ? 0 : 7;
}

static const double pi = 3.14159265358979323846;

static Quatd node_rotation(const Table *table, int row, int joint) {
    const Joint *j = &table->joints[joint];
    Quatd q = quatd_axis(j->axes[0], table->values[row][j->columns[0]] * pi / 180.0);
    q = quatd_mul(q, quatd_axis(j->axes[1], table->values[row][j->columns[1]] * pi / 180.0));
    return quatd_mul(q, quatd_axis(j->axes[2], table->values[row][j->columns[2]] * pi / 180.0));
}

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
    /* CONVENTIONS.md, golden values at scapular 90 deg. */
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
