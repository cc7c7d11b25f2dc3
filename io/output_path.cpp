#include "io/output_path.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include <unistd.h>

#include "io/io_error.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace fs = std::filesystem;

namespace {

/// True when `inner` is `outer` or lies inside it (both canonical).
bool isWithin(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}

fs::path nearestExistingFolder(fs::path p) {
  std::error_code ec;
  while (!p.empty() && !fs::exists(p, ec) && p != p.root_path()) p = p.parent_path();
  return p.empty() ? fs::current_path() : p;
}

}  // namespace

OutputPath resolveOutputPath(const std::string& typed, const std::string& option) {
  OutputPath out;
  out.shown = option + " '" + typed + "'";
  if (typed.empty()) throw ParameterError(out.shown, "is empty: name the output");
  out.typed_as_folder = typed.back() == '/';
  fs::path p = fs::absolute(typed).lexically_normal();
  while (p != p.root_path() && p.filename().empty()) p = p.parent_path();  // "res/" -> "res"
  out.absolute = p;
  std::error_code ec;
  const fs::path here = fs::canonical(fs::current_path(), ec);
  const fs::path resolved = fs::weakly_canonical(p, ec);
  if (p == p.root_path() || (!here.empty() && isWithin(here, ec ? p : resolved)))
    throw ParameterError(out.shown, "is the working directory or contains it; vmc replaces an output as a whole, so "
                                    "name a new folder (e.g. results/run1)");
  if (fs::is_symlink(fs::symlink_status(p, ec)))
    throw ParameterError(out.shown, "is a symbolic link; name the folder it points to, or a new one");
  const fs::path folder = nearestExistingFolder(p.parent_path());
  if (!fs::is_directory(folder, ec)) throw ParameterError(out.shown, folder.string() + " is not a folder");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw ParameterError(out.shown, "cannot write in " + folder.string() + ": " + std::strerror(errno));
  return out;
}

void createParentFolders(const OutputPath& path) {
  std::error_code ec;
  fs::create_directories(path.absolute.parent_path(), ec);
  if (ec) throw IoError(path.absolute.parent_path().string(), ec.message());
}

}  // namespace vmc
