add_subdirectory(Cxx)
if (Python3_FOUND)
  add_subdirectory(Python)
endif ()
