#pragma once
// Where an output may go, checked before any work is done. Every `--out` (and `--plots`) goes
// through resolveOutputPath; the rules refuse, with a ParameterError (exit 2) naming the option
// and the path as the user typed it:
//   - an empty path;
//   - the working directory, or any folder that contains it (`.`, `..`, `/`): replacing it
//     would delete the folder the user is in;
//   - a symbolic link (replacing it would replace the link, not what it points at);
//   - a path whose nearest existing folder cannot be written (read-only, no permission).
// Trailing slashes and `.` parts are normalised away: `res/` is `res`.

#include <filesystem>
#include <string>

namespace vmc {

struct OutputPath {
  std::filesystem::path absolute;  ///< normalised, absolute, no trailing slash
  std::string shown;               ///< for messages: "--out 'res/'"
  bool typed_as_folder = false;    ///< the user wrote a trailing slash
};

/// Applies the rules above; `option` is the flag's name as the user wrote it ("--out").
OutputPath resolveOutputPath(const std::string& typed, const std::string& option);

/// Creates the output's parent folders (after resolveOutputPath); throws IoError.
void createParentFolders(const OutputPath& path);

}  // namespace vmc
