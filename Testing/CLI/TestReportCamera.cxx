// The report's automatic camera (ChooseViewAxes): on an elongated box turned out of the
// coordinate axes, the view looks along its thinnest axis, up is its middle axis and its
// longest axis runs across the screen, the view's sign set by the axis (a closed surface faces
// no side); on the box without one of its large faces, the view looks onto the side the
// remaining surface faces; --view sets the direction. Exit 0 when every
// check holds, and "FAILED" on the first line that does not.
#include "CommandLine.h"
#include "Report.h"

#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
using Vector = std::array<double, 3>;

int Failures = 0;

void Expect(bool condition, const std::string& what)
{
  std::printf("%s: %s\n", condition ? "ok" : "FAILED", what.c_str());
  Failures += condition ? 0 : 1;
}

// A triangulated grid over the parallelogram origin + s u + t v (s, t in 0..1), its normal
// u x v.
void AddFace(vtkPoints* points, vtkCellArray* polys, const Vector& origin, const Vector& u,
  const Vector& v, int nu, int nv)
{
  const vtkIdType first = points->GetNumberOfPoints();
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i <= nu; ++i)
    {
      const double s = static_cast<double>(i) / nu, t = static_cast<double>(j) / nv;
      points->InsertNextPoint(origin[0] + s * u[0] + t * v[0], origin[1] + s * u[1] + t * v[1],
        origin[2] + s * u[2] + t * v[2]);
    }
  }
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const vtkIdType a = first + j * (nu + 1) + i;
      const vtkIdType quad[4] = { a, a + 1, a + nu + 2, a + nu + 1 };
      const vtkIdType t1[3] = { quad[0], quad[1], quad[2] };
      const vtkIdType t2[3] = { quad[0], quad[2], quad[3] };
      polys->InsertNextCell(3, t1);
      polys->InsertNextCell(3, t2);
    }
  }
}

Vector Scaled(const Vector& v, double s)
{
  return { { s * v[0], s * v[1], s * v[2] } };
}

Vector Sum(const Vector& a, const Vector& b)
{
  return { { a[0] + b[0], a[1] + b[1], a[2] + b[2] } };
}

// The surface of the box centre + [-1/2, 1/2] of length L along X, W along Y and T along Z, its
// faces outward; without its +Z face when @p open.
vtkNew<vtkPolyData> Box(const Vector& centre, const Vector& x, const Vector& y, const Vector& z,
  double length, double width, double thickness, bool open)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  const Vector X = Scaled(x, length), Y = Scaled(y, width), Z = Scaled(z, thickness);
  const Vector corner = Sum(centre, Scaled(Sum(Sum(X, Y), Z), -0.5));
  const int nx = 40, ny = 16, nz = 4;
  // -Z and +Z (normals -z and +z), -Y and +Y, -X and +X.
  AddFace(points, polys, corner, Y, X, ny, nx);
  if (!open)
  {
    AddFace(points, polys, Sum(corner, Z), X, Y, nx, ny);
  }
  AddFace(points, polys, corner, X, Z, nx, nz);
  AddFace(points, polys, Sum(corner, Y), Z, X, nz, nx);
  AddFace(points, polys, corner, Z, Y, nz, ny);
  AddFace(points, polys, Sum(corner, X), Y, Z, ny, nz);
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

double AbsCosine(const std::array<double, 3>& a, const Vector& b)
{
  return std::abs(vtkMath::Dot(a.data(), b.data())) /
    (vtkMath::Norm(a.data()) * vtkMath::Norm(b.data()));
}

}

int main()
{
  // A frame turned about all three coordinate axes.
  Vector x = { { 2.0, 1.0, 0.5 } }, y, z;
  vtkMath::Normalize(x.data());
  const Vector helper = { { -0.3, 1.0, 0.4 } };
  vtkMath::Cross(x.data(), helper.data(), z.data());
  vtkMath::Normalize(z.data());
  vtkMath::Cross(z.data(), x.data(), y.data());
  const Vector centre = { { 3.0, -2.0, 7.0 } };

  polysmooth_cli::Options options; // the automatic view
  {
    auto box = Box(centre, x, y, z, 10.0, 4.0, 1.0, false);
    const auto view = polysmooth_cli::ChooseViewAxes(box, options);
    Expect(AbsCosine(view.Direction, z) > 0.999, "closed box: the view is along the thinnest axis");
    Expect(AbsCosine(view.Up, y) > 0.999, "closed box: up is the middle axis");
    Expect(AbsCosine(view.Right, x) > 0.999, "closed box: the longest axis is across the screen");
    // A closed surface faces no side: the view is along the thinnest axis signed with its
    // largest component positive, from the eye into the scene reversed, the same every run.
    int largest = 0;
    for (int k = 1; k < 3; ++k)
    {
      largest = std::abs(z[k]) > std::abs(z[largest]) ? k : largest;
    }
    const Vector signedAxis = z[largest] > 0.0 ? z : Scaled(z, -1.0);
    Expect(vtkMath::Dot(view.Direction.data(), signedAxis.data()) < -0.999,
      "closed box: the view along the thinnest axis, signed as the axis, not by rounding");
    Vector right;
    vtkMath::Cross(view.Direction.data(), view.Up.data(), right.data());
    Expect(vtkMath::Dot(right.data(), view.Right.data()) > 0.999,
      "closed box: right is direction x up (a camera, not a mirror)");
  }
  {
    // Open on +Z: what is left faces -Z as a whole (its area vectors sum to -Z), so the viewer
    // stands on the -Z side and looks along +Z.
    auto open = Box(centre, x, y, z, 10.0, 4.0, 1.0, true);
    const auto view = polysmooth_cli::ChooseViewAxes(open, options);
    Expect(AbsCosine(view.Direction, z) > 0.999, "open box: the view is along the thinnest axis");
    Expect(vtkMath::Dot(view.Direction.data(), z.data()) > 0.0,
      "open box: the view looks onto the side the surface faces");
    Expect(AbsCosine(view.Up, y) > 0.999, "open box: up is the middle axis");
  }
  {
    auto box = Box(centre, x, y, z, 10.0, 4.0, 1.0, false);
    polysmooth_cli::Options given;
    given.HasView = true;
    given.View = { { x[0], x[1], x[2] } };
    const auto view = polysmooth_cli::ChooseViewAxes(box, given);
    Expect(vtkMath::Dot(view.Direction.data(), x.data()) > 0.999, "--view: along the direction");
    Expect(AbsCosine(view.Up, y) > 0.999, "--view: up is the middle axis");
  }
  std::printf("%s\n", Failures ? "camera checks FAILED" : "camera checks passed");
  return Failures ? 1 : 0;
}
