# Cross-cutting tests: the `polysmooth` command (Testing/CLI), end to end. The scripts run with
# a Python that has VTK's modules and numpy (Debian's /usr/bin/python3 or ParaView's pvpython,
# not necessarily the first python3 on PATH) and `import polysmooth` from the build tree.
# The ParaView plugin through pvpython, pvbatch and the paraview GUI (Testing/Plugin).
if (POLYSMOOTH_HAS_PARAVIEW)
  add_subdirectory(Plugin)
endif ()
# The filters on several MPI ranks against a serial run (Testing/MPI; off without mpiexec).
add_subdirectory(MPI)

if (NOT TARGET polysmooth)
  return ()
endif ()

if (NOT POLYSMOOTH_TEST_PYTHON)
  find_program(_polysmooth_pvpython pvpython)
  foreach (candidate IN ITEMS "${Python3_EXECUTABLE}" /usr/bin/python3 "${_polysmooth_pvpython}")
    if (candidate AND EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy, vtkmodules.vtkIOXML"
        RESULT_VARIABLE _polysmooth_python_works OUTPUT_QUIET ERROR_QUIET)
      if (_polysmooth_python_works EQUAL 0)
        set(POLYSMOOTH_TEST_PYTHON "${candidate}" CACHE FILEPATH
          "Python with VTK and numpy for the tests of the polysmooth command")
        break ()
      endif ()
    endif ()
  endforeach ()
endif ()
if (NOT POLYSMOOTH_TEST_PYTHON)
  message(WARNING "No Python with VTK and numpy found: the polysmooth command tests are off. "
    "Set POLYSMOOTH_TEST_PYTHON.")
  return ()
endif ()

# Rendering needs an X server: each rendering test gets its own virtual one, kept from resetting
# between clients (see .ci/test-all.sh).
find_program(POLYSMOOTH_XVFB_RUN xvfb-run)
set(_polysmooth_display)
if (POLYSMOOTH_XVFB_RUN)
  set(_polysmooth_display "${POLYSMOOTH_XVFB_RUN}" -a -s "-screen 0 1280x1024x24 -noreset")
endif ()

set(_polysmooth_cli_environment
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${POLYSMOOTH_PYTHON_DIR}"
  "VTK_SMP_BACKEND_IN_USE=STDThread")

# The sanitizer build runs the command two to three times slower (PolySmooth::CLI::Report takes
# 170 s there on the 2-core build machine).
set(_polysmooth_cli_timeout 180)
if (POLYSMOOTH_SANITIZE)
  set(_polysmooth_cli_timeout 600)
endif ()

# polysmooth_cli_test(NAME [DISPLAY] [ARGS ...]): Testing/CLI/TestNAME.py as PolySmooth::CLI::NAME.
function (polysmooth_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "DISPLAY" "" "ARGS")
  set(launcher)
  if (arg_DISPLAY)
    set(launcher ${_polysmooth_display})
  endif ()
  add_test(NAME "PolySmooth::CLI::${name}"
    COMMAND ${launcher} "${POLYSMOOTH_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/CLI/Test${name}.py"
      --polysmooth "$<TARGET_FILE:polysmooth>"
      --sample-dir "${PROJECT_SOURCE_DIR}/Data"
      --work "${POLYSMOOTH_TEST_OUTPUT_DIR}/CLI/${name}"
      ${arg_ARGS})
  set_tests_properties("PolySmooth::CLI::${name}" PROPERTIES
    ENVIRONMENT "${_polysmooth_cli_environment}"
    TIMEOUT ${_polysmooth_cli_timeout})
endfunction ()

polysmooth_cli_test(RoundTrip)
polysmooth_cli_test(BadInput DISPLAY)
polysmooth_cli_test(MatchesFilter)
polysmooth_cli_test(Progress)
polysmooth_cli_test(Messages)
polysmooth_cli_test(Report DISPLAY
  ARGS --baseline-dir "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
polysmooth_cli_test(HostileInput)
# DISPLAY: its unwritable report folder must first pass the check for an X display.
polysmooth_cli_test(DataSafety DISPLAY)
# Needs root and `mount -t tmpfs` for its small full disk; skipped (exit 77) without them.
polysmooth_cli_test(FullDisk)
set_tests_properties("PolySmooth::CLI::FullDisk" PROPERTIES SKIP_RETURN_CODE 77)

# The mutation fuzzer of the command's readers (Testing/Fuzz): the regression inputs it found,
# replayed in every build; a fixed number of new cases in the sanitizer build, where a memory
# error is reported (run it longer by hand: fuzz_polysmooth.py --seconds 3600).
add_test(NAME "PolySmooth::Fuzz::Regressions"
  COMMAND "${POLYSMOOTH_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/fuzz_polysmooth.py"
    --polysmooth "$<TARGET_FILE:polysmooth>"
    --work "${POLYSMOOTH_TEST_OUTPUT_DIR}/Fuzz/Regressions"
    --replay "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/regressions")
set_tests_properties("PolySmooth::Fuzz::Regressions" PROPERTIES
  ENVIRONMENT "${_polysmooth_cli_environment}" TIMEOUT ${_polysmooth_cli_timeout})
if (POLYSMOOTH_SANITIZE)
  set(POLYSMOOTH_FUZZ_CASES 600 CACHE STRING
    "Cases of PolySmooth::Fuzz::Mutation (the sanitizer build's fuzzing in CI)")
  add_test(NAME "PolySmooth::Fuzz::Mutation"
    COMMAND "${POLYSMOOTH_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz/fuzz_polysmooth.py"
      --polysmooth "$<TARGET_FILE:polysmooth>"
      --work "${POLYSMOOTH_TEST_OUTPUT_DIR}/Fuzz/Mutation"
      --cases ${POLYSMOOTH_FUZZ_CASES} --seed 1)
  set_tests_properties("PolySmooth::Fuzz::Mutation" PROPERTIES
    ENVIRONMENT "${_polysmooth_cli_environment}" TIMEOUT 300)
endif ()

# polysmooth_link_like_command(TARGET [WITHOUT library...]): TARGET, made of some of the command's
# sources, gets the command's libraries (less those named), definitions and VTK factory overrides.
function (polysmooth_link_like_command target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "WITHOUT")
  get_target_property(libraries polysmooth LINK_LIBRARIES)
  if (arg_WITHOUT)
    list(REMOVE_ITEM libraries ${arg_WITHOUT})
  endif ()
  get_target_property(definitions polysmooth COMPILE_DEFINITIONS)
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/Applications")
  target_link_libraries(${target} PRIVATE ${libraries})
  target_compile_definitions(${target} PRIVATE ${definitions})
  set(modules)
  foreach (library IN LISTS libraries)
    if (library MATCHES "^VTK::")
      list(APPEND modules "${library}")
    endif ()
  endforeach ()
  vtk_module_autoinit(TARGETS ${target} MODULES ${modules})
endfunction ()
set(_polysmooth_app "${PROJECT_SOURCE_DIR}/Applications")

# The same readers under libFuzzer, by hand with clang (docs/testing.md): a harness, not a test.
option(POLYSMOOTH_LIBFUZZER "Build polysmooth_reader_fuzzer, the readers under libFuzzer (clang)" OFF)
if (POLYSMOOTH_LIBFUZZER)
  if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "POLYSMOOTH_LIBFUZZER needs clang: configure with CC=clang CXX=clang++")
  endif ()
  add_executable(polysmooth_reader_fuzzer Fuzz/ReaderFuzzer.cxx
    "${_polysmooth_app}/MeshIO.cxx" "${_polysmooth_app}/MeshReaders.cxx"
    "${_polysmooth_app}/Console.cxx" "${_polysmooth_app}/OutputFile.cxx")
  # The readers do not use the filters.
  polysmooth_link_like_command(polysmooth_reader_fuzzer WITHOUT PolySmooth::Filters)
  target_compile_options(polysmooth_reader_fuzzer PRIVATE
    -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(polysmooth_reader_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
endif ()

# The report's code path on meshes with invalid cells, which the command itself refuses to read:
# the report's sources with a main of their own.
set(_polysmooth_report_sources
  "${_polysmooth_app}/Report.cxx" "${_polysmooth_app}/Console.cxx"
  "${_polysmooth_app}/CommandLine.cxx" "${_polysmooth_app}/OutputFile.cxx"
  "${_polysmooth_app}/DisplayCheck.cxx")
add_executable(TestReportInvalidCells CLI/TestReportInvalidCells.cxx ${_polysmooth_report_sources})
polysmooth_link_like_command(TestReportInvalidCells)
add_test(NAME "PolySmooth::CLI::ReportInvalidCells"
  COMMAND ${_polysmooth_display} "$<TARGET_FILE:TestReportInvalidCells>"
    "${POLYSMOOTH_TEST_OUTPUT_DIR}/CLI/ReportInvalidCells")
set_tests_properties("PolySmooth::CLI::ReportInvalidCells" PROPERTIES
  ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread" TIMEOUT ${_polysmooth_cli_timeout}
  PASS_REGULAR_EXPRESSION "report written"
  FAIL_REGULAR_EXPRESSION "FAILED")

# The report's automatic camera, a unit test on the report's sources (no display needed).
add_executable(TestReportCamera CLI/TestReportCamera.cxx ${_polysmooth_report_sources})
polysmooth_link_like_command(TestReportCamera)
add_test(NAME "PolySmooth::CLI::ReportCamera" COMMAND "$<TARGET_FILE:TestReportCamera>")
set_tests_properties("PolySmooth::CLI::ReportCamera" PROPERTIES
  PASS_REGULAR_EXPRESSION "camera checks passed"
  FAIL_REGULAR_EXPRESSION "FAILED")

# Not in the sanitizer build: the example it builds against the installed prefix is not
# instrumented, and the sanitizer runtime must come first in a process (cmake/PolySmoothSanitize.cmake).
if (NOT POLYSMOOTH_SANITIZE)
find_program(_polysmooth_pvpython_install pvpython)
set(_polysmooth_install_pythons "${Python3_EXECUTABLE}")
if (_polysmooth_pvpython_install)
  list(APPEND _polysmooth_install_pythons "${_polysmooth_pvpython_install}")
endif ()
string(REPLACE ";" "|" _polysmooth_install_pythons "${_polysmooth_install_pythons}")
add_test(NAME "PolySmooth::CLI::Install"
  COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "-DWORK=${POLYSMOOTH_TEST_OUTPUT_DIR}/CLI/Install" "-DPYTHONS=${_polysmooth_install_pythons}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CLI/TestInstall.cmake")
set_tests_properties("PolySmooth::CLI::Install" PROPERTIES TIMEOUT 180)
endif ()

# The documentation against the code (Testing/Docs): docs/parameters.md against the filters'
# headers, the wrapped filters and the plugin's proxies; every block of README.md and docs/
# marked runnable against this build (the blocks use the plugin), every link and image; the
# text of README.md, docs/*.md and Applications/README.md: no commit hashes or issue
# references, and the README's length, opening and set-up commands (needs no build).
add_test(NAME "PolySmooth::Docs::Text"
  COMMAND "${POLYSMOOTH_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Docs/check_text.py"
    --source "${PROJECT_SOURCE_DIR}")
add_test(NAME "PolySmooth::Docs::Parameters"
  COMMAND "${POLYSMOOTH_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Docs/check_parameters.py"
    --source "${PROJECT_SOURCE_DIR}")
set_tests_properties("PolySmooth::Docs::Parameters" PROPERTIES
  ENVIRONMENT "${_polysmooth_cli_environment}")
# The ParaView panel shows the settings the chosen preset uses (the proxy's decorators against
# vtkPolynomialSmoothingFilter::GetPresetsUsingSetting).
add_test(NAME "PolySmooth::Plugin::PanelSettings"
  COMMAND "${POLYSMOOTH_TEST_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/check_panel.py"
    --xml "${PROJECT_SOURCE_DIR}/Plugin/PolySmooth/PolynomialSmoothing.xml")
set_tests_properties("PolySmooth::Plugin::PanelSettings" PROPERTIES
  ENVIRONMENT "${_polysmooth_cli_environment}")
if (POLYSMOOTH_HAS_PARAVIEW)
  add_test(NAME "PolySmooth::Docs::Runnable"
    COMMAND ${_polysmooth_display} "${POLYSMOOTH_TEST_PYTHON}"
      "${CMAKE_CURRENT_SOURCE_DIR}/Docs/check_docs.py"
      --source "${PROJECT_SOURCE_DIR}" --build "${CMAKE_BINARY_DIR}"
      --python "${POLYSMOOTH_TEST_PYTHON}")
  set_tests_properties("PolySmooth::Docs::Runnable" PROPERTIES
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread"
    TIMEOUT 600)
endif ()
