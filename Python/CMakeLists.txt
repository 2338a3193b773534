# The pure-Python part of the `polysmooth` package, next to the wrapped module in the build tree
# (PYTHONPATH=<build>/lib/python3/dist-packages) and in the install tree.
set(_polysmooth_python_build_dir "${CMAKE_BINARY_DIR}/${POLYSMOOTH_PYTHON_DIR}/polysmooth")
configure_file(polysmooth/__init__.py "${_polysmooth_python_build_dir}/__init__.py" @ONLY)
install(FILES "${_polysmooth_python_build_dir}/__init__.py"
  DESTINATION "${POLYSMOOTH_PYTHON_DIR}/polysmooth")
