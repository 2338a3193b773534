// polysmooth: smooth a noisy surface mesh with vtkPolynomialSmoothingFilter from the command
// line, and optionally write an inspection report. `polysmooth --help` lists the options.
#include "CommandLine.h"
#include "Console.h"
#include "MeshIO.h"
#include "OutputFile.h"
#include "Report.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolynomialSmoothingFilter.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <new>
#include <sstream>

#ifndef POLYSMOOTH_VERSION
#define POLYSMOOTH_VERSION "unknown"
#endif

namespace
{
namespace fs = std::filesystem;
using polysmooth_cli::Console;
using polysmooth_cli::Options;

enum ExitCode
{
  Success = 0,
  Failure = 1,   // bad input, failure to write
  BadCommand = 2 // bad option or value
  // 3: a crash (polysmooth_cli::CrashExitStatus, from the signal handler)
};

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// The bundled sample: the installed copy in <prefix>/share/polysmooth beside the command's
// <prefix>/bin, then the source tree's Data/ compiled in for the build tree.
std::string FindSample(const char* name)
{
  std::vector<fs::path> candidates;
  std::error_code code;
  const fs::path executable = fs::read_symlink("/proc/self/exe", code);
  if (!code)
  {
    candidates.push_back(executable.parent_path().parent_path() / "share" / "polysmooth" / name);
  }
#ifdef POLYSMOOTH_SOURCE_DATA_DIR
  candidates.push_back(fs::path(POLYSMOOTH_SOURCE_DATA_DIR) / name);
#endif
  for (const auto& candidate : candidates)
  {
    if (fs::is_regular_file(candidate, code))
    {
      return candidate.string();
    }
  }
  return std::string();
}

// The default output: NAME_smoothed.EXT in polysmooth-output/ of the current folder, as the
// sample run's; never beside the input, which may lie in a source tree or a read-only folder.
std::string DefaultOutput(const std::string& input)
{
  const fs::path path(input);
  return (fs::path("polysmooth-output") /
    (path.stem().string() + "_smoothed" + path.extension().string()))
    .string();
}

// @p path made absolute and normalised, to tell the user where a file goes.
std::string FullPath(const std::string& path)
{
  std::error_code code;
  const fs::path full = fs::absolute(path, code);
  return code ? path : full.lexically_normal().string();
}

bool SameFile(const std::string& a, const std::string& b)
{
  std::error_code code;
  return fs::exists(a, code) && fs::exists(b, code) && fs::equivalent(a, b, code);
}

std::string Format(double value, int digits = 4)
{
  std::ostringstream text;
  text << std::setprecision(digits) << value;
  return text.str();
}

// The progress bar, once per iteration (vtkPolynomialSmoothingFilter reports progress at the
// end of each), drawn once the run has taken a second: short runs print nothing more. It shows
// the schedule the filter really runs, read from what the filter exposes while it runs: the
// rows of its convergence table so far (one per iteration done, with its width) and its
// progress. Auto runs a smooth branch (the first half of its progress, its rows in the table)
// and then a sharp branch, the robust preset, in a filter of its own (the second half).
struct ProgressState
{
  vtkPolynomialSmoothingFilter* Filter;
  Clock::time_point Start;
  vtkIdType Points;
  bool Auto;
  vtkSmartPointer<vtkPolynomialSmoothingFilter> Sharp; // the robust preset's schedule, not run
  int BarCells = 20;                                   // the bar's width so far
};

struct ProgressLine
{
  double Fraction = 0.0; // of the whole run, 0 to 1
  std::string Stage;     // "iteration 3/10", "smooth branch 2/5", "sharp branch 7/20"
  int Width = 0;         // of the last iteration done; 0 before the first
  int Done = 0;          // iterations done in the whole run
};

ProgressLine DescribeProgress(const ProgressState& state, double progress)
{
  ProgressLine line;
  line.Fraction = std::max(0.0, std::min(1.0, progress));
  vtkTable* table = state.Filter->GetConvergenceTable();
  const int rows = table ? static_cast<int>(table->GetNumberOfRows()) : 0;
  const auto lastWidth = [table, rows]() {
    return rows > 0 && table->GetColumnByName("Width")
      ? static_cast<int>(table->GetValueByName(rows - 1, "Width").ToDouble())
      : 0;
  };
  if (!state.Auto)
  {
    const int total = std::max(state.Filter->GetNumberOfIterations(), rows);
    line.Stage = "iteration " + std::to_string(rows) + "/" + std::to_string(total);
    line.Width = lastWidth();
    line.Done = rows;
    if (total > 0)
    {
      line.Fraction = static_cast<double>(rows) / total;
    }
    return line;
  }
  // Tolerance for the progress of the smooth branch's last row, exactly 0.5.
  if (line.Fraction <= 0.5 + 1e-9)
  {
    // The smooth branch reports 0.5 x rows / its iterations after each row.
    const int total = line.Fraction > 0.0 && rows > 0
      ? std::max(rows, static_cast<int>(std::lround(0.5 * rows / line.Fraction)))
      : rows;
    line.Stage = "smooth branch " + std::to_string(rows) + "/" + std::to_string(total);
    line.Width = lastWidth();
    line.Done = rows;
    return line;
  }
  const int total = state.Sharp->GetNumberOfIterations();
  const int done = std::max(0,
    std::min(total, static_cast<int>(std::lround(2.0 * (line.Fraction - 0.5) * total))));
  line.Stage = "sharp branch " + std::to_string(done) + "/" + std::to_string(total);
  line.Width = done > 0 ? state.Sharp->GetWidthOfIteration(done - 1) : 0;
  line.Done = rows + done;
  return line;
}

// The line in @p columns - 1 characters: as many fields as fit, in order, beside a bar of 10 to
// 20 cells; when not even the first field fits beside 10 cells, it alone with what bar fits
// (none below 5 cells), cut to the width. @p cap, at most 20, is lowered to the bar's cells so
// that the bar does not grow back and forth from one line to the next.
std::string FitProgressLine(
  const std::vector<std::string>& fields, double fraction, int columns, int& cap)
{
  using Size = std::string::size_type;
  const Size room = static_cast<Size>(std::max(1, columns - 1));
  const auto bar = [fraction](Size cells) {
    const Size filled =
      std::min(cells, static_cast<Size>(std::lround(std::max(0.0, fraction) * cells)));
    return "[" + std::string(filled, '#') + std::string(cells - filled, '.') + "] ";
  };
  for (Size count = fields.size(); count > 0; --count)
  {
    std::string text;
    for (Size f = 0; f < count; ++f)
    {
      text += (f ? ", " : "") + fields[f];
    }
    if (text.size() + 3 + 10 <= room)
    {
      const Size cells = std::min<Size>(static_cast<Size>(std::max(10, std::min(20, cap))),
        room - 3 - text.size());
      cap = static_cast<int>(cells);
      return bar(cells) + text;
    }
  }
  std::string text = fields.empty() ? std::string() : fields[0];
  if (text.size() + 3 + 5 <= room)
  {
    text = bar(room - 3 - text.size()) + text;
  }
  return text.substr(0, room);
}

void OnProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* state = static_cast<ProgressState*>(clientData);
  const double elapsed = SecondsSince(state->Start);
  if (!callData || elapsed < 1.0 ||
    (!state->Auto && state->Filter->GetNumberOfIterations() <= 0))
  {
    return;
  }
  const ProgressLine line = DescribeProgress(*state, *static_cast<double*>(callData));
  std::ostringstream percent, elapsedText, left, rate;
  percent << static_cast<int>(std::floor(100.0 * line.Fraction + 1e-9)) << '%';
  elapsedText << std::fixed << std::setprecision(1) << elapsed << " s elapsed";
  std::vector<std::string> fields = { line.Stage + ' ' + percent.str(), elapsedText.str() };
  if (line.Fraction > 0.0)
  {
    left << std::fixed << std::setprecision(1) << elapsed * (1.0 - line.Fraction) / line.Fraction
         << " s left";
    fields.push_back(left.str());
  }
  if (line.Width > 0)
  {
    fields.push_back("width " + std::to_string(line.Width));
  }
  if (line.Done > 0)
  {
    rate << std::setprecision(3) << line.Done * state->Points / elapsed << " vertices/s";
    fields.push_back(rate.str());
  }
  Console::Get().Progress(
    FitProgressLine(fields, line.Fraction, Console::Columns(), state->BarCells));
}

std::string ConvergenceText(vtkTable* table)
{
  std::ostringstream text;
  const int width = 17;
  for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
  {
    text << std::setw(c == 0 ? 9 : width) << table->GetColumnName(c);
  }
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    text << '\n';
    for (vtkIdType c = 0; c < table->GetNumberOfColumns(); ++c)
    {
      const double value = table->GetValue(r, c).ToDouble();
      text << std::setw(c == 0 ? 9 : width);
      if (value == std::floor(value) && std::abs(value) < 1e9)
      {
        text << static_cast<long long>(value);
      }
      else
      {
        text << std::setprecision(6) << value;
      }
    }
  }
  return text.str();
}

// Where everything goes. Resolved and checked before anything is read or written, so that a
// bad command leaves no trace.
struct Plan
{
  std::string Input;
  std::string Output;
  std::string ReportFolder;
  std::string Reference;
  bool MakeOutputFolder = false; // polysmooth-output/ of a run without -o
};

bool MakePlan(const Options& options, Plan& plan, std::string& error)
{
  const bool sample = options.Input.empty();
  const fs::path sampleFolder = "polysmooth-output";
  plan.Input = sample ? FindSample("panel_noisy.vtp") : options.Input;
  if (plan.Input.empty())
  {
    error = "no INPUT given and the bundled sample panel_noisy.vtp was found neither in "
            "<prefix>/share/polysmooth nor in the source tree; give an INPUT mesh";
    return false;
  }
  plan.MakeOutputFolder = options.Output.empty();
  plan.Output = !options.Output.empty() ? options.Output
    : sample                            ? (sampleFolder / "panel_smoothed.vtp").string()
                                        : DefaultOutput(plan.Input);
  plan.ReportFolder = options.ReportDirectory;
  if (plan.ReportFolder.empty() && sample && !options.NoReport)
  {
    plan.ReportFolder = sampleFolder.string();
  }
  plan.Reference = options.Reference;
  if (plan.Reference.empty() && sample && !plan.ReportFolder.empty())
  {
    plan.Reference = FindSample("panel_clean.vtp"); // optional: only for the error figures
  }

  std::error_code code;
  if (polysmooth_cli::FormatOfPath(plan.Input) == polysmooth_cli::MeshFormat::Unknown)
  {
    error = "the input '" + plan.Input + "' has an unknown extension: polysmooth reads " +
      polysmooth_cli::KnownExtensions() + " files";
    return false;
  }
  if (fs::is_directory(plan.Output, code))
  {
    error = "cannot write '" + plan.Output + "': it is a folder; give a file name";
    return false;
  }
  if (polysmooth_cli::FormatOfPath(plan.Output) == polysmooth_cli::MeshFormat::Unknown)
  {
    error = "the output '" + plan.Output + "' has an unknown extension: polysmooth writes " +
      polysmooth_cli::KnownExtensions() + " files";
    return false;
  }
  if (SameFile(plan.Input, plan.Output) && !options.OverwriteInput)
  {
    error = "the output '" + plan.Output + "' is the input: pass --overwrite-input (or --force) " +
      "to replace it, or choose another name with -o";
    return false;
  }
  const fs::path outputFolder = fs::path(plan.Output).parent_path();
  if (!plan.MakeOutputFolder && !outputFolder.empty() && !fs::is_directory(outputFolder, code))
  {
    error = "cannot write '" + plan.Output + "': the folder '" + outputFolder.string() +
      "' does not exist";
    return false;
  }
  if (!plan.ReportFolder.empty())
  {
    if (fs::exists(plan.ReportFolder, code) && !fs::is_directory(plan.ReportFolder, code))
    {
      error = "the report folder '" + plan.ReportFolder + "' exists and is not a folder";
      return false;
    }
    if (!polysmooth_cli::CanRender(error))
    {
      return false;
    }
  }
  return true;
}

void Configure(vtkPolynomialSmoothingFilter* smoother, const Options& options)
{
  smoother->SetPreset(options.Preset); // first: the knobs below override it
  smoother->SetPolynomialOrder(options.Order);
  smoother->SetStartWidth(options.StartWidth);
  smoother->SetEndWidth(options.EndWidth);
  smoother->SetErosionAngle(options.ErosionAngle);
  smoother->SetNumberOfIterations(options.Iterations);
  if (options.Preset == vtkPolynomialSmoothingFilter::AUTO)
  {
    smoother->SetAutoStrength(options.Strength);
    smoother->SetAutoBoundarySmoothing(!options.BoundaryGiven || options.BoundarySmoothing);
  }
  else
  {
    smoother->SetBoundarySmoothing(options.BoundarySmoothing);
  }
  smoother->SetConvergenceTolerance(options.Tolerance);
  smoother->SetUpdateScheme(options.GaussSeidel ? vtkPolynomialSmoothingFilter::GAUSS_SEIDEL
                                                : vtkPolynomialSmoothingFilter::JACOBI);
  smoother->SetOutputPointsPrecision(options.Precision);
}

// Runs the filter with the progress line; returns false with @p error when VTK reported one.
bool Smooth(vtkPolynomialSmoothingFilter* smoother, double& seconds, std::string& error)
{
  Console& console = Console::Get();
  vtkPolyData* input = vtkPolyData::SafeDownCast(smoother->GetInputDataObject(0, 0));
  ProgressState progress{ smoother, Clock::now(), input ? input->GetNumberOfPoints() : 0,
    smoother->GetPreset() == vtkPolynomialSmoothingFilter::AUTO,
    vtkSmartPointer<vtkPolynomialSmoothingFilter>::New() };
  progress.Sharp->SetPresetToRobust();
  vtkNew<vtkCallbackCommand> progressCommand;
  progressCommand->SetCallback(OnProgress);
  progressCommand->SetClientData(&progress);
  if (console.ShowsProgress())
  {
    smoother->AddObserver(vtkCommand::ProgressEvent, progressCommand);
  }
  console.BeginCapture();
  smoother->Update();
  const std::string messages = console.EndCapture();
  seconds = SecondsSince(progress.Start);
  smoother->RemoveObserver(progressCommand);
  console.EndProgress();
  if (!messages.empty())
  {
    error = "smoothing failed: " + messages;
    return false;
  }
  return true;
}

double MeanEdgeLength(vtkPolyData* smoothed)
{
  vtkDataArray* edge = smoothed->GetFieldData()->GetArray("MeanEdgeLength");
  return edge ? edge->GetComponent(0, 0) : 0.0;
}

// The one-line summary: iterations, displacement, unmoved vertices, time.
std::string Summary(vtkPolynomialSmoothingFilter* smoother, double seconds, const Plan& plan)
{
  vtkTable* convergence = smoother->GetConvergenceTable();
  double meanDisplacement = 0.0, maxDisplacement = 0.0;
  if (convergence && convergence->GetNumberOfRows() > 0)
  {
    const vtkIdType last = convergence->GetNumberOfRows() - 1;
    meanDisplacement = convergence->GetValueByName(last, "MeanDisplacement").ToDouble();
    maxDisplacement = convergence->GetValueByName(last, "MaxDisplacement").ToDouble();
  }
  const double meanEdge = MeanEdgeLength(smoother->GetOutput());
  std::ostringstream summary;
  summary << "polysmooth: " << smoother->GetNumberOfIterationsRun() << " iterations in "
          << Format(seconds, 3) << " s: mean displacement " << Format(meanDisplacement) << ", max "
          << Format(maxDisplacement);
  if (meanEdge > 0.0)
  {
    summary << " (" << Format(meanDisplacement / meanEdge, 3) << " and "
            << Format(maxDisplacement / meanEdge, 3) << " mean edge lengths)";
  }
  summary << ", " << smoother->GetNumberOfUnmovedVertices() << " of "
          << smoother->GetOutput()->GetNumberOfPoints() << " vertices unmoved; wrote "
          << plan.Output;
  return summary.str();
}

bool Report(const Options& options, const Plan& plan, vtkPolyData* input, vtkPolyData* reference,
  vtkPolynomialSmoothingFilter* smoother, double seconds, int threads, std::string& error)
{
  polysmooth_cli::ReportData data;
  data.Input = input;
  data.Smoothed = smoother->GetOutput();
  data.Convergence = smoother->GetConvergenceTable();
  data.Reference = reference;
  data.InputPath = plan.Input;
  data.OutputPath = plan.Output;
  data.ReferencePath = plan.Reference;
  data.IterationsRun = smoother->GetNumberOfIterationsRun();
  data.UnmovedVertices = smoother->GetNumberOfUnmovedVertices();
  data.AutoBranch = smoother->GetAutoBranch();
  data.EstimatedNoiseLevel = smoother->GetEstimatedNoiseLevel();
  data.SmoothBranchCovariance = smoother->GetSmoothBranchCovariance();
  data.SharpBranchCovariance = smoother->GetSharpBranchCovariance();
  data.SmoothBranchEnergy = smoother->GetSmoothBranchEnergy();
  data.SharpBranchEnergy = smoother->GetSharpBranchEnergy();
  data.AutoSharpFilteringPasses = smoother->GetAutoSharpFilteringPasses();
  data.AutoOtherBranchWeight = smoother->GetAutoOtherBranchWeight();
  data.AutoKernelWidth = smoother->GetAutoKernelWidth();
  data.Auto = polysmooth_cli::ReadAutoChoice(smoother);
  data.MeanEdgeLength = MeanEdgeLength(smoother->GetOutput());
  data.Seconds = seconds;
  data.Threads = threads;
  data.Backend = vtkSMPTools::GetBackend();
  std::vector<std::string> files;
  const Clock::time_point start = Clock::now();
  if (!polysmooth_cli::WriteReport(plan.ReportFolder, options, data, files, error))
  {
    error = "report: " + error;
    return false;
  }
  Console::Get().Print("report: " + (fs::path(plan.ReportFolder) / "report.html").string() + " (" +
    std::to_string(files.size()) + " files, " + Format(SecondsSince(start), 3) + " s)");
  return true;
}

// polysmooth-output/ of a run without -o: made before smoothing (the output's temporary file
// goes there), removed again if the run fails while it is still empty.
class OutputFolder
{
public:
  ~OutputFolder()
  {
    std::error_code code;
    if (!this->Folder.empty() && !this->Kept && fs::is_empty(this->Folder, code))
    {
      fs::remove(this->Folder, code);
    }
  }
  void Make(const fs::path& folder)
  {
    std::error_code code;
    if (!fs::exists(folder, code) && fs::create_directories(folder, code))
    {
      this->Folder = folder;
    }
  }
  void Keep() { this->Kept = true; }

private:
  fs::path Folder;
  bool Kept = false;
};

// The report's folder, or the nearest folder above it that exists (the report makes the rest),
// must take a new file: tried with a temporary file, removed at once.
bool CheckReportFolder(const std::string& folder, std::string& error)
{
  if (folder.empty())
  {
    return true;
  }
  std::error_code code;
  fs::path existing = fs::absolute(folder, code);
  while (!existing.empty() && !fs::exists(existing, code) && existing != existing.parent_path())
  {
    existing = existing.parent_path();
  }
  polysmooth_cli::OutputFile probe;
  if (!probe.Open((existing / "report.html").string(), error))
  {
    error = "cannot write the report into '" + folder + "': the folder '" + existing.string() +
      "' does not take new files";
    return false;
  }
  probe.Discard();
  return true;
}

int Run(int argc, char* argv[])
{
  Console& console = Console::Get();
  Options options;
  std::string error;
  if (!polysmooth_cli::ParseCommandLine(argc, argv, options, error))
  {
    console.Error(error);
    return BadCommand;
  }
  if (options.Help || options.Version)
  {
    std::cout << (options.Help ? polysmooth_cli::HelpText()
                               : std::string("polysmooth ") + POLYSMOOTH_VERSION + "\n" +
          polysmooth_cli::XMLReadingNote() + "\n");
    return Success;
  }
  console.SetQuiet(options.Quiet);
  Plan plan;
  if (!MakePlan(options, plan, error))
  {
    console.Error(error);
    return Failure;
  }

  // The output's temporary file now, before anything is read or smoothed: it proves that the
  // folder is writable, and it is removed on every failure (and on SIGINT or SIGTERM).
  OutputFolder outputFolder;
  if (plan.MakeOutputFolder)
  {
    outputFolder.Make(fs::path(plan.Output).parent_path());
  }
  polysmooth_cli::OutputFile outputFile;
  if (!outputFile.Open(plan.Output, error) || !CheckReportFolder(plan.ReportFolder, error))
  {
    console.Error(error);
    return Failure;
  }

  vtkSmartPointer<vtkPolyData> mesh = polysmooth_cli::ReadSurface(plan.Input, error);
  if (!mesh)
  {
    console.Error(error);
    return Failure;
  }
  vtkSmartPointer<vtkPolyData> reference;
  if (!plan.Reference.empty() && !(reference = polysmooth_cli::ReadSurface(plan.Reference, error)))
  {
    console.Error("reference: " + error);
    return Failure;
  }

  // First (once the input is known to be good: a refused input prints only its error): where
  // everything goes, in full.
  console.Print("polysmooth: " + plan.Input + " -> " + FullPath(plan.Output) +
    (plan.ReportFolder.empty()
        ? std::string()
        : ", report " + FullPath((fs::path(plan.ReportFolder) / "report.html").string())));
  vtkSMPTools::Initialize(options.Threads);
  const int threads = options.GaussSeidel ? 1 : vtkSMPTools::GetEstimatedNumberOfThreads();
  console.Print("polysmooth: " + plan.Input + ": " + std::to_string(mesh->GetNumberOfPoints()) +
    " points, " + std::to_string(mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips()) +
    " polygons and strips");
  console.Print("smoothing: " + polysmooth_cli::DescribeSmoothing(options) + "; " +
    std::to_string(threads) + " threads (" + vtkSMPTools::GetBackend() + ")");
  vtkNew<vtkPolynomialSmoothingFilter> smoother;
  smoother->SetInputData(mesh);
  Configure(smoother, options);
  double seconds = 0.0;
  if (!Smooth(smoother, seconds, error))
  {
    console.Error(error);
    return Failure;
  }
  vtkTable* convergence = smoother->GetConvergenceTable();
  const polysmooth_cli::AutoChoice choice = polysmooth_cli::ReadAutoChoice(smoother);
  // The filter's own line (GetAutoChoices(), "Auto: noise ..."); the report has the figures.
  const std::string choices = smoother->GetAutoChoices();
  if (choice.Ran && choices.rfind("Auto: ", 0) == 0)
  {
    console.Print("auto: " + choices.substr(6));
  }
  if (convergence && convergence->GetNumberOfRows() > 0)
  {
    console.Print(ConvergenceText(convergence));
  }

  if (!polysmooth_cli::WriteSurface(
        smoother->GetOutput(), outputFile, plan.Output, options.ASCII, error))
  {
    console.Error(error);
    return Failure;
  }
  outputFolder.Keep();
  console.Print(Summary(smoother, seconds, plan));

  if (!plan.ReportFolder.empty() &&
    !Report(options, plan, mesh, reference, smoother, seconds, threads, error))
  {
    console.Error(error);
    return Failure;
  }
  return Success;
}

}

int main(int argc, char* argv[])
{
  // All cores through the STDThread backend, unless the user chose a backend; this must come
  // before the first use of vtkSMPTools.
  setenv("VTK_SMP_BACKEND_IN_USE", "STDThread", 0);
  // VTK's messages reach the user once, through the console (not also through vtkLogger).
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  Console::Get().InstallVTKOutputWindow();
  polysmooth_cli::InstallTemporaryFileCleanup();
  // An exception that cannot reach main's handlers (thrown through VTK's C callbacks, as a
  // failed allocation in the XML reader's expat handlers) ends in std::terminate: out of memory
  // is still a refusal (exit 1), anything else the crash it is.
  std::set_terminate(
    []()
    {
      if (const std::exception_ptr current = std::current_exception())
      {
        try
        {
          std::rethrow_exception(current);
        }
        catch (const std::bad_alloc&)
        {
          polysmooth_cli::ExitOutOfMemory();
        }
        catch (...)
        {
        }
      }
      std::abort();
    });
  // Whatever goes wrong, one line and exit status 1; the temporary file is gone by then (its
  // owner's destructor ran during unwinding).
  try
  {
    return Run(argc, argv);
  }
  catch (const std::bad_alloc&)
  {
    Console::Get().Error("out of memory (the mesh is too large for this machine, or a file "
                         "declares more data than it holds); an output not complete was removed");
  }
  catch (const std::exception& exception)
  {
    Console::Get().Error(std::string("unexpected failure: ") + exception.what() +
      "; an output not complete was removed");
  }
  catch (...)
  {
    Console::Get().Error("unexpected failure; an output not complete was removed");
  }
  return Failure;
}
