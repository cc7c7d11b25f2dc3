#include "plots/plot_writer.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <gnuplot-iostream.h>

#include "io/checked_write.hpp"

namespace vmc {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' ? std::string("\\\"") : std::string(1, c));
  return q + "\"";
}

/// Reads the CSVs a figure plots (once each) and says whether a series has a point to draw.
class DrawableData {
 public:
  explicit DrawableData(const OutputDirectory& out) : out_(out) {}

  /// At least one row with a finite x and y, positive on a log axis; gnuplot draws nothing else.
  /// "Positive" means at least the smallest normal double: gnuplot's log-range arithmetic
  /// underflows on subnormals (analyze --wv=4.9e-324 gives |T| ~ 1e-324) and then fails.
  bool drawable(const Series& s, bool log_x, bool log_y) {
    const auto on_axis = [](double v, bool log) { return std::isfinite(v) && (!log || v >= std::numeric_limits<double>::min()); };
    for (const std::vector<double>& row : table(s.csv)) {
      if (static_cast<int>(row.size()) < std::max(s.x_column, s.y_column)) continue;
      if (on_axis(row[s.x_column - 1], log_x) && on_axis(row[s.y_column - 1], log_y)) return true;
    }
    return false;
  }

 private:
  const std::vector<std::vector<double>>& table(const std::string& csv) {
    auto [it, inserted] = tables_.try_emplace(csv);
    if (!inserted) return it->second;
    std::ifstream in(out_.file(csv));
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::vector<double> row;
      for (const std::string& field : splitCsvLine(line)) {
        char* end = nullptr;
        const double v = std::strtod(field.c_str(), &end);
        row.push_back(field.empty() || *end != '\0' ? std::nan("") : v);
      }
      it->second.push_back(std::move(row));
    }
    return it->second;
  }

  const OutputDirectory& out_;
  std::map<std::string, std::vector<std::vector<double>>> tables_;
};

std::string emptyPanelCommands(const Panel& p, const std::string& margins) {
  // A constant outside the fixed range draws nothing; the label says why the panel is blank.
  return "set title " + quoted(p.title) + "\nset xlabel " + quoted(p.xlabel) + "\nset ylabel " + quoted(p.ylabel) + "\n" +
         margins + "unset logscale\nset termoption noenhanced\nset xrange [0:1]\nset yrange [0:1]\nset format x ''\nset format y ''\n"
         "set label 1 \"nothing to draw: no finite value here (none above 0 where the axis is logarithmic)\" at graph 0.5, graph 0.5 center\n"
         "set key off\nplot 2 notitle\nunset label 1\n";
}

/// One panel's commands. `margins` fixes the plot area's left and right edges (screen fractions)
/// so that stacked panels share their x axis whatever their tic labels and legends are.
std::string panelCommands(const Panel& p, const std::string& margins, const std::string& default_key) {
  if (p.series.empty()) return emptyPanelCommands(p, margins);
  std::ostringstream g;
  g << "set title " << quoted(p.title) << "\nset xlabel " << quoted(p.xlabel) << "\nset ylabel " << quoted(p.ylabel)
    << "\n";
  g << (p.log_x ? "set logscale x\n" : "unset logscale x\n") << (p.log_y ? "set logscale y\n" : "unset logscale y\n");
  // noenhanced: labels such as σ_max are plain UTF-8 text, not gnuplot subscripts.
  g << "set termoption noenhanced\nset grid\nset key " << (p.key.empty() ? default_key : p.key) << "\n" << margins
    << p.extra << "\nplot ";
  for (size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    g << (i ? ", \\\n     " : "") << quoted(s.csv) << " " << s.filter << " skip 1 using " << s.x_column << ":"
      << s.y_column << (s.color_column > 0 ? ":" + std::to_string(s.color_column) : std::string()) << " with " << s.style << " title " << quoted(s.title);
  }
  g << "\n";
  return g.str();
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

/// Panels stacked in one column share fixed left and right margins (the legend sits outside on the
/// right); a grid of panels gets equal cells with the legends inside.
std::string panelsScript(const Figure& f, int width, int height) {
  std::ostringstream body;
  const int columns = std::max(1, f.columns);
  const int rows = static_cast<int>((f.panels.size() + columns - 1) / columns);
  if (columns == 1) {
    if (!f.title.empty() || f.panels.size() > 1) {
      body << "set multiplot layout " << f.panels.size() << ",1";
      if (!f.title.empty()) body << " title " << quoted(f.title) << " font ',12'";
      body << "\n";
    }
    const std::string margins = "set lmargin at screen " + number(95.0 / width) + "\nset rmargin at screen " +
                                number(1.0 - 250.0 / width) + "\n";
    for (const Panel& p : f.panels) body << "reset\nset datafile separator ','\n" << panelCommands(p, margins, "outside right top");
    if (!f.title.empty() || f.panels.size() > 1) body << "unset multiplot\n";
    return body.str();
  }
  const double top = 1.0 - 75.0 / height;
  body << "set multiplot layout " << rows << "," << columns << " rowsfirst";
  if (!f.title.empty()) body << " title " << quoted(f.title) << " font ',13'";
  body << " margins " << number(95.0 / width) << "," << number(1.0 - 55.0 / width) << "," << number(50.0 / height) << ","
       << number(top) << " spacing " << number(140.0 / width) << "," << number(100.0 / height) << "\n";
  for (const Panel& p : f.panels)
    body << "reset\nset datafile separator ','\n" << panelCommands(p, "", "inside top right opaque font ',8'");
  body << "unset multiplot\n";
  return body.str();
}

std::string figureScript(const Figure& f) {
  const int columns = std::max(1, f.columns);
  const int rows = static_cast<int>((f.panels.size() + columns - 1) / columns);
  const int width = f.width_px > 0 ? f.width_px : columns == 1 ? 1000 : 560 * columns;
  const int height = f.height_px > 0 ? f.height_px : f.script.empty() ? 330 * rows + 40 : 700;
  std::ostringstream body;
  body << "set datafile separator ','\n";
  if (!f.script.empty()) body << "reset\nset datafile separator ','\nset termoption noenhanced\n" << f.script << "\n";
  body << panelsScript(f, width, height);
  std::ostringstream g;
  g << "# " << f.name << ": written by vmc; run `gnuplot " << f.name << ".gp` in this folder to redraw\n";
  g << "set encoding utf8\n";
  g << "set terminal pngcairo size " << width << "," << height << " font 'Sans,10'\nset output '" << f.name << ".png'\n"
    << body.str() << "set output\n";
  g << "set terminal svg size " << width << "," << height << " dynamic font 'Sans,10'\nset output '" << f.name << ".svg'\n"
    << body.str() << "set output\n";
  return g.str();
}

/// The figure with every series that has nothing to draw left out (panels of scripted figures
/// are the script's business).
Figure withDrawableSeries(const Figure& f, DrawableData& data) {
  Figure kept = f;
  for (Panel& p : kept.panels) {
    std::vector<Series> drawable;
    for (const Series& s : p.series)
      if (data.drawable(s, p.log_x, p.log_y)) drawable.push_back(s);
    p.series = drawable;
  }
  return kept;
}

bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

/// A whole image: a PNG ends with its IEND chunk, an SVG with its closing tag.
bool imageComplete(const fs::path& image) {
  std::ifstream in(image, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty()) return false;
  if (image.extension() == ".png") return text.size() >= 8 && text.compare(text.size() - 8, 8, "IEND\xAE\x42\x60\x82") == 0;
  return text.find("</svg>", text.size() > 200 ? text.size() - 200 : 0) != std::string::npos;
}

/// gnuplot's first error as one line ("line 3: undefined variable: x"), and how many more it
/// reported; warnings (its "warning:" lines) do not count, a data file it cannot open does.
std::string firstGnuplotError(const std::string& log) {
  std::istringstream lines(log);
  std::string first;
  int errors = 0;
  for (std::string line; std::getline(lines, line);) {
    std::string lower = line;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const size_t at = lower.find("line ");
    if (at == std::string::npos) continue;
    const bool warning = lower.find("warning:") != std::string::npos;
    if (warning && lower.find("cannot find or open file") == std::string::npos) continue;
    if (errors++ == 0) first = line.substr(at);
  }
  if (errors > 1) first += " (and " + std::to_string(errors - 1) + " more)";
  return first;
}

/// gnuplot's stderr goes to a temporary file outside the output folder (which may be full). The
/// file is unlinked at once and handed to the shell as an open descriptor, so nothing is left in
/// the temporary directory even when vmc is killed while gnuplot draws.
std::string runGnuplot(const fs::path& folder, const std::string& script) {
  std::string log_path = (fs::temp_directory_path() / "vmc-gnuplot-XXXXXX").string();
  const int log_fd = ::mkstemp(log_path.data());
  if (log_fd >= 0) ::unlink(log_path.c_str());
  const std::string err = log_fd >= 0 ? "&" + std::to_string(log_fd) : "/dev/null";
  // `|| true`: gnuplot's own exit status is judged below, from its messages and the images; a
  // non-zero one would make gnuplot-iostream print "pclose returned error" on stderr.
  struct IgnoreSigpipe {  // a gnuplot that died must not kill vmc with SIGPIPE
    void (*previous)(int) = std::signal(SIGPIPE, SIG_IGN);
    ~IgnoreSigpipe() { std::signal(SIGPIPE, previous); }
  } ignore_sigpipe;
  {
    Gnuplot gp("cd '" + folder.string() + "' && gnuplot >/dev/null 2>" + err + " || true");
    gp << script << "exit\n";
    gp.flush();
  }  // the destructor waits for gnuplot to finish
  std::string log;
  if (log_fd >= 0) {
    ::lseek(log_fd, 0, SEEK_SET);
    char buffer[4096];
    for (ssize_t n; (n = ::read(log_fd, buffer, sizeof buffer)) > 0;) log.append(buffer, static_cast<size_t>(n));
    ::close(log_fd);
  }
  return log;
}

}  // namespace

void renderFigures(const OutputDirectory& out, const std::vector<Figure>& figures) {
  if (figures.empty()) return;
  if (!onPath("gnuplot")) throw std::runtime_error("gnuplot is not installed (Debian: apt-get install gnuplot-nox); --out needs it for the plots");
  DrawableData data(out);
  std::string all;
  for (const Figure& f : figures) {
    const std::string script = figureScript(withDrawableSeries(f, data));
    out.writeFile(f.name + ".gp", script);
    all += script;
  }
  const std::string log = runGnuplot(out.file(""), all);
  const std::string error = firstGnuplotError(log);
  for (const Figure& f : figures)
    for (const char* ext : {".png", ".svg"}) {
      if (imageComplete(out.file(f.name + ext))) continue;
      const std::string cause = writeFailureCause(out.file(""));
      if (!cause.empty()) throw IoError(out.shown(f.name + ext), cause);
      throw std::runtime_error("gnuplot did not write " + f.name + ext + (error.empty() ? std::string() : ": " + error));
    }
  if (!error.empty()) throw std::runtime_error("gnuplot reported: " + error);
}

}  // namespace vmc
