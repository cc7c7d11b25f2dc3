#pragma once
// An exclusive lock on an output path for the whole run: flock(2) on a hidden lock file
// `.NAME.lock` beside the output. The kernel drops the lock when the process ends, however it
// ends (SIGKILL included), so there is never a stale lock to clear by hand; the file holds the
// holder's PID so that a second run can say who has it.

#include <filesystem>
#include <string>

namespace vmc {

class FileLock {
 public:
  /// Locks `.NAME.lock` for the output `target` (NAME = target's file name), in target's parent
  /// folder, which must exist. Throws ParameterError (exit 2) "OPTION 'TYPED': in use by PID N"
  /// when another process holds it, IoError when the lock file cannot be created.
  FileLock(const std::filesystem::path& target, const std::string& shown_as);
  /// Removes the lock file, then releases the lock (in that order, so that a run waiting on the
  /// old file notices it is gone and takes the new one).
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

  static std::filesystem::path lockPath(const std::filesystem::path& target);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

}  // namespace vmc
