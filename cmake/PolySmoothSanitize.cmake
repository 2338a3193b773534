# POLYSMOOTH_SANITIZE: AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer on the
# project's own targets (VTK itself is not instrumented), at -O1 with debug information (the
# -O1 comes after the build type's flags, so it wins; use -DCMAKE_BUILD_TYPE=RelWithDebInfo).
# The sanitizer job of .ci/test-all.sh; run its tests with the options of .ci/sanitizer-env.sh.
#
# A Python that imports the instrumented wrapped module needs the sanitizer runtimes loaded
# first: the tests run Python through <build>/sanitizer/python3, which preloads them for that
# interpreter only (its child processes, the polysmooth command included, which links them
# itself, or gdb, which hangs with them, get the LD_PRELOAD they had; see usercustomize.py).
option(POLYSMOOTH_SANITIZE "Build with -fsanitize=address,undefined (the sanitizer CI job)" OFF)
if (NOT POLYSMOOTH_SANITIZE)
  return ()
endif ()
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  message(FATAL_ERROR "POLYSMOOTH_SANITIZE needs GCC or Clang (found ${CMAKE_CXX_COMPILER_ID})")
endif ()

set(_polysmooth_sanitize_flags
  -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
add_compile_options(${_polysmooth_sanitize_flags} -O1 -g)
add_link_options(${_polysmooth_sanitize_flags})

# The runtimes to preload into the tests' Python (GCC: libasan.so, libubsan.so).
if (NOT DEFINED POLYSMOOTH_SANITIZER_PRELOAD)
  set(_polysmooth_preload)
  foreach (library IN ITEMS libasan.so libubsan.so)
    execute_process(COMMAND "${CMAKE_CXX_COMPILER}" -print-file-name=${library}
      OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if (NOT IS_ABSOLUTE "${path}" OR NOT EXISTS "${path}")
      message(FATAL_ERROR "POLYSMOOTH_SANITIZE: ${CMAKE_CXX_COMPILER} does not know ${library}: "
        "set POLYSMOOTH_SANITIZER_PRELOAD (a colon-separated LD_PRELOAD)")
    endif ()
    list(APPEND _polysmooth_preload "${path}")
  endforeach ()
  string(REPLACE ";" ":" _polysmooth_preload "${_polysmooth_preload}")
  set(POLYSMOOTH_SANITIZER_PRELOAD "${_polysmooth_preload}" CACHE STRING
    "The sanitizer runtimes preloaded into the tests' Python (LD_PRELOAD)")
endif ()

set(_polysmooth_sanitizer_dir "${CMAKE_BINARY_DIR}/sanitizer")
set(POLYSMOOTH_SANITIZER_BASE_PYTHON "${Python3_EXECUTABLE}")
if (NOT POLYSMOOTH_SANITIZER_BASE_PYTHON)
  set(POLYSMOOTH_SANITIZER_BASE_PYTHON /usr/bin/python3)
endif ()
configure_file("${CMAKE_CURRENT_LIST_DIR}/sanitizer/python3.in"
  "${_polysmooth_sanitizer_dir}/python3" @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
    WORLD_READ WORLD_EXECUTE)
configure_file("${CMAKE_CURRENT_LIST_DIR}/sanitizer/usercustomize.py"
  "${_polysmooth_sanitizer_dir}/usercustomize.py" COPYONLY)
# The Python of the tests: the command's tests (Testing/CMakeLists.txt) and the wrapped module's
# (Filters/Testing/Python). pvpython and pvbatch are not used: ParaView's own executables.
set(POLYSMOOTH_SANITIZER_PYTHON "${_polysmooth_sanitizer_dir}/python3")
set(POLYSMOOTH_TEST_PYTHON "${POLYSMOOTH_SANITIZER_PYTHON}" CACHE FILEPATH
  "Python with VTK and numpy for the tests of the polysmooth command" FORCE)
message(STATUS "PolySmooth: sanitizers on (ASan + UBSan, -O1); tests run Python through "
  "${POLYSMOOTH_SANITIZER_PYTHON}")

# Mesa's software OpenGL driver (swrast_dri.so, under Xvfb) is dlopen'ed for each X display a
# render window opens and dlclose'd when it closes: the blocks its globals point to then look
# leaked to LeakSanitizer (in the polysmooth command, whose report opens several windows; the
# frames are in the unloaded driver, so not even a suppression by library name matches them).
# keep_loaded.c, linked into the command and the report's test in this build only, opens the driver at start-up with
# RTLD_NODELETE: it stays loaded, nothing is reported, no suppression is needed.
set(POLYSMOOTH_SANITIZER_KEEP_LOADED "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so" CACHE STRING
  "Libraries the sanitizer build's polysmooth command keeps loaded (a list)")
function (_polysmooth_sanitize_keep_loaded)
  if (NOT POLYSMOOTH_SANITIZER_KEEP_LOADED)
    return ()
  endif ()
  set(list)
  set(separator)
  foreach (library IN LISTS POLYSMOOTH_SANITIZER_KEEP_LOADED)
    string(APPEND list "${separator}\"${library}\"")
    set(separator ",")
  endforeach ()
  set(source "${PROJECT_SOURCE_DIR}/cmake/sanitizer/keep_loaded.c")
  # The programs that render the report: the command and the report's own test.
  foreach (program IN ITEMS polysmooth TestReportInvalidCells)
    if (TARGET ${program})
      target_sources(${program} PRIVATE "${source}")
      set_source_files_properties("${source}" TARGET_DIRECTORY ${program} PROPERTIES
        COMPILE_DEFINITIONS "POLYSMOOTH_SANITIZER_KEEP_LOADED_LIST=${list}")
      target_link_libraries(${program} PRIVATE ${CMAKE_DL_LIBS})
    endif ()
  endforeach ()
endfunction ()
cmake_language(DEFER DIRECTORY "${CMAKE_SOURCE_DIR}" CALL _polysmooth_sanitize_keep_loaded)
