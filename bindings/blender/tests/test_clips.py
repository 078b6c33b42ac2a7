# SPDX-License-Identifier: MIT OR Apache-2.0
"""The example pipeline (examples/bake_clip.py) on files, run inside Blender:

    blender -b --factory-startup --python-exit-code 1 --python test_clips.py -- \
        CLIP.bvh RUST_OUTPUT.bvh WORK_FOLDER

- BVH, against the Rust example (`cargo run --example bvh_shoulders`) on the
  same clip: two implementations of the same job reading the clip each its
  own way (Blender's importer and the add-on; the example's own BVH reader,
  in f64). Their clavicles and upper arms, both imported by Blender's
  importer, must agree on every frame, and the upper arms stay where the
  clip put them.
- FBX and glTF: a character of this test's fixtures with two actions,
  written by Blender's exporters, baked by the pipeline, and the file it
  writes read back: every action still there, its clavicles and upper arms
  as the add-on bakes the same file in memory, the upper arms where the
  actions put them (each bone's turn since the action's first frame, in
  world space: importers may re-orient bones).
"""

import os
import shutil
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples"))
import bake_clip  # noqa: E402
from fixtures import angle_between, character_with_two_actions, run_script  # noqa: E402
from shoulder_ik_blender import rigging  # noqa: E402

# A BVH file keeps each Euler angle to 1e-6 degrees (1.7e-8 rad), which near
# gimbal lock (the hanging arms' middle angle near 90 degrees) turns the
# rotation by up to that over the cosine of the middle angle: rotations read
# back from a BVH file's text are held to TEXT_TOLERANCE (measured up to
# 7.8e-6 rad for upper arms), the rest to TOLERANCE (the clavicles stay far
# from gimbal lock: measured 6.0e-7 rad against the Rust example).
TOLERANCE = 1e-5  # rad
TEXT_TOLERANCE = 5e-5  # rad
BVH_BONES = ("RightShoulder", "LeftShoulder", "RightArm", "LeftArm")
FIXTURE_BONES = ("clavicle.R", "clavicle.L", "upper_arm.R", "upper_arm.L")


def pose_rotations(obj, bones, frames, motion=False):
    """{frame: {bone: armature-space rotation}}, or with ``motion`` each
    bone's world-space turn since the first of ``frames`` (which neither an
    importer's re-orientation of the bones nor its axis conversion in the
    object's transform changes: FBX's importer rebuilds the bones' rolls)."""
    scene = bpy.context.scene
    world = obj.matrix_world.to_quaternion()
    result = {}
    first = {}
    for frame in frames:
        scene.frame_set(frame)
        result[frame] = {}
        for name in bones:
            rotation = obj.pose.bones[name].matrix.to_quaternion()
            if motion:
                rotation = world @ rotation
                first.setdefault(name, rotation)
                rotation = rotation @ first[name].inverted()
            result[frame][name] = rotation
    return result


def worst_difference(ours, theirs, bones):
    return max(angle_between(ours[frame][name], theirs[frame][name]) for frame in ours for name in bones)


def check(label, value, tolerance):
    print("  %s: within %.2e rad (tolerance %.0e)" % (label, value, tolerance))
    if not value <= tolerance:
        raise SystemExit("%s: %.2e rad, over %.0e" % (label, value, tolerance))


def test_bvh(clip, rust_output, work):
    output = os.path.join(work, "clip_shoulders.bvh")
    bpy.ops.wm.read_factory_settings(use_empty=True)
    baked, summary = bake_clip.bake_file(clip, output)
    start, end = (int(frame) for frame in baked.animation_data.action.frame_range)
    frames = range(start, end + 1)
    ours = pose_rotations(baked, BVH_BONES, frames)
    original = pose_rotations(bake_clip.import_clip(clip), BVH_BONES, frames)
    theirs = pose_rotations(bake_clip.import_clip(rust_output), BVH_BONES, frames)
    exported = pose_rotations(bake_clip.import_clip(output), BVH_BONES, frames)
    print("bvh: %d frames" % len(frames))
    check("clavicles against the Rust example", worst_difference(ours, theirs, BVH_BONES[:2]), TOLERANCE)
    check("upper arms against the Rust example", worst_difference(ours, theirs, BVH_BONES[2:]), TEXT_TOLERANCE)
    check("upper arms against the clip", worst_difference(ours, original, BVH_BONES[2:]), TOLERANCE)
    check("the file written against the baked armature", worst_difference(ours, exported, BVH_BONES), TEXT_TOLERANCE)
    # The clip must move the clavicles at all (else agreeing would prove nothing).
    moved = max(angle_between(ours[frame]["RightShoulder"], ours[start]["RightShoulder"]) for frame in frames)
    print("  the clavicle turns up to %.1f deg" % (moved * 57.29578))
    if moved < 0.1:
        raise SystemExit("the clavicle did not move")


def action_motions(obj):
    """{action name: each bone's motion per frame} over every action, each alone."""
    return {action.name: pose_rotations(obj, FIXTURE_BONES, frames, motion=True)
            for action, frames in rigging.each_action(obj, rigging.armature_actions(obj))}


def test_formats(work):
    unbaked = action_motions(character_with_two_actions())
    for extension in (".fbx", ".glb"):
        source = os.path.join(work, "character" + extension)
        obj = character_with_two_actions()
        for action in bpy.data.actions:  # glTF exports the NLA's strips
            obj.animation_data.nla_tracks.new().strips.new(action.name, int(action.frame_range[0]), action)
        bpy.ops.object.select_all(action="DESELECT")
        obj.select_set(True)
        bpy.data.objects["Body"].select_set(True)
        if extension == ".fbx":
            bpy.ops.export_scene.fbx(filepath=source, use_selection=True, add_leaf_bones=False,
                                     bake_anim_use_all_actions=True, bake_anim_use_nla_strips=False,
                                     bake_anim_simplify_factor=0.0)
        else:
            bpy.ops.export_scene.gltf(filepath=source, use_selection=True, export_nla_strips=True)
        # The reference: the same file baked in memory by the add-on.
        bpy.ops.wm.read_factory_settings(use_empty=True)
        reference = bake_clip.import_clip(source)
        bake_clip.bake_armature(reference, "AUTO", "AUTO")
        expected = action_motions(reference)  # keyed by the imported actions' names
        output = os.path.join(work, "character_shoulders" + extension)
        bpy.ops.wm.read_factory_settings(use_empty=True)
        bake_clip.bake_file(source, output)
        bpy.ops.wm.read_factory_settings(use_empty=True)
        written = bake_clip.import_clip(output)
        meshes = [child for child in written.children_recursive if child.type == "MESH" and "Body" in child.name]
        if len(meshes) != 1 or "chest" not in meshes[0].vertex_groups:
            raise SystemExit("%s: the skinned mesh was not written with the armature" % extension)
        written_motions = action_motions(written)
        print("%s: actions %s" % (extension, ", ".join(sorted(written_motions))))
        if sorted(written_motions) != sorted(expected):  # the takes' (animations') names kept
            raise SystemExit("%s: actions %s written, %s read" % (extension, sorted(written_motions), sorted(expected)))
        worst = {"baked": 0.0, "arms": 0.0, "moved": 0.0}
        for name in ("raise", "lower"):
            keys = [key for key in expected if name in key]
            if len(keys) != 1:
                raise SystemExit("%s: action %r missing or repeated in %s" % (extension, name, sorted(expected)))
            ours, theirs = expected[keys[0]], written_motions[keys[0]]
            worst["baked"] = max(worst["baked"], worst_difference(ours, theirs, FIXTURE_BONES))
            worst["arms"] = max(worst["arms"], worst_difference(unbaked[name], theirs, FIXTURE_BONES[2:]))
            worst["moved"] = max(worst["moved"], worst_difference(unbaked[name], theirs, FIXTURE_BONES[:2]))
        check("%s: the file written against the in-memory bake" % extension, worst["baked"], TOLERANCE)
        check("%s: upper arms against the actions" % extension, worst["arms"], TOLERANCE)
        print("  %s: clavicles moved up to %.1f deg from the actions'" % (extension, worst["moved"] * 57.29578))
        if worst["moved"] < 0.1:
            raise SystemExit("%s: the clavicles were not baked" % extension)


def test_folder(clip, work):
    """A folder of clips, in subfolders, with a file that is no clip and one
    that is broken: the clips baked as one file alone is, byte for byte."""
    source, target = os.path.join(work, "folder_in"), os.path.join(work, "folder_out")
    shutil.rmtree(source, ignore_errors=True)
    shutil.rmtree(target, ignore_errors=True)
    os.makedirs(os.path.join(source, "walk"))
    shutil.copy(clip, os.path.join(source, "a.bvh"))
    shutil.copy(clip, os.path.join(source, "walk", "b.bvh"))
    with open(os.path.join(source, "notes.txt"), "w") as notes:
        notes.write("not a clip\n")
    with open(os.path.join(source, "broken.bvh"), "w") as broken:
        broken.write("HIERARCHY\nROOT Hips\n{\n")
    baked, failed = bake_clip.bake_folder(source, target)
    print("folder: baked %s, failed %s" % (sorted(baked), sorted(failed)))
    if sorted(baked) != ["a.bvh", os.path.join("walk", "b.bvh")] or sorted(failed) != ["broken.bvh"]:
        raise SystemExit("folder: baked %s and failed %s" % (sorted(baked), failed))
    with open(os.path.join(work, "clip_shoulders.bvh"), "rb") as alone:
        expected = alone.read()
    for relative in baked:
        with open(os.path.join(target, relative), "rb") as written:
            if written.read() != expected:
                raise SystemExit("folder: %s differs from the clip baked alone" % relative)
    if os.path.exists(os.path.join(target, "notes.txt")):
        raise SystemExit("folder: a file that is no clip was written")
    print("  folder: 2 clips as baked alone, byte for byte; the broken one reported: %s" % failed["broken.bvh"])


def main(clip, rust_output, work):
    os.makedirs(work, exist_ok=True)
    test_bvh(clip, rust_output, work)
    test_formats(work)
    test_folder(clip, work)
    print("clip pipeline: bvh, fbx and glb checked, and a folder")


run_script(main, *sys.argv[sys.argv.index("--") + 1:])
