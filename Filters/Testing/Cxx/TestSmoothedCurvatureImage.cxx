// Image regression: the bundled sample (Data/panel_noisy.vtp) smoothed with the paper's settings
// (cubic fit, 5 degrees, 10 iterations, width 6 -> 2), coloured by the fitted mean curvature
// over a fixed range, seen from above. The curvature shows every bit of waviness the smoothing
// leaves, so a wrong order, erosion or iteration count changes the picture well past the
// threshold. Baseline: Filters/Testing/Data/Baseline/TestSmoothedCurvatureImage.png; a failing
// run leaves its image in the build tree's Testing/Temporary.
#include "PolySmoothImageTesting.h"
#include "vtkMeshCurvatures.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkActor.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataReader.h"

using namespace polysmooth_test;

int TestSmoothedCurvatureImage(int argc, char* argv[])
{
  Checker check("TestSmoothedCurvatureImage");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((std::string(POLYSMOOTH_SAMPLE_DIR) + "/panel_noisy.vtp").c_str());

  vtkNew<vtkPolynomialSmoothingFilter> smoothing; // the paper's settings are the defaults
  smoothing->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMeshCurvatures> curvatures; // fitted quadric over 2 rings, no erosion
  curvatures->SetInputConnection(smoothing->GetOutputPort());
  curvatures->Update();
  if (!check.Expect(curvatures->GetOutput()->GetNumberOfPoints() > 40000 &&
        smoothing->GetNumberOfIterationsRun() == 10,
        "the sample must be read and smoothed for ten iterations"))
  {
    return check.Result();
  }

  // Blue (low) to red (high) as in the paper's plots; the range is fixed so that the colours
  // mean the same in every run: the clean panel's mean curvature lies within +-0.0007 /mm away
  // from the character line, the noisy sample's spreads over +-0.02 /mm.
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);
  lut->SetNumberOfTableValues(256);
  lut->SetNanColor(0.5, 0.5, 0.5, 1.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(curvatures->GetOutputPort());
  mapper->SetLookupTable(lut);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Mean_Curvature");
  mapper->SetScalarRange(-0.01, 0.01);
  mapper->UseLookupTableScalarRangeOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.3);
  actor->GetProperty()->SetDiffuse(0.7);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1.0, 1.0, 1.0);
  LookAtPanelFromAbove(renderer);

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetSize(500, 380);
  window->AddRenderer(renderer);
  ExpectMatchesBaseline(check, window, argc, argv);
  return check.Result();
}
