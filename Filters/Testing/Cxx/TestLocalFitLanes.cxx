// The Jacobi update fits four vertices at a time (VertexFitter::FitFour: the first solves of
// the four run side by side, one SIMD lane a vertex). Its results must be those of the fit of
// one vertex alone (VertexFitter::Fit) to the last bit, for every order, for groups of one to
// four, and where a first solve fails and the fit falls back (erosion leaves too few points,
// the neighbourhood grows, the order is lowered). This test reaches into the module's private
// classes, as the benchmark does.
#include "PolySmoothTestUtilities.h"
#include "vtkPolySmoothLocalFit.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolySmoothTopology.h"
#include "vtkSyntheticPanelSource.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstring>
#include <string>
#include <vector>

using namespace polysmooth_test;

namespace
{
bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof(double)) == 0;
}

bool SameFit(const polysmooth::PolynomialFit& a, const polysmooth::PolynomialFit& b)
{
  if (a.Order != b.Order || a.NumberOfPoints != b.NumberOfPoints || !SameBits(a.Radius, b.Radius) ||
    !SameBits(a.RMSResidual, b.RMSResidual))
  {
    return false;
  }
  for (int k = 0; k < polysmooth::MaximumCoefficients; ++k)
  {
    if (!SameBits(a.Coefficients[k], b.Coefficients[k]))
    {
      return false;
    }
  }
  return true;
}
} // namespace

int TestLocalFitLanes(int, char*[])
{
  Checker check("TestLocalFitLanes");

  // A coarse noisy panel: its character line and strong noise make erosion empty some
  // neighbourhoods, so first solves fail and fits fall back.
  vtkNew<vtkSyntheticPanelSource> source;
  source->SetResolution(40, 30);
  source->SetNoiseLevel(0.3);
  source->Update();
  vtkPolyData* mesh = source->GetOutput();
  const std::vector<double> points = polysmooth::CopyPoints(mesh);
  polysmooth::MeshTopology topology;
  check.Expect(topology.Build(mesh, points.data()), "topology built");
  std::vector<double> faceNormals, vertexNormals, medianNormals;
  polysmooth::ComputeFaceNormals(topology, points.data(), faceNormals);
  polysmooth::ComputeVertexNormals(topology, points.data(), faceNormals.data(), vertexNormals);
  polysmooth::ComputeMedianNormals(
    topology, faceNormals.data(), vertexNormals.data(), medianNormals);
  const vtkIdType n = topology.GetNumberOfPoints();

  polysmooth::VertexFitter alone, grouped;
  alone.Initialize(n);
  grouped.Initialize(n);
  for (int order = 1; order <= 6; ++order)
  {
    for (double angle : { 180.0, 20.0, 5.0 })
    {
      const polysmooth::FitSettings settings{ order, order <= 3 ? 2 : 3, angle };
      std::vector<polysmooth::PolynomialFit> expected(n);
      std::vector<char> expectedFitted(n), expectedCovered(n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        polysmooth::LocalFrame frame;
        expectedFitted[i] = alone.Fit(topology, points.data(), vertexNormals.data(),
          medianNormals.data(), i, settings, frame, expected[i]);
        expectedCovered[i] = alone.CoveredComponent();
      }
      // Groups of 4, 3, 2, 1, 4, ... over the points in order, so that every lane position
      // and group size meets every kind of vertex.
      vtkIdType mismatches = 0, fitted = 0, refused = 0;
      int size = 4;
      for (vtkIdType begin = 0; begin < n; begin += size, size = size == 1 ? 4 : size - 1)
      {
        vtkIdType ids[4];
        const int count = static_cast<int>(std::min<vtkIdType>(size, n - begin));
        for (int l = 0; l < count; ++l)
        {
          ids[l] = begin + l;
        }
        polysmooth::PolynomialFit fits[4];
        bool ok[4], covered[4];
        grouped.FitFour(topology, points.data(), vertexNormals.data(), medianNormals.data(), ids,
          count, settings, fits, ok, covered);
        for (int l = 0; l < count; ++l)
        {
          const vtkIdType i = ids[l];
          const bool same = ok[l] == static_cast<bool>(expectedFitted[i]) &&
            covered[l] == static_cast<bool>(expectedCovered[i]) &&
            (!ok[l] || SameFit(fits[l], expected[i]));
          mismatches += same ? 0 : 1;
          fitted += ok[l] ? 1 : 0;
          refused += ok[l] ? 0 : 1;
        }
      }
      const std::string what = "order " + std::to_string(order) + ", erosion " +
        std::to_string(static_cast<int>(angle)) + " degrees";
      check.Expect(mismatches == 0,
        what + ": " + std::to_string(mismatches) + " vertices differ from the fit alone");
      // The fallbacks are exercised: without erosion every vertex is fitted, with it some are
      // refused after every fallback was tried.
      check.Expect(angle < 180.0 ? fitted > 0 && refused > 0 : refused == 0,
        what + ": fitted and refused vertices as expected");
      check.Info(what + ": " + std::to_string(fitted) + " fitted, " + std::to_string(refused) +
        " refused, all equal to the fit alone");
    }
  }
  return check.Result();
}
