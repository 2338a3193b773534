// vtkSyntheticPanelSource against the formulas of its header, re-implemented here: grid and
// triangle counts, points on the two quartic patches, the dihedral angle of the character
// line measured from face normals (converging as the grid is refined), the noise's standard
// deviation, direction and stream, determinism, and the committed Data/panel_*.vtp files.
#include "PolySmoothTestUtilities.h"
#include "vtkSyntheticPanelSource.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTestErrorObserver.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

using namespace polysmooth_test;

namespace
{

/// The header's panel, written out term by term.
struct ReferencePanel
{
  double W, H, Theta;

  double L() const { return 0.5 * (this->W + this->H); }
  void Local(double x, double y, double& s, double& t) const
  {
    const double phi = 6.0 * vtkMath::Pi() / 180.0;
    const double dx = x - 0.5 * this->W, dy = y - 0.55 * this->H;
    s = (dx * std::cos(phi) + dy * std::sin(phi)) / this->L();
    t = (-dx * std::sin(phi) + dy * std::cos(phi)) / this->L();
  }
  double K() const
  {
    return std::sqrt(1.0 + 0.04 * 0.04) * std::tan(0.5 * this->Theta * vtkMath::Pi() / 180.0);
  }
  /// z of one patch at (x, y), whichever side of the line (x, y) is on.
  double Patch(bool upper, double x, double y) const
  {
    double s, t;
    this->Local(x, y, s, t);
    const double F = 0.04 * s + (upper ? -this->K() : this->K()) * t - 0.25 * t * t +
      0.06 * s * t * t + 0.2 * s * s * t * t + (upper ? 0.2 : -0.12) * t * t * t;
    return this->L() * F;
  }
  bool Upper(double x, double y) const
  {
    double s, t;
    this->Local(x, y, s, t);
    return t >= 0.0;
  }
  double Height(double x, double y) const { return this->Patch(this->Upper(x, y), x, y); }
  /// Unit upward normal of the point's own patch, by central differences.
  void Normal(double x, double y, double n[3]) const
  {
    const bool upper = this->Upper(x, y);
    const double e = 1e-3;
    const double gx = (this->Patch(upper, x + e, y) - this->Patch(upper, x - e, y)) / (2 * e);
    const double gy = (this->Patch(upper, x, y + e) - this->Patch(upper, x, y - e)) / (2 * e);
    const double l = std::sqrt(gx * gx + gy * gy + 1.0);
    n[0] = -gx / l;
    n[1] = -gy / l;
    n[2] = 1.0 / l;
  }
};

vtkSmartPointer<vtkPolyData> Generate(int nx, int ny, double noise = 0.0, int seed = 1,
  double angle = 20.0, double w = 400.0, double h = 300.0)
{
  vtkNew<vtkSyntheticPanelSource> source;
  source->SetResolution(nx, ny);
  source->SetSize(w, h);
  source->SetCharacterLineAngle(angle);
  source->SetNoiseLevel(noise);
  source->SetSeed(seed);
  source->Update();
  return vtkSmartPointer<vtkPolyData>(source->GetOutput());
}

double FieldValue(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* a = mesh->GetFieldData()->GetArray(name);
  return a && a->GetNumberOfTuples() == 1 ? a->GetComponent(0, 0) : -1.0;
}

bool SameConnectivity(vtkPolyData* a, vtkPolyData* b)
{
  vtkCellArray* ca = a->GetPolys();
  vtkCellArray* cb = b->GetPolys();
  if (ca->GetNumberOfCells() != cb->GetNumberOfCells() || a->GetNumberOfVerts() != 0 ||
    b->GetNumberOfVerts() != 0 || a->GetNumberOfLines() != 0 || b->GetNumberOfLines() != 0 ||
    a->GetNumberOfStrips() != 0 || b->GetNumberOfStrips() != 0)
  {
    return false;
  }
  for (vtkIdType c = 0; c < ca->GetNumberOfCells(); ++c)
  {
    vtkIdType na, nb;
    const vtkIdType *pa, *pb;
    ca->GetCellAtId(c, na, pa);
    cb->GetCellAtId(c, nb, pb);
    if (na != nb || !std::equal(pa, pa + na, pb))
    {
      return false;
    }
  }
  return true;
}

/// Angle in degrees between the area-weighted mean normals of the faces just above and just
/// below the character line (all three vertices on one side, centroid within 1.5 mean edge
/// lengths of the line), over the middle of the line (|s| < 0.3).
double MeasuredCreaseAngle(vtkPolyData* mesh, const ReferencePanel& ref)
{
  vtkDataArray* distance = mesh->GetPointData()->GetArray("DistanceToCharacterLine");
  const double band = 1.5 * FieldValue(mesh, "MeanEdgeLength");
  double sum[2][3] = { { 0, 0, 0 }, { 0, 0, 0 } };
  vtkCellArray* polys = mesh->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    polys->GetCellAtId(c, n, ids);
    double x[3][3], d[3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids[k], x[k]);
      d[k] = distance->GetComponent(ids[k], 0);
    }
    const bool above = d[0] > 0 && d[1] > 0 && d[2] > 0;
    const bool below = d[0] < 0 && d[1] < 0 && d[2] < 0;
    double s, t;
    ref.Local((x[0][0] + x[1][0] + x[2][0]) / 3, (x[0][1] + x[1][1] + x[2][1]) / 3, s, t);
    if ((!above && !below) || std::abs(t * ref.L()) > band || std::abs(s) > 0.3)
    {
      continue;
    }
    double e1[3], e2[3], cross[3];
    vtkMath::Subtract(x[1], x[0], e1);
    vtkMath::Subtract(x[2], x[0], e2);
    vtkMath::Cross(e1, e2, cross);
    vtkMath::Add(sum[above ? 0 : 1], cross, sum[above ? 0 : 1]);
  }
  return vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(sum[0], sum[1]));
}

void TestCountsAndApi(Checker& check)
{
  vtkSmartPointer<vtkPolyData> small = Generate(31, 23);
  check.Expect(small->GetNumberOfPoints() == 31 * 23, "31 x 23 grid has 713 points");
  check.Expect(small->GetNumberOfPolys() == 2 * 30 * 22 && small->GetNumberOfCells() == 1320,
    "31 x 23 grid has 1320 triangles and nothing else");
  check.Expect(small->GetPolys()->IsHomogeneous() == 3, "every face is a triangle");
  check.Expect(small->GetPoints()->GetDataType() == VTK_DOUBLE, "double points by default");

  vtkNew<vtkSyntheticPanelSource> source;
  check.Expect(source->GetNumberOfInputPorts() == 0, "a source: no input port");
  check.Expect(source->GetResolution()[0] == 258 && source->GetResolution()[1] == 194,
    "default resolution 258 x 194");
  check.Expect(source->GetSize()[0] == 400.0 && source->GetSize()[1] == 300.0,
    "default size 400 x 300");
  check.Expect(source->GetCharacterLineAngle() == 20.0 && source->GetNoiseLevel() == 0.0 &&
      source->GetSeed() == 1,
    "defaults: 20 degrees, clean, seed 1");
  source->Update();
  check.Expect(source->GetOutput()->GetNumberOfPoints() == 50052 &&
      source->GetOutput()->GetNumberOfPolys() == 99202,
    "default panel: 50052 points, 99202 triangles");

  source->SetResolution(1, -5);
  check.Expect(source->GetResolution()[0] == 2 && source->GetResolution()[1] == 2,
    "resolution clamped to 2");
  source->SetNoiseLevel(-1.0);
  source->SetCharacterLineAngle(200.0);
  check.Expect(source->GetNoiseLevel() == 0.0 && source->GetCharacterLineAngle() == 90.0,
    "noise and angle clamped");
  source->SetOutputPointsPrecision(vtkAlgorithm::SINGLE_PRECISION);
  source->Update();
  check.Expect(source->GetOutput()->GetNumberOfPoints() == 4 &&
      source->GetOutput()->GetNumberOfPolys() == 2,
    "2 x 2 grid: 4 points, 2 triangles");
  check.Expect(source->GetOutput()->GetPoints()->GetDataType() == VTK_FLOAT &&
      source->GetOutput()->GetPointData()->GetArray("DistanceToCharacterLine")->GetDataType() ==
        VTK_FLOAT,
    "single precision points and distances on request");

  std::ostringstream printed;
  source->Print(printed);
  for (const char* name : { "Resolution: 2 x 2", "Size: 400 x 300", "CharacterLineAngle: 90",
         "NoiseLevel: 0", "Seed: 1", "OutputPointsPrecision: 0" })
  {
    check.Expect(printed.str().find(name) != std::string::npos,
      std::string("PrintSelf prints ") + name);
  }

  vtkNew<vtkTest::ErrorObserver> errors;
  source->AddObserver(vtkCommand::ErrorEvent, errors);
  source->SetSize(0.0, 300.0);
  source->Update();
  check.Expect(errors->GetError() && errors->GetErrorMessage().find("Size") != std::string::npos,
    "zero width: an error naming Size");
  check.Expect(source->GetOutput()->GetNumberOfPoints() == 0 &&
      source->GetOutput()->GetNumberOfCells() == 0,
    "zero width: empty output");
}

void TestAnalyticSurface(Checker& check, int nx, int ny, double angle, double w, double h)
{
  const ReferencePanel ref{ w, h, angle };
  vtkSmartPointer<vtkPolyData> mesh = Generate(nx, ny, 0.0, 1, angle, w, h);
  vtkDataArray* distance = mesh->GetPointData()->GetArray("DistanceToCharacterLine");
  if (!check.Expect(distance && mesh->GetNumberOfPoints() == vtkIdType(nx) * ny,
        "clean panel with a DistanceToCharacterLine array"))
  {
    return;
  }
  double worstGrid = 0.0, worstHeight = 0.0, worstDistance = 0.0;
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      const vtkIdType p = i + vtkIdType(nx) * j;
      double x[3];
      mesh->GetPoint(p, x);
      const double gx = w * i / (nx - 1), gy = h * j / (ny - 1);
      worstGrid = std::max({ worstGrid, std::abs(x[0] - gx), std::abs(x[1] - gy) });
      worstHeight = std::max(worstHeight, std::abs(x[2] - ref.Height(gx, gy)));
      double s, t;
      ref.Local(gx, gy, s, t);
      worstDistance = std::max(worstDistance, std::abs(distance->GetComponent(p, 0) - t * ref.L()));
    }
  }
  const std::string where = Format(" (%g x %g panel, %g degrees)", w, h, angle);
  check.Near(worstGrid, 0.0, 1e-9 * ref.L(), "points on the regular grid" + where);
  check.Near(worstHeight, 0.0, 1e-9 * ref.L(), "points on the analytic patches" + where);
  check.Near(worstDistance, 0.0, 1e-9 * ref.L(), "DistanceToCharacterLine" + where);
  const double mean = MeanEdgeLength(mesh);
  check.Near(FieldValue(mesh, "MeanEdgeLength"), mean, 1e-12 * mean, "MeanEdgeLength" + where);
}

void TestCreaseAngle(Checker& check)
{
  // The band's faces lie up to 1.5 mean edge lengths off the line, where each patch has turned
  // by at most |F_tt| / L per unit distance (|F_tt| <= 0.55 over the band): a first-order error
  // bounded by 2 x 1.5 h x 0.55 / L that halves with the edge length h, so the Richardson
  // extrapolation 2 e(h/2) - e(h) is left with second-order terms only.
  for (double angle : { 15.0, 20.0, 30.0 })
  {
    const ReferencePanel ref{ 400.0, 300.0, angle };
    vtkSmartPointer<vtkPolyData> coarseMesh = Generate(258, 194, 0.0, 1, angle);
    vtkSmartPointer<vtkPolyData> fineMesh = Generate(515, 387, 0.0, 1, angle);
    const double coarse = MeasuredCreaseAngle(coarseMesh, ref) - angle;
    const double fine = MeasuredCreaseAngle(fineMesh, ref) - angle;
    auto bound = [&](vtkPolyData* mesh) {
      return vtkMath::DegreesFromRadians(
        2.0 * 1.5 * FieldValue(mesh, "MeanEdgeLength") * 0.55 / ref.L());
    };
    const std::string what = Format("%g-degree crease", angle);
    check.Info(Format("%g-degree crease measured with errors %.4f (258 x 194), %.4f (515 x 387)",
      angle, coarse, fine));
    check.Near(coarse, 0.0, bound(coarseMesh), what + ", 258 x 194");
    check.Near(fine, 0.0, bound(fineMesh), what + ", 515 x 387");
    check.Near(fine / coarse, 0.5, 0.1, what + ": the error halves with the edge length");
    check.Near(2.0 * fine - coarse, 0.0, 0.01, what + ": extrapolated to zero edge length");
  }
}

void TestNoise(Checker& check)
{
  const ReferencePanel ref{ 400.0, 300.0, 20.0 };
  const int seed = 7;
  vtkSmartPointer<vtkPolyData> clean = Generate(258, 194);
  vtkSmartPointer<vtkPolyData> noisy = Generate(258, 194, 0.05, seed);
  const double edge = FieldValue(clean, "MeanEdgeLength");
  const double sigma = 0.05 * edge;
  check.Near(FieldValue(noisy, "MeanEdgeLength"), edge, 1e-12 * edge,
    "noisy panel reports the clean mean edge length");
  check.Expect(SameConnectivity(clean, noisy), "clean and noisy share their connectivity");

  Gaussian stream(seed);
  const vtkIdType n = clean->GetNumberOfPoints();
  double sum = 0.0, sum2 = 0.0, worstTangential = 0.0, worstStream = 0.0;
  vtkDataArray* dClean = clean->GetPointData()->GetArray("DistanceToCharacterLine");
  vtkDataArray* dNoisy = noisy->GetPointData()->GetArray("DistanceToCharacterLine");
  double worstDistance = 0.0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3], y[3], normal[3], move[3];
    clean->GetPoint(p, x);
    noisy->GetPoint(p, y);
    ref.Normal(x[0], x[1], normal);
    vtkMath::Subtract(y, x, move);
    const double along = vtkMath::Dot(move, normal);
    sum += along;
    sum2 += along * along;
    for (int c = 0; c < 3; ++c)
    {
      worstTangential = std::max(worstTangential, std::abs(move[c] - along * normal[c]));
    }
    worstStream = std::max(worstStream, std::abs(along - sigma * stream.Next()));
    worstDistance =
      std::max(worstDistance, std::abs(dClean->GetComponent(p, 0) - dNoisy->GetComponent(p, 0)));
  }
  const double mean = sum / n;
  const double deviation = std::sqrt(sum2 / n - mean * mean);
  check.Info(Format("noise: sigma %.6f, measured std %.6f, mean %.2e", sigma, deviation, mean));
  check.Near(
    deviation / sigma, 1.0, 0.02, "normal displacement std = NoiseLevel x mean edge length");
  check.Near(mean, 0.0, 4.0 * sigma / std::sqrt(double(n)), "noise has zero mean");
  check.Near(worstTangential, 0.0, 1e-9 * ref.L(), "noise moves points along the clean normal");
  check.Near(
    worstStream, 0.0, 1e-9 * sigma, "noise is the documented splitmix64 Box-Muller stream");
  check.Near(worstDistance, 0.0, 0.0, "noise leaves DistanceToCharacterLine unchanged");

  check.Near(MaxPointDistance(noisy, Generate(258, 194, 0.05, seed)), 0.0, 0.0,
    "the same seed gives the same panel");
  vtkSmartPointer<vtkPolyData> other = Generate(258, 194, 0.05, seed + 1);
  check.Expect(MaxPointDistance(noisy, other) > 2.0 * sigma, "another seed gives another panel");

  vtkSmartPointer<vtkPolyData> one, two;
  vtkSMPTools::LocalScope(vtkSMPTools::Config(1), [&]() { one = Generate(258, 194, 0.05, seed); });
  vtkSMPTools::LocalScope(vtkSMPTools::Config(2), [&]() { two = Generate(258, 194, 0.05, seed); });
  check.Near(MaxPointDistance(one, two), 0.0, 0.0, "one and two threads give the same panel");
  check.Near(FieldValue(one, "MeanEdgeLength"), FieldValue(two, "MeanEdgeLength"), 0.0,
    "one and two threads give the same mean edge length");
}

/// The committed sample equals what the generator's settings produce today.
void TestCommittedSample(Checker& check, const char* file, double noise)
{
  const std::string path = std::string(POLYSMOOTH_SAMPLE_DIR) + "/" + file;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkPolyData* stored = reader->GetOutput();
  vtkSmartPointer<vtkPolyData> today = Generate(258, 194, noise, 1);
  const std::string what = std::string(file) +
    " (regenerate with polysmooth_generate_sample, see Data/README.md)";
  if (!check.Expect(stored->GetNumberOfPoints() == today->GetNumberOfPoints() &&
        stored->GetNumberOfPolys() == today->GetNumberOfPolys(),
        what + ": point and face counts"))
  {
    return;
  }
  check.Expect(SameConnectivity(stored, today), what + ": connectivity");
  // Float points: within one unit in the last place of the largest coordinate.
  const double tolerance = 400.0 * 1.2e-7;
  const double worst = MaxPointDistance(stored, today);
  check.Info(std::string(file) + Format(" differs from the source by %.3g (noise sigma %.3g)",
    worst, noise * FieldValue(today, "MeanEdgeLength")));
  check.Near(worst, 0.0, tolerance, what + ": points");
  check.Near(FieldValue(stored, "MeanEdgeLength"), FieldValue(today, "MeanEdgeLength"), 1e-12,
    what + ": MeanEdgeLength");
  check.Expect(stored->GetPointData()->GetArray("DistanceToCharacterLine") != nullptr,
    what + ": DistanceToCharacterLine");
}

} // namespace

int TestSyntheticPanelSource(int, char*[])
{
  Checker check("TestSyntheticPanelSource");
  TestCountsAndApi(check);
  TestAnalyticSurface(check, 41, 31, 20.0, 400.0, 300.0);
  TestAnalyticSurface(check, 64, 37, 27.5, 250.0, 180.0);
  TestCreaseAngle(check);
  TestNoise(check);
  TestCommittedSample(check, "panel_clean.vtp", 0.0);
  TestCommittedSample(check, "panel_noisy.vtp", 0.05);
  return check.Result();
}
