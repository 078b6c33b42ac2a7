/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Tables from memory: valid custom tables work (2 planes, uneven spacing,
 * buffers without NUL terminator); malformed ones give SIK_ERROR_INVALID_TABLE
 * and a message naming the line, and leave the output untouched. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define HEADER                                                                     \
    "shoulder-ik-table,1\n"                                                        \
    "unit,deg\n"                                                                   \
    "joint,SC,Y-X'-Z'',sc1,sc2,sc3\n"                                              \
    "joint,AC,Y-X'-Z'',ac1,ac2,ac3\n"                                              \
    "joint,GH,X-Z'-Y'',gh1,gh2,gh3\n"                                              \
    "columns,plane_deg,elevation_deg,sc1,sc2,sc3,ac1,ac2,ac3,gh1,gh2,gh3\n"

/* 2 planes (10, 80) x 4 uneven elevations (20, 45, 60, 100). Lines 7-10, 11-14. */
#define ROWS                                                                       \
    "10,20,-20,-5,1,55,-3,1,-10,-5,-40\n"                                          \
    "10,45,-24,-8,4,57,-7,3,-30,-10,-45\n"                                         \
    "10,60,-27,-10,8,59,-10,4,-42,-12,-48\n"                                       \
    "10,100,-33,-14,14,62,-16,7,-70,-15,-55\n"                                     \
    "80,20,-18,-6,0,50,-4,-2,-6,20,-30\n"                                          \
    "80,45,-21,-9,2,52,-8,-1,-20,35,-33\n"                                         \
    "80,60,-23,-11,5,54,-11,0,-30,45,-36\n"                                        \
    "80,100,-28,-15,12,58,-18,2,-60,70,-42\n"

static const char valid_table[] = HEADER ROWS;

static const double pi = 3.14159265358979323846;

static void test_valid_table(void) {
    SikSolver *solver = NULL;
    SikOptions options = sik_options_default();
    SikShoulderPose pose;
    options.interpolation = SIK_INTERPOLATION_C1_SQUAD;
    options.out_of_range = SIK_OUT_OF_RANGE_REJECT;
    CHECK_STATUS(sik_solver_new_from_table(valid_table, sizeof valid_table - 1, &options, &solver), SIK_OK);
    CHECK(solver != NULL);
    /* A node: plane 80, elevation 60: SC (-23, -11, 5) in Y-X'-Z''. */
    CHECK_STATUS(sik_solver_evaluate(solver, 60.0f, 80.0f, &pose), SIK_OK);
    {
        Quatd sc = quatd_mul(quatd_mul(quatd_axis('Y', -23 * pi / 180), quatd_axis('X', -11 * pi / 180)),
                             quatd_axis('Z', 5 * pi / 180));
        Quatd gh = quatd_mul(quatd_mul(quatd_axis('X', -30 * pi / 180), quatd_axis('Z', 45 * pi / 180)),
                             quatd_axis('Y', -36 * pi / 180));
        CHECK(quatd_angle_between(quatd_from_sik(pose.sc), sc) <= 1e-5);
        CHECK(quatd_angle_between(quatd_from_sik(pose.gh), gh) <= 1e-5);
    }
    /* Between the knots, and the custom range. */
    CHECK_STATUS(sik_solver_evaluate(solver, 33.0f, 50.0f, &pose), SIK_OK);
    CHECK(quat_is_unit(pose.sc) && quat_is_unit(pose.ac) && quat_is_unit(pose.gh));
    CHECK_STATUS(sik_solver_evaluate(solver, 100.0f, 10.0f, &pose), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate(solver, 19.0f, 40.0f, &pose), SIK_ERROR_OUT_OF_RANGE);
    CHECK_STATUS(sik_solver_evaluate(solver, 50.0f, 85.0f, &pose), SIK_ERROR_OUT_OF_RANGE);
    sik_solver_free(solver);
}

static void test_buffer_without_terminator(void) {
    /* The text is read by length: a copy without NUL works, and a length that
     * stops early reads only the prefix (here: the second plane loses a row). */
    size_t length = sizeof valid_table - 1;
    char *copy = (char *)malloc(length);
    SikSolver *solver = NULL;
    const char *last_row = strstr(valid_table, "80,100,");
    CHECK(copy != NULL && last_row != NULL);
    if (copy == NULL || last_row == NULL) return;
    memcpy(copy, valid_table, length);
    CHECK_STATUS(sik_solver_new_from_table(copy, length, NULL, &solver), SIK_OK);
    sik_solver_free(solver);
    solver = NULL;
    CHECK_STATUS(sik_solver_new_from_table(copy, (size_t)(last_row - valid_table), NULL, &solver),
                 SIK_ERROR_INVALID_TABLE);
    CHECK(strstr(sik_last_error_message(), "plane 80 has 3 elevation rows") != NULL);
    CHECK(solver == NULL);
    free(copy);
}

typedef struct Malformed {
    const char *name;
    const char *text;
    const char *message; /* must appear in the message */
} Malformed;

static const Malformed malformed[] = {
    {"empty", "", "line 1: the table is empty"},
    {"header only", HEADER, "line 6: the table has a header but no data rows"},
    {"not a table", "plane,elevation\n0,30\n", "line 1, column 1"},
    {"missing column",
     "shoulder-ik-table,1\nunit,deg\njoint,SC,Y-X'-Z'',sc1,sc2,sc3\njoint,AC,Y-X'-Z'',ac1,ac2,ac3\n"
     "joint,GH,X-Z'-Y'',gh1,gh2,gh3\ncolumns,plane_deg,elevation_deg,sc1,sc2,sc3,ac1,ac2,ac3,gh1,gh2\n" ROWS,
     "line 6: column `gh3` is missing"},
    {"ragged row", HEADER "10,20,-20,-5,1,55,-3,1,-10,-5\n", "line 7: expected 11 fields, found 10"},
    {"duplicate knot", HEADER "10,20,-20,-5,1,55,-3,1,-10,-5,-40\n10,20,-20,-5,1,55,-3,1,-10,-5,-40\n",
     "line 8, column 2: knot 20 appears twice"},
    {"descending knots", HEADER "10,45,-20,-5,1,55,-3,1,-10,-5,-40\n10,20,-20,-5,1,55,-3,1,-10,-5,-40\n",
     "line 8, column 2: knot 20 follows 45"},
    {"NaN", HEADER "10,20,-20,-5,1,55,NaN,1,-10,-5,-40\n", "line 7, column 7: `NaN` is not a finite number"},
    {"text in a number", HEADER "10,20,-20,-5,1,55,x3,1,-10,-5,-40\n", "line 7, column 7: `x3` is not a number"},
    {"missing plane rows", HEADER "10,20,-20,-5,1,55,-3,1,-10,-5,-40\n10,45,-24,-8,4,57,-7,3,-30,-10,-45\n"
                           "80,20,-18,-6,0,50,-4,-2,-6,20,-30\n",
     "line 9: plane 80 has 1 elevation rows, the first plane has 2"},
    {"one plane", HEADER "10,20,-20,-5,1,55,-3,1,-10,-5,-40\n10,45,-24,-8,4,57,-7,3,-30,-10,-45\n",
     "at least 2 are needed"},
    {"bad sequence",
     "shoulder-ik-table,1\nunit,deg\njoint,SC,YXZ,sc1,sc2,sc3\n", "line 3, column 3: `YXZ` is not an intrinsic"},
    {"unknown unit", "shoulder-ik-table,1\nunit,gon\n", "line 2, column 2: unknown unit `gon`"},
    {"future version", "shoulder-ik-table,7\n", "format version `7` is not supported"},
    {"invalid UTF-8", "shoulder-ik-table,1\n\xff\xfe\n", "line 2: the text is not valid UTF-8"},
};

static void test_malformed_tables(void) {
    size_t i;
    size_t count = sizeof malformed / sizeof malformed[0];
    CHECK(count >= 10);
    for (i = 0; i < count; ++i) {
        SikSolver *const untouched = (SikSolver *)(uintptr_t)0x4321;
        SikSolver *solver = untouched;
        SikStatus status = sik_solver_new_from_table(malformed[i].text, strlen(malformed[i].text), NULL, &solver);
        const char *message = sik_last_error_message();
        CHECK(status == SIK_ERROR_INVALID_TABLE);
        CHECK(solver == untouched);
        if (strstr(message, malformed[i].message) == NULL) {
            ++check_failures;
            fprintf(stderr, "%s: message `%s` lacks `%s`\n", malformed[i].name, message, malformed[i].message);
        }
        ++check_count;
    }
    printf("tables: %u malformed tables rejected\n", (unsigned)count);
}

int main(void) {
    test_valid_table();
    test_buffer_without_terminator();
    test_malformed_tables();
    return check_report("tables");
}
