#pragma once
// `vmc report DIR... [--out report.html] [--pdf report.pdf]`: one self-contained HTML page from
// vmc output folders (reports/html_report.hpp), and the `--report FILE` option the other commands
// share to write the same page for their own run.

#include <filesystem>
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

/// The folder a command writes its outputs to for --report when it has no --out: a fresh one
/// under the temporary directory, removed by the caller after the report is written.
std::filesystem::path scratchOutputFolder(const std::string& command);

/// Writes the page for `folders` to `html` and says so on stderr.
void writeReport(const std::string& command, const std::vector<std::filesystem::path>& folders, const std::string& html);

}  // namespace vmc::cli
