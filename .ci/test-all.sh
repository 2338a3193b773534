#!/bin/bash
# The whole test suite, from a fresh checkout on Debian 12: install the packages, build against
# ParaView (with the plugin) and run every test; build the same module against a plain VTK (here
# ParaView's bundled VTK config, found through VTK_DIR, with ParaView itself switched off) and run
# its tests too. Rendering tests need an X server: everything runs under xvfb-run.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=${JOBS:-$(nproc)}

bash .ci/install-deps.sh

echo "== ParaView build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$JOBS"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build --output-on-failure -j 1

echo "== Plain VTK build (VTK_DIR=ParaView's bundled VTK, no ParaView)"
cmake -S . -B build-vtk -G Ninja -DCMAKE_BUILD_TYPE=Release -DPOLYSMOOTH_USE_PARAVIEW=OFF \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk
cmake --build build-vtk -j "$JOBS"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build-vtk --output-on-failure -j 1
