// The report's code path on meshes with invalid cells (point ids out of range, negative and
// 2^60, polygons of 1 and 2 points): the command refuses such files, so the report is called
// directly, as polysmooth.cxx calls it. It must write every file without reading past the
// points (vtkPolyData::ComputeCellsBounds, the renderer and the view all read every cell) and
// say once per mesh how many cells it left out. Exit 0 on success.
#include "CommandLine.h"
#include "Report.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTriangleFilter.h"

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s WORK_DIRECTORY\n", argv[0]);
    return 2;
  }
  std::string error;
  if (!polysmooth_cli::CanRender(error))
  {
    std::fprintf(stderr, "no rendering here: %s\n", error.c_str());
    return 1;
  }
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(12, 8);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  vtkNew<vtkPolyData> bad;
  bad->DeepCopy(triangles->GetOutput());
  const vtkIdType n = bad->GetNumberOfPoints();
  vtkCellArray* polys = bad->GetPolys();
  const vtkIdType outOfRange[3] = { 0, 1, n + 7 };
  const vtkIdType negative[3] = { 0, -1, 2 };
  const vtkIdType huge[3] = { vtkIdType(1) << 60, 1, 2 };
  const vtkIdType two[2] = { 3, 4 };
  const vtkIdType one[1] = { 5 };
  polys->InsertNextCell(3, outOfRange);
  polys->InsertNextCell(3, negative);
  polys->InsertNextCell(3, huge);
  polys->InsertNextCell(2, two);
  polys->InsertNextCell(1, one);

  vtkNew<vtkPolynomialSmoothingFilter> filter;
  filter->SetInputData(bad);
  filter->SetNumberOfIterations(3);
  filter->Update();

  polysmooth_cli::Options options;
  options.ImageWidth = 320;
  options.ImageHeight = 240;
  polysmooth_cli::ReportData data;
  data.Input = bad;
  data.Smoothed = bad; // invalid cells in both meshes the report renders
  data.Reference = bad;
  data.Convergence = filter->GetConvergenceTable();
  data.InputPath = "bad.vtp";
  data.OutputPath = "bad_smoothed.vtp";
  data.IterationsRun = filter->GetNumberOfIterationsRun();
  std::vector<std::string> files;
  const std::string directory = std::string(argv[1]) + "/report";
  if (!polysmooth_cli::WriteReport(directory, options, data, files, error))
  {
    std::fprintf(stderr, "FAILED: the report was not written: %s\n", error.c_str());
    return 1;
  }
  int failures = 0;
  for (const char* name : { "curvature.png", "reflection.png", "displacement.png", "report.html" })
  {
    if (!std::filesystem::exists(std::filesystem::path(directory) / name))
    {
      std::fprintf(stderr, "FAILED: %s is missing\n", name);
      ++failures;
    }
  }
  if (bad->GetNumberOfPolys() != triangles->GetOutput()->GetNumberOfPolys() + 5)
  {
    std::fprintf(stderr, "FAILED: the report modified its input\n");
    ++failures;
  }
  std::printf("%s\n", failures == 0 ? "report written" : "report incomplete");
  return failures == 0 ? 0 : 1;
}
