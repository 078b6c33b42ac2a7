# SPDX-License-Identifier: MIT OR Apache-2.0
"""Builds a wheel of the Python bindings with the shared library inside:

    python3 make_wheel.py LIBRARY OUT_DIR [--version X.Y.Z]

LIBRARY is the built library (libshoulder_ik.so.X.Y.Z for Linux,
shoulder_ik.dll for Windows). The wheel holds the package ``shoulder_ik``
(this folder's shoulder_ik.py as its __init__.py, which loads the library
beside it) and the library under the name the bindings look for. Its
platform tag is read from the library: win_amd64 for an x86-64 DLL,
manylinux_2_N_<cpu> for an ELF file whose newest glibc symbol version is
2.N. The standard library only: a wheel is a zip with its metadata and a
RECORD of hashes.
"""

import base64
import hashlib
import os
import re
import struct
import sys
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import shoulder_ik  # noqa: E402  (its file names; importing loads no library)
ELF_MACHINES = {62: "x86_64", 183: "aarch64"}


def cargo_version():
    with open(os.path.join(ROOT, "Cargo.toml")) as cargo:
        return re.search(r'^version = "([0-9.]+)"$', cargo.read(), re.M).group(1)


def platform_tag(library):
    """The wheel's platform tag for a built library, from its own bytes."""
    with open(library, "rb") as file:
        data = file.read()
    if data[:2] == b"MZ":  # a PE file: its machine field after the "PE\0\0" signature
        offset = struct.unpack_from("<I", data, 0x3C)[0]
        if data[offset:offset + 4] != b"PE\0\0" or struct.unpack_from("<H", data, offset + 4)[0] != 0x8664:
            raise SystemExit("%s: not an x86-64 Windows DLL" % library)
        return "win_amd64", shoulder_ik.LIBRARY_FILES["windows"]
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        raise SystemExit("%s: not a 64-bit little-endian ELF or PE file" % library)
    machine = ELF_MACHINES.get(struct.unpack_from("<H", data, 18)[0])
    if machine is None:
        raise SystemExit("%s: a CPU this script has no tag for" % library)
    # The symbol versions the library needs are strings in its .dynstr: the
    # newest GLIBC_2.N bounds the glibc it runs on (PEP 600's manylinux_2_N).
    versions = [int(minor) for minor in re.findall(rb"GLIBC_2\.([0-9]+)", data)]
    if not versions:
        raise SystemExit("%s: no glibc symbol versions found" % library)
    return "manylinux_2_%d_%s" % (max(versions), machine), shoulder_ik.LIBRARY_FILES["linux"]


def record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return "%s,sha256=%s,%d" % (name, digest, len(data))


def build(library, out_dir, version):
    tag, library_name = platform_tag(library)
    dist_info = "shoulder_ik-%s.dist-info" % version
    with open(os.path.join(HERE, "README.md")) as readme:
        description = readme.read()
    metadata = "\n".join([
        "Metadata-Version: 2.1",
        "Name: shoulder-ik",
        "Version: %s" % version,
        "Summary: Data-driven shoulder inverse kinematics (measured shoulders, squad-interpolated): Python bindings",
        "License: MIT OR Apache-2.0",
        "Requires-Python: >=3.8",
        "Description-Content-Type: text/markdown",
        "",
        description,
    ])
    wheel = "\n".join([
        "Wheel-Version: 1.0",
        "Generator: shoulder-ik make_wheel.py",
        "Root-Is-Purelib: false",
        "Tag: py3-none-%s" % tag,
        "",
    ])
    files = []
    with open(os.path.join(HERE, "shoulder_ik.py"), "rb") as module:
        files.append(("shoulder_ik/__init__.py", module.read()))
    files.append(("shoulder_ik/py.typed", b""))  # PEP 561: the package's annotations are for type checkers
    with open(library, "rb") as file:
        files.append(("shoulder_ik/" + library_name, file.read()))
    for licence in ("LICENSE-MIT", "LICENSE-APACHE"):
        with open(os.path.join(ROOT, licence), "rb") as file:
            files.append(("%s/%s" % (dist_info, licence), file.read()))
    files.append(("%s/METADATA" % dist_info, metadata.encode()))
    files.append(("%s/WHEEL" % dist_info, wheel.encode()))
    record = [record_line(name, data) for name, data in files] + ["%s/RECORD,," % dist_info]
    files.append(("%s/RECORD" % dist_info, ("\n".join(record) + "\n").encode()))
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, "shoulder_ik-%s-py3-none-%s.whl" % (version, tag))
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as archive:
        for name, data in files:
            info = zipfile.ZipInfo(name, date_time=(2026, 1, 1, 0, 0, 0))  # reproducible
            info.external_attr = 0o644 << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            archive.writestr(info, data)
    return path


def main(argv):
    arguments = list(argv[1:])
    version = cargo_version()
    if "--version" in arguments:
        index = arguments.index("--version")
        version = arguments[index + 1]
        del arguments[index:index + 2]
    if len(arguments) != 2:
        raise SystemExit(__doc__)
    print(build(arguments[0], arguments[1], version))


if __name__ == "__main__":
    main(sys.argv)
