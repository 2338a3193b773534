# PolySmoothExpatFix (see polysmooth_expat_fix.c): VTK 9.1/9.2 cannot read XML appended data
# through an expat that defers reparsing (>= 2.6.0, or Debian 12's patched 2.5.0). Built only when
# the system expat has XML_SetReparseDeferralEnabled, i.e. only where the problem exists; sets
# POLYSMOOTH_HAS_EXPAT_FIX in the parent scope.
set(POLYSMOOTH_HAS_EXPAT_FIX OFF PARENT_SCOPE)
if (NOT UNIX OR APPLE)
  return ()
endif ()
find_package(EXPAT QUIET)
if (NOT EXPAT_FOUND)
  return ()
endif ()
include(CheckSymbolExists)
include(CMakePushCheckState)
cmake_push_check_state(RESET)
set(CMAKE_REQUIRED_INCLUDES "${EXPAT_INCLUDE_DIRS}")
set(CMAKE_REQUIRED_LIBRARIES "${EXPAT_LIBRARIES}")
check_symbol_exists(XML_SetReparseDeferralEnabled "expat.h" POLYSMOOTH_EXPAT_HAS_REPARSE_DEFERRAL)
cmake_pop_check_state()
if (NOT POLYSMOOTH_EXPAT_HAS_REPARSE_DEFERRAL)
  message(STATUS "PolySmooth: expat does not defer reparsing: no PolySmoothExpatFix needed")
  return ()
endif ()

add_library(PolySmoothExpatFix SHARED polysmooth_expat_fix.c polysmooth_expat_fix.h)
add_library(PolySmooth::ExpatFix ALIAS PolySmoothExpatFix)
target_include_directories(PolySmoothExpatFix PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(PolySmoothExpatFix PRIVATE EXPAT::EXPAT ${CMAKE_DL_LIBS})
set_target_properties(PolySmoothExpatFix PROPERTIES C_VISIBILITY_PRESET default)
install(TARGETS PolySmoothExpatFix
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT runtime)
set(POLYSMOOTH_HAS_EXPAT_FIX ON PARENT_SCOPE)
