# Tests of the ParaView plugin, through ParaView's own programs: paraview.simple pipelines under
# pvpython and pvbatch (Test*.py, each run by both), and the paraview GUI driven by a pqevents
# script (TestPluginGUI.xml). They render: run ctest under xvfb-run (see README). Images of failing
# comparisons are left in POLYSMOOTH_TEST_OUTPUT_DIR (<build>/Testing/Temporary).
if (NOT TARGET PolySmooth)
  return ()
endif ()

find_program(POLYSMOOTH_PVPYTHON pvpython)
find_program(POLYSMOOTH_PVBATCH pvbatch)
find_program(POLYSMOOTH_PARAVIEW paraview)

# No __pycache__ next to the scripts in the source tree.
set(_polysmooth_plugin_environment
  "PYTHONPATH=${CMAKE_BINARY_DIR}/${POLYSMOOTH_PYTHON_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "VTK_SMP_BACKEND_IN_USE=STDThread")

set(_polysmooth_plugin_interpreters)
if (POLYSMOOTH_PVPYTHON)
  list(APPEND _polysmooth_plugin_interpreters pvpython)
endif ()
if (POLYSMOOTH_PVBATCH)
  list(APPEND _polysmooth_plugin_interpreters pvbatch)
endif ()

foreach (name IN ITEMS Proxies Pipeline Preset Screenshot Chart)
  foreach (label IN LISTS _polysmooth_plugin_interpreters)
    if (label STREQUAL "pvbatch")
      set(command "${POLYSMOOTH_PVBATCH}" --force-offscreen-rendering)
    else ()
      set(command "${POLYSMOOTH_PVPYTHON}")
    endif ()
    add_test(NAME "PolySmooth::Plugin::${name}::${label}"
      COMMAND ${command} "${CMAKE_CURRENT_SOURCE_DIR}/TestPlugin${name}.py"
        --plugin "$<TARGET_FILE:PolySmooth>"
        --data "${PROJECT_SOURCE_DIR}/Data"
        --baseline "${CMAKE_CURRENT_SOURCE_DIR}/Baseline"
        --temp "${POLYSMOOTH_TEST_OUTPUT_DIR}"
        --label "${label}")
    set_tests_properties("PolySmooth::Plugin::${name}::${label}" PROPERTIES
      ENVIRONMENT "${_polysmooth_plugin_environment}"
      TIMEOUT 120)
  endforeach ()
endforeach ()

# The GUI: the pqevents script with the plugin's and the sample's paths filled in. paraview
# compares its active view with the baseline and leaves TestPluginGUI.png (and a .diff.png) in
# the test directory when they differ; --dr keeps the user's settings out. paraview reads the
# threshold as an integer: 1 passes a few stray pixels (a 3 x 3 block of wrong colour scores 0.46)
# and fails a smoothing of 1 iteration instead of 10 (21.6).
if (POLYSMOOTH_PARAVIEW)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS TestPluginGUI.xml)
  file(READ "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginGUI.xml" _polysmooth_gui_script)
  set(POLYSMOOTH_PLUGIN_FILE "$<TARGET_FILE:PolySmooth>")
  set(POLYSMOOTH_SAMPLE_FILE "${PROJECT_SOURCE_DIR}/Data/panel_noisy.vtp")
  string(CONFIGURE "${_polysmooth_gui_script}" _polysmooth_gui_script @ONLY)
  file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/TestPluginGUI.xml"
    CONTENT "${_polysmooth_gui_script}")
  add_test(NAME "PolySmooth::Plugin::GUI"
    COMMAND "${POLYSMOOTH_PARAVIEW}" --dr
      "--test-script=${CMAKE_CURRENT_BINARY_DIR}/TestPluginGUI.xml"
      "--test-baseline=${CMAKE_CURRENT_SOURCE_DIR}/Baseline/TestPluginGUI.png"
      "--test-threshold=1"
      "--test-directory=${POLYSMOOTH_TEST_OUTPUT_DIR}"
      --exit)
  set_tests_properties("PolySmooth::Plugin::GUI" PROPERTIES
    ENVIRONMENT "VTK_SMP_BACKEND_IN_USE=STDThread"
    TIMEOUT 120)
endif ()

# The installed plugin, loaded by a pvpython that does not see the build tree.
if (POLYSMOOTH_PVPYTHON)
  add_test(NAME "PolySmooth::Plugin::Install"
    COMMAND "${POLYSMOOTH_PVPYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginInstall.py"
      --cmake "${CMAKE_COMMAND}"
      --build "${CMAKE_BINARY_DIR}"
      --work "${POLYSMOOTH_TEST_OUTPUT_DIR}/Plugin/Install"
      --plugin-subdir "${CMAKE_INSTALL_LIBDIR}/${POLYSMOOTH_PLUGIN_SUBDIRECTORY}"
      --pvpython "${POLYSMOOTH_PVPYTHON}")
  set_tests_properties("PolySmooth::Plugin::Install" PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 180)
endif ()
