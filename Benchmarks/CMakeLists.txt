# The smoothing benchmark: a timing program (not a test) and the script that turns its runs into
# the README's table. Built with the project, never installed.
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonSystem FiltersCore)

add_executable(PolySmoothBenchmark PolySmoothBenchmark.cxx)
target_link_libraries(PolySmoothBenchmark PRIVATE
  PolySmooth::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::FiltersCore)
# It also times the module's topology on its own, from its private header.
target_include_directories(PolySmoothBenchmark PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
set_target_properties(PolySmoothBenchmark PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# Not a timing test: one sweep row on the 100k panel must be well formed (CheckSweepOutput.cmake).
if (BUILD_TESTING)
  add_test(NAME PolySmooth::Benchmark::SweepOutput
    COMMAND "${CMAKE_COMMAND}" "-DBENCHMARK=$<TARGET_FILE:PolySmoothBenchmark>"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckSweepOutput.cmake")
  set_tests_properties(PolySmooth::Benchmark::SweepOutput PROPERTIES
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread"
    TIMEOUT 120)
  # The sanitizer build: its sweep runs VTK 9.2's vtkSmoothPolyDataFilter, which frees new[]
  # memory with delete; not suppressible by function with GCC 12's ASan (see
  # Filters/Testing/Cxx/CMakeLists.txt): that check is off for this test process only.
  if (POLYSMOOTH_SANITIZE)
    set_tests_properties(PolySmooth::Benchmark::SweepOutput PROPERTIES
      ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::alloc_dealloc_mismatch=0")
  endif ()
endif ()
