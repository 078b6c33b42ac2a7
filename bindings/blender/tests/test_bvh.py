# SPDX-License-Identifier: MIT OR Apache-2.0
"""The example pipeline (examples/bake_bvh.py) against the Rust example
(`cargo run --example bvh_shoulders`) on the same clip, run inside Blender:

    blender -b --factory-startup --python-exit-code 1 --python test_bvh.py -- \
        CLIP.bvh RUST_OUTPUT.bvh OUTPUT.bvh

Two implementations of the same job, reading the clip each its own way
(Blender's importer and the add-on; the example's own BVH reader, in f64):
their clavicles and upper arms, both imported by Blender's importer, must
agree on every frame, and the upper arms must be where the clip put them.
"""

import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples"))
import bake_bvh  # noqa: E402
from fixtures import angle_between  # noqa: E402

# A BVH file keeps each Euler angle to 1e-6 degrees (1.7e-8 rad), which near
# gimbal lock (the hanging arms' middle angle near 90 degrees) turns the
# rotation by up to that over the cosine of the middle angle: rotations read
# back from a file's text are held to TEXT_TOLERANCE (measured up to 7.8e-6
# rad for upper arms), the rest to TOLERANCE (the clavicles stay far from
# gimbal lock: measured 6.0e-7 rad against the Rust example).
TOLERANCE = 1e-5  # rad
TEXT_TOLERANCE = 5e-5  # rad
BONES = ("RightShoulder", "LeftShoulder", "RightArm", "LeftArm")


def imported(path):
    """An armature imported in the file's own axes, as the pipeline does."""
    bake_bvh._importer_on_python_311()
    bpy.ops.import_anim.bvh(filepath=path, rotate_mode="NATIVE", axis_forward="Y", axis_up="Z")
    return bpy.context.object


def pose_rotations(obj, frames):
    scene = bpy.context.scene
    result = {}
    for frame in frames:
        scene.frame_set(frame)
        result[frame] = {name: obj.pose.bones[name].matrix.to_quaternion() for name in BONES}
    return result


def main(clip, rust_output, output):
    baked, _ = bake_bvh.bake_clip(clip, output)
    start, end = (int(frame) for frame in baked.animation_data.action.frame_range)
    frames = range(start, end + 1)
    ours = pose_rotations(baked, frames)
    original = pose_rotations(imported(clip), frames)
    theirs = pose_rotations(imported(rust_output), frames)
    exported = pose_rotations(imported(output), frames)
    worst = {"clavicles against the Rust example": 0.0, "upper arms against the Rust example": 0.0,
             "upper arms against the clip": 0.0, "the exported file against the baked armature": 0.0}
    for frame in frames:
        for name in BONES:
            arm = name.endswith("Arm")
            key = "upper arms against the Rust example" if arm else "clavicles against the Rust example"
            worst[key] = max(worst[key], angle_between(ours[frame][name], theirs[frame][name]))
            if arm:
                worst["upper arms against the clip"] = max(
                    worst["upper arms against the clip"], angle_between(ours[frame][name], original[frame][name]))
            key = "the exported file against the baked armature"
            worst[key] = max(worst[key], angle_between(ours[frame][name], exported[frame][name]))
    # The clip must move the clavicles at all (else agreeing would prove nothing).
    moved = max(angle_between(ours[frame]["RightShoulder"], ours[start]["RightShoulder"]) for frame in frames)
    print("bvh pipeline: %d frames; %s; the clavicle turns up to %.1f deg" % (
        len(frames), "; ".join("%s within %.2e rad" % item for item in worst.items()), moved * 57.29578))
    tolerances = {"clavicles against the Rust example": TOLERANCE, "upper arms against the clip": TOLERANCE}
    failed = [key for key, value in worst.items() if value > tolerances.get(key, TEXT_TOLERANCE)]
    if failed or moved < 0.1:
        raise SystemExit("over tolerance: %s" % (", ".join(failed) or "the clavicle did not move"))


main(*sys.argv[sys.argv.index("--") + 1:])
