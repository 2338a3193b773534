# A stand-alone application using an installed PolySmooth: not part of the PolySmooth build.
#   cmake -S Applications/Example -B build-example -DCMAKE_PREFIX_PATH=<PolySmooth prefix>
#   cmake --build build-example && build-example/example
cmake_minimum_required(VERSION 3.16)
# C as well: ParaView's package configuration, which PolySmooth's brings in, probes MPI for C.
project(PolySmoothExample LANGUAGES C CXX)

find_package(PolySmooth REQUIRED)

add_executable(example main.cxx)
target_link_libraries(example PRIVATE PolySmooth::Filters)
