# SPDX-License-Identifier: MIT OR Apache-2.0
# What the rig snippet takes as given (as the C suites' rig prelude): the
# reference pose of a right-side skeleton in Unity axes (metres; x to the
# right, y up, z forward), in T-pose with every bone unrotated, and one
# animated frame: the chest leaning 5 degrees forward, the arm lowered 50
# degrees and swung 20 degrees forward.
import math

import shoulder_ik as sik


def axis_angle(x, y, z, angle_deg):
    half = math.radians(angle_deg) / 2.0
    return (x * math.sin(half), y * math.sin(half), z * math.sin(half), math.cos(half))


def mul(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


identity = sik.Quat(0.0, 0.0, 0.0, 1.0)
chest_rotation = clavicle_rotation = upper_arm_rotation = identity
chest_position = sik.Vec3(0.0, 1.40, 0.0)
clavicle_position = sik.Vec3(0.02, 1.45, 0.03)
upper_arm_position = sik.Vec3(0.18, 1.46, 0.0)
elbow_position = (0.46, 1.46, 0.0)
chest_now = axis_angle(1.0, 0.0, 0.0, 5.0)
upper_arm_now = mul(chest_now, mul(axis_angle(0.0, 1.0, 0.0, -20.0), axis_angle(0.0, 0.0, 1.0, -50.0)))
clavicle_local_now = (0.0, 0.0, 0.0, 1.0)
