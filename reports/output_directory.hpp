#pragma once
// An output folder that appears complete or not at all.
//
// Files are written into a hidden staging folder beside the target; commit() renames it into
// place. If the run fails (an exception, a gnuplot error) the destructor removes the staging
// folder, so no half-written results are left looking finished. An existing target is replaced
// only when it carries the marker file of an earlier vmc run; any other existing path is refused.

#include <filesystem>
#include <string>

namespace vmc {

class OutputDirectory {
 public:
  /// Throws std::runtime_error when target exists and is not an earlier vmc output.
  explicit OutputDirectory(const std::filesystem::path& target);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// Where to write a file now (inside the staging folder).
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  const std::filesystem::path& target() const { return target_; }
  /// Moves the staging folder into place.
  void commit();

  static constexpr const char* kMarker = ".vmc-output";

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace vmc
