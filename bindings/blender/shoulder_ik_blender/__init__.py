# SPDX-License-Identifier: MIT OR Apache-2.0
"""shoulder-ik for Blender: natural shoulders baked onto an armature.

For each side the add-on takes the armature's rest pose (or a chosen
frame's pose) as rig mode's reference pose and, frame by frame, the
animated chest and upper arm; it keys the clavicle rotation measured
shoulders have for that arm (and a scapula bone's, where there is one) and
an upper-arm rotation that keeps the arm where the animation put it (the
shoulder joint moves with the clavicle, as a real one does).

Modules: ``rigging`` (the bones, the reference pose, reading and writing
the pose, baking), ``live`` (the preview on frame changes), this one (the
settings, operators and panel). The sidebar's "Shoulder IK" tab (3D
viewport, N) holds the settings of the active armature; scripts call
:func:`sides_of` and :func:`rigging.bake` or :func:`rigging.bake_actions`,
or the operators ``shoulder_ik.detect_bones``, ``shoulder_ik.detect_chain``,
``shoulder_ik.bake`` and ``shoulder_ik.apply_pose``.
"""

import os
import platform
import sys

import bpy

from . import live, rigging

bl_info = {
    "name": "shoulder-ik",
    "author": "The shoulder-ik developers",
    "version": (0, 2, 1),
    "blender": (3, 4, 0),
    "location": "3D Viewport > Sidebar > Shoulder IK",
    "description": "Natural clavicle motion from measured shoulders (Ludewig et al. 2009), baked onto an armature",
    "category": "Animation",
}

# Where the staged add-on keeps each platform's library (.ci/build-platforms.sh).
_LIBRARY_FOLDERS = {
    ("linux", "x86_64"): ("linux-x86_64", rigging.sik.LIBRARY_FILES["linux"]),
    ("linux", "aarch64"): ("linux-arm64", rigging.sik.LIBRARY_FILES["linux"]),
    ("win32", "AMD64"): ("windows-x86_64", rigging.sik.LIBRARY_FILES["windows"]),
}


def load_library():
    """Loads the library: ``SHOULDER_IK_LIBRARY`` if set, else the staged
    add-on's ``lib/<platform>/`` copy, else what the bindings find."""
    if os.environ.get("SHOULDER_IK_LIBRARY"):
        return rigging.sik.load_library()
    system = "win32" if sys.platform.startswith("win") else sys.platform
    folder = _LIBRARY_FOLDERS.get((system, platform.machine()))
    if folder:
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib", *folder)
        if os.path.exists(path):
            return rigging.sik.load_library(path)
    return rigging.sik.load_library()


class ShoulderIkSide(bpy.types.PropertyGroup):
    enabled: bpy.props.BoolProperty(name="Enabled", default=True)
    upper_arm: bpy.props.StringProperty(name="Upper Arm", description="The upper arm bone")
    clavicle: bpy.props.StringProperty(name="Clavicle", description="The upper arm's (or the scapula's) parent bone")
    scapula: bpy.props.StringProperty(
        name="Scapula", description="Optional: a scapula bone between clavicle and upper arm (empty: none)"
    )
    chest: bpy.props.StringProperty(name="Chest", description="The clavicle's parent (or an ancestor of it)")
    forearm: bpy.props.StringProperty(name="Forearm", description="The bone whose head is the elbow")
    weight: bpy.props.FloatProperty(
        name="Weight",
        description="0 leaves the animation's clavicle, 1 is the data's",
        default=1.0,
        min=0.0,
        max=1.0,
    )

    def bones(self):
        return rigging.SideBones(self.chest, self.clavicle, self.upper_arm, self.forearm, self.scapula)

    def fill(self, armature, upper_arm):
        chain = rigging.SideBones.from_upper_arm(armature, upper_arm)
        self.upper_arm, self.clavicle, self.scapula = chain.upper_arm, chain.clavicle, chain.scapula or ""
        self.chest, self.forearm = chain.chest, chain.forearm


_AXIS_ITEMS = [
    ("AUTO", "From Object", "Blender's world axes (up +Z, facing -Y) through the armature object's rotation"),
    ("POS_X", "+X", ""),
    ("NEG_X", "-X", ""),
    ("POS_Y", "+Y", ""),
    ("NEG_Y", "-Y", "Facing Blender's front view (the usual forward)"),
    ("POS_Z", "+Z", "Blender's up"),
    ("NEG_Z", "-Z", ""),
]


class ShoulderIkSettings(bpy.types.PropertyGroup):
    right: bpy.props.PointerProperty(type=ShoulderIkSide)
    left: bpy.props.PointerProperty(type=ShoulderIkSide)
    interpolation: bpy.props.EnumProperty(
        name="Interpolation",
        items=[
            ("SEED_SQUAD", "Squad", "Squad with the seed method's controls (the paper's)"),
            ("C1_SQUAD", "C1 Squad", "Squad with controls continuous across the knots"),
            ("SLERP", "Slerp", "Spherical linear interpolation"),
        ],
        default="SEED_SQUAD",
    )
    forward: bpy.props.EnumProperty(
        name="Forward",
        description="The direction the character faces in the armature's space",
        items=_AXIS_ITEMS,
        default="AUTO",
    )
    up: bpy.props.EnumProperty(
        name="Up",
        description="The character's up in the armature's space "
        "(From Object: Blender's +Z through the object's rotation)",
        items=_AXIS_ITEMS,
        default="AUTO",
    )
    new_actions: bpy.props.BoolProperty(
        name="Into New Actions",
        description='Bake into a copy of each action baked ("<name> shoulders"), which becomes the active one; '
        "the original actions stay as they were",
        default=False,
    )
    all_actions: bpy.props.BoolProperty(
        name="All Actions",
        description="Bake every action of the armature over its own frame range (not only the active one)",
        default=False,
    )
    use_rest_reference: bpy.props.BoolProperty(
        name="Rest Pose as Reference",
        description="The reference pose is the rest pose; untick to take the pose at the reference frame",
        default=True,
    )
    reference_frame: bpy.props.IntProperty(
        name="Reference Frame",
        description="The frame whose pose is the reference (the character holding its bind pose)",
        default=0,
    )
    live: bpy.props.BoolProperty(
        name="Live Preview",
        description="Set the data's clavicles on every frame change, without keys",
        default=False,
        update=lambda settings, _context: None if settings.live else live.stop(settings.id_data),
    )
    use_scene_range: bpy.props.BoolProperty(name="Scene Frame Range", default=True)
    frame_start: bpy.props.IntProperty(name="Start", default=1)
    frame_end: bpy.props.IntProperty(name="End", default=250)


def sides_of(obj, weightless=False):
    """The armature's enabled sides with a weight above 0 (``weightless``:
    at any weight), as rigs (:class:`rigging.SideRig`; close them after
    use). Raises :class:`rigging.RigError` with what to fix."""
    if obj is None or obj.type != "ARMATURE":
        raise rigging.RigError("the active object is not an armature")
    load_library()
    settings = obj.shoulder_ik
    chosen = [
        (side_settings, side)
        for side_settings, side in ((settings.right, rigging.sik.Side.RIGHT), (settings.left, rigging.sik.Side.LEFT))
        if side_settings.enabled and (weightless or side_settings.weight > 0.0)
    ]
    references = [None] * len(chosen)  # the rest pose
    if not settings.use_rest_reference and chosen:
        references = _frame_references(obj, [side_settings for side_settings, _ in chosen], settings.reference_frame)
    sides = []
    try:
        for (side_settings, side), reference in zip(chosen, references):
            sides.append(
                rigging.SideRig(
                    obj,
                    side_settings.bones(),
                    side,
                    settings.interpolation,
                    settings.forward,
                    settings.up,
                    side_settings.weight,
                    reference,
                )
            )
    except (rigging.RigError, OSError):
        for side in sides:
            side.close()
        raise
    if not sides:
        raise rigging.RigError("no side is enabled" + ("" if weightless else " with a weight above 0"))
    return sides


def _frame_references(obj, side_settings, frame):
    """Each side's reference pose read at ``frame``, in order."""
    scene = bpy.context.scene
    with rigging.reading_frames(scene):  # the pose as animated, not as the live preview sets it
        scene.frame_set(frame)
        for side in side_settings:
            side.bones().check(obj)
        return [rigging.pose_reference(obj, side.bones()) for side in side_settings]


class _ArmatureOperator:
    """An operator on the active armature (and for bakes and poses, every
    other selected armature); errors become reports."""

    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return context.object is not None and context.object.type == "ARMATURE"

    def run(self, action):
        """``action()``'s result, or CANCELLED with its error reported."""
        try:
            return action()
        except (rigging.RigError, OSError) as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}

    def with_sides(self, context, action, check=None):
        """``action(obj, sides)`` for the active armature and every other
        selected one, each with its rigs, all made (so every armature
        checked, and ``check(obj)`` run on each) before the first action;
        the rigs closed after."""
        armatures = [context.object] + [obj for obj in context.selected_objects
                                        if obj.type == "ARMATURE" and obj != context.object]

        def opened():
            rigged = []
            try:
                for obj in armatures:
                    try:
                        if check is not None:
                            check(obj)
                        rigged.append((obj, sides_of(obj)))
                    except rigging.RigError as error:
                        raise rigging.RigError("%s: %s" % (obj.name, error) if len(armatures) > 1 else error) from None
                for obj, sides in rigged:
                    action(obj, sides)
                return {"FINISHED"}
            finally:
                for _, sides in rigged:
                    for side in sides:
                        side.close()

        return self.run(opened)


class SHOULDER_IK_OT_detect_bones(_ArmatureOperator, bpy.types.Operator):
    """Find the upper arms by common names and the chains around them"""

    bl_idname = "shoulder_ik.detect_bones"
    bl_label = "Detect Bones"

    def execute(self, context):
        obj = context.object

        def detect():
            right, left = rigging.find_upper_arms(obj)
            if right is None:
                raise rigging.RigError(
                    "no upper arms by a known name: set each side's upper arm, then Detect From Upper Arm"
                )
            obj.shoulder_ik.right.fill(obj, right)
            obj.shoulder_ik.left.fill(obj, left)
            return {"FINISHED"}

        return self.run(detect)


class SHOULDER_IK_OT_detect_chain(_ArmatureOperator, bpy.types.Operator):
    """Fill a side's clavicle, chest and forearm from its upper arm"""

    bl_idname = "shoulder_ik.detect_chain"
    bl_label = "Detect From Upper Arm"

    side: bpy.props.EnumProperty(items=[("RIGHT", "Right", ""), ("LEFT", "Left", "")])

    def execute(self, context):
        obj = context.object
        side = obj.shoulder_ik.right if self.side == "RIGHT" else obj.shoulder_ik.left

        def detect():
            side.fill(obj, side.upper_arm)
            return {"FINISHED"}

        return self.run(detect)


class SHOULDER_IK_OT_bake(_ArmatureOperator, bpy.types.Operator):
    """Key natural clavicles (and upper arms that keep the animation's arm) over the frame range,
    on the active and every selected armature"""

    bl_idname = "shoulder_ik.bake"
    bl_label = "Bake Shoulders"

    def execute(self, context):
        return self.with_sides(context, self.bake, check=self.check_bakeable)

    @staticmethod
    def bake_range(obj):
        settings, scene = obj.shoulder_ik, bpy.context.scene
        if settings.use_scene_range:
            return range(scene.frame_start, scene.frame_end + 1)
        return range(settings.frame_start, settings.frame_end + 1)

    @classmethod
    def check_bakeable(cls, obj):
        """What a bake of this armature needs besides its rigs."""
        if obj.shoulder_ik.all_actions:
            if not rigging.armature_actions(obj):
                raise rigging.RigError("the armature has no action to bake")
        elif not cls.bake_range(obj):
            raise rigging.RigError("no frames to bake")

    def bake(self, obj, sides):
        scene = bpy.context.scene
        settings = obj.shoulder_ik
        animation = obj.animation_data
        active = animation.action if animation else None
        if settings.all_actions:
            actions = rigging.armature_actions(obj)
        else:
            actions = [active] if active is not None else []
        copies = rigging.baking_copies(actions) if settings.new_actions else {}
        try:
            if settings.all_actions:
                counts = rigging.bake_actions(scene, sides, obj, [copies.get(action, action) for action in actions])
                self.report({"INFO"}, "Keyed %d actions (%d frames) on %d side(s)"
                            % (len(counts), sum(counts.values()), len(sides)))
            else:
                if active in copies:
                    rigging.assign_action(obj, copies[active])
                count = rigging.bake(scene, sides, self.bake_range(obj))
                self.report({"INFO"}, "Keyed %d frames on %d side(s)" % (count, len(sides)))
        except BaseException:  # the originals as they were, and no copy left behind
            if active is not None:
                rigging.assign_action(obj, active)
            for copy in copies.values():
                bpy.data.actions.remove(copy)
            raise
        if active in copies:
            rigging.assign_action(obj, copies[active])
        for message in rigging.override_messages(sides):
            self.report({"WARNING"}, message)


class SHOULDER_IK_OT_apply_pose(_ArmatureOperator, bpy.types.Operator):
    """Set natural clavicles for the current pose (no keys), on the active and every selected armature"""

    bl_idname = "shoulder_ik.apply_pose"
    bl_label = "Apply to Pose"

    def execute(self, context):
        return self.with_sides(context, lambda _obj, sides: rigging.apply_pose(sides))


class SHOULDER_IK_PT_panel(bpy.types.Panel):
    bl_label = "Shoulder IK"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Shoulder IK"

    @classmethod
    def poll(cls, context):
        return context.object is not None and context.object.type == "ARMATURE"

    def draw(self, context):
        obj = context.object
        settings = obj.shoulder_ik
        layout = self.layout
        layout.operator(SHOULDER_IK_OT_detect_bones.bl_idname)
        for label, key, side in (("Right", "RIGHT", settings.right), ("Left", "LEFT", settings.left)):
            box = layout.box()
            box.prop(side, "enabled", text=label)
            box.prop_search(side, "upper_arm", obj.data, "bones")
            box.operator(SHOULDER_IK_OT_detect_chain.bl_idname).side = key
            for field in ("clavicle", "scapula", "chest", "forearm"):
                box.prop_search(side, field, obj.data, "bones")
            box.prop(side, "weight")
        layout.prop(settings, "use_rest_reference")
        if not settings.use_rest_reference:
            layout.prop(settings, "reference_frame")
        layout.prop(settings, "interpolation")
        layout.prop(settings, "forward")
        layout.prop(settings, "up")
        layout.prop(settings, "all_actions")
        layout.prop(settings, "new_actions")
        layout.prop(settings, "use_scene_range")
        if not settings.use_scene_range and not settings.all_actions:
            row = layout.row()
            row.prop(settings, "frame_start")
            row.prop(settings, "frame_end")
        layout.operator(SHOULDER_IK_OT_bake.bl_idname)
        layout.operator(SHOULDER_IK_OT_apply_pose.bl_idname)
        layout.prop(settings, "live")
        if live.errors.get(obj.name_full):
            layout.label(text=live.errors[obj.name_full], icon="ERROR")
        if settings.use_rest_reference:
            layout.label(text="The rest pose is the reference pose.")
        else:
            layout.label(text="Frame %d's pose is the reference pose." % settings.reference_frame)


_CLASSES = (
    ShoulderIkSide,
    ShoulderIkSettings,
    SHOULDER_IK_OT_detect_bones,
    SHOULDER_IK_OT_detect_chain,
    SHOULDER_IK_OT_bake,
    SHOULDER_IK_OT_apply_pose,
    SHOULDER_IK_PT_panel,
)


def register():
    try:  # now, so that scripts using the bindings get this library too
        load_library()
    except OSError:
        pass  # the add-on stays usable for its settings; each bake reports the error
    for cls in _CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Object.shoulder_ik = bpy.props.PointerProperty(type=ShoulderIkSettings)
    live.register(sides_of)


def unregister():
    live.unregister()
    rigging.release_solvers()
    del bpy.types.Object.shoulder_ik
    for cls in reversed(_CLASSES):
        bpy.utils.unregister_class(cls)
