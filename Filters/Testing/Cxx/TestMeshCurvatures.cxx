// vtkMeshCurvatures against analytic curvatures: sphere, open cylinder, torus and plane, both
// methods, two resolutions each; orientation, principal directions, boundary flags, threads and
// bad input.
#include "PolySmoothTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkMeshCurvatures.h"
#include "vtkPointData.h"
#include "vtkReverseSense.h"
#include "vtkSMPTools.h"

#include <limits>

namespace
{
using namespace polysmooth_test;

constexpr double Pi = 3.14159265358979323846;

struct Exact
{
  double Mean, Gauss, Maximum, Minimum;
};

using Surface = std::function<std::array<double, 3>(double s, double t)>;

// Parametric lattice of @p nu points a row and @p nv rows, s in [0, 1) periodic, t in [0, 1]
// (or [0, 1) periodic when @p periodicT; nv must then be even). Odd rows are shifted by half a
// step, so every interior vertex has 6 neighbours forming a parallelogram lattice; triangles
// face along X_s x X_t.
vtkSmartPointer<vtkPolyData> MakeLattice(int nu, int nv, bool periodicT, const Surface& surface)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int k = 0; k < nv; ++k)
  {
    const double t = periodicT ? static_cast<double>(k) / nv : static_cast<double>(k) / (nv - 1);
    for (int i = 0; i < nu; ++i)
    {
      const std::array<double, 3> x = surface((i + 0.5 * (k % 2)) / nu, t);
      points->InsertNextPoint(x.data());
    }
  }
  vtkNew<vtkCellArray> polys;
  const int rows = periodicT ? nv : nv - 1;
  for (int k = 0; k < rows; ++k)
  {
    const vtkIdType row = k * nu, up = ((k + 1) % nv) * nu;
    for (int i = 0; i < nu; ++i)
    {
      const vtkIdType i1 = (i + 1) % nu;
      if (k % 2 == 0)
      {
        const vtkIdType a[3] = { row + i, row + i1, up + i }, b[3] = { row + i1, up + i1, up + i };
        polys->InsertNextCell(3, a);
        polys->InsertNextCell(3, b);
      }
      else
      {
        const vtkIdType a[3] = { row + i, up + i1, up + i }, b[3] = { row + i, row + i1, up + i1 };
        polys->InsertNextCell(3, a);
        polys->InsertNextCell(3, b);
      }
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  return vtkSmartPointer<vtkPolyData>(mesh.GetPointer());
}

// Open tube of radius r along z, near-equilateral triangles, length about 3 r.
vtkSmartPointer<vtkPolyData> MakeCylinder(double r, int nu)
{
  const double dz = std::sqrt(3.0) / 2.0 * 2.0 * Pi * r / nu;
  const int nv = static_cast<int>(std::lround(3.0 * r / dz)) + 1;
  const double length = (nv - 1) * dz;
  return MakeLattice(nu, nv, false, [=](double s, double t) {
    return std::array<double, 3>{ r * std::cos(2 * Pi * s), r * std::sin(2 * Pi * s),
      length * (t - 0.5) };
  });
}

// Torus around z, major radius R, tube radius r, outward normals.
vtkSmartPointer<vtkPolyData> MakeTorus(double R, double r, int nu, int nv)
{
  return MakeLattice(nu, nv, true, [=](double s, double t) {
    const double phi = 2 * Pi * s, theta = 2 * Pi * t;
    const double rho = R + r * std::cos(theta);
    return std::array<double, 3>{ rho * std::cos(phi), rho * std::sin(phi), r * std::sin(theta) };
  });
}

Exact SphereCurvature(double R)
{
  return { 1.0 / R, 1.0 / (R * R), 1.0 / R, 1.0 / R };
}

Exact CylinderCurvature(double r)
{
  return { 0.5 / r, 0.0, 1.0 / r, 0.0 };
}

Exact TorusCurvature(double R, double r, const double x[3])
{
  const double rho = std::sqrt(x[0] * x[0] + x[1] * x[1]);
  const double tube = 1.0 / r, around = (rho - R) / (r * rho); // cos(theta) / rho
  return { 0.5 * (tube + around), tube * around, std::max(tube, around), std::min(tube, around) };
}

vtkSmartPointer<vtkPolyData> Run(vtkPolyData* input, int method, int order = 2, int width = 2)
{
  vtkNew<vtkMeshCurvatures> filter;
  filter->SetInputData(input);
  filter->SetMethod(method);
  filter->SetFitOrder(order);
  filter->SetFitWidth(width);
  filter->Update();
  return vtkSmartPointer<vtkPolyData>(filter->GetOutput());
}

double Value(vtkPolyData* mesh, const char* name, vtkIdType p, int c = 0)
{
  vtkDataArray* array = mesh->GetPointData()->GetArray(name);
  return array ? array->GetComponent(p, c) : std::numeric_limits<double>::quiet_NaN();
}

bool IsBoundary(vtkPolyData* mesh, vtkIdType p)
{
  return Value(mesh, "BoundaryVertex", p) != 0.0;
}

// Largest errors of the four curvatures over the non-boundary points (or the boundary ones).
struct Errors
{
  double Mean = 0, Gauss = 0, Maximum = 0, Minimum = 0;
  vtkIdType Points = 0, NotFinite = 0;
};

Errors Measure(vtkPolyData* result, const std::function<Exact(const double*)>& exact,
  bool boundary = false)
{
  Errors e;
  for (vtkIdType p = 0; p < result->GetNumberOfPoints(); ++p)
  {
    if (IsBoundary(result, p) != boundary)
    {
      continue;
    }
    double x[3];
    result->GetPoint(p, x);
    const Exact ex = exact(x);
    const double h = Value(result, "Mean_Curvature", p), k = Value(result, "Gauss_Curvature", p),
                 k1 = Value(result, "Maximum_Curvature", p),
                 k2 = Value(result, "Minimum_Curvature", p);
    ++e.Points;
    if (!std::isfinite(h) || !std::isfinite(k) || !std::isfinite(k1) || !std::isfinite(k2))
    {
      ++e.NotFinite;
      continue;
    }
    e.Mean = std::max(e.Mean, std::abs(h - ex.Mean));
    e.Gauss = std::max(e.Gauss, std::abs(k - ex.Gauss));
    e.Maximum = std::max(e.Maximum, std::abs(k1 - ex.Maximum));
    e.Minimum = std::max(e.Minimum, std::abs(k2 - ex.Minimum));
  }
  return e;
}

void Report(Checker& check, const std::string& what, const Errors& e)
{
  check.Info(what +
    Format(": max errors H %.3g K %.3g", e.Mean, e.Gauss) +
    Format(" kmax %.3g kmin %.3g", e.Maximum, e.Minimum) +
    Format(" over %g points", static_cast<double>(e.Points)));
  check.Expect(e.NotFinite == 0,
    what + Format(": %g of the points have non-finite curvatures", double(e.NotFinite)));
}

// A shape at two resolutions. With h the mean edge length and kappa the curvature scale, every
// error must stay below C (h kappa)^2 times kappa (times kappa^2 for K): second order, the
// quadric fit's and the cotangent formula's on these regular meshes. The fitted errors must
// also fall by 0.7 at least when h is halved (first order would give 0.5, second 0.25).
struct Bounds
{
  double FittedMean = 2.0, FittedGauss = 4.0, OneRingMean = 0.1, OneRingGauss = 0.5;
};

void CheckShape(Checker& check, const std::string& name, vtkPolyData* coarse, vtkPolyData* fine,
  const std::function<Exact(const double*)>& exact, double kappa)
{
  const Bounds bounds;
  const double hc = MeanEdgeLength(coarse), hf = MeanEdgeLength(fine);
  check.Info(name +
    Format(": h kappa %.4g (coarse), %.4g (fine)", hc * kappa, hf * kappa));
  auto withinBounds = [&](const Errors& e, double h, double cMean, double cGauss,
                        const std::string& what) {
    const double s = (h * kappa) * (h * kappa);
    check.Expect(e.Mean <= cMean * s * kappa,
      what + Format(": H error %.3g above %.3g", e.Mean, cMean * s * kappa));
    check.Expect(e.Maximum <= cMean * s * kappa && e.Minimum <= cMean * s * kappa,
      what + Format(": kmax, kmin errors %.3g, %.3g above %.3g", e.Maximum, e.Minimum,
               cMean * s * kappa));
    check.Expect(e.Gauss <= cGauss * s * kappa * kappa,
      what + Format(": K error %.3g above %.3g", e.Gauss, cGauss * s * kappa * kappa));
  };

  const Errors fc = Measure(Run(coarse, vtkMeshCurvatures::FITTED), exact);
  const Errors ff = Measure(Run(fine, vtkMeshCurvatures::FITTED), exact);
  Report(check, name + " fitted coarse", fc);
  Report(check, name + " fitted fine", ff);
  withinBounds(fc, hc, bounds.FittedMean, bounds.FittedGauss, name + " fitted coarse");
  withinBounds(ff, hf, bounds.FittedMean, bounds.FittedGauss, name + " fitted fine");
  check.Expect(ff.Mean < 0.7 * fc.Mean, name + ": fitted H does not converge");
  check.Expect(ff.Maximum < 0.7 * fc.Maximum, name + ": fitted kmax does not converge");
  check.Expect(ff.Minimum < 0.7 * fc.Minimum, name + ": fitted kmin does not converge");
  check.Expect(ff.Gauss < 0.7 * fc.Gauss, name + ": fitted K does not converge");

  // The one-ring kmax, kmin come from sqrt(H^2 - K): where k_max = k_min (sphere) or K = 0
  // (cylinder), an O(eps) error in K becomes O(sqrt(eps)) in k, so only H and K are bounded.
  const Errors oc = Measure(Run(coarse, vtkMeshCurvatures::ONE_RING), exact);
  const Errors of = Measure(Run(fine, vtkMeshCurvatures::ONE_RING), exact);
  Report(check, name + " one-ring coarse", oc);
  Report(check, name + " one-ring fine", of);
  for (const auto& run : { std::make_pair(&oc, hc), std::make_pair(&of, hf) })
  {
    const double s = (run.second * kappa) * (run.second * kappa);
    check.Expect(run.first->Mean <= bounds.OneRingMean * s * kappa,
      name + Format(" one-ring: H error %.3g above %.3g", run.first->Mean,
               bounds.OneRingMean * s * kappa));
    check.Expect(run.first->Gauss <= bounds.OneRingGauss * s * kappa * kappa,
      name + Format(" one-ring: K error %.3g above %.3g", run.first->Gauss,
               bounds.OneRingGauss * s * kappa * kappa));
  }
}

void CheckAnalytic(Checker& check)
{
  const double R = 2.0;
  CheckShape(check, "sphere", MakeSphere(R, 3), MakeSphere(R, 4),
    [=](const double*) { return SphereCurvature(R); }, 1.0 / R);

  const double r = 1.5;
  CheckShape(check, "cylinder", MakeCylinder(r, 32), MakeCylinder(r, 64),
    [=](const double*) { return CylinderCurvature(r); }, 1.0 / r);

  const double major = 3.0, minor = 1.0;
  CheckShape(check, "torus", MakeTorus(major, minor, 60, 20), MakeTorus(major, minor, 120, 40),
    [=](const double* x) { return TorusCurvature(major, minor, x); }, 1.0 / minor);
}

// Noise of 5% of the edge length along the normal: the fitted values stay close to 1/R, the
// one-ring ones scatter (what the paper's curvature plots show).
void CheckNoise(Checker& check)
{
  const double R = 2.0;
  const auto sphere = MakeSphere(R, 4);
  const double h = MeanEdgeLength(sphere);
  const auto noisy = AddNoise(sphere, 0.05 * h, 7, [=](const double* x) {
    const double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    return std::array<double, 3>{ x[0] / l, x[1] / l, x[2] / l };
  });
  auto rmsError = [&](int method, int width) {
    const auto result = Run(noisy, method, 2, width);
    double sum = 0.0;
    for (vtkIdType p = 0; p < result->GetNumberOfPoints(); ++p)
    {
      const double e = Value(result, "Mean_Curvature", p) - 1.0 / R;
      sum += e * e;
    }
    return std::sqrt(sum / result->GetNumberOfPoints()) * R;
  };
  const double oneRing = rmsError(vtkMeshCurvatures::ONE_RING, 2);
  const double fitted = rmsError(vtkMeshCurvatures::FITTED, 2);
  const double wide = rmsError(vtkMeshCurvatures::FITTED, 4);
  check.Info(Format("noisy sphere: relative RMS error of H: one-ring %.3g, fitted %.3g, fitted "
                    "over 4 rings %.3g",
    oneRing, fitted, wide));
  // The fit's noise falls as sigma / radius^2: a wider neighbourhood averages it out.
  check.Expect(wide < 0.5 * fitted, "noisy sphere: 4 rings must halve the error of 2 rings");
  check.Expect(fitted < 0.25 * oneRing,
    "noisy sphere: the fitted method must be far less sensitive to noise");
}

// Meyer et al.'s mixed areas tile the surface, obtuse triangles included: on a closed mesh
// the areas A_i = (2 pi - angle sum_i) / K_i add up to the mesh area. A sphere with tangential
// jitter has plenty of obtuse triangles.
void CheckMixedAreas(Checker& check)
{
  const double R = 2.0;
  const auto sphere = MakeSphere(R, 3);
  const double h = MeanEdgeLength(sphere);
  vtkNew<vtkPolyData> jittered;
  jittered->DeepCopy(sphere);
  Gaussian g(11);
  for (vtkIdType p = 0; p < jittered->GetNumberOfPoints(); ++p)
  {
    double x[3];
    jittered->GetPoint(p, x);
    for (double& c : x)
    {
      c += 0.2 * h * g.Next();
    }
    const double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    jittered->GetPoints()->SetPoint(p, R * x[0] / l, R * x[1] / l, R * x[2] / l);
  }
  const vtkIdType n = jittered->GetNumberOfPoints();
  std::vector<double> angleSum(n, 0.0);
  double area = 0.0;
  vtkIdType obtuse = 0;
  vtkIdType size;
  const vtkIdType* ids;
  vtkCellArray* polys = jittered->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
  {
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      jittered->GetPoint(ids[k], x[k]);
    }
    bool isObtuse = false;
    for (int k = 0; k < 3; ++k)
    {
      const double* a = x[k];
      const double* b = x[(k + 1) % 3];
      const double* c = x[(k + 2) % 3];
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      const double w[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0] };
      const double cross = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      const double dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      angleSum[ids[k]] += std::atan2(cross, dot);
      isObtuse = isObtuse || dot < 0.0;
      if (k == 0)
      {
        area += 0.5 * cross;
      }
    }
    obtuse += isObtuse ? 1 : 0;
  }
  const auto result = Run(jittered, vtkMeshCurvatures::ONE_RING);
  double sum = 0.0;
  vtkIdType usable = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    const double k = Value(result, "Gauss_Curvature", p);
    if (std::isfinite(k) && k != 0.0)
    {
      sum += (2.0 * Pi - angleSum[p]) / k;
      ++usable;
    }
  }
  check.Info(Format("jittered sphere: %g obtuse triangles; sum of mixed areas %.12g, mesh area "
                    "%.12g",
    double(obtuse), sum, area));
  check.Expect(obtuse > 50, "jittered sphere: the test needs obtuse triangles");
  check.Expect(usable == n, "jittered sphere: every vertex needs a non-zero Gauss curvature");
  check.Near(sum, area, 1e-9 * area, "jittered sphere: mixed areas must tile the surface");
}

// The apex of a pyramid over a regular n-gon, worked out by hand: apex angle theta, base
// angles beta = (pi - theta) / 2; the mixed area is n A_T / 2 when theta is obtuse, the
// Voronoi n e^2 cot(beta) / 4 otherwise; K = (2 pi - n theta) / A, H = n z cot(beta) / (2 A).
void CheckPyramidApex(Checker& check)
{
  for (const auto& shape : { std::make_pair(3, 0.2), std::make_pair(6, 0.3) })
  {
    const int n = shape.first;
    const double z = shape.second;
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->InsertNextPoint(0.0, 0.0, z);
    vtkNew<vtkCellArray> cells;
    for (int k = 0; k < n; ++k)
    {
      points->InsertNextPoint(std::cos(2 * Pi * k / n), std::sin(2 * Pi * k / n), 0.0);
      const vtkIdType tri[3] = { 0, 1 + k, 1 + (k + 1) % n };
      cells->InsertNextCell(3, tri);
    }
    vtkNew<vtkPolyData> pyramid;
    pyramid->SetPoints(points);
    pyramid->SetPolys(cells);
    const double e2 = 1.0 + z * z;
    const double theta = std::acos((std::cos(2 * Pi / n) + z * z) / e2);
    const double cotBeta = 1.0 / std::tan((Pi - theta) / 2);
    const double area = theta > Pi / 2 ? n * 0.25 * e2 * std::sin(theta) : n * e2 * cotBeta / 4;
    const double gauss = (2 * Pi - n * theta) / area, mean = n * z * cotBeta / (2 * area);
    const auto result = Run(pyramid, vtkMeshCurvatures::ONE_RING);
    const std::string what =
      Format("pyramid, n = %g, ", n) + (theta > Pi / 2 ? "obtuse" : "acute") + " apex";
    check.Near(Value(result, "Mean_Curvature", 0), mean, 1e-12 * mean, what + ": H");
    check.Near(Value(result, "Gauss_Curvature", 0), gauss, 1e-12 * gauss, what + ": K");
    check.Expect(std::isnan(Value(result, "Mean_Curvature", 1)), what + ": base vertex NaN");
  }
}

// Reversing every polygon negates H, kmax and kmin (swapping them) and keeps K.
void CheckOrientation(Checker& check, vtkPolyData* mesh, const char* name)
{
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(mesh);
  reverse->ReverseCellsOn();
  reverse->ReverseNormalsOff();
  reverse->Update();
  for (int method : { vtkMeshCurvatures::ONE_RING, vtkMeshCurvatures::FITTED })
  {
    const auto a = Run(mesh, method);
    const auto b = Run(reverse->GetOutput(), method);
    double worst = 0.0, scale = 0.0;
    vtkIdType compared = 0, positive = 0;
    for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
    {
      const double h = Value(a, "Mean_Curvature", p);
      if (!std::isfinite(h))
      {
        continue;
      }
      ++compared;
      positive += h > 0.0 ? 1 : 0;
      scale = std::max(scale, std::abs(h));
      worst = std::max(worst, std::abs(Value(b, "Mean_Curvature", p) + h));
      worst = std::max(
        worst, std::abs(Value(b, "Gauss_Curvature", p) - Value(a, "Gauss_Curvature", p)));
      worst = std::max(
        worst, std::abs(Value(b, "Maximum_Curvature", p) + Value(a, "Minimum_Curvature", p)));
      worst = std::max(
        worst, std::abs(Value(b, "Minimum_Curvature", p) + Value(a, "Maximum_Curvature", p)));
    }
    const std::string what = std::string(name) +
      (method == vtkMeshCurvatures::FITTED ? " fitted" : " one-ring") + " reversed";
    check.Expect(compared > a->GetNumberOfPoints() / 2, what + ": too few finite values");
    check.Expect(positive == compared, what + ": H > 0 expected everywhere with outward normals");
    check.Near(worst, 0.0, 1e-9 * scale, what + ": -H, K, -kmin, -kmax expected");
  }
}

// Open cylinder: boundary rows flagged, NaN for the one-ring there, fitted values at the
// boundary still usable; principal directions along the circumference and the axis.
void CheckCylinderDetails(Checker& check)
{
  const double r = 1.5;
  const int nu = 64;
  const auto mesh = MakeCylinder(r, nu);
  const auto oneRing = Run(mesh, vtkMeshCurvatures::ONE_RING);
  const auto fitted = Run(mesh, vtkMeshCurvatures::FITTED);
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkIdType flagged = 0, nanOnBoundary = 0, nanInside = 0, flaggedOffRim = 0;
  double zmin = 1e300, zmax = -1e300;
  for (vtkIdType p = 0; p < n; ++p)
  {
    zmin = std::min(zmin, mesh->GetPoint(p)[2]);
    zmax = std::max(zmax, mesh->GetPoint(p)[2]);
  }
  for (vtkIdType p = 0; p < n; ++p)
  {
    const double z = mesh->GetPoint(p)[2];
    const bool rim = z == zmin || z == zmax;
    const bool isNan = std::isnan(Value(oneRing, "Mean_Curvature", p));
    if (IsBoundary(oneRing, p))
    {
      ++flagged;
      flaggedOffRim += rim ? 0 : 1;
      nanOnBoundary += isNan ? 1 : 0;
    }
    else
    {
      nanInside += isNan ? 1 : 0;
    }
  }
  check.Expect(flagged == 2 * nu, Format("cylinder: %g boundary vertices, expected %g",
                                    double(flagged), 2.0 * nu));
  check.Expect(flaggedOffRim == 0, "cylinder: vertices off the rims flagged as boundary");
  check.Expect(nanOnBoundary == flagged, "cylinder: one-ring values at the boundary must be NaN");
  check.Expect(nanInside == 0, "cylinder: one-ring values inside must be finite");
  vtkNew<vtkMeshCurvatures> counter;
  counter->SetInputData(mesh);
  counter->SetMethodToOneRing();
  counter->Update();
  check.Expect(counter->GetNumberOfBoundaryVertices() == 2 * nu &&
      counter->GetNumberOfUndefinedVertices() == 2 * nu,
    "cylinder: boundary and undefined counts of the one-ring method");
  check.Expect(Value(counter->GetOutput(), "BoundaryVertex", 0) == 1.0 &&
      counter->GetOutput()->GetPointData()->GetArray("Maximum_Direction") == nullptr,
    "cylinder: one-ring method has BoundaryVertex and no directions");
  check.Expect(counter->GetOutput()->GetPointData()->GetScalars() ==
      counter->GetOutput()->GetPointData()->GetArray("Mean_Curvature"),
    "Mean_Curvature must be the active scalars");

  // Fitted at the boundary: one-sided fits, finite and within 5% of 1/(2r) for H.
  const Errors rim =
    Measure(fitted, [=](const double*) { return CylinderCurvature(r); }, /*boundary=*/true);
  Report(check, "cylinder fitted at the boundary", rim);
  check.Expect(rim.Points == 2 * nu, "cylinder: fitted boundary points");
  check.Expect(rim.Mean < 0.05 / r, "cylinder: fitted H at the boundary within 5%");

  double worstMin = 0.0, worstMax = 0.0;
  vtkIdType checked = 0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    if (IsBoundary(fitted, p))
    {
      continue;
    }
    double x[3];
    mesh->GetPoint(p, x);
    const double circumference[3] = { -x[1] / r, x[0] / r, 0.0 };
    double dmax[3], dmin[3];
    for (int c = 0; c < 3; ++c)
    {
      dmax[c] = Value(fitted, "Maximum_Direction", p, c);
      dmin[c] = Value(fitted, "Minimum_Direction", p, c);
    }
    const double alongMax =
      std::abs(dmax[0] * circumference[0] + dmax[1] * circumference[1] + dmax[2] * 0.0);
    const double alongMin = std::abs(dmin[2]);
    worstMax = std::max(worstMax, std::acos(std::min(1.0, alongMax)));
    worstMin = std::max(worstMin, std::acos(std::min(1.0, alongMin)));
    ++checked;
  }
  check.Info(Format("cylinder fitted directions: worst angle to the circumference %.3g deg, to "
                    "the axis %.3g deg",
    worstMax * 180 / Pi, worstMin * 180 / Pi));
  check.Expect(checked > 0 && worstMax < 1.0 * Pi / 180 && worstMin < 1.0 * Pi / 180,
    "cylinder: principal directions within 1 degree of the circumference and the axis");
}

// A tilted plane: zero everywhere (fitted), zero inside and NaN on the border (one-ring).
void CheckPlane(Checker& check)
{
  const int n = 21;
  const auto plane =
    MakeHeightField(n, n, 0.1, [](double x, double y) { return 0.3 * x - 0.2 * y + 1.0; });
  for (int method : { vtkMeshCurvatures::ONE_RING, vtkMeshCurvatures::FITTED })
  {
    for (int order = 2; order <= (method == vtkMeshCurvatures::FITTED ? 4 : 2); ++order)
    {
      const auto result = Run(plane, method, order);
      double worst = 0.0, worstPrincipal = 0.0;
      vtkIdType finite = 0, flagged = 0;
      for (vtkIdType p = 0; p < result->GetNumberOfPoints(); ++p)
      {
        flagged += IsBoundary(result, p) ? 1 : 0;
        const double h = Value(result, "Mean_Curvature", p);
        if (std::isfinite(h))
        {
          ++finite;
          worst = std::max({ worst, std::abs(h), std::abs(Value(result, "Gauss_Curvature", p)) });
          worstPrincipal = std::max({ worstPrincipal,
            std::abs(Value(result, "Maximum_Curvature", p)),
            std::abs(Value(result, "Minimum_Curvature", p)) });
        }
      }
      const std::string what = method == vtkMeshCurvatures::FITTED
        ? Format("plane fitted order %g", order)
        : std::string("plane one-ring");
      check.Expect(flagged == 4 * (n - 1), what + ": border vertices flagged");
      check.Near(worst, 0.0, 1e-9, what + ": H and K of a plane");
      // One-ring k = H +- sqrt(H^2 - K) turns a roundoff K into sqrt(roundoff): 1e-6 / h.
      check.Near(worstPrincipal, 0.0, method == vtkMeshCurvatures::FITTED ? 1e-9 : 1e-5,
        what + ": kmax, kmin of a plane");
      const vtkIdType expected = method == vtkMeshCurvatures::FITTED ? n * n : (n - 2) * (n - 2);
      check.Expect(finite == expected, what + Format(": %g finite values, expected %g",
                                         double(finite), double(expected)));
    }
  }

  // Quads: the one-ring method splits them into fans; the angle deficit must still be zero.
  vtkNew<vtkPolyData> quads;
  quads->SetPoints(plane->GetPoints());
  vtkNew<vtkCellArray> cells;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i, q[4] = { a, a + 1, a + 1 + n, a + n };
      cells->InsertNextCell(4, q);
    }
  }
  quads->SetPolys(cells);
  const auto result = Run(quads, vtkMeshCurvatures::ONE_RING);
  double worst = 0.0;
  vtkIdType finite = 0;
  for (vtkIdType p = 0; p < result->GetNumberOfPoints(); ++p)
  {
    const double k = Value(result, "Gauss_Curvature", p), h = Value(result, "Mean_Curvature", p);
    if (std::isfinite(k) && std::isfinite(h))
    {
      worst = std::max({ worst, std::abs(k), std::abs(h) });
      ++finite;
    }
  }
  check.Expect(finite == (n - 2) * (n - 2), "quad plane one-ring: interior values finite");
  check.Near(worst, 0.0, 1e-9, "quad plane one-ring: curvature of a plane");
}

// Results must not depend on the number of threads.
void CheckThreads(Checker& check)
{
  const auto mesh = MakeTorus(3.0, 1.0, 60, 20);
  for (int method : { vtkMeshCurvatures::ONE_RING, vtkMeshCurvatures::FITTED })
  {
    vtkSmartPointer<vtkPolyData> one, many;
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1 }, [&]() { one = Run(mesh, method, 3); });
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 4 }, [&]() { many = Run(mesh, method, 3); });
    vtkIdType differences = 0;
    for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
    {
      for (const char* name : { "Mean_Curvature", "Gauss_Curvature", "Maximum_Direction" })
      {
        const double a = Value(one, name, p), b = Value(many, name, p);
        differences += (a == b || (std::isnan(a) && std::isnan(b))) ? 0 : 1;
      }
    }
    check.Expect(differences == 0, "results differ between 1 and 4 threads");
  }
}

// Counts the warnings and errors of an object, silencing them.
struct Messages
{
  int Warnings = 0;
  int Errors = 0;
  std::string Last;
  vtkNew<vtkCallbackCommand> Command;

  explicit Messages(vtkObject* object)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* data, void* text) {
      Messages* self = static_cast<Messages*>(data);
      (event == vtkCommand::WarningEvent ? self->Warnings : self->Errors)++;
      self->Last = text ? static_cast<const char*>(text) : "";
    });
    object->AddObserver(vtkCommand::WarningEvent, this->Command);
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
  }
};

void CheckBadInput(Checker& check)
{
  auto hasArrays = [](vtkPolyData* out, vtkIdType n) {
    for (const char* name : { "Mean_Curvature", "Gauss_Curvature", "Maximum_Curvature",
           "Minimum_Curvature", "Maximum_Direction", "Minimum_Direction", "BoundaryVertex" })
    {
      vtkDataArray* array = out->GetPointData()->GetArray(name);
      if (!array || array->GetNumberOfTuples() != n)
      {
        return false;
      }
    }
    return true;
  };

  {
    vtkNew<vtkPolyData> empty;
    vtkNew<vtkMeshCurvatures> filter;
    Messages messages(filter);
    filter->SetInputData(empty);
    filter->Update();
    check.Expect(messages.Warnings == 1, "empty input: one warning expected");
    check.Expect(filter->GetOutput()->GetNumberOfPoints() == 0 &&
        hasArrays(filter->GetOutput(), 0),
      "empty input: empty output with (empty) arrays");
  }
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> verts;
    for (vtkIdType p = 0; p < 10; ++p)
    {
      points->InsertNextPoint(p, 0.5 * p, 0.0);
      verts->InsertNextCell(1, &p);
    }
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(points);
    cloud->SetVerts(verts);
    vtkNew<vtkMeshCurvatures> filter;
    Messages messages(filter);
    filter->SetInputData(cloud);
    filter->Update();
    vtkPolyData* out = filter->GetOutput();
    check.Expect(messages.Warnings == 1 && messages.Last.find("no polygons") != std::string::npos,
      "no polygons: a warning naming the problem expected");
    check.Expect(out->GetNumberOfPoints() == 10 && out->GetNumberOfVerts() == 10 &&
        hasArrays(out, 10) && filter->GetNumberOfUndefinedVertices() == 10 &&
        std::isnan(Value(out, "Mean_Curvature", 3)),
      "no polygons: input copied, NaN curvatures");
  }
  {
    // Two triangles: 4 points, too few for a quadric, and no interior vertex.
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    points->InsertNextPoint(1, 0, 0);
    points->InsertNextPoint(1, 1, 0.2);
    points->InsertNextPoint(0, 1, 0);
    vtkNew<vtkCellArray> cells;
    const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 0, 2, 3 };
    cells->InsertNextCell(3, a);
    cells->InsertNextCell(3, b);
    vtkNew<vtkPolyData> tiny;
    tiny->SetPoints(points);
    tiny->SetPolys(cells);
    for (int method : { vtkMeshCurvatures::ONE_RING, vtkMeshCurvatures::FITTED })
    {
      vtkNew<vtkMeshCurvatures> filter;
      Messages messages(filter);
      filter->SetInputData(tiny);
      filter->SetMethod(method);
      filter->Update();
      check.Expect(messages.Warnings == 1 && filter->GetNumberOfUndefinedVertices() == 4 &&
          filter->GetNumberOfBoundaryVertices() == 4,
        "two triangles: NaN everywhere (no fit of order 2, no closed fan), one warning");
    }
  }
  {
    // Two cones touching at their apex: every edge there is used twice, yet the faces around
    // the apex form two fans, so it is no place for the one-ring operators.
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0, 0, 0);
    vtkNew<vtkCellArray> cells;
    for (int side = 0; side < 2; ++side)
    {
      for (int k = 0; k < 5; ++k)
      {
        points->InsertNextPoint(std::cos(2 * Pi * k / 5), std::sin(2 * Pi * k / 5), side ? -1 : 1);
      }
      for (vtkIdType k = 0; k < 5; ++k)
      {
        const vtkIdType a = 1 + 5 * side + k, b = 1 + 5 * side + (k + 1) % 5;
        const vtkIdType tri[3] = { 0, side ? b : a, side ? a : b };
        cells->InsertNextCell(3, tri);
      }
    }
    vtkNew<vtkPolyData> bowtie;
    bowtie->SetPoints(points);
    bowtie->SetPolys(cells);
    vtkNew<vtkMeshCurvatures> filter;
    Messages messages(filter);
    filter->SetInputData(bowtie);
    filter->SetMethodToOneRing();
    filter->Update();
    vtkPolyData* result = filter->GetOutput();
    check.Expect(IsBoundary(result, 0) && std::isnan(Value(result, "Mean_Curvature", 0)),
      "two fans at one vertex: flagged in BoundaryVertex, NaN one-ring values");
    check.Expect(messages.Warnings == 1 && messages.Last.find("Every vertex") != std::string::npos,
      "two cones: a warning that no vertex has a closed fan");
  }
  {
    // One point with NaN coordinates on a sphere.
    const double R = 2.0;
    const auto sphere = MakeSphere(R, 3);
    vtkNew<vtkPolyData> broken;
    broken->DeepCopy(sphere);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    broken->GetPoints()->SetPoint(0, nan, nan, nan);
    for (int method : { vtkMeshCurvatures::ONE_RING, vtkMeshCurvatures::FITTED })
    {
      vtkNew<vtkMeshCurvatures> filter;
      Messages messages(filter);
      filter->SetInputData(broken);
      filter->SetMethod(method);
      filter->Update();
      vtkPolyData* out = filter->GetOutput();
      check.Expect(messages.Warnings >= 1 && messages.Errors == 0, "NaN point: warning expected");
      check.Expect(std::isnan(Value(out, "Mean_Curvature", 0)), "NaN point: NaN curvature there");
      // Its 5 neighbours lose a face each: boundary; the rest stays close to 1/R.
      const Errors e = Measure(out, [=](const double*) { return SphereCurvature(R); });
      check.Expect(filter->GetNumberOfBoundaryVertices() == 5, "NaN point: 5 boundary vertices");
      check.Expect(e.NotFinite == 1 && e.Mean < 0.05 / R,
        "NaN point: finite, accurate values elsewhere");
      check.Expect(filter->GetNumberOfUndefinedVertices() ==
          (method == vtkMeshCurvatures::FITTED ? 1 : 6),
        "NaN point: undefined count");
    }
  }
  {
    // A vertex collapsed onto its neighbour: zero-area triangles on a plane.
    const int n = 11;
    const auto plane = MakeHeightField(n, n, 0.1, [](double, double) { return 0.0; });
    vtkNew<vtkPolyData> collapsed;
    collapsed->DeepCopy(plane);
    const vtkIdType p = 5 * n + 5, q = p + 1;
    collapsed->GetPoints()->SetPoint(p, collapsed->GetPoint(q));
    // Vertices of the zero-area triangles, found directly.
    std::vector<char> degenerate(collapsed->GetNumberOfPoints(), 0);
    vtkIdType zeroArea = 0;
    {
      vtkIdType size;
      const vtkIdType* ids;
      vtkCellArray* polys = collapsed->GetPolys();
      for (polys->InitTraversal(); polys->GetNextCell(size, ids);)
      {
        double a[3], b[3], c[3];
        collapsed->GetPoint(ids[0], a);
        collapsed->GetPoint(ids[1], b);
        collapsed->GetPoint(ids[2], c);
        const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        if (std::abs(area) < 1e-14)
        {
          ++zeroArea;
          for (int k = 0; k < 3; ++k)
          {
            degenerate[ids[k]] = 1;
          }
        }
      }
    }
    check.Expect(zeroArea >= 2, "collapsed vertex: test mesh has zero-area triangles");
    for (int method : { vtkMeshCurvatures::ONE_RING, vtkMeshCurvatures::FITTED })
    {
      vtkNew<vtkMeshCurvatures> filter;
      Messages messages(filter);
      filter->SetInputData(collapsed);
      filter->SetMethod(method);
      filter->Update();
      vtkPolyData* out = filter->GetOutput();
      check.Expect(messages.Warnings >= 1 && messages.Errors == 0,
        "degenerate triangles: warning expected");
      vtkIdType wrong = 0;
      double worst = 0.0;
      for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
      {
        const double h = Value(out, "Mean_Curvature", v), k = Value(out, "Gauss_Curvature", v);
        const bool expectNan = method == vtkMeshCurvatures::ONE_RING &&
          (degenerate[v] || IsBoundary(out, v));
        wrong += std::isnan(h) != expectNan ? 1 : 0;
        if (std::isfinite(h))
        {
          worst = std::max({ worst, std::abs(h), std::abs(k) });
        }
      }
      check.Expect(wrong == 0, "degenerate triangles: NaN exactly at the expected vertices");
      check.Near(worst, 0.0, 1e-9, "degenerate triangles: the plane still has zero curvature");
    }
  }
}

} // namespace

int TestMeshCurvatures(int, char*[])
{
  Checker check("TestMeshCurvatures");
  CheckAnalytic(check);
  CheckNoise(check);
  CheckMixedAreas(check);
  CheckPyramidApex(check);
  CheckOrientation(check, MakeSphere(2.0, 3), "sphere");
  CheckOrientation(check, MakeTorus(3.0, 1.0, 60, 20), "torus");
  CheckCylinderDetails(check);
  CheckPlane(check);
  CheckThreads(check);
  CheckBadInput(check);

  vtkNew<vtkMeshCurvatures> filter;
  std::ostringstream os;
  filter->Print(os);
  check.Expect(os.str().find("FitWidth: 2") != std::string::npos &&
      os.str().find("ErosionAngle: 180") != std::string::npos &&
      os.str().find("Method: Fitted") != std::string::npos,
    "PrintSelf and defaults");
  return check.Result();
}
