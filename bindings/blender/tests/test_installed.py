# SPDX-License-Identifier: MIT OR Apache-2.0
"""The staged add-on as a user installs it, run inside Blender:

    BLENDER_USER_SCRIPTS=<empty folder> blender -b --factory-startup \
        --python-exit-code 1 --python test_installed.py -- shoulder_ik_blender.zip

Installs the zip through Blender's own add-on installer, enables it, and
bakes a clip with nothing from the repository on the path and no
SHOULDER_IK_LIBRARY: the add-on must find its bindings and this platform's
library inside itself.
"""

import os
import shutil
import sys

import addon_utils
import bpy

from fixtures import POSE_NAMES, animate, arm_directions, bake_errors, build_armature, read_pose


def main(archive):
    if os.environ.get("SHOULDER_IK_LIBRARY"):
        raise SystemExit("unset SHOULDER_IK_LIBRARY: the installed add-on must load its own library")
    scripts = os.environ["BLENDER_USER_SCRIPTS"]
    shutil.rmtree(scripts, ignore_errors=True)  # a user folder with nothing in it
    bpy.ops.preferences.addon_install(filepath=archive, overwrite=True)
    addon_utils.enable("shoulder_ik_blender", default_set=True, handle_error=None)
    import shoulder_ik_blender as addon
    from shoulder_ik_blender import shoulder_ik as sik

    installed = os.path.join(scripts, "addons", "shoulder_ik_blender")
    for module in (addon, sik):
        if not os.path.abspath(module.__file__).startswith(os.path.abspath(installed)):
            raise SystemExit("%s loaded from %s, not the installed add-on" % (module.__name__, module.__file__))
    if "shoulder_ik" in sys.modules:
        raise SystemExit("the repository's bindings were imported: %s" % sys.modules["shoulder_ik"].__file__)
    # Every platform the loader names has its library where the loader looks
    # (the staging and the loader agree), and no staged library is unnamed.
    named = set()
    for (system, machine), folder in addon._LIBRARY_FOLDERS.items():
        path = os.path.join(installed, "lib", *folder)
        if not os.path.isfile(path):
            raise SystemExit("no library for %s %s at %s" % (system, machine, path))
        named.add(os.path.abspath(path))
    for folder, _, files in os.walk(os.path.join(installed, "lib")):
        for name in files:
            if os.path.abspath(os.path.join(folder, name)) not in named:
                raise SystemExit("a staged library no platform loads: %s" % os.path.join(folder, name))
    obj = build_armature("Installed")
    directions = arm_directions(12)
    animate(obj, directions)
    frames = range(1, len(directions) + 2)
    before = read_pose(obj, POSE_NAMES, frames)
    bpy.context.view_layer.objects.active = obj
    if bpy.ops.shoulder_ik.detect_bones() != {"FINISHED"}:
        raise SystemExit("detect_bones failed")
    library = os.path.abspath(sik.library()._name)
    if not library.startswith(os.path.join(os.path.abspath(installed), "lib")):
        raise SystemExit("the library came from %s, not the add-on's lib folder" % library)
    if bpy.ops.shoulder_ik.bake() != {"FINISHED"}:
        raise SystemExit("bake failed")
    after = read_pose(obj, POSE_NAMES, frames)
    worst_arm, worst_clavicle = bake_errors(sik, obj, before, after)
    if worst_arm > 1e-5 or worst_clavicle > 1e-5:
        raise SystemExit("arms within %.2e rad, clavicles within %.2e rad: over 1e-5" % (worst_arm, worst_clavicle))
    print("installed add-on: %s, libraries for %d platforms, this one's %s; %d frames baked, arms within %.2e rad, clavicles within %.2e rad"
          % (addon.bl_info["version"], len(named), os.path.relpath(library, installed), len(frames), worst_arm,
             worst_clavicle))


main(sys.argv[sys.argv.index("--") + 1])
