#include "reports/output_directory.hpp"

#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace vmc {

namespace fs = std::filesystem;

OutputDirectory::OutputDirectory(const fs::path& target) : target_(fs::absolute(target)) {
  if (fs::exists(target_) && !(fs::is_directory(target_) && (fs::exists(target_ / kMarker) || fs::is_empty(target_))))
    throw std::runtime_error("--out " + target.string() +
                             ": exists and is not an earlier vmc output folder; refusing to overwrite it");
  fs::create_directories(target_.parent_path());
  staging_ = target_.parent_path() / ("." + target_.filename().string() + ".partial-" + std::to_string(getpid()));
  fs::remove_all(staging_);
  fs::create_directory(staging_);
  std::ofstream(staging_ / kMarker) << "written by vmc; the folder is replaced as a whole on the next run\n";
}

OutputDirectory::~OutputDirectory() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

void OutputDirectory::commit() {
  fs::remove_all(target_);
  fs::rename(staging_, target_);
  committed_ = true;
}

}  // namespace vmc
