// Terminal output of the `polysmooth` command: messages, the progress line, and VTK's own
// errors and warnings rewritten as one-line messages.
#ifndef polysmooth_cli_Console_h
#define polysmooth_cli_Console_h

#include <set>
#include <string>
#include <vector>

namespace polysmooth_cli
{

class Console
{
public:
  static Console& Get();

  /// Routes VTK's error and warning macros through this console.
  void InstallVTKOutputWindow();

  void SetQuiet(bool quiet) { this->Quiet = quiet; }
  bool IsQuiet() const { return this->Quiet; }
  /// Whether a progress line is drawn: stderr is a terminal and not quiet.
  bool ShowsProgress() const;

  /// "polysmooth: error: TEXT" on stderr, always.
  void Error(const std::string& text);
  /// "polysmooth: warning: TEXT" on stderr, once for each text in a run.
  void Warning(const std::string& text);
  /// TEXT on stdout unless quiet.
  void Print(const std::string& text);

  /// The width of the terminal: COLUMNS when it is set to a number, else the width stderr's
  /// terminal reports, else 80.
  static int Columns();

  /// Redraws the progress line (stderr, only when ShowsProgress()), cut one column short of
  /// Columns() so that it never wraps.
  void Progress(const std::string& line);
  /// Clears the progress line.
  void EndProgress();

  ///@{
  /**
   * While capturing, VTK errors (and its warnings too, with @p warnings) are collected instead
   * of printed, so that the caller can report them with what it was doing ("cannot read
   * FILE: ...").
   */
  void BeginCapture(bool warnings = false);
  std::string EndCapture();
  ///@}

  /// Called by the VTK output window.
  void VTKError(const std::string& text);
  void VTKWarning(const std::string& text);

  ///@{
  /**
   * While muted, VTK's warnings are dropped (errors are not): the report's measuring filters
   * would repeat what the smoothing filter has already said about the mesh.
   */
  void MuteVTKWarnings() { ++this->Muted; }
  void UnmuteVTKWarnings() { this->Muted = this->Muted > 0 ? this->Muted - 1 : 0; }
  ///@}

private:
  Console() = default;

  bool Quiet = false;
  bool ProgressShown = false;
  int Capturing = 0;
  bool CapturingWarnings = false;
  int Muted = 0;
  std::vector<std::string> Captured;
  std::set<std::string> Warned;
};

}

#endif
