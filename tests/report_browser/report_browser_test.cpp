// The HTML report in a real browser (Debian's chromium, headless, offline): every figure of a
// report covering each kind of run renders with a non-empty SVG box, the page logs no console
// error, and a screenshot is saved in the test's build folder (report_browser/screenshot.png).

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "../cli/cli_support.hpp"

namespace {

using namespace cli_test;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs a shell command; returns its exit code and what it printed on stdout (stderr to err_file).
std::pair<int, std::string> shell(const std::string& cmd, const fs::path& err_file) {
  FILE* pipe = popen((cmd + " 2>" + err_file.string()).c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// Checks the page from inside it once it has loaded: how many figures, which have an empty SVG
/// box, and every error the page raised or logged; the result goes into the DOM for --dump-dom.
const char* kCheckScript = R"(<script>
window.vmcErrors = [];
window.addEventListener('error', e => window.vmcErrors.push('error: ' + e.message));
const vmcConsoleError = console.error;
console.error = function (...a) { window.vmcErrors.push('console.error: ' + a.join(' ')); vmcConsoleError.apply(console, a); };
window.addEventListener('load', () => {
  const figures = document.querySelectorAll('figure.vmc-figure');
  const empty = [];
  figures.forEach(f => {
    const svg = f.querySelector('svg');
    const box = svg ? svg.getBBox() : null, rect = svg ? svg.getBoundingClientRect() : null;
    if (!svg || !(box.width > 0 && box.height > 0 && rect.width > 0 && rect.height > 0)) empty.push(f.dataset.figure);
  });
  const out = document.createElement('pre');
  out.id = 'vmc-check';
  out.textContent = 'figures=' + figures.length + ';empty=' + empty.join(',') + ';errors=' + window.vmcErrors.length + ';' +
                    window.vmcErrors.join(' | ');
  document.body.appendChild(out);
});
</script>)";

TEST(ReportInBrowser, EveryFigureRendersWithoutConsoleErrors) {
  const std::string chromium = VMC_CHROMIUM;
  ASSERT_FALSE(chromium.empty()) << "chromium not found at configure time (scripts/install-deps.sh installs it)";
  const fs::path dir = fs::path(VMC_TEST_OUTPUT_DIR) / "report_browser";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string specs = std::string(VMC_SOURCE_DIR) + "/configs/";
  // One run of every kind the report knows.
  ASSERT_EQ(vmc("analyze --wv 25 --out " + (dir / "analyze").string()).exit_code, 0);
  ASSERT_EQ(vmc("locus --out " + (dir / "locus").string()).exit_code, 0);
  const CommandResult sim = vmc("sim stupid-walking --engine both --control continuous --t-end 3 --out " + (dir / "sim").string());
  ASSERT_TRUE(sim.exit_code == 0 || sim.exit_code == 1) << sim.err;
  ASSERT_EQ(vmc("sweep " + specs + "sweep-wv-wn.toml -j 2 --out " + (dir / "sweep.csv").string() + " --plots " +
                (dir / "sweep").string()).exit_code, 0);
  ASSERT_EQ(vmc("tune " + specs + "tune-wv-passive.toml -j 2 --out " + (dir / "tune").string()).exit_code, 0);
  const fs::path html = dir / "report.html";
  const CommandResult report = vmc("report " + (dir / "analyze").string() + " " + (dir / "locus").string() + " " +
                                   (dir / "sim").string() + " " + (dir / "sweep").string() + " " + (dir / "tune").string() +
                                   " --out " + html.string() + " --pdf " + (dir / "report.pdf").string());
  ASSERT_EQ(report.exit_code, 0) << report.err;
  EXPECT_GT(fs::file_size(dir / "report.pdf"), 10000u);
  const std::string page = readText(html);
  size_t svgs = 0;
  for (size_t at = page.find("<svg"); at != std::string::npos; at = page.find("<svg", at + 1)) ++svgs;
  // 8 of analyze, 1 of locus, 4 of sim (grid, stick, energy, engines), 5 maps, 1 convergence.
  ASSERT_EQ(svgs, 19u);
  // The check script goes in first, so it sees anything the page does after it.
  std::string checked = page;
  checked.insert(checked.find("<head>") + 6, kCheckScript);
  std::ofstream(dir / "check.html") << checked;
  const std::string flags = " --headless --no-sandbox --disable-gpu --disable-background-networking --disable-extensions "
                            "--disable-sync --no-first-run --no-default-browser-check --enable-logging=stderr --v=0 "
                            "--user-data-dir=" + (dir / "profile").string() + " --virtual-time-budget=10000 ";
  const auto [dom_status, dom] = shell("'" + chromium + "'" + flags + "--dump-dom file://" + (dir / "check.html").string(),
                                       dir / "chromium-dom.log");
  ASSERT_EQ(dom_status, 0) << readText(dir / "chromium-dom.log");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"(figures=(\d+);empty=([^;]*);errors=(\d+);([^<]*))")))
      << "the check script did not run";
  EXPECT_EQ(std::stoul(m[1]), svgs) << "every inline SVG is a checked figure";
  EXPECT_EQ(m[2].str(), "") << "figures with an empty SVG box";
  EXPECT_EQ(m[3].str(), "0") << m[4].str();
  // Console messages of the page itself, as Chromium logs them.
  const std::string log = readText(dir / "chromium-dom.log");
  EXPECT_EQ(log.find(":CONSOLE("), std::string::npos) << log;
  const auto [shot_status, _] = shell("'" + chromium + "'" + flags + "--window-size=1280,3000 --screenshot=" +
                                      (dir / "screenshot.png").string() + " file://" + html.string(), dir / "chromium-shot.log");
  EXPECT_EQ(shot_status, 0) << readText(dir / "chromium-shot.log");
  EXPECT_GT(fs::file_size(dir / "screenshot.png"), 10000u);
  fs::remove_all(dir / "profile");
}

}  // namespace
