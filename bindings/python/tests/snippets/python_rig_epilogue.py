# SPDX-License-Identifier: MIT OR Apache-2.0
# The outputs put the upper arm where the frame asked (its parent is the
# clavicle: no scapula bone), and the clavicle moved from the T-pose's.
chain = mul(chest_now, mul(tuple(out.clavicle_local), tuple(out.upper_arm_local)))
dot = abs(sum(a * b for a, b in zip(chain, upper_arm_now)))
arm_error = 2.0 * math.acos(min(1.0, dot / math.sqrt(sum(c * c for c in chain))))
clavicle_moved = 2.0 * math.acos(min(1.0, abs(out.clavicle_local.w)))
assert arm_error < 1e-5, arm_error
assert clavicle_moved > 1e-3, clavicle_moved
print(f"python snippet: arm within {arm_error:.2e} rad, clavicle turned {math.degrees(clavicle_moved):.2f} deg")
