/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* Linked against the static library (or through pkg-config): the same golden
 * pose as the shared library, with only the libraries the package declares. */
#include "check.h"

int main(void) {
    SikSolver *solver = NULL;
    SikShoulderPose pose;
    CHECK_STATUS(sik_solver_new(NULL, &solver), SIK_OK);
    CHECK_STATUS(sik_solver_evaluate(solver, 90.0f, 40.0f, &pose), SIK_OK);
    /* docs/conventions.md reference GH at scapular 90 deg: (-0.3938, -0.3938, 0.2582, 0.7894). */
    CHECK(fabs(pose.gh.x + 0.3938) <= 1e-4 && fabs(pose.gh.y + 0.3938) <= 1e-4);
    CHECK(fabs(pose.gh.z - 0.2582) <= 1e-4 && fabs(pose.gh.w - 0.7894) <= 1e-4);
    sik_solver_free(solver);
    return check_report("link");
}
