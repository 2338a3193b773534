// An abort raised from a progress observer ends a run within one iteration, in both presets,
// skips the robust preset's alignment passes, and leaves a valid output: exactly the output of a
// run that had stopped there by itself. Auto aborted during its sharp branch outputs its
// finished smooth branch alone, wherever the sharp branch stopped.
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <cmath>

using namespace polysmooth_test;

namespace
{
// Aborts at the progress event that ends iteration AbortAfter (1-based), counting the events
// above Above (Auto: 0.5, its sharp branch's iterations).
struct AbortState
{
  int AbortAfter = 0;
  int IterationEvents = 0;
  double Above = 0.0;
};

void AbortOnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* state = static_cast<AbortState*>(clientData);
  const double progress = *static_cast<double*>(callData);
  // The executive adds a 0 before the run and a 1 after it (unless aborted).
  if (progress <= state->Above || state->IterationEvents >= state->AbortAfter)
  {
    return;
  }
  ++state->IterationEvents;
  if (state->IterationEvents == state->AbortAfter)
  {
    static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
  }
}

void CheckAbort(Checker& check, vtkPolyData* input, int preset, int iterations, int abortAfter)
{
  const std::string name = std::string(preset == vtkPolynomialSmoothingFilter::ROBUST ? "Robust"
                                                                                        : "Paper") +
    ", " + std::to_string(iterations) + " iterations, abort after " + std::to_string(abortAfter);
  AbortState state;
  state.AbortAfter = abortAfter;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(AbortOnProgress);
  observer->SetClientData(&state);

  vtkNew<vtkPolynomialSmoothingFilter> aborted;
  aborted->SetInputData(input);
  aborted->SetPreset(preset);
  aborted->SetNumberOfIterations(iterations);
  aborted->SetEndWidth(aborted->GetStartWidth()); // the same width whatever the iterations
  aborted->AddObserver(vtkCommand::ProgressEvent, observer);
  aborted->Update();

  // The run that stops there by itself, without the alignment passes the abort skipped.
  vtkNew<vtkPolynomialSmoothingFilter> reference;
  reference->SetInputData(input);
  reference->SetPreset(preset);
  reference->SetNumberOfIterations(abortAfter);
  reference->SetEndWidth(reference->GetStartWidth());
  reference->SetAlignmentPasses(0);
  reference->Update();

  vtkPolyData* output = aborted->GetOutput();
  check.Expect(aborted->GetNumberOfIterationsRun() == abortAfter,
    name + ": iterations run " + std::to_string(aborted->GetNumberOfIterationsRun()));
  check.Expect(aborted->GetConvergenceTable()->GetNumberOfRows() == abortAfter,
    name + ": one convergence row per iteration run");
  check.Expect(output->GetNumberOfPoints() == input->GetNumberOfPoints() &&
      output->GetNumberOfPolys() == input->GetNumberOfPolys(),
    name + ": the output keeps the input's points and polygons");
  check.Expect(AllFinite(output), name + ": finite output points");
  check.Expect(BitIdentical(output, reference->GetOutput()),
    name + ": the output is that of a run of " + std::to_string(abortAfter) +
      " iterations without alignment");
  check.Expect(MaxPointDistance(output, input) > 0.0, name + ": the points moved");

  // The flag is the caller's to clear (VTK 9.2's executive leaves it set); cleared, the next
  // run runs every iteration.
  aborted->RemoveObserver(observer);
  aborted->SetAbortExecute(0);
  aborted->Modified();
  aborted->Update();
  check.Expect(aborted->GetNumberOfIterationsRun() == iterations,
    name + ": a later run runs every iteration");
}

// Auto, aborted at the sharpEvents-th progress event of its sharp branch (the second half).
vtkSmartPointer<vtkPolynomialSmoothingFilter> RunAutoAborted(vtkPolyData* input, int sharpEvents)
{
  AbortState state;
  state.AbortAfter = sharpEvents;
  state.Above = 0.5;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(AbortOnProgress);
  observer->SetClientData(&state);
  auto smooth = vtkSmartPointer<vtkPolynomialSmoothingFilter>::New();
  smooth->SetInputData(input);
  smooth->SetPresetToAuto();
  smooth->AddObserver(vtkCommand::ProgressEvent, observer);
  smooth->Update();
  smooth->RemoveObserver(observer);
  smooth->SetAbortExecute(0);
  return smooth;
}

void CheckAutoAbort(Checker& check, vtkPolyData* input)
{
  // Aborted after the sharp branch's first iteration, and after its third: the same output,
  // the smooth branch alone (a part-done sharp branch mixed in would differ between the two).
  auto early = RunAutoAborted(input, 1);
  auto later = RunAutoAborted(input, 3);
  vtkNew<vtkPolynomialSmoothingFilter> whole;
  whole->SetInputData(input);
  whole->SetPresetToAuto();
  whole->Update();
  check.Expect(whole->GetAutoOtherBranchWeight() > 0.0 && whole->GetSharpBranchEnergy() > 0.0,
    "Auto, not aborted: the other branch is mixed in");
  for (auto* run : { early.Get(), later.Get() })
  {
    vtkPolyData* output = run->GetOutput();
    check.Expect(run->GetAutoBranch() == vtkPolynomialSmoothingFilter::SMOOTH_BRANCH,
      "Auto, aborted in the sharp branch: the smooth branch is the output");
    check.Expect(run->GetAutoOtherBranchWeight() == 0.0 && run->GetSharpBranchEnergy() == 0.0 &&
        run->GetSharpBranchCovariance() == 0.0,
      "Auto, aborted in the sharp branch: nothing of it is mixed in or reported");
    check.Expect(run->GetNumberOfIterationsRun() == whole->GetNumberOfIterationsRun() ||
        whole->GetAutoBranch() == vtkPolynomialSmoothingFilter::SHARP_BRANCH,
      "Auto, aborted in the sharp branch: the smooth branch's iterations all ran");
    check.Expect(output->GetNumberOfPoints() == input->GetNumberOfPoints() &&
        output->GetNumberOfPolys() == input->GetNumberOfPolys() && AllFinite(output),
      "Auto, aborted in the sharp branch: the input's points and polygons, finite");
    check.Expect(MaxPointDistance(output, input) > 0.0, "Auto, aborted: the points moved");
  }
  check.Expect(BitIdentical(early->GetOutput(), later->GetOutput()),
    "Auto, aborted after 1 or 3 of the sharp branch's iterations: the same output");
  check.Expect(!BitIdentical(early->GetOutput(), whole->GetOutput()),
    "Auto, aborted: not the output of the whole run");
}
} // namespace

int TestPolynomialSmoothingAbort(int, char*[])
{
  Checker check("TestPolynomialSmoothingAbort");
  auto sphere = MakeSphere(1.0, 4);
  const double sigma = 0.05 * MeanEdgeLength(sphere);
  auto noisy = AddNoise(sphere, sigma, 5, [](const double* x) {
    const double l = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    return std::array<double, 3>{ x[0] / l, x[1] / l, x[2] / l };
  });
  for (int preset : { vtkPolynomialSmoothingFilter::PAPER, vtkPolynomialSmoothingFilter::ROBUST })
  {
    CheckAbort(check, noisy, preset, 40, 1); // a long run ends after its first iteration
    CheckAbort(check, noisy, preset, 3, 3);  // at the last one: the alignment is skipped
  }
  CheckAutoAbort(check, noisy);
  return check.Result();
}
