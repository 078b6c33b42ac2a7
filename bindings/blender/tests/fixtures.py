# SPDX-License-Identifier: MIT OR Apache-2.0
"""Armatures, clips and measurements shared by the add-on's tests (run
inside Blender; nothing here imports the bindings, which each test hands in)."""

import math

import bpy
from mathutils import Matrix, Quaternion, Vector

CHEST_TOP = 1.45
SIDE_NAMES = {
    "RIGHT": ("chest", "clavicle.R", "upper_arm.R", "forearm.R"),
    "LEFT": ("chest", "clavicle.L", "upper_arm.L", "forearm.L"),
}
POSE_NAMES = ("chest", "clavicle.R", "clavicle.L", "upper_arm.R", "upper_arm.L")


def run_script(main, *arguments):
    """Runs a test script's ``main``. In a Python with Blender's bpy module
    (not the ``blender`` program) the process then ends at once, with
    status 1 after an exception: bpy 4.5's exit handlers can deadlock after
    file imports (a file-closing thread and its state's destructor wait on
    each other), so that a run would hang at exit, passed or failed."""
    if bpy.app.binary_path:
        main(*arguments)
        return
    import os
    import sys
    import traceback

    status = 0
    try:
        main(*arguments)
    except BaseException:
        traceback.print_exc()
        status = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)


def angle_between(a, b):
    """The angle of the rotation between two quaternions, in double precision
    (mathutils keeps floats: its dot product cannot resolve 1e-5 rad)."""
    aw, ax, ay, az = (float(c) for c in a)
    bw, bx, by, bz = (float(c) for c in b)
    w = aw * bw + ax * bx + ay * by + az * bz
    x = aw * bx - ax * bw - ay * bz + az * by
    y = aw * by + ax * bz - ay * bw - az * bx
    z = aw * bz - ax * by + ay * bx - az * bw
    return 2.0 * math.atan2(math.sqrt(x * x + y * y + z * z), abs(w))


def bone_layout(pose, sign, scapula=False):
    """Heads and tails of one side (sign -1: the right, at -X; +1: the left);
    with ``scapula``, the clavicle ends at the acromion and a scapula bone
    runs from there to the shoulder joint."""
    s = sign
    layout = {
        "clavicle": ((0.02 * s, -0.06, 1.42), (0.17 * s, 0.0, 1.45)),
    }
    if scapula:
        layout["clavicle"] = ((0.02 * s, -0.06, 1.42), (0.16 * s, -0.01, 1.48))
        layout["scapula"] = ((0.16 * s, -0.01, 1.48), (0.17 * s, 0.0, 1.45))
    shoulder = Vector((0.17 * s, 0.0, 1.45))
    if pose == "T":
        arm = Vector((s, 0.0, 0.0))
    else:  # an A-pose: 45 degrees down
        arm = Vector((s, 0.0, -1.0)).normalized()
    elbow = shoulder + 0.28 * arm
    wrist = elbow + 0.25 * arm
    layout["upper_arm"] = (tuple(shoulder), tuple(elbow))
    layout["forearm"] = (tuple(elbow), tuple(wrist))
    return layout


def build_armature(name, pose="T", names=None, rolls=(0.3, -1.1, 2.0, 0.7), scapula=False):
    """An armature root -> chest -> clavicle -> upper arm -> forearm per side
    (with ``scapula``, a scapula bone "scapula.R/L" between clavicle and upper arm)."""
    names = names or {
        "chest": "chest",
        ("clavicle", -1): "clavicle.R",
        ("clavicle", 1): "clavicle.L",
        ("upper_arm", -1): "upper_arm.R",
        ("upper_arm", 1): "upper_arm.L",
        ("forearm", -1): "forearm.R",
        ("forearm", 1): "forearm.L",
    }
    data = bpy.data.armatures.new(name)
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.mode_set(mode="EDIT")
    root = data.edit_bones.new("root")
    root.head, root.tail = (0, 0, 0.9), (0, 0, 1.1)
    chest = data.edit_bones.new(names["chest"])
    chest.head, chest.tail, chest.roll, chest.parent = (0, 0, 1.1), (0, 0, CHEST_TOP), rolls[0], root
    roles = ("clavicle", "scapula", "upper_arm", "forearm") if scapula else ("clavicle", "upper_arm", "forearm")
    for sign in (-1, 1):
        layout = bone_layout(pose, sign, scapula)
        parent = chest
        for index, role in enumerate(roles):
            bone = data.edit_bones.new(names.get((role, sign), "scapula." + ("R" if sign < 0 else "L")))
            bone.head, bone.tail = layout[role]
            bone.roll = rolls[index % 3 + 1] * sign  # mirrored rolls
            bone.parent = parent
            bone.use_connect = role != "clavicle"
            parent = bone
    bpy.ops.object.mode_set(mode="OBJECT")
    for pose_bone in obj.pose.bones:
        pose_bone.rotation_mode = "QUATERNION"
    return obj


def arm_directions(count=24):
    """Right-arm directions (armature space): frontal, scapular and forward
    raises from hanging to overhead, then a circle at 60 degrees."""
    directions = []
    for plane in (0.0, 30.0, 90.0):  # 0: lateral (frontal plane), 90: forward
        p = math.radians(plane)
        for i in range(count):
            elevation = math.radians(170.0 * i / (count - 1))
            horizontal = Vector((-math.cos(p), -math.sin(p), 0.0))
            directions.append(math.sin(elevation) * horizontal + Vector((0.0, 0.0, -math.cos(elevation))))
    for i in range(count):
        p = math.radians(-30.0 + 150.0 * i / count)
        e = math.radians(60.0)
        directions.append(Vector((-math.sin(e) * math.cos(p), -math.sin(e) * math.sin(p), -math.cos(e))))
    return directions


def animate(obj, directions, names=("upper_arm.R", "upper_arm.L"), clavicles=None, sway=True, twist_deg=None):
    """Keys frame 1 at the rest pose, then one frame per direction: the right
    arm along it, the left arm its mirror image, each with a twist, the
    chest swaying. Returns the frames' upper-arm rotations as keyed
    (armature space), read back from Blender's evaluated pose."""
    scene = bpy.context.scene
    pose = obj.pose.bones
    scene.frame_start, scene.frame_end = 1, len(directions) + 1
    for pose_bone in pose:
        pose_bone.keyframe_insert("rotation_quaternion", frame=1)
    rest = {name: obj.data.bones[name].matrix_local.to_quaternion() for name in names}
    chest_rest = obj.data.bones["chest"].matrix_local.to_quaternion()
    rest_dir = {name: (obj.data.bones[name].tail_local - obj.data.bones[name].head_local).normalized()
                for name in names}
    for index, direction in enumerate(directions):
        frame = index + 2
        scene.frame_set(frame)
        # The chest sways about the armature's X axis (which the left and right mirror alike).
        chest = pose["chest"]
        sway_rotation = Quaternion((1, 0, 0), math.radians(6.0) * math.sin(index * 0.4) if sway else 0.0)
        chest.matrix = Matrix.LocRotScale(chest.matrix.translation, sway_rotation @ chest_rest, Vector((1, 1, 1)))
        chest.keyframe_insert("rotation_quaternion", frame=frame)
        for clavicle in clavicles or ():
            pose[clavicle].rotation_quaternion = Quaternion((0, 0, 1), math.radians(4.0) * math.cos(index * 0.3))
            pose[clavicle].keyframe_insert("rotation_quaternion", frame=frame)
        bpy.context.view_layer.update()
        for name, sign in zip(names, (-1, 1)):
            wanted = direction if sign < 0 else Vector((-direction.x, direction.y, direction.z))
            swing = rest_dir[name].rotation_difference(wanted)
            turn = twist_deg(index) if twist_deg else 25.0 * math.sin(index * 0.25)
            twist = Quaternion(wanted, math.radians(turn) * -sign)
            rotation = twist @ swing @ rest[name]
            bone = pose[name]
            bone.matrix = Matrix.LocRotScale(bone.matrix.translation, rotation, Vector((1, 1, 1)))
            bpy.context.view_layer.update()
            if bone.rotation_mode == "QUATERNION":
                bone.keyframe_insert("rotation_quaternion", frame=frame)
            else:
                bone.keyframe_insert("rotation_euler", frame=frame)
    return read_pose(obj, POSE_NAMES, range(1, len(directions) + 2))


def keyed_armature(name, count):
    """A T-pose armature (build_armature) keyed with ``count`` directions of
    each raise (animate), made the active object: (the armature, its frames,
    read_pose of them before any bake)."""
    obj = build_armature(name)
    directions = arm_directions(count)
    animate(obj, directions)
    frames = range(1, len(directions) + 2)
    before = read_pose(obj, POSE_NAMES, frames)
    bpy.context.view_layer.objects.active = obj
    return obj, frames, before


def read_pose(obj, names, frames):
    """{frame: {bone: (rotation, head, tail)}} of Blender's evaluated pose, armature space."""
    scene = bpy.context.scene
    result = {}
    for frame in frames:
        scene.frame_set(frame)
        result[frame] = {
            name: (obj.pose.bones[name].matrix.to_quaternion(), obj.pose.bones[name].head.copy(),
                   obj.pose.bones[name].tail.copy())
            for name in names
        }
    return result


def expected_girdle(sik, obj, side_names, side, weight, before, scapula=None):
    """{frame: (clavicle, scapula or None)}: armature-space rotations by the
    library's rig, its reference pose read from the rest bones by this
    test's own code (with ``scapula``, the rig has that scapula bone)."""
    chest_name, clavicle_name, upper_arm_name, forearm_name = side_names
    bones = obj.data.bones
    desc = sik.RigDesc.default()
    desc.axes = sik.Axes.ISB
    desc.up = sik.Vec3(0.0, 0.0, 1.0)
    desc.forward = sik.Vec3(0.0, -1.0, 0.0)
    fields = [("thorax", chest_name), ("clavicle", clavicle_name), ("upper_arm", upper_arm_name)]
    if scapula:
        desc.flags = sik.RIG_HAS_SCAPULA
        fields.append(("scapula", scapula))
    for field, name in fields:
        q = bones[name].matrix_local.to_quaternion()
        getattr(desc, field).rotation = sik.Quat(q.x, q.y, q.z, q.w)
        getattr(desc, field).position = sik.Vec3(*bones[name].head_local)
    desc.elbow = sik.Vec3(*bones[forearm_name].head_local)
    result = {}
    with sik.Solver(side=side) as solver, sik.Rig(solver, desc) as rig:
        for frame, bones_now in before.items():
            chest = bones_now[chest_name][0]
            clavicle_local = chest.inverted() @ bones_now[clavicle_name][0]
            arm = bones_now[upper_arm_name][0]
            out = rig.evaluate((chest.x, chest.y, chest.z, chest.w), (arm.x, arm.y, arm.z, arm.w),
                               (clavicle_local.x, clavicle_local.y, clavicle_local.z, clavicle_local.w), weight)
            c, p = out.clavicle_local, out.scapula_local
            clavicle = chest @ Quaternion((c.w, c.x, c.y, c.z))
            result[frame] = (clavicle, clavicle @ Quaternion((p.w, p.x, p.y, p.z)) if scapula else None)
    return result


def expected_clavicles(sik, obj, side_names, side, weight, before):
    """{frame: the clavicle's armature-space rotation} by the library's rig (:func:`expected_girdle`)."""
    return {frame: girdle[0] for frame, girdle in expected_girdle(sik, obj, side_names, side, weight, before).items()}


def bake_errors(sik, obj, before, after, weights=(1.0, 1.0)):
    """(upper arms' worst turn from ``before``, clavicles' worst turn from the
    library's rig at each side's weight), in rad, over both sides and every
    frame of ``before`` and ``after`` (read_pose of the clip before and after a bake)."""
    worst_arm = worst_clavicle = 0.0
    for (key, side), weight in zip((("RIGHT", sik.Side.RIGHT), ("LEFT", sik.Side.LEFT)), weights):
        names = SIDE_NAMES[key]
        expected = expected_clavicles(sik, obj, names, side, weight, before)
        for frame in before:
            worst_arm = max(worst_arm, angle_between(before[frame][names[2]][0], after[frame][names[2]][0]))
            worst_clavicle = max(worst_clavicle, angle_between(expected[frame], after[frame][names[1]][0]))
    return worst_arm, worst_clavicle


def active_curves(obj):
    """The F-curves the object's active action plays on it: in Blender 4.4
    and later those of the slot assigned (5.0 has no ``action.fcurves``)."""
    animation = obj.animation_data
    if not hasattr(animation, "action_slot"):
        return animation.action.fcurves
    from bpy_extras import anim_utils
    channelbag = anim_utils.action_get_channelbag_for_slot(animation.action, animation.action_slot)
    return channelbag.fcurves if channelbag else []


def rotation_keys(obj, bone_name, path="rotation_quaternion", width=4):
    fcurves = active_curves(obj)
    if not fcurves:
        return {}
    curves = [fcurves.find('pose.bones["%s"].%s' % (bone_name, path), index=i) for i in range(width)]
    if any(curve is None for curve in curves):
        return {}
    frames = sorted({int(point.co[0]) for point in curves[0].keyframe_points})
    return {frame: tuple(curve.evaluate(frame) for curve in curves) for frame in frames}


def clavicle_line(obj, bones_now, clavicle):
    """The clavicle bone's elevation and retraction (degrees) from head to
    tail, in the chest's frame as it stood in the rest pose (up +Z, facing
    -Y), where rig mode adds the data's changes."""
    chest_now = bones_now["chest"][0]
    chest_rest = obj.data.bones["chest"].matrix_local.to_quaternion()
    _, head, tail = bones_now[clavicle]
    line = (chest_now @ chest_rest.inverted()).inverted() @ (tail - head)
    elevation = math.degrees(math.asin(line.z / line.length))
    backward = math.degrees(math.atan2(line.y, abs(line.x)))  # +Y is behind a character facing -Y
    return elevation, backward


def character_with_two_actions():
    """The fixtures' T-pose character with a "raise" and a "lower" action,
    and a mesh (a box around the chest) skinned to it."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    obj = build_armature("Character")
    mesh = bpy.data.meshes.new("Body")
    corners = [(x, y, z) for x in (-0.2, 0.2) for y in (-0.1, 0.1) for z in (1.1, 1.45)]
    mesh.from_pydata(corners, [], [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)])
    body = bpy.data.objects.new("Body", mesh)
    bpy.context.scene.collection.objects.link(body)
    body.parent = obj
    body.modifiers.new("Armature", "ARMATURE").object = obj
    body.vertex_groups.new(name="chest").add(range(8), 1.0, "REPLACE")
    animate(obj, arm_directions(8))
    obj.animation_data.action.name = "raise"
    obj.animation_data.action = None
    for pose_bone in obj.pose.bones:
        pose_bone.rotation_quaternion = (1.0, 0.0, 0.0, 0.0)
    animate(obj, arm_directions(5)[::-1])
    obj.animation_data.action.name = "lower"
    return obj
