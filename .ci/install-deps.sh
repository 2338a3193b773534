#!/bin/sh
# Installs every Debian 12 package PolySmooth's build, tests, command and report need.
# Idempotent; asks nothing. Run as root (or through sudo).
set -eu
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi

# ParaView 5.11 with its bundled VTK 9.2, and what its CMake package looks for but paraview-dev
# does not declare (Qt5 tools, MPI, HDF5, ...); Xvfb and Mesa's software OpenGL for the rendering tests; gdb for the data-safety tests.
PACKAGES="
  build-essential cmake ninja-build pkg-config git ca-certificates
  paraview paraview-dev python3-paraview python3-dev python3-numpy
  libeigen3-dev
  qtbase5-dev qttools5-dev qttools5-dev-tools libqt5svg5-dev qtxmlpatterns5-dev-tools
  libqt5opengl5-dev
  libopenmpi-dev openmpi-bin libhdf5-dev libhdf5-openmpi-dev python3-mpi4py
  libboost-dev libexpat1-dev libfreetype-dev libgdal-dev libgl2ps-dev libglew-dev
  libjpeg-dev liblz4-dev liblzma-dev libxml2-dev libnetcdf-dev libgl-dev libpng-dev
  libtheora-dev libogg-dev libtiff-dev libx11-dev zlib1g-dev
  libutfcpp-dev libdouble-conversion-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libswresample-dev
  xvfb xauth libgl1-mesa-dri
  gdb
"
$SUDO apt-get update -q
# shellcheck disable=SC2086
$SUDO apt-get install -y -q --no-install-recommends $PACKAGES
