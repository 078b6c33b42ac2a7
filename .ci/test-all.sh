#!/usr/bin/env bash
# Runs every test of shoulder-ik: rustfmt, clippy -D warnings, cargo test and the
# criterion benchmarks once each (cargo test again
# built for x86-64-v3 where the processor runs it), the examples, the
# validation report's tests and the committed figures drawn again, then
# the C conformance suites under ctest three times: against the install prefix
# (with pkg-config), against the build tree with AddressSanitizer + UBSan, and
# under valgrind memcheck; then the C++ viewer's ctest (headless, xvfb-run),
# the bindings' suites (C# on Mono, Python, the Blender add-on inside Blender
# 3.4 and the bpy modules of 4.2, 4.5 and 5.0 from PyPI,
# the Unreal module against stand-ins), the GLM peer's check and a fuzz smoke.
#
# Installs what it needs on a fresh Debian 12 machine that has the Rust
# toolchain: Debian packages through apt-get when missing, Rust components
# through rustup, Blender's bpy module through pip (PyPI). Build trees go to
# $SIK_BUILD_DIR (default: build/).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${SIK_BUILD_DIR:-$root/build}
jobs=$(nproc 2>/dev/null || echo 2)

bash .ci/install-debian-packages.sh cmake g++ make pkg-config valgrind binutils \
    libglm-dev libglfw3-dev libgl-dev libgl1-mesa-dri libstb-dev xvfb xauth mono-mcs mono-runtime python3 python3-numpy python3-venv blender
components=()
cargo fmt --version >/dev/null 2>&1 || components+=(rustfmt)
cargo clippy --version >/dev/null 2>&1 || components+=(clippy)
if [ ${#components[@]} -gt 0 ]; then
    rustup component add "${components[@]}"
fi

echo "== rustfmt"
cargo fmt --all -- --check
echo "== clippy"
cargo clippy --all-targets --locked -- -D warnings
echo "== cargo test"
cargo test --locked
echo "== the criterion benchmarks, each run once (cargo test --benches), so that cargo bench keeps running"
cargo test --locked --benches
echo "== cargo doc: the public API documented, no broken links"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --locked
echo "== cargo test, built for x86-64-v3 (AVX2, FMA): the faster build the README offers"
# Only on a processor that runs it (the flags /proc/cpuinfo names for the
# x86-64-v3 features rustc enables); elsewhere the build would not run.
missing=""
for flag in avx avx2 bmi1 bmi2 f16c fma abm movbe xsave popcnt sse4_2 ssse3 cx16; do
    grep -qw "$flag" /proc/cpuinfo 2>/dev/null || missing="$missing $flag"
done
if [ "$(uname -m)" = x86_64 ] && [ -z "$missing" ]; then
    RUSTFLAGS="-C target-cpu=x86-64-v3" cargo test --release --locked --target-dir target/x86-64-v3
else
    echo "skipped: not an x86-64 processor with every x86-64-v3 feature (missing:${missing:- the architecture})"
fi
echo "== examples: natural shoulders on a generated BVH clip (rig mode, both arms)"
mkdir -p "$build"
cargo run --release --locked --example bvh_shoulders -- --generate "$build/arm_raises.bvh"
cargo run --release --locked --example bvh_shoulders -- "$build/arm_raises.bvh" "$build/arm_raises_shoulders.bvh"
echo "== examples: pose prints what the README shows; fit_report and build_cost run"
cargo run --release --locked --example pose -- 90 40 > "$build/pose.txt"
sed -n '/^shoulder-ik [0-9.]*: elevation 90 deg, plane 40 deg/,/^humerus in thorax/p' README.md > "$build/pose_readme.txt"
[ -s "$build/pose_readme.txt" ] || { echo "README: the pose example's output block is missing"; exit 1; }
diff "$build/pose_readme.txt" "$build/pose.txt" || { echo "README: the pose example's output differs from what it prints now"; exit 1; }
cargo run --release --locked --example fit_report > "$build/fit_report.txt"
cargo run --release --locked --example build_cost > "$build/build_cost.txt"
echo "== the validation report (docs/report): rustfmt, clippy, its numbers"
cargo fmt --manifest-path docs/report/Cargo.toml -- --check
cargo clippy --manifest-path docs/report/Cargo.toml --all-targets -- -D warnings
cargo test --manifest-path docs/report/Cargo.toml --release
echo "== the figures: docs/REPORT.md, its SVGs and the girdle map are what the code draws"
# Drawn again into the build tree and compared byte for byte with the
# committed files, on x86-64 (where they were drawn: another architecture's
# libm may round a few pixels otherwise).
if [ "$(uname -m)" = x86_64 ]; then
    rm -rf "$build/figures" && mkdir -p "$build/figures"
    cargo run --release --locked --manifest-path docs/report/Cargo.toml -- "$build/figures"
    cargo run --release --locked --example girdle_map -- "$build/figures/girdle_map.svg"
    for figure in "$build"/figures/*; do
        if ! cmp "$figure" "docs/$(basename "$figure")"; then
            echo "docs/$(basename "$figure") is not what the code draws now: regenerate it (README, Validation report and Arm mode)"
            exit 1
        fi
    done
else
    echo "skipped: the committed figures were drawn on x86-64"
fi

echo "== library: cargo build through CMake, install to $build/prefix"
cmake -S . -B "$build/lib" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build/lib" -j "$jobs"
echo "== CMake rebuilds the library after a change in a nested source file"
touch src/arm/geometry.rs
rebuild_log=$(cmake --build "$build/lib" -j "$jobs" 2>&1)
if ! printf '%s\n' "$rebuild_log" | grep -q "cargo build --release"; then
    echo "touching src/arm/geometry.rs did not make CMake run cargo: the dependency list misses nested sources"
    exit 1
fi
rm -rf "$build/prefix"
cmake --install "$build/lib" --prefix "$build/prefix"

run_suite() {
    local name=$1
    shift
    echo "== ffi_tests: $name"
    cmake -S ffi_tests -B "$build/$name" "$@"
    cmake --build "$build/$name" -j "$jobs"
    (cd "$build/$name" && ctest --output-on-failure -j "$jobs")
}
run_suite ffi -DCMAKE_PREFIX_PATH="$build/prefix"
run_suite ffi-asan -Dshoulder_ik_DIR="$build/lib" -DSIK_SANITIZE=ON -DSIK_TEST_PKGCONFIG=OFF
run_suite ffi-valgrind -DCMAKE_PREFIX_PATH="$build/prefix" -DSIK_VALGRIND=ON

echo "== platforms: Linux x86-64, Linux ARM64 and Windows x86-64 artifacts; the C suites under qemu-aarch64 and Wine"
bash .ci/build-platforms.sh --test

echo "== cpp_example: the viewer, headless under xvfb-run"
cmake -S cpp_example -B "$build/example" -DCMAKE_PREFIX_PATH="$build/prefix"
cmake --build "$build/example" -j "$jobs"
(cd "$build/example" && ctest --output-on-failure)
echo "== bindings: C# on Mono, Python (ctypes), the Blender add-on (in Blender, background), the Unreal module against stub engine types"
cmake -S "bindings/csharp/Tests~" -B "$build/csharp" -DCMAKE_PREFIX_PATH="$build/prefix"
cmake --build "$build/csharp"
(cd "$build/csharp" && ctest --output-on-failure)
# mypy (PyPI) for the Python bindings' type annotations, in a venv kept between local runs.
bash .ci/pip-venv.sh "$build/mypy" mypy==2.5.0
cmake -S bindings/python/tests -B "$build/python" -DCMAKE_PREFIX_PATH="$build/prefix" -DSIK_MYPY="$build/mypy/bin/mypy"
cmake --build "$build/python"
(cd "$build/python" && ctest --output-on-failure)
# The add-on in Debian's Blender (3.4) and in the bpy module of the Blenders
# users have now (4.2 LTS: the first with extensions; 4.5 LTS: slotted
# actions; 5.0: action.fcurves gone), from PyPI, a venv each (kept between
# local runs; about 15 s and 1 GB each).
bpy_pythons=()
for version in 4.2.23 4.5.18 5.0.1; do
    bash .ci/pip-venv.sh "$build/bpy/$version" "bpy==$version"
    bpy_pythons+=("$build/bpy/$version/bin/python")
done
cmake -S bindings/blender/tests -B "$build/blender" -DCMAKE_PREFIX_PATH="$build/prefix" \
    -DSIK_BLENDER_ADDON_ZIP="$build/dist/blender/shoulder_ik_blender.zip" \
    -DSIK_BVH_CLIP="$build/arm_raises.bvh" -DSIK_BVH_SHOULDERS="$build/arm_raises_shoulders.bvh" \
    -DSIK_BPY_PYTHONS="$(IFS=';'; echo "${bpy_pythons[*]}")"
(cd "$build/blender" && ctest --output-on-failure)
cmake -S bindings/unreal -B "$build/unreal" -DCMAKE_PREFIX_PATH="$build/prefix" \
    -DSIK_UNREAL_PLUGIN="$build/dist/unreal/ShoulderIk"
cmake --build "$build/unreal" -j "$jobs"
(cd "$build/unreal" && ctest --output-on-failure)

echo "== benches/glm_peer: the GLM peer agrees with the library (untimed check)"
cmake -S benches/glm_peer -B "$build/peer" -DCMAKE_PREFIX_PATH="$build/prefix"
cmake --build "$build/peer" -j "$jobs"
(cd "$build/peer" && ctest --output-on-failure)
echo "== fuzz smoke: each cargo-fuzz target for 15 s (when the toolchain allows it)"
fuzz_toolchain=""
if cargo +nightly --version >/dev/null 2>&1; then
    fuzz_toolchain="+nightly"
else
    # A stable toolchain accepts the sanitizer flags with RUSTC_BOOTSTRAP.
    export RUSTC_BOOTSTRAP=1
fi
if ! command -v cargo-fuzz >/dev/null 2>&1; then
    cargo install cargo-fuzz --locked --quiet || echo "fuzz smoke skipped: cargo-fuzz could not be installed"
fi
if command -v cargo-fuzz >/dev/null 2>&1 && (cd fuzz && cargo $fuzz_toolchain fuzz build -O >/dev/null 2>&1); then
    for target in table_parser paper_mode arm_mode table_modes rig_mode; do
        work="$build/fuzz/$target"
        mkdir -p "$work"
        (cd fuzz && cargo $fuzz_toolchain fuzz run -O "$target" "$work" "corpus/$target" -- \
            -max_total_time=15 -max_len=4096 -print_final_stats=1 2>&1 | grep -E "stat::number_of_executed_units|Done")
    done
else
    echo "fuzz smoke skipped: this toolchain cannot build the cargo-fuzz targets (see README, Guarantees)"
fi
unset RUSTC_BOOTSTRAP
echo "== all tests passed"
