#include "OutputFile.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace polysmooth_cli
{
namespace
{

// The temporary files the signal handler removes. A slot's path is written while its flag is
// 0 and read by the handler only while it is 1, so the handler never sees a half-written path.
constexpr int SlotCount = 4;
constexpr size_t SlotPathSize = PATH_MAX + 64;
volatile sig_atomic_t SlotUsed[SlotCount] = {};
char SlotPath[SlotCount][SlotPathSize];

int Register(const std::string& path)
{
  if (path.size() + 1 > SlotPathSize)
  {
    return -1;
  }
  for (int slot = 0; slot < SlotCount; ++slot)
  {
    if (!SlotUsed[slot])
    {
      std::memcpy(SlotPath[slot], path.c_str(), path.size() + 1);
      SlotUsed[slot] = 1;
      return slot;
    }
  }
  return -1;
}

void Unregister(int slot)
{
  if (slot >= 0 && slot < SlotCount)
  {
    SlotUsed[slot] = 0;
  }
}

// What was running when a crash came (SetCrashMessage: VTK reading a file), written by the
// handler while CrashMessageSet is 1.
constexpr size_t CrashMessageSize = 2 * PATH_MAX + 512;
volatile sig_atomic_t CrashMessageSet = 0;
char CrashMessage[CrashMessageSize];
size_t CrashMessageLength = 0;

void WriteText(const char* text)
{
  const ssize_t ignored = write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

// " while VTK's ... reader read 'x.vtp'" (the file named) when a crash message is set.
// Async-signal-safe.
void WriteCrashMessage()
{
  if (CrashMessageSet)
  {
    WriteText(" ");
    const ssize_t ignored = write(STDERR_FILENO, CrashMessage, CrashMessageLength);
    (void)ignored;
  }
}

void RemoveRegistered()
{
  for (int slot = 0; slot < SlotCount; ++slot)
  {
    if (SlotUsed[slot])
    {
      unlink(SlotPath[slot]);
    }
  }
}

bool IsCrashSignal(int signalNumber)
{
  return signalNumber == SIGSEGV || signalNumber == SIGBUS || signalNumber == SIGFPE ||
    signalNumber == SIGILL || signalNumber == SIGABRT;
}

// Async-signal-safe: unlink; for a crash, one line saying so (not an input error: memory may be
// corrupt, nothing more is done) and exit status CrashExitStatus; otherwise the default action
// of the signal (SA_RESETHAND restored it; the signal is blocked in the handler, so it is
// delivered on return).
void OnSignal(int signalNumber)
{
  const int savedErrno = errno;
  RemoveRegistered();
  if (IsCrashSignal(signalNumber))
  {
    const char* name = signalNumber == SIGSEGV ? "SIGSEGV"
      : signalNumber == SIGBUS                 ? "SIGBUS"
      : signalNumber == SIGFPE                 ? "SIGFPE"
      : signalNumber == SIGILL                 ? "SIGILL"
                                               : "SIGABRT";
    WriteText("polysmooth: crash: ");
    WriteText(name);
    WriteCrashMessage();
    WriteText(": a bug in polysmooth or VTK, not a verdict on the input (please report it with "
              "the input); the temporary output was removed\n");
    _exit(CrashExitStatus);
  }
  errno = savedErrno;
  raise(signalNumber);
}

std::string Quote(const std::string& path)
{
  return "'" + path + "'";
}

std::string ErrnoText(int number)
{
  return number == ENOSPC ? std::string("no space left on the device")
                          : std::string(std::strerror(number));
}

mode_t CurrentUmask()
{
  const mode_t mask = umask(0);
  umask(mask);
  return mask;
}

}

void InstallTemporaryFileCleanup()
{
  struct sigaction action;
  std::memset(&action, 0, sizeof(action));
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  for (const int signalNumber : { SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGALRM, SIGUSR1,
         SIGUSR2, SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT })
  {
#ifdef POLYSMOOTH_SANITIZE
    // The sanitizers' own handlers report a crash (exit status 86): not replaced.
    if (IsCrashSignal(signalNumber))
    {
      continue;
    }
#endif
    struct sigaction previous;
    // A signal ignored by the parent (nohup, a shell's background job) stays ignored.
    if (sigaction(signalNumber, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN)
    {
      continue;
    }
    sigaction(signalNumber, &action, nullptr);
  }
  // Beyond the file size limit (ulimit -f), write() fails with EFBIG, which is reported, instead
  // of the process being killed.
  signal(SIGXFSZ, SIG_IGN);
}

void ExitOutOfMemory()
{
  RemoveRegistered();
  WriteText("polysmooth: error: out of memory");
  WriteCrashMessage();
  WriteText(" (the mesh is too large for this machine, or a file declares more data than it "
            "holds); an output not complete was removed\n");
  _exit(1);
}

void SetCrashMessage(const std::string& line)
{
  CrashMessageSet = 0;
  std::string text = line.substr(0, CrashMessageSize - 1);
  std::memcpy(CrashMessage, text.data(), text.size());
  CrashMessageLength = text.size();
  CrashMessageSet = 1;
}

void ClearCrashMessage()
{
  CrashMessageSet = 0;
}

OutputFile::~OutputFile()
{
  this->Discard();
}

bool OutputFile::Open(const std::string& target, std::string& error)
{
  namespace fs = std::filesystem;
  this->Discard();
  this->Target = target;
  // Only a regular file (or a symbolic link, which the rename replaces) is replaced: a FIFO, a
  // device, a socket or a folder of that name is refused.
  struct stat existing;
  if (lstat(target.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode) &&
    !S_ISLNK(existing.st_mode))
  {
    const char* kind = S_ISDIR(existing.st_mode) ? "a folder"
      : S_ISFIFO(existing.st_mode)               ? "a FIFO"
      : S_ISSOCK(existing.st_mode)               ? "a socket"
      : S_ISCHR(existing.st_mode) || S_ISBLK(existing.st_mode) ? "a device"
                                                               : "not a regular file";
    error = "cannot write " + Quote(target) + ": it is " + kind +
      ", not a regular file (polysmooth replaces only regular files)";
    return false;
  }
  const fs::path path(target);
  const fs::path folder = path.parent_path();
  // A hidden name that mkstemp completes with 6 random characters and creates with O_EXCL.
  std::string pattern =
    (folder / ("." + path.filename().string() + ".polysmooth-XXXXXX")).string();
  if (path.filename().string().size() > 200)
  {
    pattern = (folder / ".polysmooth-XXXXXX").string();
  }
  std::string buffer = pattern;
  // The signal handler must know the name before the file exists: block the signals meanwhile.
  sigset_t all, previous;
  sigfillset(&all);
  sigprocmask(SIG_BLOCK, &all, &previous);
  const int descriptor = mkostemp(&buffer[0], O_CLOEXEC);
  const int savedErrno = errno;
  if (descriptor >= 0)
  {
    this->Descriptor = descriptor;
    this->Temporary = buffer;
    this->Slot = Register(buffer);
  }
  sigprocmask(SIG_SETMASK, &previous, nullptr);
  if (descriptor < 0)
  {
    const std::string shown = folder.empty() ? std::string(".") : folder.string();
    error = "cannot write " + Quote(target) + ": cannot create a file in the folder " +
      Quote(shown) + ": " + ErrnoText(savedErrno);
    return false;
  }
  if (this->Slot < 0)
  {
    this->Discard();
    error = "cannot write " + Quote(target) + ": its path is too long";
    return false;
  }
  return true;
}

bool OutputFile::Write(const char* data, size_t size, std::string& error)
{
  if (this->Descriptor < 0)
  {
    error = "cannot write " + Quote(this->Target) + ": the file is not open";
    return false;
  }
  while (size > 0)
  {
    const size_t chunk = std::min<size_t>(size, size_t(1) << 26);
    const ssize_t written = ::write(this->Descriptor, data, chunk);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      const int number = written < 0 ? errno : ENOSPC;
      this->Discard();
      error = "cannot write " + Quote(this->Target) + ": " + ErrnoText(number) +
        " (nothing was changed)";
      return false;
    }
    data += written;
    size -= static_cast<size_t>(written);
  }
  return true;
}

bool OutputFile::Commit(std::string& error)
{
  if (this->Descriptor < 0)
  {
    error = "cannot write " + Quote(this->Target) + ": the file is not open";
    return false;
  }
  auto fail = [&](const char* step, int number)
  {
    this->Discard();
    error = "cannot write " + Quote(this->Target) + ": " + step + ErrnoText(number) +
      " (nothing was changed)";
    return false;
  };
  struct stat old;
  const mode_t mode = stat(this->Target.c_str(), &old) == 0 && S_ISREG(old.st_mode)
    ? (old.st_mode & 07777)
    : (0666 & ~CurrentUmask());
  if (fchmod(this->Descriptor, mode) != 0)
  {
    return fail("", errno);
  }
  if (fsync(this->Descriptor) != 0)
  {
    return fail("", errno);
  }
  const int descriptor = this->Descriptor;
  this->Descriptor = -1;
  if (close(descriptor) != 0)
  {
    return fail("", errno);
  }
  if (rename(this->Temporary.c_str(), this->Target.c_str()) != 0)
  {
    return fail("", errno);
  }
  Unregister(this->Slot);
  this->Slot = -1;
  this->Temporary.clear();
  // The rename itself reaches the disk with the folder's fsync (failure here changes nothing
  // for the reader: the new file is complete either way).
  const std::string folder = std::filesystem::path(this->Target).parent_path().string();
  const int directory = open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (directory >= 0)
  {
    fsync(directory);
    close(directory);
  }
  return true;
}

void OutputFile::Discard()
{
  if (this->Descriptor >= 0)
  {
    close(this->Descriptor);
    this->Descriptor = -1;
  }
  if (!this->Temporary.empty())
  {
    unlink(this->Temporary.c_str());
    this->Temporary.clear();
  }
  Unregister(this->Slot);
  this->Slot = -1;
}

bool WriteWholeFile(const std::string& path, const std::string& bytes, std::string& error)
{
  OutputFile file;
  return file.Open(path, error) && file.Write(bytes, error) && file.Commit(error);
}

}
