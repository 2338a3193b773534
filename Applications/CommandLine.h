// The options of the `polysmooth` command and their parsing.
#ifndef polysmooth_cli_CommandLine_h
#define polysmooth_cli_CommandLine_h

#include <array>
#include <string>
#include <vector>

namespace polysmooth_cli
{

/// Everything the command line can set. Defaults are the paper's settings (and those of
/// vtkPolynomialSmoothingFilter).
struct Options
{
  // Files. An empty Input means the bundled sample.
  std::string Input;
  std::string Output;
  bool OverwriteInput = false;
  bool ASCII = false;

  // Smoothing (vtkPolynomialSmoothingFilter). With --preset robust, the order, end width and
  // iterations not given on the command line take the robust preset's values. The settings of
  // the paper and robust presets are refused under auto (the default), and --strength under
  // those two: each preset takes the options it uses.
  int Preset = 2; // vtkPolynomialSmoothingFilter::AUTO
  int Order = 3;
  int StartWidth = 6;
  int EndWidth = 2;
  double ErosionAngle = 5.0;
  int Iterations = 10;
  bool BoundarySmoothing = false; // with BoundaryGiven; else fixed (paper, robust), smooth (auto)
  bool BoundaryGiven = false;
  double Strength = 1.0; // the auto preset's AutoStrength
  double Tolerance = 0.0;
  bool GaussSeidel = false;
  int Precision = 2; // vtkAlgorithm::DEFAULT_PRECISION
  int Threads = 0;   // 0: all cores

  // Report.
  std::string ReportDirectory;
  bool NoReport = false;
  bool HasView = false;
  std::array<double, 3> View = { { 0.0, 0.0, -1.0 } };
  int ImageWidth = 800;
  int ImageHeight = 600;
  int CurvatureMethod = 0; // vtkMeshCurvatures::ONE_RING
  int Stripes = 0;         // 0: chosen from the part's normal spread
  std::string Reference;

  // Console.
  bool Quiet = false;
  bool Help = false;
  bool Version = false;

  /// The command line as typed, for the report.
  std::string CommandLine;
};

/// Parses argv into @p options. Returns false with a one-line @p error on a bad option or
/// value (the caller prints it and exits non-zero); nothing is read or written here.
bool ParseCommandLine(int argc, char* argv[], Options& options, std::string& error);

/// The text of --help: every option in one line with its default.
std::string HelpText();

/// "order 3, width 6:2, ..." : the smoothing parameters in one line.
std::string DescribeSmoothing(const Options& options);

}

#endif
