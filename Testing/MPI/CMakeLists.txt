# Distributed (MPI) tests: every PolySmooth filter on 2 and 3 ranks gives the serial answer.
# The wrapped classes in plain VTK pipelines under `mpiexec -np N pvbatch --symmetric`
# (TestDistributed{Smoothing,Measures}.py), and the plugin through paraview.simple under
# `mpiexec -np N pvbatch` and from pvpython connected to `mpiexec -np N pvserver`
# (TestDistributedPlugin.py). Only with an MPI-enabled pvbatch.
find_program(POLYSMOOTH_PVBATCH pvbatch)
find_program(POLYSMOOTH_PVSERVER pvserver)
find_program(POLYSMOOTH_PVPYTHON pvpython)
find_program(POLYSMOOTH_MPIEXEC NAMES mpiexec mpirun)
if (NOT POLYSMOOTH_HAS_PARAVIEW OR NOT Python3_FOUND OR NOT POLYSMOOTH_PVBATCH OR
  NOT POLYSMOOTH_MPIEXEC)
  message(STATUS "PolySmooth: no ParaView, Python, pvbatch or mpiexec: no distributed tests")
  return ()
endif ()
# Debian's Open MPI: runs as root in containers, more ranks than cores.
set(POLYSMOOTH_MPIEXEC_FLAGS "--allow-run-as-root;--oversubscribe" CACHE STRING
  "Flags for mpiexec in the distributed tests (a list)")

# RedistributeDataSet sends its pieces as XML with appended data: Debian 12's expat needs
# PolySmoothExpatFix in front of it in every rank (see Utilities/ExpatReparseFix).
set(_polysmooth_mpi_preload)
if (POLYSMOOTH_HAS_EXPAT_FIX)
  set(_polysmooth_mpi_preload -x "LD_PRELOAD=$<TARGET_FILE:PolySmoothExpatFix>")
endif ()

set(_polysmooth_mpi_output "${POLYSMOOTH_TEST_OUTPUT_DIR}/MPI")
file(MAKE_DIRECTORY "${_polysmooth_mpi_output}")
set(_polysmooth_mpi_environment
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${POLYSMOOTH_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}"
  "POLYSMOOTH_SAMPLE_DIR=${PROJECT_SOURCE_DIR}/Data"
  "POLYSMOOTH_MPI_OUTPUT=${_polysmooth_mpi_output}"
  "VTK_SMP_BACKEND_IN_USE=Sequential")

# Every preset on irregular meshes, split by RedistributeDataSet and D3, on 2, 3 and 4 ranks:
# a generated irregular surface and the panel, and the bunny and a development-set mesh from the
# shared data folder where there is one.
set(_polysmooth_mpi_meshes)
foreach (mesh IN ITEMS bunny-zipper.ply devset/rocker-arm_g0.2.ply)
  if (EXISTS "${POLYSMOOTH_SHARED_DATA_DIR}/${mesh}")
    list(APPEND _polysmooth_mpi_meshes "${POLYSMOOTH_SHARED_DATA_DIR}/${mesh}")
  else ()
    message(STATUS "PolySmooth: ${POLYSMOOTH_SHARED_DATA_DIR}/${mesh} not found: "
      "PolySmooth::MPI::Presets runs without it")
  endif ()
endforeach ()
foreach (ranks IN ITEMS 2 3 4)
  set(test "PolySmooth::MPI::Presets::np${ranks}")
  add_test(NAME "${test}"
    COMMAND "${POLYSMOOTH_MPIEXEC}" ${POLYSMOOTH_MPIEXEC_FLAGS} ${_polysmooth_mpi_preload}
      -np ${ranks} "${POLYSMOOTH_PVBATCH}" --symmetric
      "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributedPresets.py" ${_polysmooth_mpi_meshes})
  set_tests_properties("${test}" PROPERTIES
    ENVIRONMENT "${_polysmooth_mpi_environment}"
    TIMEOUT 1200
    RUN_SERIAL ON)
endforeach ()

foreach (ranks IN ITEMS 2 3)
  foreach (name IN ITEMS Smoothing Measures)
    set(test "PolySmooth::MPI::${name}::np${ranks}")
    add_test(NAME "${test}"
      COMMAND "${POLYSMOOTH_MPIEXEC}" ${POLYSMOOTH_MPIEXEC_FLAGS} ${_polysmooth_mpi_preload}
        -np ${ranks} "${POLYSMOOTH_PVBATCH}" --symmetric
        "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributed${name}.py")
    set_tests_properties("${test}" PROPERTIES
      ENVIRONMENT "${_polysmooth_mpi_environment}"
      TIMEOUT 300
      RUN_SERIAL ON)
  endforeach ()
  if (TARGET PolySmooth)
    foreach (split IN ITEMS RedistributeDataSet D3)
      set(test "PolySmooth::MPI::Plugin::${split}::np${ranks}")
      add_test(NAME "${test}"
        COMMAND "${POLYSMOOTH_MPIEXEC}" ${POLYSMOOTH_MPIEXEC_FLAGS} ${_polysmooth_mpi_preload}
          -np ${ranks} "${POLYSMOOTH_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributedPlugin.py"
          --plugin "$<TARGET_FILE:PolySmooth>" --data "${PROJECT_SOURCE_DIR}/Data" --split ${split})
      set_tests_properties("${test}" PROPERTIES
        ENVIRONMENT "${_polysmooth_mpi_environment}"
        TIMEOUT 300
        RUN_SERIAL ON)
    endforeach ()
    # A client-server session: pvpython connects to `mpiexec -np N pvserver`.
    if (POLYSMOOTH_PVSERVER AND POLYSMOOTH_PVPYTHON)
      set(_polysmooth_server "${POLYSMOOTH_MPIEXEC}" ${POLYSMOOTH_MPIEXEC_FLAGS}
        ${_polysmooth_mpi_preload} -np ${ranks} "${POLYSMOOTH_PVSERVER}")
      string(REPLACE ";" "|" _polysmooth_server "${_polysmooth_server}")
      set(test "PolySmooth::MPI::PVServer::np${ranks}")
      add_test(NAME "${test}"
        COMMAND "${POLYSMOOTH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestDistributedPlugin.py"
          --plugin "$<TARGET_FILE:PolySmooth>" --data "${PROJECT_SOURCE_DIR}/Data"
          --split RedistributeDataSet --server "${_polysmooth_server}")
      set_tests_properties("${test}" PROPERTIES
        ENVIRONMENT "${_polysmooth_mpi_environment}"
        TIMEOUT 300
        RUN_SERIAL ON)
    endif ()
  endif ()
endforeach ()
