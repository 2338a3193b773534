// The inspection report of the `polysmooth` command: PNG images rendered off-screen in the
// spirit of the paper's Figs. 6-9 (mean curvature and reflection lines before and after, the
// displacement map, the convergence graph) and a report.html that shows them with the
// parameters and figures.
#ifndef polysmooth_cli_Report_h
#define polysmooth_cli_Report_h

#include "CommandLine.h"

#include "vtkType.h"

#include <array>
#include <limits>
#include <string>
#include <utility>
#include <vector>

class vtkPolyData;
class vtkPolynomialSmoothingFilter;
class vtkTable;

namespace polysmooth_cli
{

/// What the Auto preset chose in a run, as the filter's output says it: its field data and
/// convergence table (and the kernel width from the filter when the field data lacks it).
struct AutoChoice
{
  bool Ran = false; // the output holds the Auto preset's field data
  double NoiseLevel = std::numeric_limits<double>::quiet_NaN(); // mean edge lengths
  int Branch = 0;    // vtkPolynomialSmoothingFilter::SMOOTH_BRANCH or SHARP_BRANCH
  // The smooth branch's Gaussian sigma, mean edge lengths.
  double KernelWidth = std::numeric_limits<double>::quiet_NaN();
  double OtherBranchWeight = std::numeric_limits<double>::quiet_NaN();
  std::vector<int> Widths; // of the iterations of the branch kept, from the convergence table
  int Iterations = 0;
  /// Every field array of the output named Auto*, and the figures Auto writes beside them
  /// (EstimatedNoiseLevel, ResidualCovariance, ResidualEnergy), as name and value text.
  std::vector<std::pair<std::string, std::string>> Fields;
};

/// Reads what @p filter's last run of the Auto preset chose; Ran is false after another preset.
AutoChoice ReadAutoChoice(vtkPolynomialSmoothingFilter* filter);

/// "9 x4, 2": the widths in order, repeats counted.
std::string DescribeWidths(const std::vector<int>& widths);

/// What the report shows, besides the options.
struct ReportData
{
  vtkPolyData* Input = nullptr;     // as read
  vtkPolyData* Smoothed = nullptr;  // the filter's output port 0
  vtkTable* Convergence = nullptr;  // the filter's output port 1
  vtkPolyData* Reference = nullptr; // optional noise-free twin of the input
  std::string InputPath;
  std::string OutputPath;
  std::string ReferencePath;
  int IterationsRun = 0;
  vtkIdType UnmovedVertices = 0;
  // What the Auto preset chose (AutoBranch 0 when another preset ran).
  int AutoBranch = 0;
  double EstimatedNoiseLevel = 0.0; // mean edge lengths
  double SmoothBranchCovariance = 0.0;
  double SharpBranchCovariance = 0.0;
  double SmoothBranchEnergy = 0.0;
  double SharpBranchEnergy = 0.0;
  int AutoSharpFilteringPasses = 0; // the sharp branch's first-iteration filtering passes
  double AutoOtherBranchWeight = 0.0; // the share of the other branch mixed in
  double AutoKernelWidth = 0.0; // the smooth branch's Gaussian sigma, mean edge lengths
  AutoChoice Auto; // the same, as the output says it, with the field data
  double MeanEdgeLength = 0.0;
  double Seconds = 0.0;
  int Threads = 1;
  std::string Backend;
};

/// The camera's axes: the direction of view (from the eye into the scene), up and right.
struct ViewAxes
{
  std::array<double, 3> Direction;
  std::array<double, 3> Up;
  std::array<double, 3> Right;
};

/**
 * The camera of every view of the report. Automatic: the mesh's principal axes (of its points)
 * with the largest face of its oriented bounding box towards the viewer: the view along the
 * smallest axis, onto the side its polygons face, the middle axis up and the largest across
 * the screen. With --view, along that direction, the middle axis up (the largest when the view
 * is nearly along the middle one).
 */
ViewAxes ChooseViewAxes(vtkPolyData* mesh, const Options& options);

/// Whether off-screen rendering can work here; otherwise @p error says why.
bool CanRender(std::string& error);

/**
 * Writes the report into @p directory (created if needed): curvature.png, reflection.png,
 * displacement.png, convergence.png, convergence.csv and report.html. Returns false with a
 * one-line @p error. @p files receives the paths written.
 */
bool WriteReport(const std::string& directory, const Options& options, const ReportData& data,
  std::vector<std::string>& files, std::string& error);

}

#endif
