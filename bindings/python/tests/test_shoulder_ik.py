# SPDX-License-Identifier: MIT OR Apache-2.0
"""The Python bindings against the library named by SHOULDER_IK_LIBRARY:
their types and constants against the C header, every call's results and
errors, batches against single calls, tables as text, rigs, threads.

Run: SHOULDER_IK_LIBRARY=/path/to/libshoulder_ik.so python3 -m unittest discover bindings/python/tests
"""

import array
import ctypes
import math
import os
import random
import re
import sys
import threading
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
if not os.environ.get("SIK_TEST_INSTALLED"):  # else the installed package (test_wheel.py)
    sys.path.insert(0, os.path.dirname(HERE))

import shoulder_ik as sik  # noqa: E402


def quat_multiply(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


def angle_between(a, b):
    """Radians between two rotations, q and -q alike."""
    dot = abs(sum(x * y for x, y in zip(a, b)))
    norms = math.sqrt(sum(x * x for x in a) * sum(y * y for y in b))
    return 2.0 * math.acos(min(1.0, dot / norms))


def length(q):
    return math.sqrt(sum(x * x for x in q))


def random_quat(rng):
    while True:
        q = tuple(rng.uniform(-1.0, 1.0) for _ in range(4))
        if 0.1 < length(q) <= 1.0:
            return q


def flat(structures):
    """Every float of a ctypes array of float structures, in memory order."""
    return list(memoryview(structures).cast("B").cast("f"))


def isb_rig_desc():
    """A right shoulder in ISB axes (x forward, y up, z right), metres, arms hanging."""
    desc = sik.RigDesc.default()
    desc.axes = sik.Axes.ISB
    desc.up = sik.Vec3(0.0, 1.0, 0.0)
    desc.forward = sik.Vec3(1.0, 0.0, 0.0)
    identity = sik.Quat(0.0, 0.0, 0.0, 1.0)
    desc.thorax = sik.Bone(identity, sik.Vec3(0.0, 0.0, 0.0))
    desc.clavicle = sik.Bone(identity, sik.Vec3(0.0, 0.0, 0.02))
    desc.upper_arm = sik.Bone(identity, sik.Vec3(-0.02, 0.03, 0.17))
    desc.elbow = sik.Vec3(-0.02, -0.27, 0.17)
    return desc


class HeaderAgreement(unittest.TestCase):
    """The bindings' constants and layouts are the header's and the library's."""

    @classmethod
    def setUpClass(cls):
        with open(os.path.join(ROOT, "include", "shoulder_ik.h"), encoding="utf-8") as header:
            cls.header = header.read()

    def define(self, name):
        match = re.search(r"#define %s (\d+)" % name, self.header)
        self.assertIsNotNone(match, name)
        return int(match.group(1))

    def test_version_and_abi(self):
        self.assertEqual((sik.ABI_MAJOR, sik.ABI_MINOR), (self.define("SIK_VERSION_MAJOR"), self.define("SIK_VERSION_MINOR")))
        self.assertEqual(sik.version(), tuple(self.define("SIK_VERSION_" + part) for part in ("MAJOR", "MINOR", "PATCH")))

    def test_a_library_that_does_not_load_is_an_error(self):
        loaded = sik.library()
        with self.assertRaises(OSError) as raised:
            sik.load_library(os.path.join(HERE, "no_such_library.so"))
        self.assertIn("no_such_library", str(raised.exception))
        # The library loaded before stays in use.
        self.assertIs(sik.library(), loaded)

    def test_a_library_of_another_abi_is_refused_by_its_version(self):
        other = os.environ.get("SIK_OTHER_ABI_LIBRARY")
        if not other:
            self.skipTest("SIK_OTHER_ABI_LIBRARY names no stand-in library (the ctest suite builds one)")
        loaded = sik.library()
        # It exports only sik_version: refused by the version, not by a missing export.
        with self.assertRaises(OSError) as raised:
            sik.load_library(other)
        self.assertIn("has ABI 1.0; these bindings need 0.2", str(raised.exception))
        self.assertIs(sik.library(), loaded)

    def test_enumerations_match_the_header(self):
        for prefix, enumeration in (
            ("SIK_INTERPOLATION_", sik.Interpolation),
            ("SIK_SIDE_", sik.Side),
            ("SIK_OUT_OF_RANGE_", sik.OutOfRange),
            ("SIK_AXES_", sik.Axes),
        ):
            in_header = {name: int(value) for name, value in re.findall(r"#define %s(\w+) (\d+)" % prefix, self.header)}
            self.assertEqual(in_header, {member.name: int(member) for member in enumeration}, prefix)
        self.assertEqual(sik.RIG_HAS_SCAPULA, self.define("SIK_RIG_HAS_SCAPULA"))
        statuses = {name: int(value) for name, value in re.findall(r"\bSIK_(OK|ERROR_\w+) = (\d+)", self.header)}
        bound = {("OK" if member.name == "OK" else "ERROR_" + member.name): int(member) for member in sik.Status}
        self.assertEqual(statuses, bound)
        for member in sik.Status:
            self.assertEqual(sik.status_name(member), "SIK_" + ("OK" if member.name == "OK" else "ERROR_" + member.name))
        self.assertEqual(sik.status_name(10_000), "SIK_UNKNOWN_STATUS")

    def test_structures_have_the_headers_fields_in_order(self):
        c_types = {"float": ctypes.c_float, "uint32_t": ctypes.c_uint32}
        bound = {cls.__name__: cls for cls in (sik.Quat, sik.Vec3, sik.ShoulderPose, sik.JointAngles,
                                               sik.Options, sik.Bone, sik.RigDesc, sik.RigInput, sik.RigOutput)}
        declared = re.findall(r"typedef struct Sik(\w+) \{(.*?)\} Sik\1;", self.header, re.S)
        self.assertEqual(sorted(name for name, _ in declared), sorted(bound))
        for name, body in declared:
            body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
            fields = re.findall(r"(?:struct Sik)?(\w+) (\w+)(?:\[(\d+)\])?;", body)
            expected = []
            for type_name, field, count in fields:
                field_type = bound[type_name] if type_name in bound else c_types[type_name]
                expected.append((field, field_type * int(count) if count else field_type))
            actual = [(field, field_type) for field, field_type in bound[name]._fields_]
            self.assertEqual([f for f, _ in actual], [f for f, _ in expected], name)
            for (field, actual_type), (_, expected_type) in zip(actual, expected):
                self.assertEqual(ctypes.sizeof(actual_type), ctypes.sizeof(expected_type), name + "." + field)
                if not issubclass(expected_type, ctypes.Array):
                    self.assertIs(actual_type, expected_type, name + "." + field)

    def test_structures_show_their_fields(self):
        angles = sik.JointAngles()
        angles.sc[0] = 1.5
        self.assertEqual(repr(angles), "JointAngles(sc=[1.5, 0, 0], ac=[0, 0, 0], gh=[0, 0, 0])")
        bone = sik.Bone(sik.Quat(0, 0, 0, 1), sik.Vec3(1, 2, 3))
        self.assertEqual(repr(bone), "Bone(rotation=Quat(x=0, y=0, z=0, w=1), position=Vec3(x=1, y=2, z=3))")
        self.assertEqual(repr(sik.Options.default()), "Options(struct_size=16, interpolation=0, side=0, out_of_range=0)")
        self.assertEqual(sik.Quat(0, 0, 0, 1), (0, 0, 0, 1))
        self.assertNotEqual(sik.Quat(0, 0, 0, 1), 1.0)  # not iterable: unequal, not an error

    def test_layouts_are_the_librarys(self):
        # The library fills in the sizes of its own structures.
        self.assertEqual(sik.Options.default().struct_size, ctypes.sizeof(sik.Options))
        self.assertEqual(sik.RigDesc.default().struct_size, ctypes.sizeof(sik.RigDesc))
        sizes = {sik.Quat: 16, sik.Vec3: 12, sik.ShoulderPose: 48, sik.JointAngles: 36, sik.Bone: 28,
                 sik.RigInput: 52, sik.RigOutput: 48}
        for structure, size in sizes.items():
            self.assertEqual(ctypes.sizeof(structure), size, structure.__name__)


class SolverCalls(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.solver = sik.Solver()
        cls.rng = random.Random(20261224)

    @classmethod
    def tearDownClass(cls):
        cls.solver.close()

    def test_paper_mode_gives_unit_rotations(self):
        pose = self.solver.evaluate(90.0, 40.0)
        for joint in (pose.sc, pose.ac, pose.gh):
            self.assertAlmostEqual(length(joint), 1.0, delta=1e-5)
        # Another posture gives another girdle (the call reads its inputs).
        self.assertNotEqual(tuple(pose.sc), tuple(self.solver.evaluate(60.0, 40.0).sc))

    def test_errors_raise_with_status_and_message(self):
        with self.assertRaises(sik.ShoulderIkError) as raised:
            self.solver.evaluate(float("nan"), 0.0)
        self.assertEqual(raised.exception.status, sik.Status.NOT_FINITE)
        self.assertTrue(raised.exception.message)
        self.assertIn("SIK_ERROR_NOT_FINITE", str(raised.exception))
        with self.assertRaises(sik.ShoulderIkError) as raised:
            self.solver.evaluate_arm((0.0, 0.0, 0.0, 0.0))
        self.assertEqual(raised.exception.status, sik.Status.ZERO_LENGTH)
        with sik.Solver(out_of_range=sik.OutOfRange.REJECT) as rejecting:
            with self.assertRaises(sik.ShoulderIkError) as raised:
                rejecting.evaluate(10.0, 40.0)
            self.assertEqual(raised.exception.status, sik.Status.OUT_OF_RANGE)
        with self.assertRaises(sik.ShoulderIkError) as raised:
            sik.Solver(interpolation=7)
        self.assertEqual(raised.exception.status, sik.Status.INVALID_OPTIONS)
        with self.assertRaises(sik.ShoulderIkError) as raised:
            sik.axes_convert_quat((0.0, 0.0, 0.0, 1.0), sik.Axes.ISB, 9)
        self.assertEqual(raised.exception.status, sik.Status.INVALID_OPTIONS)

    def test_arm_mode_closes_the_chain_on_the_requested_humerus(self):
        for _ in range(200):
            humerus = random_quat(self.rng)
            pose = self.solver.evaluate_arm(humerus)
            chain = quat_multiply(quat_multiply(tuple(pose.sc), tuple(pose.ac)), tuple(pose.gh))
            unit = tuple(x / length(humerus) for x in humerus)
            self.assertLess(angle_between(chain, unit), 1e-5)

    def test_direction_calls_point_the_humerus_along_the_direction(self):
        for _ in range(200):
            direction = tuple(self.rng.uniform(-1.0, 1.0) for _ in range(3))
            pose = self.solver.evaluate_direction(direction)
            chain = quat_multiply(quat_multiply(tuple(pose.sc), tuple(pose.ac)), tuple(pose.gh))
            # The humerus's y axis runs from the elbow to GH: GH -> elbow is -y.
            axis = quat_multiply(quat_multiply(chain, (0.0, -1.0, 0.0, 0.0)), (-chain[0], -chain[1], -chain[2], chain[3]))
            norm = math.sqrt(sum(x * x for x in direction)) * length(axis)
            cosine = sum(a * b / norm for a, b in zip(axis[:3], direction))
            self.assertGreater(cosine, math.cos(1e-5))

    def test_batches_equal_single_calls_bit_for_bit(self):
        count = 300
        elevations = [self.rng.uniform(0.0, 180.0) for _ in range(count)]
        planes = [self.rng.uniform(-180.0, 180.0) for _ in range(count)]
        poses = self.solver.evaluate_batch(elevations, planes)
        self.assertEqual(len(poses), count)
        singles = [self.solver.evaluate(e, p) for e, p in zip(elevations, planes)]
        self.assertEqual(flat(poses), [x for pose in singles for joint in (pose.sc, pose.ac, pose.gh) for x in joint])
        # The same from float32 buffers, read in place.
        self.assertEqual(flat(self.solver.evaluate_batch(array.array("f", elevations), array.array("f", planes))), flat(poses))

        humeri = [random_quat(self.rng) for _ in range(count)]
        from_tuples = self.solver.evaluate_arm_batch(humeri)
        from_buffer = self.solver.evaluate_arm_batch(array.array("f", [x for q in humeri for x in q]))
        from_ctypes = self.solver.evaluate_arm_batch((sik.Quat * count)(*[sik.Quat(*q) for q in humeri]))
        singles = [self.solver.evaluate_arm(q) for q in humeri]
        expected = [x for pose in singles for joint in (pose.sc, pose.ac, pose.gh) for x in joint]
        for batch in (from_tuples, from_buffer, from_ctypes):
            self.assertEqual(flat(batch), expected)

        directions = [tuple(self.rng.uniform(-1.0, 1.0) for _ in range(3)) for _ in range(count)]
        batch = self.solver.evaluate_direction_batch(array.array("f", [x for d in directions for x in d]))
        singles = [self.solver.evaluate_direction(d) for d in directions]
        self.assertEqual(flat(batch), [x for pose in singles for joint in (pose.sc, pose.ac, pose.gh) for x in joint])

    def test_numpy_arrays_in_and_out(self):
        try:
            import numpy
        except ImportError:
            self.skipTest("NumPy is not installed (the test command installs python3-numpy)")
        count = 257
        humeri = numpy.array([random_quat(self.rng) for _ in range(count)], dtype=numpy.float32)
        expected = flat(self.solver.evaluate_arm_batch([tuple(map(float, q)) for q in humeri]))
        poses = self.solver.evaluate_arm_batch(humeri)
        self.assertEqual(flat(poses), expected)
        # A writable float32 array is read in place, not copied.
        in_place, _ = sik._array(humeri, sik.Quat)
        self.assertEqual(ctypes.addressof(in_place), humeri.ctypes.data)
        # The result viewed as an (n, 3, 4) array without a copy.
        view = numpy.frombuffer(poses, dtype=numpy.float32).reshape(count, 3, 4)
        self.assertEqual(view[5, 2, 3], poses[5].gh.w)
        # Read-only, non-contiguous and float64 arrays are copied, with the same answers.
        humeri.flags.writeable = False
        self.assertEqual(flat(self.solver.evaluate_arm_batch(humeri)), expected)
        wide = numpy.zeros((count, 8), dtype=numpy.float32)
        wide[:, ::2] = humeri
        self.assertEqual(flat(self.solver.evaluate_arm_batch(wide[:, ::2])), expected)
        self.assertEqual(flat(self.solver.evaluate_arm_batch(humeri.astype(numpy.float64))), expected)
        directions = numpy.array([[0.3, -0.9, 0.3], [0.0, -1.0, 0.2]], dtype=numpy.float32)
        self.assertEqual(flat(self.solver.evaluate_direction_batch(directions)),
                         flat(self.solver.evaluate_direction_batch([(0.3, -0.9, 0.3), (0.0, -1.0, 0.2)])))
        elevations = numpy.linspace(0.0, 180.0, 50, dtype=numpy.float32)
        planes = numpy.full(50, 40.0, dtype=numpy.float32)
        self.assertEqual(flat(self.solver.evaluate_batch(elevations, planes)),
                         flat(self.solver.evaluate_batch(list(map(float, elevations)), [40.0] * 50)))

    def test_batches_are_all_or_nothing_and_checked(self):
        elevations = [45.0, 60.0, float("nan"), 90.0]
        with self.assertRaises(sik.ShoulderIkError) as raised:
            self.solver.evaluate_batch(elevations, [40.0] * 4)
        self.assertEqual(raised.exception.status, sik.Status.NOT_FINITE)
        self.assertIn("2", raised.exception.message)
        with self.assertRaises(ValueError):
            self.solver.evaluate_batch([45.0, 60.0], [40.0])
        with self.assertRaises(ValueError):
            self.solver.evaluate_arm_batch(array.array("f", [0.0] * 5))
        self.assertEqual(len(self.solver.evaluate_arm_batch([])), 0)

    def test_joint_angles_and_axes(self):
        pose = self.solver.evaluate(90.0, 40.0)
        angles = self.solver.joint_angles(pose)
        self.assertTrue(all(math.isfinite(x) for joint in (angles.sc, angles.ac, angles.gh) for x in joint))
        for axes in sik.Axes:
            q = sik.axes_convert_quat(pose.gh, sik.Axes.ISB, axes)
            back = sik.axes_convert_quat(q, axes, sik.Axes.ISB)
            self.assertLess(angle_between(tuple(back), tuple(pose.gh)), 1e-6)
            v = sik.axes_convert_vec3((0.1, 0.2, 0.3), sik.Axes.ISB, axes)
            self.assertAlmostEqual(math.sqrt(sum(x * x for x in v)), math.sqrt(0.14), delta=1e-6)
            converted = sik.axes_convert_pose(pose, sik.Axes.ISB, axes)
            self.assertEqual(tuple(converted.sc), tuple(sik.axes_convert_quat(pose.sc, sik.Axes.ISB, axes)))

    def test_a_table_as_text_and_a_bad_one(self):
        with open(os.path.join(ROOT, "data", "ludewig2009.csv"), encoding="utf-8") as table:
            text = table.read()
        with sik.Solver(table_text=text) as from_text:
            for elevation, plane in ((45.0, 0.0), (90.0, 40.0), (120.0, 90.0)):
                self.assertEqual(flat(from_text.evaluate_batch([elevation], [plane])),
                                 flat(self.solver.evaluate_batch([elevation], [plane])))
        with self.assertRaises(sik.ShoulderIkError) as raised:
            sik.Solver(table_text=text.replace("\n", "\nnot a row\n", 3))
        self.assertEqual(raised.exception.status, sik.Status.INVALID_TABLE)
        self.assertIn("line", raised.exception.message)

    def test_closed_objects_refuse_calls(self):
        solver = sik.Solver()
        solver.close()
        solver.close()
        with self.assertRaises(ValueError):
            solver.evaluate(90.0, 40.0)

    def test_threads_share_a_solver(self):
        inputs = [random_quat(self.rng) for _ in range(2000)]
        expected = flat(self.solver.evaluate_arm_batch(inputs))
        results = [None] * 4

        def work(k):
            results[k] = [x for q in inputs for pose in [self.solver.evaluate_arm(q)]
                          for joint in (pose.sc, pose.ac, pose.gh) for x in joint]

        threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        for result in results:
            self.assertEqual(result, expected)


class RigCalls(unittest.TestCase):
    def test_rig_frames(self):
        rng = random.Random(7)
        solver = sik.Solver()
        rig = sik.Rig(solver, isb_rig_desc())
        # The rig keeps its own copy of the solver.
        solver.close()
        with rig:
            animated = sik.Quat(0.05 / math.sqrt(1.0025), 0.0, 0.0, 1.0 / math.sqrt(1.0025))
            frames = []
            for _ in range(100):
                frames.append(sik.RigInput(sik.Quat(0.0, 0.0, 0.0, 1.0), sik.Quat(*random_quat(rng)),
                                           animated, rng.choice([0.0, 0.5, 1.0])))
            outputs = rig.evaluate_batch(frames)
            for frame, output in zip(frames, outputs):
                single = rig.evaluate(frame.thorax, frame.upper_arm, frame.clavicle_local, frame.weight)
                self.assertEqual(flat((sik.RigOutput * 1)(single)), flat((sik.RigOutput * 1)(output)))
                for rotation in (single.clavicle_local, single.scapula_local, single.upper_arm_local):
                    self.assertAlmostEqual(length(rotation), 1.0, delta=1e-5)
                if frame.weight == 0.0:
                    # Weight 0 hands the animation's clavicle back exactly.
                    self.assertEqual(tuple(single.clavicle_local), tuple(animated))
            with self.assertRaises(sik.ShoulderIkError) as raised:
                rig.evaluate((0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0), weight=2.0)
            self.assertEqual(raised.exception.status, sik.Status.OUT_OF_RANGE)
        with self.assertRaises(ValueError):
            rig.evaluate((0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0))

    def test_a_bad_rig_names_its_field(self):
        desc = isb_rig_desc()
        desc.upper_arm.position = desc.clavicle.position
        with sik.Solver() as solver:
            with self.assertRaises(sik.ShoulderIkError) as raised:
                sik.Rig(solver, desc)
        self.assertEqual(raised.exception.status, sik.Status.INVALID_RIG)
        self.assertTrue(raised.exception.message)


if __name__ == "__main__":
    unittest.main()
