#include "CommandLine.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace polysmooth_cli
{
namespace
{

bool ParseInt(const std::string& text, int low, int high, int& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long parsed = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || parsed < low || parsed > high)
  {
    return false;
  }
  value = static_cast<int>(parsed);
  return true;
}

bool ParseDouble(const std::string& text, double low, double high, double& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(text.c_str(), &end);
  if (errno != 0 || *end != '\0' || !std::isfinite(parsed) || parsed < low || parsed > high)
  {
    return false;
  }
  value = parsed;
  return true;
}

std::vector<std::string> Split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::string::size_type start = 0;
  while (true)
  {
    const auto end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos)
    {
      return parts;
    }
    start = end + 1;
  }
}

// One option: its names, the name of its value (empty for a flag), its help line and what it
// does with the value (returns false on a bad value; the message says what is expected).
struct OptionSpec
{
  std::vector<std::string> Names;
  std::string Value;
  std::string Help;
  std::string Expected;
  std::function<bool(const std::string&, Options&)> Apply;
};

const std::vector<OptionSpec>& Specs()
{
  static const std::vector<OptionSpec> specs = {
    { { "-o", "--output" }, "FILE",
      "output mesh, format by extension (default polysmooth-output/INPUT_smoothed.EXT)",
      "a file name",
      [](const std::string& v, Options& o)
      {
        o.Output = v;
        return !v.empty();
      } },
    { { "--preset" }, "auto|paper|robust",
      "auto (default: every setting from the input), the paper's method, or robust",
      "auto, paper or robust",
      [](const std::string& v, Options& o)
      {
        o.Preset = v == "robust" ? 1 : v == "auto" ? 2 : 0;
        return v == "paper" || v == "robust" || v == "auto";
      } },
    { { "--order" }, "M", "total order of the fitted polynomial, 1-6 (default 3)",
      "an integer from 1 to 6",
      [](const std::string& v, Options& o) { return ParseInt(v, 1, 6, o.Order); } },
    { { "--width" }, "W|START:END",
      "neighbourhood width in rings, 1-32, constant or START to END (default 6:2)",
      "an integer from 1 to 32, or START:END with both from 1 to 32",
      [](const std::string& v, Options& o)
      {
        const auto parts = Split(v, ':');
        if (parts.size() == 1)
        {
          return ParseInt(parts[0], 1, 32, o.StartWidth) && ParseInt(parts[0], 1, 32, o.EndWidth);
        }
        return parts.size() == 2 && ParseInt(parts[0], 1, 32, o.StartWidth) &&
          ParseInt(parts[1], 1, 32, o.EndWidth);
      } },
    { { "--angle" }, "DEG", "erosion angle in degrees, 0-180; 180 disables erosion (default 5)",
      "a number of degrees from 0 to 180",
      [](const std::string& v, Options& o) { return ParseDouble(v, 0.0, 180.0, o.ErosionAngle); } },
    { { "--iterations" }, "N", "number of iterations, 0-1000 (default 10)",
      "an integer from 0 to 1000",
      [](const std::string& v, Options& o) { return ParseInt(v, 0, 1000, o.Iterations); } },
    { { "--boundary" }, "fixed|smooth",
      "keep boundary vertices fixed or smooth them too (default: smooth with auto, fixed with "
      "paper and robust)",
      "fixed or smooth",
      [](const std::string& v, Options& o)
      {
        o.BoundarySmoothing = (v == "smooth");
        o.BoundaryGiven = true;
        return v == "fixed" || v == "smooth";
      } },
    { { "--strength" }, "S",
      "auto: more (up to 2) or less (down to 0.25) smoothing than auto estimates (default 1)",
      "a number from 0.25 to 2",
      [](const std::string& v, Options& o) { return ParseDouble(v, 0.25, 2.0, o.Strength); } },
    { { "--tolerance" }, "T",
      "stop when no vertex moves T mean edge lengths, 0-1 (default 0: never)",
      "a number from 0 to 1",
      [](const std::string& v, Options& o) { return ParseDouble(v, 0.0, 1.0, o.Tolerance); } },
    { { "--gauss-seidel" }, "",
      "in-place updates in point order, one thread (default Jacobi, all threads)", "",
      [](const std::string&, Options& o)
      {
        o.GaussSeidel = true;
        return true;
      } },
    { { "--precision" }, "input|single|double", "precision of the output points (default input)",
      "input, single or double",
      [](const std::string& v, Options& o)
      {
        o.Precision = v == "single" ? 0 : v == "double" ? 1 : 2;
        return v == "input" || v == "single" || v == "double";
      } },
    { { "--threads" }, "N", "number of threads, 1-1024 (default: all cores)",
      "an integer from 1 to 1024",
      [](const std::string& v, Options& o) { return ParseInt(v, 1, 1024, o.Threads); } },
    { { "--ascii" }, "", "write text PLY, STL, VTK and VTP files (default binary; OBJ is text)", "",
      [](const std::string&, Options& o)
      {
        o.ASCII = true;
        return true;
      } },
    { { "--overwrite-input", "--force" }, "", "allow OUTPUT to be INPUT (default: refuse)", "",
      [](const std::string&, Options& o)
      {
        o.OverwriteInput = true;
        return true;
      } },
    { { "--report" }, "DIR", "write report.html and its images to DIR (default: sample run only)",
      "a folder name",
      [](const std::string& v, Options& o)
      {
        o.ReportDirectory = v;
        return !v.empty();
      } },
    { { "--no-report" }, "", "no report, not even for the sample run", "",
      [](const std::string&, Options& o)
      {
        o.NoReport = true;
        return true;
      } },
    { { "--view" }, "X,Y,Z",
      "report: direction of view into the scene (default: along the thinnest principal axis)",
      "three numbers X,Y,Z, not all zero",
      [](const std::string& v, Options& o)
      {
        const auto parts = Split(v, ',');
        if (parts.size() != 3)
        {
          return false;
        }
        for (int i = 0; i < 3; ++i)
        {
          if (!ParseDouble(parts[i], -1e300, 1e300, o.View[i]))
          {
            return false;
          }
        }
        o.HasView = true;
        return std::hypot(o.View[0], o.View[1], o.View[2]) > 0.0;
      } },
    { { "--image-size" }, "WxH", "report: image size in pixels, 64-8192 (default 800x600)",
      "WIDTHxHEIGHT, two integers from 64 to 8192 (e.g. 800x600)",
      [](const std::string& v, Options& o)
      {
        const auto parts = Split(v, 'x');
        return parts.size() == 2 && ParseInt(parts[0], 64, 8192, o.ImageWidth) &&
          ParseInt(parts[1], 64, 8192, o.ImageHeight);
      } },
    { { "--curvature" }, "one-ring|fitted",
      "report: mean curvature estimate (default one-ring, as the paper)", "one-ring or fitted",
      [](const std::string& v, Options& o)
      {
        o.CurvatureMethod = v == "fitted" ? 1 : 0;
        return v == "one-ring" || v == "fitted";
      } },
    { { "--stripes" }, "N",
      "report: even number of reflection stripes, 2-1000 (default: ~12 on the part)",
      "an even integer from 2 to 1000", [](const std::string& v, Options& o)
      { return ParseInt(v, 2, 1000, o.Stripes) && o.Stripes % 2 == 0; } },
    { { "--reference" }, "FILE",
      "report: noise-free mesh to measure errors against (default: none)", "a file name",
      [](const std::string& v, Options& o)
      {
        o.Reference = v;
        return !v.empty();
      } },
    { { "-q", "--quiet" }, "", "errors and warnings only: no progress, table or summary", "",
      [](const std::string&, Options& o)
      {
        o.Quiet = true;
        return true;
      } },
    { { "-h", "--help" }, "", "show this help and exit", "",
      [](const std::string&, Options& o)
      {
        o.Help = true;
        return true;
      } },
    { { "--version" }, "", "show the version and exit", "",
      [](const std::string&, Options& o)
      {
        o.Version = true;
        return true;
      } },
  };
  return specs;
}

const OptionSpec* FindSpec(const std::string& name)
{
  for (const auto& spec : Specs())
  {
    for (const auto& n : spec.Names)
    {
      if (n == name)
      {
        return &spec;
      }
    }
  }
  return nullptr;
}

std::string Quote(const std::string& text)
{
  return "'" + text + "'";
}

}

bool ParseCommandLine(int argc, char* argv[], Options& options, std::string& error)
{
  std::ostringstream line;
  line << "polysmooth";
  for (int i = 1; i < argc; ++i)
  {
    line << ' ' << argv[i];
  }
  options.CommandLine = line.str();

  bool onlyFiles = false;
  std::vector<const OptionSpec*> given;
  for (int i = 1; i < argc; ++i)
  {
    std::string argument = argv[i];
    if (onlyFiles || argument.size() < 2 || argument[0] != '-')
    {
      if (!options.Input.empty())
      {
        error = "more than one INPUT given (" + Quote(options.Input) + " and " + Quote(argument) +
          "); use -o to name the output";
        return false;
      }
      options.Input = argument;
      continue;
    }
    if (argument == "--")
    {
      onlyFiles = true;
      continue;
    }
    std::string value;
    bool hasValue = false;
    const auto equals = argument.find('=');
    if (argument.compare(0, 2, "--") == 0 && equals != std::string::npos)
    {
      value = argument.substr(equals + 1);
      argument = argument.substr(0, equals);
      hasValue = true;
    }
    const OptionSpec* spec = FindSpec(argument);
    if (!spec)
    {
      error = "unknown option " + Quote(argument) + " (see polysmooth --help)";
      return false;
    }
    if (spec->Value.empty())
    {
      if (hasValue)
      {
        error = "option " + argument + " takes no value";
        return false;
      }
    }
    else if (!hasValue)
    {
      if (i + 1 >= argc || std::string(argv[i + 1]).compare(0, 2, "--") == 0)
      {
        error = "option " + argument + " needs a value: " + spec->Expected;
        return false;
      }
      value = argv[++i];
    }
    given.push_back(spec);
    if (!spec->Apply(value, options))
    {
      error = "bad value " + Quote(value) + " for " + argument + ": expected " + spec->Expected;
      return false;
    }
  }
  auto isGiven = [&](const char* name)
  { return std::find(given.begin(), given.end(), FindSpec(name)) != given.end(); };
  // Each preset takes the options it uses (vtkPolynomialSmoothingFilter::GetPresetsUsingSetting):
  // the settings auto chooses itself are refused under auto, the default, and --strength under
  // the paper and robust presets; nothing is silently ignored.
  for (const char* knob : { "--order", "--width", "--angle", "--iterations", "--tolerance",
         "--gauss-seidel" })
  {
    if (isGiven(knob) && options.Preset == 2)
    {
      error = std::string(knob) + " is a setting of the paper and robust presets; the auto " +
        "preset" + (isGiven("--preset") ? "" : " (the default)") +
        " chooses it from the input: add --preset paper or --preset robust to set it, or adjust "
        "auto with --strength and --boundary";
      return false;
    }
  }
  if (isGiven("--strength") && options.Preset != 2)
  {
    error = "--strength is a setting of the auto preset; the paper and robust presets take "
            "--order, --width, --angle and --iterations instead";
    return false;
  }
  if (options.Preset == 1)
  {
    // The robust preset's values (vtkPolynomialSmoothingFilter::SetPreset) where not given.
    if (!isGiven("--order"))
    {
      options.Order = 2;
    }
    if (!isGiven("--width"))
    {
      options.EndWidth = 3;
    }
    if (!isGiven("--iterations"))
    {
      options.Iterations = 20;
    }
  }
  if (options.NoReport && !options.ReportDirectory.empty())
  {
    error = "--report and --no-report contradict each other";
    return false;
  }
  return true;
}

std::string HelpText()
{
  std::ostringstream help;
  help << "Usage: polysmooth [INPUT] [-o OUTPUT] [options]\n"
          "\n"
          "Smooths a noisy surface mesh (e.g. a laser scan of a body panel) by moving each\n"
          "vertex onto a polynomial fitted to its eroded neighbourhood, keeping character\n"
          "lines sharp (vtkPolynomialSmoothingFilter; Vieira et al., ASME JCISE 2004).\n"
          "\n"
          "INPUT and OUTPUT are .ply, .stl, .obj, .vtp or .vtk (legacy) files; the formats\n"
          "are independent. Without -o, the output goes into polysmooth-output/ in the current\n"
          "folder (made if needed) as INPUT_smoothed.EXT; the first line says where. Without\n"
          "INPUT, the bundled sample panel_noisy.vtp is smoothed into\n"
          "polysmooth-output/panel_smoothed.vtp with the report in polysmooth-output/, its\n"
          "errors measured against the clean twin panel_clean.vtp. The sample is looked up in\n"
          "<prefix>/share/polysmooth/ beside the installed command, then in the source tree.\n"
          "\n"
          "Options:\n";
  for (const auto& spec : Specs())
  {
    std::string names;
    for (const auto& name : spec.Names)
    {
      names += (names.empty() ? "" : ", ") + name;
    }
    if (!spec.Value.empty())
    {
      names += " " + spec.Value;
    }
    help << "  " << names;
    if (names.size() < 26)
    {
      help << std::string(26 - names.size(), ' ');
    }
    else
    {
      help << "\n  " << std::string(26, ' ');
    }
    help << spec.Help << "\n";
  }
  help << "\n"
          "Presets: auto (the default) chooses every setting from the input and takes\n"
          "--strength and --boundary; paper and robust take --order, --width, --angle,\n"
          "--iterations, --boundary, --tolerance and --gauss-seidel. An option the chosen\n"
          "preset does not use is refused (exit status 2), never ignored.\n"
          "\n"
          "Threads: the STDThread SMP backend on all cores unless --threads or the environment\n"
          "variable VTK_SMP_BACKEND_IN_USE says otherwise. Exit status: 0 on success, 1 on\n"
          "bad input, a failure to write or too little memory, 2 on a bad command line, 3 on a\n"
          "crash (a bug in polysmooth or VTK, never a judgement of the input).\n";
  return help.str();
}

std::string DescribeSmoothing(const Options& o)
{
  std::ostringstream text;
  if (o.Preset == 2)
  {
    text << "auto preset (every setting from the input), strength " << o.Strength << ", boundary "
         << (!o.BoundaryGiven || o.BoundarySmoothing ? "smooth" : "fixed");
    return text.str();
  }
  text << (o.Preset == 1 ? "robust" : "paper") << " preset, order " << o.Order << ", width ";
  if (o.StartWidth == o.EndWidth)
  {
    text << o.StartWidth;
  }
  else
  {
    text << o.StartWidth << ':' << o.EndWidth;
  }
  text << ", " << o.Iterations << " iterations, erosion " << o.ErosionAngle << " deg, boundary "
       << (o.BoundarySmoothing ? "smooth" : "fixed") << ", tolerance " << o.Tolerance << ", "
       << (o.GaussSeidel ? "Gauss-Seidel" : "Jacobi");
  return text.str();
}

}
