# Python tests of the wrapped module, each run by pvpython, pvbatch and Debian's /usr/bin/python3
# with the build tree's package on PYTHONPATH.
set(polysmooth_python_path "${CMAKE_BINARY_DIR}/${POLYSMOOTH_PYTHON_DIR}")
find_program(POLYSMOOTH_PVPYTHON pvpython)
find_program(POLYSMOOTH_PVBATCH pvbatch)
set(interpreters "python3=${Python3_EXECUTABLE}")
if (POLYSMOOTH_PVPYTHON)
  list(APPEND interpreters "pvpython=${POLYSMOOTH_PVPYTHON}")
endif ()
if (POLYSMOOTH_PVBATCH)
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
  COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/Applications/Python/smooth_and_inspect.py"
          "${POLYSMOOTH_TEST_OUTPUT_DIR}/smooth_and_inspect")
set_tests_properties("PolySmooth::Python::ExampleSmoothAndInspect" PROPERTIES
  ENVIRONMENT "PYTHONPATH=${polysmooth_python_path};VTK_SMP_BACKEND_IN_USE=STDThread")
