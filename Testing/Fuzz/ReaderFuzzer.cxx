// libFuzzer harness of the command's readers: each input is a file of one of the formats the
// command reads (its first byte picks the format, the rest is the file), read the way the command
// reads its INPUT (polysmooth_cli::ReadSurface: polysmooth's own PLY, STL and OBJ readers, its
// checks around VTK's VTP and legacy readers, the surface of a legacy dataset). A crash, a
// sanitizer report, a leak or a hang is a finding; a refusal is not.
//
// Built with clang only, by hand (Testing/CMakeLists.txt, POLYSMOOTH_LIBFUZZER); run with a
// corpus of seeds, e.g. the regression inputs:
//   build-fuzz/bin/polysmooth_reader_fuzzer -max_total_time=600 corpus/ Testing/Fuzz/regressions/
#include "MeshIO.h"

#include "vtkLogger.h"
#include "vtkObject.h"
#include "vtkPolyData.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace
{
const char* const Extensions[] = { ".ply", ".stl", ".obj", ".vtp", ".vtk" };

std::string TemporaryStem()
{
  const char* folder = std::getenv("TMPDIR");
  return std::string(folder && *folder ? folder : "/tmp") + "/polysmooth-fuzz-" +
    std::to_string(static_cast<long>(getpid()));
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // VTK's own messages for refused files would flood the fuzzer's output.
  vtkObject::GlobalWarningDisplayOff();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  const std::string path = TemporaryStem() + Extensions[data[0] % 5];
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  std::string error;
  vtkSmartPointer<vtkPolyData> mesh = polysmooth_cli::ReadSurface(path, error);
  std::remove(path.c_str());
  return 0;
}
