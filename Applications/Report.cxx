#include "Report.h"

#include "vtkPolySmoothTopology.h" // for polysmooth::DropInvalidCells
#include "vtkPolynomialSmoothingFilter.h"

#include "Console.h"
#include "OutputFile.h"

#include "vtkAbstractArray.h"
#include "vtkActor.h"
#include "vtkAxis.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkColorTransferFunction.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkCoordinate.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkFieldData.h"
#include "vtkLookupTable.h"
#include "vtkMath.h"
#include "vtkMeshCurvatures.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkPlotPoints.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRect.h"
#include "vtkReflectionLinesFilter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVariant.h"
#include "vtkVertexDisplacementFilter.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>

namespace polysmooth_cli
{
namespace
{

using Vector = std::array<double, 3>;

Vector Normalized(Vector v)
{
  vtkMath::Normalize(v.data());
  return v;
}

Vector Cross(const Vector& a, const Vector& b)
{
  Vector c;
  vtkMath::Cross(a.data(), b.data(), c.data());
  return c;
}

double Dot(const Vector& a, const Vector& b)
{
  return vtkMath::Dot(a.data(), b.data());
}

// The component of @p v perpendicular to the unit vector @p d, normalised.
Vector Perpendicular(const Vector& v, const Vector& d)
{
  const double along = Dot(v, d);
  return Normalized({ { v[0] - along * d[0], v[1] - along * d[1], v[2] - along * d[2] } });
}

// The percentile @p q (0 to 1) of the finite values, nearest rank; NaN when there is none.
double Percentile(std::vector<double> values, double q)
{
  values.erase(
    std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
    values.end());
  if (values.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const auto rank = static_cast<size_t>(
    std::min<double>(values.size() - 1, std::max(0.0, std::ceil(q * values.size()) - 1)));
  std::nth_element(values.begin(), values.begin() + rank, values.end());
  return values[rank];
}

std::vector<double> Values(vtkDataArray* array)
{
  std::vector<double> values;
  if (array)
  {
    values.resize(static_cast<size_t>(array->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      values[i] = array->GetComponent(i, 0);
    }
  }
  return values;
}

//------------------------------------------------------------------------------
// The view: a parallel projection along Direction with Up and Right on the screen, fitted to
// the projected extent of the part.
struct ViewFrame
{
  Vector Direction; // from the eye into the scene
  Vector Up;
  Vector Right;
  Vector Center;     // of the projected extent
  double HalfWidth;  // along Right
  double HalfHeight; // along Up
  double Depth;      // diameter of the part
};

// Principal axes of the points, from the largest spread to the smallest.
std::array<Vector, 3> PrincipalAxes(vtkPoints* points, Vector& mean)
{
  mean = { { 0.0, 0.0, 0.0 } };
  const vtkIdType n = points->GetNumberOfPoints();
  vtkIdType counted = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    Vector p;
    points->GetPoint(i, p.data());
    if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))
    {
      for (int k = 0; k < 3; ++k)
      {
        mean[k] += p[k];
      }
      ++counted;
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    mean[k] /= std::max<vtkIdType>(counted, 1);
  }
  double covariance[3][3] = { { 0.0 } };
  for (vtkIdType i = 0; i < n; ++i)
  {
    Vector p;
    points->GetPoint(i, p.data());
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
    {
      continue;
    }
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        covariance[r][c] += (p[r] - mean[r]) * (p[c] - mean[c]);
      }
    }
  }
  double* rows[3] = { covariance[0], covariance[1], covariance[2] };
  double eigenvalues[3];
  double vectorStorage[3][3];
  double* vectors[3] = { vectorStorage[0], vectorStorage[1], vectorStorage[2] };
  vtkMath::Jacobi(rows, eigenvalues, vectors); // decreasing eigenvalues, vectors in columns
  std::array<Vector, 3> axes;
  for (int a = 0; a < 3; ++a)
  {
    axes[a] = { { vectors[0][a], vectors[1][a], vectors[2][a] } };
    // A deterministic sign: the largest component positive.
    int largest = 0;
    for (int k = 1; k < 3; ++k)
    {
      if (std::abs(axes[a][k]) > std::abs(axes[a][largest]))
      {
        largest = k;
      }
    }
    if (axes[a][largest] < 0.0)
    {
      for (auto& c : axes[a])
      {
        c = -c;
      }
    }
  }
  return axes;
}

// The sum of the area vectors of the polygons: where the surface faces, as a whole; @p area
// receives the sum of their lengths (twice the area).
Vector FacingDirection(vtkPolyData* mesh, double& area)
{
  Vector sum = { { 0.0, 0.0, 0.0 } };
  area = 0.0;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    Vector first, a, b;
    mesh->GetPoint(ids[0], first.data());
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      mesh->GetPoint(ids[k], a.data());
      mesh->GetPoint(ids[k + 1], b.data());
      const Vector e1 = { { a[0] - first[0], a[1] - first[1], a[2] - first[2] } };
      const Vector e2 = { { b[0] - first[0], b[1] - first[1], b[2] - first[2] } };
      const Vector triangle = Cross(e1, e2);
      if (std::isfinite(triangle[0] + triangle[1] + triangle[2]))
      {
        for (int c = 0; c < 3; ++c)
        {
          sum[c] += triangle[c];
        }
        area += vtkMath::Norm(triangle.data());
      }
    }
  }
  return sum;
}

}

ViewAxes ChooseViewAxes(vtkPolyData* mesh, const Options& options)
{
  Vector mean;
  const auto axes = PrincipalAxes(mesh->GetPoints(), mean);
  ViewAxes view;
  if (options.HasView)
  {
    view.Direction = Normalized({ { options.View[0], options.View[1], options.View[2] } });
    // Up: the middle principal axis, or the largest when the view looks along the middle one.
    const Vector up = std::abs(Dot(axes[1], view.Direction)) < 0.95 ? axes[1] : axes[0];
    view.Up = Perpendicular(up, view.Direction);
  }
  else
  {
    // The largest face of the oriented bounding box towards the viewer: the view along the
    // smallest principal axis, onto the side the polygons face (a closed surface faces no
    // side, its area vectors cancel: the axis's own sign then), the middle axis up and the
    // largest across the screen.
    Vector normal = axes[2];
    double area;
    const double facing = Dot(FacingDirection(mesh, area), normal);
    if (facing < -1e-9 * area)
    {
      normal = { { -normal[0], -normal[1], -normal[2] } };
    }
    view.Direction = { { -normal[0], -normal[1], -normal[2] } };
    view.Up = axes[1];
  }
  view.Right = Cross(view.Direction, view.Up);
  return view;
}

namespace
{

ViewFrame ComputeView(vtkPolyData* mesh, const Options& options)
{
  Vector mean;
  PrincipalAxes(mesh->GetPoints(), mean);
  const ViewAxes axes = ChooseViewAxes(mesh, options);
  ViewFrame view;
  view.Direction = axes.Direction;
  view.Up = axes.Up;
  view.Right = axes.Right;

  double range[2][2] = { { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX }, { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX } };
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    Vector p;
    mesh->GetPoint(i, p.data());
    const Vector q = { { p[0] - mean[0], p[1] - mean[1], p[2] - mean[2] } };
    const double x = Dot(q, view.Right), y = Dot(q, view.Up);
    if (std::isfinite(x) && std::isfinite(y))
    {
      range[0][0] = std::min(range[0][0], x);
      range[0][1] = std::max(range[0][1], x);
      range[1][0] = std::min(range[1][0], y);
      range[1][1] = std::max(range[1][1], y);
    }
  }
  const double cx = 0.5 * (range[0][0] + range[0][1]), cy = 0.5 * (range[1][0] + range[1][1]);
  for (int k = 0; k < 3; ++k)
  {
    view.Center[k] = mean[k] + cx * view.Right[k] + cy * view.Up[k];
  }
  view.HalfWidth = std::max(0.5 * (range[0][1] - range[0][0]), 1e-12);
  view.HalfHeight = std::max(0.5 * (range[1][1] - range[1][0]), 1e-12);
  view.Depth = mesh->GetLength();
  return view;
}

void PlaceCamera(vtkCamera* camera, const ViewFrame& view, double aspect, double margin)
{
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(view.Center.data());
  const double distance = 2.0 * view.Depth + 1.0;
  camera->SetPosition(view.Center[0] - distance * view.Direction[0],
    view.Center[1] - distance * view.Direction[1], view.Center[2] - distance * view.Direction[2]);
  camera->SetViewUp(view.Up.data());
  camera->SetParallelScale(margin * std::max(view.HalfHeight, view.HalfWidth / aspect));
}

//------------------------------------------------------------------------------
// Colours.

// ParaView's default "Cool to Warm" map (Moreland), blue for low and red for high as in the
// paper's plots, sampled into a lookup table so that log scale and NaN colour apply.
vtkSmartPointer<vtkLookupTable> CoolToWarm(double low, double high, bool logScale)
{
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToDiverging();
  ctf->AddRGBPoint(0.0, 0.231, 0.299, 0.754);
  ctf->AddRGBPoint(1.0, 0.706, 0.016, 0.150);
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i)
  {
    double rgb[3];
    ctf->GetColor(i / 255.0, rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  if (logScale)
  {
    lut->SetScaleToLog10();
  }
  lut->SetTableRange(low, high);
  lut->SetNanColor(0.55, 0.55, 0.55, 1.0);
  return lut;
}

// Black and white bands of ReflectionPhase: white where fract(phase) < 1/2, as the
// "ReflectionStripe" array, but crisp within the triangles.
vtkSmartPointer<vtkLookupTable> StripeTable(int stripes)
{
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(2 * stripes);
  for (int i = 0; i < 2 * stripes; ++i)
  {
    const double grey = (i % 2 == 0) ? 0.95 : 0.08;
    lut->SetTableValue(i, grey, grey, grey, 1.0);
  }
  lut->SetTableRange(-0.5 * stripes, 0.5 * stripes);
  lut->SetNanColor(0.8, 0.3, 0.3, 1.0);
  return lut;
}

//------------------------------------------------------------------------------
// Rendering.

struct Canvas
{
  vtkNew<vtkRenderWindow> Window;
  int Width;
  int Height;

  Canvas(int width, int height)
    : Width(width)
    , Height(height)
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(width, height);
    this->Window->SetMultiSamples(0); // the same pixels on every run, for the baseline test
  }

  vtkRenderer* AddRenderer(double x0, double y0, double x1, double y1)
  {
    vtkNew<vtkRenderer> renderer;
    renderer->SetViewport(x0, y0, x1, y1);
    renderer->SetBackground(1.0, 1.0, 1.0);
    this->Window->AddRenderer(renderer);
    return renderer;
  }

  int FontSize(double fraction) const
  {
    return std::max(
      10, static_cast<int>(std::lround(fraction * std::min(this->Width, 4 * this->Height / 3))));
  }
};

// The largest font size, at most @p size, at which @p text set in @p property fits in
// @p width x @p height pixels (window DPI 72, VTK's default).
int FittingFontSize(const std::string& text, vtkTextProperty* property, int size, int width,
  int height)
{
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!renderer)
  {
    return size;
  }
  vtkNew<vtkTextProperty> probe;
  probe->ShallowCopy(property);
  for (; size > 6; --size)
  {
    probe->SetFontSize(size);
    int box[4];
    if (!renderer->GetBoundingBox(probe, text, box, 72))
    {
      return size;
    }
    if (box[1] - box[0] + 1 <= width && box[3] - box[2] + 1 <= height)
    {
      break;
    }
  }
  return size;
}

void AddMesh(
  vtkRenderer* renderer, vtkPolyData* mesh, const char* array, vtkLookupTable* lut, bool lit)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  if (!array)
  {
    // Plain shading: one light grey, lit by the camera's headlight, a little gloss so that
    // waviness shows.
    mapper->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(0.75, 0.75, 0.72);
    actor->GetProperty()->SetAmbient(0.08);
    actor->GetProperty()->SetDiffuse(0.8);
    actor->GetProperty()->SetSpecular(0.25);
    actor->GetProperty()->SetSpecularPower(25.0);
    renderer->AddActor(actor);
    return;
  }
  mapper->SetLookupTable(lut);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray(array);
  mapper->SetUseLookupTableScalarRange(true);
  mapper->SetInterpolateScalarsBeforeMapping(true);
  mapper->ScalarVisibilityOn();
  if (lit)
  {
    actor->GetProperty()->SetAmbient(0.4);
    actor->GetProperty()->SetDiffuse(0.6);
    actor->GetProperty()->SetSpecular(0.0);
  }
  else
  {
    actor->GetProperty()->SetAmbient(1.0);
    actor->GetProperty()->SetDiffuse(0.0);
    actor->GetProperty()->SetSpecular(0.0);
  }
  renderer->AddActor(actor);
}

// A mesh view with its title in a strip above it, in the region (x0, y0)-(x1, y1) of the
// window (normalised). Returns the mesh renderer; @p aspect receives its width / height.
vtkRenderer* AddTitledView(Canvas& canvas, double x0, double y0, double x1, double y1,
  const std::string& text, double& aspect)
{
  const int fontSize = canvas.FontSize(0.03);
  const double strip = std::min(0.5 * (y1 - y0), 1.7 * fontSize / canvas.Height);
  vtkRenderer* label = canvas.AddRenderer(x0, y1 - strip, x1, y1);
  vtkNew<vtkTextActor> title;
  title->SetInput(text.c_str());
  title->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  // Smaller when a long title would not fit in its strip, 4 % of the width kept free.
  title->GetTextProperty()->SetFontSize(FittingFontSize(text, title->GetTextProperty(), fontSize,
    static_cast<int>(0.96 * (x1 - x0) * canvas.Width),
    static_cast<int>(strip * canvas.Height)));
  title->GetTextProperty()->SetJustificationToCentered();
  title->GetTextProperty()->SetVerticalJustificationToCentered();
  title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  title->SetPosition(0.5, 0.5);
  label->AddActor2D(title);
  aspect = (x1 - x0) * canvas.Width / ((y1 - y0 - strip) * canvas.Height);
  return canvas.AddRenderer(x0, y0, x1, y1 - strip);
}

// A horizontal colour bar with its title above it, filling @p renderer's viewport of
// @p width x @p height pixels.
void AddScalarBar(vtkRenderer* renderer, vtkLookupTable* lut, const std::string& title,
  int fontSize, int width, int height)
{
  vtkNew<vtkTextActor> caption;
  caption->SetInput(title.c_str());
  // The title in the top third of the strip, 4 % of the width kept free.
  caption->GetTextProperty()->SetFontSize(FittingFontSize(title, caption->GetTextProperty(),
    fontSize, static_cast<int>(0.96 * width), static_cast<int>(0.3 * height)));
  caption->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  caption->GetTextProperty()->SetJustificationToCentered();
  caption->GetTextProperty()->SetVerticalJustificationToTop();
  caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  caption->SetPosition(0.5, 0.97);
  renderer->AddActor2D(caption);

  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetOrientationToHorizontal();
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%.3g");
  bar->SetUnconstrainedFontSize(true);
  bar->SetBarRatio(0.45);
  bar->SetTextPositionToPrecedeScalarBar(); // labels below the bar
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetFontSize(fontSize);
  bar->GetLabelTextProperty()->ShadowOff();
  bar->GetLabelTextProperty()->BoldOff();
  bar->GetLabelTextProperty()->ItalicOff();
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->SetPosition(0.12, 0.02);
  bar->SetPosition2(0.76, 0.68);
  renderer->AddActor2D(bar);
}

bool SavePNG(vtkRenderWindow* window, const std::string& path, std::string& error)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  // Encoded in memory, written through an OutputFile (every write checked, renamed last).
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputConnection(grab->GetOutputPort());
  Console::Get().BeginCapture();
  writer->Write();
  const std::string messages = Console::Get().EndCapture();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !messages.empty() || !png || png->GetNumberOfValues() == 0)
  {
    error = "cannot write '" + path + "': " + (messages.empty() ? "PNG writer failed" : messages);
    return false;
  }
  return WriteWholeFile(path,
    std::string(reinterpret_cast<const char*>(png->GetPointer(0)),
      static_cast<size_t>(png->GetNumberOfValues())),
    error);
}

// The height of the strip kept at the bottom of an image for a colour bar.
constexpr double ColourBarFraction = 0.16;

// Two meshes in one image with one camera: side by side, or one above the other when that
// shows them larger. @p bar is the fraction of the height kept at the bottom for a colour bar.
struct PairLayout
{
  double Viewports[2][4];
};

PairLayout LayoutPair(const ViewFrame& view, int width, int height, double bar)
{
  // Chosen as if there were a colour bar, so that every pair of an image size is laid out alike.
  const double meshHeight = height * (1.0 - ColourBarFraction);
  const double sideScale = std::min(0.5 * width / view.HalfWidth, meshHeight / view.HalfHeight);
  const double stackScale = std::min(width / view.HalfWidth, 0.5 * meshHeight / view.HalfHeight);
  PairLayout layout;
  if (sideScale >= stackScale)
  {
    const double a[2][4] = { { 0.0, bar, 0.5, 1.0 }, { 0.5, bar, 1.0, 1.0 } };
    std::copy(&a[0][0], &a[0][0] + 8, &layout.Viewports[0][0]);
  }
  else
  {
    const double middle = bar + 0.5 * (1.0 - bar);
    const double a[2][4] = { { 0.0, middle, 1.0, 1.0 }, { 0.0, bar, 1.0, middle } };
    std::copy(&a[0][0], &a[0][0] + 8, &layout.Viewports[0][0]);
  }
  return layout;
}

bool RenderPair(const std::string& path, const Options& options, const ViewFrame& view,
  vtkPolyData* meshes[2], const std::string titles[2], const char* array, vtkLookupTable* lut,
  bool lit, const std::string& barTitle, std::string& error)
{
  Canvas canvas(options.ImageWidth, options.ImageHeight);
  const double bar = barTitle.empty() ? 0.0 : ColourBarFraction;
  const PairLayout layout = LayoutPair(view, canvas.Width, canvas.Height, bar);
  vtkNew<vtkCamera> camera;
  for (int m = 0; m < 2; ++m)
  {
    const double* v = layout.Viewports[m];
    double aspect;
    vtkRenderer* renderer = AddTitledView(canvas, v[0], v[1], v[2], v[3], titles[m], aspect);
    PlaceCamera(camera, view, aspect, 1.04);
    renderer->SetActiveCamera(camera);
    AddMesh(renderer, meshes[m], array, lut, lit);
    renderer->ResetCameraClippingRange();
  }
  if (bar > 0.0)
  {
    vtkRenderer* renderer = canvas.AddRenderer(0.0, 0.0, 1.0, bar);
    AddScalarBar(renderer, lut, barTitle, canvas.FontSize(0.024), canvas.Width,
      static_cast<int>(bar * canvas.Height));
  }
  return SavePNG(canvas.Window, path, error);
}

//------------------------------------------------------------------------------
// The figures.

// |H| of vtkMeshCurvatures, as the paper plots it ("Absolute_Mean_Curvature").
vtkSmartPointer<vtkPolyData> AbsoluteMeanCurvature(vtkPolyData* mesh, int method)
{
  vtkNew<vtkMeshCurvatures> curvatures;
  curvatures->SetMethod(method);
  curvatures->GeneratePrincipalCurvaturesOff();
  curvatures->GeneratePrincipalDirectionsOff();
  curvatures->SetInputData(mesh);
  curvatures->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(curvatures->GetOutput());
  vtkDataArray* mean = result->GetPointData()->GetArray("Mean_Curvature");
  vtkNew<vtkDoubleArray> absolute;
  absolute->SetName("Absolute_Mean_Curvature");
  absolute->SetNumberOfTuples(result->GetNumberOfPoints());
  for (vtkIdType i = 0; i < result->GetNumberOfPoints(); ++i)
  {
    absolute->SetValue(i, mean ? std::abs(mean->GetComponent(i, 0)) : std::nan(""));
  }
  result->GetPointData()->AddArray(absolute);
  return result;
}

vtkSmartPointer<vtkPolyData> ReflectionLines(vtkPolyData* mesh, const ViewFrame& view, int stripes)
{
  vtkNew<vtkReflectionLinesFilter> reflection;
  reflection->SetViewModeToViewDirection();
  reflection->SetViewDirection(view.Direction.data());
  reflection->SetLightDirection(view.Right.data()); // light lines across the screen
  reflection->SetStripeCount(stripes);
  reflection->SetInputData(mesh);
  reflection->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(reflection->GetOutput());
  return result;
}

// About a dozen stripes across the reflected angles that the smoothed part shows.
int AutomaticStripes(vtkPolyData* smoothed, const ViewFrame& view)
{
  auto degrees = ReflectionLines(smoothed, view, 360); // phase in degrees
  const auto phase = Values(degrees->GetPointData()->GetArray("ReflectionPhase"));
  const double spread = Percentile(phase, 0.98) - Percentile(phase, 0.02);
  if (!(spread > 0.0))
  {
    return 36;
  }
  const int stripes = 2 * static_cast<int>(std::lround(6.0 * 360.0 / spread));
  return std::max(2, std::min(1000, stripes));
}

struct DisplacementFigures
{
  double Mean = 0.0, RMS = 0.0, Max = 0.0, P95 = 0.0;
  double VolumeChangePercent = std::numeric_limits<double>::quiet_NaN();
  std::string Mode;
};

vtkSmartPointer<vtkPolyData> Displacement(
  vtkPolyData* reference, vtkPolyData* deformed, DisplacementFigures& figures)
{
  vtkNew<vtkVertexDisplacementFilter> displacement;
  displacement->SetReferenceData(reference);
  displacement->SetDeformedData(deformed);
  if (reference->GetNumberOfPoints() != deformed->GetNumberOfPoints())
  {
    displacement->SetModeToClosestPoint();
  }
  displacement->Update();
  figures.Mean = displacement->GetMeanDisplacement();
  figures.RMS = displacement->GetRMSDisplacement();
  figures.Max = displacement->GetMaxDisplacement();
  figures.P95 = displacement->GetP95Displacement();
  figures.VolumeChangePercent = displacement->GetVolumeChangePercent();
  figures.Mode = displacement->GetModeAsString();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->ShallowCopy(displacement->GetOutput());
  return result;
}

bool RenderConvergence(
  const std::string& path, const Options& options, vtkTable* table, std::string& error)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetMultiSamples(0);
  view->GetRenderWindow()->SetSize(options.ImageWidth, options.ImageHeight);
  view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  const int fontSize = std::max(10, options.ImageHeight / 36);

  vtkNew<vtkChartXY> chart;
  chart->SetTitle("Displacement from the input per iteration");
  chart->GetTitleProperties()->SetFontSize(fontSize + 2);
  chart->SetShowLegend(true);
  // The legend outside the plot, below the axis title, not over the curves: the plot keeps
  // the image's width.
  chart->GetLegend()->SetInline(false);
  chart->GetLegend()->GetLabelProperties()->SetFontSize(fontSize);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::CENTER);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::BOTTOM);
  struct Series
  {
    const char* Column;
    const char* Label;
    unsigned char Color[3];
  };
  const Series series[] = { { "MaxDisplacement", "max displacement", { 180, 4, 38 } },
    { "MeanDisplacement", "mean displacement", { 59, 76, 192 } },
    { "MaxMove", "max move in the iteration", { 120, 120, 120 } } };
  for (const auto& s : series)
  {
    if (!table->GetColumnByName(s.Column))
    {
      continue;
    }
    vtkPlot* plot = chart->AddPlot(vtkChart::LINE);
    plot->SetInputData(table, "Iteration", s.Column);
    plot->SetLabel(s.Label);
    plot->SetColor(s.Color[0], s.Color[1], s.Color[2], 255);
    plot->SetWidth(2.5);
    if (auto* points = vtkPlotPoints::SafeDownCast(plot))
    {
      points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
      points->SetMarkerSize(7.0);
    }
    if (std::string(s.Column) == "MaxMove")
    {
      plot->GetPen()->SetLineType(vtkPen::DASH_LINE);
    }
  }
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  bottom->SetTitle("Iteration");
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  left->SetTitle("Displacement (model units)");
  for (vtkAxis* axis : { bottom, left })
  {
    axis->GetTitleProperties()->SetFontSize(fontSize);
    axis->GetLabelProperties()->SetFontSize(fontSize);
  }
  const vtkIdType rows = table->GetNumberOfRows();
  bottom->SetBehavior(vtkAxis::FIXED);
  bottom->SetRange(0.5, rows + 0.5);
  // Whole iterations only: every one, or every 2nd, 5th, 10th, ... up to about 12 ticks.
  vtkIdType step = 1;
  for (const vtkIdType candidate : { 1, 2, 5, 10, 20, 25, 50, 100, 200, 250, 500, 1000 })
  {
    step = candidate;
    if (rows / candidate <= 12)
    {
      break;
    }
  }
  vtkNew<vtkDoubleArray> ticks;
  vtkNew<vtkStringArray> tickLabels;
  // The first iteration too when the step leaves room for it, so that the axis reads from its
  // start (1, 5, 10, ...; but 2, 4, 6, ...).
  const bool first = step >= 5;
  for (vtkIdType i = first ? 1 : step; i <= rows; i = (i == 1 && first) ? step : i + step)
  {
    ticks->InsertNextValue(static_cast<double>(i));
    tickLabels->InsertNextValue(std::to_string(i));
  }
  bottom->SetCustomTickPositions(ticks, tickLabels);
  left->SetBehavior(vtkAxis::FIXED);
  double top = 0.0;
  if (vtkDataArray* max = vtkDataArray::SafeDownCast(table->GetColumnByName("MaxDisplacement")))
  {
    top = max->GetRange()[1];
  }
  left->SetRange(0.0, top > 0.0 ? 1.08 * top : 1.0);
  // A margin below, so that the legend does not touch the image's edge.
  const float margin = static_cast<float>(std::max(4, options.ImageHeight / 80));
  chart->SetAutoSize(false);
  chart->SetSize(vtkRectf(0.0f, margin, static_cast<float>(options.ImageWidth) - margin,
    static_cast<float>(options.ImageHeight) - margin));
  view->GetScene()->AddItem(chart);
  return SavePNG(view->GetRenderWindow(), path, error);
}

//------------------------------------------------------------------------------
// The page.

std::string Escape(const std::string& text)
{
  std::string out;
  for (char c : text)
  {
    switch (c)
    {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string Number(double value, int digits = 4)
{
  if (!std::isfinite(value))
  {
    return "n/a";
  }
  std::ostringstream text;
  text << std::setprecision(digits) << value;
  return text.str();
}

bool WriteCSV(const std::string& path, vtkTable* table, std::string& error)
{
  std::ostringstream csv;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    csv << (c ? "," : "") << table->GetColumnName(c);
  }
  csv << "\n" << std::setprecision(17);
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      csv << (c ? "," : "") << table->GetValue(r, c).ToDouble();
    }
    csv << "\n";
  }
  return WriteWholeFile(path, csv.str(), error);
}

struct PageFigures
{
  DisplacementFigures Moved;
  bool HasReference = false;
  DisplacementFigures InputError, SmoothedError;
  double CurvatureRange[2];
  double DisplacementTop;
  int Stripes;
  const char* CurvatureName;
};

std::string ParameterRows(const Options& o, const ReportData& d)
{
  std::ostringstream rows;
  auto row = [&rows](const std::string& name, const std::string& value)
  { rows << "<tr><th>" << Escape(name) << "</th><td>" << Escape(value) << "</td></tr>\n"; };
  if (o.Preset == 2)
  {
    // Auto: what it chose from the input, as its output says it.
    const AutoChoice& a = d.Auto;
    const bool sharp = a.Branch == vtkPolynomialSmoothingFilter::SHARP_BRANCH;
    row("Preset", "auto (every setting from the input)");
    row("Estimated noise", Number(a.NoiseLevel) + " mean edge lengths (median fit residual)");
    std::string branch = a.Branch == vtkPolynomialSmoothingFilter::SMOOTH_BRANCH
      ? "smooth (fits to the input's positions)"
      : sharp ? "sharp (the robust preset: filtered normals (" +
          std::to_string(d.AutoSharpFilteringPasses) + " passes, then 5 an iteration), creases kept)"
              : "none (no iteration was run)";
    if (a.OtherBranchWeight > 0.0)
    {
      branch += "; " + Number(a.OtherBranchWeight) + " of the other branch mixed in";
    }
    row("Branch kept", branch);
    if (std::isfinite(a.KernelWidth) && a.KernelWidth > 0.0)
    {
      row("Smooth branch kernel",
        "Gaussian weights of sigma " + Number(a.KernelWidth) + " mean edge lengths");
    }
    row("Widths (rings), iteration by iteration",
      a.Widths.empty() ? std::string("none") : DescribeWidths(a.Widths));
    row("Residual covariance (smooth, sharp)",
      Number(d.SmoothBranchCovariance) + ", " + Number(d.SharpBranchCovariance) +
        " square mean edge lengths");
    row("Residual energy (smooth, sharp)",
      Number(d.SmoothBranchEnergy) + ", " + Number(d.SharpBranchEnergy) +
        " square mean edge lengths; the smooth branch is kept when its covariance is nearer 0 "
        "and its energy the smaller");
    row("Iterations run", std::to_string(d.IterationsRun));
    std::string fields;
    for (const auto& field : a.Fields)
    {
      fields += (fields.empty() ? "" : "; ") + field.first + " = " + field.second;
    }
    if (!fields.empty())
    {
      row("Field data of the output", fields);
    }
    row("Boundary vertices", "smoothed along the border");
    row("Threads", std::to_string(d.Threads) + " (" + d.Backend + " SMP backend)");
    return rows.str();
  }
  row("Preset", o.Preset == 1 ? "robust" : "paper");
  row("Polynomial order", std::to_string(o.Order));
  row("Neighbourhood width (rings)",
    o.StartWidth == o.EndWidth
      ? std::to_string(o.StartWidth)
      : std::to_string(o.StartWidth) + " to " + std::to_string(o.EndWidth));
  row("Erosion angle", Number(o.ErosionAngle) + " degrees");
  row("Iterations",
    std::to_string(o.Iterations) + " requested, " + std::to_string(d.IterationsRun) + " run");
  row("Boundary vertices", o.BoundarySmoothing ? "smoothed" : "fixed");
  row("Convergence tolerance", Number(o.Tolerance) + " mean edge lengths");
  row("Update scheme", o.GaussSeidel ? "Gauss-Seidel" : "Jacobi");
  row("Threads", std::to_string(d.Threads) + " (" + d.Backend + " SMP backend)");
  return rows.str();
}

bool WritePage(const std::string& path, const Options& o, const ReportData& d, const PageFigures& f,
  bool hasConvergence, std::string& error)
{
  std::ostringstream html;
  const vtkIdType points = d.Input->GetNumberOfPoints();
  const vtkIdType cells = d.Input->GetNumberOfCells();
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<title>PolySmooth report: "
       << Escape(std::filesystem::path(d.InputPath).filename().string()) << "</title>\n<style>\n"
       << "body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1700px; }\n"
       << "table { border-collapse: collapse; margin-bottom: 1em; }\n"
       << "th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; }\n"
       << "td.n { text-align: right; font-variant-numeric: tabular-nums; }\n"
       << "figure { display: inline-block; margin: 0 1em 1em 0; vertical-align: top; }\n"
       << "figure img { max-width: 100%; border: 1px solid #ddd; }\n"
       << "figcaption { max-width: " << o.ImageWidth << "px; font-size: 0.9em; }\n"
       << "code { background: #f4f4f4; padding: 0 0.2em; }\n"
       << "</style>\n</head>\n<body>\n";
  html << "<h1>PolySmooth report</h1>\n<p>Input <code>" << Escape(d.InputPath) << "</code> ("
       << points << " points, " << cells << " cells, mean edge length " << Number(d.MeanEdgeLength)
       << "), smoothed into <code>" << Escape(d.OutputPath) << "</code> in " << Number(d.Seconds, 3)
       << " s.<br>Command: <code>" << Escape(o.CommandLine) << "</code></p>\n";

  html << "<h2>Parameters and figures</h2>\n<table>\n" << ParameterRows(o, d) << "</table>\n";
  html << "<table>\n<tr><th>Mean displacement</th><td class=\"n\">" << Number(f.Moved.Mean)
       << "</td></tr>\n<tr><th>RMS displacement</th><td class=\"n\">" << Number(f.Moved.RMS)
       << "</td></tr>\n<tr><th>95th percentile displacement</th><td class=\"n\">"
       << Number(f.Moved.P95) << "</td></tr>\n<tr><th>Max displacement</th><td class=\"n\">"
       << Number(f.Moved.Max) << "</td></tr>\n";
  if (std::isfinite(f.Moved.VolumeChangePercent))
  {
    html << "<tr><th>Volume change</th><td class=\"n\">" << Number(f.Moved.VolumeChangePercent)
         << " %</td></tr>\n";
  }
  html << "<tr><th>Vertices left unmoved (no fit, last iteration)</th><td class=\"n\">"
       << d.UnmovedVertices << "</td></tr>\n</table>\n";
  if (f.HasReference)
  {
    html << "<p>Error against the noise-free reference <code>" << Escape(d.ReferencePath)
         << "</code> (" << Escape(f.SmoothedError.Mode) << "):</p>\n<table>\n"
         << "<tr><th></th><th>input</th><th>smoothed</th></tr>\n"
         << "<tr><th>Mean distance</th><td class=\"n\">" << Number(f.InputError.Mean)
         << "</td><td class=\"n\">" << Number(f.SmoothedError.Mean) << "</td></tr>\n"
         << "<tr><th>RMS distance</th><td class=\"n\">" << Number(f.InputError.RMS)
         << "</td><td class=\"n\">" << Number(f.SmoothedError.RMS) << "</td></tr>\n"
         << "<tr><th>Max distance</th><td class=\"n\">" << Number(f.InputError.Max)
         << "</td><td class=\"n\">" << Number(f.SmoothedError.Max) << "</td></tr>\n</table>\n";
  }

  html << "<h2>Shaded</h2>\n<figure><img src=\"shaded.png\" width=\"" << o.ImageWidth
       << "\" height=\"" << o.ImageHeight << "\" alt=\"shaded input and smoothed mesh\">\n"
       << "<figcaption>Input and smoothed mesh, plainly shaded with one light from the viewer, "
       << "seen with the camera of every view here: "
       << (o.HasView ? "along the direction given with --view"
                     : "along the part's thinnest principal axis, its middle axis up")
       << ". Noise shows as mottling, waviness as soft bands."
       << "</figcaption></figure>\n";
  html << "<h2>Mean curvature</h2>\n<figure><img src=\"curvature.png\" width=\"" << o.ImageWidth
       << "\" height=\"" << o.ImageHeight << "\" alt=\"mean curvature\">\n<figcaption>Absolute "
       << "mean curvature |H| from the " << f.CurvatureName << ", on one logarithmic colour "
       << "scale for both meshes (" << Number(f.CurvatureRange[0], 3) << " to "
       << Number(f.CurvatureRange[1], 3) << " per unit length): blue is flat, red is curved. "
       << "Speckles are waviness of the surface; character lines should stay thin red lines. "
       << "Grey points have no value (boundary vertices for the 1-ring operator)."
       << "</figcaption></figure>\n";
  html << "<h2>Reflection lines</h2>\n<figure><img src=\"reflection.png\" width=\"" << o.ImageWidth
       << "\" height=\"" << o.ImageHeight
       << "\" alt=\"reflection lines\">\n<figcaption>The surfaces as mirrors of parallel light "
       << "lines across the screen (" << f.Stripes << " stripes around the light direction, "
       << "mesh normals). Wavy or broken lines show noise; a kink shows a character line."
       << "</figcaption></figure>\n";
  html << "<h2>Displacement and convergence</h2>\n<figure><img src=\"displacement.png\" width=\""
       << o.ImageWidth << "\" height=\"" << o.ImageHeight
       << "\" alt=\"displacement\">\n<figcaption>Distance each vertex moved (|smoothed - input|, "
       << "model units), coloured from 0 to the 99th percentile " << Number(f.DisplacementTop, 3)
       << " (the maximum is " << Number(f.Moved.Max, 3) << "). Large values along a character "
       << "line would mean it was smoothed over.</figcaption></figure>\n";
  if (hasConvergence)
  {
    html << "<figure><img src=\"convergence.png\" width=\"" << o.ImageWidth << "\" height=\""
         << o.ImageHeight << "\" alt=\"convergence\">\n<figcaption>Mean and maximum "
         << "displacement from the input after each iteration (the paper's Figs. 7 and 9); a "
         << "flat curve means the mesh has settled. Data: <a href=\"convergence.csv\">"
         << "convergence.csv</a>.</figcaption></figure>\n";
  }
  else
  {
    html << "<p>No iteration was run: there is no convergence graph.</p>\n";
  }

  vtkTable* table = d.Convergence;
  if (table && table->GetNumberOfRows() > 0)
  {
    html << "<h2>Convergence table</h2>\n<table>\n<tr>";
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      html << "<th>" << Escape(table->GetColumnName(c)) << "</th>";
    }
    html << "</tr>\n";
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      html << "<tr>";
      for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
      {
        html << "<td class=\"n\">" << Number(table->GetValue(r, c).ToDouble()) << "</td>";
      }
      html << "</tr>\n";
    }
    html << "</table>\n";
  }
  html << "<p>PolySmooth: polynomial fitting with neighbourhood erosion after Vieira et al., "
       << "ASME J. Computing and Information Science in Engineering (2004), "
       << "DOI 10.1115/1.1737381.</p>\n</body>\n</html>\n";
  return WriteWholeFile(path, html.str(), error);
}

//------------------------------------------------------------------------------
// The figures, one image each.

// Mean curvature on one logarithmic scale: up to the 99th percentile of both meshes, three
// decades down.
bool CurvatureFigure(const std::string& path, const Options& options, const ReportData& data,
  const ViewFrame& view, PageFigures& figures, std::string& error)
{
  auto input = AbsoluteMeanCurvature(data.Input, options.CurvatureMethod);
  auto smoothed = AbsoluteMeanCurvature(data.Smoothed, options.CurvatureMethod);
  auto both = Values(input->GetPointData()->GetArray("Absolute_Mean_Curvature"));
  const auto values = Values(smoothed->GetPointData()->GetArray("Absolute_Mean_Curvature"));
  both.insert(both.end(), values.begin(), values.end());
  double high = Percentile(both, 0.99);
  if (!(high > 0.0))
  {
    high = data.MeanEdgeLength > 0.0 ? 0.1 / data.MeanEdgeLength : 1.0;
  }
  figures.CurvatureRange[0] = high / 1000.0;
  figures.CurvatureRange[1] = high;
  figures.CurvatureName = options.CurvatureMethod == vtkMeshCurvatures::FITTED
    ? "quadric fit over 2 rings (vtkMeshCurvatures FITTED)"
    : "1-ring operator of Meyer et al., as in the paper (vtkMeshCurvatures ONE_RING)";
  auto lut = CoolToWarm(figures.CurvatureRange[0], figures.CurvatureRange[1], true);
  vtkPolyData* meshes[2] = { input, smoothed };
  const std::string titles[2] = { "Input", "Smoothed" };
  return RenderPair(path, options, view, meshes, titles, "Absolute_Mean_Curvature", lut, true,
    "Absolute mean curvature |H|", error);
}

// @p mesh with area-weighted vertex normals of its polygons, for smooth shading: the noise
// shows as mottling, and the smoothed mesh is shaded from its own positions.
vtkSmartPointer<vtkPolyData> WithVertexNormals(vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  std::vector<double> sums(static_cast<size_t>(3 * n), 0.0);
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    Vector first, a, b, area = { { 0.0, 0.0, 0.0 } };
    mesh->GetPoint(ids[0], first.data());
    for (vtkIdType k = 1; k + 1 < npts; ++k)
    {
      mesh->GetPoint(ids[k], a.data());
      mesh->GetPoint(ids[k + 1], b.data());
      const Vector t = Cross({ { a[0] - first[0], a[1] - first[1], a[2] - first[2] } },
        { { b[0] - first[0], b[1] - first[1], b[2] - first[2] } });
      for (int c = 0; c < 3; ++c)
      {
        area[c] += t[c];
      }
    }
    if (!std::isfinite(area[0] + area[1] + area[2]))
    {
      continue;
    }
    for (vtkIdType k = 0; k < npts; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        sums[3 * ids[k] + c] += area[c];
      }
    }
  }
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    Vector v = { { sums[3 * i], sums[3 * i + 1], sums[3 * i + 2] } };
    if (vtkMath::Normalize(v.data()) == 0.0)
    {
      v = { { 0.0, 0.0, 1.0 } };
    }
    normals->SetTuple(i, v.data());
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->CopyStructure(mesh);
  result->GetPointData()->SetNormals(normals);
  return result;
}

// The plain shaded pair: input and smoothed under one light and one camera.
bool ShadedFigure(const std::string& path, const Options& options, const ReportData& data,
  const ViewFrame& view, std::string& error)
{
  auto input = WithVertexNormals(data.Input);
  auto smoothed = WithVertexNormals(data.Smoothed);
  vtkPolyData* meshes[2] = { input, smoothed };
  const std::string titles[2] = { "Input", "Smoothed" };
  return RenderPair(path, options, view, meshes, titles, nullptr, nullptr, true, "", error);
}

// Reflection lines seen along the view direction, light lines across the screen.
bool ReflectionFigure(const std::string& path, const Options& options, const ReportData& data,
  const ViewFrame& view, PageFigures& figures, std::string& error)
{
  figures.Stripes = options.Stripes > 0 ? options.Stripes : AutomaticStripes(data.Smoothed, view);
  auto input = ReflectionLines(data.Input, view, figures.Stripes);
  auto smoothed = ReflectionLines(data.Smoothed, view, figures.Stripes);
  auto lut = StripeTable(figures.Stripes);
  vtkPolyData* meshes[2] = { input, smoothed };
  const std::string titles[2] = { "Input", "Smoothed" };
  return RenderPair(path, options, view, meshes, titles, "ReflectionPhase", lut, false, "", error);
}

// The smoothed mesh coloured by how far each vertex moved, up to the 99th percentile, so that a
// few far-moved vertices neither wash the map out nor change all of its colours.
bool DisplacementFigure(const std::string& path, const Options& options, const ReportData& data,
  const ViewFrame& view, PageFigures& figures, std::string& error)
{
  auto moved = Displacement(data.Input, data.Smoothed, figures.Moved);
  figures.DisplacementTop =
    Percentile(Values(moved->GetPointData()->GetArray("DisplacementMagnitude")), 0.99);
  auto lut = CoolToWarm(0.0, figures.DisplacementTop > 0.0 ? figures.DisplacementTop : 1.0, false);
  Canvas canvas(options.ImageWidth, options.ImageHeight);
  double aspect;
  vtkRenderer* renderer = AddTitledView(canvas, 0.0, ColourBarFraction, 1.0, 1.0,
    "Smoothed: displacement, mean " + Number(figures.Moved.Mean, 3) + ", max " +
      Number(figures.Moved.Max, 3),
    aspect);
  vtkNew<vtkCamera> camera;
  PlaceCamera(camera, view, aspect, 1.04);
  renderer->SetActiveCamera(camera);
  AddMesh(renderer, moved, "DisplacementMagnitude", lut, true);
  renderer->ResetCameraClippingRange();
  AddScalarBar(canvas.AddRenderer(0.0, 0.0, 1.0, ColourBarFraction), lut,
    "Displacement |smoothed - input| (red: the 1 % that moved most)", canvas.FontSize(0.024),
    canvas.Width, static_cast<int>(ColourBarFraction * canvas.Height));
  return SavePNG(canvas.Window, path, error);
}

// Every file of the report but its folder; @p file names one and records it.
bool WriteFigures(const std::function<std::string(const char*)>& file, const Options& options,
  const ReportData& data, const ViewFrame& view, PageFigures& figures, std::string& error)
{
  if (!ShadedFigure(file("shaded.png"), options, data, view, error) ||
    !CurvatureFigure(file("curvature.png"), options, data, view, figures, error) ||
    !ReflectionFigure(file("reflection.png"), options, data, view, figures, error) ||
    !DisplacementFigure(file("displacement.png"), options, data, view, figures, error))
  {
    return false;
  }
  if (data.Reference)
  {
    Displacement(data.Reference, data.Input, figures.InputError);
    Displacement(data.Reference, data.Smoothed, figures.SmoothedError);
    figures.HasReference = true;
  }
  const bool hasConvergence = data.Convergence && data.Convergence->GetNumberOfRows() > 0;
  if (hasConvergence &&
    (!RenderConvergence(file("convergence.png"), options, data.Convergence, error) ||
      !WriteCSV(file("convergence.csv"), data.Convergence, error)))
  {
    return false;
  }
  return WritePage(file("report.html"), options, data, figures, hasConvergence, error);
}

}

//------------------------------------------------------------------------------
bool WriteReport(const std::string& directory, const Options& options, const ReportData& data,
  std::vector<std::string>& files, std::string& error)
{
  namespace fs = std::filesystem;
  std::error_code code;
  fs::create_directories(directory, code);
  if (code || !fs::is_directory(directory))
  {
    error = "cannot create the report folder '" + directory + "': " + code.message();
    return false;
  }
  auto file = [&directory, &files](const char* name)
  {
    files.push_back((fs::path(directory) / name).string());
    return files.back();
  };
  // The meshes without their invalid cells (point ids out of range, polygons of fewer than 3
  // points): the view, the measuring filters and the renderer read every cell's points.
  ReportData valid = data;
  vtkSmartPointer<vtkPolyData> kept[3];
  vtkPolyData** meshes[3] = { &valid.Input, &valid.Smoothed, &valid.Reference };
  const char* names[3] = { "input", "smoothed mesh", "reference" };
  for (int m = 0; m < 3; ++m)
  {
    polysmooth::CellCheck check;
    kept[m] = polysmooth::DropInvalidCells(*meshes[m], check);
    *meshes[m] = kept[m];
    if (check.GetNumberOfInvalidCells() > 0)
    {
      Console::Get().Warning(std::string("the report leaves out invalid cells of the ") +
        names[m] + ": " + check.Describe());
    }
  }
  const ViewFrame view = ComputeView(valid.Input, options);
  PageFigures figures;
  Console::Get().MuteVTKWarnings();
  const bool written = WriteFigures(file, options, valid, view, figures, error);
  Console::Get().UnmuteVTKWarnings();
  return written;
}

//------------------------------------------------------------------------------
namespace
{

// The value of a field array as text: its first tuple, components named where they have names.
std::string FieldValue(vtkAbstractArray* array)
{
  const int components = array->GetNumberOfComponents();
  if (array->GetNumberOfTuples() < 1 || components < 1)
  {
    return "(empty)";
  }
  vtkDataArray* numbers = vtkDataArray::SafeDownCast(array);
  std::string text;
  for (int c = 0; c < components; ++c)
  {
    const char* name = array->GetComponentName(c);
    std::string value = numbers ? Number(numbers->GetComponent(0, c))
                                : array->GetVariantValue(c).ToString();
    if (numbers && numbers->GetDataType() != VTK_FLOAT && numbers->GetDataType() != VTK_DOUBLE)
    {
      value = std::to_string(static_cast<long long>(numbers->GetComponent(0, c)));
    }
    text += (c ? ", " : "") + (name && *name ? std::string(name) + " " : std::string()) + value;
  }
  if (components > 1)
  {
    text = "(" + text + ")";
  }
  if (array->GetNumberOfTuples() > 1)
  {
    text += " and " + std::to_string(array->GetNumberOfTuples() - 1) + " more tuples";
  }
  return text;
}

double FieldNumber(vtkFieldData* fields, const char* name)
{
  vtkDataArray* array = fields ? fields->GetArray(name) : nullptr;
  return array && array->GetNumberOfTuples() > 0 ? array->GetComponent(0, 0)
                                                 : std::numeric_limits<double>::quiet_NaN();
}

}

AutoChoice ReadAutoChoice(vtkPolynomialSmoothingFilter* filter)
{
  AutoChoice choice;
  vtkPolyData* output = filter ? filter->GetOutput() : nullptr;
  vtkFieldData* fields = output ? output->GetFieldData() : nullptr;
  if (!fields || !fields->GetArray("AutoBranch") ||
    filter->GetPreset() != vtkPolynomialSmoothingFilter::AUTO)
  {
    return choice;
  }
  choice.Ran = true;
  choice.Branch = static_cast<int>(FieldNumber(fields, "AutoBranch"));
  choice.NoiseLevel = FieldNumber(fields, "EstimatedNoiseLevel");
  choice.OtherBranchWeight = FieldNumber(fields, "AutoOtherBranchWeight");
  choice.KernelWidth = FieldNumber(fields, "AutoKernelWidth");
  if (!std::isfinite(choice.KernelWidth))
  {
    choice.KernelWidth = filter->GetAutoKernelWidth();
  }
  vtkTable* table = filter->GetConvergenceTable();
  if (table && table->GetColumnByName("Width"))
  {
    for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
    {
      choice.Widths.push_back(static_cast<int>(table->GetValueByName(r, "Width").ToDouble()));
    }
  }
  choice.Iterations = filter->GetNumberOfIterationsRun();
  for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* array = fields->GetAbstractArray(a);
    const std::string name = array && array->GetName() ? array->GetName() : "";
    if (name.compare(0, 4, "Auto") == 0 || name == "EstimatedNoiseLevel" ||
      name == "ResidualCovariance" || name == "ResidualEnergy")
    {
      std::string value = FieldValue(array);
      if (name == "AutoBranch")
      {
        value += choice.Branch == vtkPolynomialSmoothingFilter::SMOOTH_BRANCH ? " (smooth)"
          : choice.Branch == vtkPolynomialSmoothingFilter::SHARP_BRANCH       ? " (sharp)"
                                                                              : " (none)";
      }
      choice.Fields.emplace_back(name, value);
    }
  }
  return choice;
}

std::string DescribeWidths(const std::vector<int>& widths)
{
  std::string text;
  for (size_t i = 0; i < widths.size();)
  {
    size_t j = i;
    while (j < widths.size() && widths[j] == widths[i])
    {
      ++j;
    }
    text += (text.empty() ? "" : ", ") + std::to_string(widths[i]) +
      (j - i > 1 ? " x" + std::to_string(j - i) : std::string());
    i = j;
  }
  return text;
}

}
