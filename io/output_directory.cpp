#include "io/output_directory.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include "io/checked_write.hpp"
#include "io/io_error.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFileListHeader = "files:";

/// Every entry under `folder` as a relative path, folders included, sorted.
std::vector<std::string> entriesUnder(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(folder)) names.push_back(e.path().lexically_relative(folder).string());
  std::sort(names.begin(), names.end());
  return names;
}

/// The files a marker lists; false when it has no list (an older vmc wrote it).
bool listedFiles(const fs::path& marker, std::set<std::string>& files) {
  std::ifstream in(marker);
  std::string line;
  bool in_list = false;
  while (std::getline(in, line)) {
    if (in_list) files.insert(line);
    else in_list = line == kFileListHeader;
  }
  return in_list;
}

/// Removes a staging folder, its marker last: a process still writing into it (a gnuplot whose
/// vmc was SIGKILLed) can make the final rmdir fail, and the folder must then still carry the
/// marker that lets a later run remove it.
void removeStaging(const fs::path& folder) {
  std::error_code ec;
  for (int attempt = 0; attempt < 50; ++attempt) {
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.path().filename() != OutputDirectory::kMarker) fs::remove_all(entry.path(), ec);
    fs::remove(folder / OutputDirectory::kMarker, ec);
    if (fs::remove(folder, ec) || !fs::exists(folder)) return;
    std::ofstream(folder / OutputDirectory::kMarker) << "written by vmc: a staging folder still being removed\n";
    ::usleep(20000);
  }
}

bool processIsGone(pid_t pid) { return pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH; }

/// The PID in ".NAME.partial-PID" or ".NAME.old-PID", 0 when the name is not of that form.
pid_t stagingPid(const std::string& entry, const std::string& name) {
  for (const char* kind : {".partial-", ".old-"}) {
    const std::string prefix = "." + name + std::string(kind);
    if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = entry.substr(prefix.size());
    if (digits.size() > 9 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return 0;
    return static_cast<pid_t>(std::stol(digits));
  }
  return 0;
}

}  // namespace

OutputDirectory::OutputDirectory(const std::string& typed, const std::string& option)
    : path_(resolveOutputPath(typed, option)), typed_(typed) {
  createParentFolders(path_);
  lock_ = std::make_unique<FileLock>(path_.absolute, path_.shown);
  refuseUnlessReplaceable();
  removeStaleStaging();
  const fs::path parent = path_.absolute.parent_path();
  staging_ = parent / ("." + path_.absolute.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::error_code ec;
  if (fs::exists(staging_ / kMarker, ec)) fs::remove_all(staging_, ec);  // a dead run's, with our PID
  if (!fs::create_directory(staging_, ec)) throw IoError(staging_.string(), ec ? ec.message() : "exists already");
  writeFile(kMarker, "written by vmc: replaced as a whole by the next vmc run with this output (run in progress)\n");
}

OutputDirectory::~OutputDirectory() {
  if (committed_ || staging_.empty()) return;
  removeStaging(staging_);
}

std::string OutputDirectory::shown(const std::string& name) const {
  std::string base = typed_;
  while (base.size() > 1 && base.back() == '/') base.pop_back();
  return name.empty() ? base : base + "/" + name;
}

void OutputDirectory::writeFile(const std::string& name, std::string_view text) const {
  vmc::writeFile(file(name), text, shown(name));
}

void OutputDirectory::refuseUnlessReplaceable() const {
  const fs::path& target = path_.absolute;
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(target, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_directory(status))
    throw ParameterError(path_.shown, "exists and is not a folder; vmc writes a folder there and never replaces a file");
  if (fs::is_empty(target, ec)) return;
  std::set<std::string> listed;
  if (!fs::exists(target / kMarker, ec))
    throw ParameterError(path_.shown, "exists and was not written by vmc; refusing to replace it (choose another folder)");
  if (!listedFiles(target / kMarker, listed))
    throw ParameterError(path_.shown, "was written by an older vmc that kept no list of its files; delete it yourself "
                                      "or choose another folder");
  for (const std::string& entry : entriesUnder(target))
    if (entry != kMarker && !listed.count(entry))
      throw ParameterError(path_.shown, "holds '" + entry + "', which vmc did not write; move it away or choose "
                                        "another folder (vmc replaces its output folders as a whole)");
}

void OutputDirectory::removeStaleStaging() const {
  const fs::path parent = path_.absolute.parent_path();
  const std::string name = path_.absolute.filename().string();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const pid_t pid = stagingPid(entry.path().filename().string(), name);
    if (pid == 0 || pid == ::getpid() || !processIsGone(pid)) continue;
    // Ours: it carries the marker, or it is empty (killed between its mkdir and its marker).
    std::error_code status_ec;
    if (!fs::is_directory(fs::symlink_status(entry.path(), status_ec))) continue;
    if (!fs::exists(entry.path() / kMarker, status_ec) && !fs::is_empty(entry.path(), status_ec)) continue;
    removeStaging(entry.path());
  }
}

void OutputDirectory::commit() {
  std::string list = "written by vmc: replaced as a whole by the next vmc run with this output\n" + std::string(kFileListHeader) + "\n";
  for (const std::string& entry : entriesUnder(staging_))
    if (entry != kMarker) list += entry + "\n";
  writeFile(kMarker, list);
  refuseUnlessReplaceable();  // the user may have added a file to the old folder while we worked
  const fs::path& target = path_.absolute;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec))) {
    if (::rename(staging_.c_str(), target.c_str()) != 0) throw IoError::fromErrno(shown(""), errno);
    committed_ = true;
    return;
  }
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    removeStaging(staging_);  // the old folder now; a failure leaves it, marked, for the next run to clear
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) throw IoError::fromErrno(shown(""), errno);
  // No atomic exchange on this filesystem: old aside, new in, old deleted.
  const fs::path aside = target.parent_path() / ("." + target.filename().string() + ".old-" + std::to_string(::getpid()));
  if (::rename(target.c_str(), aside.c_str()) != 0) throw IoError::fromErrno(shown(""), errno);
  if (::rename(staging_.c_str(), target.c_str()) != 0) {
    const int error = errno;
    ::rename(aside.c_str(), target.c_str());
    throw IoError::fromErrno(shown(""), error);
  }
  committed_ = true;
  fs::remove_all(aside, ec);
}

}  // namespace vmc
