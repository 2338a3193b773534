// A character line survives: two planes meeting at a 90-degree crease, with noise of 0.05 edge
// lengths. With erosion at 5 degrees the crease stays within the noise of the true crease and
// the planes are smoothed; with erosion off (180 degrees) the crease is rounded.
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cmath>

using namespace polysmooth_test;

namespace
{
// Distance from x to the roof z = -|x| (two half-planes meeting along the y axis).
double DistanceToRoof(const double* p)
{
  const double s = std::sqrt(0.5);
  double best = 1e300;
  for (double side : { 1.0, -1.0 })
  {
    // Half-plane z = -side * x, side * x >= 0; in-plane coordinate along (side, 0, -1)/sqrt 2.
    const double t = (side * p[0] - p[2]) * s;
    if (t >= 0.0)
    {
      best = std::min(best, std::abs(side * p[0] + p[2]) * s);
    }
    else
    {
      best = std::min(best, std::sqrt(p[0] * p[0] + p[2] * p[2]));
    }
  }
  return best;
}

struct Figures
{
  double CreaseMax;  // largest distance of a crease vertex to the true crease line
  double CreaseMean; // mean displacement of the crease vertices
  double PlaneRMS;   // RMS distance to the roof of vertices 3 or more edges off the crease
};

Figures Measure(vtkPolyData* mesh, vtkPolyData* before, double h)
{
  Figures f{ 0.0, 0.0, 0.0 };
  int crease = 0, plane = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3], x0[3];
    mesh->GetPoint(p, x);
    before->GetPoint(p, x0);
    if (std::abs(x0[1]) > 0.75) // away from the open ends
    {
      continue;
    }
    if (std::abs(x0[0]) < 0.5 * h)
    {
      f.CreaseMax = std::max(f.CreaseMax, std::sqrt(x[0] * x[0] + x[2] * x[2]));
      f.CreaseMean += std::sqrt((x[0] - x0[0]) * (x[0] - x0[0]) + (x[1] - x0[1]) * (x[1] - x0[1]) +
        (x[2] - x0[2]) * (x[2] - x0[2]));
      ++crease;
    }
    else if (std::abs(x0[0]) > 3.0 * h && std::abs(x0[0]) < 1.0 - 0.2)
    {
      const double d = DistanceToRoof(x);
      f.PlaneRMS += d * d;
      ++plane;
    }
  }
  f.CreaseMean /= crease;
  f.PlaneRMS = std::sqrt(f.PlaneRMS / plane);
  return f;
}
} // namespace

int TestPolynomialSmoothingCrease(int, char*[])
{
  Checker check("TestPolynomialSmoothingCrease");
  const double h = 0.05;
  const double sigma = 0.05 * h;
  auto roof =
    MakeHeightField(41, 41, h, [](double x, double) { return -std::abs(x); }, -1.0, -1.0);
  // Noise along each plane's normal (along z on the crease itself).
  auto noisy = AddNoise(roof, sigma, 11, [](const double* x) {
    const double s = std::sqrt(0.5);
    if (std::abs(x[0]) < 1e-9)
    {
      return std::array<double, 3>{ 0.0, 0.0, 1.0 };
    }
    return std::array<double, 3>{ x[0] > 0 ? s : -s, 0.0, s };
  });
  const Figures input = Measure(noisy, noisy, h);

  vtkNew<vtkPolynomialSmoothingFilter> eroded;
  eroded->SetInputData(noisy);
  eroded->Update();
  const Figures kept = Measure(eroded->GetOutput(), noisy, h);

  vtkNew<vtkPolynomialSmoothingFilter> rounded;
  rounded->SetInputData(noisy);
  rounded->SetErosionAngle(180.0);
  rounded->Update();
  const Figures lost = Measure(rounded->GetOutput(), noisy, h);

  auto line = [sigma](const char* name, const Figures& f) {
    return std::string(name) +
      Format(": crease max distance %.3g sigma, crease mean move %.3g sigma, planes RMS %.3g sigma",
        f.CreaseMax / sigma, f.CreaseMean / sigma, f.PlaneRMS / sigma);
  };
  check.Info(line("noisy", input));
  check.Info(line("erosion 5 degrees", kept));
  check.Info(line("erosion off", lost));

  check.Expect(kept.CreaseMax <= 3.0 * sigma,
    line("with erosion the crease must stay within the noise (3 sigma)", kept));
  check.Expect(kept.PlaneRMS < 0.6 * input.PlaneRMS,
    line("with erosion the planes must be smoothed", kept));
  check.Expect(lost.CreaseMean > 10.0 * sigma,
    line("without erosion the crease must be rounded (moves > 10 sigma)", lost));
  check.Expect(lost.CreaseMax > 10.0 * sigma,
    line("rounding must move the crease vertices far from the true crease", lost));
  return check.Result();
}
