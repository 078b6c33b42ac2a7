# SPDX-License-Identifier: MIT OR Apache-2.0
# The README's snippet answered: the scapular plane's golden SC at 90 deg
# (docs/conventions.md) and one pose per direction of the batch.
assert abs(pose.sc.w - 0.9490) < 1e-3 and abs(pose.sc.y + 0.2536) < 1e-3, pose.sc
assert len(poses) == 2, len(poses)
print("python snippet: ran")
