#include "Console.h"

#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <regex>

#include <sys/ioctl.h>
#include <unistd.h>

namespace polysmooth_cli
{
namespace
{

// VTK formats its messages as "ERROR: In /path/file.cxx, line 12\nvtkClass (0x1234): text\n\n".
// The user needs the text; the source location and the object address are noise.
std::string CleanVTKMessage(const std::string& message)
{
  std::string text = message;
  static const std::regex location(R"(^\s*(ERROR|Warning|Generic Warning|Debug): In [^\n]*\n)");
  text = std::regex_replace(text, location, "", std::regex_constants::format_first_only);
  static const std::regex object(R"(^\s*\w+ \(0x[0-9a-fA-F]+\): )");
  text = std::regex_replace(text, object, "", std::regex_constants::format_first_only);
  const auto last = text.find_last_not_of(" \t\r\n");
  const auto first = text.find_first_not_of(" \t\r\n");
  text = first == std::string::npos ? std::string() : text.substr(first, last - first + 1);
  // VTK quotes what it could not parse: a binary file's bytes must not reach the terminal.
  for (char& c : text)
  {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f)
    {
      c = u == '\n' || u == '\t' ? ' ' : '?';
    }
  }
  const std::string::size_type longest = 300;
  if (text.size() > longest)
  {
    text = text.substr(0, longest) + "...";
  }
  return text;
}

// One line: no control characters (a newline in a message would split it).
std::string OneLine(const std::string& message)
{
  std::string text = message;
  for (char& c : text)
  {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f)
    {
      c = u == '\n' || u == '\t' ? ' ' : '?';
    }
  }
  return text;
}

class ConsoleOutputWindow : public vtkOutputWindow
{
public:
  static ConsoleOutputWindow* New();
  vtkTypeMacro(ConsoleOutputWindow, vtkOutputWindow);

  void DisplayText(const char* text) override
  {
    Console::Get().VTKWarning(CleanVTKMessage(text ? text : ""));
  }
  void DisplayErrorText(const char* text) override
  {
    Console::Get().VTKError(CleanVTKMessage(text ? text : ""));
  }
  void DisplayWarningText(const char* text) override
  {
    Console::Get().VTKWarning(CleanVTKMessage(text ? text : ""));
  }
  void DisplayGenericWarningText(const char* text) override
  {
    Console::Get().VTKWarning(CleanVTKMessage(text ? text : ""));
  }
  void DisplayDebugText(const char*) override {}

protected:
  ConsoleOutputWindow() = default;
  ~ConsoleOutputWindow() override = default;

private:
  ConsoleOutputWindow(const ConsoleOutputWindow&) = delete;
  void operator=(const ConsoleOutputWindow&) = delete;
};
vtkStandardNewMacro(ConsoleOutputWindow);

}

int Console::Columns()
{
  // COLUMNS first (the user's word, as Python's shutil.get_terminal_size), then the terminal's.
  if (const char* columns = std::getenv("COLUMNS"))
  {
    char* end = nullptr;
    const long value = std::strtol(columns, &end, 10);
    if (end != columns && *end == '\0' && value > 0 && value < 100000)
    {
      return static_cast<int>(value);
    }
  }
  winsize size{};
  if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
  {
    return size.ws_col;
  }
  return 80;
}

Console& Console::Get()
{
  static Console console;
  return console;
}

void Console::InstallVTKOutputWindow()
{
  vtkOutputWindow::SetInstance(vtkSmartPointer<ConsoleOutputWindow>::New());
}

bool Console::ShowsProgress() const
{
  return !this->Quiet && isatty(STDERR_FILENO);
}

void Console::Error(const std::string& text)
{
  this->EndProgress();
  std::cout.flush();
  std::cerr << "polysmooth: error: " << OneLine(text) << std::endl;
}

void Console::Warning(const std::string& text)
{
  // Once each: a filter run inside another (Auto's sharp branch) checks the same input again.
  if (text.empty() || !this->Warned.insert(text).second)
  {
    return;
  }
  this->EndProgress();
  std::cout.flush();
  std::cerr << "polysmooth: warning: " << OneLine(text) << std::endl;
}

void Console::Print(const std::string& text)
{
  if (this->Quiet)
  {
    return;
  }
  this->EndProgress();
  std::cout << text << std::endl;
}

void Console::Progress(const std::string& line)
{
  if (!this->ShowsProgress())
  {
    return;
  }
  // One column short of the width: a line that fills the last column wraps on some terminals.
  const auto columns = static_cast<std::string::size_type>(std::max(1, Columns() - 1));
  std::string shown = OneLine(line).substr(0, columns);
  shown.resize(columns, ' ');
  std::cerr << '\r' << shown << '\r' << std::flush;
  this->ProgressShown = true;
}

void Console::EndProgress()
{
  if (!this->ProgressShown)
  {
    return;
  }
  const auto columns = static_cast<std::string::size_type>(std::max(1, Columns() - 1));
  std::cerr << '\r' << std::string(columns, ' ') << '\r' << std::flush;
  this->ProgressShown = false;
}

void Console::BeginCapture(bool warnings)
{
  if (this->Capturing++ == 0)
  {
    this->Captured.clear();
    this->CapturingWarnings = warnings;
  }
}

std::string Console::EndCapture()
{
  std::string text;
  if (this->Capturing > 0 && --this->Capturing == 0)
  {
    for (const auto& message : this->Captured)
    {
      text += (text.empty() ? "" : "; ") + message;
    }
    this->Captured.clear();
  }
  return text;
}

void Console::VTKError(const std::string& text)
{
  // The executive's "Algorithm X returned failure for request: <information dump>" repeats,
  // less clearly, what the algorithm has just said.
  if (text.empty() || text.find("returned failure for request") != std::string::npos)
  {
    return;
  }
  if (this->Capturing > 0)
  {
    if (std::find(this->Captured.begin(), this->Captured.end(), text) == this->Captured.end())
    {
      this->Captured.push_back(text);
    }
    return;
  }
  this->Error(text);
}

void Console::VTKWarning(const std::string& text)
{
  if (this->Capturing > 0 && this->CapturingWarnings)
  {
    if (!text.empty() &&
      std::find(this->Captured.begin(), this->Captured.end(), text) == this->Captured.end())
    {
      this->Captured.push_back(text);
    }
    return;
  }
  if (this->Muted == 0)
  {
    this->Warning(text);
  }
}

}
