/* SPDX-License-Identifier: MIT OR Apache-2.0 */
/* After a rig snippet, at the end of main: the rig was made, its frame was
 * evaluated into `out` (the same answer again, byte for byte), and the
 * outputs put the upper arm where the frame asked. */
{
    SikRigOutput again;
    if (rig == NULL || sik_rig_evaluate(rig, &in, &again) != SIK_OK ||
        memcmp(&again, &out, sizeof again) != 0) {
        fprintf(stderr, "snippet: the rig or its frame failed: %s\n", sik_last_error_message());
        return 3;
    }
    /* Without a scapula bone the upper arm's parent is the clavicle. */
    double arm_error = snippet_angle(
        snippet_mul(in.thorax, snippet_mul(out.clavicle_local, out.upper_arm_local)), in.upper_arm);
    double clavicle_moved = snippet_angle(out.clavicle_local, clavicle_rotation);
    printf("snippet: arm within %.2e rad of the frame's, clavicle turned %.2f deg\n", arm_error,
           clavicle_moved * 57.29577951308232);
    if (!(arm_error < 1e-5) || !(clavicle_moved > 1e-3)) {
        fprintf(stderr, "snippet: the outputs do not close the chain or the clavicle did not move\n");
        return 4;
    }
    sik_rig_free(rig);
    sik_solver_free(right_solver);
}
