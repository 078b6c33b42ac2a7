#!/usr/bin/env bash
# SPDX-License-Identifier: MIT OR Apache-2.0
# The Linux ARM64 wheel as an ARM64 user installs it, on this x86-64 machine:
#
#   bash .ci/test-arm64-wheel.sh WHEEL PIP WORK
#
# PIP (a host pip, e.g. a venv's) installs WHEEL for aarch64 (pip's
# --platform: the wheel's tags must admit manylinux_2_34_aarch64 and CPython
# 3.11), with NumPy's aarch64 wheel from PyPI beside it, into WORK/site; then
# Debian 12's own arm64 Python 3.11 (its .debs unpacked into WORK/root by a
# private apt state, nothing installed on this machine) runs the bindings'
# unit tests and the conformance vectors under qemu-aarch64 against that
# package: no SHOULDER_IK_LIBRARY, nothing of the repository on the path.
set -euo pipefail
cd "$(dirname "$0")/.."
wheel=$1
pip=$2
work=$3
root=$work/root
site=$work/site

if [ ! -f "$root/.complete" ]; then
    echo "   Debian's arm64 Python into $root"
    rm -rf "$work/apt" "$work/debs" "$root"
    mkdir -p "$work/apt/lists/partial" "$work/apt/cache/archives/partial" "$work/debs"
    touch "$work/apt/status"
    apt=(-o APT::Architecture=arm64 -o APT::Architectures::=arm64 -o Dir::State::Lists="$work/apt/lists"
         -o Dir::Cache="$work/apt/cache" -o Dir::State::Status="$work/apt/status")
    apt-get "${apt[@]}" -qq update
    # The interpreter, its standard library, and the libraries they and the
    # wheel's library link (libgcc_s: Rust's unwinder).
    # (apt warns that it downloads as root, unsandboxed: said only on failure.)
    if ! (cd "$work/debs" && apt-get "${apt[@]}" -qq download libc6 libgcc-s1 zlib1g libexpat1 libffi8 \
            python3.11-minimal libpython3.11-minimal libpython3.11-stdlib) > "$work/download.log" 2>&1; then
        cat "$work/download.log"
        exit 1
    fi
    for deb in "$work"/debs/*.deb; do
        dpkg -x "$deb" "$root"
    done
    touch "$root/.complete"
fi
python=(qemu-aarch64 -L "$root" "$root/usr/bin/python3.11")

rm -rf "$site"
target=(--quiet --disable-pip-version-check --no-compile --no-deps --target "$site" --python-version 3.11
        --implementation cp --only-binary=:all:)
"$pip" install "${target[@]}" --no-index --platform manylinux_2_34_aarch64 "$wheel"
"$pip" install "${target[@]}" --platform manylinux2014_aarch64 numpy==1.26.4

environment=(env -u SHOULDER_IK_LIBRARY PYTHONDONTWRITEBYTECODE=1 SIK_TEST_INSTALLED=1 PYTHONPATH="$site")
where=$(cd "$work" && "${environment[@]}" "${python[@]}" -c \
    "import platform, shoulder_ik as s; print(platform.machine()); print(s.__file__); print(s.library()._name)")
machine=$(sed -n 1p <<<"$where")
package=$(dirname "$(sed -n 2p <<<"$where")")
library=$(sed -n 3p <<<"$where")
if [ "$machine" != aarch64 ] || [ "$package" != "$site/shoulder_ik" ] || [ "$(dirname "$library")" != "$package" ]; then
    echo "not the installed package on aarch64: $where"
    exit 1
fi
(cd bindings/python/tests && "${environment[@]}" "${python[@]}" -m unittest -q test_shoulder_ik)
output=$(cd bindings/python/tests && "${environment[@]}" "${python[@]}" test_conformance.py ../../../conformance/vectors.csv)
if ! grep -Eq "python conformance: [0-9]+ cases, 0 failed" <<<"$output"; then
    echo "$output"
    exit 1
fi
echo "   $(basename "$wheel"): installed by pip for aarch64, loaded by Debian's arm64 Python under qemu-aarch64" \
    "($(basename "$library")); unit tests and $(grep -Eo "[0-9]+ cases, 0 failed" <<<"$output")"
