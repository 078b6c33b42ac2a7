#!/usr/bin/env bash
# SPDX-License-Identifier: MIT OR Apache-2.0
# A Python venv at DIR with REQUIREMENT (say mypy==2.5.0) installed from
# PyPI by pip, wheels only; kept between local runs while DIR/.requirement
# names the same requirement, made again otherwise.
#
#   bash .ci/pip-venv.sh DIR REQUIREMENT
set -euo pipefail
venv=$1
requirement=$2
if [ "$(cat "$venv/.requirement" 2>/dev/null)" != "$requirement" ]; then
    rm -rf "$venv"
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --disable-pip-version-check --only-binary=:all: "$requirement"
    echo "$requirement" > "$venv/.requirement"
fi
