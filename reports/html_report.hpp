#pragma once
// `vmc report`: one self-contained HTML page from vmc output folders, to send to a colleague.
//
// Each folder is recognised by the JSON its command wrote (analysis.json: `vmc analyze`,
// locus.json: `vmc locus`, summary.json: `vmc sim`, tune.json: `vmc tune`, sweep.json: the maps
// folder of `vmc sweep`). Per run the page shows the command line that reproduces it and the vmc
// version, the parameters with units, the verdicts with their numbers and the figures, which are
// inlined as SVG (their ids prefixed per figure, so that the point symbols of one never resolve to
// another's). The page loads nothing: no scripts, fonts, style sheets or images from elsewhere.

#include <filesystem>
#include <string>
#include <vector>

namespace vmc {

/// The page for these folders, in order. Throws ParameterError naming a folder that is not a vmc
/// output (or whose JSON is malformed).
std::string htmlReport(const std::vector<std::filesystem::path>& folders);

/// Writes the page to `html` through a temporary file renamed into place (nothing half-written).
void writeHtmlReport(const std::vector<std::filesystem::path>& folders, const std::filesystem::path& html);

/// Prints an HTML file to PDF with headless Chromium (Debian's `chromium`), written through a
/// temporary file renamed into place. Throws std::runtime_error when Chromium is missing or fails.
void printHtmlToPdf(const std::filesystem::path& html, const std::filesystem::path& pdf);

/// The Chromium executable ($VMC_CHROMIUM, else chromium or chromium-browser on PATH); empty when none.
std::string chromiumExecutable();

}  // namespace vmc
