# The installed tree: `cmake --install` into a fresh prefix, then
#  - <prefix>/bin/polysmooth, run without INPUT in an empty folder, finds the sample installed in
#    <prefix>/share/polysmooth (not the source tree's) and smooths it;
#  - Applications/Example, configured against the prefix with find_package(PolySmooth), builds
#    and runs;
#  - `import polysmooth` works from <prefix>/lib/python3/dist-packages in each given Python.
# Run as
#   cmake -DBUILD_DIR=<build> -DWORK=<folder> -DSOURCE_DIR=<source> "-DPYTHONS=a|b" -P TestInstall.cmake
foreach (variable IN ITEMS BUILD_DIR WORK SOURCE_DIR)
  if (NOT DEFINED ${variable})
    message(FATAL_ERROR "pass -D${variable}=...")
  endif ()
endforeach ()
file(REMOVE_RECURSE "${WORK}")
set(prefix "${WORK}/prefix")
set(run "${WORK}/run")
file(MAKE_DIRECTORY "${run}")

execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT code EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${code}):\n${out}${err}")
endif ()
foreach (file IN ITEMS bin/polysmooth share/polysmooth/panel_noisy.vtp share/polysmooth/panel_clean.vtp)
  if (NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif ()
endforeach ()

execute_process(COMMAND "${prefix}/bin/polysmooth" --no-report --preset paper --iterations 1 --width 2
  WORKING_DIRECTORY "${run}" RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT code EQUAL 0)
  message(FATAL_ERROR "the installed polysmooth failed (${code}):\n${out}${err}")
endif ()
file(REAL_PATH "${prefix}" real_prefix)
string(FIND "${out}" "polysmooth: ${real_prefix}/share/polysmooth/panel_noisy.vtp:" found)
if (found EQUAL -1)
  message(FATAL_ERROR "the installed polysmooth did not smooth the installed sample:\n${out}")
endif ()
if (NOT EXISTS "${run}/polysmooth-output/panel_smoothed.vtp")
  message(FATAL_ERROR "the installed polysmooth wrote no polysmooth-output/panel_smoothed.vtp")
endif ()

execute_process(COMMAND "${prefix}/bin/polysmooth" --version
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT code EQUAL 0 OR NOT out MATCHES "^polysmooth [0-9]")
  message(FATAL_ERROR "polysmooth --version: (${code}) ${out}${err}")
endif ()
message(STATUS "the installed polysmooth smoothed the installed sample")

execute_process(COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/Applications/Example"
    -B "${WORK}/example" -G Ninja "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT code EQUAL 0)
  message(FATAL_ERROR "configuring the example against the installed prefix failed:\n${out}${err}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK}/example"
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT code EQUAL 0)
  message(FATAL_ERROR "building the example failed:\n${out}${err}")
endif ()
file(READ "${WORK}/example/CMakeCache.txt" cache)
if (NOT cache MATCHES "PolySmooth_DIR:PATH=${real_prefix}/")
  message(FATAL_ERROR "the example did not find PolySmooth in the installed prefix")
endif ()
execute_process(COMMAND "${WORK}/example/example"
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT code EQUAL 0)
  message(FATAL_ERROR "the example failed (${code}):\n${out}${err}")
endif ()
message(STATUS "the example built against the installed prefix ran:\n${out}")

string(REPLACE "|" ";" PYTHONS "${PYTHONS}")
foreach (python IN LISTS PYTHONS)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E env
      "PYTHONPATH=${prefix}/lib/python3/dist-packages"
      "${python}" -c "import polysmooth; print(polysmooth.__file__, polysmooth.vtkPolynomialSmoothingFilter().GetPolynomialOrder())"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT code EQUAL 0 OR NOT out MATCHES "^${real_prefix}/lib/python3/dist-packages/polysmooth/__init__.py 3")
    message(FATAL_ERROR "import polysmooth from the installed prefix with ${python}: ${out}${err}")
  endif ()
  message(STATUS "${python}: import polysmooth from the installed prefix")
endforeach ()
file(REMOVE_RECURSE "${prefix}")
