// Noise removal with known answers: a noisy plane converges to its plane, and a noisy sphere
// keeps its radius where VTK's Laplacian and windowed-sinc filters, at no better smoothness,
// do not.
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmoothPolyDataFilter.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <cmath>

using namespace polysmooth_test;

namespace
{
// RMS height above z = 0 over the points at least @p margin from the border of [-1, 1]^2.
double RMSHeight(vtkPolyData* mesh, double margin)
{
  double sum = 0.0;
  int n = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    if (std::abs(x[0]) <= 1.0 - margin && std::abs(x[1]) <= 1.0 - margin)
    {
      sum += x[2] * x[2];
      ++n;
    }
  }
  return std::sqrt(sum / n);
}

struct RadiusFigures
{
  double Roughness; // standard deviation of the radius
  double Bias;      // mean radius - R
  double RMSError;  // RMS of radius - R
};

RadiusFigures Radii(vtkPolyData* mesh, double radius)
{
  double sum = 0.0, sum2 = 0.0, err2 = 0.0;
  const vtkIdType n = mesh->GetNumberOfPoints();
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    sum += r;
    sum2 += r * r;
    err2 += (r - radius) * (r - radius);
  }
  const double mean = sum / n;
  return { std::sqrt(std::max(0.0, sum2 / n - mean * mean)), mean - radius, std::sqrt(err2 / n) };
}
} // namespace

int TestPolynomialSmoothingNoise(int, char*[])
{
  Checker check("TestPolynomialSmoothingNoise");

  // Plane: 41 x 41 grid of edge h, noise 0.05 h along z (a good scanner).
  const double h = 0.05;
  auto plane = MakeHeightField(41, 41, h, [](double, double) { return 0.0; }, -1.0, -1.0);
  auto noisyPlane = AddNoise(plane, 0.05 * h, 3, [](const double*) {
    return std::array<double, 3>{ 0.0, 0.0, 1.0 };
  });
  const double before = RMSHeight(noisyPlane, 0.2);
  {
    vtkNew<vtkPolynomialSmoothingFilter> filter;
    filter->SetInputData(noisyPlane);
    filter->SetErosionAngle(20.0);
    filter->Update();
    const double after = RMSHeight(filter->GetOutput(), 0.2);
    check.Info(Format("plane, 20 degrees: RMS height %.4g h -> %.4g h", before / h, after / h));
    check.Expect(after < before / 5.0,
      Format("noisy plane: error must fall by a factor 5 or more: %.4g -> %.4g", before, after));
  }
  {
    // The paper's defaults: 5 degrees is close to the noise's own normal scatter, so erosion
    // keeps fewer neighbours, but the error still falls.
    vtkNew<vtkPolynomialSmoothingFilter> filter;
    filter->SetInputData(noisyPlane);
    filter->Update();
    const double after = RMSHeight(filter->GetOutput(), 0.2);
    check.Info(Format("plane, paper defaults: RMS height %.4g h -> %.4g h", before / h, after / h));
    check.Expect(after < before / 1.5,
      Format("noisy plane, paper defaults: %.4g -> %.4g (expected a factor 1.5)", before, after));
  }

  // Sphere: radius 1, 10242 points, radial noise 0.1 mean edge lengths.
  auto sphere = MakeSphere(1.0, 5);
  const double edge = MeanEdgeLength(sphere);
  auto noisySphere = AddNoise(sphere, 0.1 * edge, 5, [](const double* x) {
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    return std::array<double, 3>{ x[0] / r, x[1] / r, x[2] / r };
  });
  const RadiusFigures noisy = Radii(noisySphere, 1.0);

  vtkNew<vtkPolynomialSmoothingFilter> poly;
  poly->SetInputData(noisySphere);
  poly->SetErosionAngle(20.0);
  poly->Update();
  const RadiusFigures ours = Radii(poly->GetOutput(), 1.0);

  vtkNew<vtkSmoothPolyDataFilter> laplacian;
  laplacian->SetInputData(noisySphere);
  laplacian->SetNumberOfIterations(10);
  laplacian->SetRelaxationFactor(0.5);
  laplacian->Update();
  const RadiusFigures lap = Radii(laplacian->GetOutput(), 1.0);

  vtkNew<vtkWindowedSincPolyDataFilter> sinc;
  sinc->SetInputData(noisySphere);
  sinc->SetNumberOfIterations(20);
  sinc->SetPassBand(0.1);
  sinc->NormalizeCoordinatesOn();
  sinc->Update();
  const RadiusFigures ws = Radii(sinc->GetOutput(), 1.0);

  auto line = [edge](const char* name, const RadiusFigures& f) {
    return std::string(name) +
      Format(": roughness %.4g, bias %.4g, RMS radius error %.4g (edge lengths)",
        f.Roughness / edge, f.Bias / edge, f.RMSError / edge);
  };
  check.Info(line("noisy", noisy));
  check.Info(line("polynomial", ours));
  check.Info(line("laplacian", lap));
  check.Info(line("windowed sinc", ws));
  check.Expect(ours.Roughness < noisy.Roughness / 5.0, "the polynomial filter must smooth the sphere");
  check.Expect(ours.Roughness <= lap.Roughness && ours.Roughness <= ws.Roughness,
    "the comparison must be at no better smoothness for the VTK filters");
  check.Expect(ours.RMSError * 5.0 < lap.RMSError,
    line("radius error must be 5x below the Laplacian's", ours));
  check.Expect(ours.RMSError * 2.5 < ws.RMSError,
    line("radius error must be 2.5x below the windowed sinc's", ours));
  check.Expect(std::abs(ours.Bias) < 0.02 * edge, line("no shrinkage beyond 0.02 edges", ours));
  return check.Result();
}
