# SPDX-License-Identifier: MIT OR Apache-2.0
"""The wheel as a user installs it:

    python3 test_wheel.py LIBRARY WORK_FOLDER VECTORS_CSV

Builds the wheel of LIBRARY (make_wheel.py), installs it with pip into a
fresh virtual environment (the system's site packages visible, for NumPy;
no index), and runs the bindings' unit tests and the conformance vectors
with that environment's Python against the installed package: no
SHOULDER_IK_LIBRARY, nothing of the repository on the path.
"""

import os
import re
import shutil
import subprocess
import sys
import venv

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import make_wheel  # noqa: E402


def run(arguments, environment, **keywords):
    print("$ " + " ".join(arguments), flush=True)
    return subprocess.run(arguments, env=environment, check=True, **keywords)


def main(library, work, vectors):
    shutil.rmtree(work, ignore_errors=True)
    version = make_wheel.cargo_version()
    wheel = make_wheel.build(library, os.path.join(work, "dist"), version)
    environment_dir = os.path.join(work, "venv")
    venv.create(environment_dir, system_site_packages=True, with_pip=True)
    python = os.path.join(environment_dir, "bin", "python")
    environment = {key: value for key, value in os.environ.items()
                   if key not in ("SHOULDER_IK_LIBRARY", "PYTHONPATH")}
    environment["PYTHONDONTWRITEBYTECODE"] = "1"
    run([python, "-m", "pip", "install", "--no-index", "--no-deps", "--quiet", wheel], environment)
    shown = run([python, "-m", "pip", "show", "shoulder-ik"], environment, capture_output=True, text=True).stdout
    if "Version: %s" % version not in shown:
        raise SystemExit("pip shows another version:\n" + shown)
    where = run([python, "-c", "import shoulder_ik as s; print(s.__file__); print(s.library()._name)"],
                environment, capture_output=True, text=True, cwd=work).stdout.split("\n")
    package = os.path.dirname(where[0])
    if not package.startswith(os.path.abspath(environment_dir)) or os.path.dirname(where[1]) != package:
        raise SystemExit("the package or its library was not the installed one: %s" % where)
    if not os.path.isfile(os.path.join(package, "py.typed")):
        raise SystemExit("the installed package has no py.typed marker (PEP 561)")
    environment["SIK_TEST_INSTALLED"] = "1"
    run([python, "-m", "unittest", "-q", "test_shoulder_ik"], environment, cwd=HERE)
    output = run([python, "test_conformance.py", vectors], environment, cwd=HERE, capture_output=True,
                 text=True).stdout
    print(output.strip().splitlines()[-1])
    if not re.search(r"python conformance: [0-9]+ cases, 0 failed", output):
        raise SystemExit("conformance vectors failed:\n" + output)
    print("wheel %s: installed by pip, its library loaded from %s; unit tests and conformance vectors passed"
          % (os.path.basename(wheel), os.path.relpath(where[1], environment_dir)))


main(*sys.argv[1:])
