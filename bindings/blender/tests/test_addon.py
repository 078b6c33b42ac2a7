# SPDX-License-Identifier: MIT OR Apache-2.0
"""The Blender add-on's tests, run inside Blender:

    blender -b --factory-startup --python-exit-code 1 --python test_addon.py

with SHOULDER_IK_LIBRARY naming the library and PYTHONPATH holding
bindings/python and bindings/blender. Armatures are built here (a T-pose
and an A-pose skeleton facing -Y, every bone with its own roll), animated
(arm raises in three planes and a circle, a swaying chest), baked by the
add-on, and Blender's evaluated pose read back: the upper arms where the
animation put them, the clavicles where the library's own rig evaluation
(made here from the fixture, not through the add-on) puts them.
"""

import math
import os
import re
import sys
import unittest

import bpy
from mathutils import Matrix, Quaternion, Vector

import shoulder_ik as sik
import shoulder_ik_blender as addon
from fixtures import (POSE_NAMES, SIDE_NAMES, active_curves, angle_between, animate, arm_directions, bake_errors, build_armature,
                      character_with_two_actions, clavicle_line, expected_clavicles, expected_girdle, read_pose,
                      rotation_keys, run_script)
from shoulder_ik_blender import rigging

ARM_TOLERANCE = 1e-5  # rad: Blender's float matrices on top of the library's 3.6e-7
CLAVICLE_TOLERANCE = 1e-5  # rad


def configure(obj, right="upper_arm.R", left="upper_arm.L"):
    bpy.context.view_layer.objects.active = obj
    obj.shoulder_ik.right.fill(obj, right)
    obj.shoulder_ik.left.fill(obj, left)


class AddonTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        addon.register()

    @classmethod
    def tearDownClass(cls):
        addon.unregister()

    def setUp(self):
        bpy.ops.wm.read_factory_settings(use_empty=True)

    SIDES = {sik.Side.RIGHT: SIDE_NAMES["RIGHT"], sik.Side.LEFT: SIDE_NAMES["LEFT"]}

    def bake_checked(self, obj, weight_left=1.0, clavicles=None):
        directions = arm_directions()
        animate(obj, directions, clavicles=clavicles)
        frames = range(1, len(directions) + 2)
        before = read_pose(obj, POSE_NAMES, frames)
        configure(obj)
        obj.shoulder_ik.left.weight = weight_left
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        after = read_pose(obj, POSE_NAMES, frames)
        worst_arm, worst_clavicle = bake_errors(sik, obj, before, after, (1.0, weight_left))
        self.assertLess(worst_arm, ARM_TOLERANCE)
        self.assertLess(worst_clavicle, CLAVICLE_TOLERANCE)
        print("  %s: %d frames, upper arms within %.2e rad of the animation, clavicles within %.2e rad of the rig"
              % (obj.name, len(frames), worst_arm, worst_clavicle))
        return before, after

    def test_t_pose_bake(self):
        obj = build_armature("T")
        before, after = self.bake_checked(obj)
        # The reference pose (frame 1, the rest pose) replays: nothing turns.
        for name in ("clavicle.R", "clavicle.L", "upper_arm.R", "upper_arm.L"):
            self.assertLess(angle_between(obj.data.bones[name].matrix_local.to_quaternion(), after[1][name][0]), 1e-5)
        # The clavicle's own motion on a frontal raise, hanging (frame 2) to 170 degrees (frame 25).
        hanging, overhead = clavicle_line(obj, after[2], "clavicle.R"), clavicle_line(obj, after[25], "clavicle.R")
        rise, retraction = overhead[0] - hanging[0], overhead[1] - hanging[1]
        print("  frontal raise: the clavicle rises %.2f deg and retracts %.2f deg" % (rise, retraction))
        self.assertGreater(rise, 12.0)
        self.assertLess(rise, 25.0)
        self.assertGreater(retraction, 2.0)
        # The shoulder joint moves with the clavicle: the upper arm's head is the clavicle's tail.
        for frame in after:
            self.assertLess((after[frame]["upper_arm.R"][1] - after[frame]["clavicle.R"][2]).length, 1e-5)
        # Left mirrors right (the left arm's animation is the right's mirror image).
        worst = 0.0
        for frame in after:
            for role in ("clavicle", "upper_arm"):
                right_tail = after[frame][role + ".R"][2]
                left_tail = after[frame][role + ".L"][2]
                worst = max(worst, (Vector((-right_tail.x, right_tail.y, right_tail.z)) - left_tail).length)
        self.assertLess(worst, 1e-5)
        # Keys on every frame, without sign flips between consecutive ones.
        for name in ("clavicle.R", "upper_arm.R", "clavicle.L", "upper_arm.L"):
            keys = rotation_keys(obj, name)
            self.assertEqual(sorted(keys), list(range(1, len(after) + 1)))
            for frame in range(2, len(after) + 1):
                self.assertGreater(Quaternion(keys[frame - 1]).dot(Quaternion(keys[frame])), 0.0, (name, frame))

    def test_a_pose_moves_like_t_pose(self):
        lines = {}
        for pose in ("T", "A"):
            bpy.ops.wm.read_factory_settings(use_empty=True)
            obj = build_armature(pose, pose=pose)
            _, after = self.bake_checked(obj)
            lines[pose] = [clavicle_line(obj, after[frame], "clavicle.R") for frame in sorted(after)]
        # The same clip moves the clavicle alike on either reference pose
        # (relative to each one's own first animated frame).
        worst = 0.0
        for t_line, a_line in zip(lines["T"][1:], lines["A"][1:]):
            for axis in (0, 1):
                worst = max(worst, abs((t_line[axis] - lines["T"][1][axis]) - (a_line[axis] - lines["A"][1][axis])))
        print("  T- and A-pose references: clavicle motions within %.2e deg" % worst)
        self.assertLess(worst, 1e-3)

    def test_half_weight_and_animated_clavicles(self):
        obj = build_armature("Half")
        self.bake_checked(obj, weight_left=0.5, clavicles=("clavicle.R", "clavicle.L"))

    def test_weight_zero_and_disabled_sides_are_left_alone(self):
        obj = build_armature("Zero")
        animate(obj, arm_directions(6), clavicles=("clavicle.L",))
        configure(obj)
        obj.shoulder_ik.left.weight = 0.0
        left_before = (rotation_keys(obj, "clavicle.L"), rotation_keys(obj, "upper_arm.L"))
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        self.assertEqual((rotation_keys(obj, "clavicle.L"), rotation_keys(obj, "upper_arm.L")), left_before)
        self.assertEqual(len(rotation_keys(obj, "clavicle.R")), len(arm_directions(6)) + 1)
        obj.shoulder_ik.right.enabled = False
        right_before = rotation_keys(obj, "clavicle.R")
        with self.assertRaisesRegex(RuntimeError, "no side is enabled"):  # the operator's error, raised by bpy.ops
            bpy.ops.shoulder_ik.bake()
        self.assertEqual(rotation_keys(obj, "clavicle.R"), right_before)

    def test_euler_and_axis_angle_bones(self):
        obj = build_armature("Modes")
        obj.pose.bones["upper_arm.L"].rotation_mode = "XYZ"
        obj.pose.bones["clavicle.L"].rotation_mode = "ZXY"
        obj.pose.bones["clavicle.R"].rotation_mode = "AXIS_ANGLE"
        directions = arm_directions()
        animate(obj, directions)
        frames = range(1, len(directions) + 2)
        before = read_pose(obj, POSE_NAMES, frames)
        configure(obj)
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        after = read_pose(obj, POSE_NAMES, frames)
        for frame in frames:
            for name in ("upper_arm.R", "upper_arm.L"):
                self.assertLess(angle_between(before[frame][name][0], after[frame][name][0]), ARM_TOLERANCE)
        expected = expected_clavicles(sik, obj, self.SIDES[sik.Side.LEFT], sik.Side.LEFT, 1.0, before)
        for frame in frames:
            self.assertLess(angle_between(expected[frame], after[frame]["clavicle.L"][0]), CLAVICLE_TOLERANCE)
        self.assertEqual(len(rotation_keys(obj, "upper_arm.L", "rotation_euler", 3)), len(frames))
        self.assertEqual(len(rotation_keys(obj, "clavicle.R", "rotation_axis_angle", 4)), len(frames))
        # Where the arm moves little between frames, so do the Euler keys
        # (no flips to an equivalent triple); the clip's jumps back to a
        # hanging arm between its raises are left out.
        for name, mode in (("upper_arm.L", "XYZ"), ("clavicle.L", "ZXY")):
            keys = rotation_keys(obj, name, "rotation_euler", 3)
            smooth = 0
            for frame in range(2, len(frames) + 1):
                if angle_between(after[frame - 1][name][0], after[frame][name][0]) < math.radians(15.0):
                    smooth += 1
                    step = max(abs(a - b) for a, b in zip(keys[frame - 1], keys[frame]))
                    self.assertLess(step, math.radians(45.0), (name, frame))
            self.assertGreater(smooth, len(frames) * 3 // 4, name)

    def test_live_preview(self):
        obj = build_armature("Live")
        directions = arm_directions(8)
        animate(obj, directions, clavicles=("clavicle.L",))
        frames = range(1, len(directions) + 2)
        before = read_pose(obj, POSE_NAMES, frames)
        configure(obj)
        obj.shoulder_ik.left.weight = 0.5  # blends with the left clavicle's own animation
        keys = rotation_keys(obj, "clavicle.R")
        expected = {
            "clavicle.R": expected_clavicles(sik, obj, self.SIDES[sik.Side.RIGHT], sik.Side.RIGHT, 1.0, before),
            "clavicle.L": expected_clavicles(sik, obj, self.SIDES[sik.Side.LEFT], sik.Side.LEFT, 0.5, before),
        }
        obj.shoulder_ik.live = True
        scene = bpy.context.scene
        for frame in (5, 12, 20, 3, 12):
            scene.frame_set(frame)  # the handler sets the pose
            bpy.context.view_layer.update()
            for name in ("clavicle.R", "clavicle.L"):
                now = obj.pose.bones[name].matrix.to_quaternion()
                self.assertLess(angle_between(expected[name][frame], now), CLAVICLE_TOLERANCE, (name, frame))
            for name in ("upper_arm.R", "upper_arm.L"):
                now = obj.pose.bones[name].matrix.to_quaternion()
                self.assertLess(angle_between(before[frame][name][0], now), ARM_TOLERANCE, (name, frame))
        self.assertEqual(rotation_keys(obj, "clavicle.R"), keys)  # no keys
        # A bake with the preview on reads the animation itself (the left
        # side's weight 0.5 blends with its own keys, not with the preview's).
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        obj.shoulder_ik.live = False
        after = read_pose(obj, POSE_NAMES, frames)
        for frame in frames:
            self.assertLess(angle_between(expected["clavicle.L"][frame], after[frame]["clavicle.L"][0]),
                            CLAVICLE_TOLERANCE, frame)
        # An armature the preview cannot rig: its error is kept for the panel, nothing is raised or written.
        obj.shoulder_ik.live = True
        obj.shoulder_ik.right.clavicle = "missing"
        scene.frame_set(7)
        self.assertIn("missing", addon.live.errors[obj.name_full])
        self.assertEqual(len(rotation_keys(obj, "clavicle.R")), len(frames))

    def test_live_preview_with_unkeyed_bones(self):
        # The left clavicle without keys, held turned by hand: at weight 0.5
        # the preview blends with that pose on every frame, whatever frame
        # came before (not with what it wrote itself the frame before), a
        # bake beside it reads it too, and turning the preview off puts it
        # back as it was.
        obj = build_armature("Unkeyed")
        directions = arm_directions(8)
        animate(obj, directions)
        curves = active_curves(obj)
        for curve in [curve for curve in curves if '"clavicle.L"' in curve.data_path]:
            curves.remove(curve)
        held = Quaternion((0, 0, 1), math.radians(6.0))
        obj.pose.bones["clavicle.L"].rotation_quaternion = held
        held_value = tuple(obj.pose.bones["clavicle.L"].rotation_quaternion)
        frames = range(1, len(directions) + 2)
        before = read_pose(obj, POSE_NAMES, frames)
        configure(obj)
        obj.shoulder_ik.left.weight = 0.5
        expected = expected_clavicles(sik, obj, self.SIDES[sik.Side.LEFT], sik.Side.LEFT, 0.5, before)
        obj.shoulder_ik.live = True
        scene = bpy.context.scene
        worst = 0.0
        for frame in (5, 12, 20, 3, 12, 12, 4):
            scene.frame_set(frame)
            bpy.context.view_layer.update()
            now = obj.pose.bones["clavicle.L"].matrix.to_quaternion()
            worst = max(worst, angle_between(expected[frame], now))
            self.assertLess(angle_between(expected[frame], now), CLAVICLE_TOLERANCE, frame)
        print("  live preview, an unkeyed clavicle at weight 0.5: within %.2e rad of the rig over 7 frames" % worst)
        self.assertNotEqual(tuple(obj.pose.bones["clavicle.L"].rotation_quaternion), held_value)
        obj.shoulder_ik.live = False
        self.assertEqual(tuple(obj.pose.bones["clavicle.L"].rotation_quaternion), held_value)
        # A bake with the preview on reads the held clavicle, not the preview's.
        obj.shoulder_ik.live = True
        scene.frame_set(7)
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        obj.shoulder_ik.live = False
        after = read_pose(obj, POSE_NAMES, frames)
        for frame in frames:
            self.assertLess(angle_between(expected[frame], after[frame]["clavicle.L"][0]), CLAVICLE_TOLERANCE, frame)
        # A bone set by hand while the preview is on keeps what was set.
        obj.shoulder_ik.live = True
        for curve in [curve for curve in active_curves(obj) if '"clavicle.L"' in curve.data_path]:
            active_curves(obj).remove(curve)
        scene.frame_set(6)
        by_hand = Quaternion((1, 0, 0), math.radians(3.0))
        obj.pose.bones["clavicle.L"].rotation_quaternion = by_hand
        by_hand_value = tuple(obj.pose.bones["clavicle.L"].rotation_quaternion)
        obj.shoulder_ik.live = False
        self.assertEqual(tuple(obj.pose.bones["clavicle.L"].rotation_quaternion), by_hand_value)

    def test_bones_a_constraint_sets_are_named_after_a_bake(self):
        obj = build_armature("Constrained")
        animate(obj, arm_directions(6))
        configure(obj)
        scene = bpy.context.scene
        sides = addon.sides_of(obj)
        try:
            rigging.bake(scene, sides, range(1, 8))
            self.assertEqual([side.overrides for side in sides], [[], []])  # every key shows
            # The right clavicle copies the chest's rotation (as a deform bone
            # follows a control rig's): its keys do not show, and the bake says so.
            constraint = obj.pose.bones["clavicle.R"].constraints.new("COPY_ROTATION")
            constraint.target, constraint.subtarget = obj, "chest"
            rigging.bake(scene, sides, range(1, 8))
            right = {side.side: side for side in sides}[sik.Side.RIGHT]
            left = {side.side: side for side in sides}[sik.Side.LEFT]
            # (and the upper arm under it: its keys are relative to the clavicle as keyed)
            self.assertEqual([name for name, _ in right.overrides], ["clavicle.R", "upper_arm.R"])
            self.assertGreater(right.overrides[0][1], 1.0)
            self.assertEqual(left.overrides, [])
            print("  a constrained clavicle: %.1f deg off its keys, named" % right.overrides[0][1])
        finally:
            for side in sides:
                side.close()
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})  # keys written, a warning reported
        obj.shoulder_ik.all_actions = True
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})

    def test_rigs_share_one_solver_per_interpolation_and_side(self):
        obj = build_armature("Shared")
        configure(obj)
        first, second = addon.sides_of(obj), addon.sides_of(obj)
        try:
            solvers = dict(rigging._solvers)
            self.assertEqual(len(solvers), 2)  # the right and the left side's, once
            self.assertIs(rigging.shared_solver(sik.Interpolation.SEED_SQUAD, sik.Side.RIGHT),
                          solvers[(int(sik.Interpolation.SEED_SQUAD), int(sik.Side.RIGHT))])
            obj.shoulder_ik.interpolation = "SLERP"
            third = addon.sides_of(obj)
            self.assertEqual(len(rigging._solvers), 4)
            for side in third:
                side.close()
            rigging.release_solvers()
            self.assertEqual(rigging._solvers, {})
            # Rigs built before keep answering; the next rig builds its solver again.
            self.assertEqual(rigging.bake(bpy.context.scene, first, range(1, 3)), 2)
            again = addon.sides_of(obj)
            self.assertEqual(len(rigging._solvers), 2)
            for side in again:
                side.close()
        finally:
            for side in first + second:
                side.close()

    def test_bake_into_new_actions(self):
        obj = build_armature("Copies")
        animate(obj, arm_directions(6))
        configure(obj)
        original = obj.animation_data.action
        keys = rotation_keys(obj, "clavicle.R")
        frames = range(bpy.context.scene.frame_start, bpy.context.scene.frame_end + 1)
        before = read_pose(obj, POSE_NAMES, frames)
        obj.shoulder_ik.new_actions = True
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        self.assertEqual(obj.animation_data.action.name, original.name + " shoulders")
        self.assertEqual(sorted(rotation_keys(obj, "clavicle.R")), list(frames))
        worst_arm, worst_clavicle = bake_errors(sik, obj, before, read_pose(obj, POSE_NAMES, frames))
        self.assertLess(worst_arm, ARM_TOLERANCE)
        self.assertLess(worst_clavicle, CLAVICLE_TOLERANCE)
        rigging.assign_action(obj, original)
        self.assertEqual(rotation_keys(obj, "clavicle.R"), keys)  # the original as it was
        # Every action: each copied and baked, the originals untouched, the
        # active action's copy active after.
        obj = character_with_two_actions()
        configure(obj)
        obj.shoulder_ik.all_actions = obj.shoulder_ik.new_actions = True
        originals = {}
        for action in list(bpy.data.actions):
            rigging.assign_action(obj, action)
            originals[action.name] = rotation_keys(obj, "clavicle.L")
        rigging.assign_action(obj, bpy.data.actions["lower"])
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        self.assertEqual(obj.animation_data.action.name, "lower shoulders")
        self.assertEqual(sorted(action.name for action in bpy.data.actions),
                         ["lower", "lower shoulders", "raise", "raise shoulders"])
        for name, keys in originals.items():
            rigging.assign_action(obj, bpy.data.actions[name])
            self.assertEqual(rotation_keys(obj, "clavicle.L"), keys, name)
            rigging.assign_action(obj, bpy.data.actions[name + " shoulders"])
            start, end = (int(frame) for frame in bpy.data.actions[name].frame_range)
            self.assertEqual(sorted(rotation_keys(obj, "clavicle.L")), list(range(start, end + 1)), name)
        # A bake that fails after the copy was made (a fault injected into
        # the bake) leaves no copy behind and the active action as it was.
        rigging.assign_action(obj, bpy.data.actions["lower shoulders"])
        obj.shoulder_ik.all_actions = False
        bake = rigging.bake

        def failing(*_):
            raise rigging.RigError("an injected fault")

        rigging.bake = failing
        try:
            with self.assertRaisesRegex(RuntimeError, "an injected fault"):
                bpy.ops.shoulder_ik.bake()
        finally:
            rigging.bake = bake
        self.assertEqual(len(bpy.data.actions), 4)
        self.assertEqual(obj.animation_data.action.name, "lower shoulders")

    def test_a_bakes_keys_are_those_keyframe_insert_makes(self):
        # The bake keys each curve in bulk: its keys must be those that
        # keyframe_insert at every frame makes. A twin armature is keyed that
        # way with the bake's values; on both, each clavicle has a key already
        # at a baked frame (linear; the right one's handles free and moved
        # off, a curve the bake keys frame by frame) and one outside the
        # range (constant), which must stay as it was.
        twins = [build_armature(name) for name in ("Bulk", "Inserted")]
        scene = bpy.context.scene
        for obj in twins:
            bpy.context.view_layer.objects.active = obj
            animate(obj, arm_directions(5))
            for name in ("clavicle.R", "clavicle.L"):
                bone = obj.pose.bones[name]
                for frame in (3, 100):
                    bone.rotation_quaternion = Quaternion((0, 0, 1), math.radians(frame * 0.1))
                    bone.keyframe_insert("rotation_quaternion", frame=frame, group=bone.name)
            for curve in active_curves(obj):
                for point in curve.keyframe_points:
                    if '"clavicle.' in curve.data_path and round(point.co[0]) == 3:
                        point.interpolation = "LINEAR"
                    if '"clavicle.R"' in curve.data_path and round(point.co[0]) == 3:
                        point.handle_left_type = point.handle_right_type = "FREE"
                        point.handle_left = (point.handle_left[0], point.handle_left[1] + 0.05)
                    elif '"clavicle.' in curve.data_path and round(point.co[0]) == 100:
                        point.interpolation = "CONSTANT"
        scene.frame_end = 12  # not every key of the fixture: some stay outside the bake
        bulk, inserted = twins
        configure(bulk)
        frames = range(scene.frame_start, scene.frame_end + 1)
        sides = addon.sides_of(bulk)
        try:
            rigging.bake(scene, sides, frames)
            self.assertEqual([side.overrides for side in sides], [[], []])  # no bone taken for overridden
        finally:
            for side in sides:
                side.close()
        written = {'pose.bones["%s"].rotation_quaternion' % name
                   for name in ("clavicle.R", "upper_arm.R", "clavicle.L", "upper_arm.L")}
        baked = [curve for curve in active_curves(bulk) if curve.data_path in written]
        self.assertEqual(len(baked), 16)
        for frame in frames:
            for path in written:
                name = path.split('"')[1]
                values = []
                for index in range(4):
                    curve = next(c for c in baked if c.data_path == path and c.array_index == index)
                    values.append(next(p.co[1] for p in curve.keyframe_points if round(p.co[0]) == frame))
                inserted.pose.bones[name].rotation_quaternion = values
                inserted.pose.bones[name].keyframe_insert("rotation_quaternion", frame=frame, group=name)
        twin_curves = active_curves(inserted)
        compared = 0
        for curve in baked:
            twin = twin_curves.find(curve.data_path, index=curve.array_index)
            self.assertEqual(len(curve.keyframe_points), len(twin.keyframe_points), curve.data_path)
            self.assertEqual(getattr(curve.group, "name", None), getattr(twin.group, "name", None))
            for point, expected in zip(curve.keyframe_points, twin.keyframe_points):
                for field in ("co", "handle_left", "handle_right"):
                    for got, wanted in zip(getattr(point, field), getattr(expected, field)):
                        self.assertAlmostEqual(got, wanted, delta=1e-6, msg=(curve.data_path, field, point.co[0]))
                for field in ("interpolation", "handle_left_type", "handle_right_type", "type"):
                    self.assertEqual(getattr(point, field), getattr(expected, field), (curve.data_path, field, point.co[0]))
                compared += 1
        kept = [p.interpolation for c in baked if '"clavicle.' in c.data_path
                for p in c.keyframe_points if round(p.co[0]) in (3, 100)]
        self.assertEqual(sorted(kept), ["CONSTANT"] * 8 + ["LINEAR"] * 8)
        print("  bulk keys against keyframe_insert: %d keys alike on %d curves" % (compared, len(baked)))

    def test_bakes_every_selected_armature(self):
        armatures = [build_armature(name) for name in ("One", "Two")]
        poses = []
        for obj in armatures:
            bpy.context.view_layer.objects.active = obj
            animate(obj, arm_directions(5))
            configure(obj)
            obj.select_set(True)
        frames = range(bpy.context.scene.frame_start, bpy.context.scene.frame_end + 1)
        poses = [read_pose(obj, POSE_NAMES, frames) for obj in armatures]
        keys = [rotation_keys(obj, "clavicle.R") for obj in armatures]
        # One armature that cannot be rigged: neither is keyed, and the error names it.
        armatures[1].shoulder_ik.right.clavicle = "missing"
        bpy.context.view_layer.objects.active = armatures[0]
        with self.assertRaisesRegex(RuntimeError, "Two: the clavicle bone 'missing'"):
            bpy.ops.shoulder_ik.bake()
        self.assertEqual([rotation_keys(obj, "clavicle.R") for obj in armatures], keys)
        armatures[1].shoulder_ik.right.fill(armatures[1], "upper_arm.R")
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        for obj, before in zip(armatures, poses):
            self.assertEqual(sorted(rotation_keys(obj, "clavicle.R")), list(frames), obj.name)
            worst_arm, worst_clavicle = bake_errors(sik, obj, before, read_pose(obj, POSE_NAMES, frames))
            self.assertLess(worst_arm, ARM_TOLERANCE, obj.name)
            self.assertLess(worst_clavicle, CLAVICLE_TOLERANCE, obj.name)
        # Apply to Pose on both as well (no keys).
        self.assertEqual(bpy.ops.shoulder_ik.apply_pose(), {"FINISHED"})

    def test_reference_frame(self):
        # An A-pose frame of the T-pose armature as the reference pose: at
        # that frame the bake replays the animation's clavicle; elsewhere the
        # clavicle moves as with the rest pose as reference (the same
        # skeleton, T- or A-pose reference: rig mode moves it alike).
        directions = arm_directions(8)
        lines = {}
        for use_rest in (True, False):
            bpy.ops.wm.read_factory_settings(use_empty=True)
            obj = build_armature("Reference")
            animate(obj, directions, sway=False)
            frames = range(1, len(directions) + 2)
            before = read_pose(obj, POSE_NAMES, frames)
            configure(obj)
            obj.shoulder_ik.use_rest_reference = use_rest
            obj.shoulder_ik.reference_frame = 5
            bpy.context.scene.frame_set(2)
            self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
            self.assertEqual(bpy.context.scene.frame_current, 2)
            after = read_pose(obj, POSE_NAMES, frames)
            if not use_rest:
                for name in ("clavicle.R", "clavicle.L", "upper_arm.R", "upper_arm.L"):
                    self.assertLess(angle_between(before[5][name][0], after[5][name][0]), 1e-5, name)
                obj.shoulder_ik.live = True
                bpy.context.scene.frame_set(7)
                self.assertIn("rest pose as reference", addon.live.errors[obj.name_full])
                obj.shoulder_ik.live = False
            lines[use_rest] = [clavicle_line(obj, after[frame], "clavicle.R") for frame in frames]
        worst = max(abs((a[axis] - lines[True][4][axis]) - (b[axis] - lines[False][4][axis]))
                    for a, b in zip(lines[True], lines[False]) for axis in (0, 1))
        self.assertLess(worst, 1e-3)

    def test_scapula_bone(self):
        # A clavicle from the sternum to the acromion and a scapula bone from
        # there to the shoulder (found by its name from the upper arm): the
        # scapula follows the data's, the upper arm stays where it was put.
        obj = build_armature("Scapula", scapula=True)
        obj.pose.bones["scapula.L"].rotation_mode = "XZY"  # an Euler parent's rounding under the upper arm
        directions = arm_directions(10)
        animate(obj, directions)
        frames = range(1, len(directions) + 2)
        names = POSE_NAMES + ("scapula.R", "scapula.L")
        before = read_pose(obj, names, frames)
        configure(obj)
        self.assertEqual((obj.shoulder_ik.right.scapula, obj.shoulder_ik.left.scapula), ("scapula.R", "scapula.L"))
        self.assertEqual(obj.shoulder_ik.right.clavicle, "clavicle.R")
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        after = read_pose(obj, names, frames)
        worst = {"arm": 0.0, "clavicle": 0.0, "scapula": 0.0}
        for side, suffix in ((sik.Side.RIGHT, "R"), (sik.Side.LEFT, "L")):
            expected = expected_girdle(sik, obj, self.SIDES[side], side, 1.0, before, "scapula." + suffix)
            for frame in frames:
                worst["arm"] = max(worst["arm"], angle_between(before[frame]["upper_arm." + suffix][0],
                                                               after[frame]["upper_arm." + suffix][0]))
                worst["clavicle"] = max(worst["clavicle"], angle_between(expected[frame][0],
                                                                         after[frame]["clavicle." + suffix][0]))
                worst["scapula"] = max(worst["scapula"], angle_between(expected[frame][1],
                                                                       after[frame]["scapula." + suffix][0]))
        self.assertLess(worst["arm"], ARM_TOLERANCE)
        self.assertLess(worst["clavicle"], CLAVICLE_TOLERANCE)
        self.assertLess(worst["scapula"], CLAVICLE_TOLERANCE)
        turned = max(angle_between(after[frames[0]]["scapula.R"][0], after[frame]["scapula.R"][0]) for frame in frames)
        self.assertGreater(turned, math.radians(10.0))  # the scapula bone does move
        print("  scapula bones: upper arms within %.2e rad, clavicles %.2e, scapulae %.2e of the rig; "
              "the scapula turns up to %.1f deg" % (worst["arm"], worst["clavicle"], worst["scapula"],
                                                    math.degrees(turned)))
        # Without it named, the rig is the two-bone chain, which this skeleton is not.
        obj.shoulder_ik.right.scapula = ""
        with self.assertRaisesRegex(rigging.RigError, "must be a child of 'clavicle.R'"):
            addon.sides_of(obj)

    def test_turned_object_with_y_up_data(self):
        # An armature whose data stands on +Y with its object turned 90
        # degrees about X (as FBX imports of Mixamo characters come), the
        # same character and clip in the world as an unturned one: with the
        # axes taken from the object, both bake the same world rotations.
        directions = arm_directions(8)
        world = {}
        for turned in (False, True):
            bpy.ops.wm.read_factory_settings(use_empty=True)
            obj = build_armature("Turned" if turned else "Upright")
            turn = Matrix.Rotation(math.radians(90.0), 4, "X")
            if turned:
                obj.data.transform(turn.inverted())  # the rest pose in y-up data
                obj.matrix_world = turn
            into_data = turn.to_quaternion().inverted() if turned else Quaternion()
            animate(obj, [into_data @ direction for direction in directions], sway=False)
            configure(obj)
            self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
            frames = range(1, len(directions) + 2)
            pose = read_pose(obj, POSE_NAMES, frames)
            rotation = obj.matrix_world.to_quaternion()
            world[turned] = {frame: {name: rotation @ pose[frame][name][0] for name in POSE_NAMES}
                             for frame in frames}
        worst = max(angle_between(world[False][frame][name], world[True][frame][name])
                    for frame in world[False] for name in POSE_NAMES)
        self.assertLess(worst, 1e-5)
        print("  a turned object with y-up data: the same world rotations within %.2e rad" % worst)

    def test_all_actions(self):
        obj = character_with_two_actions()
        configure(obj)
        active = obj.animation_data.action
        bpy.context.scene.frame_end = 5  # not the range of either action
        obj.shoulder_ik.all_actions = True
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        self.assertEqual(obj.animation_data.action, active)
        for action in bpy.data.actions:
            obj.animation_data.action = action
            keys = rotation_keys(obj, "clavicle.R")
            self.assertEqual(sorted(keys), list(range(1, int(action.frame_range[1]) + 1)), action.name)
            moved = max(angle_between(Quaternion(keys[1]), Quaternion(key)) for key in keys.values())
            self.assertGreater(moved, math.radians(5.0), action.name)  # keyed by the bake, not the fixture's rest
        obj.animation_data.action = active

    def test_euler_keys_follow_a_spinning_arm(self):
        # An upper arm turning about itself 10 degrees a frame, 800 in all:
        # its Euler keys must wind on (each step near 10 degrees), not jump
        # back a turn where the angle passes 180 degrees.
        obj = build_armature("Spin")
        obj.pose.bones["upper_arm.R"].rotation_mode = "YXZ"  # the bone's own axis (y) first
        direction = Vector((-0.5, -0.2, -0.84)).normalized()
        animate(obj, [direction] * 80, sway=False, twist_deg=lambda index: 10.0 * index)
        configure(obj)
        self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
        keys = rotation_keys(obj, "upper_arm.R", "rotation_euler", 3)
        steps = [max(abs(a - b) for a, b in zip(keys[frame - 1], keys[frame])) for frame in range(3, 82)]
        self.assertLess(max(steps), math.radians(15.0))
        spread = max(abs(keys[81][axis] - keys[2][axis]) for axis in range(3))
        self.assertGreater(spread, math.radians(700.0))

    def test_apply_pose_sets_the_current_frame_only(self):
        obj = build_armature("Apply")
        animate(obj, arm_directions(6))
        configure(obj)
        bpy.context.scene.frame_set(10)
        before = read_pose(obj, POSE_NAMES, [10])
        keys = rotation_keys(obj, "clavicle.R")
        self.assertEqual(bpy.ops.shoulder_ik.apply_pose(), {"FINISHED"})
        bpy.context.view_layer.update()
        now = {name: obj.pose.bones[name].matrix.to_quaternion() for name in POSE_NAMES}
        expected = expected_clavicles(sik, obj, self.SIDES[sik.Side.RIGHT], sik.Side.RIGHT, 1.0, before)
        self.assertLess(angle_between(expected[10], now["clavicle.R"]), CLAVICLE_TOLERANCE)
        self.assertLess(angle_between(before[10]["upper_arm.R"][0], now["upper_arm.R"]), ARM_TOLERANCE)
        self.assertEqual(rotation_keys(obj, "clavicle.R"), keys)  # no keys written

    def test_panel_draws_existing_properties_and_operators(self):
        # The panel's draw against a stand-in layout (background Blender has
        # no interface) that checks every property and operator it names.
        test = self
        drawn = []
        labels = []

        class Layout:
            def prop(self, data, name, **_):
                test.assertIn(name, data.bl_rna.properties.keys(), name)
                drawn.append(name)

            def prop_search(self, data, name, search_data, search_name, **_):
                self.prop(data, name)
                test.assertIn(search_name, search_data.bl_rna.properties.keys())

            def operator(self, idname, **_):
                module, name = idname.split(".")
                test.assertTrue(hasattr(getattr(bpy.ops, module), name), idname)
                drawn.append(idname)
                return type("Properties", (), {})()

            def label(self, text="", **_):
                labels.append(text)

            def box(self):
                return self

            def row(self):
                return self

        obj = build_armature("Panel")
        panel = type("PanelInstance", (), {"layout": Layout()})()
        obj.shoulder_ik.reference_frame = 7
        for use_rest, scene_range in ((True, True), (False, False)):
            obj.shoulder_ik.use_rest_reference = use_rest
            obj.shoulder_ik.use_scene_range = scene_range
            addon.SHOULDER_IK_PT_panel.draw(panel, bpy.context)
        # The panel says which pose is the reference.
        self.assertEqual(labels, ["The rest pose is the reference pose.", "Frame 7's pose is the reference pose."])
        self.assertTrue(addon.SHOULDER_IK_PT_panel.poll(bpy.context))
        for name in ("reference_frame", "frame_start", "live", "weight", "shoulder_ik.bake"):
            self.assertIn(name, drawn)

    def test_version_is_the_library_package_version(self):
        with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "Cargo.toml")) as cargo:
            version = re.search(r'^version = "([0-9.]+)"$', cargo.read(), re.M).group(1)
        self.assertEqual(".".join(map(str, addon.bl_info["version"])), version)
        self.assertEqual(sik.version()[:2], addon.bl_info["version"][:2])

    def test_extension_manifest_agrees_with_the_add_on(self):
        import tomllib

        with open(os.path.join(os.path.dirname(os.path.abspath(addon.__file__)), "blender_manifest.toml"), "rb") as f:
            manifest = tomllib.load(f)
        self.assertEqual(manifest["version"], ".".join(map(str, addon.bl_info["version"])))
        self.assertEqual(manifest["id"], "shoulder_ik_blender")  # the module's name, which bake_clip.py looks for
        self.assertEqual(manifest["type"], "add-on")
        # Blender's platform names for the platforms whose library the add-on loads.
        systems, machines = {"linux": "linux", "win32": "windows"}, {"x86_64": "x64", "AMD64": "x64", "aarch64": "arm64"}
        staged = sorted("%s-%s" % (systems[system], machines[machine]) for system, machine in addon._LIBRARY_FOLDERS)
        self.assertEqual(sorted(manifest["platforms"]), staged)

    def test_detects_common_skeletons(self):
        skeletons = {
            "mixamo": ("mixamorig:Spine2", "mixamorig:{}Shoulder", "mixamorig:{}Arm", "mixamorig:{}ForeArm",
                       ("Right", "Left")),
            "unreal": ("spine_05", "clavicle_{}", "upperarm_{}", "lowerarm_{}", ("r", "l")),
            "metarig": ("spine.003", "shoulder.{}", "upper_arm.{}", "forearm.{}", ("R", "L")),
            # The clavicles hang from the neck: the chest is the neck's parent.
            "biped": ("Bip01 Spine2", "Bip01 {} Clavicle", "Bip01 {} UpperArm", "Bip01 {} Forearm", ("R", "L"),
                      "Bip01 Neck"),
            "character creator": ("CC_Base_Spine02", "CC_Base_{}_Clavicle", "CC_Base_{}_Upperarm",
                                  "CC_Base_{}_Forearm", ("R", "L")),
            "vroid": ("J_Bip_C_UpperChest", "J_Bip_{}_Shoulder", "J_Bip_{}_UpperArm", "J_Bip_{}_LowerArm",
                      ("R", "L")),
            "other case": ("Chest", "Shoulder_{}", "UpperArm_{}", "LowerArm_{}", ("R", "L")),
        }
        for kind, (chest, clavicle, upper_arm, forearm, (right, left), *neck) in skeletons.items():
            bpy.ops.wm.read_factory_settings(use_empty=True)
            names = {"chest": chest}
            for sign, suffix in ((-1, right), (1, left)):
                names[("clavicle", sign)] = clavicle.format(suffix)
                names[("upper_arm", sign)] = upper_arm.format(suffix)
                names[("forearm", sign)] = forearm.format(suffix)
            obj = build_armature(kind, names=names)
            # A twist bone beside the forearm, as many rigs have: not the forearm.
            bpy.ops.object.mode_set(mode="EDIT")
            bones = obj.data.edit_bones
            twist = bones.new("twist_" + right)
            arm = bones[upper_arm.format(right)]
            twist.head, twist.tail, twist.parent = arm.head, arm.head + (arm.tail - arm.head) * 0.5, arm
            if neck:
                bone = bones.new(neck[0])
                bone.head, bone.tail, bone.parent = bones[chest].tail, bones[chest].tail + Vector((0, 0, 0.1)), bones[chest]
                for suffix in (right, left):
                    bones[clavicle.format(suffix)].parent = bone
            bpy.ops.object.mode_set(mode="OBJECT")
            self.assertEqual(bpy.ops.shoulder_ik.detect_bones(), {"FINISHED"})
            settings = obj.shoulder_ik
            self.assertEqual((settings.right.chest, settings.right.clavicle, settings.right.upper_arm,
                              settings.right.forearm),
                             (chest, clavicle.format(right), upper_arm.format(right), forearm.format(right)), kind)
            self.assertEqual(settings.left.clavicle, clavicle.format(left), kind)
            self.assertEqual(settings.left.forearm, forearm.format(left), kind)
        bpy.ops.wm.read_factory_settings(use_empty=True)
        names = {"chest": "torso", ("clavicle", -1): "a", ("clavicle", 1): "b", ("upper_arm", -1): "c",
                 ("upper_arm", 1): "d", ("forearm", -1): "e", ("forearm", 1): "f"}
        build_armature("unknown", names=names)
        with self.assertRaisesRegex(RuntimeError, "no upper arms by a known name"):
            bpy.ops.shoulder_ik.detect_bones()

    def test_clavicles_hung_from_a_nodding_neck(self):
        # 3ds Max's Biped hangs the clavicles from the neck: the chest found
        # is the neck's parent, and a neck that nods does not move the baked
        # clavicles (the arms stay where the animation put them).
        results = []
        for nod_deg in (0.0, 25.0):
            bpy.ops.wm.read_factory_settings(use_empty=True)
            obj = build_armature("Biped")
            bpy.ops.object.mode_set(mode="EDIT")
            bones = obj.data.edit_bones
            neck = bones.new("neck")
            neck.head, neck.tail, neck.parent = bones["chest"].tail, bones["chest"].tail + Vector((0, 0, 0.1)), bones["chest"]
            for name in ("clavicle.R", "clavicle.L"):
                bones[name].parent = neck
            bpy.ops.object.mode_set(mode="OBJECT")
            directions = arm_directions(5)
            frames = range(1, len(directions) + 2)
            for frame in frames:  # the neck first: the fixture then puts the arms where it wants them in the armature
                obj.pose.bones["neck"].rotation_quaternion = Quaternion((1, 0, 0), math.radians(nod_deg * math.sin(frame)))
                obj.pose.bones["neck"].keyframe_insert("rotation_quaternion", frame=frame)
            bpy.context.scene.frame_set(1)
            animate(obj, directions)
            before = read_pose(obj, POSE_NAMES, frames)
            bpy.context.view_layer.objects.active = obj
            self.assertEqual(bpy.ops.shoulder_ik.detect_bones(), {"FINISHED"})
            self.assertEqual((obj.shoulder_ik.right.chest, obj.shoulder_ik.left.chest), ("chest", "chest"))
            self.assertEqual(bpy.ops.shoulder_ik.bake(), {"FINISHED"})
            after = read_pose(obj, POSE_NAMES, frames)
            worst_arm, worst_clavicle = bake_errors(sik, obj, before, after)
            self.assertLess(worst_arm, ARM_TOLERANCE)
            self.assertLess(worst_clavicle, CLAVICLE_TOLERANCE)
            results.append((before, after))

        def apart(index):  # the clavicles' farthest turn between the still and the nodding neck
            still, nodding = results[0][index], results[1][index]
            return max(angle_between(still[frame][name][0], nodding[frame][name][0])
                       for frame in still for name in ("clavicle.R", "clavicle.L"))

        print("  clavicles hung from a neck nodding 25 deg: %.1f deg apart before the bake, within %.2e rad after"
              % (math.degrees(apart(0)), apart(1)))
        self.assertGreater(apart(0), math.radians(10.0))  # the nod carries the unbaked clavicles
        self.assertLess(apart(1), CLAVICLE_TOLERANCE)

    def test_errors_say_what_to_fix_and_write_nothing(self):
        obj = build_armature("Errors")
        animate(obj, arm_directions(4))
        configure(obj)
        keys = rotation_keys(obj, "clavicle.R")
        obj.shoulder_ik.right.clavicle = "no such bone"
        with self.assertRaisesRegex(rigging.RigError, "clavicle bone 'no such bone'"):
            addon.sides_of(obj)
        with self.assertRaisesRegex(RuntimeError, "clavicle bone 'no such bone'"):
            bpy.ops.shoulder_ik.bake()
        obj.shoulder_ik.right.clavicle = "chest"  # not the upper arm's parent
        with self.assertRaisesRegex(rigging.RigError, "the upper arm 'upper_arm.R' must be a child of 'chest'"):
            addon.sides_of(obj)
        obj.shoulder_ik.right.fill(obj, "upper_arm.R")
        obj.shoulder_ik.right.forearm = "upper_arm.R"
        with self.assertRaisesRegex(rigging.RigError, "must be different bones"):
            addon.sides_of(obj)
        obj.shoulder_ik.right.fill(obj, "upper_arm.R")
        obj.data.bones["upper_arm.R"].use_inherit_rotation = False
        with self.assertRaisesRegex(rigging.RigError, "must inherit its parent's rotation"):
            addon.sides_of(obj)
        obj.data.bones["upper_arm.R"].use_inherit_rotation = True
        obj.shoulder_ik.up = "NEG_Y"  # the forward's opposite
        with self.assertRaisesRegex(rigging.RigError, "must be perpendicular"):
            addon.sides_of(obj)
        obj.shoulder_ik.up = "AUTO"
        # The elbow on the shoulder: the library refuses the rig, and says why.
        obj.shoulder_ik.right.fill(obj, "upper_arm.R")
        obj.shoulder_ik.right.forearm = "clavicle.L"
        bpy.ops.object.mode_set(mode="EDIT")
        bones = obj.data.edit_bones
        bones["clavicle.L"].head = bones["upper_arm.R"].head
        bpy.ops.object.mode_set(mode="OBJECT")
        with self.assertRaisesRegex(rigging.RigError, "upper_arm.R: .+"):
            addon.sides_of(obj)
        self.assertEqual(rotation_keys(obj, "clavicle.R"), keys)
        with self.assertRaisesRegex(rigging.RigError, "no bone named"):
            obj.shoulder_ik.right.fill(obj, "nothing")


def main():
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(AddonTest)
    result = unittest.TextTestRunner(verbosity=2, stream=sys.stdout).run(suite)
    if not result.wasSuccessful():
        raise SystemExit("blender add-on tests failed")


if __name__ == "__main__":
    run_script(main)
