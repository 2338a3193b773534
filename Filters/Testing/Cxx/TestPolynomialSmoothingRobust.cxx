// The robust preset (issue 7): on a cube with noise of 0.3 mean edge lengths along the normals
// the sharp edges come back (where the paper preset leaves the noise) and every corner sits at
// the intersection of its three smoothed planes; a noisy sphere and cylinder keep their radius
// and volume within stated bounds, PreserveVolume restoring the input's volume of closed
// surfaces (both code paths) and leaving open ones alone; the presets move only the knobs still
// at their values; AutomaticParameters' noise estimate follows the noise and ResidualTolerance
// stops early; a second cluster of one face (a normal gone astray by a crease) does not make a
// crease of a vertex of a flat side, while a crease vertex keeps both its surfaces, and
// MinimumClusterFaces reaches the filter's result;
// Sequential and 2 STDThread threads give the same bits; the input is never modified.
#include "PolySmoothTestUtilities.h"
#include "vtkPolySmoothNormals.h"
#include "vtkPolySmoothRobust.h"
#include "vtkPolySmoothTopology.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"


using namespace polysmooth_test;

namespace
{
// Open tube of radius r around z, z in [0, height], nu points around, nv rows.
vtkSmartPointer<vtkPolyData> MakeTube(double r, double height, int nu, int nv)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double phi = 2.0 * vtkMath::Pi() * i / nu;
      points->InsertNextPoint(r * std::cos(phi), r * std::sin(phi), height * j / (nv - 1));
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j + 1 < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const vtkIdType a = j * nu + i, b = j * nu + (i + 1) % nu, c = b + nu, d = a + nu;
      InsertQuad(polys, a, b, c, d);
    }
  }
  return MakePolyData(points, polys);
}

vtkSmartPointer<vtkPolyData> Smooth(vtkPolyData* input, bool robust,
  const std::function<void(vtkPolynomialSmoothingFilter*)>& configure = nullptr)
{
  vtkNew<vtkPolynomialSmoothingFilter> filter;
  if (robust)
  {
    filter->SetPresetToRobust();
  }
  if (configure)
  {
    configure(filter);
  }
  filter->SetInputData(input);
  filter->Update();
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(filter->GetOutput());
  return vtkSmartPointer<vtkPolyData>(copy.GetPointer());
}

std::array<double, 3> FaceNormal(vtkPolyData* mesh, vtkIdType cell)
{
  const vtkIdType* ids;
  vtkIdType n;
  mesh->GetCellPoints(cell, n, ids);
  double a[3], b[3], c[3], u[3], v[3], w[3];
  mesh->GetPoint(ids[0], a);
  mesh->GetPoint(ids[1], b);
  mesh->GetPoint(ids[2], c);
  vtkMath::Subtract(b, a, u);
  vtkMath::Subtract(c, a, v);
  vtkMath::Cross(u, v, w);
  vtkMath::Normalize(w);
  return { w[0], w[1], w[2] };
}

// Mean angle in degrees between the face normals of @p mesh and @p truth over the faces that
// touch a point with @p touches(point) true.
double MeanNormalError(vtkPolyData* mesh, vtkPolyData* truth,
  const std::function<bool(const double*)>& touches)
{
  double sum = 0.0;
  int count = 0;
  for (vtkIdType cell = 0; cell < truth->GetNumberOfCells(); ++cell)
  {
    const vtkIdType* ids;
    vtkIdType n;
    truth->GetCellPoints(cell, n, ids);
    bool near = false;
    for (vtkIdType k = 0; k < n; ++k)
    {
      double x[3];
      truth->GetPoint(ids[k], x);
      near = near || touches(x);
    }
    if (!near)
    {
      continue;
    }
    const auto a = FaceNormal(mesh, cell), b = FaceNormal(truth, cell);
    sum += vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(a.data(), b.data()));
    ++count;
  }
  return count ? sum / count : 0.0;
}

// Mean distance, in edge lengths, of the corners of @p mesh (a smoothed cube from MakeCube) to
// the intersection of the three planes fitted (least squares, through the centroid along the
// smallest principal direction) to the mesh's vertices of each adjacent cube face within 4 edges
// of the corner, vertices on the cube's edges left out. @p cube gives the clean positions.
double MeanCornerGap(vtkPolyData* cube, vtkPolyData* mesh, double edge)
{
  double sum = 0.0;
  int corners = 0;
  for (vtkIdType p = 0; p < cube->GetNumberOfPoints(); ++p)
  {
    double c[3];
    cube->GetPoint(p, c);
    if (std::abs(std::abs(c[0]) - 1) + std::abs(std::abs(c[1]) - 1) + std::abs(std::abs(c[2]) - 1) >
      1e-9)
    {
      continue;
    }
    double a[3][3] = {}, rhs[3] = {};
    for (int axis = 0; axis < 3; ++axis)
    {
      std::vector<std::array<double, 3>> points;
      for (vtkIdType q = 0; q < cube->GetNumberOfPoints(); ++q)
      {
        double x[3];
        cube->GetPoint(q, x);
        bool on = std::abs(x[axis] - c[axis]) < 1e-9;
        for (int d = 0; d < 3 && on; ++d)
        {
          on = d == axis ||
            (std::abs(x[d] - c[d]) <= 4.0 * edge + 1e-9 && std::abs(std::abs(x[d]) - 1) > 1e-9);
        }
        if (on)
        {
          std::array<double, 3> y;
          mesh->GetPoint(q, y.data());
          points.push_back(y);
        }
      }
      double mean[3] = { 0.0, 0.0, 0.0 };
      for (const auto& y : points)
      {
        vtkMath::Add(mean, y.data(), mean);
      }
      vtkMath::MultiplyScalar(mean, 1.0 / points.size());
      double scatter[3][3] = {};
      for (const auto& y : points)
      {
        for (int r = 0; r < 3; ++r)
        {
          for (int k = 0; k < 3; ++k)
          {
            scatter[r][k] += (y[r] - mean[r]) * (y[k] - mean[k]);
          }
        }
      }
      double values[3], vectors[3][3];
      vtkMath::Diagonalize3x3(scatter, values, vectors);
      const int smallest = static_cast<int>(std::min_element(values, values + 3) - values);
      const double n[3] = { vectors[0][smallest], vectors[1][smallest], vectors[2][smallest] };
      const double offset = vtkMath::Dot(n, mean);
      for (int r = 0; r < 3; ++r)
      {
        for (int k = 0; k < 3; ++k)
        {
          a[r][k] += n[r] * n[k];
        }
        rhs[r] += n[r] * offset;
      }
    }
    double meet[3];
    vtkMath::LinearSolve3x3(a, rhs, meet);
    double y[3];
    mesh->GetPoint(p, y);
    sum += std::sqrt(vtkMath::Distance2BetweenPoints(meet, y)) / edge;
    ++corners;
  }
  return corners ? sum / corners : 0.0;
}

double SignedVolume(vtkPolyData* mesh)
{
  double volume = 0.0;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    const vtkIdType* ids;
    vtkIdType n;
    mesh->GetCellPoints(cell, n, ids);
    double a[3], b[3], c[3], bc[3];
    mesh->GetPoint(ids[0], a);
    mesh->GetPoint(ids[1], b);
    mesh->GetPoint(ids[2], c);
    vtkMath::Cross(b, c, bc);
    volume += vtkMath::Dot(a, bc) / 6.0;
  }
  return volume;
}

void TestCube(Checker& check)
{
  const int n = 16;
  auto cube = MakeCube(n);
  const double edge = MeanEdgeLength(cube);
  // Noise along the clean angle-weighted normals: (sign of the coordinates at +-1), normalised.
  auto normal = [](const double* x) {
    std::array<double, 3> d = { 0.0, 0.0, 0.0 };
    for (int c = 0; c < 3; ++c)
    {
      d[c] = std::abs(std::abs(x[c]) - 1.0) < 1e-9 ? (x[c] > 0 ? 1.0 : -1.0) : 0.0;
    }
    vtkMath::Normalize(d.data());
    return d;
  };
  auto noisy = AddNoise(cube, 0.3 * edge, 7, normal);
  // Faces with a vertex on a sharp edge: two coordinates at +-1.
  auto onEdge = [](const double* x) {
    int count = 0;
    for (int c = 0; c < 3; ++c)
    {
      count += std::abs(std::abs(x[c]) - 1.0) < 1e-9 ? 1 : 0;
    }
    return count >= 2;
  };
  auto robust = Smooth(noisy, true);
  auto paper = Smooth(noisy, false);
  // The knob reaches the multi-surface update: at 0.4 noise one face for a further cluster
  // changes the result (at 0.3 no vertex of this regular mesh has such a cluster).
  auto noisier = AddNoise(cube, 0.4 * edge, 7, normal);
  auto twoFaces = Smooth(noisier, true);
  auto oneFace = Smooth(noisier, true, [](vtkPolynomialSmoothingFilter* f) {
    f->SetMinimumClusterFaces(1);
  });
  const double twoError = MeanNormalError(twoFaces, cube, onEdge);
  const double oneError = MeanNormalError(oneFace, cube, onEdge);
  check.Info(Format("cube at 0.4 noise: normal error at the edges %.2f (MinimumClusterFaces 2), "
                    "%.2f (1)",
    twoError, oneError));
  check.Expect(
    !BitIdentical(oneFace, twoFaces), "cube at 0.4: MinimumClusterFaces 1 and 2 differ");
  const double before = MeanNormalError(noisy, cube, onEdge);
  const double robustError = MeanNormalError(robust, cube, onEdge);
  const double paperError = MeanNormalError(paper, cube, onEdge);
  const double allError = MeanNormalError(robust, cube, [](const double*) { return true; });
  check.Info(Format("cube: normal error at the edges %.2f (noisy), %.2f (paper), %.2f (robust)",
    before, paperError, robustError));
  check.Info(Format("cube: normal error over all faces %.2f (robust)", allError));
  check.Expect(robustError < 3.0, Format("robust: edge faces within 3 degrees (%.2f)", robustError));
  check.Expect(allError < 2.0, Format("robust: all faces within 2 degrees (%.2f)", allError));
  check.Expect(paperError > 0.5 * before,
    Format("paper preset leaves the noise at the edges (%.2f of %.2f)", paperError, before));

  // Corners: the multi-surface update moves them towards the intersection of their planes.
  double corner[2] = { 0.0, 0.0 };
  int corners = 0;
  for (vtkIdType p = 0; p < cube->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3], z[3];
    cube->GetPoint(p, x);
    if (std::abs(std::abs(x[0]) - 1) + std::abs(std::abs(x[1]) - 1) + std::abs(std::abs(x[2]) - 1) >
      1e-9)
    {
      continue;
    }
    noisy->GetPoint(p, y);
    robust->GetPoint(p, z);
    corner[0] += std::sqrt(vtkMath::Distance2BetweenPoints(x, y)) / edge;
    corner[1] += std::sqrt(vtkMath::Distance2BetweenPoints(x, z)) / edge;
    ++corners;
  }
  check.Expect(corners == 8, "the cube has 8 corners");
  const double robustGap = MeanCornerGap(cube, robust, edge);
  const double paperGap = MeanCornerGap(cube, paper, edge);
  check.Info(Format("cube: mean corner distance to the intersection of its three smoothed planes "
                    "%.4f edges (paper preset %.4f)", robustGap, paperGap));
  // Measured 0.024 (paper preset 0.53): the multi-surface update puts each corner where its
  // three smoothed planes meet.
  check.Expect(robustGap < 0.05, Format("corners within 0.05 edge of their planes' intersection "
                                        "(%.4f)", robustGap));
  check.Expect(paperGap > 2.0 * robustGap, "the paper preset leaves the corners off");
  corner[0] /= corners;
  corner[1] /= corners;
  check.Info(Format("cube: mean corner distance to the truth %.4f edges (noisy %.4f)", corner[1],
    corner[0]));
  // Measured 0.20 (noisy 0.19): the three fitted planes meet near the truth, but no closer than
  // the noise put the corners: the smoothed planes keep that much low-frequency noise.
  check.Expect(corner[1] < 0.25, Format("corners within 0.25 edge of the truth (%.4f)", corner[1]));
  const double volumeChange = SignedVolume(robust) / SignedVolume(cube) - 1.0;
  const double inputChange = SignedVolume(noisy) / SignedVolume(cube) - 1.0;
  check.Info(Format("cube: volume change %.4f %% (noisy input %.4f %%)", 100.0 * volumeChange,
    100.0 * inputChange));
  // PreserveVolume restores the noisy input's volume (measured -0.14 %; -0.72 % without it).
  check.Expect(std::abs(volumeChange) < 0.003, "cube: volume within 0.3 %");
  check.Expect(std::abs(volumeChange - inputChange) < 1e-9, "cube: the input's volume");
}

void TestSphereAndTube(Checker& check)
{
  auto sphere = MakeSphere(1.0, 5);
  const double edge = MeanEdgeLength(sphere);
  auto radial = [](const double* x) {
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    return std::array<double, 3>{ x[0] / r, x[1] / r, x[2] / r };
  };
  auto noisy = AddNoise(sphere, 0.3 * edge, 11, radial);
  auto radiusError = [&](vtkPolyData* mesh) {
    double sum = 0.0;
    for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
    {
      double x[3];
      mesh->GetPoint(p, x);
      sum += std::abs(vtkMath::Norm(x) - 1.0);
    }
    return sum / mesh->GetNumberOfPoints() / edge;
  };
  auto volumeChange = [&](vtkPolyData* mesh) {
    return SignedVolume(mesh) / SignedVolume(sphere) - 1.0;
  };
  auto robust = Smooth(noisy, true);
  auto creeping = Smooth(noisy, true, [](vtkPolynomialSmoothingFilter* f) {
    f->PreserveVolumeOff();
  });
  check.Info(Format("sphere: mean radius error %.4f edges, volume change %.4f %% (noisy input "
                    "%.4f %%)",
    radiusError(robust), 100.0 * volumeChange(robust), 100.0 * volumeChange(noisy)));
  check.Info(Format("sphere without PreserveVolume: mean radius error %.4f edges, volume change "
                    "%.4f %%",
    radiusError(creeping), 100.0 * volumeChange(creeping)));
  // A 5 degree erosion on a surface turning 2.2 degrees an edge keeps neighbours selectively:
  // without PreserveVolume the sphere creeps inwards, shrinking by 1.1 % (radius error 0.10
  // edge). The preset restores the input's volume (measured -0.09 %, radius error 0.04 edge).
  check.Expect(volumeChange(creeping) < -0.005, "sphere: shrinks without PreserveVolume");
  check.Expect(std::abs(volumeChange(robust)) < 0.003, "sphere: volume within 0.3 %");
  check.Expect(std::abs(SignedVolume(robust) / SignedVolume(noisy) - 1.0) < 1e-9,
    "sphere: PreserveVolume restores the input's volume");
  check.Expect(radiusError(robust) < 0.06, "sphere: mean radius error below 0.06 edge");
  check.Expect(radiusError(robust) < 0.6 * radiusError(creeping),
    "sphere: PreserveVolume removes most of the radius error");
  // Both code paths: the paper preset's (unchanged when off) restores the volume too.
  auto paper = Smooth(noisy, false);
  auto paperVolume = Smooth(noisy, false, [](vtkPolynomialSmoothingFilter* f) {
    f->PreserveVolumeOn();
  });
  check.Expect(std::abs(SignedVolume(paperVolume) / SignedVolume(noisy) - 1.0) < 1e-9 &&
      MaxPointDistance(paper, paperVolume) > 1e-6 * edge,
    "paper preset with PreserveVolume: the input's volume");

  auto tube = MakeTube(1.0, 3.0, 128, 61);
  const double tubeEdge = MeanEdgeLength(tube);
  auto noisyTube = AddNoise(tube, 0.3 * tubeEdge, 13, [](const double* x) {
    const double r = std::sqrt(x[0] * x[0] + x[1] * x[1]);
    return std::array<double, 3>{ x[0] / r, x[1] / r, 0.0 };
  });
  auto robustTube = Smooth(noisyTube, true);
  auto tubeKept = Smooth(noisyTube, true, [](vtkPolynomialSmoothingFilter* f) {
    f->PreserveVolumeOff();
  });
  check.Expect(BitIdentical(robustTube, tubeKept), "tube: PreserveVolume ignores open surfaces");
  double signedSum = 0.0, absSum = 0.0;
  int count = 0;
  for (vtkIdType p = 0; p < robustTube->GetNumberOfPoints(); ++p)
  {
    double x[3];
    robustTube->GetPoint(p, x);
    if (x[2] < 0.5 || x[2] > 2.5)
    {
      continue; // away from the fixed rims
    }
    const double d = std::sqrt(x[0] * x[0] + x[1] * x[1]) - 1.0;
    signedSum += d;
    absSum += std::abs(d);
    ++count;
  }
  check.Info(Format("tube: mean radius bias %.4f edges, mean radius error %.4f edges",
    signedSum / count / tubeEdge, absSum / count / tubeEdge));
  check.Expect(std::abs(signedSum / count) < 0.05 * tubeEdge, "tube: radius bias below 0.05 edge");
  check.Expect(absSum / count < 0.06 * tubeEdge, "tube: mean radius error below 0.06 edge");
  check.Expect(absSum / count < 0.5 * 0.3 * std::sqrt(2.0 / vtkMath::Pi()) * tubeEdge,
    "tube: mean radius error below half the noise's");
}

// AutomaticParameters estimates the noise from the fit residuals; ResidualTolerance stops early.
void TestAutomaticAndStopping(Checker& check)
{
  auto sphere = MakeSphere(1.0, 4);
  const double edge = MeanEdgeLength(sphere);
  auto radial = [](const double* x) {
    const double r = vtkMath::Norm(x);
    return std::array<double, 3>{ x[0] / r, x[1] / r, x[2] / r };
  };
  double estimates[2];
  const double levels[2] = { 0.1, 0.4 };
  for (int k = 0; k < 2; ++k)
  {
    auto noisy = AddNoise(sphere, levels[k] * edge, 17, radial);
    vtkNew<vtkPolynomialSmoothingFilter> filter;
    filter->SetPresetToRobust();
    filter->AutomaticParametersOn();
    filter->SetNumberOfIterations(2);
    filter->SetInputData(noisy);
    filter->Update();
    estimates[k] = filter->GetEstimatedNoiseLevel();
    vtkDataArray* field = filter->GetOutput()->GetFieldData()->GetArray("EstimatedNoiseLevel");
    check.Expect(field && field->GetTuple1(0) == estimates[k],
      "the estimate is in the field data EstimatedNoiseLevel");
  }
  check.Info(Format("estimated noise levels %.3f at 0.1 and %.3f at 0.4 edge lengths",
    estimates[0], estimates[1]));
  // The estimate reads low (erosion leaves the worst points out), but it must grow with the
  // noise and stay of its order.
  check.Expect(estimates[0] > 0.02 && estimates[0] < 0.15 && estimates[1] > 2.0 * estimates[0] &&
      estimates[1] < 0.5,
    "the noise estimate follows the noise level");

  auto noisy = AddNoise(sphere, 0.3 * edge, 19, radial);
  vtkNew<vtkPolynomialSmoothingFilter> filter;
  filter->SetPresetToRobust();
  filter->SetResidualTolerance(0.1);
  filter->SetInputData(noisy);
  filter->Update();
  check.Info(Format("ResidualTolerance 0.1: %.0f of 20 iterations run",
    filter->GetNumberOfIterationsRun()));
  check.Expect(filter->GetNumberOfIterationsRun() > 1 && filter->GetNumberOfIterationsRun() < 20,
    "ResidualTolerance stops the iterations early");
}

void TestThreadsAndInput(Checker& check)
{
  auto cube = MakeCube(10);
  const double edge = MeanEdgeLength(cube);
  auto noisy = AddNoise(cube, 0.3 * edge, 5, [](const double* x) {
    const double r = vtkMath::Norm(x);
    return std::array<double, 3>{ x[0] / r, x[1] / r, x[2] / r };
  });
  vtkNew<vtkPolyData> pristine;
  pristine->DeepCopy(noisy);
  const vtkMTimeType mtime = noisy->GetMTime();
  vtkSMPTools::SetBackend("Sequential");
  auto one = Smooth(noisy, true);
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(2);
  auto two = Smooth(noisy, true);
  vtkSMPTools::Initialize(0);
  check.Expect(BitIdentical(one, two),
    "robust preset: the Sequential backend and 2 STDThread threads give the same bits");
  check.Expect(BitIdentical(noisy, pristine) && noisy->GetMTime() == mtime,
    "robust preset: the input is not modified");
  check.Expect(MaxPointDistance(one, noisy) > 0.01 * edge, "robust preset moved the points");
}

// A sheet folded along the y axis into a convex right-angled crease: for s <= 0 the point
// (s, y, 0) of plane A (normal +z), for s > 0 the point (0, y, -s) of plane B (normal +x);
// s and y in -5..5, unit spacing.
vtkSmartPointer<vtkPolyData> MakeFold()
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = -5; j <= 5; ++j)
  {
    for (int i = -5; i <= 5; ++i)
    {
      if (i <= 0)
      {
        points->InsertNextPoint(i, j, 0.0);
      }
      else
      {
        points->InsertNextPoint(0.0, j, -i);
      }
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 10; ++i)
    {
      const vtkIdType a = 11 * j + i;
      InsertQuad(polys, a, a + 1, a + 12, a + 11, (i + j) % 2 != 0);
    }
  }
  return MakePolyData(points, polys);
}

// The multi-surface update's clusters, on exact positions and normals: vertex (-1, 0, 0) lies
// one edge from the crease on plane A, and one of its faces, one that touches the crease, is
// given plane B's normal (as bilateral filtering does to a thin face by a crease at strong
// noise). With MinimumClusterFaces 1 that face is a second surface and the vertex is pulled
// towards the crease line; with 2 (the default) it stays on plane A, unmoved. Before that face
// goes astray, the crease vertex (0, 0, 0), three faces on each side, has two surfaces either
// way and stays on the crease.
void TestClusterSupport(Checker& check)
{
  vtkSmartPointer<vtkPolyData> fold = MakeFold();
  const std::vector<double> points = polysmooth::CopyPoints(fold);
  polysmooth::MeshTopology topology;
  check.Expect(topology.Build(fold, points.data()), "fold: topology built");
  std::vector<double> faceNormals;
  polysmooth::ComputeFaceNormals(topology, points.data(), faceNormals);
  const vtkIdType flat = 11 * 5 + 4, crease = 11 * 5 + 5; // (-1, 0, 0) and (0, 0, 0)
  vtkIdType astray = -1;
  for (vtkIdType k = 0; k < topology.PointFaceCount(flat); ++k)
  {
    const vtkIdType f = topology.PointFacesBegin(flat)[k];
    const vtkIdType* ids = topology.FaceBegin(f);
    if (astray < 0 && (ids[0] == crease || ids[1] == crease || ids[2] == crease))
    {
      astray = f;
    }
  }
  check.Expect(astray >= 0 && std::abs(faceNormals[3 * astray + 2] - 1.0) < 1e-12,
    "fold: a face of plane A at the flat vertex touches the crease vertex");
  if (astray < 0)
  {
    return;
  }
  polysmooth::RobustSettings settings;
  settings.Fit = polysmooth::FitSettings{ 2, 3, 5.0 };
  settings.ClusterAngle = 60.0;
  settings.MeanEdgeLength = 1.0;
  polysmooth::RobustVertexUpdater updater;
  updater.Initialize(topology.GetNumberOfPoints());
  std::vector<double> vertexNormals, medianNormals;
  auto update = [&](vtkIdType i, int minimum, double x[3]) {
    settings.MinimumClusterFaces = minimum;
    polysmooth::ComputeVertexNormals(topology, points.data(), faceNormals.data(), vertexNormals);
    polysmooth::ComputeMedianNormals(
      topology, faceNormals.data(), vertexNormals.data(), medianNormals);
    return updater.Update(topology, points.data(), faceNormals.data(), vertexNormals.data(),
      medianNormals.data(), i, settings, x);
  };
  auto distance = [&](const double x[3], vtkIdType i) {
    return std::sqrt(vtkMath::Distance2BetweenPoints(x, points.data() + 3 * i));
  };
  double x[3];
  for (int minimum : { 1, 2 })
  {
    const polysmooth::RobustOutcome outcome = update(crease, minimum, x);
    check.Expect(outcome.Fitted && outcome.NumberOfSurfaces == 2 && distance(x, crease) < 1e-9,
      Format("crease vertex, MinimumClusterFaces %.0f: two surfaces (%.0f), on the crease "
             "(%.2g)",
        minimum, outcome.NumberOfSurfaces, distance(x, crease)));
  }
  faceNormals[3 * astray + 0] = 1.0;
  faceNormals[3 * astray + 1] = 0.0;
  faceNormals[3 * astray + 2] = 0.0;
  polysmooth::RobustOutcome outcome = update(flat, 1, x);
  const double towards = x[0] - points[3 * flat];
  check.Info(Format("fold: with MinimumClusterFaces 1 one astray face moves a vertex one edge "
                    "from the crease %.3f edge towards it",
    towards));
  check.Expect(outcome.Fitted && outcome.NumberOfSurfaces == 2 && towards > 0.2,
    Format("one astray face, MinimumClusterFaces 1: a second surface (%.0f), moved %.3f edge "
           "towards the crease",
      outcome.NumberOfSurfaces, towards));
  outcome = update(flat, 2, x);
  check.Expect(outcome.Fitted && outcome.NumberOfSurfaces == 1 && distance(x, flat) < 1e-9,
    Format("one astray face, MinimumClusterFaces 2: one surface (%.0f), unmoved (%.2g)",
      outcome.NumberOfSurfaces, distance(x, flat)));
}

void TestPresets(Checker& check)
{
  vtkNew<vtkPolynomialSmoothingFilter> paper, filter;
  filter->SetPresetToRobust();
  check.Expect(filter->GetPreset() == vtkPolynomialSmoothingFilter::ROBUST, "preset is Robust");
  check.Expect(filter->GetNormalFiltering() && filter->GetFaceBasedErosion() &&
      filter->GetConnectedErosion() && filter->GetMultiSurfaceUpdate() &&
      filter->GetAlignmentPasses() == 10 && !filter->GetAlignAlongMedianNormal() &&
      filter->GetPreserveVolume(),
    "Robust turns the robust knobs on");
  filter->SetPresetToPaper();
  check.Expect(filter->GetPreset() == vtkPolynomialSmoothingFilter::PAPER &&
      filter->GetPolynomialOrder() == paper->GetPolynomialOrder() &&
      filter->GetErosionAngle() == paper->GetErosionAngle() &&
      filter->GetNumberOfIterations() == paper->GetNumberOfIterations() &&
      filter->GetStartWidth() == paper->GetStartWidth() &&
      filter->GetEndWidth() == paper->GetEndWidth() && !filter->GetNormalFiltering() &&
      !filter->GetFaceBasedErosion() && !filter->GetConnectedErosion() &&
      !filter->GetMultiSurfaceUpdate() && filter->GetAlignmentPasses() == 0 &&
      filter->GetAlignAlongMedianNormal() && !filter->GetPreserveVolume() &&
      paper->GetAlignAlongMedianNormal() && !paper->GetPreserveVolume(),
    "Paper restores the defaults");

  // Knobs set to something else than the old preset's value stay, before or after the preset.
  vtkNew<vtkPolynomialSmoothingFilter> before, after;
  before->SetPolynomialOrder(4);
  before->SetClusterAngle(30.0);
  before->SetNumberOfIterations(7);
  before->SetPresetToRobust();
  after->SetPresetToRobust();
  after->SetPolynomialOrder(4);
  after->SetClusterAngle(30.0);
  after->SetNumberOfIterations(7);
  after->PreserveVolumeOff();
  for (vtkPolynomialSmoothingFilter* f : { before.GetPointer(), after.GetPointer() })
  {
    check.Expect(f->GetPolynomialOrder() == 4 && f->GetClusterAngle() == 30.0 &&
        f->GetNumberOfIterations() == 7 && f->GetEndWidth() == 3 && f->GetNormalFiltering() &&
        f->GetMultiSurfaceUpdate() && f->GetAlignmentPasses() == 10 &&
        !f->GetAlignAlongMedianNormal() && f->GetPreserveVolume() == (f == before.GetPointer()),
      "knobs set before or after the preset keep their values, the others take the preset's");
  }
  check.Expect(filter->GetMinimumClusterFaces() == 2 && filter->GetClusterAngle() == 60.0,
    "MinimumClusterFaces 2 and ClusterAngle 60 by default");
  filter->SetMinimumClusterFaces(0);
  check.Expect(filter->GetMinimumClusterFaces() == 1, "SetMinimumClusterFaces clamps to 1");
  filter->SetMinimumClusterFaces(2);
  filter->SetPreset(7);
  check.Expect(filter->GetPreset() == vtkPolynomialSmoothingFilter::AUTO, "SetPreset clamps");
  filter->SetPreset(-3);
  check.Expect(filter->GetPreset() == vtkPolynomialSmoothingFilter::PAPER, "SetPreset clamps");
}
} // namespace

int TestPolynomialSmoothingRobust(int, char*[])
{
  Checker check("TestPolynomialSmoothingRobust");
  vtkSMPTools::SetBackend("STDThread");
  TestPresets(check);
  TestClusterSupport(check);
  TestCube(check);
  TestSphereAndTube(check);
  TestAutomaticAndStopping(check);
  TestThreadsAndInput(check);
  return check.Result();
}
