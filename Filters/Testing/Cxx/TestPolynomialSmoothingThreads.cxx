// Results do not depend on the number of threads, and the input is never modified.
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTable.h"

#include <cstring>

using namespace polysmooth_test;

namespace
{
vtkSmartPointer<vtkPolyData> Smooth(vtkPolyData* input, int threads, int scheme,
  vtkSmartPointer<vtkTable>& table)
{
  vtkSMPTools::Initialize(threads);
  vtkNew<vtkPolynomialSmoothingFilter> filter;
  filter->SetInputData(input);
  filter->SetErosionAngle(30.0);
  filter->SetUpdateScheme(scheme);
  filter->Update();
  table = vtkSmartPointer<vtkTable>::New();
  table->DeepCopy(filter->GetConvergenceTable());
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(filter->GetOutput());
  return vtkSmartPointer<vtkPolyData>(copy.GetPointer());
}

bool SameArray(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfValues() != b->GetNumberOfValues())
  {
    return false;
  }
  for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
  {
    const double x = a->GetComponent(k / a->GetNumberOfComponents(), k % a->GetNumberOfComponents());
    const double y = b->GetComponent(k / b->GetNumberOfComponents(), k % b->GetNumberOfComponents());
    if (std::memcmp(&x, &y, sizeof(double)) != 0)
    {
      return false;
    }
  }
  return true;
}
} // namespace

int TestPolynomialSmoothingThreads(int, char*[])
{
  Checker check("TestPolynomialSmoothingThreads");
  vtkSMPTools::SetBackend("STDThread");
  check.Info(std::string("SMP backend: ") + vtkSMPTools::GetBackend());

  auto sphere = MakeSphere(1.0, 5);
  const double edge = MeanEdgeLength(sphere);
  auto noisy = AddNoise(sphere, 0.2 * edge, 17, [](const double* x) {
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    return std::array<double, 3>{ x[0] / r, x[1] / r, x[2] / r };
  });
  // Stale normals and an unrelated array, so that "unchanged" covers point data too.
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(noisy->GetNumberOfPoints());
  normals->Fill(0.0);
  noisy->GetPointData()->SetNormals(normals);
  vtkNew<vtkPolyData> pristine;
  pristine->DeepCopy(noisy);
  const vtkMTimeType mtime = noisy->GetMTime();

  for (int scheme : { vtkPolynomialSmoothingFilter::JACOBI,
         vtkPolynomialSmoothingFilter::GAUSS_SEIDEL })
  {
    vtkSmartPointer<vtkTable> table1, table2;
    auto one = Smooth(noisy, 1, scheme, table1);
    auto two = Smooth(noisy, 2, scheme, table2);
    check.Expect(one->GetNumberOfPoints() == noisy->GetNumberOfPoints(), "point count kept");
    check.Expect(SameArray(one->GetPoints()->GetData(), two->GetPoints()->GetData()),
      Format("scheme %g: points differ between 1 and 2 threads", scheme));
    for (const char* name : { "Displacement", "FitResidual", "NeighborhoodSize" })
    {
      check.Expect(SameArray(one->GetPointData()->GetArray(name), two->GetPointData()->GetArray(name)),
        std::string("array differs between 1 and 2 threads: ") + name);
    }
    for (vtkIdType c = 0; c < table1->GetNumberOfColumns(); ++c)
    {
      check.Expect(SameArray(vtkDataArray::SafeDownCast(table1->GetColumn(c)),
                     vtkDataArray::SafeDownCast(table2->GetColumn(c))),
        std::string("convergence column differs: ") + table1->GetColumnName(c));
    }
    check.Expect(MaxPointDistance(one, noisy) > 0.01 * edge, "the filter must move points");
    // The stale normals were recomputed, not passed through.
    vtkDataArray* out = one->GetPointData()->GetNormals();
    check.Expect(out && out != normals.GetPointer() && std::abs(out->GetComponent(0, 0)) +
          std::abs(out->GetComponent(0, 1)) + std::abs(out->GetComponent(0, 2)) > 0.5,
      "stale input normals must be recomputed");
  }

  check.Expect(noisy->GetMTime() == mtime, "the input's modification time changed");
  check.Expect(MaxPointDistance(noisy, pristine) == 0.0, "the input's points changed");
  check.Expect(SameArray(noisy->GetPointData()->GetNormals(), pristine->GetPointData()->GetNormals()),
    "the input's normals changed");
  check.Expect(noisy->GetPointData()->GetNumberOfArrays() == 1, "arrays were added to the input");
  vtkSMPTools::Initialize(0);
  return check.Result();
}
