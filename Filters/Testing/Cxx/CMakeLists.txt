# Every Test*.cxx here defines `int TestName(int argc, char* argv[])` and becomes one CTest test.
file(GLOB test_files CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
list(SORT test_files)
if (NOT test_files)
  return ()
endif ()
create_test_sourcelist(driver_sources PolySmoothFiltersCxxTests.cxx ${test_files})
vtk_module_test_executable(PolySmoothFiltersCxxTests ${driver_sources})
target_include_directories(PolySmoothFiltersCxxTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(PolySmoothFiltersCxxTests PRIVATE
  "POLYSMOOTH_SAMPLE_DIR=\"${PROJECT_SOURCE_DIR}/Data\""
  "POLYSMOOTH_SHARED_DATA_DIR=\"${POLYSMOOTH_SHARED_DATA_DIR}\""
  "POLYSMOOTH_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline\""
  "POLYSMOOTH_TEST_OUTPUT_DIR=\"${POLYSMOOTH_TEST_OUTPUT_DIR}\"")

foreach (test_file IN LISTS test_files)
  get_filename_component(test_name "${test_file}" NAME_WE)
  add_test(NAME "PolySmooth::${test_name}"
    COMMAND PolySmoothFiltersCxxTests "${test_name}"
            -V "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baseline/${test_name}.png"
            -T "${POLYSMOOTH_TEST_OUTPUT_DIR}")
  set_tests_properties("PolySmooth::${test_name}" PROPERTIES
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread")
endforeach ()

# The sanitizer build (cmake/PolySmoothSanitize.cmake): VTK 9.2's vtkSmoothPolyDataFilter, which
# this test compares against, frees new[] memory with delete. GCC 12's AddressSanitizer cannot
# suppress that kind of report by function (interceptor_via_fun does not apply to it; the
# alloc_dealloc_mismatch suppression type came with LLVM 20): the check is off for this one test
# process only; every other test keeps it (.ci/sanitizer-env.sh).
if (POLYSMOOTH_SANITIZE AND TEST "PolySmooth::TestPolynomialSmoothingNoise")
  set_tests_properties("PolySmooth::TestPolynomialSmoothingNoise" PROPERTIES
    ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::alloc_dealloc_mismatch=0")
endif ()
