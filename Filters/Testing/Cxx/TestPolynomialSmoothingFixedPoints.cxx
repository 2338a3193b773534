// Equilibrium surfaces: a plane is a fixed point of every order; on a cubic height field order 3
// moves vertices by O(e^3) while orders 1 and 2 move them by O(e).
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cmath>

using namespace polysmooth_test;

namespace
{
double MaxMove(vtkPolynomialSmoothingFilter* filter, vtkPolyData* mesh)
{
  filter->SetInputData(mesh);
  filter->Update();
  return MaxPointDistance(mesh, filter->GetOutput());
}
} // namespace

int TestPolynomialSmoothingFixedPoints(int, char*[])
{
  Checker check("TestPolynomialSmoothingFixedPoints");

  // A tilted plane, with the paper's defaults (widths 6 down to 2, 10 iterations, 5 degrees).
  const double h = 0.1;
  auto plane = MakeHeightField(
    30, 30, h, [](double x, double y) { return 0.3 * x - 0.2 * y + 0.1; }, -1.5, -1.5);
  for (int order = 1; order <= 6; ++order)
  {
    for (int scheme = 0; scheme < 2; ++scheme)
    {
      vtkNew<vtkPolynomialSmoothingFilter> filter;
      filter->SetPolynomialOrder(order);
      filter->SetBoundarySmoothing(true);
      filter->SetUpdateScheme(scheme);
      const double move = MaxMove(filter, plane);
      check.Expect(move < 1e-10 * h,
        Format("plane, order %g, scheme %g: max move %.3g exceeds 1e-10 edges", order, scheme,
          move));
      check.Expect(filter->GetNumberOfUnmovedVertices() == 0,
        Format("plane, order %g: %g vertices unmoved", order,
          static_cast<double>(filter->GetNumberOfUnmovedVertices())));
    }
  }

  // z = e p(x, y), p cubic: halving e divides the largest move by ~8 for order 3, by ~2 below.
  auto cubic = [](double e) {
    return MakeHeightField(
      41, 41, 0.05,
      [e](double x, double y) {
        return e * (x * x * x - 2.0 * x * x * y + 0.5 * x * y * y + y * y * y + x * x - y * y);
      },
      -1.0, -1.0);
  };
  double moves[3][3];
  const double amplitudes[3] = { 0.025, 0.0125, 0.00625 };
  for (int order = 1; order <= 3; ++order)
  {
    for (int k = 0; k < 3; ++k)
    {
      vtkNew<vtkPolynomialSmoothingFilter> filter;
      filter->SetPolynomialOrder(order);
      filter->SetNumberOfIterations(1);
      filter->SetWidth(3);
      filter->SetErosionAngle(180.0);
      moves[order - 1][k] = MaxMove(filter, cubic(amplitudes[k]));
    }
    for (int k = 0; k + 1 < 3; ++k)
    {
      const double ratio = moves[order - 1][k] / moves[order - 1][k + 1];
      check.Info(Format("order %g: max move %.4g -> ratio %.4g when e halves", order,
        moves[order - 1][k], ratio));
      if (order == 3)
      {
        check.Expect(ratio > 6.5 && ratio < 9.0,
          Format("order 3 moves must scale like e^3: ratio %.4g (e = %g)", ratio, amplitudes[k]));
      }
      else
      {
        check.Expect(ratio > 1.8 && ratio < 2.2,
          Format("order %g moves must scale like e: ratio %.4g", order, ratio));
      }
    }
  }
  check.Expect(moves[2][0] < 0.05 * moves[1][0],
    Format("order 3 must move far less than order 2 on a cubic: %.3g vs %.3g", moves[2][0],
      moves[1][0]));
  return check.Result();
}
