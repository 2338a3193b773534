#!/bin/sh
# Build the quality benchmark in BUILD (default ./build) and print its table, on 2 threads.
#   QualityBenchmark/run.sh [BUILD] [benchmark options: --mesh NAME --noise LEVEL --method NAME
#                                   --seeds N]
set -e
build=${1:-build}
[ $# -gt 0 ] && shift
ninja -C "$build" -j2 polysmooth_quality_benchmark >/dev/null
VTK_SMP_BACKEND_IN_USE=STDThread VTK_SMP_MAX_THREADS=${VTK_SMP_MAX_THREADS:-2} \
  "$build/bin/polysmooth_quality_benchmark" "$@" 2>/dev/null
