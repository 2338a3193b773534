// The normals every PolySmooth filter starts from (vtkPolySmoothNormals). The vertex normals'
// angle weights come from a branch-free atan2 that runs four corners at a time; it must stay
// within 4 ulp of std::atan2 on every kind of corner, nearly flat and nearly folded ones
// included. The vertex normals must have the known directions of symmetric corners, and the
// one-pass vertex and median normals must be those of the two separate passes to the bit.
// This test reaches into the module's private functions, as the benchmark does.
#include "PolySmoothTestUtilities.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolySmoothTopology.h"
#include "vtkSyntheticPanelSource.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace polysmooth_test;

namespace
{
// Distance of a from b in units in the last place of b.
double Ulps(double a, double b)
{
  const double ulp = std::nextafter(b, std::numeric_limits<double>::infinity()) - b;
  return std::abs(a - b) / ulp;
}

void AddCorner(const double e1[3], const double e2[3], std::vector<double>& sines,
  std::vector<double>& cosines)
{
  const double c[3] = { e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
    e1[0] * e2[1] - e1[1] * e2[0] };
  sines.push_back(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]));
  cosines.push_back(e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]);
}
} // namespace

int TestNormals(int, char*[])
{
  Checker check("TestNormals");

  // Corner angles against std::atan2: random edge pairs, nearly parallel and nearly opposite
  // ones (angles near 0 and pi, where a formula through acos would lose digits), and lengths
  // from 1e-150 to 1e150. An odd count leaves a tail for the scalar path.
  {
    std::vector<double> sines, cosines;
    std::mt19937_64 random(20261212);
    std::normal_distribution<double> normal;
    for (int k = 0; k < 200001; ++k)
    {
      double e1[3] = { normal(random), normal(random), normal(random) };
      double e2[3] = { normal(random), normal(random), normal(random) };
      const double scale = std::pow(10.0, 300.0 * (k % 101) / 100.0 - 150.0);
      for (int c = 0; c < 3; ++c)
      {
        if (k % 5 == 1)
        {
          e2[c] = e1[c] + 1e-9 * e2[c]; // nearly flat: angle near 0
        }
        else if (k % 5 == 2)
        {
          e2[c] = -e1[c] + 1e-9 * e2[c]; // nearly folded: angle near pi
        }
        else if (k % 5 == 3 && c == 2)
        {
          e2[c] = -(e1[0] * e2[0] + e1[1] * e2[1]) / (e1[2] != 0.0 ? e1[2] : 1.0); // ~right
        }
        e1[c] *= scale;
      }
      AddCorner(e1, e2, sines, cosines);
    }
    // Exact cases: 0, pi/2, pi, and a zero sine with either cosine sign.
    const double exact[][2] = { { 0.0, 1.0 }, { 0.0, -1.0 }, { 1.0, 0.0 }, { 1.0, 1.0 },
      { 0.0, 0.0 }, { 3.0, -3.0 }, { 1e-300, -1.0 }, { 1.0, 1e-300 } };
    for (const auto& e : exact)
    {
      sines.push_back(e[0]);
      cosines.push_back(e[1]);
    }
    std::vector<double> angles(sines.size());
    polysmooth::ComputeCornerAngles(sines.data(), cosines.data(), sines.size(), angles.data());
    double worst = 0.0;
    size_t worstAt = 0;
    for (size_t k = 0; k < sines.size(); ++k)
    {
      const double u = Ulps(angles[k], std::atan2(sines[k], cosines[k]));
      if (!(u <= worst)) // NaN counts as the worst
      {
        worst = u;
        worstAt = k;
      }
    }
    check.Expect(worst <= 4.0,
      Format("corner angles within 4 ulp of std::atan2: worst %.3g ulp", worst) + " at sine " +
        std::to_string(sines[worstAt]) + ", cosine " + std::to_string(cosines[worstAt]));
    check.Info(Format("corner angles: worst %.3g ulp over %.0f corners", worst,
      static_cast<double>(sines.size())));
    const size_t e = sines.size() - sizeof(exact) / sizeof(exact[0]);
    check.Expect(angles[e] == 0.0 && angles[e + 4] == 0.0, "angle 0 exactly");
    check.Near(angles[e + 1], M_PI, 4e-16, "angle pi");
    check.Near(angles[e + 2], M_PI / 2.0, 2e-16, "angle pi/2");
    check.Near(angles[e + 3], M_PI / 4.0, 2e-16, "angle pi/4");
    check.Near(angles[e + 5], 3.0 * M_PI / 4.0, 4e-16, "angle 3 pi/4");
  }

  // Known vertex normals: the apex of a square pyramid (four equal corners: the axis), a cube
  // corner (three right angles: the diagonal), and a corner of two faces with corner angles
  // pi/2 and acos(1/sqrt(3)), whose normal is (pi/2 n1 + acos(1/sqrt(3)) n2) normalised
  // (paper eq. 8).
  {
    vtkNew<vtkPoints> points;
    const double xyz[][3] = { { 0, 0, 2 }, { 1, 0, 0 }, { 0, 1, 0 }, { -1, 0, 0 }, { 0, -1, 0 },
      { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 10, 0, 0 }, { 10, 1, 0 },
      { 10, 0, 1 }, { 11, 1, 1 } };
    for (const auto& p : xyz)
    {
      points->InsertNextPoint(p);
    }
    vtkNew<vtkCellArray> polys;
    const vtkIdType faces[][3] = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 1 },
      { 5, 7, 6 }, { 5, 8, 7 }, { 5, 6, 8 }, { 9, 10, 11 }, { 9, 12, 10 } };
    for (const auto& f : faces)
    {
      polys->InsertNextCell(3, f);
    }
    vtkSmartPointer<vtkPolyData> mesh = MakePolyData(points, polys);
    const std::vector<double> x = polysmooth::CopyPoints(mesh);
    polysmooth::MeshTopology topology;
    check.Expect(topology.Build(mesh, x.data()), "corner mesh topology built");
    std::vector<double> faceNormals, vertexNormals;
    polysmooth::ComputeFaceNormals(topology, x.data(), faceNormals);
    polysmooth::ComputeVertexNormals(topology, x.data(), faceNormals.data(), vertexNormals);
    const double* apex = vertexNormals.data();
    check.Near(apex[0], 0.0, 1e-15, "pyramid apex normal x");
    check.Near(apex[1], 0.0, 1e-15, "pyramid apex normal y");
    check.Near(apex[2], 1.0, 1e-15, "pyramid apex normal z");
    const double* corner = vertexNormals.data() + 15;
    for (int c = 0; c < 3; ++c)
    {
      check.Near(corner[c], -1.0 / std::sqrt(3.0), 1e-15, "cube corner normal (inwards here)");
    }
    // Face (9, 10, 11): edges (0, 1, 0) and (0, 0, 1) at point 9, a right angle; face
    // (9, 12, 10): edges (1, 1, 1) and (0, 1, 0), the angle acos(1/sqrt(3)).
    const double* n1 = faceNormals.data() + 3 * 7;
    const double* n2 = faceNormals.data() + 3 * 8;
    const double a[3] = { 1, 1, 1 }, b[3] = { 0, 1, 0 };
    const double t2 = std::acos((a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / std::sqrt(3.0));
    double expected[3];
    for (int c = 0; c < 3; ++c)
    {
      expected[c] = M_PI / 2.0 * n1[c] + t2 * n2[c];
    }
    const double len = std::sqrt(
      expected[0] * expected[0] + expected[1] * expected[1] + expected[2] * expected[2]);
    for (int c = 0; c < 3; ++c)
    {
      check.Near(vertexNormals[27 + c], expected[c] / len, 1e-14, "two-face corner normal");
    }
  }

  // One pass (vertex and median normals together) against two, to the bit, on a noisy panel
  // (many median choices are close calls there).
  {
    vtkNew<vtkSyntheticPanelSource> source;
    source->SetResolution(60, 40);
    source->SetNoiseLevel(0.3);
    source->Update();
    vtkPolyData* mesh = source->GetOutput();
    const std::vector<double> x = polysmooth::CopyPoints(mesh);
    polysmooth::MeshTopology topology;
    check.Expect(topology.Build(mesh, x.data()), "panel topology built");
    std::vector<double> faceNormals, vertexNormals, medianNormals;
    polysmooth::ComputeFaceNormals(topology, x.data(), faceNormals);
    polysmooth::ComputeVertexNormals(topology, x.data(), faceNormals.data(), vertexNormals);
    polysmooth::ComputeMedianNormals(
      topology, faceNormals.data(), vertexNormals.data(), medianNormals);
    std::vector<double> faceNormals1(faceNormals.size(), -1.0);
    std::vector<double> vertexNormals1(vertexNormals.size(), -1.0);
    std::vector<double> medianNormals1(medianNormals.size(), -1.0);
    check.Expect(polysmooth::ComputeFaceNormals(topology, x.data(), faceNormals1.data()) == 0,
      "no degenerate face on the panel");
    polysmooth::ComputeVertexNormals(
      topology, x.data(), faceNormals1.data(), vertexNormals1.data(), medianNormals1.data());
    check.Expect(std::memcmp(faceNormals.data(), faceNormals1.data(),
                   faceNormals.size() * sizeof(double)) == 0,
      "face normals into an array equal those into a vector");
    check.Expect(std::memcmp(vertexNormals.data(), vertexNormals1.data(),
                   vertexNormals.size() * sizeof(double)) == 0,
      "vertex normals of the one pass equal the separate pass");
    check.Expect(std::memcmp(medianNormals.data(), medianNormals1.data(),
                   medianNormals.size() * sizeof(double)) == 0,
      "median normals of the one pass equal the separate pass");
  }
  return check.Result();
}
