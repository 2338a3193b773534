// The Auto preset: fixed points (a plane, a quadric patch: the smooth branch is kept where there
// is no noise), noise removed on a sphere with its volume kept, the bias of the fits at a blend
// taken off, the sharp branch chosen on a
// cube, a folded vertex fitted and put back, the border of an open patch smoothed along itself
// without shrinking, every vertex fitted, and the preset's bookkeeping (the other presets' knobs untouched, the choice
// reported in the field data).
#include "PolySmoothTestUtilities.h"

#include "vtkPolySmoothAuto.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMassProperties.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkTable.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

using namespace polysmooth_test;
// The blend tube (TestBlendBias), measured: without the bias correction the corners lie 0.117
// edges inside and the noise falls to 0.44 of the input's; with it, 0.079 and 0.37; with the
// wide-scale residual put back too, 0.070 and 0.36.
constexpr double BiasTolerance = 0.085;
constexpr double ErrorTolerance = 0.4;

namespace
{
struct AutoRun
{
  vtkSmartPointer<vtkPolyData> Output;
  int Branch = 0;
  vtkIdType Unmoved = -1;
  double Noise = 0.0;
  double KernelWidth = 0.0;
};

AutoRun RunAuto(vtkPolyData* input)
{
  vtkNew<vtkPolynomialSmoothingFilter> filter;
  filter->SetPresetToAuto();
  filter->SetInputData(input);
  filter->Update();
  AutoRun run;
  run.Output = vtkSmartPointer<vtkPolyData>::New();
  run.Output->DeepCopy(filter->GetOutput());
  run.Branch = filter->GetAutoBranch();
  run.Unmoved = filter->GetNumberOfUnmovedVertices();
  run.Noise = filter->GetEstimatedNoiseLevel();
  run.KernelWidth = filter->GetAutoKernelWidth();
  return run;
}

double MeanEdge(vtkPolyData* mesh)
{
  double sum = 0.0;
  int count = 0;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(cell, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      double a[3], b[3];
      mesh->GetPoint(ids[k], a);
      mesh->GetPoint(ids[(k + 1) % n], b);
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

double Volume(vtkPolyData* mesh)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(mesh);
  mass->Update();
  return mass->GetVolume();
}

vtkSmartPointer<vtkPolyData> Sphere(int resolution)
{
  vtkNew<vtkSphereSource> source;
  source->SetRadius(1.0);
  source->SetThetaResolution(resolution);
  source->SetPhiResolution(resolution);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  triangles->Update();
  auto sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(triangles->GetOutput());
  vtkNew<vtkPoints> points; // double precision, like the other tests' meshes
  points->SetDataTypeToDouble();
  points->DeepCopy(sphere->GetPoints());
  sphere->SetPoints(points);
  return sphere;
}

// A copy of @p mesh with every point moved by sigma x N(0, 1) along direction(x).
vtkSmartPointer<vtkPolyData> Noised(vtkPolyData* mesh, double sigma, std::uint64_t seed,
  const std::function<void(const double*, double*)>& direction)
{
  auto noisy = vtkSmartPointer<vtkPolyData>::New();
  noisy->DeepCopy(mesh);
  Gaussian gauss(seed);
  for (vtkIdType p = 0; p < noisy->GetNumberOfPoints(); ++p)
  {
    double x[3], d[3];
    noisy->GetPoint(p, x);
    direction(x, d);
    const double t = sigma * gauss.Next();
    noisy->GetPoints()->SetPoint(p, x[0] + t * d[0], x[1] + t * d[1], x[2] + t * d[2]);
  }
  return noisy;
}

void TestFixedPoints(Checker& check)
{
  // A plane stays a plane, its border where it was; a quadric patch stays on the quadric.
  const double h = 0.1;
  for (int kind = 0; kind < 2; ++kind)
  {
    const auto surface = [kind](double x, double y) {
      return kind == 0 ? 0.0 : 0.3 * x * x - 0.2 * x * y + 0.1 * y * y;
    };
    auto patch = MakeHeightField(21, 21, h, surface, -1.0, -1.0);
    const AutoRun run = RunAuto(patch);
    double worst = 0.0, border = 0.0;
    for (vtkIdType p = 0; p < patch->GetNumberOfPoints(); ++p)
    {
      double x[3], x0[3];
      run.Output->GetPoint(p, x);
      patch->GetPoint(p, x0);
      worst = std::max(worst, std::abs(x[2] - surface(x[0], x[1])));
      if (std::abs(std::abs(x0[0]) - 1.0) < 1e-12 || std::abs(std::abs(x0[1]) - 1.0) < 1e-12)
      {
        border = std::max(border, std::sqrt(vtkMath::Distance2BetweenPoints(x, x0)));
      }
    }
    const char* name = kind == 0 ? "plane" : "quadric";
    check.Info(std::string(kind == 0 ? "plane" : "quadric") +
      Format(": largest distance off the surface %.3g edges, of a border point from where it "
             "was %.3g edges",
        worst / h, border / h));
    // A quadric height field is a polynomial of order 2 over its own xy-plane only: in a frame
    // tilted by the slope (up to 40 degrees here) the fit's bias is of third order, 0.006 edges
    // measured. A fit of the wrong order or to the wrong points is off by tenths.
    check.Expect(worst < (kind == 0 ? 1e-9 : 0.01) * h,
      std::string(name) + ": every point stays on the surface");
    check.Expect(border < (kind == 0 ? 1e-9 : 0.01) * h,
      std::string(name) + ": the border stays where it is");
    check.Expect(run.Unmoved == 0, std::string(name) + ": every vertex fitted");
    check.Expect(run.Branch == vtkPolynomialSmoothingFilter::SMOOTH_BRANCH,
      std::string(name) + ": the smooth branch, which leaves it in place, is kept");
  }
}

// The rounded square of half-side A + R (flat sides 2 A long, corners of radius R) at
// parameter t in [0, 1) of its perimeter: the point @p x (z = 0) and the outward normal @p n.
constexpr double TubeA = 3.0, TubeR = 2.0; // in edge lengths
void RoundedSquare(double t, double* x, double* n)
{
  const double quarter = 2.0 * TubeA + 0.5 * vtkMath::Pi() * TubeR;
  double s = std::fmod(t, 1.0) * 4.0 * quarter;
  const int side = static_cast<int>(s / quarter);
  s -= side * quarter;
  // Side 0 runs along x = A + R upwards from y = -A, then the corner into side 1.
  double px, py, nx, ny;
  if (s < 2.0 * TubeA)
  {
    px = TubeA + TubeR;
    py = -TubeA + s;
    nx = 1.0;
    ny = 0.0;
  }
  else
  {
    const double phi = (s - 2.0 * TubeA) / TubeR;
    nx = std::cos(phi);
    ny = std::sin(phi);
    px = TubeA + TubeR * nx;
    py = TubeA + TubeR * ny;
  }
  const double angle = 0.5 * vtkMath::Pi() * side, c = std::cos(angle), sn = std::sin(angle);
  x[0] = c * px - sn * py;
  x[1] = sn * px + c * py;
  x[2] = 0.0;
  n[0] = c * nx - sn * ny;
  n[1] = sn * nx + c * ny;
  n[2] = 0.0;
}

// Signed distance of (x, y) from that rounded square (positive outside), and whether the
// nearest point is on a corner.
double RoundedSquareOffset(const double* x, bool* corner = nullptr)
{
  const double qx = std::abs(x[0]) - TubeA, qy = std::abs(x[1]) - TubeA;
  if (corner)
  {
    *corner = qx > 0.0 && qy > 0.0;
  }
  const double ox = std::max(qx, 0.0), oy = std::max(qy, 0.0);
  return std::sqrt(ox * ox + oy * oy) + std::min(std::max(qx, qy), 0.0) - TubeR;
}

void TestBlendBias(Checker& check)
{
  // An open tube of rounded-square section, edge length 1: flat sides 6 edges wide meet in
  // corners of radius 2 edges, where the curvature steps from 0 to 1/2. An order-2 fit across
  // the step rounds it off: the smoothed corner lies inside, the flats beside it outside.
  // Auto takes that bias off (the correction after its fits).
  const int around = 36, rows = 28;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  std::vector<std::array<double, 3>> normals;
  const double dz = 0.5 * std::sqrt(3.0);
  for (int i = 0; i < rows; ++i)
  {
    for (int j = 0; j < around; ++j)
    {
      double x[3], n[3];
      RoundedSquare((j + 0.5 * (i % 2)) / around, x, n);
      x[2] = i * dz;
      points->InsertNextPoint(x);
      normals.push_back({ n[0], n[1], n[2] });
    }
  }
  const auto id = [&](int i, int j) { return static_cast<vtkIdType>(i * around + j % around); };
  for (int i = 0; i + 1 < rows; ++i)
  {
    const int k = i % 2;
    for (int j = 0; j < around; ++j)
    {
      const vtkIdType a[3] = { id(i, j), id(i, j + 1), id(i + 1, j + 1 - k) };
      const vtkIdType b[3] = { id(i, j + k), id(i + 1, j + 1), id(i + 1, j) };
      cells->InsertNextCell(3, a);
      cells->InsertNextCell(3, b);
    }
  }
  vtkNew<vtkPolyData> tube;
  tube->SetPoints(points);
  tube->SetPolys(cells);
  const double edge = MeanEdge(tube);
  vtkIdType index = 0;
  auto noisy = Noised(tube, 0.2 * edge, 9, [&](const double*, double* d) {
    std::copy(normals[index].begin(), normals[index].end(), d);
    ++index;
  });
  const AutoRun run = RunAuto(noisy);
  double corner = 0.0, flat = 0.0, error = 0.0, before = 0.0;
  int nCorner = 0, nFlat = 0, n = 0;
  for (vtkIdType p = 0; p < noisy->GetNumberOfPoints(); ++p)
  {
    const int row = static_cast<int>(p / around);
    if (row < 7 || row >= rows - 7)
    {
      continue; // 6 edges from the open ends
    }
    double x[3];
    noisy->GetPoint(p, x);
    before += std::abs(RoundedSquareOffset(x));
    run.Output->GetPoint(p, x);
    bool onCorner = false;
    const double d = RoundedSquareOffset(x, &onCorner);
    error += std::abs(d);
    ++n;
    (onCorner ? corner : flat) += d;
    ++(onCorner ? nCorner : nFlat);
  }
  corner /= nCorner * edge;
  flat /= nFlat * edge;
  check.Info(Format("blend tube at 0.2 edges: mean distance from the section %.4f -> %.4f edges",
    before / (n * edge), error / (n * edge)));
  check.Info(Format("blend tube: mean offset on the corners %+.4f, on the flats %+.4f edges; "
                    "kernel sigma %.2f edges",
    corner, flat, run.KernelWidth));
  check.Expect(run.Branch == vtkPolynomialSmoothingFilter::SMOOTH_BRANCH,
    "blend tube: the smooth branch is kept");
  check.Expect(run.Unmoved == 0, "blend tube: every vertex fitted");
  check.Expect(std::abs(corner) < BiasTolerance,
    "blend tube: the corners are not flattened (no curvature bias)");
  check.Expect(error < ErrorTolerance * before, "blend tube: the noise is removed");
}

void TestSphere(Checker& check)
{
  auto sphere = Sphere(48);
  const double edge = MeanEdge(sphere);
  const auto radial = [](const double* x, double* d) {
    const double r = vtkMath::Norm(x);
    for (int a = 0; a < 3; ++a)
    {
      d[a] = x[a] / r;
    }
  };
  auto noisy = Noised(sphere, 0.3 * edge, 21, radial);
  const AutoRun run = RunAuto(noisy);
  double before = 0.0, after = 0.0;
  for (vtkIdType p = 0; p < noisy->GetNumberOfPoints(); ++p)
  {
    double x[3];
    noisy->GetPoint(p, x);
    before += std::abs(vtkMath::Norm(x) - 1.0);
    run.Output->GetPoint(p, x);
    after += std::abs(vtkMath::Norm(x) - 1.0);
  }
  before /= noisy->GetNumberOfPoints() * edge;
  after /= noisy->GetNumberOfPoints() * edge;
  const double v0 = Volume(noisy), v1 = Volume(run.Output);
  check.Info(Format("sphere at 0.3 edges: mean radial error %.4f -> %.4f edges, volume change "
                    "%.2e",
    before, after, (v1 - v0) / v0));
  check.Info(Format("sphere: estimated noise %.3f edges, branch %g", run.Noise, run.Branch));
  check.Expect(after < 0.25 * before, "the sphere's radial error falls below a quarter");
  {
    // The error at scales wider than the fits: the signed radial error, low-passed by 15 passes
    // of 1-ring averaging (a Gaussian of 2.5 edges). Auto puts back what the branch's
    // iterations took from the input at those scales, so there it is left with about the
    // noise's own share (the input's error low-passed the same way), not the drift of the
    // sharp branch's fits to its own output.
    const vtkIdType np = noisy->GetNumberOfPoints();
    std::vector<double> xyz(3 * static_cast<size_t>(np));
    for (vtkIdType p = 0; p < np; ++p)
    {
      noisy->GetPoint(p, xyz.data() + 3 * p);
    }
    polysmooth::MeshTopology topology;
    topology.Build(noisy, xyz.data());
    const auto wide = [&](vtkPolyData* mesh) {
      std::vector<double> e(static_cast<size_t>(np)), next(e.size());
      for (vtkIdType p = 0; p < np; ++p)
      {
        double x[3];
        mesh->GetPoint(p, x);
        e[p] = vtkMath::Norm(x) - 1.0;
      }
      for (int pass = 0; pass < 15; ++pass)
      {
        for (vtkIdType p = 0; p < np; ++p)
        {
          double sum = e[p];
          for (vtkIdType k = 0; k < topology.NeighborCount(p); ++k)
          {
            sum += e[topology.NeighborsBegin(p)[k]];
          }
          next[p] = sum / static_cast<double>(topology.NeighborCount(p) + 1);
        }
        e.swap(next);
      }
      double sum = 0.0;
      for (double v : e)
      {
        sum += std::abs(v);
      }
      return sum / (np * edge);
    };
    const double floor = wide(noisy), left = wide(run.Output);
    check.Info(Format("sphere: radial error at scales wider than the fits %.4f edges, the "
                      "noise's own %.4f",
      left, floor));
    // 1.05 x the noise's measured; 1.41 x without the wide-scale residual put back. The
    // low-pass is the filter's own kind (15 passes, sigma 2.5 edges), so this pins what it
    // puts back at its own scale; the blend tube's corners check the smooth branch's.
    check.Expect(run.Branch == vtkPolynomialSmoothingFilter::SHARP_BRANCH &&
        run.KernelWidth < 3.0,
      "sphere: the sharp branch with the narrow kernel, whose wide-scale residual is put back");
    check.Expect(left < 1.2 * floor,
      "sphere: at scales wider than the fits the error is about the noise's own");
    check.Expect(!run.Output->GetPointData()->GetArray("PolySmoothAutoBranchCorrection"),
      "sphere: the branches' corrections are not left in the output");
  }
  check.Near(v1, v0, 1e-9 * v0, "the sphere keeps the input's volume");
  check.Near(run.Noise, 0.3, 0.1, "the estimated noise level is near the true 0.3 edges");
  check.Expect(run.Unmoved == 0, "sphere: every vertex fitted");
  // The input has point normals: the output's describe its own positions (the mixture, after
  // the bias correction and the volume), not those of the branch kept.
  vtkDataArray* outNormals = run.Output->GetPointData()->GetNormals();
  check.Expect(noisy->GetPointData()->GetNormals() && outNormals,
    "sphere: the input's point normals are in the output");
  if (outNormals)
  {
    const vtkIdType np = run.Output->GetNumberOfPoints();
    std::vector<double> xyz(3 * static_cast<size_t>(np));
    for (vtkIdType p = 0; p < np; ++p)
    {
      run.Output->GetPoint(p, xyz.data() + 3 * p);
    }
    polysmooth::MeshTopology topology;
    topology.Build(run.Output, xyz.data());
    std::vector<double> faceNormals, vertexNormals;
    polysmooth::ComputeFaceNormals(topology, xyz.data(), faceNormals);
    polysmooth::ComputeVertexNormals(topology, xyz.data(), faceNormals.data(), vertexNormals);
    double worst = 0.0;
    for (vtkIdType p = 0; p < np; ++p)
    {
      double n[3];
      outNormals->GetTuple(p, n);
      worst = std::max(worst, 1.0 - vtkMath::Dot(n, vertexNormals.data() + 3 * p));
    }
    check.Info(Format("sphere: largest 1 - cos between the output's normals and its positions' "
                      "%.3g", worst));
    // Float normals of float points: 4e-8 measured; the normals of the branch kept, or the
    // input's passed through, are off by up to 0.95.
    check.Expect(worst < 1e-6, "sphere: the output's normals are its positions' normals");
  }
  vtkDataArray* branch = run.Output->GetFieldData()->GetArray("AutoBranch");
  check.Expect(branch && branch->GetComponent(0, 0) == run.Branch,
    "the branch is in the field data AutoBranch");
}

void TestCube(Checker& check)
{
  // A cube of 12 x 12 squares a side, noised along the faces' own normals.
  auto clean = MakeCube(12);
  const double edge = MeanEdge(clean);
  const auto outward = [](const double* x, double* d) {
    for (int a = 0; a < 3; ++a)
    {
      d[a] = std::abs(std::abs(x[a]) - 1.0) < 1e-9 ? (x[a] > 0 ? 1.0 : -1.0) : 0.0;
    }
    const double len = vtkMath::Norm(d);
    for (int a = 0; a < 3; ++a)
    {
      d[a] /= len;
    }
  };
  auto noisy = Noised(clean, 0.3 * edge, 23, outward);
  const AutoRun run = RunAuto(noisy);
  // Distance of the points of the faces' interiors to their planes.
  double before = 0.0, after = 0.0;
  int count = 0;
  for (vtkIdType p = 0; p < clean->GetNumberOfPoints(); ++p)
  {
    double x0[3], x[3], y[3];
    clean->GetPoint(p, x0);
    int onFaces = 0, axis = 0;
    for (int a = 0; a < 3; ++a)
    {
      if (std::abs(std::abs(x0[a]) - 1.0) < 1e-9)
      {
        ++onFaces;
        axis = a;
      }
    }
    if (onFaces != 1)
    {
      continue;
    }
    noisy->GetPoint(p, y);
    run.Output->GetPoint(p, x);
    before += std::abs(y[axis] - x0[axis]);
    after += std::abs(x[axis] - x0[axis]);
    ++count;
  }
  before /= count * edge;
  after /= count * edge;
  check.Info(Format("cube at 0.3 edges: branch %g, mean distance to the face planes %.4f -> "
                    "%.4f edges",
    run.Branch, before, after));
  check.Expect(run.Branch == vtkPolynomialSmoothingFilter::SHARP_BRANCH,
    "a cube takes the sharp branch");
  check.Expect(after < 0.25 * before, "the cube's faces are flattened to a quarter");
}

void TestFold(Checker& check)
{
  // The noisy cube with one vertex of a face's interior pushed 1.5 edges along the face, over
  // its neighbours: faces turn over, and a vertex whose median normal then faces away from its
  // neighbours' has no neighbour left after erosion. The sharp branch fits such a vertex along
  // its neighbours' normals instead; before, one vertex was left unfitted here.
  auto clean = MakeCube(12);
  const double edge = MeanEdge(clean);
  auto noisy = Noised(clean, 0.3 * edge, 23, [](const double* x, double* d) {
    for (int a = 0; a < 3; ++a)
    {
      d[a] = std::abs(std::abs(x[a]) - 1.0) < 1e-9 ? (x[a] > 0 ? 1.0 : -1.0) : 0.0;
    }
    const double len = vtkMath::Norm(d);
    for (int a = 0; a < 3; ++a)
    {
      d[a] /= len;
    }
  });
  // The vertex nearest the centre of the face z = 1, moved along -z.
  vtkIdType fold = -1;
  double nearest = 1e300;
  for (vtkIdType p = 0; p < clean->GetNumberOfPoints(); ++p)
  {
    double x[3];
    clean->GetPoint(p, x);
    const double d = std::abs(x[2] - 1.0) + std::abs(x[0] - 1.0 / 6.0) + std::abs(x[1] - 1.0 / 6.0);
    if (d < nearest)
    {
      nearest = d;
      fold = p;
    }
  }
  double y[3];
  noisy->GetPoint(fold, y);
  y[0] += 1.5 * edge;
  noisy->GetPoints()->SetPoint(fold, y);
  const AutoRun run = RunAuto(noisy);
  double x[3];
  run.Output->GetPoint(fold, x);
  const double off = std::abs(x[2] - 1.0) / edge;
  check.Info(Format("folded cube: branch %g, %g unfitted vertices, the pushed vertex %.4f edges "
                    "off its face",
    run.Branch, static_cast<double>(run.Unmoved), off));
  check.Expect(run.Branch == vtkPolynomialSmoothingFilter::SHARP_BRANCH,
    "the folded cube takes the sharp branch");
  check.Expect(run.Unmoved == 0, "folded cube: every vertex fitted");
  check.Expect(off < 0.2, "the pushed vertex is on its face (within 0.2 edges)");
}

void TestChoiceRules(Checker& check)
{
  // The branch choice and the mixture's share from the residual figures (covariance smooth,
  // sharp; energy smooth, sharp), on the four ways the two tests can fall; the figures are
  // those of the development files named.
  struct Case
  {
    const char* Name;
    double Figures[4];
    bool Smooth;
    double Share;
  };
  const Case cases[] = {
    { "both favour the smooth branch (rocker-arm_g0.2)", { 0.0020, 0.0238, 0.0392, 0.0659 },
      true, 1.0 / 16.0 },
    { "a negative covariance nearer 0 is the whiter (bunny_g0.4)",
      { -0.0060, 0.0293, 0.1135, 0.1548 }, true, 1.0 / 16.0 },
    { "both favour the sharp branch (fandisk_g0.3)", { 0.0095, 0.0004, 0.0931, 0.0767 }, false,
      1.0 / 16.0 },
    { "smooth whiter, sharp smaller (casting_g0.3)", { 0.0143, 0.0167, 0.0963, 0.0898 }, false,
      0.25 },
    { "sharp whiter, smooth smaller (the panel at 0.2)", { 0.0150, 0.0050, 0.0359, 0.0374 },
      false, 1.0 / 16.0 },
  };
  for (const Case& c : cases)
  {
    const double* f = c.Figures;
    check.Expect(polysmooth::AutoKeepsSmoothBranch(f[0], f[1], f[2], f[3]) == c.Smooth,
      std::string(c.Name) + ": the branch kept");
    check.Near(polysmooth::AutoOtherBranchWeight(f[0], f[1], f[2], f[3]), c.Share, 0.0,
      std::string(c.Name) + ": the other branch's share");
  }
  // The kernel: 5.5 noise levels within 1.3 and 2.5 mean edge lengths.
  check.Near(polysmooth::AutoKernelSigma(0.07), 1.3, 0.0, "kernel at noise 0.07: the lower bound");
  check.Near(polysmooth::AutoKernelSigma(0.3), 1.65, 1e-12, "kernel at noise 0.3: 5.5 levels");
  check.Near(polysmooth::AutoKernelSigma(0.6), 2.5, 0.0, "kernel at noise 0.6: the upper bound");
}

void TestMixtureFigures(Checker& check)
{
  // The output mixes the two branches: its Displacement, the convergence table's last row and
  // the volume describe the mixture, and Displacement is there only when it was asked for.
  auto sphere = Sphere(32);
  const double edge = MeanEdge(sphere);
  auto noisy = Noised(sphere, 0.3 * edge, 31, [](const double* x, double* d) {
    const double r = vtkMath::Norm(x);
    for (int a = 0; a < 3; ++a)
    {
      d[a] = x[a] / r;
    }
  });
  for (const bool generate : { true, false })
  {
    vtkNew<vtkPolynomialSmoothingFilter> filter;
    filter->SetPresetToAuto();
    filter->SetGenerateDisplacement(generate);
    filter->SetInputData(noisy);
    filter->Update();
    vtkPolyData* out = filter->GetOutput();
    double sum = 0.0, largest = 0.0, worst = 0.0;
    vtkDataArray* displacement = out->GetPointData()->GetArray("Displacement");
    for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
    {
      double x[3], y[3];
      noisy->GetPoint(p, x);
      out->GetPoint(p, y);
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
      sum += d;
      largest = std::max(largest, d);
      if (displacement)
      {
        double v[3];
        displacement->GetTuple(p, v);
        for (int a = 0; a < 3; ++a)
        {
          worst = std::max(worst, std::abs(v[a] - (y[a] - x[a])));
        }
      }
    }
    const double mean = sum / out->GetNumberOfPoints();
    vtkTable* table = filter->GetConvergenceTable();
    const vtkIdType last = table->GetNumberOfRows() - 1;
    const std::string label = generate ? "with Displacement" : "without Displacement";
    check.Expect(generate == (displacement != nullptr),
      label + ": the Displacement array is there exactly when asked for");
    if (displacement)
    {
      check.Expect(worst < 1e-12 * edge, label + ": Displacement is output - input");
    }
    check.Near(table->GetValueByName(last, "MeanDisplacement").ToDouble(), mean, 1e-12 * edge,
      label + ": the table's last mean displacement is the output's");
    check.Near(table->GetValueByName(last, "MaxDisplacement").ToDouble(), largest, 1e-12 * edge,
      label + ": the table's last largest displacement is the output's");
    check.Near(Volume(out), Volume(noisy), 1e-9 * Volume(noisy),
      label + ": the mixture keeps the input's volume");
    // The getters give what the rules make of the figures (TestChoiceRules); on the noisy
    // sphere one branch wins both tests, and a sixteenth of the other is mixed in.
    check.Near(filter->GetAutoOtherBranchWeight(),
      polysmooth::AutoOtherBranchWeight(filter->GetSmoothBranchCovariance(),
        filter->GetSharpBranchCovariance(), filter->GetSmoothBranchEnergy(),
        filter->GetSharpBranchEnergy()),
      0.0, label + ": the other branch's share follows the residual figures");
    check.Near(filter->GetAutoOtherBranchWeight(), 1.0 / 16.0, 0.0,
      label + ": the sphere mixes in a sixteenth");
    check.Near(filter->GetAutoKernelWidth(),
      filter->GetAutoKernelWidth() > 2.75 ? 3.0
                                          : polysmooth::AutoKernelSigma(filter->GetEstimatedNoiseLevel()),
      0.0, label + ": the kernel width follows the noise (or is the wide 3)");
    vtkDataArray* weight = out->GetFieldData()->GetArray("AutoOtherBranchWeight");
    check.Expect(weight && weight->GetNumberOfTuples() == 1 &&
        weight->GetTuple1(0) == filter->GetAutoOtherBranchWeight(),
      label + ": field data AutoOtherBranchWeight gives the share");
  }
}

void TestOpenBorder(Checker& check)
{
  // A noisy open patch of a paraboloid: the border is smoothed (not a fixed noisy ring) and
  // does not shrink.
  const double h = 0.05;
  const auto surface = [](double x, double y) { return 0.2 * (x * x + y * y); };
  auto patch = MakeHeightField(41, 41, h, surface, -1.0, -1.0);
  auto noisy = Noised(patch, 0.3 * h, 29, [](const double*, double* d) {
    d[0] = 0.0;
    d[1] = 0.0;
    d[2] = 1.0;
  });
  const AutoRun run = RunAuto(noisy);
  double before = 0.0, after = 0.0, inward = 0.0;
  int count = 0;
  for (vtkIdType p = 0; p < patch->GetNumberOfPoints(); ++p)
  {
    double x0[3], x[3], y[3];
    patch->GetPoint(p, x0);
    if (std::abs(std::abs(x0[0]) - 1.0) > 1e-12 && std::abs(std::abs(x0[1]) - 1.0) > 1e-12)
    {
      continue;
    }
    noisy->GetPoint(p, y);
    run.Output->GetPoint(p, x);
    before += std::abs(y[2] - surface(y[0], y[1]));
    after += std::abs(x[2] - surface(x[0], x[1]));
    // Inward move of the border point: towards the centre in the xy-plane.
    inward +=
      std::max(std::abs(x0[0]), std::abs(x0[1])) - std::max(std::abs(x[0]), std::abs(x[1]));
    ++count;
  }
  before /= count * h;
  after /= count * h;
  inward /= count * h;
  check.Info(Format("open patch at 0.3 edges: border height error %.4f -> %.4f edges, mean "
                    "inward move %.4f edges",
    before, after, inward));
  check.Expect(after < 0.5 * before, "the border is smoothed, not left a noisy ring");
  check.Expect(std::abs(inward) < 0.05, "the border does not shrink");
  check.Expect(run.Unmoved == 0, "open patch: every vertex fitted");
}

void TestBookkeeping(Checker& check)
{
  vtkNew<vtkPolynomialSmoothingFilter> filter;
  check.Expect(filter->GetPreset() == vtkPolynomialSmoothingFilter::PAPER,
    "the class's default preset is the paper's");
  filter->SetPresetToAuto();
  check.Expect(filter->GetPreset() == vtkPolynomialSmoothingFilter::AUTO, "Auto is set");
  filter->SetPresetToPaper();
  check.Expect(filter->GetPolynomialOrder() == 3 && filter->GetNumberOfIterations() == 10 &&
      filter->GetEndWidth() == 2 && !filter->GetNormalFiltering(),
    "Paper after Auto has the paper's settings");
  filter->SetPresetToAuto();
  filter->SetPresetToRobust();
  check.Expect(filter->GetPolynomialOrder() == 2 && filter->GetNumberOfIterations() == 20 &&
      filter->GetNormalFiltering() && filter->GetAlignmentPasses() == 10,
    "Robust after Auto has the robust settings");
}
} // namespace

int TestPolynomialSmoothingAuto(int, char*[])
{
  Checker check("TestPolynomialSmoothingAuto");
  TestFixedPoints(check);
  TestSphere(check);
  TestBlendBias(check);
  TestCube(check);
  TestFold(check);
  TestChoiceRules(check);
  TestMixtureFigures(check);
  TestOpenBorder(check);
  TestBookkeeping(check);
  return check.Result();
}
