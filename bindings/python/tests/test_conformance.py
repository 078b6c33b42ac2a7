# SPDX-License-Identifier: MIT OR Apache-2.0
"""The conformance vectors (conformance/README.md) through the Python
bindings: every case's status, and on success its outputs within the case's
tolerance, as the C harness checks them.

Also a script: python3 test_conformance.py [conformance/vectors.csv]
"""

import math
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
if not os.environ.get("SIK_TEST_INSTALLED"):  # else the installed package (test_wheel.py)
    sys.path.insert(0, os.path.dirname(HERE))

import shoulder_ik as sik  # noqa: E402

VECTORS = os.path.join(ROOT, "conformance", "vectors.csv")


def rotation_error(expected, actual):
    """Radians between two rotations (x, y, z, w), q and -q alike."""
    dot = abs(sum(a * b for a, b in zip(expected, actual)))
    norms = math.sqrt(sum(a * a for a in expected) * sum(b * b for b in actual))
    cosine = min(1.0, dot / norms)
    # The half angle's sine from the cosine, for precision near zero.
    return 2.0 * math.atan2(math.sqrt(max(0.0, 1.0 - cosine * cosine)), cosine)


def floats(*quats):
    return [x for q in quats for x in q]


def call(solver, name, given):
    """The call's outputs as floats, or a ShoulderIkError; `solver()` gives
    the case's solver (the axes calls use none)."""
    if name == "evaluate":
        pose = solver().evaluate(given[0], given[1])
    elif name == "evaluate_arm":
        pose = solver().evaluate_arm(given[0:4])
    elif name == "evaluate_direction":
        pose = solver().evaluate_direction(given[0:3])
    elif name == "joint_angles":
        pose = sik.ShoulderPose(sik.Quat(*given[0:4]), sik.Quat(*given[4:8]), sik.Quat(*given[8:12]))
        angles = solver().joint_angles(pose)
        return list(angles.sc) + list(angles.ac) + list(angles.gh)
    elif name == "axes_convert_quat":
        return list(sik.axes_convert_quat(given[2:6], int(given[0]), int(given[1])))
    elif name == "axes_convert_vec3":
        return list(sik.axes_convert_vec3(given[2:5], int(given[0]), int(given[1])))
    elif name == "rig_evaluate":
        desc = sik.RigDesc.default()
        desc.axes = int(given[0])
        desc.flags = int(given[1])
        desc.up = sik.Vec3(*given[2:5])
        desc.forward = sik.Vec3(*given[5:8])

        def bone(at):
            return sik.Bone(sik.Quat(*given[at:at + 4]), sik.Vec3(*given[at + 4:at + 7]))

        desc.thorax, desc.clavicle, desc.scapula, desc.upper_arm = bone(8), bone(15), bone(22), bone(29)
        desc.elbow = sik.Vec3(*given[36:39])
        with sik.Rig(solver(), desc) as rig:
            out = rig.evaluate(given[39:43], given[43:47], given[47:51], given[51])
        return floats(out.clavicle_local, out.scapula_local, out.upper_arm_local)
    else:
        raise ValueError("unknown call " + name)
    return floats(pose.sc, pose.ac, pose.gh)


def run(path=VECTORS):
    """(cases, failures as (line number, text), worst error share per call)."""
    solvers = {}
    cases, failures, worst = 0, [], {}
    with open(path, encoding="utf-8") as lines:
        versioned = False
        for number, line in enumerate(lines, 1):
            line = line.rstrip("\n")
            if not line or line.startswith("#"):
                continue
            if not versioned:
                if line != "shoulder-ik-conformance,1":
                    raise ValueError("not a version 1 conformance file")
                versioned = True
                continue
            fields = line.split(",")
            name, options = fields[0], tuple(int(x) for x in fields[1:4])
            n_in = int(fields[4])
            given = [float(x) for x in fields[5:5 + n_in]]
            status = int(fields[5 + n_in])
            n_out = int(fields[6 + n_in])
            expected = [float(x) for x in fields[7 + n_in:7 + n_in + n_out]]
            tolerance = float(fields[7 + n_in + n_out])
            cases += 1

            def solver(options=options):
                if options not in solvers:
                    solvers[options] = sik.Solver(*options)
                return solvers[options]

            try:
                actual = call(solver, name, given)
                got = 0
            except sik.ShoulderIkError as error:
                got, actual = int(error.status), None
            ok = got == status
            if ok and got == 0:
                if name == "joint_angles":
                    errors = [abs(a - e) % 360.0 for a, e in zip(actual, expected)]
                    errors = [min(e, 360.0 - e) for e in errors]
                elif name == "axes_convert_vec3":
                    errors = [abs(a - e) for a, e in zip(actual, expected)]
                else:
                    errors = [rotation_error(expected[k:k + 4], actual[k:k + 4]) for k in range(0, n_out, 4)]
                error = max(errors) if len(actual) == n_out else math.inf
                ok = error <= tolerance
                worst[name] = max(worst.get(name, 0.0), error / tolerance)
            if not ok:
                failures.append((number, "status %d: %s" % (got, line)))
    for solver_object in solvers.values():
        solver_object.close()
    return cases, failures, worst


class Conformance(unittest.TestCase):
    def test_every_case_conforms(self):
        cases, failures, worst = run()
        for name, share in sorted(worst.items()):
            print("  %s: worst %.1f%% of its tolerance" % (name, 100.0 * share))
        print("python conformance: %d cases, %d failed" % (cases, len(failures)))
        self.assertGreater(cases, 2000)
        self.assertEqual(failures[:10], [])
        # Every call of the file was compared on some successful case.
        self.assertEqual(set(worst), {"evaluate", "evaluate_arm", "evaluate_direction", "joint_angles",
                                      "axes_convert_quat", "axes_convert_vec3", "rig_evaluate"})


if __name__ == "__main__":
    total, failed, shares = run(*sys.argv[1:2])
    for call_name, share in sorted(shares.items()):
        print("  %s: worst %.1f%% of its tolerance" % (call_name, 100.0 * share))
    print("python conformance: %d cases, %d failed" % (total, len(failed)))
    for line_number, text in failed[:10]:
        print("line %d FAILED (%s)" % (line_number, text), file=sys.stderr)
    sys.exit(0 if total and not failed else 1)
