#!/usr/bin/env bash
# Runs PolySmoothBenchmark and prints the results as markdown (the README's benchmark section).
#
#   Benchmarks/run-benchmark.sh [--quick] [--repeat N] [--min-time SECONDS] [--warm-up SECONDS]
#                               [BUILD_DIR]
#
# BUILD_DIR is the CMake build tree holding bin/PolySmoothBenchmark (default: ./build). The full
# run: the sweep (orders 2-4, widths 1-6, 1 and 2 threads) on the 100k and 1M panels and the 1M
# sphere, then the paper's full schedule on the 1M panel once per thread count, each in its own
# process so that its peak RSS is its own; about 23 minutes on two cores at --repeat 5. --quick:
# the sweep on the 100k panel at order 3, widths 3 and 6, and the schedule with 2 threads. Every
# figure is the fastest of --repeat N runs (default 3; the time grows with N): on a shared
# machine other processes only ever add time.
# --min-time S: each sweep goes on making rounds after the N-th until its rounds have taken S
# seconds (default 180, 0 with --quick; the schedule ignores it): the 100k panel's rounds take
# 10 to 11 s, so it gets 17 to 19 of them, and a spell of a busy host can pass within its sweep;
# a 1M mesh's 5 rounds take longer than that already.
# --warm-up S: the sweep's untimed runs before each thread count's timed ones last S seconds
# (default 0: one run; see PolySmoothBenchmark).
set -euo pipefail

quick=0
repeat=3
warmup=0
mintime=
build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --repeat) repeat="$2"; shift ;;
    --warm-up) warmup="$2"; shift ;;
    --min-time) mintime="$2"; shift ;;
    -h|--help) awk 'NR > 1 && !/^#/ { exit } NR > 1' "$0"; exit 0 ;;
    *) build="$1" ;;
  esac
  shift
done
if [ -z "$mintime" ]; then
  if [ "$quick" = 1 ]; then mintime=0; else mintime=180; fi
fi
bench="$build/bin/PolySmoothBenchmark"
if [ ! -x "$bench" ]; then
  echo "error: $bench not found; build the project first (cmake --build $build)" >&2
  exit 1
fi
# ParaView's VTK runs vtkSMPTools sequentially unless told otherwise.
export VTK_SMP_BACKEND_IN_USE=STDThread

model=$(lscpu | sed -n 's/^Model name: *//p' | head -1)
cores=$(nproc)
start=$(date +%s)
echo "Measured $(date -u +%Y-%m-%d) on ${model}, ${cores} cores ($(lscpu | sed -n 's/^Thread(s) per core: *//p') thread(s) per core), load average before the run: $(cut -d' ' -f1-3 /proc/loadavg)."
echo

run() { "$bench" --repeat "$repeat" --min-time "$mintime" --warm-up "$warmup" "$@" 2>/dev/null; }

# What two threads can gain here at all (virtual cores may be hyperthreads of one physical
# core): before the sweeps and again after them, since a shared host changes under the run.
machine() {
  echo "### This machine's two-thread ceiling ($1)"
  echo
  echo "Two kernels that touch no memory, 1 thread and then 2 side by side doing the same work each,"
  echo "the fastest of $repeat rounds (at least 3): speed-up = 2 x (1-thread time) / (2-thread time)."
  echo
  "$bench" --repeat "$repeat" --machine --threads 1,2 2>/dev/null
}
machine "before the sweeps"

if [ "$quick" = 1 ]; then
  run --mesh panel100k --orders 3 --widths 3,6 --threads 1,2
  meshes_schedule=(panel1m)
  threads_schedule=(2)
else
  run --mesh panel100k
  run --mesh panel1m
  run --mesh sphere1m
  meshes_schedule=(panel1m)
  threads_schedule=(1 2)
fi

echo "### The paper's full schedule"
echo
echo "Order 3, widths 6 down to 2, 10 iterations, erosion 5 degrees, one process per row, the"
echo "fastest of $repeat runs (peak RSS: of the whole process, all its runs). rate:"
echo "million vertex-updates per second per core over the 10 iterations; x sinc: the whole run over"
echo "20 iterations of vtkWindowedSincPolyDataFilter on the same mesh and threads; unmoved: vertices"
echo "no fit could be made for in the last iteration; RSS in MB, of the mesh alone and the peak of"
echo "the process."
echo
echo "| mesh | threads | time (s) | rate | x sinc | unmoved | busy | mesh RSS | peak RSS |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for mesh in "${meshes_schedule[@]}"; do
  for threads in "${threads_schedule[@]}"; do
    run --mesh "$mesh" --schedule --threads "$threads"
  done
done
echo
machine "after the runs"
echo "Load average after: $(cut -d' ' -f1-3 /proc/loadavg); the whole benchmark took $(( $(date +%s) - start )) s."
