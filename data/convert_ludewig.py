#!/usr/bin/env python3
"""Write data/ludewig2009.csv from the 36 per-angle CSVs of the Ludewig table.

Usage: python3 data/convert_ludewig.py RAW_FOLDER > data/ludewig2009.csv
(RAW_FOLDER: the 36 raw CSVs named in data/README.md)

The output is the shoulder-ik table format (see data/README.md): one row per
(plane, elevation), the values copied digit for digit from the sources.
"""
import csv
import os
import sys

PLANES = [("Frontal", 0), ("Scapular", 40), ("Sagittal", 90)]
JOINTS = [
    ("SC", "Y-X'-Z''", ["SC_protraction", "SC_elevation", "SC_rotation"]),
    ("AC", "Y-X'-Z''", ["AC_protraction", "AC_medRotation", "AC_antRotation"]),
    ("GH", "X-Z'-Y''", ["GH_abduction", "GH_flexion", "GH_rotation"]),
]


def read_column(folder, angle, plane_name):
    path = os.path.join(folder, f"{angle}_elevation{plane_name}.csv")
    with open(path, encoding="utf-8-sig", newline="") as handle:
        return [(row[0].strip(), row[1].strip()) for row in csv.reader(handle) if row]


def main():
    folder = sys.argv[1]
    out = sys.stdout
    out.write(
        "# Mean shoulder joint angles of asymptomatic shoulders, bone-pin measurements,\n"
        "# Ludewig et al., J Bone Joint Surg Am 91(2):378-389, 2009 (doi:10.2106/JBJS.G.01483),\n"
        "# tabulated by Lawrence et al., J Orthop Sports Phys Ther 44(9), 2014.\n"
        "# Sources and licence: data/README.md. Format: data/README.md.\n"
        "shoulder-ik-table,1\n"
        "unit,deg\n"
    )
    for name, sequence, columns in JOINTS:
        out.write(",".join(["joint", name, sequence] + columns) + "\n")
    all_columns = [c for _, _, cols in JOINTS for c in cols]
    out.write(",".join(["columns", "plane_deg", "elevation_deg"] + all_columns) + "\n")
    for plane_name, plane_deg in PLANES:
        columns = [read_column(folder, c, plane_name) for c in all_columns]
        elevations = [e for e, _ in columns[0]]
        for column in columns:
            assert [e for e, _ in column] == elevations, "elevations differ between files"
        for row, elevation in enumerate(elevations):
            values = [column[row][1] for column in columns]
            out.write(",".join([str(plane_deg), elevation] + values) + "\n")


if __name__ == "__main__":
    main()
