// Smooths a generated noisy body panel with PolySmooth and prints the figures: how far the
// vertices moved, and how much closer the panel came to its noise-free twin.
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkSMPTools.h"
#include "vtkSyntheticPanelSource.h"
#include "vtkTable.h"
#include "vtkVertexDisplacementFilter.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>

int main()
{
  // Every core, through the thread pool of the STDThread backend (before any other SMP use).
  vtkSMPTools::SetBackend("STDThread");

  // A 200 x 150 panel with a character line, with and without Gaussian noise of 0.05 mean
  // edge lengths along the normals; both have the same points in the same order.
  vtkNew<vtkSyntheticPanelSource> clean;
  clean->SetResolution(130, 98);
  clean->SetSize(200.0, 150.0);
  vtkNew<vtkSyntheticPanelSource> noisy;
  noisy->SetResolution(130, 98);
  noisy->SetSize(200.0, 150.0);
  noisy->SetNoiseLevel(0.05);

  // The paper's settings are the defaults: order 3, widths 6 to 2, 10 iterations, 5 degrees.
  vtkNew<vtkPolynomialSmoothingFilter> smoother;
  smoother->SetInputConnection(noisy->GetOutputPort());
  smoother->Update();

  vtkNew<vtkVertexDisplacementFilter> before;
  before->SetReferenceConnection(clean->GetOutputPort());
  before->SetDeformedConnection(noisy->GetOutputPort());
  before->Update();
  vtkNew<vtkVertexDisplacementFilter> after;
  after->SetReferenceConnection(clean->GetOutputPort());
  after->SetDeformedConnection(smoother->GetOutputPort());
  after->Update();

  vtkTable* convergence = smoother->GetConvergenceTable();
  const vtkIdType last = convergence->GetNumberOfRows() - 1;
  std::cout << "panel: " << smoother->GetOutput()->GetNumberOfPoints() << " points, "
            << smoother->GetOutput()->GetNumberOfPolys() << " triangles, "
            << vtkSMPTools::GetEstimatedNumberOfThreads() << " threads ("
            << vtkSMPTools::GetBackend() << ")\n"
            << "iterations run: " << smoother->GetNumberOfIterationsRun() << "\n"
            << "mean displacement: "
            << convergence->GetValueByName(last, "MeanDisplacement").ToDouble() << "\n"
            << "max displacement: "
            << convergence->GetValueByName(last, "MaxDisplacement").ToDouble() << "\n"
            << "vertices left unmoved: " << smoother->GetNumberOfUnmovedVertices() << "\n"
            << "RMS distance to the clean panel: " << before->GetRMSDisplacement() << " before, "
            << after->GetRMSDisplacement() << " after smoothing" << std::endl;
  return after->GetRMSDisplacement() < before->GetRMSDisplacement() ? 0 : 1;
}
