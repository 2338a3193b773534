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
# printf's inf, -inf, nan, -nan, as words of their own (not inside "information").
string(TOLOWER "${out}" lower)
if (lower MATCHES "(^|[^a-z])-?(inf|nan)([^a-z]|$)")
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
# Every if (... MATCHES ...) below overwrites CMAKE_MATCH_<n>: the row's figures first.
set(points_per_fit "${CMAKE_MATCH_1}")
set(time_1 "${CMAKE_MATCH_2}")
set(time_2 "${CMAKE_MATCH_5}")
# The mean number of points a fit reads at width 3 on this panel, as every run of the benchmark
# has printed it (README): it depends on the mesh and the rings alone, not on the machine.
if (NOT points_per_fit STREQUAL "46.8")
  message(FATAL_ERROR "points/fit is ${points_per_fit}, not the 100k panel's 46.8 at width 3.")
endif ()
foreach (seconds IN ITEMS "${time_1}" "${time_2}")
  if (seconds MATCHES "^0\\.0+$")
    message(FATAL_ERROR "An iteration time of ${seconds} s: no progress events seen.")
  endif ()
endforeach ()
if (NOT out MATCHES "fixed cost of a run \\(zero iterations\\) [0-9]+\\.[0-9]+ s")
  message(FATAL_ERROR "No fixed cost line.")
endif ()
