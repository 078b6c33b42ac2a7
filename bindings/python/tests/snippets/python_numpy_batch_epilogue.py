# SPDX-License-Identifier: MIT OR Apache-2.0
# The batch read in place as (n, 3, 4): the same SC as a single call gives.
assert poses.shape == (2, 3, 4), poses.shape
single = solver.evaluate_arm(humeri[1])
assert tuple(poses[1, 0]) == tuple(single.sc), (poses[1, 0], single.sc)
print("python snippet: ran")
solver.close()
