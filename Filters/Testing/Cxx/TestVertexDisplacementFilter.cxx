// vtkVertexDisplacementFilter against answers known in closed form: a rigid translation of a
// cube (exact normals), a sphere offset along its normals (bounds from the chord sagitta), a
// box scaled about its centre (exact distances to faces, edges and corners), the volume of a
// scaled polyhedron, bad inputs, a smoothing run checked by a direct loop, and the same results
// on one thread and on two.
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkVertexDisplacementFilter.h"

#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTestErrorObserver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace polysmooth_test;

namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

/// Closed surface of the cube [-half, half]^3, a k x k grid of triangulated squares a face,
/// vertices shared between faces, outward oriented.
vtkSmartPointer<vtkPolyData> MakeCube(int k, double half)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::map<std::array<int, 3>, vtkIdType> ids;
  auto id = [&](const std::array<int, 3>& g) {
    auto it = ids.find(g);
    if (it != ids.end())
    {
      return it->second;
    }
    const vtkIdType p = points->InsertNextPoint(
      -half + 2.0 * half * g[0] / k, -half + 2.0 * half * g[1] / k, -half + 2.0 * half * g[2] / k);
    ids[g] = p;
    return p;
  };
  vtkNew<vtkCellArray> polys;
  for (int a = 0; a < 3; ++a)
  {
    const int u = (a + 1) % 3, v = (a + 2) % 3; // e_u x e_v = e_a
    for (int side : { 0, k })
    {
      for (int i = 0; i < k; ++i)
      {
        for (int j = 0; j < k; ++j)
        {
          std::array<std::array<int, 3>, 4> g;
          const int du[4] = { 0, 1, 1, 0 }, dv[4] = { 0, 0, 1, 1 };
          for (int c = 0; c < 4; ++c)
          {
            g[c][a] = side;
            g[c][u] = i + du[c];
            g[c][v] = j + dv[c];
          }
          vtkIdType q[4] = { id(g[0]), id(g[1]), id(g[2]), id(g[3]) };
          if (side == 0)
          {
            std::swap(q[1], q[3]);
          }
          if ((i + j) % 2 == 0)
          {
            const vtkIdType t1[3] = { q[0], q[1], q[2] }, t2[3] = { q[0], q[2], q[3] };
            polys->InsertNextCell(3, t1);
            polys->InsertNextCell(3, t2);
          }
          else
          {
            const vtkIdType t1[3] = { q[0], q[1], q[3] }, t2[3] = { q[1], q[2], q[3] };
            polys->InsertNextCell(3, t1);
            polys->InsertNextCell(3, t2);
          }
        }
      }
    }
  }
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return mesh;
}

/// Angle-weighted vertex normal of the cube at a surface point: each face through the point
/// contributes its total angle there (2 pi inside, pi on an edge, pi/2 at a corner) whatever
/// the triangulation, so the normal is the normalized sum of the normals of those faces.
std::array<double, 3> CubeNormal(const double* x, double half)
{
  std::array<double, 3> n = { 0.0, 0.0, 0.0 };
  double length2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    if (std::abs(std::abs(x[a]) - half) <= 1e-12 * half)
    {
      n[a] = x[a] > 0.0 ? 1.0 : -1.0;
      length2 += 1.0;
    }
  }
  for (double& c : n)
  {
    c /= std::sqrt(length2);
  }
  return n;
}

/// Deep copy of @p mesh with every point mapped by @p f.
vtkSmartPointer<vtkPolyData> Mapped(
  vtkPolyData* mesh, const std::function<std::array<double, 3>(const double*)>& f)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  for (vtkIdType p = 0; p < copy->GetNumberOfPoints(); ++p)
  {
    double x[3];
    copy->GetPoint(p, x);
    const std::array<double, 3> y = f(x);
    copy->GetPoints()->SetPoint(p, y.data());
  }
  return copy;
}

/// Runs the filter; @p observer (optional) catches its errors and warnings.
vtkSmartPointer<vtkVertexDisplacementFilter> Run(vtkPolyData* reference, vtkPolyData* deformed,
  int mode, vtkTest::ErrorObserver* observer = nullptr)
{
  auto filter = vtkSmartPointer<vtkVertexDisplacementFilter>::New();
  if (observer)
  {
    filter->AddObserver(vtkCommand::ErrorEvent, observer);
    filter->AddObserver(vtkCommand::WarningEvent, observer);
  }
  if (reference)
  {
    filter->SetReferenceData(reference);
  }
  if (deformed)
  {
    filter->SetDeformedData(deformed);
  }
  filter->SetMode(mode);
  filter->Update();
  return filter;
}

double FieldValue(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() == 1 ? array->GetTuple1(0) : NaN;
}

bool HasField(vtkPolyData* mesh, const char* name)
{
  return mesh->GetFieldData()->GetArray(name) != nullptr;
}

double Norm(const double* v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/// The four statistics in the field data agree with the getters, and with @p expected.
void CheckStatistics(Checker& check, vtkVertexDisplacementFilter* filter, const double expected[4],
  double tolerance, const std::string& what)
{
  vtkPolyData* out = filter->GetOutput();
  const char* names[4] = { "MeanDisplacement", "RMSDisplacement", "MaxDisplacement",
    "P95Displacement" };
  const double got[4] = { filter->GetMeanDisplacement(), filter->GetRMSDisplacement(),
    filter->GetMaxDisplacement(), filter->GetP95Displacement() };
  for (int k = 0; k < 4; ++k)
  {
    check.Near(got[k], expected[k], tolerance, what + ": " + names[k]);
    check.Expect(FieldValue(out, names[k]) == got[k], what + ": field data " + names[k]);
  }
}

// Largest sagitta R - sqrt(R^2 - r^2) over the faces of a mesh with its vertices on the sphere
// of radius R about the origin, r the circumradius of the face: the surface lies between the
// radii R - sagitta and R.
double MaxSagitta(vtkPolyData* sphere, double radius)
{
  double worst = 0.0;
  vtkIdType n;
  const vtkIdType* ids;
  vtkCellArray* polys = sphere->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    double a[3], b[3], c[3];
    sphere->GetPoint(ids[0], a);
    sphere->GetPoint(ids[1], b);
    sphere->GetPoint(ids[2], c);
    const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double bc[3] = { c[0] - b[0], c[1] - b[1], c[2] - b[2] };
    const double cross[3] = { ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2],
      ab[0] * ac[1] - ab[1] * ac[0] };
    const double circumradius = Norm(ab) * Norm(ac) * Norm(bc) / (2.0 * Norm(cross));
    worst = std::max(worst, radius - std::sqrt(radius * radius - circumradius * circumradius));
  }
  return worst;
}

// Every displacement equals the translation, NormalDisplacement = t . n with the exact cube
// normals (faces, edges, corners), all statistics |t|, no volume change.
void TestTranslation(Checker& check)
{
  const double half = 1.0;
  vtkSmartPointer<vtkPolyData> reference = MakeCube(4, half);
  const double t[3] = { 0.3, -0.2, 0.15 };
  vtkSmartPointer<vtkPolyData> deformed = Mapped(reference, [&](const double* x) {
    return std::array<double, 3>{ x[0] + t[0], x[1] + t[1], x[2] + t[2] };
  });
  auto filter = Run(reference, deformed, vtkVertexDisplacementFilter::SAME_TOPOLOGY);
  vtkPolyData* out = filter->GetOutput();
  vtkDataArray* displacement = out->GetPointData()->GetArray("Displacement");
  vtkDataArray* magnitude = out->GetPointData()->GetArray("DisplacementMagnitude");
  vtkDataArray* normal = out->GetPointData()->GetArray("NormalDisplacement");
  if (!check.Expect(
        displacement && magnitude && normal && !out->GetPointData()->GetArray("SignedDistance"),
        "translation: SameTopology arrays present, SignedDistance absent"))
  {
    return;
  }
  check.Expect(out->GetNumberOfPoints() == deformed->GetNumberOfPoints() &&
      out->GetNumberOfCells() == deformed->GetNumberOfCells(),
    "translation: output has the deformed mesh's points and cells");
  check.Expect(
    MaxPointDistance(out, deformed) == 0.0, "translation: output points are the deformed");
  const double length = Norm(t);
  double worstD = 0.0, worstN = 0.0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double x[3], d[3];
    reference->GetPoint(p, x);
    displacement->GetTuple(p, d);
    worstD =
      std::max(worstD, std::abs(d[0] - t[0]) + std::abs(d[1] - t[1]) + std::abs(d[2] - t[2]));
    worstD = std::max(worstD, std::abs(magnitude->GetTuple1(p) - length));
    const std::array<double, 3> n = CubeNormal(x, half);
    worstN =
      std::max(worstN, std::abs(normal->GetTuple1(p) - (t[0] * n[0] + t[1] * n[1] + t[2] * n[2])));
  }
  check.Near(worstD, 0.0, 1e-14, "translation: max |Displacement - t|");
  check.Near(worstN, 0.0, 1e-14, "translation: max |NormalDisplacement - t . n|");
  const double expected[4] = { length, length, length, length };
  CheckStatistics(check, filter, expected, 1e-14, "translation");
  check.Expect(filter->GetNumberOfMeasuredPoints() == out->GetNumberOfPoints(),
    "translation: every point measured");
  check.Near(
    filter->GetReferenceVolume(), 8.0 * half * half * half, 1e-12, "translation: cube volume");
  check.Near(FieldValue(out, "VolumeChangePercent"), 0.0, 1e-12, "translation: no volume change");
  check.Info(Format("translation: max errors %.3g (displacement), %.3g (normal)", worstD, worstN));
}

// Sphere of radius R against radius R + d: NormalDisplacement = d cos(alpha) with alpha the
// angle between the vertex normal and the radius; SignedDistance (other tessellation) is in
// [d, d + s] with s the largest chord sagitta of the reference, for d > 0 and d < 0.
void TestSphereOffset(Checker& check)
{
  const double radius = 1.0;
  vtkSmartPointer<vtkPolyData> reference = MakeSphere(radius, 4);
  const double sagitta = MaxSagitta(reference, radius);
  check.Info(Format(
    "sphere: level 4, mean edge %.4g, largest sagitta %.3g", MeanEdgeLength(reference), sagitta));
  for (double d : { 0.02, -0.02 })
  {
    const std::string tag = Format("sphere d = %+.3g", d);
    vtkSmartPointer<vtkPolyData> same = MakeSphere(radius + d, 4);
    auto filter = Run(reference, same, vtkVertexDisplacementFilter::SAME_TOPOLOGY);
    vtkPolyData* out = filter->GetOutput();
    vtkDataArray* normal = out->GetPointData()->GetArray("NormalDisplacement");
    vtkDataArray* magnitude = out->GetPointData()->GetArray("DisplacementMagnitude");
    if (!check.Expect(normal && magnitude, tag + ": arrays present"))
    {
      continue;
    }
    double worstN = 0.0, worstM = 0.0;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      worstN = std::max(worstN, std::abs(normal->GetTuple1(p) - d));
      worstM = std::max(worstM, std::abs(magnitude->GetTuple1(p) - std::abs(d)));
    }
    // 1e-4 |d| allows vertex normals 0.8 degrees off the radius; one face normal instead of the
    // angle-weighted mean is several degrees off.
    check.Near(worstN, 0.0, 1e-4 * std::abs(d), tag + ": max |NormalDisplacement - d|");
    check.Near(worstM, 0.0, 1e-14, tag + ": max |DisplacementMagnitude - |d||");
    const double expected[4] = { std::abs(d), std::abs(d), std::abs(d), std::abs(d) };
    CheckStatistics(check, filter, expected, 1e-14, tag);
    check.Info(tag + Format(": max |NormalDisplacement - d| / |d| = %.3g", worstN / std::abs(d)));

    vtkSmartPointer<vtkPolyData> finer = MakeSphere(radius + d, 5);
    auto closest = Run(reference, finer, vtkVertexDisplacementFilter::CLOSEST_POINT);
    out = closest->GetOutput();
    vtkDataArray* distance = out->GetPointData()->GetArray("SignedDistance");
    vtkDataArray* displacement = out->GetPointData()->GetArray("Displacement");
    magnitude = out->GetPointData()->GetArray("DisplacementMagnitude");
    if (!check.Expect(distance && displacement && magnitude &&
            !out->GetPointData()->GetArray("NormalDisplacement"),
          tag + ": ClosestPoint arrays present, NormalDisplacement absent"))
    {
      continue;
    }
    double low = 1e300, high = -1e300, worstV = 0.0;
    vtkIdType wrongSign = 0;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      const double s = distance->GetTuple1(p);
      low = std::min(low, s - d);
      high = std::max(high, s - d);
      wrongSign += (s > 0.0) != (d > 0.0);
      // x - c is the displacement: the closest point x - (x - c) lies on the reference surface,
      // between the radii R - sagitta and R.
      double x[3], v[3];
      out->GetPoint(p, x);
      displacement->GetTuple(p, v);
      const double c[3] = { x[0] - v[0], x[1] - v[1], x[2] - v[2] };
      worstV = std::max(worstV,
        std::abs(Norm(v) - std::abs(s)) + std::max(0.0, Norm(c) - radius) +
          std::max(0.0, radius - sagitta - Norm(c)));
    }
    check.Expect(wrongSign == 0, tag + Format(": %g points with the wrong sign", wrongSign));
    check.Expect(low >= -1e-12, tag + Format(": min SignedDistance - d = %.3g < 0", low));
    check.Expect(high <= sagitta + 1e-12,
      tag + Format(": max SignedDistance - d = %.3g > sagitta %.3g", high, sagitta));
    check.Near(worstV, 0.0, 1e-12,
      tag + ": closest points on the reference, |Displacement| = |SignedDistance|");
    check.Near(closest->GetMaxDisplacement(), std::abs(d) + (d > 0 ? high : -low), 1e-12,
      tag + ": MaxDisplacement = max |SignedDistance|");
    check.Info(tag + Format(": SignedDistance - d in [%.3g, %.3g]", low, high));
  }
}

// A box scaled about its centre, other tessellation: outside, the distance to the box is
// |x - clamp(x)| (to a face, an edge or a corner); inside it is -(half - max |x_i|).
void TestBoxClosestPoint(Checker& check)
{
  const double half = 1.0;
  vtkSmartPointer<vtkPolyData> reference = MakeCube(4, half);
  for (double scale : { 1.1, 0.9 })
  {
    const std::string tag = Format("box scaled %.2g", scale);
    vtkSmartPointer<vtkPolyData> deformed = MakeCube(5, half * scale);
    auto filter = Run(reference, deformed, vtkVertexDisplacementFilter::CLOSEST_POINT);
    vtkPolyData* out = filter->GetOutput();
    vtkDataArray* distance = out->GetPointData()->GetArray("SignedDistance");
    if (!check.Expect(distance != nullptr, tag + ": SignedDistance present"))
    {
      continue;
    }
    double worst = 0.0;
    std::vector<double> expected;
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      double x[3];
      out->GetPoint(p, x);
      double exact;
      if (scale > 1.0)
      {
        const double e[3] = { x[0] - std::max(-half, std::min(half, x[0])),
          x[1] - std::max(-half, std::min(half, x[1])),
          x[2] - std::max(-half, std::min(half, x[2])) };
        exact = Norm(e);
      }
      else
      {
        exact = -(half - std::max({ std::abs(x[0]), std::abs(x[1]), std::abs(x[2]) }));
      }
      expected.push_back(std::abs(exact));
      worst = std::max(worst, std::abs(distance->GetTuple1(p) - exact));
    }
    check.Near(worst, 0.0, 1e-12, tag + ": max |SignedDistance - exact|");
    const double largest = *std::max_element(expected.begin(), expected.end());
    check.Near(filter->GetMaxDisplacement(), largest, 1e-12, tag + ": MaxDisplacement");
    check.Near(filter->GetVolumeChangePercent(), 100.0 * (scale * scale * scale - 1.0), 1e-9,
      tag + ": VolumeChangePercent");
  }
}

// Probes off the sharp vertices and edges of a regular tetrahedron, in directions of their
// normal cones where a face normal alone would give the wrong sign (a n1 + b n2 . n1 < 0 for
// b > 3a, since n1 . n2 = -1/3): the closest point is the vertex or the edge point, the signed
// distance +t; the centre is at -inradius.
void TestSharpCorners(Checker& check)
{
  const double v[4][3] = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& x : v)
  {
    points->InsertNextPoint(x);
  }
  vtkNew<vtkCellArray> polys;
  std::vector<std::array<double, 3>> normals; // outward unit normal of face f (opposite vertex f)
  for (int f = 0; f < 4; ++f)
  {
    vtkIdType ids[3];
    for (int k = 0, j = 0; k < 4; ++k)
    {
      if (k != f)
      {
        ids[j++] = k;
      }
    }
    const double* a = v[ids[0]];
    const double* b = v[ids[1]];
    const double* c = v[ids[2]];
    std::array<double, 3> n = { (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]),
      (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]),
      (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) };
    if (n[0] * a[0] + n[1] * a[1] + n[2] * a[2] < 0.0) // centroid at the origin
    {
      std::swap(ids[1], ids[2]);
      n = { -n[0], -n[1], -n[2] };
    }
    const double length = Norm(n.data());
    normals.push_back({ n[0] / length, n[1] / length, n[2] / length });
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> tetrahedron;
  tetrahedron->SetPoints(points);
  tetrahedron->SetPolys(polys);

  const double t = 0.2;
  vtkNew<vtkPoints> probes;
  probes->SetDataTypeToDouble();
  auto addProbe = [&](const double* base, const std::vector<std::pair<int, double>>& weights) {
    double dir[3] = { 0.0, 0.0, 0.0 };
    for (const auto& w : weights)
    {
      for (int k = 0; k < 3; ++k)
      {
        dir[k] += w.second * normals[w.first][k];
      }
    }
    const double length = Norm(dir);
    probes->InsertNextPoint(
      base[0] + t * dir[0] / length, base[1] + t * dir[1] / length, base[2] + t * dir[2] / length);
  };
  for (int p = 0; p < 4; ++p)
  {
    std::vector<int> faces; // the faces through vertex p: all but face p
    for (int f = 0; f < 4; ++f)
    {
      if (f != p)
      {
        faces.push_back(f);
      }
    }
    for (int lean = 0; lean < 3; ++lean)
    {
      std::vector<std::pair<int, double>> w;
      for (int k = 0; k < 3; ++k)
      {
        w.emplace_back(faces[k], k == lean ? 0.1 : 1.0);
      }
      addProbe(v[p], w);
    }
    for (int q = p + 1; q < 4; ++q)
    {
      // Edge pq lies on the two faces other than p and q.
      std::vector<int> edgeFaces;
      for (int f = 0; f < 4; ++f)
      {
        if (f != p && f != q)
        {
          edgeFaces.push_back(f);
        }
      }
      const double middle[3] = { 0.5 * (v[p][0] + v[q][0]), 0.5 * (v[p][1] + v[q][1]),
        0.5 * (v[p][2] + v[q][2]) };
      addProbe(middle, { { edgeFaces[0], 0.1 }, { edgeFaces[1], 1.0 } });
      addProbe(middle, { { edgeFaces[0], 1.0 }, { edgeFaces[1], 0.1 } });
    }
  }
  const vtkIdType numProbes = probes->GetNumberOfPoints();
  probes->InsertNextPoint(0.0, 0.0, 0.0);
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(probes);

  auto filter = Run(tetrahedron, cloud, vtkVertexDisplacementFilter::CLOSEST_POINT);
  vtkDataArray* distance = filter->GetOutput()->GetPointData()->GetArray("SignedDistance");
  if (!check.Expect(distance != nullptr, "tetrahedron: SignedDistance present"))
  {
    return;
  }
  double worst = 0.0;
  for (vtkIdType p = 0; p < numProbes; ++p)
  {
    worst = std::max(worst, std::abs(distance->GetTuple1(p) - t));
  }
  check.Near(worst, 0.0, 1e-12, "tetrahedron: max |SignedDistance - t| off vertices and edges");
  check.Near(distance->GetTuple1(numProbes), -1.0 / std::sqrt(3.0), 1e-12,
    "tetrahedron: SignedDistance of the centre = -inradius");
}

// A polyhedron scaled by s about the origin encloses s^3 its volume: 1.01 gives 3.0301 %.
// An open surface has no volume: the field is absent, the getters NaN.
void TestVolume(Checker& check)
{
  const double radius = 2.0;
  vtkSmartPointer<vtkPolyData> reference = MakeSphere(radius, 4);
  vtkSmartPointer<vtkPolyData> scaled = MakeSphere(1.01 * radius, 4);
  auto filter = Run(reference, scaled, vtkVertexDisplacementFilter::SAME_TOPOLOGY);
  vtkPolyData* out = filter->GetOutput();
  check.Near(FieldValue(out, "VolumeChangePercent"), 3.0301, 1e-9, "volume: sphere scaled by 1.01");
  check.Expect(filter->GetVolumeChangePercent() == FieldValue(out, "VolumeChangePercent"),
    "volume: getter equals field data");
  // The polyhedron lies between the balls of radii R - sagitta and R.
  const double ball = 4.0 / 3.0 * vtkMath::Pi() * radius * radius * radius;
  const double inner = radius - MaxSagitta(reference, radius);
  const double volume = filter->GetReferenceVolume();
  check.Expect(volume < ball && volume > ball * std::pow(inner / radius, 3),
    Format("volume: %.8g between the inscribed %.8g and the circumscribed ball %.8g", volume,
      ball * std::pow(inner / radius, 3), ball));
  // Inward-facing copies: negative volumes, the same relative change, and the sign of the
  // distance follows the normals (outside is now the negative side).
  auto reversed = [](vtkPolyData* mesh) {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(mesh);
    for (vtkIdType c = 0; c < copy->GetNumberOfCells(); ++c)
    {
      copy->ReverseCell(c);
    }
    return copy;
  };
  auto inward =
    Run(reversed(reference), reversed(scaled), vtkVertexDisplacementFilter::SAME_TOPOLOGY);
  check.Near(
    inward->GetReferenceVolume(), -volume, 1e-12 * volume, "volume: inward reference volume");
  check.Near(inward->GetVolumeChangePercent(), 3.0301, 1e-9, "volume: inward, scaled by 1.01");
  auto inwardClosest = Run(
    reversed(reference), MakeSphere(1.01 * radius, 5), vtkVertexDisplacementFilter::CLOSEST_POINT);
  vtkDataArray* signedDistance =
    inwardClosest->GetOutput()->GetPointData()->GetArray("SignedDistance");
  check.Expect(signedDistance && signedDistance->GetRange()[1] < 0.0,
    "volume: outside an inward-facing reference the signed distance is negative");

  auto same = Run(reference, reference, vtkVertexDisplacementFilter::CLOSEST_POINT);
  check.Near(same->GetVolumeChangePercent(), 0.0, 1e-12, "volume: ClosestPoint against itself");
  check.Near(
    same->GetMaxDisplacement(), 0.0, 1e-12, "volume: ClosestPoint against itself, distance");

  // Open: the last triangle removed from both.
  auto open = [](vtkPolyData* mesh) {
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(mesh);
    vtkNew<vtkCellArray> polys;
    vtkIdType n;
    const vtkIdType* ids;
    vtkCellArray* source = mesh->GetPolys();
    const vtkIdType last = source->GetNumberOfCells() - 1;
    vtkIdType cell = 0;
    for (source->InitTraversal(); source->GetNextCell(n, ids); ++cell)
    {
      if (cell != last)
      {
        polys->InsertNextCell(n, ids);
      }
    }
    copy->SetPolys(polys);
    return copy;
  };
  vtkSmartPointer<vtkPolyData> openReference = open(reference);
  for (int mode :
    { vtkVertexDisplacementFilter::SAME_TOPOLOGY, vtkVertexDisplacementFilter::CLOSEST_POINT })
  {
    auto holed = Run(openReference, open(scaled), mode);
    check.Expect(!HasField(holed->GetOutput(), "VolumeChangePercent"),
      "volume: open surfaces give no VolumeChangePercent field");
    check.Expect(std::isnan(holed->GetVolumeChangePercent()) &&
        std::isnan(holed->GetReferenceVolume()) && std::isnan(holed->GetDeformedVolume()),
      "volume: open surfaces give NaN volumes");
    check.Expect(HasField(holed->GetOutput(), "MeanDisplacement"),
      "volume: statistics still there for open surfaces");
  }
  // Only the deformed one open.
  vtkNew<vtkTest::ErrorObserver> observer;
  auto half = Run(reference, open(scaled), vtkVertexDisplacementFilter::SAME_TOPOLOGY, observer);
  check.Expect(
    observer->GetWarning() && observer->GetWarningMessage().find("5119") != std::string::npos,
    "volume: differing cell counts are reported");
  check.Expect(
    std::isnan(half->GetVolumeChangePercent()) && std::isfinite(half->GetReferenceVolume()),
    "volume: no change when only the deformed surface is open");
}

// Errors and warnings with a defined output, inputs untouched.
void TestBadInput(Checker& check)
{
  vtkSmartPointer<vtkPolyData> coarse = MakeSphere(1.0, 3);
  vtkSmartPointer<vtkPolyData> fine = MakeSphere(1.0, 4);
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto filter = Run(coarse, fine, vtkVertexDisplacementFilter::SAME_TOPOLOGY, observer);
    const std::string message = observer->GetErrorMessage();
    check.Expect(observer->GetError(), "mismatch: an error is raised");
    check.Expect(message.find("642") != std::string::npos &&
        message.find("2562") != std::string::npos &&
        message.find("SetModeToClosestPoint") != std::string::npos,
      "mismatch: the error names both counts and ClosestPoint mode: " + message);
    check.Expect(
      filter->GetOutput()->GetNumberOfPoints() == 0 && filter->GetOutput()->GetNumberOfCells() == 0,
      "mismatch: empty output");
    check.Expect(
      std::isnan(filter->GetMeanDisplacement()) && filter->GetNumberOfMeasuredPoints() == 0,
      "mismatch: figures NaN");
    // The same pair in ClosestPoint mode is fine: both on the unit sphere's polyhedra.
    vtkNew<vtkTest::ErrorObserver> none;
    auto closest = Run(coarse, fine, vtkVertexDisplacementFilter::CLOSEST_POINT, none);
    check.Expect(!none->GetError() && !none->GetWarning(), "mismatch: fine in ClosestPoint mode");
    check.Expect(
      closest->GetOutput()->GetNumberOfPoints() == 2562, "mismatch: ClosestPoint output");
  }
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto filter = Run(coarse, nullptr, vtkVertexDisplacementFilter::SAME_TOPOLOGY, observer);
    check.Expect(observer->GetError() &&
        observer->GetErrorMessage().find("SetDeformedConnection") != std::string::npos,
      "missing deformed: error naming SetDeformedConnection");
    check.Expect(filter->GetOutput()->GetNumberOfPoints() == 0, "missing deformed: empty output");
  }
  {
    vtkNew<vtkTest::ErrorObserver> observer;
    auto filter = Run(nullptr, coarse, vtkVertexDisplacementFilter::CLOSEST_POINT, observer);
    check.Expect(observer->GetError() &&
        observer->GetErrorMessage().find("SetReferenceConnection") != std::string::npos,
      "missing reference: error naming SetReferenceConnection");
    check.Expect(filter->GetOutput()->GetNumberOfPoints() == 0, "missing reference: empty output");
  }
  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkTest::ErrorObserver> observer;
    auto filter = Run(coarse, empty, vtkVertexDisplacementFilter::CLOSEST_POINT, observer);
    check.Expect(!observer->GetError() && observer->GetWarning(), "empty deformed: a warning");
    check.Expect(
      filter->GetOutput()->GetNumberOfPoints() == 0 && std::isnan(filter->GetMaxDisplacement()),
      "empty deformed: empty output, NaN figures");
    vtkNew<vtkTest::ErrorObserver> observer2;
    filter = Run(empty, coarse, vtkVertexDisplacementFilter::CLOSEST_POINT, observer2);
    check.Expect(observer2->GetError(), "empty reference in ClosestPoint mode: an error");
    check.Expect(filter->GetOutput()->GetNumberOfPoints() == 0, "empty reference: empty output");
    // A reference of points only: no surface to measure against.
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(coarse->GetPoints());
    vtkNew<vtkTest::ErrorObserver> observer3;
    filter = Run(cloud, coarse, vtkVertexDisplacementFilter::CLOSEST_POINT, observer3);
    check.Expect(observer3->GetError(), "point-cloud reference in ClosestPoint mode: an error");
  }
  {
    // NaN in the reference (SameTopology) and in the deformed mesh (ClosestPoint).
    vtkSmartPointer<vtkPolyData> reference = MakeSphere(1.0, 3);
    vtkSmartPointer<vtkPolyData> deformed = MakeSphere(1.1, 3);
    reference->GetPoints()->SetPoint(5, NaN, 0.0, 0.0);
    deformed->GetPoints()->SetPoint(7, 0.0, NaN, 0.0);
    vtkNew<vtkPolyData> referenceCopy, deformedCopy;
    referenceCopy->DeepCopy(reference);
    deformedCopy->DeepCopy(deformed);
    const vtkMTimeType referenceTime = reference->GetMTime(), deformedTime = deformed->GetMTime();
    for (int mode :
      { vtkVertexDisplacementFilter::SAME_TOPOLOGY, vtkVertexDisplacementFilter::CLOSEST_POINT })
    {
      const std::string tag = mode == vtkVertexDisplacementFilter::SAME_TOPOLOGY
        ? "NaN, SameTopology"
        : "NaN, ClosestPoint";
      vtkNew<vtkTest::ErrorObserver> observer;
      auto filter = Run(reference, deformed, mode, observer);
      vtkPolyData* out = filter->GetOutput();
      check.Expect(!observer->GetError() && observer->GetWarning(), tag + ": warning, no error");
      vtkDataArray* magnitude = out->GetPointData()->GetArray("DisplacementMagnitude");
      if (!check.Expect(magnitude != nullptr, tag + ": arrays present"))
      {
        continue;
      }
      const bool same = mode == vtkVertexDisplacementFilter::SAME_TOPOLOGY;
      check.Expect(
        std::isnan(magnitude->GetTuple1(7)) && std::isnan(magnitude->GetTuple1(5)) == same,
        tag + ": NaN exactly where a point is not measured");
      check.Expect(filter->GetNumberOfMeasuredPoints() == out->GetNumberOfPoints() - (same ? 2 : 1),
        tag + ": measured points");
      check.Expect(
        std::isfinite(filter->GetMeanDisplacement()) && std::isfinite(filter->GetP95Displacement()),
        tag + ": finite statistics over the others");
      // Faces were left out for the NaN points: neither surface counts as closed.
      check.Expect(!HasField(out, "VolumeChangePercent"), tag + ": no volume change");
      // In SameTopology the measured points moved radially by 0.1.
      if (same)
      {
        check.Near(filter->GetMaxDisplacement(), 0.1, 1e-12, tag + ": MaxDisplacement");
      }
    }
    // Inputs untouched: same arrays, same field data, same points (NaN compares unequal, so
    // compare the finite ones), same modification time.
    bool untouched = reference->GetMTime() == referenceTime &&
      deformed->GetMTime() == deformedTime && reference->GetPointData()->GetNumberOfArrays() == 0 &&
      deformed->GetPointData()->GetNumberOfArrays() == 0 &&
      reference->GetFieldData()->GetNumberOfArrays() == 0 &&
      deformed->GetFieldData()->GetNumberOfArrays() == 0;
    for (vtkIdType p = 0; p < reference->GetNumberOfPoints(); ++p)
    {
      double a[3], b[3], c[3], e[3];
      reference->GetPoint(p, a);
      referenceCopy->GetPoint(p, b);
      deformed->GetPoint(p, c);
      deformedCopy->GetPoint(p, e);
      for (int k = 0; k < 3; ++k)
      {
        untouched = untouched && (a[k] == b[k] || (std::isnan(a[k]) && std::isnan(b[k])));
        untouched = untouched && (c[k] == e[k] || (std::isnan(c[k]) && std::isnan(e[k])));
      }
    }
    check.Expect(untouched, "inputs are not modified");
  }
}

// Statistics of a smoothing run equal those of a direct loop over the points, and the
// displacement equals the smoothing filter's own "Displacement" (output minus input).
void TestSmoothingStatistics(Checker& check)
{
  vtkSmartPointer<vtkPolyData> surface = MakeHeightField(
    25, 25, 0.04, [](double x, double y) { return 0.2 * std::sin(2.0 * x) * std::cos(y); });
  vtkSmartPointer<vtkPolyData> noisy = AddNoise(
    surface, 0.004, 12345, [](const double*) { return std::array<double, 3>{ 0.0, 0.0, 1.0 }; });
  // The smoother's output carries its own "Displacement" array: this filter replaces it.
  vtkNew<vtkPolynomialSmoothingFilter> smoother;
  smoother->SetInputData(noisy);
  smoother->SetNumberOfIterations(3);
  smoother->SetWidth(2);
  smoother->SetErosionAngle(180.0);
  smoother->Update();
  vtkPolyData* smoothed = smoother->GetOutput();

  vtkNew<vtkVertexDisplacementFilter> filter;
  filter->SetReferenceData(noisy);
  filter->SetDeformedConnection(smoother->GetOutputPort());
  filter->Update();
  vtkPolyData* out = filter->GetOutput();

  const vtkIdType n = noisy->GetNumberOfPoints();
  std::vector<double> magnitudes;
  double sum = 0.0, sum2 = 0.0, largest = 0.0, worst = 0.0;
  vtkDataArray* own = smoothed->GetPointData()->GetArray("Displacement");
  vtkDataArray* displacement = out->GetPointData()->GetArray("Displacement");
  vtkDataArray* normal = out->GetPointData()->GetArray("NormalDisplacement");
  if (!check.Expect(own && displacement && normal, "smoothing: Displacement arrays present"))
  {
    return;
  }
  check.Expect(displacement != own, "smoothing: the input's Displacement array is replaced");
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3], y[3], d[3], e[3];
    noisy->GetPoint(p, x);
    smoothed->GetPoint(p, y);
    const double direct[3] = { y[0] - x[0], y[1] - x[1], y[2] - x[2] };
    const double m = Norm(direct);
    magnitudes.push_back(m);
    sum += m;
    sum2 += m * m;
    largest = std::max(largest, m);
    displacement->GetTuple(p, d);
    own->GetTuple(p, e);
    for (int k = 0; k < 3; ++k)
    {
      worst = std::max(worst, std::abs(d[k] - direct[k]) + std::abs(d[k] - e[k]));
    }
    // |d . n| <= |d| for a unit normal.
    worst = std::max(worst, std::max(0.0, std::abs(normal->GetTuple1(p)) - m));
  }
  std::sort(magnitudes.begin(), magnitudes.end());
  const double p95 = magnitudes[static_cast<size_t>(std::ceil(0.95 * n)) - 1];
  check.Near(worst, 0.0, 1e-15, "smoothing: Displacement = direct = smoother's own");
  const double expected[4] = { sum / n, std::sqrt(sum2 / n), largest, p95 };
  CheckStatistics(check, filter, expected, 1e-15, "smoothing");
  check.Expect(expected[0] > 1e-4,
    Format("smoothing: the smoother moved the points (mean %.3g)", expected[0]));
  check.Expect(expected[0] < expected[1] && expected[1] < expected[2] && expected[3] < expected[2],
    "smoothing: mean < RMS < max, P95 < max");
  check.Expect(!HasField(out, "VolumeChangePercent"), "smoothing: open height field has no volume");
  check.Info(
    Format("smoothing: mean %.4g, RMS %.4g, max %.4g", expected[0], expected[1], expected[2]) +
    Format(", P95 %.4g", expected[3]));
}

// One thread and two threads give identical arrays and figures.
void TestThreads(Checker& check)
{
  vtkSmartPointer<vtkPolyData> reference = MakeSphere(1.0, 4);
  vtkSmartPointer<vtkPolyData> noisy = AddNoise(MakeSphere(1.0, 5), 0.01, 99, [](const double* x) {
    const double r = Norm(x);
    return std::array<double, 3>{ x[0] / r, x[1] / r, x[2] / r };
  });
  vtkSmartPointer<vtkPolyData> noisySame = AddNoise(reference, 0.01, 7, [](const double* x) {
    const double r = Norm(x);
    return std::array<double, 3>{ x[0] / r, x[1] / r, x[2] / r };
  });
  // The STDThread backend (the one CTest selects) honours Initialize(n) in-process.
  const std::string previousBackend = vtkSMPTools::GetBackend();
  const int previous = vtkSMPTools::GetEstimatedNumberOfThreads();
  if (!check.Expect(vtkSMPTools::SetBackend("STDThread"), "threads: STDThread backend available"))
  {
    return;
  }
  for (int mode :
    { vtkVertexDisplacementFilter::SAME_TOPOLOGY, vtkVertexDisplacementFilter::CLOSEST_POINT })
  {
    vtkPolyData* deformed = mode == vtkVertexDisplacementFilter::SAME_TOPOLOGY ? noisySame : noisy;
    vtkSmartPointer<vtkVertexDisplacementFilter> runs[2];
    for (int threads : { 1, 2 })
    {
      vtkSMPTools::Initialize(threads);
      check.Expect(vtkSMPTools::GetEstimatedNumberOfThreads() == threads,
        Format("threads: %g threads in use", threads));
      runs[threads - 1] = Run(reference, deformed, mode);
    }
    vtkPointData* a = runs[0]->GetOutput()->GetPointData();
    vtkPointData* b = runs[1]->GetOutput()->GetPointData();
    bool identical = a->GetNumberOfArrays() == b->GetNumberOfArrays();
    for (int k = 0; identical && k < a->GetNumberOfArrays(); ++k)
    {
      vtkDataArray* x = a->GetArray(k);
      vtkDataArray* y = b->GetArray(x->GetName());
      identical = y && x->GetNumberOfValues() == y->GetNumberOfValues();
      for (vtkIdType v = 0; identical && v < x->GetNumberOfValues(); ++v)
      {
        identical = x->GetVariantValue(v) == y->GetVariantValue(v);
      }
    }
    identical = identical && runs[0]->GetMeanDisplacement() == runs[1]->GetMeanDisplacement() &&
      runs[0]->GetRMSDisplacement() == runs[1]->GetRMSDisplacement() &&
      runs[0]->GetMaxDisplacement() == runs[1]->GetMaxDisplacement() &&
      runs[0]->GetP95Displacement() == runs[1]->GetP95Displacement() &&
      runs[0]->GetVolumeChangePercent() == runs[1]->GetVolumeChangePercent();
    check.Expect(identical, Format("threads: mode %g, identical on 1 and 2 threads", mode));
  }
  vtkSMPTools::SetBackend(previousBackend.c_str());
  vtkSMPTools::Initialize(previous);
}
} // namespace

int TestVertexDisplacementFilter(int, char*[])
{
  Checker check("TestVertexDisplacementFilter");
  TestTranslation(check);
  TestSphereOffset(check);
  TestBoxClosestPoint(check);
  TestSharpCorners(check);
  TestVolume(check);
  TestBadInput(check);
  TestSmoothingStatistics(check);
  TestThreads(check);

  vtkNew<vtkVertexDisplacementFilter> filter;
  check.Expect(filter->GetMode() == vtkVertexDisplacementFilter::SAME_TOPOLOGY &&
      std::string(filter->GetModeAsString()) == "SameTopology",
    "default mode SameTopology");
  filter->SetMode(7);
  check.Expect(filter->GetMode() == vtkVertexDisplacementFilter::CLOSEST_POINT, "mode clamped");
  std::ostringstream print;
  filter->Print(print);
  check.Expect(
    print.str().find("Mode: ClosestPoint") != std::string::npos, "PrintSelf prints Mode");
  return check.Result();
}
