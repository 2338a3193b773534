// One model of settings: each preset uses a known set of settings, and a run with a setting that
// the preset does not use warns and names it (every setting, every preset); Auto's own settings
// (AutoStrength: 1 is Auto as it chooses, less leaves more noise on a noisy plane, more leaves
// less; AutoBoundarySmoothing off keeps the border where it is) and its choices reported in the
// field data and in one line of text.
#include "PolySmoothTestUtilities.h"

#include "vtkPolynomialSmoothingFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace polysmooth_test;

namespace
{
using F = vtkPolynomialSmoothingFilter;
// Every setting, and a change that moves it off its default.
struct Change
{
  const char* Name;
  std::function<void(F*)> Apply;
};
const std::vector<Change>& Changes()
{
  static const std::vector<Change> changes = {
    { "PolynomialOrder", [](F* f) { f->SetPolynomialOrder(2); } },
    { "ErosionAngle", [](F* f) { f->SetErosionAngle(10.0); } },
    { "NumberOfIterations", [](F* f) { f->SetNumberOfIterations(2); } },
    { "StartWidth", [](F* f) { f->SetStartWidth(4); } },
    { "EndWidth", [](F* f) { f->SetEndWidth(3); } },
    { "BoundarySmoothing", [](F* f) { f->SetBoundarySmoothing(true); } },
    { "ConvergenceTolerance", [](F* f) { f->SetConvergenceTolerance(0.01); } },
    { "UpdateScheme", [](F* f) { f->SetUpdateSchemeToGaussSeidel(); } },
    { "AutoStrength", [](F* f) { f->SetAutoStrength(0.5); } },
    { "AutoBoundarySmoothing", [](F* f) { f->SetAutoBoundarySmoothing(false); } },
    { "NormalFiltering", [](F* f) { f->SetNormalFiltering(true); } },
    { "NormalFilteringFirstPasses", [](F* f) { f->SetNormalFilteringFirstPasses(3); } },
    { "NormalFilteringPasses", [](F* f) { f->SetNormalFilteringPasses(2); } },
    { "NormalFilteringSpatialSigma", [](F* f) { f->SetNormalFilteringSpatialSigma(2.0); } },
    { "NormalFilteringRangeSigma", [](F* f) { f->SetNormalFilteringRangeSigma(0.3); } },
    { "FaceBasedErosion", [](F* f) { f->SetFaceBasedErosion(true); } },
    { "ConnectedErosion", [](F* f) { f->SetConnectedErosion(true); } },
    { "MultiSurfaceUpdate", [](F* f) { f->SetMultiSurfaceUpdate(true); } },
    { "ClusterAngle", [](F* f) { f->SetClusterAngle(45.0); } },
    { "MinimumClusterFaces", [](F* f) { f->SetMinimumClusterFaces(3); } },
    { "MaximumSurfaceMove", [](F* f) { f->SetMaximumSurfaceMove(1.0); } },
    { "MaximumErosionAngle", [](F* f) { f->SetMaximumErosionAngle(30.0); } },
    { "MinimumPointsPerCoefficient", [](F* f) { f->SetMinimumPointsPerCoefficient(3); } },
    { "AlignmentPasses", [](F* f) { f->SetAlignmentPasses(2); } },
    { "AlignmentRangeSigma", [](F* f) { f->SetAlignmentRangeSigma(0.2); } },
    { "AlignAlongMedianNormal", [](F* f) { f->SetAlignAlongMedianNormal(false); } },
    { "PreserveVolume", [](F* f) { f->SetPreserveVolume(true); } },
    { "AutomaticParameters", [](F* f) { f->SetAutomaticParameters(true); } },
    { "ResidualTolerance", [](F* f) { f->SetResidualTolerance(0.01); } },
  };
  return changes;
}

// A noisy plane, 24 x 24 vertices, edge 1, noise 0.1 along z.
vtkSmartPointer<vtkPolyData> NoisyPlane()
{
  vtkSmartPointer<vtkPolyData> plane = MakeHeightField(24, 24, 1.0, [](double, double) { return 0.0; });
  Gaussian noise(7);
  vtkPoints* points = plane->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    x[2] = 0.1 * noise.Next();
    points->SetPoint(p, x);
  }
  return plane;
}

// RMS height of the interior points (at least 3 edges from the border) of a plane z = 0.
double InteriorRMS(vtkPolyData* mesh)
{
  double sum = 0.0;
  int count = 0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    if (x[0] >= 3.0 && x[0] <= 20.0 && x[1] >= 3.0 && x[1] <= 20.0)
    {
      sum += x[2] * x[2];
      ++count;
    }
  }
  return count ? std::sqrt(sum / count) : 0.0;
}

struct Run
{
  vtkSmartPointer<vtkPolyData> Output;
  std::vector<std::string> Unused;
  std::string Choices;
  int Iterations = 0;
};

Run Smooth(vtkPolyData* input, int preset, const std::function<void(F*)>& change)
{
  vtkNew<F> filter;
  filter->SetPreset(preset);
  if (change)
  {
    change(filter);
  }
  WarningLog warnings(filter);
  filter->SetInputData(input);
  filter->Update();
  Run run;
  run.Output = vtkSmartPointer<vtkPolyData>::New();
  run.Output->DeepCopy(filter->GetOutput());
  run.Unused = warnings.Containing("does not use");
  run.Choices = filter->GetAutoChoices();
  run.Iterations = filter->GetNumberOfIterationsRun();
  return run;
}
} // namespace

int TestPolynomialSmoothingSettings(int, char*[])
{
  Checker check("TestPolynomialSmoothingSettings");
  const vtkSmartPointer<vtkPolyData> plane = NoisyPlane();
  const vtkSmartPointer<vtkPolyData> small = MakeHeightField(8, 8, 1.0,
    [](double x, double y) { return 0.05 * std::sin(3.0 * x + 2.0 * y); });

  // Every setting has presets that use it; the Auto settings only Auto, the others only Paper
  // and Robust.
  const int paperRobust = (1 << F::PAPER) | (1 << F::ROBUST);
  for (const Change& change : Changes())
  {
    const int mask = F::GetPresetsUsingSetting(change.Name);
    const bool autoSetting = std::string(change.Name).rfind("Auto", 0) == 0 &&
      std::string(change.Name) != "AutomaticParameters";
    check.Expect(mask == (autoSetting ? (1 << F::AUTO) : paperRobust),
      std::string(change.Name) + ": used by the expected presets");
  }
  for (const char* common : { "Preset", "OutputPointsPrecision", "GenerateDisplacement",
         "GenerateFitResidual", "GenerateNeighborhoodSize", "ReportAutoChoices",
         "WarnIgnoredSettings" })
  {
    check.Expect(F::GetPresetsUsingSetting(common) == 7, std::string(common) + ": every preset");
  }
  check.Expect(F::GetPresetsUsingSetting("NoSuchSetting") == 0 &&
      F::GetPresetsUsingSetting(nullptr) == 0,
    "an unknown name is no setting");

  // Defaults: no warning under any preset.
  for (int preset : { F::PAPER, F::ROBUST, F::AUTO })
  {
    const Run run = Smooth(small, preset, nullptr);
    check.Expect(run.Unused.empty(), "defaults warn of nothing, preset " + std::to_string(preset));
  }
  // Each setting changed: a warning that names it exactly where the preset does not use it.
  for (const Change& change : Changes())
  {
    const int mask = F::GetPresetsUsingSetting(change.Name);
    for (int preset : { F::PAPER, F::ROBUST, F::AUTO })
    {
      const Run run = Smooth(small, preset, change.Apply);
      const bool used = (mask & (1 << preset)) != 0;
      const bool named = run.Unused.size() == 1 &&
        run.Unused[0].find(change.Name) != std::string::npos;
      check.Expect(used ? run.Unused.empty() : named,
        std::string(change.Name) + (used ? ": no warning" : ": one warning naming it") +
          " under preset " + std::to_string(preset));
    }
  }
  {
    // WarnIgnoredSettings off (the ParaView filter's): the same settings, no warning.
    const Run quiet = Smooth(small, F::AUTO, [](F* f) {
      f->SetErosionAngle(12.0);
      f->WarnIgnoredSettingsOff();
    });
    check.Expect(quiet.Unused.empty(), "WarnIgnoredSettings off: no warning");
  }
  {
    // Set before the preset, too: the warning reads the values of the run.
    vtkNew<F> filter;
    filter->SetErosionAngle(12.0);
    filter->SetPresetToAuto();
    check.Expect(filter->GetIgnoredSettings() == "ErosionAngle", "GetIgnoredSettings under Auto");
    filter->SetPresetToPaper();
    check.Expect(filter->GetIgnoredSettings().empty(), "GetIgnoredSettings under Paper");
  }

  // AutoStrength: 1 is Auto as it chooses, to the bit; less smoothing leaves more of the noise on
  // a plane, more leaves less.
  const Run standard = Smooth(plane, F::AUTO, nullptr);
  {
    // A filter run at strength 2, then at 1 again: nothing of the first run stays.
    vtkNew<F> filter;
    filter->SetPresetToAuto();
    filter->SetInputData(plane);
    filter->SetAutoStrength(2.0);
    filter->Update();
    filter->SetAutoStrength(1.0);
    filter->Update();
    check.Expect(BitIdentical(standard.Output, filter->GetOutput()),
      "AutoStrength back to 1 gives the default run to the bit");
  }
  const Run weak = Smooth(plane, F::AUTO, [](F* f) { f->SetAutoStrength(0.5); });
  const Run strong = Smooth(plane, F::AUTO, [](F* f) { f->SetAutoStrength(2.0); });
  const double rmsInput = InteriorRMS(plane), rmsWeak = InteriorRMS(weak.Output),
               rmsStandard = InteriorRMS(standard.Output), rmsStrong = InteriorRMS(strong.Output);
  check.Info(Format("plane noise RMS: input %.4f, strength 0.5 %.4f", rmsInput, rmsWeak) +
    Format(", 1 %.4f, 2 %.4f", rmsStandard, rmsStrong));
  check.Expect(rmsWeak < rmsInput && rmsStandard < 0.9 * rmsWeak && rmsStrong < 0.9 * rmsStandard,
    "more strength, less noise left on the plane");
  check.Expect(strong.Choices.find("strength 2") != std::string::npos &&
      weak.Choices.find("strength 0.5") != std::string::npos,
    "the choices name the strength");
  {
    vtkNew<F> filter;
    filter->SetAutoStrength(10.0);
    check.Expect(filter->GetAutoStrength() == 2.0, "AutoStrength clamped to 2");
    filter->SetAutoStrength(0.0);
    check.Expect(filter->GetAutoStrength() == 0.25, "AutoStrength clamped to 0.25");
  }

  // AutoBoundarySmoothing: off keeps every boundary vertex where it is; on (the default) moves
  // them.
  {
    const Run fixed = Smooth(plane, F::AUTO, [](F* f) { f->SetAutoBoundarySmoothing(false); });
    int movedFixed = 0, movedFree = 0, boundary = 0;
    for (vtkIdType p = 0; p < plane->GetNumberOfPoints(); ++p)
    {
      double x[3], a[3], b[3];
      plane->GetPoint(p, x);
      if (x[0] > 0.5 && x[0] < 22.5 && x[1] > 0.5 && x[1] < 22.5)
      {
        continue; // interior
      }
      ++boundary;
      fixed.Output->GetPoint(p, a);
      standard.Output->GetPoint(p, b);
      movedFixed += (a[0] != x[0] || a[1] != x[1] || a[2] != x[2]) ? 1 : 0;
      movedFree += (b[0] != x[0] || b[1] != x[1] || b[2] != x[2]) ? 1 : 0;
    }
    check.Expect(boundary == 4 * 23, "the plane's border has 92 vertices");
    check.Expect(movedFixed == 0, "AutoBoundarySmoothing off: no boundary vertex moves");
    check.Expect(movedFree > boundary / 2, "AutoBoundarySmoothing on: the border moves");
    check.Expect(fixed.Choices.find("border fixed") != std::string::npos &&
        standard.Choices.find("border smoothed") != std::string::npos,
      "the choices say what the border did");
  }

  // The choices: one line, and the field data a user finds in ParaView's Information tab.
  {
    vtkFieldData* field = standard.Output->GetFieldData();
    auto* choices = vtkStringArray::SafeDownCast(field->GetAbstractArray("AutoChoices"));
    check.Expect(choices && choices->GetNumberOfValues() == 1 &&
        choices->GetValue(0) == standard.Choices,
      "AutoChoices in the field data is GetAutoChoices()");
    check.Expect(standard.Choices.rfind("Auto: noise ", 0) == 0 &&
        standard.Choices.find('\n') == std::string::npos &&
        standard.Choices.find("branch") != std::string::npos &&
        standard.Choices.find("iterations at widths") != std::string::npos,
      "GetAutoChoices(): one line with the noise, the branch and the widths: " + standard.Choices);
    vtkDataArray* widths = field->GetArray("AutoWidths");
    check.Expect(widths && widths->GetNumberOfTuples() == standard.Iterations &&
        standard.Iterations > 0,
      "AutoWidths: one value an iteration run");
    check.Expect(field->GetArray("AutoKernelWidth") && field->GetArray("AutoStrength") &&
        field->GetArray("EstimatedNoiseLevel") && field->GetArray("AutoBranch"),
      "AutoKernelWidth, AutoStrength, EstimatedNoiseLevel and AutoBranch in the field data");
    const Run paper = Smooth(small, F::PAPER, nullptr);
    check.Expect(paper.Choices.empty() &&
        !paper.Output->GetFieldData()->GetAbstractArray("AutoChoices"),
      "no Auto choices for the Paper preset");
  }
  return check.Result();
}
