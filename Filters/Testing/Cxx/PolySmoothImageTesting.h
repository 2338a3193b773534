// What the image regression tests share: the view of the sample panel and the comparison with
// the baseline.
#ifndef PolySmoothImageTesting_h
#define PolySmoothImageTesting_h

#include "PolySmoothTestUtilities.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

namespace polysmooth_test
{

/// The 400 x 300 sample panel seen from above along (0, 0, -1) (the reflection filter's default
/// view direction), in parallel projection.
inline void LookAtPanelFromAbove(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetParallelProjection(true);
  camera->SetFocalPoint(200.0, 150.0, 0.0);
  camera->SetPosition(200.0, 150.0, 1000.0);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(160.0);
  renderer->ResetCameraClippingRange();
}

/// Renders @p window and expects it to match the test's baseline (-I: interactive afterwards).
inline void ExpectMatchesBaseline(Checker& check, vtkRenderWindow* window, int argc, char* argv[])
{
  vtkNew<vtkRenderWindowInteractor> interactor;
  interactor->SetRenderWindow(window);
  window->Render();
  // 0.5 lets a few pixels flip with the rounding of the fits (a visible dot scores about 0.14),
  // while 9 iterations instead of 10 already score 0.7 to 2.
  const int result = vtkRegressionTestImageThreshold(window, 0.5);
  if (result == vtkRegressionTester::DO_INTERACTOR)
  {
    interactor->Start();
  }
  check.Expect(result != vtkRegressionTester::FAILED, "image must match the baseline");
}

} // namespace polysmooth_test

#endif
