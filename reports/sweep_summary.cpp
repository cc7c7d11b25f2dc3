#include "reports/sweep_summary.hpp"

#include <cmath>
#include <sstream>

namespace vmc {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

std::string withUnit(double v, const QuantityLabel& q) { return num(v) + (q.unit.empty() ? "" : " " + q.unit); }

/// "0.3–0.5, 0.7" for the passing grid indices, as ranges of neighbours.
std::string runs(const std::vector<bool>& pass, const std::vector<double>& values, const QuantityLabel& q) {
  std::string out;
  for (size_t i = 0; i < pass.size(); ++i) {
    if (!pass[i]) continue;
    size_t j = i;
    while (j + 1 < pass.size() && pass[j + 1]) ++j;
    out += (out.empty() ? "" : ", ") + (j > i ? num(values[i]) + "–" + num(values[j]) : num(values[i]));
    i = j;
  }
  return out + (q.unit.empty() ? "" : " " + q.unit);
}

}  // namespace

std::vector<std::string> sweepSummary(const SweepGrid& g) {
  std::vector<std::string> lines;
  const size_t nx = g.x_values.size(), ny = g.y_values.size();
  for (size_t k = 0; k < g.outputs.size(); ++k) {
    const std::optional<PassLevel> level = passLevel(g.outputs[k]);
    if (!level) continue;
    // state[i][j]: 1 pass, 0 fail, -1 no value (an error, or no output).
    std::vector<std::vector<int>> state(nx, std::vector<int>(ny, -1));
    size_t passing = 0, failing = 0, errors = 0;
    for (size_t i = 0; i < g.points.size(); ++i) {
      const SweepGridPoint& p = g.points[i];
      const double v = g.value(i, k);
      if (p.failed) ++errors;
      if (p.failed || std::isnan(v)) continue;
      const bool pass = level->pass_above ? v >= level->level : v < level->level;
      state[p.ix][p.iy] = pass;
      (pass ? passing : failing)++;
    }
    const QuantityLabel q = quantityLabel(g.outputs[k]);
    std::ostringstream line;
    line << q.symbol << " (passes where " << (level->pass_above ? "≥ " : "< ") << num(level->level) << "): " << passing << " of "
         << g.points.size() << " points pass";
    if (errors) line << ", " << errors << " failed with an error";
    if (passing == 0 || failing == 0) {
      line << (passing == 0 ? "; it fails everywhere on the grid" : "; it passes everywhere it was evaluated");
    } else {
      line << ". By " << g.x_label.symbol << ": ";
      std::string previous, row_text;
      size_t from = 0;
      const auto flush = [&](size_t to) {
        line << (from ? "; " : "") << g.x_label.symbol << " = "
             << (to > from ? num(g.x_values[from]) + "–" + withUnit(g.x_values[to], g.x_label) : withUnit(g.x_values[from], g.x_label))
             << ": " << previous;
      };
      for (size_t i = 0; i < nx; ++i) {
        std::vector<bool> pass(ny);
        size_t n = 0, evaluated = 0;
        for (size_t j = 0; j < ny; ++j) pass[j] = state[i][j] == 1, n += pass[j], evaluated += state[i][j] >= 0;
        row_text = n == 0 ? "fails" : n == evaluated ? "passes throughout" : "passes for " + g.y_label.symbol + " = " + runs(pass, g.y_values, g.y_label);
        if (i > 0 && row_text != previous) flush(i - 1), from = i;
        previous = row_text;
      }
      flush(nx - 1);
    }
    lines.push_back(line.str());
  }
  return lines;
}

}  // namespace vmc
