# SPDX-License-Identifier: MIT OR Apache-2.0
"""The shoulder girdle along an arm raise, as CSV for a spreadsheet or a plot.

Raises the arm in one plane of elevation (paper mode, the table's nominal
angles) and, for the same humerus directions, asks arm mode (which also
answers below the table's 30 degrees: the arm hanging) and prints each
joint's angles in the table's Euler sequences (degrees):
SC protraction, elevation, rotation; AC internal rotation, upward
rotation, tilt; GH plane, elevation, axial rotation.

    SHOULDER_IK_LIBRARY=build/prefix/lib/libshoulder_ik.so.0.2 \\
        python3 bindings/python/examples/elevation_sweep.py [PLANE_DEG [STEP_DEG]]
"""

import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import shoulder_ik as sik  # noqa: E402

NAMES = ["sc_protraction", "sc_elevation", "sc_rotation", "ac_internal", "ac_upward", "ac_tilt",
         "gh_plane", "gh_elevation", "gh_axial"]


def direction(elevation_deg: float, plane_deg: float) -> tuple[float, float, float]:
    """The GH -> elbow direction of a humerothoracic (elevation, plane) in the
    thorax frame (ISB: x forward, y up, z right): hanging at 0, forward at
    elevation 90 in plane 90, sideways in plane 0."""
    e, p = math.radians(elevation_deg), math.radians(plane_deg)
    return (math.sin(e) * math.sin(p), -math.cos(e), math.sin(e) * math.cos(p))


def main(arguments: list[str]) -> int:
    plane_deg = float(arguments[0]) if arguments else 40.0
    step_deg = float(arguments[1]) if len(arguments) > 1 else 10.0
    print("mode,elevation_deg,plane_deg," + ",".join(NAMES))
    with sik.Solver() as solver:
        elevation = 0.0
        while elevation <= 180.0 + 1e-9:
            arm = solver.evaluate_direction(direction(elevation, plane_deg))
            rows: list[tuple[str, sik.ShoulderPose]] = [("arm", arm)]
            if 30.0 <= elevation <= 120.0:
                rows.insert(0, ("paper", solver.evaluate(elevation, plane_deg)))
            for mode, pose in rows:
                angles = solver.joint_angles(pose)
                values = list(angles.sc) + list(angles.ac) + list(angles.gh)
                print("%s,%g,%g,%s" % (mode, elevation, plane_deg, ",".join("%.3f" % v for v in values)))
            elevation += step_deg
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
