# SPDX-License-Identifier: MIT OR Apache-2.0
"""The bindings' type annotations, checked by mypy:

    python3 test_types.py MYPY

``mypy --strict`` must accept shoulder_ik.py and the example, and must
refuse exactly the lines of types_misuse.py marked "refused" (so the
annotations are seen to constrain calls, not merely to be present).
"""

import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
BINDINGS = os.path.dirname(HERE)


def mypy(executable, *files):
    environment = dict(os.environ, MYPYPATH=BINDINGS)
    arguments = [executable, "--strict", "--no-error-summary", "--cache-dir", os.devnull, *files]
    return subprocess.run(arguments, env=environment, capture_output=True, text=True, cwd=BINDINGS)


def main(executable):
    accepted = mypy(executable, "shoulder_ik.py", os.path.join("examples", "elevation_sweep.py"))
    if accepted.returncode != 0:
        raise SystemExit("mypy --strict refused the bindings or the example:\n" + accepted.stdout + accepted.stderr)
    misuse = os.path.join(HERE, "types_misuse.py")
    with open(misuse) as source:
        marked = {number for number, line in enumerate(source, 1) if line.rstrip().endswith("# refused")}
    refused = mypy(executable, misuse)
    reported = {int(number) for number in re.findall(r"types_misuse\.py:(\d+): error:", refused.stdout)}
    if reported != marked:
        raise SystemExit("mypy reported lines %s of types_misuse.py, %s are marked:\n%s"
                         % (sorted(reported), sorted(marked), refused.stdout + refused.stderr))
    print("python types: the bindings and the example pass mypy --strict; the %d misuses are each refused"
          % len(marked))


main(*sys.argv[1:])
