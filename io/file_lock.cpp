#include "io/file_lock.hpp"

#include <cerrno>
#include <chrono>
#include <string>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "io/io_error.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace fs = std::filesystem;

namespace {

std::string holderPid(const fs::path& path) {
  for (int attempt = 0; attempt < 20; ++attempt) {  // the holder writes its PID just after locking
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    char buf[32] = {};
    const ssize_t n = fd >= 0 ? ::read(fd, buf, sizeof buf - 1) : -1;
    if (fd >= 0) ::close(fd);
    std::string pid(buf, n > 0 ? static_cast<size_t>(n) : 0);
    while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
    if (!pid.empty()) return pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "";
}

bool sameFile(int fd, const fs::path& path) {
  struct stat open_file{}, named_file{};
  return ::fstat(fd, &open_file) == 0 && ::stat(path.c_str(), &named_file) == 0 && open_file.st_dev == named_file.st_dev &&
         open_file.st_ino == named_file.st_ino;
}

}  // namespace

fs::path FileLock::lockPath(const fs::path& target) {
  return target.parent_path() / ("." + target.filename().string() + ".lock");
}

FileLock::FileLock(const fs::path& target, const std::string& shown_as) : path_(lockPath(target)) {
  // The previous holder unlinks the file before it unlocks it: a lock taken on an unlinked file
  // protects nothing, so take it again on whatever file the name now holds.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) throw IoError::fromErrno(path_.string(), errno);
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd);
      if (error != EWOULDBLOCK) throw IoError::fromErrno(path_.string(), error);
      const std::string pid = holderPid(path_);
      throw ParameterError(shown_as, "in use by " + (pid.empty() ? std::string("another process") : "PID " + pid) +
                                         " (another vmc run is writing it; wait for it to finish or choose another path)");
    }
    if (sameFile(fd, path_)) {
      fd_ = fd;
      break;
    }
    ::close(fd);
  }
  if (fd_ < 0) throw IoError(path_.string(), "the lock file keeps being replaced");
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int error = errno;
    ::unlink(path_.c_str());
    ::close(fd_);
    throw IoError::fromErrno(path_.string(), error);
  }
}

FileLock::~FileLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace vmc
