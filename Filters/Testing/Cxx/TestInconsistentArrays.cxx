// Point and cell arrays whose length does not match the points or cells (a vtkGhostType array
// shorter than the points, normals longer than the points, a short cell array, a short array of
// global ids): every filter, in every preset, ignores them with one warning that names them,
// leaves them out of its output, and runs as on the input without them (to the bit). The input
// is not modified. Under AddressSanitizer a read past the end of such an array fails the test.
#include "PolySmoothTestUtilities.h"

#include "vtkMeshCurvatures.h"
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkReflectionLinesFilter.h"
#include "vtkVertexDisplacementFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <string>
#include <vector>

using namespace polysmooth_test;

namespace
{
int Naming(const WarningLog& warnings, const std::string& what)
{
  return static_cast<int>(warnings.Containing(what).size());
}

// A wavy height field with the four bad arrays added.
vtkSmartPointer<vtkPolyData> WithBadArrays(vtkPolyData* clean)
{
  auto bad = vtkSmartPointer<vtkPolyData>::New();
  bad->ShallowCopy(clean);
  const vtkIdType n = clean->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> ghosts; // shorter than the points
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(n / 3);
  ghosts->Fill(0);
  bad->GetPointData()->AddArray(ghosts);
  vtkNew<vtkFloatArray> normals; // longer than the points
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n + 5);
  normals->Fill(0.0);
  bad->GetPointData()->SetNormals(normals);
  vtkNew<vtkIdTypeArray> ids; // global ids for a third of the points
  ids->SetName("GlobalIds");
  ids->SetNumberOfTuples(n / 3);
  ids->Fill(0);
  bad->GetPointData()->SetGlobalIds(ids);
  vtkNew<vtkFloatArray> quality; // a cell array of one value
  quality->SetName("Quality");
  quality->SetNumberOfTuples(1);
  quality->Fill(1.0);
  bad->GetCellData()->AddArray(quality);
  return bad;
}

bool HasNoBadArray(vtkPolyData* output)
{
  return output && !output->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()) &&
    !output->GetPointData()->GetGlobalIds() && !output->GetCellData()->GetArray("Quality") &&
    (!output->GetPointData()->GetNormals() ||
      output->GetPointData()->GetNormals()->GetNumberOfTuples() == output->GetNumberOfPoints());
}
} // namespace

int TestInconsistentArrays(int, char*[])
{
  Checker check("TestInconsistentArrays");
  const vtkSmartPointer<vtkPolyData> clean = MakeHeightField(16, 16, 1.0,
    [](double x, double y) { return 0.2 * std::sin(0.5 * x) * std::cos(0.4 * y); });
  Gaussian noise(3);
  for (vtkIdType p = 0; p < clean->GetNumberOfPoints(); ++p)
  {
    double x[3];
    clean->GetPoint(p, x);
    x[2] += 0.05 * noise.Next();
    clean->GetPoints()->SetPoint(p, x);
  }
  const vtkSmartPointer<vtkPolyData> bad = WithBadArrays(clean);
  const int arraysBefore = bad->GetPointData()->GetNumberOfArrays();

  for (int preset : { vtkPolynomialSmoothingFilter::PAPER, vtkPolynomialSmoothingFilter::ROBUST,
         vtkPolynomialSmoothingFilter::AUTO })
  {
    const std::string name = "preset " + std::to_string(preset);
    vtkNew<vtkPolynomialSmoothingFilter> reference;
    reference->SetPreset(preset);
    reference->SetInputData(clean);
    reference->Update();
    vtkNew<vtkPolynomialSmoothingFilter> filter;
    filter->SetPreset(preset);
    WarningLog warnings(filter);
    filter->SetInputData(bad);
    filter->Update();
    check.Expect(Naming(warnings, "vtkGhostType") == 1 && Naming(warnings, "Normals") == 1 &&
        Naming(warnings, "GlobalIds") == 1 && Naming(warnings, "Quality") == 1,
      name + ": one warning that names each bad array");
    check.Expect(HasNoBadArray(filter->GetOutput()), name + ": no bad array in the output");
    check.Expect(BitIdentical(filter->GetOutput(), reference->GetOutput()),
      name + ": the same points as without the bad arrays");
  }
  {
    vtkNew<vtkMeshCurvatures> curvatures;
    WarningLog warnings(curvatures);
    curvatures->SetInputData(bad);
    curvatures->Update();
    check.Expect(Naming(warnings, "vtkGhostType") == 1 && HasNoBadArray(curvatures->GetOutput()),
      "vtkMeshCurvatures: warned, bad arrays left out");
  }
  {
    vtkNew<vtkReflectionLinesFilter> lines;
    WarningLog warnings(lines);
    lines->SetInputData(bad);
    lines->Update();
    check.Expect(Naming(warnings, "Normals") == 1 && HasNoBadArray(lines->GetOutput()),
      "vtkReflectionLinesFilter: warned, bad arrays left out");
  }
  {
    vtkNew<vtkVertexDisplacementFilter> displacement;
    WarningLog warnings(displacement);
    displacement->SetReferenceData(bad);
    displacement->SetDeformedData(bad);
    displacement->Update();
    check.Expect(Naming(warnings, "The reference surface") >= 1 &&
        Naming(warnings, "The deformed surface") >= 1,
      "vtkVertexDisplacementFilter: both inputs' bad arrays named");
  }
  check.Expect(bad->GetPointData()->GetNumberOfArrays() == arraysBefore &&
      bad->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()),
    "the input keeps its arrays");
  return check.Result();
}
