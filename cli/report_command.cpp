#include "cli/report_command.hpp"

#include <fstream>
#include <iostream>

#include <unistd.h>

#include "models/parameter_error.hpp"
#include "reports/html_report.hpp"

namespace vmc::cli {

namespace fs = std::filesystem;

ReportCommand::ReportCommand(CLI::App& parent) {
  app_ = parent.add_subcommand(
      "report",
      "One self-contained HTML page (figures inline as SVG; no scripts, fonts or network) from the output folders of "
      "vmc analyze, locus, sim, tune and sweep --plots: per run the command that reproduces it, the parameters with "
      "units, the verdicts with their numbers and the figures.");
  app_->add_option("DIR", folders_, "vmc output folders, in the order the page shows them")->required();
  app_->add_option("--out", out_, "the HTML file to write")->capture_default_str();
  app_->add_option("--pdf", pdf_, "also print the page to this PDF (headless chromium)");
}

int ReportCommand::run() {
  checkReportTarget("--out", out_);
  if (!pdf_.empty()) {
    if (chromiumExecutable().empty()) throw ParameterError("--pdf", "needs Debian's chromium (apt-get install chromium)");
    if (!fs::is_directory(fs::absolute(pdf_).parent_path())) throw ParameterError("--pdf '" + pdf_ + "'", "its folder does not exist");
  }
  std::vector<fs::path> folders(folders_.begin(), folders_.end());
  writeReport("report", folders, out_);
  if (!pdf_.empty()) {
    printHtmlToPdf(out_, pdf_);
    std::cerr << "vmc report: printed " << pdf_ << "\n";
  }
  return 0;
}

void checkReportTarget(const std::string& field, const std::string& path) {
  if (path.empty()) throw ParameterError(field, "needs a file name");
  const fs::path target = fs::absolute(path);
  if (!fs::is_directory(target.parent_path())) throw ParameterError(field + " '" + path + "'", "its folder does not exist");
  if (fs::is_directory(target)) throw ParameterError(field + " '" + path + "'", "is a folder; give a file name such as report.html");
  if (fs::exists(target)) {
    std::ifstream f(target);
    std::string head(512, '\0');
    f.read(head.data(), static_cast<std::streamsize>(head.size()));
    if (head.find("<title>vmc report</title>") == std::string::npos)
      throw ParameterError(field + " '" + path + "'", "exists and was not written by vmc report; it is left as it is");
  }
}

std::optional<OutputDirectory> openReportScratch(const std::string& report, bool has_out, const std::string& command) {
  if (report.empty() || has_out) return std::nullopt;
  return std::optional<OutputDirectory>(std::in_place, reportScratchPath(command), "--report");
}

std::string reportScratchPath(const std::string& command) {
  return (fs::temp_directory_path() / ("vmc-" + command + "-report-" + std::to_string(::getpid()))).string();
}

void writeReport(const std::string& command, const std::vector<fs::path>& folders, const std::string& html) {
  writeHtmlReport(folders, html);
  std::cerr << "vmc " << command << ": wrote the report " << html << "\n";
}

void finishReport(const std::string& command, const OutputDirectory& folder, const std::string& html, bool scratch) {
  writeReport(command, {folder.target()}, html);
  if (scratch) fs::remove_all(folder.target());
}

}  // namespace vmc::cli
