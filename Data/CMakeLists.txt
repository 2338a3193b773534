# The sample generator: `polysmooth_generate_sample OUTDIR` writes the synthetic panels committed
# here (see README.md). Not installed: it exists to regenerate this folder.
add_executable(polysmooth_generate_sample GenerateSample.cxx)
target_link_libraries(polysmooth_generate_sample PRIVATE PolySmooth::Filters VTK::IOXML)
