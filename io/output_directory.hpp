#pragma once
// An output folder that appears complete or not at all, and never takes a user's file with it.
//
// Construct it before any work (it checks everything that can be checked: see output_path.hpp),
// write into file(name) or with writeFile(name, text), then commit(). In between:
//   - the output is locked (FileLock: `.NAME.lock` beside it) for the object's whole life, so a
//     second run on the same --out stops at once with "in use by PID N";
//   - files go to a hidden staging folder `.NAME.partial-PID` beside the target, which carries
//     the marker file `.vmc-output`; an object destroyed uncommitted (an exception, a failed
//     write, a gnuplot error) removes its staging folder;
//   - staging folders of dead runs (a SIGKILL) are removed, but only those whose PID is no longer
//     alive and that carry the marker.
// An existing target is replaced only when it is empty, or when its marker lists every entry in
// it (commit() writes the list): a folder vmc did not write, or one where the user added a file,
// is refused (ParameterError, exit 2) before any work. commit() swaps the new folder in with one
// atomic rename (renameat2 RENAME_EXCHANGE), then deletes the old one; where the filesystem
// cannot exchange it renames the old one aside, the new one in, then deletes the old one. A kill
// at any point leaves a complete folder (the old or the new) under the target's name.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "io/file_lock.hpp"
#include "io/output_path.hpp"

namespace vmc {

class OutputDirectory {
 public:
  /// typed: the path as the user wrote it; option: the flag it came from, for messages.
  explicit OutputDirectory(const std::string& typed, const std::string& option = "--out");
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// Where to write a file now (inside the staging folder); file("") is the staging folder.
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }
  /// A file's name as the user will find it after commit, for messages ("res/frequency.csv").
  std::string shown(const std::string& name) const;
  /// Writes a whole file into the staging folder, checked (see checked_write.hpp).
  void writeFile(const std::string& name, std::string_view text) const;
  const std::filesystem::path& target() const { return path_.absolute; }
  /// Records the list of files in the marker and moves the staging folder into place.
  void commit();

  static constexpr const char* kMarker = ".vmc-output";

 private:
  void refuseUnlessReplaceable() const;
  void removeStaleStaging() const;

  OutputPath path_;
  std::string typed_;
  std::unique_ptr<FileLock> lock_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace vmc
