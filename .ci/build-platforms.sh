#!/usr/bin/env bash
# SPDX-License-Identifier: MIT OR Apache-2.0
# Builds shoulder-ik's release artifacts for every platform this machine can
# build, into build/dist/<target>/ (bin/ lib/ include/, the CMake package and
# the pkg-config file):
#   x86_64-unknown-linux-gnu   the project's toolchain (rustup), natively
#   aarch64-unknown-linux-gnu  Debian's rustc-web/cargo-web with -Zbuild-std, gcc-aarch64-linux-gnu
#   x86_64-pc-windows-gnu      the same with mingw-w64: shoulder_ik.dll, libshoulder_ik.dll.a,
#                              shoulder_ik.def, an MSVC-style shoulder_ik.lib (llvm-dlltool;
#                              linked by lld-link with --test, not by MSVC's own link.exe), libshoulder_ik.a
# Then stages the engine packages with those binaries: build/dist/unity/
# (the Unity package, Runtime/Plugins/<OS>/<CPU>/ with their .meta import
# settings) and build/dist/unreal/ShoulderIk/ (the Unreal plugin,
# Source/ThirdParty/shoulder_ik/lib/<platform>/) and build/dist/blender/
# shoulder_ik_blender.zip (the Blender add-on with the Python bindings and
# lib/<platform>/, for Edit > Preferences > Add-ons > Install) and
# build/dist/python/ (wheels of the Python bindings with each library).
# With --test, also builds the C conformance suites (ffi_tests) for each
# cross target and runs them under ctest with the target's emulator: Wine for
# Windows, qemu-aarch64 for ARM64; links a program compiled for the MSVC ABI
# against the Windows import library with lld-link and runs it under Wine;
# checks the Linux wheels' tags with auditwheel (from PyPI, by pip), and
# installs the ARM64 wheel and runs the Python bindings' tests on it with
# Debian's arm64 Python under qemu-aarch64 (.ci/test-arm64-wheel.sh).
# Installs the Debian packages it needs. Build trees: $SIK_BUILD_DIR/platforms.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SIK_BUILD_DIR:-$root/build}
jobs=$(nproc 2>/dev/null || echo 2)
run_tests=no
[ "${1:-}" = "--test" ] && run_tests=yes

bash .ci/install-debian-packages.sh cmake make cpio binutils rustc-web cargo-web rust-web-src llvm \
    gcc-mingw-w64-x86-64 g++-mingw-w64-x86-64 wine64 \
    gcc-aarch64-linux-gnu g++-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user libglm-dev python3 python3-venv \
    clang lld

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
        if [ "$target" = x86_64-pc-windows-gnu ]; then
            # One Wine server for the whole suite, kept until it ends: a server
            # exits a few seconds after its last client, and under load a test
            # started just then failed to connect ("wine client error:
            # recvmsg: Connection reset by peer", 0.01 s, seen once). The
            # server needs the prefix's folder; wineboot then fills the prefix
            # and starts Wine's services with no output of a test open (a
            # service started by a test holds the test's output open for as
            # long as the server lives, and ctest waits for it). The suite
            # then also runs a little faster (6.7-7.4 s from 8.3-9.8 s here).
            wineserver=$(command -v wineserver || echo /usr/lib/wine/wineserver)
            wine=$(command -v wine64 || echo /usr/lib/wine/wine64)
            mkdir -p "${WINEPREFIX:-$HOME/.wine}"
            "$wineserver" -p </dev/null >/dev/null 2>&1 || true
            trap '"$wineserver" -k >/dev/null 2>&1 || true' EXIT
            "$wine" wineboot --init </dev/null >/dev/null 2>&1 || true
        fi
        (cd "$build/platforms/$target-ffi" && ctest --output-on-failure -j "$jobs")
        if [ "$target" = x86_64-pc-windows-gnu ]; then
            # The DLL through its MSVC-style import library, as an MSVC-built
            # program (an Unreal module) links it: compiled for the MSVC ABI
            # by clang and linked by lld-link (LLVM's link.exe) against
            # shoulder_ik.lib alone, without the MSVC runtime (not here), so
            # freestanding; its exit code is its first failed check.
            msvc=$build/platforms/$target-msvc
            rm -rf "$msvc"
            mkdir -p "$msvc"
            clang --target=x86_64-pc-windows-msvc -ffreestanding -O2 -Wall -Wextra -Werror \
                -I "$build/dist/$target/include" -c ffi_tests/msvc/test_msvc_link.c -o "$msvc/test_msvc_link.obj"
            lld-link /nologo /entry:entry /subsystem:console /nodefaultlib "/out:$msvc/test_msvc_link.exe" \
                "$msvc/test_msvc_link.obj" "$build/dist/$target/lib/shoulder_ik.lib"
            cp "$build/dist/$target/bin/shoulder_ik.dll" "$build/platforms/$target-ffi/bcryptprimitives.dll" "$msvc/"
            status=0
            (cd "$msvc" && WINEDEBUG=-all "$wine" test_msvc_link.exe </dev/null >/dev/null 2>&1) || status=$?
            if [ "$status" -ne 0 ]; then
                echo "test_msvc_link.exe (MSVC ABI, lld-link, shoulder_ik.lib): check $status failed"
                exit 1
            fi
            echo "   test_msvc_link.exe (MSVC ABI, linked by lld-link against shoulder_ik.lib): every check held"
            "$wineserver" -k >/dev/null 2>&1 || true
            trap - EXIT
        fi
    fi
done
# Engine packages with the binaries where the engines look for them.
dist=$build/dist
so_version=$(sed -n 's/^version = "\([0-9.]*\)"$/\1/p' Cargo.toml | head -1)
soname=$(readelf -d "$dist/x86_64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" | sed -n 's/.*Library soname: \[\(.*\)\].*/\1/p')
echo "== build-platforms: the Unity package ($dist/unity/com.shoulder-ik.runtime)"
unity=$dist/unity/com.shoulder-ik.runtime
rm -rf "$dist/unity"
mkdir -p "$unity"
(cd bindings/csharp && find . -path './Tests~' -prune -o -type f -print | cpio -pdm --quiet "$unity")
cp LICENSE-MIT LICENSE-APACHE "$unity/"
cp "$dist/x86_64-pc-windows-gnu/bin/shoulder_ik.dll" "$unity/Runtime/Plugins/Windows/x86_64/shoulder_ik.dll"
cp "$dist/x86_64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" "$unity/Runtime/Plugins/Linux/x86_64/libshoulder_ik.so"
cp "$dist/aarch64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" "$unity/Runtime/Plugins/Linux/arm64/libshoulder_ik.so"
# Unity ignores an asset without its .meta in a package: every file and folder
# has one (but in folders ending in ~, which Unity does not import).
missing=$(cd "$unity" && find . -mindepth 1 -name '*~' -prune -o ! -name '*.meta' -print | while read -r asset; do
    [ -f "$asset.meta" ] || echo "$asset"; done)
if [ -n "$missing" ]; then
    echo "Unity package assets without a .meta file:"; echo "$missing"; exit 1
fi
duplicates=$(find "$unity" -name '*.meta' -exec sed -n 's/^guid: //p' {} + | sort | uniq -d)
[ -z "$duplicates" ] || { echo "Unity package: GUIDs used twice: $duplicates"; exit 1; }
echo "   $(find "$unity" -name '*.meta' | wc -l) assets, each with its .meta and its own GUID"
echo "== build-platforms: the Unreal plugin ($dist/unreal/ShoulderIk)"
unreal=$dist/unreal/ShoulderIk
third_party=$unreal/Source/ThirdParty/shoulder_ik
rm -rf "$dist/unreal"
mkdir -p "$dist/unreal"
cp -r bindings/unreal/ShoulderIk "$unreal"
cp LICENSE-MIT LICENSE-APACHE "$unreal/"
mkdir -p "$third_party/include" "$third_party/lib/Win64" "$third_party/lib/Linux" "$third_party/lib/LinuxArm64"
cp include/shoulder_ik.h include/shoulder_ik.hpp "$third_party/include/"
cp "$dist/x86_64-pc-windows-gnu/bin/shoulder_ik.dll" "$dist/x86_64-pc-windows-gnu/lib/shoulder_ik.lib" "$third_party/lib/Win64/"
cp "$dist/x86_64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" "$third_party/lib/Linux/$soname"
cp "$dist/aarch64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" "$third_party/lib/LinuxArm64/$soname"
echo "== build-platforms: the Blender add-on ($dist/blender/shoulder_ik_blender.zip)"
blender_addon=$dist/blender/shoulder_ik_blender
rm -rf "$dist/blender"
mkdir -p "$blender_addon/lib/linux-x86_64" "$blender_addon/lib/linux-arm64" "$blender_addon/lib/windows-x86_64"
cp bindings/blender/shoulder_ik_blender/*.py bindings/blender/shoulder_ik_blender/blender_manifest.toml \
    bindings/python/shoulder_ik.py LICENSE-MIT LICENSE-APACHE "$blender_addon/"
cp "$dist/x86_64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" "$blender_addon/lib/linux-x86_64/$soname"
cp "$dist/aarch64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" "$blender_addon/lib/linux-arm64/$soname"
cp "$dist/x86_64-pc-windows-gnu/bin/shoulder_ik.dll" "$blender_addon/lib/windows-x86_64/"
(cd "$dist/blender" && python3 -m zipfile -c shoulder_ik_blender.zip shoulder_ik_blender)
echo "   $(cd "$dist/blender" && find shoulder_ik_blender -type f | wc -l) files"
echo "== build-platforms: the Python wheels ($dist/python)"
rm -rf "$dist/python"
for library in "$dist/x86_64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" \
        "$dist/aarch64-unknown-linux-gnu/lib/libshoulder_ik.so.$so_version" \
        "$dist/x86_64-pc-windows-gnu/bin/shoulder_ik.dll"; do
    echo "   $(python3 bindings/python/make_wheel.py "$library" "$dist/python")"
done
if [ "$run_tests" = yes ]; then
    # The tag make_wheel.py gives a Linux wheel must be the one auditwheel
    # (PyPI's checker of manylinux wheels) reads from its library's symbols.
    echo "== build-platforms: the Linux wheels' manylinux tags, against auditwheel"
    auditwheel=$build/platforms/auditwheel
    bash .ci/pip-venv.sh "$auditwheel" auditwheel==6.8.2
    for wheel in "$dist/python"/*manylinux*.whl; do
        tag=$(basename "$wheel" .whl)
        tag=${tag##*-}
        report=$("$auditwheel/bin/auditwheel" show "$wheel" | tr -s ' \n' '  ')
        case "$report" in
            *"consistent with the following platform tag: \"$tag\""*) echo "   $(basename "$wheel"): auditwheel reads $tag" ;;
            *) echo "$(basename "$wheel"): auditwheel does not read $tag: $report"; exit 1 ;;
        esac
    done
    echo "== build-platforms: the ARM64 wheel installed and tested under qemu-aarch64"
    bash .ci/test-arm64-wheel.sh "$(ls "$dist"/python/*manylinux*_aarch64.whl)" "$auditwheel/bin/pip" \
        "$build/platforms/arm64-python"
fi
echo "== build-platforms: artifacts in $dist/"
