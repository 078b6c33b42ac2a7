# SPDX-License-Identifier: MIT OR Apache-2.0
"""The README's scripting snippet (bindings/blender/README.md, "Scripts"),
run as written on the tests' T-pose armature (its bones named as the
snippet names them) after an animation is keyed, then its bake checked as
the add-on's tests check a bake: the upper arms where the animation put
them, the clavicles where the library's own rig puts them.

    blender -b --factory-startup --python-exit-code 1 --python test_snippet.py -- SNIPPET.py

(SNIPPET.py: the snippet as CMake read it from the README at configure time.)
"""

import sys

import bpy

import shoulder_ik as sik
import shoulder_ik_blender as addon
from fixtures import POSE_NAMES, angle_between, bake_errors, keyed_armature, read_pose, run_script

TOLERANCE = 1e-5  # rad, as the add-on's tests


def main(snippet_path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    addon.register()
    try:
        obj, frames, before = keyed_armature("SnippetRig", 8)
        with open(snippet_path, encoding="utf-8") as file:
            code = compile(file.read(), snippet_path, "exec")
        exec(code, {"__name__": "__snippet__"})
        after = read_pose(obj, POSE_NAMES, frames)
        arm, clavicle = bake_errors(sik, obj, before, after)
        assert arm < TOLERANCE and clavicle < TOLERANCE, (arm, clavicle)
        moved = any(
            angle_between(before[frame][name][0], after[frame][name][0]) > 1e-4
            for frame in frames for name in ("clavicle.R", "clavicle.L"))
        assert moved, "the snippet's bake left every clavicle where it was"
        print(f"blender snippet: {len(frames)} frames baked, arms within {arm:.1e} rad, "
              f"clavicles within {clavicle:.1e} rad of the library's rig")
    finally:
        addon.unregister()


run_script(main, *sys.argv[sys.argv.index("--") + 1:])
