#!/bin/bash
# The whole test suite, from a fresh checkout on Debian 12: install the packages, build against
# ParaView (with the plugin) and run every test; build the same module against a plain VTK (here
# ParaView's bundled VTK config, found through VTK_DIR, with ParaView itself switched off) and run
# its tests too; build that once more with ASan + UBSan and run its C++, command and Python tests
# (about 25 minutes on the 2-core build machine). Rendering tests need an X server: everything runs
# under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}
# -noreset: an X server that resets when its last client leaves drops clients connecting during the
# reset, and VTK's X render window aborts when its connection is refused (a test process that
# closes one render window and opens the next, or ParaView's OpenGL probe, can hit that window).
XVFB_SERVER_ARGS="-screen 0 1280x1024x24 -noreset"

bash .ci/install-deps.sh

echo "== ParaView build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$JOBS"
xvfb-run -a -s "$XVFB_SERVER_ARGS" ctest --test-dir build --output-on-failure -j 1

echo "== Plain VTK build (VTK_DIR=ParaView's bundled VTK, no ParaView)"
cmake -S . -B build-vtk -G Ninja -DCMAKE_BUILD_TYPE=Release -DPOLYSMOOTH_USE_PARAVIEW=OFF \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk
cmake --build build-vtk -j "$JOBS"
xvfb-run -a -s "$XVFB_SERVER_ARGS" ctest --test-dir build-vtk --output-on-failure -j 1

echo "== Sanitizer build (ASan + UBSan)"
# The module, the command and the Python package against the plain VTK, built with
# -DPOLYSMOOTH_SANITIZE=ON (ASan, LeakSanitizer and UBSan at -O1 on the project's own code; VTK is
# not instrumented); the C++, command and Python tests run with the options of sanitizer-env.sh:
# any sanitizer report exits 86, which fails the test. Not here: pvpython and pvbatch (ParaView's
# executables), PolySmooth::CLI::Install (see Testing/CMakeLists.txt).
sanitizer_start=$SECONDS
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOLYSMOOTH_USE_PARAVIEW=OFF \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk -DPOLYSMOOTH_SANITIZE=ON
cmake --build build-asan -j "$JOBS"
(
  # shellcheck source=sanitizer-env.sh
  . .ci/sanitizer-env.sh
  xvfb-run -a -s "$XVFB_SERVER_ARGS" ctest --test-dir build-asan --output-on-failure -j 1
)
echo "== Sanitizer build and tests: $((SECONDS - sanitizer_start)) s"
