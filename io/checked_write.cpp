#include "io/checked_write.hpp"

#include <cstdio>
#include <cstring>
#include <iostream>
#include <streambuf>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace vmc {

namespace fs = std::filesystem;

namespace {

/// write(2) until every byte is out; returns 0 or the errno of the failure.
int writeAll(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    text.remove_prefix(static_cast<size_t>(n));
  }
  return 0;
}

}  // namespace

void writeFile(const fs::path& path, std::string_view text, const std::string& shown_as) {
  const std::string name = shown_as.empty() ? path.string() : shown_as;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw IoError::fromErrno(name, errno);
  struct stat opened{};
  const bool regular = ::fstat(fd, &opened) == 0 && S_ISREG(opened.st_mode);
  int error = writeAll(fd, text);
  if (::close(fd) != 0 && error == 0) error = errno;  // NFS and some filesystems report ENOSPC only here
  if (error != 0) {
    if (regular) ::unlink(path.c_str());  // the half file; never a device (/dev/full) or a pipe
    throw IoError::fromErrno(name, error);
  }
}

std::string writeFailureCause(const fs::path& folder) {
  const fs::path probe = folder / (".vmc-write-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return std::strerror(errno);
  const std::string block(64 * 1024, '\0');
  int error = writeAll(fd, block);
  if (error == 0 && ::fsync(fd) != 0 && errno != EINVAL) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  ::unlink(probe.c_str());
  return error != 0 ? std::strerror(error) : "";
}

namespace {

/// std::cout's buffer after installCheckedStdout(): 64 KiB, flushed with write(2) to fd 1.
class CheckedStdoutBuffer : public std::streambuf {
 public:
  CheckedStdoutBuffer() : buffer_(64 * 1024) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  int firstError() const { return first_error_; }

 protected:
  int_type overflow(int_type c) override {
    if (sync() != 0) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) sputc(traits_type::to_char_type(c));
    return traits_type::not_eof(c);
  }
  int sync() override {
    const std::string_view pending(pbase(), static_cast<size_t>(pptr() - pbase()));
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    if (first_error_ == 0 && !pending.empty()) first_error_ = writeAll(STDOUT_FILENO, pending);
    return first_error_ == 0 ? 0 : -1;
  }

 private:
  std::vector<char> buffer_;
  int first_error_ = 0;
};

CheckedStdoutBuffer* checkedStdout = nullptr;

}  // namespace

void installCheckedStdout() {
  if (checkedStdout) return;
  std::fflush(stdout);
  checkedStdout = new CheckedStdoutBuffer;  // lives until exit: std::cout may be used by static destructors
  std::cout.rdbuf(checkedStdout);
}

void writeStdout(std::string_view text) {
  std::cout.write(text.data(), static_cast<std::streamsize>(text.size()));
  std::cout.flush();
  const std::string failure = stdoutFailure();
  if (!failure.empty()) throw IoError("stdout", failure.substr(std::string("stdout: ").size()));
}

std::string stdoutFailure() {
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0 && !std::ferror(stdout);  // anything written through stdio
  const int stdio_error = errno;
  const int error = checkedStdout && checkedStdout->firstError() ? checkedStdout->firstError() : flushed ? 0 : stdio_error;
  if (flushed && std::cout.good() && error == 0) return "";
  return IoError::fromErrno("stdout", error).what();
}

AtomicFile::AtomicFile(const fs::path& target)
    : target_(target), temporary_(target.parent_path() / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()))) {
  fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw IoError::fromErrno(target_.string(), errno);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temporary_.c_str());
}

void AtomicFile::write(std::string_view text) {
  if (const int error = writeAll(fd_, text)) throw IoError::fromErrno(target_.string(), error);
}

void AtomicFile::commit() {
  // fsync before the rename: after a crash the name points at the whole new file or the old one.
  if (::fsync(fd_) != 0 && errno != EINVAL) throw IoError::fromErrno(target_.string(), errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw IoError::fromErrno(target_.string(), errno);
  if (::rename(temporary_.c_str(), target_.c_str()) != 0) throw IoError::fromErrno(target_.string(), errno);
  committed_ = true;
}

AppendFile::AppendFile(const fs::path& path, const std::string& shown_as) : shown_(shown_as.empty() ? path.string() : shown_as) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (fd_ < 0) throw IoError::fromErrno(shown_, errno);
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

void AppendFile::write(std::string_view text) {
  if (const int error = writeAll(fd_, text)) throw IoError::fromErrno(shown_, error);
}

void AppendFile::close() {
  const int fd = fd_;
  fd_ = -1;
  if (fd >= 0 && ::close(fd) != 0) throw IoError::fromErrno(shown_, errno);
}

}  // namespace vmc
