// Writing a file so that it is always either the old file or the complete new one, for the
// `polysmooth` command.
#ifndef polysmooth_cli_OutputFile_h
#define polysmooth_cli_OutputFile_h

#include <string>

namespace polysmooth_cli
{

/// The exit status after a crash (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT): a bug in
/// polysmooth or VTK, never an input error (those are 1).
constexpr int CrashExitStatus = 3;

/**
 * Removes registered temporary files when the process gets a signal that ends it (SIGINT,
 * SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGALRM, SIGUSR1, SIGUSR2), then dies of the same signal;
 * on a crash (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) removes them, prints one line saying
 * it is a crash and exits with CrashExitStatus (in a POLYSMOOTH_SANITIZE build the crash signals
 * are left to the sanitizers, which report them). Ignores SIGXFSZ, so that a write beyond the
 * file size limit fails and is reported. Call once, early in main.
 */
void InstallTemporaryFileCleanup();

/// Removes the temporary files, prints that memory ran out and exits with status 1 (for an
/// uncaught std::bad_alloc: a failed allocation is not a corruption of memory).
[[noreturn]] void ExitOutOfMemory();

///@{
/**
 * What is running, for the crash line (one line without a newline: "while VTK read 'x.vtp'").
 */
void SetCrashMessage(const std::string& line);
void ClearCrashMessage();
///@}

/**
 * A new file written under a temporary name beside its target and renamed onto the target only
 * when complete. Open() creates the temporary file with mkstemp (O_EXCL: no existing file, the
 * user's or the input, can be hit), so it also proves that the target folder is writable;
 * Write() and Commit() check every write, the fsync and the close; Commit() renames last, so
 * a kill at any moment (even SIGKILL) leaves the old target intact. Until Commit() succeeds,
 * the temporary file is removed on destruction, on failure, and on the signals above.
 */
class OutputFile
{
public:
  OutputFile() = default;
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Creates the temporary file for @p target. False with a one-line @p error.
  bool Open(const std::string& target, std::string& error);
  bool IsOpen() const { return this->Descriptor >= 0; }
  const std::string& GetTemporaryPath() const { return this->Temporary; }

  /// Writes all of @p data (restarting short and interrupted writes).
  bool Write(const char* data, size_t size, std::string& error);
  bool Write(const std::string& data, std::string& error)
  {
    return this->Write(data.data(), data.size(), error);
  }

  /// Sets the mode (the old target's, else 0666 minus the umask), fsyncs, closes, renames onto
  /// the target and fsyncs the folder. On failure the temporary file is removed.
  bool Commit(std::string& error);

  /// Removes the temporary file (nothing once committed).
  void Discard();

private:
  std::string Target;
  std::string Temporary;
  int Descriptor = -1;
  int Slot = -1;
};

/// @p bytes into @p path through an OutputFile: the old file or the complete new one, always.
bool WriteWholeFile(const std::string& path, const std::string& bytes, std::string& error);

}

#endif
