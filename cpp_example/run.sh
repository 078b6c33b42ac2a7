#!/usr/bin/env bash
# The main job: builds the library and the C++ viewer, then runs it: a window
# when there is a display, otherwise headless under xvfb-run, printing the pose
# and writing build/shoulder.png. Installs the Debian packages it needs.
# Extra arguments go to the viewer (see --help).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SIK_BUILD_DIR:-$PWD/build}

bash .ci/install-debian-packages.sh cmake g++ make pkg-config libglm-dev libglfw3-dev libgl-dev \
    libgl1-mesa-dri libstb-dev xvfb xauth

echo "== building the library and the viewer"
cmake -S . -B "$build/lib" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build/lib"
cmake --install "$build/lib" --prefix "$build/prefix" >/dev/null
cmake -S cpp_example -B "$build/example" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$build/prefix" >/dev/null
cmake --build "$build/example"

viewer="$build/example/shoulder_viewer"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
    exec "$viewer" "$@"
else
    echo "== no display: rendering headless under xvfb-run"
    xvfb-run -a -s "-screen 0 1280x720x24" "$viewer" --headless --frames 120 --screenshot "$build/shoulder.png" "$@"
fi
