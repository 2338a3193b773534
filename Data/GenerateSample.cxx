// polysmooth_generate_sample OUTDIR: writes the sample synthetic panels OUTDIR/panel_noisy.vtp
// and OUTDIR/panel_clean.vtp (vtkSyntheticPanelSource at its defaults; the noisy one with
// NoiseLevel 0.05 and Seed 1) as binary, zlib-compressed XML PolyData with float points.
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSyntheticPanelSource.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdio>
#include <string>

namespace
{

constexpr double SampleNoiseLevel = 0.05;
constexpr int SampleSeed = 1;

bool Write(double noiseLevel, const std::string& path)
{
  vtkNew<vtkSyntheticPanelSource> panel;
  panel->SetNoiseLevel(noiseLevel);
  panel->SetSeed(SampleSeed);
  panel->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(panel->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  writer->SetIdTypeToInt32();
  if (writer->Write() != 1)
  {
    std::fprintf(stderr, "polysmooth_generate_sample: could not write %s\n", path.c_str());
    return false;
  }
  vtkPolyData* mesh = panel->GetOutput();
  std::printf("%s: %lld points, %lld triangles\n", path.c_str(),
    static_cast<long long>(mesh->GetNumberOfPoints()),
    static_cast<long long>(mesh->GetNumberOfPolys()));
  return true;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const bool ok =
    Write(SampleNoiseLevel, dir + "/panel_noisy.vtp") && Write(0.0, dir + "/panel_clean.vtp");
  return ok ? 0 : 1;
}
