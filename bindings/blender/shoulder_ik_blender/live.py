# SPDX-License-Identifier: MIT OR Apache-2.0
"""Live preview: the data's clavicles set on every frame change, without
keys, for armatures whose "Live Preview" is on.

A handler after each frame change reads the evaluated pose and writes the
clavicle's and upper arm's rotation properties, as "Apply to Pose" does.
The animation sets animated bones again on the next frame change; a bone
without keys would keep what was written, so the handler remembers what
each bone held before (``rigging.preview_writes``) and puts it back before
the next frame is read, and when the preview is turned off: a side's
weight below 1 blends with the animation's own clavicle, keyed or not,
and scrubbing gives each frame the same pose whatever came before. A
bone set by hand meanwhile keeps the new value (it no longer holds what
the preview wrote). The rigs are kept between frames, made again when a
setting or the rest pose changes (building one takes tens of milliseconds).
"""

import bpy
from bpy.app.handlers import persistent

from . import rigging

_rigs = {}  # armature name -> (settings key, sides)
errors = {}  # armature name -> the last error, shown in the panel
_make_sides = None


def _key(obj):
    """What the rigs depend on: the settings but the weights, and the rest pose."""
    settings = obj.shoulder_ik
    key = [settings.interpolation, settings.forward, settings.up, tuple(obj.matrix_world.to_quaternion())]
    for side in (settings.right, settings.left):
        key += [side.enabled, side.chest, side.clavicle, side.scapula, side.upper_arm, side.forearm]
        for name in (side.chest, side.clavicle, side.scapula, side.upper_arm, side.forearm):
            bone = obj.data.bones.get(name)
            key.append(tuple(tuple(row) for row in bone.matrix_local) if bone else None)
    return tuple(key)


def _sides(obj):
    key = _key(obj)
    cached = _rigs.get(obj.name_full)
    if cached and cached[0] == key:
        return cached[1]
    _drop(obj.name_full)
    sides = _make_sides(obj, weightless=True)
    _rigs[obj.name_full] = (key, sides)
    return sides


def _drop(name):
    cached = _rigs.pop(name, None)
    for side in cached[1] if cached else ():
        side.close()


def stop(obj):
    """The preview off for an armature: its rigs closed, its writes on bones
    without keys put back."""
    _drop(obj.name_full)
    errors.pop(obj.name_full, None)
    rigging.restore_preview_writes(obj)


def apply(scene, depsgraph=None):
    """Sets every live armature of the scene for the pose as evaluated now."""
    if rigging.baking:
        return
    for obj in scene.objects:
        if obj.type != "ARMATURE" or not obj.shoulder_ik.live:
            if obj.name_full in _rigs:
                stop(obj)
            continue
        try:
            if not obj.shoulder_ik.use_rest_reference:
                # Reading another frame's pose inside a frame change would
                # evaluate the scene within its own evaluation.
                raise rigging.RigError("the live preview takes the rest pose as reference (bake for a reference frame)")
            sides = _sides(obj)
            settings = {rigging.sik.Side.RIGHT: obj.shoulder_ik.right, rigging.sik.Side.LEFT: obj.shoulder_ik.left}
            for side in sides:
                side.weight = settings[side.side].weight
            if rigging.restore_preview_writes(obj):  # evaluated again without the last frame's writes
                if depsgraph is not None:
                    depsgraph.update()
                else:
                    bpy.context.view_layer.update()
            writing = [side for side in sides if side.weight > 0.0]
            pose = obj.pose.bones
            before = {name: rigging.rotation_value(pose[name]) for side in writing for name in side.bones.written()}
            rigging.apply_pose(writing)
            for name, (path, value) in before.items():
                rigging.preview_writes[(obj.name_full, name)] = (path, value, rigging.rotation_value(pose[name])[1])
            errors.pop(obj.name_full, None)
        except (rigging.RigError, OSError) as error:
            errors[obj.name_full] = str(error)  # no exception out of a handler: the panel shows it


@persistent
def _on_frame_change(scene, depsgraph=None):
    apply(scene, depsgraph)


def register(make_sides):
    global _make_sides
    _make_sides = make_sides
    bpy.app.handlers.frame_change_post.append(_on_frame_change)


def unregister():
    if _on_frame_change in bpy.app.handlers.frame_change_post:
        bpy.app.handlers.frame_change_post.remove(_on_frame_change)
    for name in list(_rigs):
        _drop(name)
    errors.clear()
    rigging.restore_preview_writes()
