// Meshes with known answers and small checking helpers for the PolySmooth C++ tests.
#ifndef PolySmoothTestUtilities_h
#define PolySmoothTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace polysmooth_test
{

/// Counts failed expectations and prints each with its context.
class Checker
{
public:
  explicit Checker(const char* name)
    : Name(name)
  {
  }
  bool Expect(bool condition, const std::string& what)
  {
    if (!condition)
    {
      std::fprintf(stderr, "%s: FAILED: %s\n", this->Name, what.c_str());
      ++this->Failures;
    }
    return condition;
  }
  /// |value - expected| <= tolerance, printing all three when it fails.
  bool Near(double value, double expected, double tolerance, const std::string& what)
  {
    const bool ok = std::abs(value - expected) <= tolerance;
    if (!ok)
    {
      std::fprintf(stderr, "%s: FAILED: %s: %.12g, expected %.12g +- %.3g\n", this->Name,
        what.c_str(), value, expected, tolerance);
      ++this->Failures;
    }
    return ok;
  }
  void Info(const std::string& what) { std::printf("%s: %s\n", this->Name, what.c_str()); }
  int Result() const { return this->Failures == 0 ? 0 : 1; }
  int Failures = 0;

private:
  const char* Name;
};

inline std::string Format(const char* fmt, double a, double b = 0.0, double c = 0.0)
{
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), fmt, a, b, c);
  return buffer;
}

/// Every warning an object emits (its WarningEvent observer), one string each.
class WarningLog
{
public:
  explicit WarningLog(vtkObject* object)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      static_cast<WarningLog*>(self)->Texts.emplace_back(
        data ? static_cast<const char*>(data) : "");
    });
    object->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
  /// The warnings that contain @p text.
  std::vector<std::string> Containing(const std::string& text) const
  {
    std::vector<std::string> found;
    for (const std::string& warning : this->Texts)
    {
      if (warning.find(text) != std::string::npos)
      {
        found.push_back(warning);
      }
    }
    return found;
  }
  std::vector<std::string> Texts;

private:
  vtkNew<vtkCallbackCommand> Command;
};

/// Deterministic standard normal numbers (splitmix64 + Box-Muller), the same on every platform.
class Gaussian
{
public:
  explicit Gaussian(std::uint64_t seed)
    : State(seed)
  {
  }
  double Uniform()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  }
  double Next()
  {
    const double u1 = this->Uniform(), u2 = this->Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

private:
  std::uint64_t State;
};

/// The quad a-b-c-d as two triangles, cut along a-c (or along b-d when @p otherDiagonal).
inline void InsertQuad(vtkCellArray* polys, vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d,
  bool otherDiagonal = false)
{
  const vtkIdType t1[3] = { a, b, otherDiagonal ? d : c };
  const vtkIdType t2[3] = { otherDiagonal ? b : a, c, d };
  polys->InsertNextCell(3, t1);
  polys->InsertNextCell(3, t2);
}

/// Polydata of @p points and the polygons @p polys.
inline vtkSmartPointer<vtkPolyData> MakePolyData(vtkPoints* points, vtkCellArray* polys)
{
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return vtkSmartPointer<vtkPolyData>(mesh.GetPointer());
}

/// Regular (nx x ny)-vertex grid on [x0, x0 + (nx-1) h] x [y0, ...], z = height(x, y),
/// each square cut along alternating diagonals (no preferred direction).
inline vtkSmartPointer<vtkPolyData> MakeHeightField(int nx, int ny, double h,
  const std::function<double(double, double)>& height, double x0 = 0.0, double y0 = 0.0)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const double x = x0 + i * h, y = y0 + j * h;
      points->InsertNextPoint(x, y, height(x, y));
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const vtkIdType a = j * nx + i, b = a + 1, c = a + nx + 1, d = a + nx;
      InsertQuad(polys, a, b, c, d, (i + j) % 2 != 0);
    }
  }
  return MakePolyData(points, polys);
}

// Closed cube [-1, 1]^3, n x n squares a side, each cut along alternating diagonals, shared
// points merged, outward triangles.
inline vtkSmartPointer<vtkPolyData> MakeCube(int n)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  std::map<std::array<long, 3>, vtkIdType> ids;
  auto point = [&](double x, double y, double z) {
    const std::array<long, 3> key = { std::lround(x * n), std::lround(y * n), std::lround(z * n) };
    auto it = ids.find(key);
    if (it != ids.end())
    {
      return it->second;
    }
    const vtkIdType id = points->InsertNextPoint(x, y, z);
    ids[key] = id;
    return id;
  };
  vtkNew<vtkCellArray> polys;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side : { -1, 1 })
    {
      // (a, b, normal) right-handed so that the faces point outwards.
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
      {
        for (int j = 0; j < n; ++j)
        {
          vtkIdType corner[4];
          const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
          for (int k = 0; k < 4; ++k)
          {
            double x[3];
            x[axis] = side;
            x[a] = -1.0 + 2.0 * (i + di[k]) / n;
            x[b] = -1.0 + 2.0 * (j + dj[k]) / n;
            corner[k] = point(x[0], x[1], x[2]);
          }
          if (side < 0)
          {
            std::swap(corner[1], corner[3]);
          }
          InsertQuad(polys, corner[0], corner[1], corner[2], corner[3], (i + j) % 2 != 0);
        }
      }
    }
  }
  return MakePolyData(points, polys);
}


/// Geodesic sphere: an icosahedron subdivided @p levels times, projected on radius @p radius,
/// outward-facing triangles. Level 4 has 2562 points, level 5 has 10242.
inline vtkSmartPointer<vtkPolyData> MakeSphere(double radius, int levels,
  const double center[3] = nullptr)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
    { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 },
    { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<vtkIdType, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  auto project = [](std::array<double, 3> p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return std::array<double, 3>{ p[0] / l, p[1] / l, p[2] / l };
  };
  for (auto& p : v)
  {
    p = project(p);
  }
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> mid;
    auto midpoint = [&](vtkIdType a, vtkIdType b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      v.push_back(project({ v[a][0] + v[b][0], v[a][1] + v[b][1], v[a][2] + v[b][2] }));
      const vtkIdType id = static_cast<vtkIdType>(v.size()) - 1;
      mid[key] = id;
      return id;
    };
    std::vector<std::array<vtkIdType, 3>> next;
    for (const auto& tri : f)
    {
      const vtkIdType a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]),
                      c = midpoint(tri[2], tri[0]);
      next.push_back({ tri[0], a, c });
      next.push_back({ tri[1], b, a });
      next.push_back({ tri[2], c, b });
      next.push_back({ a, b, c });
    }
    f.swap(next);
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& p : v)
  {
    const double c[3] = { center ? center[0] : 0.0, center ? center[1] : 0.0,
      center ? center[2] : 0.0 };
    points->InsertNextPoint(c[0] + radius * p[0], c[1] + radius * p[1], c[2] + radius * p[2]);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& tri : f)
  {
    polys->InsertNextCell(3, tri.data());
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return vtkSmartPointer<vtkPolyData>(mesh.GetPointer());
}

/// Mean length of the distinct edges of the polygons.
inline double MeanEdgeLength(vtkPolyData* mesh)
{
  std::map<std::pair<vtkIdType, vtkIdType>, int> edges;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % n];
      edges[std::make_pair(std::min(a, b), std::max(a, b))] = 1;
    }
  }
  double sum = 0.0;
  for (const auto& e : edges)
  {
    double a[3], b[3];
    mesh->GetPoint(e.first.first, a);
    mesh->GetPoint(e.first.second, b);
    sum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]));
  }
  return edges.empty() ? 0.0 : sum / edges.size();
}

/// Copy of @p mesh with every point moved by sigma * N(0,1) along @p direction(point).
inline vtkSmartPointer<vtkPolyData> AddNoise(vtkPolyData* mesh, double sigma, std::uint64_t seed,
  const std::function<std::array<double, 3>(const double*)>& direction)
{
  vtkNew<vtkPolyData> noisy;
  noisy->DeepCopy(mesh);
  Gaussian g(seed);
  vtkPoints* points = noisy->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    const std::array<double, 3> d = direction(x);
    const double s = sigma * g.Next();
    points->SetPoint(p, x[0] + s * d[0], x[1] + s * d[1], x[2] + s * d[2]);
  }
  return vtkSmartPointer<vtkPolyData>(noisy.GetPointer());
}

/// The same number of points, at the same coordinates to the bit.
inline bool BitIdentical(vtkPolyData* a, vtkPolyData* b)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return false;
  }
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    if (std::memcmp(x, y, sizeof(x)) != 0)
    {
      return false;
    }
  }
  return true;
}

/// Every point but @p skip has finite coordinates.
inline bool AllFinite(vtkPolyData* mesh, vtkIdType skip = -1)
{
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    if (p != skip && !(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])))
    {
      return false;
    }
  }
  return true;
}

/// Largest distance between corresponding points of two meshes.
inline double MaxPointDistance(vtkPolyData* a, vtkPolyData* b)
{
  double worst = 0.0;
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    worst = std::max(worst,
      std::sqrt((x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
        (x[2] - y[2]) * (x[2] - y[2])));
  }
  return worst;
}

} // namespace polysmooth_test

#endif
