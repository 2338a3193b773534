// An abort raised from a progress observer ends a run within one iteration, in both presets,
// skips the robust preset's alignment passes, and leaves a valid output: exactly the output of a
// run that had stopped there by itself.
#include "PolySmoothTestUtilities.h"
#include "vtkPolynomialSmoothingFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <cmath>

using namespace polysmooth_test;

namespace
{
// Aborts at the progress event that ends iteration AbortAfter (1-based).
struct AbortState
{
  int AbortAfter = 0;
  int IterationEvents = 0;
};

void AbortOnProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
{
  auto* state = static_cast<AbortState*>(clientData);
  const double progress = *static_cast<double*>(callData);
  // The executive adds a 0 before the run and a 1 after it (unless aborted).
  if (progress <= 0.0 || state->IterationEvents >= state->AbortAfter)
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
  return check.Result();
}
