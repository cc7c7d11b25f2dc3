#pragma once
// The error every failed write throws: one line naming what could not be written and why, in
// the words of the operating system ("stdout: No space left on device").

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace vmc {

class IoError : public std::runtime_error {
 public:
  /// what: a path as the user knows it, or "stdout"; cause: strerror text.
  IoError(const std::string& what, const std::string& cause) : std::runtime_error(what + ": " + cause) {}
  /// The cause from an errno value; 0 (a stream that failed without saying why) reads "write failed".
  static IoError fromErrno(const std::string& what, int error_number) {
    return IoError(what, error_number != 0 ? std::strerror(error_number) : "write failed");
  }
};

}  // namespace vmc
