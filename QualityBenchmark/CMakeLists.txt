# The denoising quality benchmark: `polysmooth_quality_benchmark [--mesh M] [--noise L]
# [--method X]` prints a table (see run.sh). A program, not a test; not installed.
add_executable(polysmooth_quality_benchmark QualityBenchmark.cxx)
target_link_libraries(polysmooth_quality_benchmark PRIVATE PolySmooth::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore)
# The private helpers of the module (topology, normals) serve the metrics too.
target_include_directories(polysmooth_quality_benchmark PRIVATE "${PROJECT_SOURCE_DIR}/Filters")
target_compile_definitions(polysmooth_quality_benchmark PRIVATE
  "POLYSMOOTH_SHARED_DATA_DIR=\"${POLYSMOOTH_SHARED_DATA_DIR}\"")
