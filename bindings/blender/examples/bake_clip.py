# SPDX-License-Identifier: MIT OR Apache-2.0
"""Natural shoulders on animation files, headless, through Blender:

    blender -b --factory-startup --python bake_clip.py -- IN OUT \
        [--forward AXIS] [--weight W] [--interpolation SEED_SQUAD|C1_SQUAD|SLERP]

IN and OUT are .fbx, .glb/.gltf or .bvh files (OUT in the same format as
IN), or two folders: then every such file under IN (its subfolders too)
is baked to the same path under OUT, in one Blender session (the scene
emptied between files); a file that fails is reported and the others
still baked, and the run then exits with an error naming the failures.
The file is imported with Blender's importer, both arms' chains found
(README, "Use"), every action of the armature baked with the add-on over its
own frame range, and the file exported again with Blender's exporter:

- FBX and glTF: converted to Blender's axes on import (a character standing
  on the file's y, facing its +z, stands on +Z facing -Y, whether the
  importer turned the armature's data or its object) and back on export;
  every action is kept (FBX takes, glTF animations), and the meshes
  skinned to the armature go along.
- BVH: imported in the file's own axes (y up, facing --forward, +z unless
  told) and exported in them, each joint in its own rotation order (BVH has
  one clip).

--forward names the axis the character faces in the armature's space:
for BVH the file's (+z unless told); for FBX and glTF it overrides the one
taken from Blender's world through the imported object's rotation (rarely
needed). The reference pose is the file's rest pose (for BVH, every
rotation zero).
The add-on must be installed
and enabled, or on PYTHONPATH with the Python bindings (then
SHOULDER_IK_LIBRARY names the library).
"""

import builtins
import importlib
import math
import os
import re
import sys

import bpy  # first: Blender's bpy module puts addon_utils on the path

import addon_utils  # noqa: E402


ADDON = "shoulder_ik_blender"


def enable_addon():
    """The add-on module, enabled (again, after a factory reset disabled
    it): installed, as an extension (``bl_ext.<repository>.shoulder_ik_blender``,
    Blender 4.2 and later) or as a legacy add-on, else found on sys.path."""
    installed = [module.__name__ for module in addon_utils.modules() if module.__name__.rsplit(".", 1)[-1] == ADDON]
    if installed:
        if not hasattr(bpy.types.Object, "shoulder_ik"):
            addon_utils.enable(installed[0], default_set=False, handle_error=None)
        module = sys.modules.get(installed[0])
    else:
        try:
            module = importlib.import_module(ADDON)
        except ImportError:
            raise SystemExit("%s is neither installed nor on PYTHONPATH" % ADDON) from None
        if not hasattr(bpy.types.Object, "shoulder_ik"):
            module.register()
    if module is None or not hasattr(bpy.types.Object, "shoulder_ik"):
        raise SystemExit("the %s add-on could not be enabled" % ADDON)
    return module


def _importer_on_python_311():
    """Blender 3.4's BVH importer opens files in mode "rU", which Python 3.11
    removed (Debian 12's Blender runs on the system's 3.11): the importer's
    module gets an ``open`` that drops the "U" (later Blenders open "r")."""
    from io_anim_bvh import import_bvh

    def open_without_u(file, mode="r", *arguments, **keywords):
        return builtins.open(file, mode.replace("U", ""), *arguments, **keywords)

    import_bvh.open = open_without_u


def _gltf_importer_on_numpy_124():
    """Blender 3.4's glTF importer reads meshes with ``numpy.bool``, which
    NumPy 1.24 (Debian 12's) removed: the alias is restored (it was the
    builtin ``bool``; later Blenders do not use it)."""
    import numpy

    if numpy.__dict__.get("bool") is not bool:
        numpy.bool = bool


# The formats read and written.
EXTENSIONS = (".fbx", ".glb", ".gltf", ".bvh")


def _format(path):
    extension = os.path.splitext(path)[1].lower()
    if extension not in EXTENSIONS:
        raise SystemExit("%s: not a .fbx, .glb, .gltf or .bvh file" % path)
    return extension


def import_clip(path):
    """Imports a file; returns its armature (the first with known upper arms)."""
    rigging = enable_addon().rigging

    before = set(bpy.data.objects)
    extension = _format(path)
    if extension == ".bvh":
        _importer_on_python_311()
        # Blender's own axes as the file's (no conversion), so that the
        # export writes the axes it read: the character stands on +Y.
        bpy.ops.import_anim.bvh(filepath=path, rotate_mode="NATIVE", update_scene_fps=True,
                                update_scene_duration=True, axis_forward="Y", axis_up="Z")
    elif extension == ".fbx":
        bpy.ops.import_scene.fbx(filepath=path)
    else:
        _gltf_importer_on_numpy_124()
        bpy.ops.import_scene.gltf(filepath=path)
    armatures = [obj for obj in bpy.data.objects if obj not in before and obj.type == "ARMATURE"]
    for obj in armatures:
        if rigging.find_upper_arms(obj)[0] is not None:
            return obj
    raise SystemExit("%s: no armature with upper arms by a known name (%s)" % (
        path, ", ".join("/".join(pair) for pair in rigging.UPPER_ARM_NAMES)))


def bake_armature(obj, up, forward, weight=1.0, interpolation="SEED_SQUAD"):
    """Bakes every action of the armature; returns {action name: (frames,
    right and left clavicle elevation ranges in degrees)}."""
    addon = enable_addon()
    rigging = addon.rigging

    right, left = rigging.find_upper_arms(obj)
    settings = obj.shoulder_ik
    settings.right.fill(obj, right)
    settings.left.fill(obj, left)
    settings.interpolation = interpolation
    settings.up, settings.forward = up, forward
    for side in (settings.right, settings.left):
        side.weight = weight
    actions = rigging.armature_actions(obj)
    sides = addon.sides_of(obj)
    try:
        rigging.bake_actions(bpy.context.scene, sides, obj, actions)
        for message in rigging.override_messages(sides):
            print("warning: " + message)
    finally:
        for side in sides:
            side.close()
    return {action.name: (len(frames), elevation_ranges(obj, (settings.right, settings.left), frames))
            for action, frames in rigging.each_action(obj, actions)}


def elevation_ranges(obj, sides, frames):
    """Each side's clavicle's lowest and highest elevation (degrees) over
    frames (one pass), in the chest's frame at rest, above the plane normal
    to the character's up."""
    rigging = enable_addon().rigging

    up, _ = rigging.character_axes(obj, obj.shoulder_ik.up, obj.shoulder_ik.forward)
    scene = bpy.context.scene
    rest_chests = [obj.data.bones[side.chest].matrix_local.to_quaternion().inverted() for side in sides]
    elevations = [[] for _ in sides]
    for frame in frames:
        scene.frame_set(frame)
        pose = obj.pose.bones
        for side, rest_chest, side_elevations in zip(sides, rest_chests, elevations):
            chest = pose[side.chest].matrix.to_quaternion() @ rest_chest
            line = chest.inverted() @ (pose[side.clavicle].tail - pose[side.clavicle].head)
            height = sum(a * b for a, b in zip(line, up))
            side_elevations.append(math.degrees(math.asin(height / line.length)))
    return [(min(side_elevations), max(side_elevations)) for side_elevations in elevations]


def export_clip(obj, path):
    """Exports the armature (and its meshes) in the format of ``path``."""
    rigging = enable_addon().rigging

    extension = _format(path)
    bpy.ops.object.select_all(action="DESELECT")
    obj.select_set(True)
    for child in obj.children_recursive:
        child.select_set(True)
    bpy.context.view_layer.objects.active = obj
    if extension == ".bvh":
        start, end = (int(round(frame)) for frame in obj.animation_data.action.frame_range)
        bpy.ops.export_anim.bvh(filepath=path, frame_start=start, frame_end=end, rotate_mode="NATIVE",
                                root_transform_only=True)
    elif extension == ".fbx":
        # The importer named each take's action "<object>|<take>" and the
        # exporter names each take "<object>|<action>": the actions get
        # their takes' names back, so that the file keeps its take names.
        prefix = obj.name + "|"
        for action in rigging.armature_actions(obj):
            while action.name.startswith(prefix):
                action.name = action.name[len(prefix):]
        if (4, 4, 0) <= bpy.app.version < (5, 0, 0):
            _slots_named_for_fbx(obj)
        bpy.ops.export_scene.fbx(filepath=path, use_selection=True, add_leaf_bones=False, bake_anim=True,
                                 bake_anim_use_all_actions=True, bake_anim_use_nla_strips=False,
                                 bake_anim_simplify_factor=0.0)  # every frame as baked, not simplified
    else:
        bpy.ops.export_scene.gltf(filepath=path, use_selection=True,
                                  export_format="GLB" if extension == ".glb" else "GLTF_SEPARATE",
                                  export_animations=True, export_nla_strips=True)


def _slots_named_for_fbx(obj):
    """Blender 4.4 and 4.5's FBX exporter plays each action on the armature
    without choosing its slot (5.0's chooses), so that Blender picks the
    slot named for the object, and an action whose bone slot is named
    otherwise (the importer names one per take) plays nothing: those slots
    take the object's name."""
    rigging = enable_addon().rigging

    for action in rigging.armature_actions(obj):
        slot = rigging.bone_slot(obj, action)[1]
        if slot is not None and slot.name_display != obj.name:
            slot.name_display = obj.name


def bake_file(source, target, forward=None, weight=1.0, interpolation="SEED_SQUAD"):
    """Imports ``source``, bakes every action, exports ``target``; returns
    the armature and the summary of :func:`bake_armature`."""
    if _format(source) != _format(target):
        raise SystemExit("%s and %s: the output must be in the input's format" % (source, target))
    rigging = enable_addon().rigging

    obj = import_clip(source)
    if _format(source) == ".bvh":
        up, forward = "POS_Y", forward or "POS_Z"
    else:  # Blender's world axes through the object, however the importer turned it
        up, forward = rigging.AUTO, forward or rigging.AUTO
    summary = bake_armature(obj, up, forward, weight, interpolation)
    export_clip(obj, target)
    return obj, summary


def bake_folder(source, target, forward=None, weight=1.0, interpolation="SEED_SQUAD"):
    """Bakes every file of :data:`EXTENSIONS` under the folder ``source``
    (sorted, subfolders too) to the same relative path under ``target``,
    the scene emptied before each. Returns ({relative path: the summary of
    :func:`bake_armature`}, {relative path: why it failed})."""
    if not os.path.isdir(source):
        raise SystemExit("%s is not a folder" % source)
    if os.path.abspath(target).startswith(os.path.abspath(source) + os.sep):
        raise SystemExit("the output folder %s lies inside the input folder %s" % (target, source))
    baked, failed = {}, {}
    for folder, subfolders, names in os.walk(source):
        subfolders.sort()
        for name in sorted(names):
            if os.path.splitext(name)[1].lower() not in EXTENSIONS:
                continue
            relative = os.path.relpath(os.path.join(folder, name), source)
            output = os.path.join(target, relative)
            os.makedirs(os.path.dirname(output), exist_ok=True)
            bpy.ops.wm.read_factory_settings(use_empty=True)
            try:
                baked[relative] = bake_file(os.path.join(folder, name), output, forward, weight, interpolation)[1]
            except (Exception, SystemExit) as error:  # the next file is still baked
                failed[relative] = _error_line(error)
    return baked, failed


def _error_line(error):
    """One line for a failure: an operator's error comes as Blender's whole
    traceback, whose last "...Error: ..." line says what went wrong."""
    lines = [line.strip() for line in str(error).splitlines() if line.strip()] or [type(error).__name__]
    named = [line for line in lines if re.match(r"^[A-Za-z_.]*(Error|Exception)\b", line)]
    return named[-1] if named else lines[-1]


def print_summary(path, summary):
    for name, (frames, ranges) in summary.items():
        print("%s: action %s, %d frames, %s" % (path, name, frames, "; ".join(
            "%s clavicle elevation %.1f to %.1f deg" % (side, low, high)
            for side, (low, high) in zip(("right", "left"), ranges))))


def main(argv):
    arguments = argv[argv.index("--") + 1:] if "--" in argv else []
    options = {"--forward": None, "--weight": "1.0", "--interpolation": "SEED_SQUAD"}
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
    settings = (options["--forward"], float(options["--weight"]), options["--interpolation"])
    if not os.path.isdir(files[0]):
        print_summary(files[1], bake_file(files[0], files[1], *settings)[1])
        return
    baked, failed = bake_folder(files[0], files[1], *settings)
    for relative, summary in baked.items():
        print_summary(os.path.join(files[1], relative), summary)
    print("%d files baked, %d failed" % (len(baked), len(failed)))
    if failed:
        raise SystemExit("failed:\n" + "\n".join("  %s: %s" % item for item in failed.items()))


if __name__ == "__main__":
    main(sys.argv)
