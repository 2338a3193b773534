// Every kind of bad input gets a clear message and a defined output, never a crash.
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkCellArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkTestErrorObserver.h"
#include "vtkTriangleFilter.h"

#include <cmath>
#include <limits>

using namespace polysmooth_test;

namespace
{
struct Run
{
  vtkSmartPointer<vtkPolyData> Output;
  std::string Warnings;
  std::string Errors;
  int Iterations;
  vtkIdType Unmoved;
};

Run Smooth(vtkPolyData* input, double angle = 30.0, int width = 0, bool boundary = false,
  int precision = vtkAlgorithm::DEFAULT_PRECISION)
{
  vtkNew<vtkTest::ErrorObserver> observer;
  vtkNew<vtkPolynomialSmoothingFilter> filter;
  filter->AddObserver(vtkCommand::WarningEvent, observer);
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->SetInputData(input);
  filter->SetErosionAngle(angle);
  filter->SetBoundarySmoothing(boundary);
  filter->SetOutputPointsPrecision(precision);
  if (width > 0)
  {
    filter->SetWidth(width);
  }
  filter->Update();
  Run run;
  run.Output = vtkSmartPointer<vtkPolyData>::New();
  run.Output->DeepCopy(filter->GetOutput());
  run.Warnings = observer->GetWarningMessage();
  run.Errors = observer->GetErrorMessage();
  run.Iterations = filter->GetNumberOfIterationsRun();
  run.Unmoved = filter->GetNumberOfUnmovedVertices();
  return run;
}

bool Contains(const std::string& text, const char* what)
{
  return text.find(what) != std::string::npos;
}

vtkSmartPointer<vtkPolyData> NoisyPlane(int n, std::uint64_t seed)
{
  const double h = 1.0 / (n - 1);
  auto plane = MakeHeightField(n, n, h, [](double x, double y) { return 0.2 * x + 0.1 * y; });
  return AddNoise(plane, 0.05 * h, seed, [](const double*) {
    return std::array<double, 3>{ 0.0, 0.0, 1.0 };
  });
}

// RMS distance to the plane z = 0.2 x + 0.1 y.
double PlaneError(vtkPolyData* mesh)
{
  double sum = 0.0;
  const double norm = std::sqrt(1.0 + 0.04 + 0.01);
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    const double d = (x[2] - 0.2 * x[0] - 0.1 * x[1]) / norm;
    sum += d * d;
  }
  return std::sqrt(sum / mesh->GetNumberOfPoints());
}
} // namespace

int TestPolynomialSmoothingBadInput(int, char*[])
{
  Checker check("TestPolynomialSmoothingBadInput");

  // Empty polydata.
  {
    vtkNew<vtkPolyData> empty;
    Run run = Smooth(empty);
    check.Expect(Contains(run.Warnings, "no points"), "empty input: warning 'no points'");
    check.Expect(run.Output->GetNumberOfPoints() == 0 && run.Iterations == 0, "empty output");
  }

  // Only verts and lines: nothing to smooth, points passed through.
  {
    vtkNew<vtkPolyData> lines;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> verts, segments;
    for (int k = 0; k < 5; ++k)
    {
      points->InsertNextPoint(k, k * k, 0.0);
      const vtkIdType id = k;
      verts->InsertNextCell(1, &id);
    }
    const vtkIdType seg[2] = { 0, 4 };
    segments->InsertNextCell(2, seg);
    lines->SetPoints(points);
    lines->SetVerts(verts);
    lines->SetLines(segments);
    Run run = Smooth(lines);
    check.Expect(Contains(run.Warnings, "no polygons"), "verts/lines: warning 'no polygons'");
    check.Expect(run.Output->GetNumberOfPoints() == 5 && MaxPointDistance(run.Output, lines) == 0.0 &&
        run.Output->GetNumberOfVerts() == 5 && run.Output->GetNumberOfLines() == 1,
      "verts/lines pass through unchanged");
  }

  // Triangle strips give the same result as their triangles, and stay strips.
  {
    const int n = 21;
    auto noisy = NoisyPlane(n, 1);
    vtkNew<vtkPolyData> strips;
    strips->SetPoints(noisy->GetPoints());
    vtkNew<vtkCellArray> cells;
    for (int j = 0; j + 1 < n; ++j)
    {
      std::vector<vtkIdType> ids;
      for (int i = 0; i < n; ++i)
      {
        ids.push_back(j * n + i);
        ids.push_back((j + 1) * n + i);
      }
      cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
    strips->SetStrips(cells);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputData(strips);
    triangles->Update();
    Run a = Smooth(strips);
    Run b = Smooth(triangles->GetOutput());
    check.Expect(a.Output->GetNumberOfStrips() == n - 1 && a.Output->GetNumberOfPolys() == 0,
      "strips stay strips");
    check.Expect(MaxPointDistance(a.Output, b.Output) < 1e-12,
      "strips must smooth exactly like their triangles");
    check.Expect(PlaneError(a.Output) < 0.7 * PlaneError(noisy), "strips are smoothed");
  }

  // Quads, and a mix of quads, triangles and pentagons, on a tilted plane: a fixed point; and a
  // noisy quad mesh is smoothed.
  {
    const int n = 15;
    const double h = 1.0 / (n - 1);
    auto tri = MakeHeightField(n, n, h, [](double x, double y) { return 0.2 * x + 0.1 * y; });
    vtkNew<vtkPolyData> mixed;
    mixed->SetPoints(tri->GetPoints());
    vtkNew<vtkCellArray> cells;
    for (int j = 0; j + 1 < n; ++j)
    {
      for (int i = 0; i + 1 < n; ++i)
      {
        const vtkIdType a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
        if (j < n / 2 || (i % 3) == 0)
        {
          const vtkIdType quad[4] = { a, b, c, d };
          cells->InsertNextCell(4, quad);
        }
        else
        {
          const vtkIdType t1[3] = { a, b, c }, t2[3] = { a, c, d };
          cells->InsertNextCell(3, t1);
          cells->InsertNextCell(3, t2);
        }
      }
    }
    mixed->SetPolys(cells);
    Run run = Smooth(mixed, 5.0, 0, true);
    check.Expect(MaxPointDistance(run.Output, mixed) < 1e-10 * h,
      "a plane of quads and triangles must be a fixed point");
    check.Expect(run.Errors.empty(), "quads are not an error");

    auto noisy = AddNoise(mixed, 0.05 * h, 4, [](const double*) {
      return std::array<double, 3>{ 0.0, 0.0, 1.0 };
    });
    Run smoothed = Smooth(noisy);
    check.Expect(PlaneError(smoothed.Output) < 0.7 * PlaneError(noisy), "noisy quads are smoothed");
  }

  // Non-manifold edge: three fins around one edge.
  {
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(0, 0, 1);
    points->InsertNextPoint(1, 0, 0.5);
    points->InsertNextPoint(-0.5, 0.8, 0.5);
    points->InsertNextPoint(-0.5, -0.8, 0.5);
    vtkNew<vtkCellArray> cells;
    for (vtkIdType tip = 2; tip <= 4; ++tip)
    {
      const vtkIdType tri[3] = { 0, 1, tip };
      cells->InsertNextCell(3, tri);
    }
    vtkNew<vtkPolyData> fins;
    fins->SetPoints(points);
    fins->SetPolys(cells);
    Run run = Smooth(fins, 30.0, 0, false);
    check.Expect(Contains(run.Warnings, "non-manifold"), "non-manifold: warning");
    check.Expect(MaxPointDistance(run.Output, fins) == 0.0, "non-manifold vertices stay fixed");
    Run moved = Smooth(fins, 180.0, 0, true);
    check.Expect(AllFinite(moved.Output), "non-manifold with boundary smoothing: finite output");
  }

  // Degenerate and duplicate triangles, duplicate and unreferenced points, isolated vertices.
  {
    const int n = 21;
    auto noisy = NoisyPlane(n, 2);
    Run reference = Smooth(noisy);

    vtkNew<vtkPolyData> bad;
    bad->DeepCopy(noisy);
    vtkCellArray* polys = bad->GetPolys();
    const vtkIdType cellsBefore = polys->GetNumberOfCells();
    // Every triangle twice (one in the opposite order), plus zero-area ones.
    vtkNew<vtkCellArray> doubled;
    doubled->DeepCopy(polys);
    vtkIdType np;
    const vtkIdType* ids;
    for (polys->InitTraversal(); polys->GetNextCell(np, ids);)
    {
      const vtkIdType reversed[3] = { ids[2], ids[1], ids[0] };
      doubled->InsertNextCell(3, reversed);
    }
    bad->SetPolys(doubled);
    Run duplicated = Smooth(bad);
    check.Expect(Contains(duplicated.Warnings, "repeat the vertices"), "duplicate faces: warning");
    check.Expect(MaxPointDistance(duplicated.Output, reference.Output) < 1e-12,
      "duplicate faces must not change the result");
    check.Expect(duplicated.Output->GetNumberOfPolys() == 2 * cellsBefore,
      "duplicate faces stay in the output");

    vtkNew<vtkPolyData> degenerate;
    degenerate->DeepCopy(noisy);
    const vtkIdType mid = (n / 2) * n + n / 2;
    const vtkIdType zero1[3] = { mid, mid + 1, mid + 1 };     // repeated vertex
    const vtkIdType zero2[3] = { mid - 1, mid, mid + 1 };     // nearly collinear
    degenerate->GetPoints()->SetPoint(mid - 1, 0.5 - 1.0 / (n - 1), 0.5, 0.15);
    degenerate->GetPoints()->SetPoint(mid, 0.5, 0.5, 0.15);
    degenerate->GetPoints()->SetPoint(mid + 1, 0.5 + 1.0 / (n - 1), 0.5, 0.15);
    degenerate->GetPolys()->InsertNextCell(3, zero1);
    degenerate->GetPolys()->InsertNextCell(3, zero2);
    Run deg = Smooth(degenerate);
    check.Expect(Contains(deg.Warnings, "zero area"), "degenerate faces: warning 'zero area'");
    check.Expect(AllFinite(deg.Output), "degenerate faces: finite output");

    // A coincident copy of a point used by some faces, an unreferenced point, isolated vertices.
    vtkNew<vtkPolyData> extra;
    extra->DeepCopy(noisy);
    double x[3];
    extra->GetPoint(mid, x);
    const vtkIdType copy = extra->GetPoints()->InsertNextPoint(x);
    const vtkIdType lonely = extra->GetPoints()->InsertNextPoint(5.0, 5.0, 5.0);
    const vtkIdType isolated = extra->GetPoints()->InsertNextPoint(-5.0, 5.0, 5.0);
    vtkIdType nf;
    const vtkIdType* face;
    extra->BuildLinks();
    vtkNew<vtkIdList> cellsOfMid;
    extra->GetPointCells(mid, cellsOfMid);
    extra->GetCellPoints(cellsOfMid->GetId(0), nf, face);
    std::vector<vtkIdType> rewired(face, face + nf);
    for (auto& id : rewired)
    {
      id = id == mid ? copy : id;
    }
    extra->ReplaceCell(cellsOfMid->GetId(0), static_cast<int>(nf), rewired.data());
    vtkNew<vtkCellArray> verts;
    verts->InsertNextCell(1, &isolated);
    extra->SetVerts(verts);
    Run run = Smooth(extra);
    check.Expect(Contains(run.Warnings, "exactly the coordinates of another point"),
      "coincident points: warning");
    check.Expect(Contains(run.Warnings, "used by no polygon"), "unreferenced points: warning");
    double y[3];
    run.Output->GetPoint(lonely, y);
    check.Expect(y[0] == 5.0 && y[1] == 5.0 && y[2] == 5.0, "unreferenced point unmoved");
    run.Output->GetPoint(isolated, y);
    check.Expect(y[0] == -5.0 && y[1] == 5.0 && y[2] == 5.0, "isolated vertex unmoved");
    check.Expect(run.Output->GetNumberOfVerts() == 1, "vertex cell kept");
    check.Expect(AllFinite(run.Output), "coincident points: finite output");
  }

  // NaN and Inf coordinates.
  {
    const int n = 21;
    auto noisy = NoisyPlane(n, 3);
    const vtkIdType mid = (n / 2) * n + n / 2;
    noisy->GetPoints()->SetPoint(mid, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
    noisy->GetPoints()->SetPoint(mid + 3, 0.0, std::numeric_limits<double>::infinity(), 0.0);
    Run run = Smooth(noisy);
    check.Expect(Contains(run.Warnings, "NaN or Inf"), "NaN/Inf: warning");
    double x[3];
    run.Output->GetPoint(mid, x);
    check.Expect(std::isnan(x[0]), "the NaN point is passed through as it was");
    bool othersFinite = true;
    for (vtkIdType p = 0; p < run.Output->GetNumberOfPoints(); ++p)
    {
      run.Output->GetPoint(p, x);
      if (p != mid && p != mid + 3)
      {
        othersFinite = othersFinite && std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
      }
    }
    check.Expect(othersFinite, "NaN/Inf must not spread to other points");
  }

  // A single triangle; two components; a width far larger than the mesh.
  {
    vtkNew<vtkPolyData> single;
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(0, 1, 0.3);
    vtkNew<vtkCellArray> cells;
    const vtkIdType tri[3] = { 0, 1, 2 };
    cells->InsertNextCell(3, tri);
    single->SetPoints(points);
    single->SetPolys(cells);
    Run fixed = Smooth(single);
    check.Expect(MaxPointDistance(fixed.Output, single) == 0.0, "single triangle: boundary fixed");
    Run free = Smooth(single, 180.0, 0, true);
    check.Expect(AllFinite(free.Output) && MaxPointDistance(free.Output, single) < 1e-12,
      "single triangle with boundary smoothing: a plane through its points, no move");

    auto a = MakeSphere(1.0, 2);
    const double c[3] = { 5.0, 0.0, 0.0 };
    auto b = MakeSphere(0.5, 2, c);
    vtkNew<vtkPolyData> two;
    vtkNew<vtkPoints> all;
    all->SetDataTypeToDouble();
    vtkNew<vtkCellArray> faces;
    for (vtkPolyData* part : { a.GetPointer(), b.GetPointer() })
    {
      const vtkIdType offset = all->GetNumberOfPoints();
      for (vtkIdType p = 0; p < part->GetNumberOfPoints(); ++p)
      {
        all->InsertNextPoint(part->GetPoint(p));
      }
      vtkIdType nf;
      const vtkIdType* f;
      for (part->GetPolys()->InitTraversal(); part->GetPolys()->GetNextCell(nf, f);)
      {
        const vtkIdType g[3] = { f[0] + offset, f[1] + offset, f[2] + offset };
        faces->InsertNextCell(3, g);
      }
    }
    two->SetPoints(all);
    two->SetPolys(faces);
    Run huge = Smooth(two, 180.0, 32);
    check.Expect(huge.Errors.empty() && AllFinite(huge.Output), "width 32 on a small mesh");
    check.Expect(Contains(huge.Warnings, "whole connected component"),
      "width larger than the mesh: warning");
    // Components do not pull on each other: each smooths as it would alone.
    Run aloneA = Smooth(a, 180.0, 32);
    Run aloneB = Smooth(b, 180.0, 32);
    double worst = 0.0;
    for (vtkIdType p = 0; p < two->GetNumberOfPoints(); ++p)
    {
      double x[3], y[3];
      huge.Output->GetPoint(p, x);
      const vtkIdType na = a->GetNumberOfPoints();
      (p < na ? aloneA : aloneB).Output->GetPoint(p < na ? p : p - na, y);
      worst = std::max(worst, std::abs(x[0] - y[0]) + std::abs(x[1] - y[1]) + std::abs(x[2] - y[2]));
    }
    check.Expect(worst < 1e-12, Format("two components must smooth independently: %.3g", worst));
  }

  // Float and double points give the same answer to float precision; precision is honoured.
  {
    auto noisy = NoisyPlane(21, 4);
    vtkNew<vtkPolyData> single;
    single->DeepCopy(noisy);
    vtkNew<vtkPoints> floats;
    floats->SetDataTypeToFloat();
    floats->DeepCopy(noisy->GetPoints());
    single->SetPoints(floats);
    Run d = Smooth(noisy);
    Run f = Smooth(single);
    check.Expect(d.Output->GetPoints()->GetDataType() == VTK_DOUBLE, "double in, double out");
    check.Expect(f.Output->GetPoints()->GetDataType() == VTK_FLOAT, "float in, float out");
    check.Expect(MaxPointDistance(d.Output, f.Output) < 1e-5, "float and double agree");
    Run up = Smooth(single, 30.0, 0, false, vtkAlgorithm::DOUBLE_PRECISION);
    check.Expect(up.Output->GetPoints()->GetDataType() == VTK_DOUBLE, "DOUBLE_PRECISION honoured");
    Run down = Smooth(noisy, 30.0, 0, false, vtkAlgorithm::SINGLE_PRECISION);
    check.Expect(down.Output->GetPoints()->GetDataType() == VTK_FLOAT, "SINGLE_PRECISION honoured");
  }
  return check.Result();
}
