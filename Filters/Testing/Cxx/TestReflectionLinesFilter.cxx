// vtkReflectionLinesFilter against closed-form reflection lines: planes, cylinders, C1 and C2
// joins, noise, and bad input.
#include "vtkReflectionLinesFilter.h"

#include "PolySmoothTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using polysmooth_test::Checker;
using polysmooth_test::Format;

constexpr double Pi = 3.14159265358979323846;

// Counts the errors and warnings a filter reports, keeping the last message.
struct MessageCounter
{
  int Errors = 0;
  int Warnings = 0;
  std::string Last;
  vtkNew<vtkCallbackCommand> Command;

  explicit MessageCounter(vtkObject* object)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long event, void* client, void* data) {
      auto* self = static_cast<MessageCounter*>(client);
      (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings)++;
      // The text after "vtkXxx (0x...): ", without the trailing blank lines.
      std::string text = data ? static_cast<const char*>(data) : "";
      const size_t start = text.find("): ");
      text = start == std::string::npos ? text : text.substr(start + 3);
      self->Last = text.substr(0, text.find_last_not_of('\n') + 1);
    });
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    object->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
};

double Value(vtkPolyData* out, const char* name, vtkIdType p, int component = 0)
{
  return out->GetPointData()->GetArray(name)->GetComponent(p, component);
}

/// a - b reduced to (-period/2, period/2]: phases agree up to whole turns of the frame.
double WrappedDifference(double a, double b, double period)
{
  const double d = a - b;
  return d - period * std::round(d / period);
}

/// Independent transcription of the header's model: phase of the ray d reflected about n.
double ExpectedPhase(const double view[3], const double light[3], const double d[3],
  const double n[3], int stripes)
{
  auto dot = [](const double* a, const double* b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  const double vl = std::sqrt(dot(view, view)), ll = std::sqrt(dot(light, light));
  const double v[3] = { view[0] / vl, view[1] / vl, view[2] / vl };
  const double l[3] = { light[0] / ll, light[1] / ll, light[2] / ll };
  double a[3] = { -v[0], -v[1], -v[2] };
  const double al = dot(a, l);
  for (int c = 0; c < 3; ++c)
  {
    a[c] -= al * l[c];
  }
  const double an = std::sqrt(dot(a, a));
  for (double& c : a)
  {
    c /= an;
  }
  const double b[3] = { l[1] * a[2] - l[2] * a[1], l[2] * a[0] - l[0] * a[2],
    l[0] * a[1] - l[1] * a[0] };
  const double nn = std::sqrt(dot(n, n));
  const double u[3] = { n[0] / nn, n[1] / nn, n[2] / nn };
  const double dn = dot(d, u);
  const double r[3] = { d[0] - 2 * dn * u[0], d[1] - 2 * dn * u[1], d[2] - 2 * dn * u[2] };
  return stripes * std::atan2(dot(r, b), dot(r, a)) / (2.0 * Pi);
}

/// Open tube of radius @p radius around the z axis, @p around points per ring and rows one
/// edge length apart; "Normals" holds the exact unit normals (not active).
vtkSmartPointer<vtkPolyData> MakeCylinder(double radius, int around, int rows)
{
  const double h = 2.0 * Pi * radius / around;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  for (int j = 0; j < rows; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const double t = 2.0 * Pi * i / around;
      points->InsertNextPoint(radius * std::cos(t), radius * std::sin(t), j * h);
      normals->InsertNextTuple3(std::cos(t), std::sin(t), 0.0);
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int j = 0; j + 1 < rows; ++j)
  {
    for (int i = 0; i < around; ++i)
    {
      const vtkIdType a = j * around + i, b = j * around + (i + 1) % around, c = b + around,
                      d = a + around;
      const vtkIdType t1[3] = { a, b, c }, t2[3] = { a, c, d };
      const vtkIdType t3[3] = { a, b, d }, t4[3] = { b, c, d };
      polys->InsertNextCell(3, (i + j) % 2 ? t1 : t3);
      polys->InsertNextCell(3, (i + j) % 2 ? t2 : t4);
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);
  mesh->GetPointData()->AddArray(normals);
  return vtkSmartPointer<vtkPolyData>(mesh.GetPointer());
}

/// One execution of the filter: its output and what it reported.
struct Result
{
  vtkSmartPointer<vtkPolyData> Output;
  int Errors = 0;
  int Warnings = 0;
  std::string Message;
  vtkIdType Undefined = 0;
  vtkIdType Unfitted = 0;

  double Phase(vtkIdType p) const { return Value(this->Output, "ReflectionPhase", p); }
  double Stripe(vtkIdType p) const { return Value(this->Output, "ReflectionStripe", p); }
};

Result Execute(vtkPolyData* mesh, const std::function<void(vtkReflectionLinesFilter*)>& configure)
{
  vtkNew<vtkReflectionLinesFilter> filter;
  MessageCounter messages(filter);
  filter->SetInputData(mesh);
  configure(filter);
  filter->Update();
  Result result;
  result.Output = filter->GetOutput();
  result.Errors = messages.Errors;
  result.Warnings = messages.Warnings;
  result.Message = messages.Last;
  result.Undefined = filter->GetNumberOfUndefinedPoints();
  result.Unfitted = filter->GetNumberOfUnfittedPoints();
  return result;
}

/// Sets view direction, light direction, stripe count and normal source.
std::function<void(vtkReflectionLinesFilter*)> Setup(
  const double view[3], const double light[3], int stripes, int normals)
{
  const std::vector<double> v(view, view + 3), l(light, light + 3);
  return [=](vtkReflectionLinesFilter* filter) {
    filter->SetViewDirection(v[0], v[1], v[2]);
    filter->SetLightDirection(l[0], l[1], l[2]);
    filter->SetStripeCount(stripes);
    filter->SetNormalSource(normals);
  };
}

constexpr int Mesh = vtkReflectionLinesFilter::MESH_NORMALS;
constexpr int Fitted = vtkReflectionLinesFilter::FITTED_NORMALS;

// Planes: one constant phase under a constant view direction, its closed-form value, and a
// phase that follows the view rays from a camera position.
void TestPlanes(Checker& check)
{
  // Mirror z = y tan(psi) seen straight down, light lines along x: A = z, B = x cross z = -y,
  // n = (0, -sin psi, cos psi), r = (0, -sin 2 psi, cos 2 psi), so phi = 2 psi and the phase is
  // N psi / pi: 2.25 for N = 36, psi = 11.25 degrees, in a white band.
  const double psi = 11.25 * Pi / 180.0;
  vtkSmartPointer<vtkPolyData> tilted = polysmooth_test::MakeHeightField(
    11, 11, 0.1, [&](double, double y) { return std::tan(psi) * y; }, -0.5, -0.5);
  const double down[3] = { 0.0, 0.0, -1.0 }, alongX[3] = { 1.0, 0.0, 0.0 };
  for (int source : { Mesh, Fitted })
  {
    const Result r = Execute(tilted, Setup(down, alongX, 36, source));
    double worst = 0.0;
    bool stripes = true;
    for (vtkIdType p = 0; p < tilted->GetNumberOfPoints(); ++p)
    {
      worst = std::max(worst, std::abs(r.Phase(p) - 2.25));
      stripes = stripes && r.Stripe(p) == 1.0;
    }
    const std::string what = source == Mesh ? "mesh normals" : "fitted normals";
    check.Info(Format("tilted mirror: max |phase - 2.25| = %.3g", worst) + " (" + what + ")");
    check.Expect(worst <= 1e-12, "tilted mirror phase is N psi / pi at every vertex, " + what);
    check.Expect(stripes, "tilted mirror: every vertex in the white band, " + what);
    check.Expect(r.Errors == 0 && r.Warnings == 0 && r.Undefined == 0,
      "tilted mirror: no message and no undefined point, " + what);
    check.Expect(r.Output->GetPointData()->GetScalars() ==
        r.Output->GetPointData()->GetArray("ReflectionStripe"),
      "ReflectionStripe is the active scalars");
  }

  // Oblique plane, oblique view, oblique light lines: one phase, the model's, whichever
  // normals, and with active normals of either orientation.
  vtkSmartPointer<vtkPolyData> plane = polysmooth_test::MakeHeightField(
    15, 12, 0.07, [](double x, double y) { return 0.3 * x - 0.2 * y; }, -0.4, -0.3);
  const double view[3] = { 0.2, -0.1, -1.0 }, light[3] = { 1.0, 0.3, 0.2 };
  const double normal[3] = { -0.3, 0.2, 1.0 };
  const double vl = std::sqrt(0.2 * 0.2 + 0.1 * 0.1 + 1.0);
  const double d[3] = { view[0] / vl, view[1] / vl, view[2] / vl };
  const double expected = ExpectedPhase(view, light, d, normal, 17);
  check.Info(Format("oblique plane: expected phase %.12g", expected));
  vtkNew<vtkPolyData> withNormals;
  withNormals->DeepCopy(plane);
  vtkNew<vtkFloatArray> normals; // single precision on purpose: any array type is read
  normals->SetName("Flipped");
  normals->SetNumberOfComponents(3);
  const double nl = std::sqrt(0.09 + 0.04 + 1.0);
  for (vtkIdType p = 0; p < plane->GetNumberOfPoints(); ++p)
  {
    // Flipped and not of unit length: neither matters.
    normals->InsertNextTuple3(2.0 * 0.3 / nl, -2.0 * 0.2 / nl, -2.0 / nl);
  }
  withNormals->GetPointData()->SetNormals(normals);
  struct Case
  {
    vtkPolyData* Mesh;
    int Source;
    double Tolerance;
    const char* What;
  };
  const Case cases[] = { { plane, Mesh, 1e-12, "angle-weighted normals" },
    { plane, Fitted, 1e-12, "fitted normals" },
    { withNormals, Mesh, 1e-6, "flipped float active normals" } };
  for (const Case& c : cases)
  {
    const Result r = Execute(c.Mesh, [&](vtkReflectionLinesFilter* f) {
      Setup(view, light, 17, c.Source)(f);
      f->GenerateReflectedDirectionOn();
    });
    double lo = 1e300, hi = -1e300, worstR = 0.0;
    for (vtkIdType p = 0; p < plane->GetNumberOfPoints(); ++p)
    {
      lo = std::min(lo, r.Phase(p));
      hi = std::max(hi, r.Phase(p));
      double rr = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        rr += std::pow(Value(r.Output, "ReflectedDirection", p, k), 2);
      }
      worstR = std::max(worstR, std::abs(rr - 1.0));
    }
    check.Info(Format("oblique plane: phase in [%.12g, %.12g], spread %.3g", lo, hi, hi - lo) +
      " (" + c.What + ")");
    check.Expect(hi - lo <= c.Tolerance, std::string("plane has a constant phase, ") + c.What);
    check.Near(lo, expected, c.Tolerance, std::string("plane phase is the model's, ") + c.What);
    check.Near(r.Stripe(0), expected - std::floor(expected) < 0.5 ? 1.0 : 0.0, 0.0,
      std::string("plane stripe from its phase, ") + c.What);
    check.Expect(worstR <= 1e-6, std::string("ReflectedDirection is a unit vector, ") + c.What);
  }
  check.Expect(plane->GetPointData()->GetNumberOfArrays() == 0 &&
      withNormals->GetPointData()->GetNumberOfArrays() == 1,
    "the input is not modified");

  // Perspective: mirror z = 0 with camera C = (0.3, -0.2, 2) and view axis -z, light lines
  // along x. d = (x - C) / rho, r = (d_x, d_y, -d_z), A = z, B = -y, so
  // phi = atan2(-d_y, -d_z) = atan2(-(y + 0.2), 2): it changes along y only.
  vtkSmartPointer<vtkPolyData> flat = polysmooth_test::MakeHeightField(
    11, 11, 0.1, [](double, double) { return 0.0; }, -0.5, -0.5);
  const Result r = Execute(flat, [&](vtkReflectionLinesFilter* f) {
    Setup(down, alongX, 36, Mesh)(f);
    f->SetViewModeToCameraPosition();
    f->SetCameraPosition(0.3, -0.2, 2.0);
  });
  double worst = 0.0, lo = 1e300, hi = -1e300;
  for (vtkIdType p = 0; p < flat->GetNumberOfPoints(); ++p)
  {
    double x[3];
    flat->GetPoint(p, x);
    const double phase = 36.0 * std::atan2(-(x[1] + 0.2), 2.0) / (2.0 * Pi);
    worst = std::max(worst, std::abs(r.Phase(p) - phase));
    lo = std::min(lo, r.Phase(p));
    hi = std::max(hi, r.Phase(p));
  }
  check.Info(Format("camera position: max error %.3g, phase spread %.4g stripes", worst, hi - lo));
  check.Expect(worst <= 1e-12, "camera position: phase = N atan2(-(y + 0.2), 2) / 2 pi");
  check.Expect(hi - lo > 2.7, "camera position: the phase varies across the plane");
}

// Cylinders: closed-form phase as a function of the angle t around the axis.
void TestCylinder(Checker& check)
{
  const int stripes = 12;
  // (a) light lines along the axis z, view (-cos b, 0, -sin b): A = x, B = y,
  //     r = (cos b cos 2t, cos b sin 2t, -sin b), phi = 2 t: phase = N t / pi, whatever b.
  // (b) view -x, light lines (0, sin a, cos a): A = x, B = (0, cos a, -sin a),
  //     r = (cos 2t, sin 2t, 0), phi = atan2(cos a sin 2t, cos 2t).
  const double b = 30.0 * Pi / 180.0, a = 40.0 * Pi / 180.0;
  struct Config
  {
    double View[3];
    double Light[3];
    std::function<double(double)> Phase;
    const char* What;
  };
  const Config configs[] = {
    { { -std::cos(b), 0.0, -std::sin(b) }, { 0.0, 0.0, 1.0 },
      [&](double t) { return stripes * t / Pi; }, "lines along the axis" },
    { { -1.0, 0.0, 0.0 }, { 0.0, std::sin(a), std::cos(a) },
      [&](double t) {
        return stripes * std::atan2(std::cos(a) * std::sin(2 * t), std::cos(2 * t)) / (2 * Pi);
      },
      "tilted lines" }
  };
  auto maxError = [&](vtkPolyData* mesh, const Result& r, const Config& c) {
    double worst = 0.0;
    for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
    {
      double x[3];
      mesh->GetPoint(p, x);
      const double t = std::atan2(x[1], x[0]);
      worst = std::max(worst, std::abs(WrappedDifference(r.Phase(p), c.Phase(t), stripes)));
    }
    return worst;
  };

  // Exact normals as the active point normals: the model to rounding.
  vtkSmartPointer<vtkPolyData> exact = MakeCylinder(1.0, 48, 10);
  exact->GetPointData()->SetActiveNormals("Normals");
  for (const Config& c : configs)
  {
    const Result r = Execute(exact, Setup(c.View, c.Light, stripes, Mesh));
    const double worst = maxError(exact, r, c);
    check.Info(
      Format("cylinder, exact normals: max phase error %.3g", worst) + " (" + c.What + ")");
    check.Expect(worst <= 1e-12, std::string("cylinder phase with exact normals, ") + c.What);
    // The stripe follows the phase: white on the first half of every stripe period.
    int white = 0;
    bool consistent = true;
    for (vtkIdType p = 0; p < exact->GetNumberOfPoints(); ++p)
    {
      const double phase = r.Phase(p), stripe = r.Stripe(p);
      consistent = consistent && stripe == (phase - std::floor(phase) < 0.5 ? 1.0 : 0.0);
      white += stripe == 1.0;
    }
    const double fraction = static_cast<double>(white) / exact->GetNumberOfPoints();
    check.Info(Format("cylinder: white fraction %.4g", fraction));
    check.Expect(consistent, std::string("cylinder: stripe = fract(phase) < 1/2, ") + c.What);
    check.Near(fraction, 0.5, 0.05, std::string("cylinder: half the vertices white, ") + c.What);
  }

  // Fitted normals: the normal of an order M fit errs by O(h^M) in general; the cylinder's
  // local expansion u^2 / 2R + u^4 / 8R^3 has no odd terms, so both orders converge as h^3.
  // The phase turns by N / pi stripes a radian of normal for (a) and by up to
  // N / (pi cos a) for (b); bound: |error| <= C_M (N / (pi cos a)) (h / R)^3 over every vertex,
  // ends of the tube (one-sided neighbourhoods) included, and at least a factor 6 per halving.
  for (int order : { 2, 3 })
  {
    const double constant = order == 2 ? 1.2 : 0.15;
    for (const Config& c : configs)
    {
      double previous = 0.0;
      for (int around : { 32, 64, 128 })
      {
        vtkSmartPointer<vtkPolyData> mesh = MakeCylinder(1.0, around, 12);
        const double h = 2.0 * Pi / around;
        const Result r = Execute(mesh, [&](vtkReflectionLinesFilter* f) {
          Setup(c.View, c.Light, stripes, Fitted)(f);
          f->SetFitOrder(order);
        });
        const double worst = maxError(mesh, r, c);
        const double bound = constant * stripes / (Pi * std::cos(a)) * h * h * h;
        check.Info(Format("cylinder, fitted order %g, h = %.4g: max phase error %.3g", order, h,
                     worst) +
          Format(" (bound %.3g)", bound) + " (" + c.What + ")");
        check.Expect(worst <= bound,
          Format("cylinder fitted order %g, h = %.4g: phase error within C h^3, ", order, h) +
            c.What);
        check.Expect(r.Unfitted == 0 && r.Undefined == 0 && r.Warnings == 0,
          "cylinder: every vertex fitted, no message");
        if (previous > 0.0)
        {
          check.Info(Format("  error ratio per halving %.3g", previous / worst));
          check.Expect(previous / worst >= 6.0,
            Format("cylinder fitted order %g converges as h^3 (ratio %.3g), ", order,
              previous / worst) +
              c.What);
        }
        previous = worst;
      }
    }
  }
}

// Height fields z = f(x) with f = 0 for x < 0 joined to a x^2 (C1, not C2) or a x^3 (C2).
// Seen from above with light lines along y: A = z, B = y cross z = x, n = (-f', 0, 1) / g and
// r = (-sin 2 psi, 0, cos 2 psi) with tan psi = f', so phase(x) = -(N / pi) atan f'(x): a kink
// (slope jump -2 a N / pi) at x = 0 for the C1 join, none for the C2 join. The kink detector is
// K = (phase(w) - 2 phase(0) + phase(-w)) / w along the middle row: -(N / pi) atan(2 a w) / w for
// C1, -(N / pi) atan(3 a w^2) / w (of order w) for C2.
void TestJoins(Checker& check)
{
  const int stripes = 36, nx = 201, ny = 9;
  const double h = 0.005, a = 1.0;
  const double down[3] = { 0.0, 0.0, -1.0 }, alongY[3] = { 0.0, 1.0, 0.0 };
  const int middle = (ny / 2) * nx, zero = nx / 2; // x = x0 + zero h = 0
  for (int power : { 2, 3 })
  {
    vtkSmartPointer<vtkPolyData> mesh = polysmooth_test::MakeHeightField(
      nx, ny, h, [&](double x, double) { return x > 0.0 ? a * std::pow(x, power) : 0.0; },
      -zero * h, 0.0);
    for (int order : { 2, 3 })
    {
      const Result r = Execute(mesh, [&](vtkReflectionLinesFilter* f) {
        Setup(down, alongY, stripes, Fitted)(f);
        f->SetFitOrder(order);
      });
      // w = 8 h: beyond the 2-ring neighbourhoods that straddle the join and round the kink.
      const int steps = 8;
      const double w = steps * h;
      const double k = (r.Phase(middle + zero + steps) - 2.0 * r.Phase(middle + zero) +
                         r.Phase(middle + zero - steps)) /
        w;
      const double c1 = -(stripes / Pi) * std::atan(2.0 * a * w) / w;
      const double c2 = -(stripes / Pi) * std::atan(3.0 * a * w * w) / w;
      check.Info(Format("x^%g join, fitted order %g: K = %.8g", power, order, k) +
        Format(" (analytic C1 kink %.8g, C2 %.8g)", c1, c2));
      if (power == 2)
      {
        check.Near(k, c1, 0.15 * std::abs(c1),
          Format("C1 join, order %g: the phase has a kink of slope jump -2 a N / pi", order));
      }
      else
      {
        check.Near(k, c2, 0.01 * std::abs(c2),
          Format("C2 join, order %g: no kink, K is the smooth phase's, of order w", order));
        check.Expect(std::abs(k) <= 0.1 * std::abs(c1),
          Format("C2 join, order %g: K under a tenth of the C1 kink", order));
      }
    }
  }
}

// Noise along z on a smooth height field: the phase from fitted normals stays closer to the
// clean one (exact normals) than the phase from the noisy mesh's own normals.
void TestNoise(Checker& check)
{
  const int n = 51, stripes = 24;
  const double h = 0.04, x0 = -1.0;
  auto f = [](double x, double y) { return 0.2 * std::sin(1.5 * x) * std::cos(y); };
  auto fx = [](double x, double y) { return 0.3 * std::cos(1.5 * x) * std::cos(y); };
  auto fy = [](double x, double y) { return -0.2 * std::sin(1.5 * x) * std::sin(y); };
  vtkSmartPointer<vtkPolyData> clean = polysmooth_test::MakeHeightField(n, n, h, f, x0, x0);
  const double view[3] = { 0.3, 0.2, -1.0 }, light[3] = { 1.0, 0.0, 0.2 };
  const double vl = std::sqrt(0.09 + 0.04 + 1.0);
  const double d[3] = { view[0] / vl, view[1] / vl, view[2] / vl };
  for (double sigma : { 0.05 * h, 0.1 * h, 0.2 * h })
  {
    vtkSmartPointer<vtkPolyData> noisy = polysmooth_test::AddNoise(clean, sigma, 7,
      [](const double*) { return std::array<double, 3>{ 0.0, 0.0, 1.0 }; });
    const Result meshNormals = Execute(noisy, Setup(view, light, stripes, Mesh));
    const Result fitted = Execute(noisy, Setup(view, light, stripes, Fitted));
    auto withFit = [&](int order, int width) {
      return Execute(noisy, [&](vtkReflectionLinesFilter* filter) {
        Setup(view, light, stripes, Fitted)(filter);
        filter->SetFitOrder(order);
        filter->SetFitWidth(width);
      });
    };
    const Result wide = withFit(2, 3), cubic = withFit(3, 3);
    const Result* results[4] = { &meshNormals, &fitted, &wide, &cubic };
    double sum[4] = { 0.0, 0.0, 0.0, 0.0 };
    int count = 0;
    for (int j = 4; j < n - 4; ++j)
    {
      for (int i = 4; i < n - 4; ++i)
      {
        const vtkIdType p = j * n + i;
        const double x = x0 + i * h, y = x0 + j * h;
        const double normal[3] = { -fx(x, y), -fy(x, y), 1.0 };
        const double exact = ExpectedPhase(view, light, d, normal, stripes);
        for (int k = 0; k < 4; ++k)
        {
          sum[k] += std::pow(WrappedDifference(results[k]->Phase(p), exact, stripes), 2);
        }
        ++count;
      }
    }
    double rms[4];
    for (int k = 0; k < 4; ++k)
    {
      rms[k] = std::sqrt(sum[k] / count);
    }
    check.Info(Format("noise sigma = %.3g h: RMS phase error mesh normals %.4g, fitted %.4g",
                 sigma / h, rms[0], rms[1]) +
      Format(", fitted width 3 %.4g, fitted order 3 width 3 %.4g", rms[2], rms[3]));
    check.Expect(rms[0] >= 3.0 * rms[1],
      Format("sigma %.3g h: fitted normals (defaults) at least 3x closer to the clean phase "
             "than mesh normals (ratio %.3g)",
        sigma / h, rms[0] / rms[1]));
    check.Expect(rms[0] >= 6.0 * rms[2],
      Format("sigma %.3g h: FitWidth 3 at least 6x closer (ratio %.3g)", sigma / h,
        rms[0] / rms[2]));
    check.Expect(rms[0] >= 2.0 * rms[3],
      Format("sigma %.3g h: FitOrder 3, FitWidth 3 at least 2x closer (ratio %.3g)", sigma / h,
        rms[0] / rms[3]));

  }
}

// Every point of @p r without a value: phase NaN, stripe 0.5.
bool AllUndefined(const Result& r)
{
  for (vtkIdType p = 0; p < r.Output->GetNumberOfPoints(); ++p)
  {
    if (!std::isnan(r.Phase(p)) || r.Stripe(p) != 0.5)
    {
      return false;
    }
  }
  return r.Undefined == r.Output->GetNumberOfPoints();
}

// Bad input and bad parameters: a message that says what is wrong, the input's structure with
// the arrays in place, no crash.
void TestBadInput(Checker& check)
{
  const double down[3] = { 0.0, 0.0, -1.0 }, alongX[3] = { 1.0, 0.0, 0.0 };
  vtkSmartPointer<vtkPolyData> plane = polysmooth_test::MakeHeightField(
    9, 9, 0.1, [](double x, double y) { return 0.3 * x - 0.2 * y; });
  const vtkIdType numPoints = plane->GetNumberOfPoints();
  auto hasArrays = [](const Result& r, vtkIdType n) {
    vtkPointData* pd = r.Output->GetPointData();
    return pd->GetArray("ReflectionPhase") && pd->GetArray("ReflectionStripe") &&
      pd->GetScalars() == pd->GetArray("ReflectionStripe") &&
      pd->GetArray("ReflectionPhase")->GetNumberOfTuples() == n &&
      r.Output->GetNumberOfPoints() == n;
  };

  {
    vtkNew<vtkPolyData> empty;
    const Result r = Execute(empty, Setup(down, alongX, 36, Mesh));
    check.Info("empty input: " + r.Message);
    check.Expect(
      r.Errors == 0 && r.Warnings == 1 && r.Message.find("no points") != std::string::npos,
      "empty input: one warning saying there are no points");
    check.Expect(hasArrays(r, 0), "empty input: empty output with the arrays");
  }

  {
    // Points and verts, no polygons.
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(plane->GetPoints());
    vtkNew<vtkCellArray> verts;
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      verts->InsertNextCell(1, &p);
    }
    cloud->SetVerts(verts);
    for (int source : { Mesh, Fitted })
    {
      const Result r = Execute(cloud, Setup(down, alongX, 36, source));
      check.Info("no polygons: " + r.Message);
      check.Expect(r.Errors == 0 && r.Warnings == 1 &&
          r.Message.find("no polygons or triangle strips") != std::string::npos,
        "no polygons: one warning saying so");
      check.Expect(hasArrays(r, numPoints) && AllUndefined(r) &&
          r.Output->GetNumberOfVerts() == numPoints,
        "no polygons: the input with every point undefined");
    }
    // With active point normals the mesh normals need no polygons.
    vtkNew<vtkDoubleArray> normals;
    normals->SetName("Normals");
    normals->SetNumberOfComponents(3);
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      normals->InsertNextTuple3(-0.3, 0.2, 1.0);
    }
    normals->SetTuple3(5, 0.0, 0.0, 0.0);
    normals->SetTuple3(6, std::nan(""), 0.0, 1.0);
    cloud->GetPointData()->SetNormals(normals);
    const Result r = Execute(cloud, Setup(down, alongX, 36, Mesh));
    const double n[3] = { -0.3, 0.2, 1.0 };
    const double expected = ExpectedPhase(down, alongX, down, n, 36);
    bool ok = true;
    for (vtkIdType p = 0; p < numPoints; ++p)
    {
      ok = ok && (p == 5 || p == 6 ? std::isnan(r.Phase(p)) && r.Stripe(p) == 0.5
                                   : std::abs(r.Phase(p) - expected) <= 1e-12);
    }
    check.Info("point cloud with normals: " + r.Message);
    check.Expect(ok && r.Undefined == 2 && r.Errors == 0 && r.Warnings == 1,
      "point cloud with active normals: the model's phase, zero and NaN normals undefined");
  }

  // Bad parameters: an error, every point undefined.
  struct Case
  {
    double View[3];
    double Light[3];
    double Camera[3]; // NaN: ViewMode VIEW_DIRECTION
    const char* Expected; // in the message
    const char* What;
  };
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  const double tilt = 0.5 * Pi / 180.0;
  const Case cases[] = {
    { { 0, 0, 0 }, { 1, 0, 0 }, { nan }, "ViewDirection is zero", "zero view direction" },
    { { nan, 0, -1 }, { 1, 0, 0 }, { nan }, "ViewDirection is zero or not finite",
      "NaN view direction" },
    { { 0, 0, -1 }, { 0, 0, 0 }, { nan }, "LightDirection is zero", "zero light direction" },
    { { 0, 0, -1 }, { 0, 0, 2 }, { nan }, "parallel", "light direction parallel to view" },
    { { 0, 0, -1 }, { 0, 0, 1 }, { nan }, "parallel", "light direction anti-parallel to view" },
    { { 0, 0, -1 }, { std::sin(tilt), 0, -std::cos(tilt) }, { nan }, "parallel",
      "light direction within 1 degree of the view" },
    { { 0, 0, -1 }, { 1, 0, 0 }, { 0, inf, 1 }, "CameraPosition is not finite",
      "infinite camera position" },
  };
  for (const Case& c : cases)
  {
    const Result r = Execute(plane, [&](vtkReflectionLinesFilter* f) {
      Setup(c.View, c.Light, 36, Fitted)(f);
      if (!std::isnan(c.Camera[0]))
      {
        f->SetViewModeToCameraPosition();
        f->SetCameraPosition(c.Camera);
      }
    });
    check.Info(std::string(c.What) + ": " + r.Message);
    check.Expect(r.Errors == 1 && r.Message.find(c.Expected) != std::string::npos,
      std::string(c.What) + ": one error that says what is wrong");
    check.Expect(hasArrays(r, numPoints) && AllUndefined(r) &&
        r.Output->GetNumberOfPolys() == plane->GetNumberOfPolys(),
      std::string(c.What) + ": the input with every point undefined");
  }
  {
    const Result r = Execute(plane, [&](vtkReflectionLinesFilter* f) {
      Setup(down, alongX, 36, Mesh)(f);
      f->SetLightDirection(std::sin(4 * tilt), 0.0, std::cos(4 * tilt));
    });
    check.Expect(r.Errors == 0 && r.Warnings == 0 && r.Undefined == 0,
      "light lines 2 degrees off the view direction are accepted");
  }

  // NaN coordinates: those points undefined, the others unaffected (faces using them are left
  // out, and every remaining normal is the plane's).
  vtkNew<vtkPolyData> holes;
  holes->DeepCopy(plane);
  const vtkIdType bad[] = { 0, 40, 41, 67 };
  for (vtkIdType p : bad)
  {
    holes->GetPoints()->SetPoint(p, std::nan(""), 0.0, 0.0);
  }
  const double n[3] = { -0.3, 0.2, 1.0 };
  const double expected = ExpectedPhase(down, alongX, down, n, 36);
  for (int source : { Mesh, Fitted })
  {
    for (int mode :
      { vtkReflectionLinesFilter::VIEW_DIRECTION, vtkReflectionLinesFilter::CAMERA_POSITION })
    {
      const Result r = Execute(holes, [&](vtkReflectionLinesFilter* f) {
        Setup(down, alongX, 36, source)(f);
        f->SetViewMode(mode);
        f->SetCameraPosition(0.4, 0.4, 3.0);
      });
      double worst = 0.0;
      bool undefined = true;
      for (vtkIdType p = 0; p < numPoints; ++p)
      {
        const bool isBad = std::find(std::begin(bad), std::end(bad), p) != std::end(bad);
        if (isBad)
        {
          undefined = undefined && std::isnan(r.Phase(p)) && r.Stripe(p) == 0.5;
        }
        else if (mode == vtkReflectionLinesFilter::VIEW_DIRECTION)
        {
          worst = std::max(worst, std::abs(r.Phase(p) - expected));
        }
        else
        {
          double x[3];
          holes->GetPoint(p, x);
          const double ray[3] = { x[0] - 0.4, x[1] - 0.4, x[2] - 3.0 };
          worst = std::max(worst, std::abs(r.Phase(p) - ExpectedPhase(down, alongX, ray, n, 36)));
        }
      }
      check.Info("NaN coordinates: " + r.Message + Format(" (max error elsewhere %.3g)", worst));
      check.Expect(
        undefined && r.Undefined == 4, "NaN coordinates: exactly those points undefined");
      check.Expect(worst <= 1e-12, "NaN coordinates: the other points keep the plane's phase");
      check.Expect(r.Errors == 0 && r.Warnings == 1 &&
          r.Message.find("4 with NaN or Inf coordinates") != std::string::npos,
        "NaN coordinates: one warning that counts them");
    }
  }

  {
    vtkNew<vtkPolyData> lost;
    lost->DeepCopy(plane);
    for (vtkIdType p = 0; p < numPoints; p += 2)
    {
      lost->GetPoints()->SetPoint(p, 0.0, std::nan(""), 0.0); // every triangle has one
    }
    const Result r = Execute(lost, Setup(down, alongX, 36, Fitted));
    check.Info("every polygon on a NaN point: " + r.Message);
    check.Expect(r.Errors == 0 && r.Warnings == 1 &&
        r.Message.find("Every polygon uses a point with NaN") != std::string::npos &&
        AllUndefined(r),
      "every polygon on a NaN point: one warning, every point undefined");
  }

  // Rays that reflect straight along the light lines, and a vertex at the camera position.
  vtkSmartPointer<vtkPolyData> mirror = polysmooth_test::MakeHeightField(
    5, 5, 0.25, [](double x, double) { return -x; });
  const Result vanishing = Execute(mirror, Setup(down, alongX, 36, Mesh));
  check.Info("vanishing point: " + vanishing.Message);
  check.Expect(AllUndefined(vanishing) &&
      vanishing.Message.find("25 reflecting straight along the light lines") != std::string::npos,
    "a 45 degree mirror reflecting down rays along x: every point at the vanishing point");
  double corner[3];
  plane->GetPoint(10, corner);
  const Result atCamera = Execute(plane, [&](vtkReflectionLinesFilter* f) {
    Setup(down, alongX, 36, Mesh)(f);
    f->SetViewModeToCameraPosition();
    f->SetCameraPosition(corner);
  });
  check.Expect(atCamera.Undefined == 1 && std::isnan(atCamera.Phase(10)) &&
      atCamera.Message.find("1 at the camera position") != std::string::npos,
    "a vertex at the camera position is undefined, and counted");
}

// Same result on one thread and on several; PrintSelf names every parameter.
void TestThreadsAndPrint(Checker& check)
{
  vtkSmartPointer<vtkPolyData> clean = polysmooth_test::MakeHeightField(
    41, 41, 0.05, [](double x, double y) { return 0.2 * std::sin(2 * x) * std::cos(y); });
  vtkSmartPointer<vtkPolyData> noisy = polysmooth_test::AddNoise(clean, 0.005, 3,
    [](const double*) { return std::array<double, 3>{ 0.0, 0.0, 1.0 }; });
  const double view[3] = { 0.3, 0.2, -1.0 }, light[3] = { 1.0, 0.0, 0.2 };
  std::vector<double> phases[2];
  const int threads[2] = { 1, 4 };
  for (int k = 0; k < 2; ++k)
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ threads[k] }, [&]() {
      const Result r = Execute(noisy, Setup(view, light, 24, Fitted));
      for (vtkIdType p = 0; p < noisy->GetNumberOfPoints(); ++p)
      {
        phases[k].push_back(r.Phase(p));
      }
    });
  }
  check.Expect(phases[0] == phases[1], "fitted normals: the same phases on 1 and 4 threads");

  vtkNew<vtkReflectionLinesFilter> filter;
  std::ostringstream os;
  filter->Print(os);
  for (const char* name : { "ViewMode: ViewDirection", "ViewDirection: (0, 0, -1)",
         "CameraPosition: (0, 0, 1)", "LightDirection: (1, 0, 0)", "StripeCount: 36",
         "NormalSource: MeshNormals", "FitOrder: 2", "FitWidth: 2", "FitErosionAngle: 180",
         "GenerateReflectedDirection: Off", "NumberOfUndefinedPoints: 0",
         "NumberOfUnfittedPoints: 0" })
  {
    check.Expect(os.str().find(name) != std::string::npos,
      std::string("PrintSelf prints the default \"") + name + "\"");
  }
}
} // namespace

int TestReflectionLinesFilter(int, char*[])
{
  Checker check("TestReflectionLinesFilter");
  TestPlanes(check);
  TestCylinder(check);
  TestJoins(check);
  TestNoise(check);
  TestBadInput(check);
  TestThreadsAndPrint(check);
  return check.Result();
}
