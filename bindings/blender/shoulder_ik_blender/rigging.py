# SPDX-License-Identifier: MIT OR Apache-2.0
"""Rig mode on a Blender armature: the bones of a side, its reference pose,
and the clavicle and upper-arm rotations baked into keyframes.

Everything here is in the armature's own space (Blender's "pose space"),
rig mode's model space: the object's transform plays no part but for the
character's up and forward taken from it (``AUTO``). Blender's
quaternions are (w, x, y, z); the library's are (x, y, z, w): the two
helpers below are the only places that convert.

A pose bone's rotation property (its ``matrix_basis``) is relative to its
rest pose in its parent, so that with P the parent's pose rotation and R the
bone's rest rotation relative to the parent's rest, the bone's pose rotation
is ``P · R · basis``. Rig mode returns engine locals (``P⁻¹ · pose``), so the
rotation written is ``basis = R⁻¹ · local``.
"""

import contextlib
import math

import bpy
from mathutils import Quaternion, Vector

try:  # the add-on as staged: the bindings beside this file
    from . import shoulder_ik as sik
except ImportError:  # the repository: bindings/python on sys.path
    import shoulder_ik as sik

# The axes of the armature's space a character's up and forward may take,
# or "AUTO": Blender's world up (+Z) and forward (-Y: its front view looks
# along +Y, so a character made facing it faces -Y) carried into the
# armature's space by the object's rotation, which is right both for
# armatures made in Blender and for imports that keep a file's y up in the
# armature and turn the object (as FBX imports of Mixamo characters do).
# A clip imported in its own axes with the object unturned (BVH, by
# examples/bake_clip.py) needs them named: up +Y, forward +Z mostly.
AUTO = "AUTO"
AXES = {
    "POS_X": (1.0, 0.0, 0.0),
    "NEG_X": (-1.0, 0.0, 0.0),
    "POS_Y": (0.0, 1.0, 0.0),
    "NEG_Y": (0.0, -1.0, 0.0),
    "POS_Z": (0.0, 0.0, 1.0),
    "NEG_Z": (0.0, 0.0, -1.0),
}

INTERPOLATIONS = {
    "SEED_SQUAD": sik.Interpolation.SEED_SQUAD,
    "SLERP": sik.Interpolation.SLERP,
    "C1_SQUAD": sik.Interpolation.C1_SQUAD,
}


class RigError(Exception):
    """A side that cannot be rigged or baked, with what to fix."""


# Above 0 while a bake steps through frames: the live preview (live.py)
# then leaves the pose alone, so that the bake reads the animation itself.
baking = 0

# One solver per interpolation and side for every rig: building one fits its
# fast paths (tens of milliseconds), a rig takes microseconds and keeps its
# own reference to the solver's data, so the live preview's rigs, rebuilt on
# every change of a setting, and a bake of many armatures build none again.
# Closed when the add-on is unregistered.
_solvers = {}


def shared_solver(interpolation, side):
    """The solver every rig of ``interpolation`` (a ``sik.Interpolation``)
    and ``side`` is built on, made on first use."""
    key = (int(interpolation), int(side))
    solver = _solvers.get(key)
    if solver is None:
        solver = _solvers[key] = sik.Solver(interpolation=interpolation, side=side)
    return solver


def release_solvers():
    """Closes the shared solvers (rigs built on them keep working)."""
    for solver in _solvers.values():
        solver.close()
    _solvers.clear()

# What the live preview wrote: {(armature name, bone name): (rotation
# property, its value before, the value written)}. The animation sets an
# animated bone again on every frame change, but a bone without keys keeps
# what was written: :func:`restore_preview_writes` puts those back, so
# that a frame read is the animation's pose, not the preview's last one.
preview_writes = {}


def rotation_value(pose_bone):
    """(the rotation property of the bone's rotation mode, its value)."""
    path = {"QUATERNION": "rotation_quaternion", "AXIS_ANGLE": "rotation_axis_angle"}.get(
        pose_bone.rotation_mode, "rotation_euler")
    return path, tuple(getattr(pose_bone, path))


def restore_preview_writes(armature=None):
    """Puts back the values the live preview replaced on bones that still
    hold what it wrote (nothing set them since: neither the animation nor a
    user), on ``armature`` or on every armature; forgets the rest. Returns
    whether any bone was put back."""
    restored = False
    for key, (path, before, written) in list(preview_writes.items()):
        if armature is not None and key[0] != armature.name_full:
            continue
        del preview_writes[key]
        obj = bpy.data.objects.get(key[0])
        bone = obj.pose.bones.get(key[1]) if obj is not None and obj.pose else None
        if bone is not None and rotation_value(bone) == (path, written):
            setattr(bone, path, before)
            restored = True
    return restored


@contextlib.contextmanager
def reading_frames(scene):
    """A block that steps the scene through frames to read the animation:
    the live preview's writes on bones without keys are put back first and
    the preview leaves the pose alone meanwhile (:data:`baking`), and the
    scene's frame is restored after, error or not."""
    global baking
    current = scene.frame_current, scene.frame_subframe
    restore_preview_writes()
    baking += 1
    try:
        yield
    finally:
        scene.frame_set(current[0], subframe=current[1])
        baking -= 1


def to_sik(q):
    """A Blender quaternion as the library's (x, y, z, w)."""
    return (q.x, q.y, q.z, q.w)


def from_sik(q):
    """The library's (x, y, z, w) as a Blender quaternion."""
    return Quaternion((q.w, q.x, q.y, q.z))


class SideBones:
    """The bones rig mode needs for one side, by name: chest, clavicle,
    upper arm, forearm, and optionally a scapula bone between clavicle and
    upper arm ("" or None: none)."""

    def __init__(self, chest, clavicle, upper_arm, forearm, scapula=None):
        self.chest = chest
        self.clavicle = clavicle
        self.upper_arm = upper_arm
        self.forearm = forearm
        self.scapula = scapula or None

    @staticmethod
    def from_upper_arm(armature, upper_arm):
        """The chain around an upper arm: its parent the clavicle (or the
        scapula, when its name says "scap", and the clavicle its parent), the
        clavicle's parent the chest, its child nearest its tail the forearm."""
        bone = armature.data.bones.get(upper_arm)
        if bone is None:
            raise RigError("no bone named %r" % upper_arm)
        scapula = bone.parent if bone.parent and "scap" in bone.parent.name.lower() else None
        clavicle = scapula.parent if scapula else bone.parent
        chest = clavicle.parent if clavicle else None
        if chest is not None and "neck" in chest.name.lower() and chest.parent is not None:
            # Clavicles hung from the neck (3ds Max's Biped): the chest is the
            # neck's parent, so that the thorax does not nod with the head.
            chest = chest.parent
        if clavicle is None or chest is None:
            raise RigError("%r needs a parent (the clavicle) and a grandparent (the chest)" % upper_arm)
        if not bone.children:
            raise RigError("%r has no child bone (the forearm)" % upper_arm)
        # The child nearest the upper arm's tail is the forearm (not a twist bone beside it).
        forearm = min(bone.children, key=lambda child: (child.head_local - bone.tail_local).length)
        return SideBones(chest.name, clavicle.name, bone.name, forearm.name, scapula.name if scapula else None)

    def written(self):
        """The bones a bake or the preview writes: clavicle, scapula if any, upper arm."""
        return [self.clavicle] + ([self.scapula] if self.scapula else []) + [self.upper_arm]

    def roles(self):
        """(role, bone name) of every bone, the scapula only when there is one."""
        roles = [("chest", self.chest), ("clavicle", self.clavicle)]
        if self.scapula:
            roles.append(("scapula", self.scapula))
        return roles + [("upper_arm", self.upper_arm), ("forearm", self.forearm)]

    def check(self, armature):
        """Every bone present, and the chain rig mode assumes: the upper arm
        a child of the clavicle (or of the scapula, a child of the clavicle),
        each rotating with its parent."""
        bones = armature.data.bones
        for role, name in self.roles():
            if not name or bones.get(name) is None:
                raise RigError("the %s bone %r is not in %r" % (role.replace("_", " "), name, armature.name))
        chain = [("upper_arm", self.scapula or self.clavicle)] + ([("scapula", self.clavicle)] if self.scapula else [])
        for role, parent in chain:
            child = bones[getattr(self, role)]
            if child.parent is None or child.parent.name != parent:
                raise RigError("the %s %r must be a child of %r" % (role.replace("_", " "), child.name, parent))
        names = [name for _, name in self.roles()]
        if len(set(names)) != len(names):
            raise RigError("the chest, clavicle, %supper arm and forearm must be different bones"
                           % ("scapula, " if self.scapula else ""))
        for role, name in self.roles()[1:-1]:
            if not bones[name].use_inherit_rotation:  # its rotation property would not be relative to its parent
                raise RigError("the %s %r must inherit its parent's rotation (Bone > Relations)"
                               % (role.replace("_", " "), name))


# Names of upper arms in common skeletons, right side first, matched
# without regard to case: Blender's metarig and Rigify, Mixamo, Unreal's
# mannequin, 3ds Max's Biped, Character Creator, VRoid, and generic ones.
UPPER_ARM_NAMES = (
    ("upper_arm.R", "upper_arm.L"),
    ("DEF-upper_arm.R", "DEF-upper_arm.L"),
    ("mixamorig:RightArm", "mixamorig:LeftArm"),
    ("upperarm_r", "upperarm_l"),
    ("Bip01 R UpperArm", "Bip01 L UpperArm"),
    ("Bip001 R UpperArm", "Bip001 L UpperArm"),
    ("CC_Base_R_Upperarm", "CC_Base_L_Upperarm"),
    ("J_Bip_R_UpperArm", "J_Bip_L_UpperArm"),
    ("RightArm", "LeftArm"),
    ("RightUpperArm", "LeftUpperArm"),
    ("UpperArm.R", "UpperArm.L"),
    ("arm.R", "arm.L"),
)


def find_upper_arms(armature):
    """The right and left upper arms' names by the conventions above
    (either case), or None each."""
    names = {}
    for bone in armature.data.bones:
        names.setdefault(bone.name.lower(), bone.name)
    for right, left in UPPER_ARM_NAMES:
        if right.lower() in names and left.lower() in names:
            return names[right.lower()], names[left.lower()]
    return None, None


def pose_reference(armature, bones):
    """The pose as evaluated now, as a reference pose for
    :func:`reference_desc`: {bone: (armature-space rotation, head)}."""
    pose = armature.pose.bones
    return {name: (pose[name].matrix.to_quaternion(), pose[name].head.copy()) for _, name in bones.roles()}


def character_axes(armature, up=AUTO, forward=AUTO):
    """The character's up and forward in the armature's space, as vectors,
    for axis names of :data:`AXES` or :data:`AUTO`."""
    world = armature.matrix_world.to_quaternion().inverted()
    vectors = []
    for name, world_axis in ((up, (0.0, 0.0, 1.0)), (forward, (0.0, -1.0, 0.0))):
        if name == AUTO:
            vectors.append(tuple(world @ Vector(world_axis)))
        elif name in AXES:
            vectors.append(AXES[name])
        else:
            raise RigError("up and forward must be AUTO or among %s" % ", ".join(AXES))
    if abs(sum(a * b for a, b in zip(*vectors))) > 1e-6:
        raise RigError("the character's up (%s) and forward (%s) must be perpendicular" % (up, forward))
    return vectors


def reference_desc(armature, bones, forward=AUTO, up=AUTO, reference=None):
    """The side's reference pose for rig mode: the armature's rest pose, or
    ``reference`` (from :func:`pose_reference`, a frame the character holds)."""
    bones.check(armature)
    up_vector, forward_vector = character_axes(armature, up, forward)
    if reference is None:
        rest = armature.data.bones
        reference = {name: (rest[name].matrix_local.to_quaternion(), rest[name].head_local)
                     for _, name in bones.roles()}
    desc = sik.RigDesc.default()
    desc.axes = sik.Axes.ISB  # right-handed, as Blender; up and forward given below
    desc.up = sik.Vec3(*up_vector)
    desc.forward = sik.Vec3(*forward_vector)
    fields = [("thorax", bones.chest), ("clavicle", bones.clavicle), ("upper_arm", bones.upper_arm)]
    if bones.scapula:
        desc.flags = sik.RIG_HAS_SCAPULA
        fields.append(("scapula", bones.scapula))
    for field, name in fields:
        rotation, head = reference[name]
        getattr(desc, field).rotation = sik.Quat(*to_sik(rotation))
        getattr(desc, field).position = sik.Vec3(*head)
    desc.elbow = sik.Vec3(*reference[bones.forearm][1])
    return desc


def _rest_in_parent(bone):
    """R: the bone's rest rotation relative to its parent's rest."""
    own = bone.matrix_local.to_quaternion()
    if bone.parent is None:
        return own
    return bone.parent.matrix_local.to_quaternion().inverted() @ own


class SideRig:
    """One side of an armature in rig mode: its bones, rig and weight
    (``reference``: see :func:`reference_desc`; the rest pose by default)."""

    def __init__(self, armature, bones, side, interpolation="SEED_SQUAD", forward=AUTO, up=AUTO, weight=1.0,
                 reference=None):
        if not 0.0 <= weight <= 1.0:
            raise RigError("the weight must be within 0 and 1 (got %r)" % weight)
        try:
            method = INTERPOLATIONS[interpolation]
        except KeyError:
            raise RigError("interpolation must be one of %s" % ", ".join(INTERPOLATIONS)) from None
        desc = reference_desc(armature, bones, forward, up, reference)
        self.armature = armature
        self.bones = bones
        self.side = side
        self.weight = weight
        self.overrides = []  # set by bake()
        rest = armature.data.bones
        self._clavicle_rest = _rest_in_parent(rest[bones.clavicle])
        self._upper_arm_rest = _rest_in_parent(rest[bones.upper_arm])
        self._scapula_rest = _rest_in_parent(rest[bones.scapula]) if bones.scapula else None
        self._clavicle_parent = rest[bones.clavicle].parent.name if rest[bones.clavicle].parent else None
        try:
            self._rig = sik.Rig(shared_solver(method, side), desc)
        except sik.ShoulderIkError as error:
            raise RigError("%s: %s" % (bones.upper_arm, error.message)) from None

    def close(self):
        self._rig.close()

    def read_frame(self):
        """This frame's rig input from the evaluated pose (after animation and
        constraints), with the clavicle's parent's rotation, which the
        clavicle's rotation property is relative to."""
        pose = self.armature.pose.bones
        chest = pose[self.bones.chest].matrix.to_quaternion()
        clavicle = pose[self.bones.clavicle].matrix.to_quaternion()
        upper_arm = pose[self.bones.upper_arm].matrix.to_quaternion()
        if self._clavicle_parent is None:
            parent = Quaternion()
        else:  # the chest, or a bone between it and the clavicle
            parent = pose[self._clavicle_parent].matrix.to_quaternion()
        rig_input = sik.RigInput(
            sik.Quat(*to_sik(chest)),
            sik.Quat(*to_sik(upper_arm)),
            sik.Quat(*to_sik(chest.inverted() @ clavicle)),
            self.weight,
        )
        return Frame(rig_input, chest, parent)

    def evaluate(self, frames):
        """Rig outputs for a list of frames (one batch call)."""
        try:
            return self._rig.evaluate_batch([frame.rig_input for frame in frames])
        except sik.ShoulderIkError as error:
            raise RigError("%s: %s" % (self.bones.upper_arm, error.message)) from None

    def write(self, frame, output, previous=(None, None, None)):
        """Sets the clavicle, the scapula if any and the upper arm for a
        frame's output (a bake keys them after: :func:`_key_frames`); returns
        their rotations (clavicle, scapula or None, upper arm) for the next
        frame's ``previous``.

        Down the chain, each bone is set against its parent as stored (read
        back after its rotation mode rounds it), so that an Euler or
        axis-angle parent's rounding does not move the bones under it: the
        clavicle and the scapula to the rig's, the upper arm to where the
        animation put it."""
        pose = self.armature.pose.bones
        written = [None, None, None]
        parent_pose = frame.clavicle_parent
        for index, name, rest_in_parent, wanted in self._targets(frame, output):
            bone = pose[name]
            basis = ((parent_pose @ rest_in_parent).inverted() @ wanted).normalized()
            written[index] = _write_rotation(bone, basis, previous[index])
            parent_pose = parent_pose @ rest_in_parent @ bone.matrix_basis.to_quaternion()
        return tuple(written)

    def _targets(self, frame, output):
        """(index in write's result, bone, its rest in its parent, its wanted
        armature-space rotation) down the chain, for a frame's output."""
        clavicle_pose = frame.chest @ from_sik(output.clavicle_local)
        chain = [(0, self.bones.clavicle, self._clavicle_rest, clavicle_pose)]
        if self.bones.scapula:
            chain.append((1, self.bones.scapula, self._scapula_rest, clavicle_pose @ from_sik(output.scapula_local)))
        chain.append((2, self.bones.upper_arm, self._upper_arm_rest, from_sik(frame.rig_input.upper_arm)))
        return chain

    def overridden(self, frame, output):
        """[(bone, degrees)]: the bones whose evaluated pose now is not what
        :meth:`write` set for this frame's output (a constraint or a driver
        sets their rotation on top of the keys: Copy Transforms from a
        control rig, say), by how far they are off."""
        pose = self.armature.pose.bones
        off = []
        for _, name, _, wanted in self._targets(frame, output):
            angle = _angle_between(pose[name].matrix.to_quaternion(), wanted)
            if angle > OVERRIDE_TOLERANCE:
                off.append((name, math.degrees(angle)))
        return off


# How far (rad) a bone's evaluated pose may lie from what was keyed before
# something else is taken to set it: Blender's float matrices and an Euler
# or axis-angle bone's rounding stay within about 1e-6.
OVERRIDE_TOLERANCE = 1e-4


class Frame:
    """One frame of a side as read: the rig's input, and the chest's and
    the clavicle's parent's pose rotations (Blender quaternions)."""

    def __init__(self, rig_input, chest, clavicle_parent):
        self.rig_input = rig_input
        self.chest = chest
        self.clavicle_parent = clavicle_parent


def _angle_between(a, b):
    """The angle (rad) of the rotation between two quaternions, from their
    chord (as unit 4-vectors, in double precision): well conditioned near
    0, where an arccosine of their dot product turns the float rounding of
    Blender's quaternions (1e-7) into 5e-4 rad."""
    a = [float(c) for c in a]
    b = [float(c) for c in b]
    a_length, b_length = math.sqrt(sum(c * c for c in a)), math.sqrt(sum(c * c for c in b))
    a = [c / a_length for c in a]
    b = [c / b_length for c in b]
    chord = min(math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b))), math.sqrt(sum((x + y) ** 2 for x, y in zip(a, b))))
    return 4.0 * math.asin(min(1.0, chord / 2.0))


def _write_rotation(pose_bone, rotation, previous):
    """Sets a pose bone's rotation in its own rotation mode. ``previous``:
    what the call before returned (None at the first frame), so that
    consecutive frames do not flip between a quaternion and its negative,
    nor between equivalent Euler angles. Returns what it wrote (a
    quaternion, or the Euler angles)."""
    mode = pose_bone.rotation_mode
    if mode in ("QUATERNION", "AXIS_ANGLE") and previous is not None and rotation.dot(previous) < 0.0:
        rotation = -rotation
    if mode == "QUATERNION":
        pose_bone.rotation_quaternion = rotation
        written = rotation
    elif mode == "AXIS_ANGLE":
        # In double precision: mathutils' to_axis_angle takes an arccosine
        # of w in floats, which loses small angles (1e-5 rad at a few degrees).
        w, x, y, z = (float(c) for c in rotation)
        length = math.sqrt(x * x + y * y + z * z)
        angle = 2.0 * math.atan2(length, w)
        axis = (x / length, y / length, z / length) if length > 0.0 else (0.0, 1.0, 0.0)
        pose_bone.rotation_axis_angle = (angle,) + axis
        written = rotation
    else:
        # Compatible with the angles written last (not with the previous
        # rotation's own angles, which may lie a turn away from them).
        compatible = previous if previous is not None else pose_bone.rotation_euler
        pose_bone.rotation_euler = rotation.to_euler(mode, compatible)
        written = pose_bone.rotation_euler.copy()
    return written


def bake(scene, sides, frames):
    """Bakes every side's clavicle and upper arm into keys at ``frames``.

    All frames are read first (the animation as it is), then evaluated in
    one batch per side, then keyed, so what is written never feeds what is
    read. Returns the number of frames keyed. The scene's frame is restored.
    Each side's ``overrides`` then lists the bones that do not show their
    keys at the first frame (:meth:`SideRig.overridden`; empty when all do).
    """
    frames = list(frames)
    if not frames:
        raise RigError("no frames to bake")
    read = {id(side): [] for side in sides}
    with reading_frames(scene):
        for frame in frames:
            scene.frame_set(frame)
            for side in sides:
                read[id(side)].append(side.read_frame())
        outputs = {id(side): side.evaluate(read[id(side)]) for side in sides}
    for side in sides:
        previous = (None, None, None)
        pose = side.armature.pose.bones
        keyed = {name: (rotation_value(pose[name])[0], []) for name in side.bones.written()}
        for side_frame, output in zip(read[id(side)], outputs[id(side)]):
            previous = side.write(side_frame, output, previous)
            for name, (_, values) in keyed.items():
                values.append(rotation_value(pose[name])[1])
        for name, (path, values) in keyed.items():
            _key_frames(side.armature, pose[name], path, frames, values)
    # The keys must show: at the first frame, each bone evaluated as keyed.
    with reading_frames(scene):
        scene.frame_set(frames[0])
        for side in sides:
            side.overrides = side.overridden(read[id(side)][0], outputs[id(side)][0])
    # Evaluated again, so that the pose shows the keys just written.
    scene.frame_set(scene.frame_current, subframe=scene.frame_subframe)
    return len(frames)


# Keys closer than this (frames) are one key, as Blender's own insertion takes them.
_SAME_FRAME = 0.01


def _key_frames(armature, pose_bone, path, frames, values):
    """Keys the bone's rotation property ``path`` at each of ``frames`` to
    the values (one tuple per frame), as ``keyframe_insert`` at every frame
    would, but in a few calls per curve rather than one per key (a bake of
    long clips spent most of its time in them): a key already at a frame
    gets the new value with its handles moved by as much (its interpolation
    and handle types kept), the others are added with the preferences'
    interpolation and handle type, and keys at other frames stay. A curve
    with a free or aligned handle is keyed by ``keyframe_insert`` itself,
    frame by frame: inserting a key rescales such handles of the keys
    beside it, which recomputing the curve's handles does not."""
    setattr(pose_bone, path, values[0])
    pose_bone.keyframe_insert(path, frame=frames[0], group=pose_bone.name)  # the curves, where Blender keeps them
    curves = active_curves(armature)
    data_path = pose_bone.path_from_id(path)
    preferences = bpy.context.preferences.edit
    for index in range(len(values[0])):
        curve = curves.find(data_path, index=index)
        points = curve.keyframe_points
        if any({point.handle_left_type, point.handle_right_type} & {"FREE", "ALIGNED"} for point in points):
            for frame, value in zip(frames[1:], values[1:]):
                setattr(pose_bone, path, value)
                pose_bone.keyframe_insert(path, index=index, frame=frame, group=pose_bone.name)
            continue
        count = len(points)
        fields = {}
        for field in ("co", "handle_left", "handle_right"):
            fields[field] = [0.0] * (2 * count)
            points.foreach_get(field, fields[field])
        co, left, right = fields["co"], fields["handle_left"], fields["handle_right"]
        existing = {}
        for point in range(count):
            nearest = round(co[2 * point])
            if abs(co[2 * point] - nearest) < _SAME_FRAME:
                existing[nearest] = point
        # In time order, as keyframe_insert frame by frame: a new key takes
        # the interpolation of the key before it (the preferences' without one).
        keys = sorted([(co[2 * point], 0, point, None) for point in range(count)]
                      + [(float(frame), 1, None, value[index]) for frame, value in zip(frames, values)])
        added, interpolation = [], preferences.keyframe_new_interpolation_type
        for frame, _, point, value in keys:
            if point is not None:  # a key there: kept, its value replaced if the frame is baked
                interpolation = points[point].interpolation
            elif frame in existing:
                point = existing[frame]
                delta = value - co[2 * point + 1]
                co[2 * point + 1] += delta
                left[2 * point + 1] += delta
                right[2 * point + 1] += delta
            else:
                added.append((frame, value, interpolation))
        points.add(len(added))
        for frame, value, _ in added:
            co += (frame, value)
            left += (frame, value)
            right += (frame, value)
        for field in ("co", "handle_left", "handle_right"):
            points.foreach_set(field, fields[field])
        for point, (_, _, interpolation) in zip(points[count:], added):
            point.interpolation = interpolation
            point.handle_left_type = point.handle_right_type = preferences.keyframe_new_handle_type
        curve.update()  # sorted, handles computed


def active_curves(armature):
    """The F-curves of the armature's active action that play on it (in
    Blender 4.4 and later, its assigned slot's)."""
    animation = armature.animation_data
    if not hasattr(animation, "action_slot"):
        return animation.action.fcurves
    from bpy_extras import anim_utils

    return anim_utils.action_get_channelbag_for_slot(animation.action, animation.action_slot).fcurves


def override_messages(sides):
    """A line for each bone a bake found overridden (each side's ``overrides``)."""
    return ["%s does not show its keys (%.2f deg off): a constraint or driver sets its rotation; "
            "bake on bones without them, or bake those first" % (name, degrees)
            for side in sides for name, degrees in side.overrides]


def action_slots(action):
    """(slot, F-curves) for each part of an action an object can play.

    Blender 4.4 made actions layered, with a slot per animated data-block
    (each slot's curves in a channelbag of every strip), and 5.0 removed
    the single list ``action.fcurves`` older Blenders have: there an action
    is one part, its slot None."""
    if not hasattr(action, "slots"):  # before 4.4
        return [(None, list(action.fcurves))]
    parts = []
    for slot in action.slots:
        if slot.target_id_type in ("OBJECT", "UNSPECIFIED"):
            curves = [curve for layer in action.layers for strip in layer.strips
                      for bag in strip.channelbags if bag.slot == slot for curve in bag.fcurves]
            parts.append((slot, curves))
    return parts


def bone_slot(armature, action):
    """The part of ``action`` (:func:`action_slots`) that animates the
    armature's bones (by its curves' paths): (True, slot or None), or
    (False, None) when no part does."""
    bones = {bone.name for bone in armature.data.bones}
    for slot, curves in action_slots(action):
        for curve in curves:
            if curve.data_path.startswith('pose.bones["') and curve.data_path.split('"')[1] in bones:
                return True, slot
    return False, None


def armature_actions(armature):
    """The actions that animate this armature's bones (:func:`bone_slot`)."""
    return [action for action in bpy.data.actions if bone_slot(armature, action)[0]]


def assign_action(armature, action):
    """Makes ``action`` the armature's active action (in Blender 4.4 and
    later with its slot that animates the bones)."""
    animation = armature.animation_data or armature.animation_data_create()
    animation.action = action
    if hasattr(animation, "action_slot"):
        animation.action_slot = bone_slot(armature, action)[1]


def baking_copies(actions):
    """{action: its copy named "<name> shoulders"}, for a bake that leaves
    the actions as they were (the copies keep their slots)."""
    copies = {}
    for action in actions:
        copy = action.copy()
        copy.name = action.name + " shoulders"
        copies[action] = copy
    return copies


def each_action(armature, actions):
    """Yields (action, frames) with each action active alone over its own
    frame range (the armature's NLA muted meanwhile; in Blender 4.4 and
    later, the action's slot that animates the bones assigned with it); the
    active action, its slot and the NLA are restored after."""
    animation = armature.animation_data or armature.animation_data_create()
    slotted = hasattr(animation, "action_slot")
    active, use_nla = animation.action, animation.use_nla
    active_slot = animation.action_slot if slotted else None
    animation.use_nla = False
    try:
        for action in actions:
            assign_action(armature, action)
            start, end = (int(round(frame)) for frame in action.frame_range)
            yield action, range(start, end + 1)
    finally:
        animation.action, animation.use_nla = active, use_nla
        if slotted and active is not None:
            animation.action_slot = active_slot


def bake_actions(scene, sides, armature, actions):
    """Bakes each action over its own frame range (:func:`each_action`).
    Returns {action name: frames keyed}; each side's ``overrides`` then
    lists every bone that did not show its keys in some action (by the
    farthest it was off)."""
    counts, overrides = {}, {id(side): {} for side in sides}
    for action, frames in each_action(armature, actions):
        counts[action.name] = bake(scene, sides, frames)
        for side in sides:
            for name, degrees in side.overrides:
                overrides[id(side)][name] = max(degrees, overrides[id(side)].get(name, 0.0))
    for side in sides:
        side.overrides = sorted(overrides[id(side)].items())
    return counts


def apply_pose(sides):
    """Sets every side's clavicle and upper arm for the pose as it is now (no keys)."""
    for side in sides:
        frame = side.read_frame()
        side.write(frame, side.evaluate([frame])[0])
