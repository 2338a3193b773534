add_subdirectory(Cxx)
if (TARGET PolySmooth::Python)
  add_subdirectory(Python)
endif ()
