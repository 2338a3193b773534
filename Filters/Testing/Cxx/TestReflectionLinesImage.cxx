// Image regression: reflection lines (zebra stripes) of the bundled noisy sample (left) and of
// the same panel smoothed with the paper's settings (right), seen from above along the
// reflection filter's default view direction. Noise makes the stripes ragged; the smoothed
// panel must show long, even bands bending only at the character line. Any change in the
// smoothed normals moves the band edges, so a wrong smoothing fails the comparison. Baseline:
// Filters/Testing/Data/Baseline/TestReflectionLinesImage.png; a failing run leaves its image in
// the build tree's Testing/Temporary.
#include "PolySmoothImageTesting.h"
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkReflectionLinesFilter.h"

#include "vtkActor.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataReader.h"

using namespace polysmooth_test;

namespace
{
constexpr int StripeCount = 36;

/// Black and white bands of half a stripe each over the whole phase range, so that colouring
/// by "ReflectionPhase" with scalars interpolated before mapping gives crisp band edges.
vtkSmartPointer<vtkLookupTable> MakeZebraTable()
{
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(2 * StripeCount);
  lut->SetTableRange(-0.5 * StripeCount, 0.5 * StripeCount);
  for (int i = 0; i < 2 * StripeCount; ++i)
  {
    // Entry i starts at phase -StripeCount/2 + i/2: white where the phase's fraction is < 1/2.
    const double start = -0.5 * StripeCount + 0.5 * i;
    const double fraction = start - std::floor(start + 1e-9);
    const double grey = fraction < 0.25 ? 1.0 : 0.0;
    lut->SetTableValue(i, grey, grey, grey, 1.0);
  }
  lut->SetNanColor(1.0, 0.0, 0.0, 1.0);
  return lut;
}

void AddPanel(vtkRenderWindow* window, vtkAlgorithmOutput* surface, double xmin, double xmax,
  vtkLookupTable* lut)
{
  vtkNew<vtkReflectionLinesFilter> reflection;
  reflection->SetInputConnection(surface);
  reflection->SetStripeCount(StripeCount);

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reflection->GetOutputPort());
  mapper->SetLookupTable(lut);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("ReflectionPhase");
  mapper->SetScalarRange(-0.5 * StripeCount, 0.5 * StripeCount);
  mapper->UseLookupTableScalarRangeOff();
  mapper->InterpolateScalarsBeforeMappingOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff(); // the stripes are the shading

  vtkNew<vtkRenderer> renderer;
  renderer->SetViewport(xmin, 0.0, xmax, 1.0);
  renderer->AddActor(actor);
  renderer->SetBackground(0.32, 0.34, 0.43);
  LookAtPanelFromAbove(renderer);
  window->AddRenderer(renderer);
}
} // namespace

int TestReflectionLinesImage(int argc, char* argv[])
{
  Checker check("TestReflectionLinesImage");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(POLYSMOOTH_SAMPLE_DIR) + "/panel_noisy.vtp").c_str());
  vtkNew<vtkPolynomialSmoothingFilter> smoothing; // the paper's settings are the defaults
  smoothing->SetInputConnection(reader->GetOutputPort());
  smoothing->Update();
  if (!check.Expect(smoothing->GetOutput()->GetNumberOfPoints() > 40000 &&
        smoothing->GetNumberOfIterationsRun() == 10,
        "the sample must be read and smoothed for ten iterations"))
  {
    return check.Result();
  }

  auto lut = MakeZebraTable();
  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(800, 310);
  AddPanel(window, reader->GetOutputPort(), 0.0, 0.5, lut);
  AddPanel(window, smoothing->GetOutputPort(), 0.5, 1.0, lut);
  ExpectMatchesBaseline(check, window, argc, argv);
  return check.Result();
}
