# PolySmooth::Benchmark::SweepOutput: PolySmoothBenchmark's sweep runs once on the 100k panel
# (order 3, width 3, 1 and 2 threads) and its row must be well formed. Nothing here depends on
# how fast the machine is: the row must have the panel's mean neighbourhood at width 3, times
# found from the filter's progress events (a clock that saw no event gives 0 s and infinite
# rates) and no inf or nan anywhere.
#
#   cmake -DBENCHMARK=path/to/PolySmoothBenchmark -P CheckSweepOutput.cmake
if (NOT BENCHMARK)
  message(FATAL_ERROR "Set BENCHMARK to the PolySmoothBenchmark executable.")
endif ()
execute_process(
  COMMAND "${BENCHMARK}" --mesh panel100k --orders 3 --widths 3 --threads 1,2 --repeat 1
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err
  RESULT_VARIABLE rc)
message("${out}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "PolySmoothBenchmark exited with ${rc}: ${err}")
endif ()
string(TOLOWER "${out}" lower)
if (lower MATCHES "inf|nan")
  message(FATAL_ERROR "The output has an infinite or undefined figure.")
endif ()
# | order | width | points/fit | time 1T | rate 1T | x sinc 1T | time 2T | rate 2T | x sinc 2T | speed-up |
set(number "([0-9]+\\.[0-9]+)")
set(row "\n\\| 3 \\| 3 \\| ${number} \\|")
foreach (k RANGE 1 7)
  string(APPEND row " ${number} \\|")
endforeach ()
if (NOT out MATCHES "${row}")
  message(FATAL_ERROR "No well-formed row for order 3, width 3 (10 figures).")
endif ()
# The mean number of points a fit reads at width 3 on this panel, as every run of the benchmark
# has printed it (README): it depends on the mesh and the rings alone, not on the machine.
if (NOT CMAKE_MATCH_1 STREQUAL "46.8")
  message(FATAL_ERROR "points/fit is ${CMAKE_MATCH_1}, not the 100k panel's 46.8 at width 3.")
endif ()
foreach (k 2 5)
  if (CMAKE_MATCH_${k} MATCHES "^0\\.0+$")
    message(FATAL_ERROR "An iteration time of ${CMAKE_MATCH_${k}} s: no progress events seen.")
  endif ()
endforeach ()
if (NOT out MATCHES "fixed cost of a run \\(zero iterations\\) [0-9]+\\.[0-9]+ s")
  message(FATAL_ERROR "No fixed cost line.")
endif ()
