#!/usr/bin/env bash
# SPDX-License-Identifier: MIT OR Apache-2.0
# Builds shoulder-ik's release artifacts for every platform this machine can
# build, into build/dist/<target>/ (bin/ lib/ include/, the CMake package and
# the pkg-config file):
#   x86_64-unknown-linux-gnu   the project's toolchain (rustup), natively
#   aarch64-unknown-linux-gnu  Debian's rustc-web/cargo-web with -Zbuild-std, gcc-aarch64-linux-gnu
#   x86_64-pc-windows-gnu      the same with mingw-w64: shoulder_ik.dll, libshoulder_ik.dll.a,
#                              shoulder_ik.def, an MSVC-style shoulder_ik.lib (llvm-dlltool;
#                              not tried with MSVC's linker here), libshoulder_ik.a
# With --test, also builds the C conformance suites (ffi_tests) for each
# cross target and runs them under ctest with the target's emulator: Wine for
# Windows, qemu-aarch64 for ARM64.
# Installs the Debian packages it needs. Build trees: $SIK_BUILD_DIR/platforms.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SIK_BUILD_DIR:-$root/build}
jobs=$(nproc 2>/dev/null || echo 2)
run_tests=no
[ "${1:-}" = "--test" ] && run_tests=yes

bash .ci/install-debian-packages.sh cmake make rustc-web cargo-web rust-web-src llvm \
    gcc-mingw-w64-x86-64 g++-mingw-w64-x86-64 wine64 \
    gcc-aarch64-linux-gnu g++-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user libglm-dev

for target in x86_64-unknown-linux-gnu aarch64-unknown-linux-gnu x86_64-pc-windows-gnu; do
    echo "== build-platforms: $target"
    toolchain=()
    if [ "$target" != x86_64-unknown-linux-gnu ]; then
        toolchain=(-DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/$target.cmake")
    fi
    cmake -S . -B "$build/platforms/$target" -DCMAKE_BUILD_TYPE=Release "${toolchain[@]}" >/dev/null
    cmake --build "$build/platforms/$target" -j "$jobs"
    rm -rf "$build/dist/$target"
    cmake --install "$build/platforms/$target" --prefix "$build/dist/$target" >/dev/null
    echo "   $(cd "$build/dist/$target" && find . -type f | sort | tr '\n' ' ')"
    if [ "$run_tests" = yes ] && [ ${#toolchain[@]} -gt 0 ]; then
        echo "== build-platforms: the C conformance suites for $target, under its emulator"
        cmake -S ffi_tests -B "$build/platforms/$target-ffi" "${toolchain[@]}" \
            -DCMAKE_PREFIX_PATH="$build/dist/$target" -DSIK_TEST_PKGCONFIG=OFF >/dev/null
        cmake --build "$build/platforms/$target-ffi" -j "$jobs"
        (cd "$build/platforms/$target-ffi" && ctest --output-on-failure -j "$jobs")
    fi
done
echo "== build-platforms: artifacts in $build/dist/"
