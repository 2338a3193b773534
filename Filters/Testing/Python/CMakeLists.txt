# Python tests of the wrapped module, each run by pvpython, pvbatch and Debian's /usr/bin/python3
# with the build tree's package on PYTHONPATH.
set(polysmooth_python_path "${CMAKE_BINARY_DIR}/${POLYSMOOTH_PYTHON_DIR}")
find_program(POLYSMOOTH_PVPYTHON pvpython)
find_program(POLYSMOOTH_PVBATCH pvbatch)
# The sanitizer build: /usr/bin/python3 with the sanitizer runtimes preloaded, and not ParaView's
# interpreters (cmake/PolySmoothSanitize.cmake).
set(python3 "${Python3_EXECUTABLE}")
if (POLYSMOOTH_SANITIZE)
  set(python3 "${POLYSMOOTH_SANITIZER_PYTHON}")
endif ()
set(interpreters "python3=${python3}")
if (POLYSMOOTH_PVPYTHON AND NOT POLYSMOOTH_SANITIZE)
  list(APPEND interpreters "pvpython=${POLYSMOOTH_PVPYTHON}")
endif ()
if (POLYSMOOTH_PVBATCH AND NOT POLYSMOOTH_SANITIZE)
  list(APPEND interpreters "pvbatch=${POLYSMOOTH_PVBATCH}")
endif ()

file(GLOB python_tests CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
foreach (script IN LISTS python_tests)
  get_filename_component(name "${script}" NAME_WE)
  foreach (entry IN LISTS interpreters)
    string(REPLACE "=" ";" pair "${entry}")
    list(GET pair 0 label)
    list(GET pair 1 interpreter)
    set(extra)
    if (label STREQUAL "pvbatch")
      set(extra --force-offscreen-rendering)
    endif ()
    add_test(NAME "PolySmooth::Python::${name}::${label}"
      COMMAND ${interpreter} ${extra} "${CMAKE_CURRENT_SOURCE_DIR}/${script}"
              "${PROJECT_SOURCE_DIR}/Data")
    set_tests_properties("PolySmooth::Python::${name}::${label}" PROPERTIES
      ENVIRONMENT "PYTHONPATH=${polysmooth_python_path};VTK_SMP_BACKEND_IN_USE=STDThread")
  endforeach ()
endforeach ()

# The example script of Applications/Python runs as it is documented.
add_test(NAME "PolySmooth::Python::ExampleSmoothAndInspect"
  COMMAND ${python3} "${PROJECT_SOURCE_DIR}/Applications/Python/smooth_and_inspect.py"
          "${POLYSMOOTH_TEST_OUTPUT_DIR}/smooth_and_inspect")
set_tests_properties("PolySmooth::Python::ExampleSmoothAndInspect" PROPERTIES
  ENVIRONMENT "PYTHONPATH=${polysmooth_python_path};VTK_SMP_BACKEND_IN_USE=STDThread")
