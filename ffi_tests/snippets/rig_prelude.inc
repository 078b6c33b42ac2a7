/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* What the rig snippets take as given, at the start of main: solvers, and
 * the reference pose of a right-side skeleton in Unity axes (metres; x to
 * the right, y up, z forward: a character facing +z has its right arm
 * along +x), in T-pose with every bone unrotated: the chest at 1.4 m, the
 * clavicle from the sternum to the shoulder, the arm straight out; then one
 * animated frame: the chest leaning 5 degrees forward, the arm lowered 50
 * degrees from the T-pose and swung 20 degrees forward. */
SikSolver *right_solver = NULL;
if (sik_solver_new(NULL, &right_solver) != SIK_OK) {
    fprintf(stderr, "snippet prelude: %s\n", sik_last_error_message());
    return 2;
}
SikSolver *solver = right_solver;
const SikQuat identity = {0.0f, 0.0f, 0.0f, 1.0f};
const SikQuat chest_rotation = identity, clavicle_rotation = identity, upper_arm_rotation = identity;
const SikVec3 chest_position = {0.0f, 1.40f, 0.0f};
const SikVec3 clavicle_position = {0.02f, 1.45f, 0.03f};
const SikVec3 upper_arm_position = {0.18f, 1.46f, 0.0f};
const SikVec3 forearm_position = {0.46f, 1.46f, 0.0f};
const SikQuat chest_now = snippet_axis_angle(1.0f, 0.0f, 0.0f, 5.0f);
const SikQuat upper_arm_now =
    snippet_mul(chest_now, snippet_mul(snippet_axis_angle(0.0f, 1.0f, 0.0f, -20.0f),
                                       snippet_axis_angle(0.0f, 0.0f, 1.0f, -50.0f)));
const SikQuat clavicle_local_now = identity;
