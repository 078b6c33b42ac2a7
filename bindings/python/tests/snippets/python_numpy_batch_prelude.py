# SPDX-License-Identifier: MIT OR Apache-2.0
# What the batch snippet takes as given: NumPy (the test is skipped, exit 77,
# where it is not installed), a solver and two humeri.
import sys

try:
    import numpy  # noqa: F401
except ImportError:
    print("python snippet: NumPy is not installed")
    sys.exit(77)
import shoulder_ik as sik

solver = sik.Solver()
humeri = [(0.0, 0.0, 0.38, 0.92), (0.2, -0.1, 0.3, 0.9)]
