// The bundled sample (Data/panel_noisy.vtp) with the paper's settings: the iteration settles,
// the smoothed panel is closer to its clean twin than the noisy one, and the convergence table
// agrees with the output.
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkXMLPolyDataReader.h"

#include <cmath>

using namespace polysmooth_test;

namespace
{
vtkSmartPointer<vtkPolyData> Read(const std::string& name)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(POLYSMOOTH_SAMPLE_DIR) + "/" + name).c_str());
  reader->Update();
  return vtkSmartPointer<vtkPolyData>(reader->GetOutput());
}

double RMSDistance(vtkPolyData* a, vtkPolyData* b)
{
  double sum = 0.0;
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    sum += (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]);
  }
  return std::sqrt(sum / a->GetNumberOfPoints());
}
} // namespace

int TestPolynomialSmoothingSample(int, char*[])
{
  Checker check("TestPolynomialSmoothingSample");
  auto noisy = Read("panel_noisy.vtp");
  auto clean = Read("panel_clean.vtp");
  if (!check.Expect(noisy->GetNumberOfPoints() > 40000 &&
        noisy->GetNumberOfPoints() == clean->GetNumberOfPoints(),
        "the sample and its clean twin must be readable"))
  {
    return check.Result();
  }

  vtkNew<vtkPolynomialSmoothingFilter> filter;
  filter->SetInputData(noisy);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  vtkTable* table = filter->GetConvergenceTable();
  check.Expect(table->GetNumberOfRows() == 10 && filter->GetNumberOfIterationsRun() == 10,
    "ten iterations, one row each");

  auto column = [table](const char* name) {
    return vtkDataArray::SafeDownCast(table->GetColumnByName(name));
  };
  vtkDataArray* width = column("Width");
  vtkDataArray* meanMove = column("MeanMove");
  vtkDataArray* maxMove = column("MaxMove");
  vtkDataArray* meanDisp = column("MeanDisplacement");
  vtkDataArray* maxDisp = column("MaxDisplacement");
  if (!check.Expect(width && meanMove && maxMove && meanDisp && maxDisp, "table columns"))
  {
    return check.Result();
  }
  const int widths[10] = { 6, 6, 5, 5, 4, 4, 3, 3, 2, 2 };
  for (int k = 0; k < 10; ++k)
  {
    check.Expect(width->GetTuple1(k) == widths[k], Format("width of iteration %g", k + 1));
    check.Info(Format("iteration %g: mean move %.4g, max move %.4g", k + 1, meanMove->GetTuple1(k),
      maxMove->GetTuple1(k)));
  }

  // It settles: the mean move falls by a large factor and the largest move falls too; the mean
  // displacement from the input levels off.
  check.Expect(meanMove->GetTuple1(9) < 0.25 * meanMove->GetTuple1(0),
    Format("mean move must fall fourfold: %.4g -> %.4g", meanMove->GetTuple1(0),
      meanMove->GetTuple1(9)));
  double lateMax = 0.0;
  for (int k = 7; k < 10; ++k)
  {
    lateMax = std::max(lateMax, maxMove->GetTuple1(k));
  }
  check.Expect(lateMax < maxMove->GetTuple1(0),
    Format("the largest move of the last iterations (%.4g) must be below the first's (%.4g)",
      lateMax, maxMove->GetTuple1(0)));
  const double lastStep = meanDisp->GetTuple1(9) - meanDisp->GetTuple1(8);
  check.Expect(std::abs(lastStep) < 0.05 * meanDisp->GetTuple1(9),
    Format("mean displacement must level off: last step %.4g of %.4g", lastStep,
      meanDisp->GetTuple1(9)));

  // The table agrees with the output's Displacement array.
  vtkDataArray* displacement = out->GetPointData()->GetArray("Displacement");
  double sum = 0.0, worst = 0.0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double d[3];
    displacement->GetTuple(p, d);
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    sum += len;
    worst = std::max(worst, len);
  }
  check.Near(sum / out->GetNumberOfPoints(), meanDisp->GetTuple1(9), 1e-6,
    "MeanDisplacement of the last row");
  check.Near(worst, maxDisp->GetTuple1(9), 1e-6, "MaxDisplacement of the last row");
  check.Expect(out->GetPointData()->GetArray("FitResidual") &&
      out->GetPointData()->GetArray("NeighborhoodSize"),
    "FitResidual and NeighborhoodSize arrays");

  // Closer to the truth. The noise is along the normals, so compare distances to the clean twin.
  const double before = RMSDistance(noisy, clean);
  const double after = RMSDistance(out, clean);
  check.Info(Format("RMS distance to the clean panel: %.4g -> %.4g (%g vertices unmoved)", before,
    after, static_cast<double>(filter->GetNumberOfUnmovedVertices())));
  check.Expect(after < 0.75 * before,
    Format("smoothing must bring the panel closer to its clean twin: %.4g -> %.4g", before, after));
  return check.Result();
}
