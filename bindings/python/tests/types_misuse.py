# SPDX-License-Identifier: MIT OR Apache-2.0
"""Calls the type checker must refuse (never run): each line marked
"refused" must be reported by ``mypy --strict``, and no other line, so
that the bindings' annotations are seen to say something (an ``Any``
would let every one of these through)."""

import shoulder_ik as sik

solver = sik.Solver(side=sik.Side.LEFT)
pose = solver.evaluate(30.0, 40.0)
elevation: float = pose.sc.w
solver.evaluate("30", 40.0)  # refused
solver.evaluate_arm(pose)  # refused
solver.evaluate_direction(5.0)  # refused
name: int = sik.status_name(0)  # refused
solver.joint_angles(pose.sc)  # refused
sik.Solver(side=1.5)  # refused
wrong: sik.Quat = solver.evaluate(30.0, 40.0)  # refused
major: str = sik.version()[0]  # refused
rig = sik.Rig(solver, sik.RigDesc.default())
output = rig.evaluate((0, 0, 0, 1), (0, 0, 0, 1), weight=1.0)
clavicle: sik.Quat = output.clavicle_local
rig.evaluate((0, 0, 0, 1), (0, 0, 0, 1), weight="full")  # refused
