# SPDX-License-Identifier: MIT OR Apache-2.0
"""Natural shoulders on a motion-capture clip, headless, through Blender:

    blender -b --factory-startup --python bake_bvh.py -- IN.bvh OUT.bvh \
        [--forward POS_Z|NEG_Z|POS_X|NEG_X] [--weight W] [--interpolation SEED_SQUAD|C1_SQUAD|SLERP]

Imports the BVH with Blender's importer in the file's own axes (y up; the
character facing --forward, +z by default, as BVH clips mostly do), finds
both arms' chains (README, "Use"), bakes every frame with the add-on and
exports the clip again as BVH in the same axes, each joint in its own
rotation order. The rest pose is the clip's reference pose: the skeleton
with every rotation zero (its offsets). For a folder of clips, run it once
per file. The add-on must be installed and enabled, or on PYTHONPATH with
the Python bindings (then SHOULDER_IK_LIBRARY names the library).
"""

import builtins
import math
import sys

import addon_utils
import bpy


def enable_addon():
    """The add-on module, enabled (installed, or found on sys.path)."""
    try:
        import shoulder_ik_blender
    except ImportError:
        raise SystemExit("shoulder_ik_blender is neither installed nor on PYTHONPATH") from None
    if not hasattr(bpy.types.Object, "shoulder_ik"):
        addon_utils.enable("shoulder_ik_blender", default_set=False, handle_error=None)
        if not hasattr(bpy.types.Object, "shoulder_ik"):
            shoulder_ik_blender.register()
    return shoulder_ik_blender


def _importer_on_python_311():
    """Blender 3.4's BVH importer opens files in mode "rU", which Python 3.11
    removed (Debian 12's Blender runs on the system's 3.11): the importer's
    module gets an ``open`` that drops the "U" (later Blenders open "r")."""
    from io_anim_bvh import import_bvh

    def open_without_u(file, mode="r", *arguments, **keywords):
        return builtins.open(file, mode.replace("U", ""), *arguments, **keywords)

    import_bvh.open = open_without_u


def bake_clip(source, target, forward="POS_Z", weight=1.0, interpolation="SEED_SQUAD"):
    """Imports ``source``, bakes both sides and exports ``target``; returns
    the armature and, per side, the clavicle's range of elevation (degrees,
    in the chest's frame at rest) over the clip."""
    addon = enable_addon()
    from shoulder_ik_blender import rigging

    _importer_on_python_311()
    # Blender's own axes as the file's (no conversion), so that the export
    # writes the axes it read: the character stands on +Y.
    bpy.ops.import_anim.bvh(filepath=source, rotate_mode="NATIVE", update_scene_fps=True,
                            update_scene_duration=True, axis_forward="Y", axis_up="Z")
    obj = bpy.context.object
    scene = bpy.context.scene
    right, left = rigging.find_upper_arms(obj)
    if right is None:
        raise SystemExit("%s: no upper arms by a known name (%s)" % (source, ", ".join(
            "/".join(pair) for pair in rigging.UPPER_ARM_NAMES)))
    settings = obj.shoulder_ik
    settings.right.fill(obj, right)
    settings.left.fill(obj, left)
    settings.interpolation = interpolation
    settings.up, settings.forward = "POS_Y", forward
    for side in (settings.right, settings.left):
        side.weight = weight
    start, end = (int(frame) for frame in obj.animation_data.action.frame_range)
    sides = addon.sides_of(obj)
    try:
        rigging.bake(scene, sides, range(start, end + 1))
    finally:
        for side in sides:
            side.close()
    ranges = {}
    for name, side in (("right", settings.right), ("left", settings.left)):
        elevations = []
        rest_chest = obj.data.bones[side.chest].matrix_local.to_quaternion()
        for frame in range(start, end + 1):
            scene.frame_set(frame)
            pose = obj.pose.bones
            chest = pose[side.chest].matrix.to_quaternion() @ rest_chest.inverted()
            line = chest.inverted() @ (pose[side.clavicle].tail - pose[side.clavicle].head)
            elevations.append(math.degrees(math.asin(line.y / line.length)))  # +Y: up
        ranges[name] = (min(elevations), max(elevations))
    bpy.ops.object.select_all(action="DESELECT")
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.export_anim.bvh(filepath=target, frame_start=start, frame_end=end, rotate_mode="NATIVE",
                            root_transform_only=True)
    return obj, ranges


def main(argv):
    arguments = argv[argv.index("--") + 1:] if "--" in argv else []
    options = {"--forward": "POS_Z", "--weight": "1.0", "--interpolation": "SEED_SQUAD"}
    files = []
    while arguments:
        argument = arguments.pop(0)
        if argument in options and arguments:
            options[argument] = arguments.pop(0)
        elif argument.startswith("--"):
            raise SystemExit("unknown option %s (options: %s)" % (argument, ", ".join(options)))
        else:
            files.append(argument)
    if len(files) != 2:
        raise SystemExit(__doc__)
    obj, ranges = bake_clip(files[0], files[1], options["--forward"], float(options["--weight"]),
                            options["--interpolation"])
    start, end = obj.animation_data.action.frame_range
    frames = int(end) - int(start) + 1
    print("%s: %d frames, %s" % (files[1], frames, "; ".join(
        "%s clavicle elevation %.1f to %.1f deg" % (name, low, high) for name, (low, high) in ranges.items())))


if __name__ == "__main__":
    main(sys.argv)
