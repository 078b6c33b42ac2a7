# SPDX-License-Identifier: MIT OR Apache-2.0
"""The staged add-on as a user installs it, run inside Blender:

    BLENDER_USER_SCRIPTS=<empty folder> BLENDER_USER_RESOURCES=<the same> \
        blender -b --factory-startup --python-exit-code 1 \
        --python test_installed.py -- shoulder_ik_blender.zip

(or the same script run by a Python with Blender's ``bpy`` module).
Installs the zip as users do: in Blender 4.2 and later as an extension
(by its blender_manifest.toml, into the user's extension repository), in
earlier Blenders through the legacy add-on installer; enables it, and
bakes a clip with nothing from the repository on the path but the
example pipeline (which must find the installed add-on) and no
SHOULDER_IK_LIBRARY: the add-on must find its bindings and this
platform's library inside itself.
"""

import os
import shutil
import sys

import bpy  # first: Blender's bpy module puts addon_utils on the path

import addon_utils  # noqa: E402
import bake_clip  # noqa: E402

from fixtures import POSE_NAMES, bake_errors, keyed_armature, read_pose, run_script


def install(archive):
    """Installs and enables the zip; returns the add-on module and the
    folder it was installed in, which must lie in the empty user folder."""
    if hasattr(bpy.ops, "extensions") and bpy.app.version >= (4, 2, 0):
        user = os.environ["BLENDER_USER_RESOURCES"]
        if bpy.ops.extensions.package_install_files(filepath=archive, repo="user_default",
                                                    enable_on_install=True) != {"FINISHED"}:
            raise SystemExit("the extension was not installed")
        name = "bl_ext.user_default.shoulder_ik_blender"
    else:
        user = os.environ["BLENDER_USER_SCRIPTS"]
        bpy.ops.preferences.addon_install(filepath=archive, overwrite=True)
        name = "shoulder_ik_blender"
        addon_utils.enable(name, default_set=True, handle_error=None)
    addon = sys.modules.get(name)
    if addon is None or not hasattr(bpy.types.Object, "shoulder_ik"):
        raise SystemExit("%s was not enabled" % name)
    installed = os.path.dirname(os.path.abspath(addon.__file__))
    if not installed.startswith(os.path.abspath(user) + os.sep):
        raise SystemExit("%s loaded from %s, not the user folder %s" % (name, installed, user))
    return addon, installed


def installed_version(addon, installed):
    """The version the installer read: an extension's manifest (Blender
    drops bl_info from extensions), a legacy add-on's bl_info."""
    if hasattr(addon, "bl_info"):
        return ".".join(map(str, addon.bl_info["version"]))
    import tomllib

    with open(os.path.join(installed, "blender_manifest.toml"), "rb") as manifest:
        return tomllib.load(manifest)["version"]


def main(archive):
    if os.environ.get("SHOULDER_IK_LIBRARY"):
        raise SystemExit("unset SHOULDER_IK_LIBRARY: the installed add-on must load its own library")
    for variable in ("BLENDER_USER_SCRIPTS", "BLENDER_USER_RESOURCES"):
        shutil.rmtree(os.environ[variable], ignore_errors=True)  # a user folder with nothing in it
    addon, installed = install(archive)
    sik = addon.rigging.sik
    if os.path.dirname(os.path.abspath(sik.__file__)) != installed:
        raise SystemExit("the bindings were loaded from %s, not the installed add-on" % sik.__file__)
    foreign = [name for name in ("shoulder_ik", "shoulder_ik_blender") if sys.modules.get(name) not in (None, addon)]
    if foreign:
        raise SystemExit("the repository's %s was imported" % " and ".join(foreign))
    if bake_clip.enable_addon() is not addon:
        raise SystemExit("the example pipeline did not find the installed add-on")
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
    obj, frames, before = keyed_armature("Installed", 12)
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
    print("installed add-on: %s as %s, libraries for %d platforms, this one's %s; %d frames baked, "
          "arms within %.2e rad, clavicles within %.2e rad"
          % (installed_version(addon, installed), addon.__name__, len(named), os.path.relpath(library, installed), len(frames),
             worst_arm, worst_clavicle))


run_script(main, sys.argv[sys.argv.index("--") + 1])
