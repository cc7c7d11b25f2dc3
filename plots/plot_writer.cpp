#include "plots/plot_writer.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <gnuplot-iostream.h>

namespace vmc {

namespace fs = std::filesystem;

void writeCsv(const OutputDirectory& out, const std::string& name, const std::vector<std::string>& header,
              const std::vector<Row>& rows) {
  std::ofstream f(out.file(name));
  for (size_t i = 0; i < header.size(); ++i) f << (i ? "," : "") << header[i];
  f << "\n" << std::setprecision(12);
  for (const Row& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) f << ",";
      if (std::isfinite(row[i])) f << row[i];
    }
    f << "\n";
  }
  if (!f) throw std::runtime_error("cannot write " + out.file(name).string());
}

namespace {

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' ? std::string("\\\"") : std::string(1, c));
  return q + "\"";
}

/// One panel's commands. `margins` fixes the plot area's left and right edges (screen fractions)
/// so that stacked panels share their x axis whatever their tic labels and legends are.
std::string panelCommands(const Panel& p, const std::string& margins, const std::string& default_key) {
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

}  // namespace

void renderFigures(const OutputDirectory& out, const std::vector<Figure>& figures) {
  const fs::path folder = out.file("");
  const fs::path log = out.file(".gnuplot-errors.log");
  {
    Gnuplot gp("cd '" + folder.string() + "' && gnuplot 2> '" + log.string() + "'");
    for (const Figure& f : figures) {
      const std::string script = figureScript(f);
      std::ofstream(out.file(f.name + ".gp")) << script;
      gp << script;
    }
    gp << "exit\n";
  }  // the destructor waits for gnuplot to finish
  std::ifstream errors(log);
  std::stringstream text;
  text << errors.rdbuf();
  fs::remove(log);
  std::string message = text.str();
  for (const Figure& f : figures)
    for (const char* ext : {".png", ".svg"})
      if (!fs::exists(out.file(f.name + ext)) || fs::file_size(out.file(f.name + ext)) == 0)
        throw std::runtime_error("gnuplot did not write " + f.name + ext +
                                 (message.empty() ? std::string(" (is gnuplot installed?)") : ": " + message));
  // gnuplot reports bad commands on stderr but carries on; treat any such report as a failure.
  if (message.find("line ") != std::string::npos || message.find("rror") != std::string::npos)
    throw std::runtime_error("gnuplot reported: " + message.substr(0, message.find('\n')));
}

}  // namespace vmc
