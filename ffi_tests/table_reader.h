/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* A small reader of the shoulder-ik table format for the C tests, written
 * independently of the library: degrees, sequences written A-B'-C''. */
#ifndef SIK_FFI_TABLE_READER_H
#define SIK_FFI_TABLE_READER_H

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

static inline int split(char *line, char **fields, int max_fields) {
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

static inline int joint_index(const char *name) {
    if (strcmp(name, "SC") == 0) return 0;
    if (strcmp(name, "AC") == 0) return 1;
    if (strcmp(name, "GH") == 0) return 2;
    return -1;
}

/* Returns 0 on success. Only what the shipped file uses is supported: degrees,
 * sequences written A-B'-C''. */
static inline int read_table(const char *path, Table *table) {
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

static const double table_pi = 3.14159265358979323846;

static inline Quatd node_rotation(const Table *table, int row, int joint) {
    const Joint *j = &table->joints[joint];
    Quatd q = quatd_axis(j->axes[0], table->values[row][j->columns[0]] * table_pi / 180.0);
    q = quatd_mul(q, quatd_axis(j->axes[1], table->values[row][j->columns[1]] * table_pi / 180.0));
    return quatd_mul(q, quatd_axis(j->axes[2], table->values[row][j->columns[2]] * table_pi / 180.0));
}

#endif
