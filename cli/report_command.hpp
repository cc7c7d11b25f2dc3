#pragma once
// `vmc report DIR... [--out report.html] [--pdf report.pdf]`: one self-contained HTML page from
// vmc output folders (reports/html_report.hpp), and the `--report FILE` option the other commands
// share to write the same page for their own run.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"

namespace vmc::cli {

class ReportCommand : public Command {
 public:
  explicit ReportCommand(CLI::App& parent);
  int run() override;

 private:
  std::vector<std::string> folders_;
  std::string out_ = "report.html", pdf_;
};

/// Throws ParameterError(field) before any work when the page cannot be written there: its folder
/// is missing, or the file exists and is not a page an earlier vmc report wrote.
void checkReportTarget(const std::string& field, const std::string& path);

/// For `--report` without an output folder of the command's own: a scratch output folder under the
/// temporary directory, opened now (before any work); nullopt when there is no --report or when
/// `has_out` (the page is then made from the --out folder).
std::optional<OutputDirectory> openReportScratch(const std::string& report, bool has_out, const std::string& command);
/// The scratch folder's path openReportScratch uses (for a caller that emplaces it itself).
std::string reportScratchPath(const std::string& command);

/// Writes the page for `folders` to `html` and says so on stderr.
void writeReport(const std::string& command, const std::vector<std::filesystem::path>& folders, const std::string& html);

/// The last step of a command with --report: the page of its committed output folder, then the
/// scratch folder (when it was one) removed.
void finishReport(const std::string& command, const OutputDirectory& folder, const std::string& html, bool scratch);

}  // namespace vmc::cli
