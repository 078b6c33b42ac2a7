# SPDX-License-Identifier: MIT OR Apache-2.0
"""Python bindings for shoulder-ik's C API, through ctypes (no build step).

One file, the standard library only. It loads the shared library
(``libshoulder_ik.so.0.2``, ``shoulder_ik.dll`` or ``libshoulder_ik.dylib``)
and wraps each export with the conventions of the C header
(``include/shoulder_ik.h``): angles in degrees, quaternions (x, y, z, w),
frames and sides as documented there. A call that fails raises
:class:`ShoulderIkError` with the status and the library's message; a call
that succeeds returns new ctypes structures (or arrays of them for batches).

Batches take a ctypes array of the element type (read in place), any
C-contiguous float32 buffer of the right size (``array.array('f')``, a
NumPy ``float32`` array of shape ``(n, 4)`` or ``(n, 3)``: read in place),
or a sequence of tuples (copied). They return a ctypes array, itself a
buffer: ``numpy.frombuffer(poses, numpy.float32).reshape(-1, 3, 4)`` views
it without a copy.

Threads: a solver or rig may be used from many threads at once (ctypes
releases the GIL during each call); ``close`` must not run while another
thread uses the object.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import enum
import os
import sys
from typing import Any, Callable, Iterator, Optional, Sequence, Tuple, Type, TypeVar, Union

__all__ = [
    "ABI_MAJOR",
    "ABI_MINOR",
    "Axes",
    "Bone",
    "Interpolation",
    "JointAngles",
    "LIBRARY_FILES",
    "Options",
    "OutOfRange",
    "Quat",
    "RIG_HAS_SCAPULA",
    "Rig",
    "RigDesc",
    "RigInput",
    "RigOutput",
    "ShoulderIkError",
    "ShoulderPose",
    "Side",
    "Solver",
    "Status",
    "Vec3",
    "axes_convert_pose",
    "axes_convert_quat",
    "axes_convert_vec3",
    "library",
    "load_library",
    "status_name",
    "version",
]

#: The ABI these bindings were written against: the library's
#: ``SIK_VERSION_MAJOR`` and ``SIK_VERSION_MINOR``. Before 1.0 every minor
#: version is an ABI of its own, so the loader requires both to match.
ABI_MAJOR = 0
ABI_MINOR = 2

#: ``SikRigDesc.flags``: the rig has a scapula bone between clavicle and upper arm.
RIG_HAS_SCAPULA = 1

#: The shared library's file name on each system ("linux", "windows",
#: "macos"): on Linux its SONAME, which carries the ABI.
LIBRARY_FILES = {
    "linux": "libshoulder_ik.so.%d.%d" % (ABI_MAJOR, ABI_MINOR),
    "windows": "shoulder_ik.dll",
    "macos": "libshoulder_ik.dylib",
}


class Status(enum.IntEnum):
    """``SikStatus`` (explicit, append-only values)."""

    OK = 0
    NULL_ARGUMENT = 1
    NOT_FINITE = 2
    OUT_OF_RANGE = 3
    INVALID_TABLE = 4
    INVALID_OPTIONS = 5
    INTERNAL_PANIC = 6
    ZERO_LENGTH = 7
    INVALID_RIG = 8
    INVALID_ARGUMENT = 9


class Interpolation(enum.IntEnum):
    """``SIK_INTERPOLATION_*``."""

    SEED_SQUAD = 0
    SLERP = 1
    C1_SQUAD = 2


class Side(enum.IntEnum):
    """``SIK_SIDE_*``."""

    RIGHT = 0
    LEFT = 1


class OutOfRange(enum.IntEnum):
    """``SIK_OUT_OF_RANGE_*``."""

    CLAMP = 0
    REJECT = 1


class Axes(enum.IntEnum):
    """``SIK_AXES_*``: the axes a rig or a conversion speaks."""

    ISB = 0
    UNITY = 1
    UNREAL = 2
    GLTF = 3


def _field_text(value: object) -> str:
    if isinstance(value, float):
        return "%.7g" % value
    if isinstance(value, ctypes.Array):
        return "[%s]" % ", ".join(_field_text(item) for item in value)
    return repr(value)


class _Struct(ctypes.Structure):
    """A structure whose repr shows its fields, as ``Name(field=value, ...)``."""

    def __repr__(self) -> str:
        fields = ", ".join("%s=%s" % (field[0], _field_text(getattr(self, field[0]))) for field in self._fields_)
        return "%s(%s)" % (type(self).__name__, fields)


class _Floats(_Struct):
    """A structure of float fields that reads as a tuple."""

    def __iter__(self) -> Iterator[float]:
        return (getattr(self, field[0]) for field in self._fields_)

    def __eq__(self, other: object) -> bool:
        try:
            return tuple(self) == tuple(other)  # type: ignore[arg-type]  # any iterable of floats
        except TypeError:
            return NotImplemented


class Quat(_Floats):
    """``SikQuat``: a rotation (x, y, z, w), w the scalar part."""

    x: float
    y: float
    z: float
    w: float
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float), ("z", ctypes.c_float), ("w", ctypes.c_float)]


class Vec3(_Floats):
    """``SikVec3``."""

    x: float
    y: float
    z: float
    _fields_ = [("x", ctypes.c_float), ("y", ctypes.c_float), ("z", ctypes.c_float)]


class ShoulderPose(_Struct):
    """``SikShoulderPose``: SC (clavicle in thorax), AC (scapula in clavicle), GH (humerus in scapula)."""

    sc: Quat
    ac: Quat
    gh: Quat
    _fields_ = [("sc", Quat), ("ac", Quat), ("gh", Quat)]


class JointAngles(_Struct):
    """``SikJointAngles``: each joint's angles in the table's Euler sequences (degrees)."""

    sc: ctypes.Array[ctypes.c_float]
    ac: ctypes.Array[ctypes.c_float]
    gh: ctypes.Array[ctypes.c_float]
    _fields_ = [("sc", ctypes.c_float * 3), ("ac", ctypes.c_float * 3), ("gh", ctypes.c_float * 3)]


class Options(_Struct):
    """``SikOptions``; :func:`Options.default` sets ``struct_size``."""

    struct_size: int
    interpolation: int
    side: int
    out_of_range: int
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("interpolation", ctypes.c_uint32),
        ("side", ctypes.c_uint32),
        ("out_of_range", ctypes.c_uint32),
    ]

    @staticmethod
    def default() -> Options:
        options: Options = library().sik_options_default()
        return options


class Bone(_Struct):
    """``SikBone``: a bone's model-space rotation and origin."""

    rotation: Quat
    position: Vec3
    _fields_ = [("rotation", Quat), ("position", Vec3)]


class RigDesc(_Struct):
    """``SikRigDesc``: a skeleton's bind pose; :func:`RigDesc.default` sets ``struct_size``."""

    struct_size: int
    axes: int
    flags: int
    up: Vec3
    forward: Vec3
    thorax: Bone
    clavicle: Bone
    scapula: Bone
    upper_arm: Bone
    elbow: Vec3
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("axes", ctypes.c_uint32),
        ("flags", ctypes.c_uint32),
        ("up", Vec3),
        ("forward", Vec3),
        ("thorax", Bone),
        ("clavicle", Bone),
        ("scapula", Bone),
        ("upper_arm", Bone),
        ("elbow", Vec3),
    ]

    @staticmethod
    def default() -> RigDesc:
        desc: RigDesc = library().sik_rig_desc_default()
        return desc


class RigInput(_Struct):
    """``SikRigInput``: one frame for one side, in the rig's axes."""

    thorax: Quat
    upper_arm: Quat
    clavicle_local: Quat
    weight: float
    _fields_ = [
        ("thorax", Quat),
        ("upper_arm", Quat),
        ("clavicle_local", Quat),
        ("weight", ctypes.c_float),
    ]


class RigOutput(_Struct):
    """``SikRigOutput``: the local rotations to write into the skeleton."""

    clavicle_local: Quat
    scapula_local: Quat
    upper_arm_local: Quat
    _fields_ = [("clavicle_local", Quat), ("scapula_local", Quat), ("upper_arm_local", Quat)]


class ShoulderIkError(Exception):
    """A call returned a status other than ``SIK_OK``."""

    status: Union[Status, int]
    message: str

    def __init__(self, status: int, message: str) -> None:
        try:
            self.status = Status(status)
        except ValueError:
            self.status = status
        self.message = message
        super().__init__("%s: %s" % (status_name(status), message))


_c_status = ctypes.c_int32
_POINTER = ctypes.POINTER
# (name, result type, argument types) of every export these bindings use.
_SIGNATURES = [
    ("sik_status_name", ctypes.c_char_p, [ctypes.c_int32]),
    ("sik_last_error_message", ctypes.c_char_p, []),
    ("sik_version", ctypes.c_uint32, []),
    ("sik_options_default", Options, []),
    ("sik_solver_new", _c_status, [_POINTER(Options), _POINTER(ctypes.c_void_p)]),
    ("sik_solver_new_from_table", _c_status,
     [ctypes.c_char_p, ctypes.c_size_t, _POINTER(Options), _POINTER(ctypes.c_void_p)]),
    ("sik_solver_free", None, [ctypes.c_void_p]),
    ("sik_solver_evaluate", _c_status,
     [ctypes.c_void_p, ctypes.c_float, ctypes.c_float, _POINTER(ShoulderPose)]),
    ("sik_solver_evaluate_arm", _c_status, [ctypes.c_void_p, Quat, _POINTER(ShoulderPose)]),
    ("sik_solver_evaluate_direction", _c_status, [ctypes.c_void_p, Vec3, _POINTER(ShoulderPose)]),
    ("sik_solver_evaluate_batch", _c_status,
     [ctypes.c_void_p, _POINTER(ctypes.c_float), _POINTER(ctypes.c_float), ctypes.c_size_t,
      _POINTER(ShoulderPose)]),
    ("sik_solver_evaluate_arm_batch", _c_status,
     [ctypes.c_void_p, _POINTER(Quat), ctypes.c_size_t, _POINTER(ShoulderPose)]),
    ("sik_solver_evaluate_direction_batch", _c_status,
     [ctypes.c_void_p, _POINTER(Vec3), ctypes.c_size_t, _POINTER(ShoulderPose)]),
    ("sik_solver_joint_angles", _c_status,
     [ctypes.c_void_p, _POINTER(ShoulderPose), _POINTER(JointAngles)]),
    ("sik_rig_desc_default", RigDesc, []),
    ("sik_rig_new", _c_status, [ctypes.c_void_p, _POINTER(RigDesc), _POINTER(ctypes.c_void_p)]),
    ("sik_rig_evaluate", _c_status, [ctypes.c_void_p, _POINTER(RigInput), _POINTER(RigOutput)]),
    ("sik_rig_evaluate_batch", _c_status,
     [ctypes.c_void_p, _POINTER(RigInput), ctypes.c_size_t, _POINTER(RigOutput)]),
    ("sik_rig_free", None, [ctypes.c_void_p]),
    ("sik_axes_convert_quat", _c_status, [Quat, ctypes.c_uint32, ctypes.c_uint32, _POINTER(Quat)]),
    ("sik_axes_convert_vec3", _c_status, [Vec3, ctypes.c_uint32, ctypes.c_uint32, _POINTER(Vec3)]),
    ("sik_axes_convert_pose", _c_status,
     [_POINTER(ShoulderPose), ctypes.c_uint32, ctypes.c_uint32, _POINTER(ShoulderPose)]),
]

_library: Optional[ctypes.CDLL] = None

# What the conversions and batches accept: a structure or a tuple of its
# fields; for batches also a ctypes array or a float32 buffer (NumPy, array).
QuatLike = Union["Quat", Sequence[float]]
Vec3Like = Union["Vec3", Sequence[float]]
_S = TypeVar("_S", bound=ctypes.Structure)
_O = TypeVar("_O", bound="_Owned")


def _default_names() -> list[str]:
    if sys.platform.startswith("win"):
        return [LIBRARY_FILES["windows"]]
    if sys.platform == "darwin":
        return [LIBRARY_FILES["macos"]]
    return [LIBRARY_FILES["linux"], "libshoulder_ik.so"]


def load_library(path: Optional[str] = None) -> ctypes.CDLL:
    """Loads the shared library and checks its ABI version.

    ``path``, else the environment variable ``SHOULDER_IK_LIBRARY`` (either
    must load: no other library is tried then), else the platform's name
    for it next to this file, else the loader's search (``LD_LIBRARY_PATH``,
    ``PATH``, ...). Raises ``OSError`` when none loads or the library's ABI
    is not this file's. Later calls of the module's functions use the
    library loaded last.
    """
    global _library
    explicit = path or os.environ.get("SHOULDER_IK_LIBRARY")
    candidates: list[Optional[str]]
    if explicit:
        candidates = [explicit]
    else:
        here = os.path.dirname(os.path.abspath(__file__))
        candidates = [os.path.join(here, name) for name in _default_names()]
        candidates += _default_names() + [ctypes.util.find_library("shoulder_ik")]
    errors: list[str] = []
    for candidate in candidates:
        if not candidate or (not explicit and os.sep in candidate and not os.path.exists(candidate)):
            continue
        try:
            loaded = ctypes.CDLL(candidate)
        except OSError as error:
            errors.append("%s: %s" % (candidate, error))
            continue
        # The ABI first: a library of another one may lack exports named below.
        loaded.sik_version.restype = ctypes.c_uint32
        loaded.sik_version.argtypes = []
        major, minor, _ = _version_parts(loaded.sik_version())
        if (major, minor) != (ABI_MAJOR, ABI_MINOR):
            raise OSError(
                "%s has ABI %d.%d; these bindings need %d.%d" % (candidate, major, minor, ABI_MAJOR, ABI_MINOR)
            )
        for name, result, arguments in _SIGNATURES:
            function = getattr(loaded, name)
            function.restype = result
            function.argtypes = arguments
        _library = loaded
        return loaded
    raise OSError("shoulder-ik's library not found (set SHOULDER_IK_LIBRARY): " + "; ".join(errors))


def library() -> ctypes.CDLL:
    """The loaded library (loaded on first use by :func:`load_library`)."""
    return _library if _library is not None else load_library()


def status_name(status: int) -> str:
    """The C name of a status value, such as ``"SIK_OK"``."""
    name: bytes = library().sik_status_name(int(status))
    return name.decode()


def _version_parts(packed: int) -> Tuple[int, int, int]:
    """``sik_version``'s ``(major << 16) | (minor << 8) | patch`` as a tuple."""
    return (packed >> 16, (packed >> 8) & 0xFF, packed & 0xFF)


def version() -> Tuple[int, int, int]:
    """The library's version as (major, minor, patch)."""
    return _version_parts(library().sik_version())


def _check(status: int) -> None:
    if status != Status.OK:
        message = library().sik_last_error_message()
        raise ShoulderIkError(status, message.decode(errors="replace") if message else "")


def _quat(value: QuatLike) -> Quat:
    return value if isinstance(value, Quat) else Quat(*value)


def _vec3(value: Vec3Like) -> Vec3:
    return value if isinstance(value, Vec3) else Vec3(*value)


def _as_buffer(values: Any, element: Type[Any]) -> Optional[Tuple[Any, int]]:
    """``values`` as a ctypes array of ``element`` without converting its
    elements: a ctypes array of that type as it is, a C-contiguous float32
    buffer read in place (copied if read-only); ``None`` for anything else."""
    if isinstance(values, ctypes.Array) and values._type_ is element:
        return values, len(values)
    try:
        view = memoryview(values)
    except TypeError:
        return None
    if view.format not in ("f", "<f", "=f") or not view.c_contiguous:
        return None
    if view.nbytes % ctypes.sizeof(element):
        raise ValueError("a float32 buffer of whole %s elements" % element.__name__)
    count = view.nbytes // ctypes.sizeof(element)
    array_type = element * count
    if view.readonly:
        return array_type.from_buffer_copy(view), count
    return array_type.from_buffer(view.cast("B")), count


def _array(values: Any, element: Type[_S]) -> Tuple[ctypes.Array[_S], int]:
    """A ctypes array of ``element`` structures holding ``values`` (in place where it can)."""
    found = _as_buffer(values, element)
    if found is not None:
        return found
    items = [item if isinstance(item, element) else element(*item) for item in values]
    array: ctypes.Array[_S] = (element * len(items))(*items)
    return array, len(items)


def _floats(values: Any) -> Tuple[ctypes.Array[ctypes.c_float], int]:
    """A ctypes array of floats holding ``values`` (in place where it can)."""
    found = _as_buffer(values, ctypes.c_float)
    if found is not None:
        return found
    items = [float(value) for value in values]
    floats = (ctypes.c_float * len(items))(*items)
    return floats, len(items)


class _Owned:
    """An object that owns one of the library's handles (``SikSolver *``,
    ``SikRig *``): released by :meth:`close`, by leaving a ``with`` block or
    when collected, after which its calls raise ``ValueError``."""

    _free = ""  # the export that releases the handle
    _handle: Optional[ctypes.c_void_p] = None
    _lib: ctypes.CDLL

    def _open(self, create: Callable[..., int], *arguments: Any) -> None:
        """Takes the handle that ``create(*arguments, &handle)`` makes."""
        handle = ctypes.c_void_p()
        _check(create(*arguments, ctypes.byref(handle)))
        self._handle = handle

    def _batch(self, evaluate: Callable[..., int], values: Any, element: Type[Any],
               result: Type[_S]) -> ctypes.Array[_S]:
        """``evaluate(handle, inputs, count, outputs)`` on ``values`` as an
        array of ``element`` (:func:`_array`), its outputs a new array of ``result``."""
        inputs, count = _array(values, element)
        outputs = (result * count)()
        _check(evaluate(self.handle, inputs, count, outputs))
        return outputs

    def close(self) -> None:
        """Releases the handle (a second call does nothing)."""
        handle, self._handle = self._handle, None
        if handle:
            getattr(self._lib, self._free)(handle)

    __del__ = close

    def __enter__(self: _O) -> _O:
        return self

    def __exit__(self, *_: object) -> None:
        self.close()

    @property
    def handle(self) -> ctypes.c_void_p:
        """The handle as a ``ctypes.c_void_p``, for calling the C API directly."""
        if not self._handle:
            raise ValueError("this %s was closed" % type(self).__name__)
        return self._handle


class Solver(_Owned):
    """A solver on the embedded table (Ludewig et al. 2009), or on table text.

    ``Solver(interpolation=..., side=..., out_of_range=...)``;
    ``Solver(table_text=open("table.csv").read())`` for a table of one's own
    (the shoulder-ik table format). Use it in a ``with`` block, or call
    :meth:`close` (rigs made from it stay valid); it is also released when
    collected.
    """

    _free = "sik_solver_free"

    def __init__(self, interpolation: Interpolation = Interpolation.SEED_SQUAD, side: Side = Side.RIGHT,
                 out_of_range: OutOfRange = OutOfRange.CLAMP,
                 table_text: Union[str, bytes, None] = None) -> None:
        self._lib = library()
        options = self._lib.sik_options_default()
        options.interpolation = int(interpolation)
        options.side = int(side)
        options.out_of_range = int(out_of_range)
        if table_text is None:
            self._open(self._lib.sik_solver_new, ctypes.byref(options))
        else:
            text = table_text.encode() if isinstance(table_text, str) else bytes(table_text)
            self._open(self._lib.sik_solver_new_from_table, text, len(text), ctypes.byref(options))

    def evaluate(self, elevation_deg: float, plane_deg: float) -> ShoulderPose:
        """Paper mode: the pose at humerothoracic elevation and plane of elevation (degrees)."""
        pose = ShoulderPose()
        _check(self._lib.sik_solver_evaluate(self.handle, elevation_deg, plane_deg, ctypes.byref(pose)))
        return pose

    def evaluate_arm(self, humerus_in_thorax: QuatLike) -> ShoulderPose:
        """Arm mode: the pose whose chain SC·AC·GH is this humerus (a quaternion, any length)."""
        pose = ShoulderPose()
        _check(self._lib.sik_solver_evaluate_arm(self.handle, _quat(humerus_in_thorax), ctypes.byref(pose)))
        return pose

    def evaluate_direction(self, humerus_axis_in_thorax: Vec3Like) -> ShoulderPose:
        """Arm mode from the GH→elbow direction alone (any length), with the data's axial rotation."""
        pose = ShoulderPose()
        _check(self._lib.sik_solver_evaluate_direction(self.handle, _vec3(humerus_axis_in_thorax), ctypes.byref(pose)))
        return pose

    def evaluate_batch(self, elevations_deg: Any, planes_deg: Any) -> ctypes.Array[ShoulderPose]:
        """Paper mode for many postures: all or nothing."""
        elevations, count = _floats(elevations_deg)
        planes, plane_count = _floats(planes_deg)
        if plane_count != count:
            raise ValueError("%d elevations but %d planes" % (count, plane_count))
        poses = (ShoulderPose * count)()
        _check(self._lib.sik_solver_evaluate_batch(self.handle, elevations, planes, count, poses))
        return poses

    def evaluate_arm_batch(self, humeri_in_thorax: Any) -> ctypes.Array[ShoulderPose]:
        """Arm mode for many humeri: all or nothing."""
        return self._batch(self._lib.sik_solver_evaluate_arm_batch, humeri_in_thorax, Quat, ShoulderPose)

    def evaluate_direction_batch(self, humerus_axes_in_thorax: Any) -> ctypes.Array[ShoulderPose]:
        """Direction calls for many directions: all or nothing."""
        return self._batch(self._lib.sik_solver_evaluate_direction_batch, humerus_axes_in_thorax, Vec3, ShoulderPose)

    def joint_angles(self, pose: ShoulderPose) -> JointAngles:
        """A pose's joint angles in the table's Euler sequences (degrees)."""
        angles = JointAngles()
        _check(self._lib.sik_solver_joint_angles(self.handle, ctypes.byref(pose), ctypes.byref(angles)))
        return angles


class Rig(_Owned):
    """Rig mode: a game skeleton's bind pose, for the side of ``solver``.

    The rig keeps its own copy of the solver (closing the solver first is
    allowed).
    """

    _free = "sik_rig_free"

    def __init__(self, solver: Solver, desc: RigDesc) -> None:
        self._lib = library()
        self._open(self._lib.sik_rig_new, solver.handle, ctypes.byref(desc))

    def evaluate(self, thorax: QuatLike, upper_arm: QuatLike,
                 clavicle_local: QuatLike = (0.0, 0.0, 0.0, 1.0), weight: float = 1.0) -> RigOutput:
        """One frame: the thorax and upper arm (model space), the animation's clavicle and the weight."""
        frame = RigInput(_quat(thorax), _quat(upper_arm), _quat(clavicle_local), weight)
        output = RigOutput()
        _check(self._lib.sik_rig_evaluate(self.handle, ctypes.byref(frame), ctypes.byref(output)))
        return output

    def evaluate_batch(self, frames: Any) -> ctypes.Array[RigOutput]:
        """Many frames (``RigInput``s, or tuples of their fields): all or nothing."""
        return self._batch(self._lib.sik_rig_evaluate_batch, frames, RigInput, RigOutput)


def axes_convert_quat(q: QuatLike, from_axes: Axes, to_axes: Axes) -> Quat:
    """A rotation re-expressed from one set of axes in another."""
    out = Quat()
    _check(library().sik_axes_convert_quat(_quat(q), int(from_axes), int(to_axes), ctypes.byref(out)))
    return out


def axes_convert_vec3(v: Vec3Like, from_axes: Axes, to_axes: Axes) -> Vec3:
    """A vector re-expressed from one set of axes in another."""
    out = Vec3()
    _check(library().sik_axes_convert_vec3(_vec3(v), int(from_axes), int(to_axes), ctypes.byref(out)))
    return out


def axes_convert_pose(pose: ShoulderPose, from_axes: Axes, to_axes: Axes) -> ShoulderPose:
    """A pose's three rotations re-expressed from one set of axes in another."""
    out = ShoulderPose()
    _check(library().sik_axes_convert_pose(ctypes.byref(pose), int(from_axes), int(to_axes), ctypes.byref(out)))
    return out
