#pragma once
// Writes whose failure is never silent. A full disk or `/dev/full` makes write(2) fail at flush
// or close, not when the bytes are handed to a stream, so every function here flushes, closes
// and checks before it returns, and throws IoError ("PATH: No space left on device") otherwise.

#include <filesystem>
#include <string>
#include <string_view>

#include "io/io_error.hpp"

namespace vmc {

/// Creates or truncates `path`, writes `text`, flushes and closes it; throws IoError naming
/// `shown_as` (default: the path) and the cause. On failure a partial regular file is removed
/// (a device or a pipe named by the path is left alone).
void writeFile(const std::filesystem::path& path, std::string_view text, const std::string& shown_as = "");

/// Makes std::cout write through a buffer of ours straight to file descriptor 1 that remembers
/// the cause of the first failed write(2), which a stream or stdio would lose. Call once, first
/// thing in main; everything written to std::cout after it (CLI11's --help too) is covered.
void installCheckedStdout();

/// Writes `text` to std::cout and flushes it; throws IoError("stdout", cause) when this or an
/// earlier write to it failed.
void writeStdout(std::string_view text);

/// The last check before exit: flushes std::cout. Returns "" when everything written reached the
/// file or pipe, else "stdout: " and the cause ("No space left on device") of the first failure.
std::string stdoutFailure();

/// Why a write into `folder` fails right now ("No space left on device", "Read-only file system"),
/// found by writing and removing a 64 KiB probe file; "" when the probe succeeds. For reporting
/// the real cause when another program (gnuplot) left a file missing or cut short.
std::string writeFailureCause(const std::filesystem::path& folder);

/// One file replaced as a whole: written to a hidden temporary file beside `target`, then
/// flushed, synced, closed, checked and renamed over it in commit(). Destroyed uncommitted (an
/// exception, a failed write), it removes the temporary file and leaves `target` untouched.
class AtomicFile {
 public:
  explicit AtomicFile(const std::filesystem::path& target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends text; throws IoError naming the target at the first failed write.
  void write(std::string_view text);
  /// Flushes, syncs, closes and renames into place; throws IoError on any failure.
  void commit();
  const std::filesystem::path& temporaryPath() const { return temporary_; }

 private:
  std::filesystem::path target_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

/// A file appended to line by line (a sweep journal): each write is one checked write(2) on an
/// O_APPEND descriptor, so what write() returned from is in the kernel's hands at once and
/// survives a SIGKILL of this process.
class AppendFile {
 public:
  /// Creates the file if needed; throws IoError naming shown_as (default: the path).
  explicit AppendFile(const std::filesystem::path& path, const std::string& shown_as = "");
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  /// Throws IoError ("PATH: No space left on device") when not every byte was written.
  void write(std::string_view text);
  /// Closes and checks; throws IoError.
  void close();

 private:
  std::string shown_;
  int fd_ = -1;
};

}  // namespace vmc
