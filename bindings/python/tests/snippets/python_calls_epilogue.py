# SPDX-License-Identifier: MIT OR Apache-2.0
# The calls answered: the angles are the table's three joints' three each,
# and a table of one's own (here a copy of the shipped one) gives the
# embedded table's poses.
assert all(len(tuple(joint)) == 3 for joint in (angles.sc, angles.ac, angles.gh)), angles
with sik.Solver() as embedded:
    assert tuple(mine.evaluate(90.0, 40.0).sc) == tuple(embedded.evaluate(90.0, 40.0).sc)
left.close()
mine.close()
print("python snippet: ran")
