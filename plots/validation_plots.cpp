#include "plots/validation_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "io/csv.hpp"
#include "plots/plot_writer.hpp"

namespace vmc {

namespace {
std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}
}  // namespace

void writeCertificatePlot(const OutputDirectory& out, const std::string& param, const std::string& unit,
                          const std::vector<CertificateCurve>& curves,
                          const std::vector<std::pair<std::string, double>>& predictions) {
  // A run that grew out of the linear range before a rate could be fitted (+inf) is drawn at the
  // top of the finite rates, marked as such.
  // The y range is the simulated curves' (the first curves; the linear one may run far beyond).
  double top = 2.0;
  for (size_t k = 0; k + 1 < curves.size() || (curves.size() == 1 && k == 0); ++k)
    for (const auto& [p, g] : curves[k].points)
      if (std::isfinite(g)) top = std::max(top, std::abs(g));
  Panel panel{"Growth rate of the height oscillation (nonlinear simulation) against " + param + "; lines: linear predictions",
              param + " (" + unit + ")", "growth rate σ (1/s)", true, false, {}, ""};
  const char* colours[] = {"#0060ad", "#dd181f", "#00a000", "#9400d3"};
  for (size_t k = 0; k < curves.size(); ++k) {
    std::vector<Row> rows;
    for (const auto& [p, g] : curves[k].points) rows.push_back({p, std::isfinite(g) ? g : 1.25 * top});
    const std::string csv = "certificate_" + std::to_string(k) + ".csv";
    writeCsv(out, csv, {param, "growth_rate_1_s"}, rows);
    const std::string style = curves[k].style.empty() ? std::string("linespoints lw 2 pt 7 lc rgb '") + colours[k % 4] + "'" : curves[k].style;
    panel.series.push_back({csv, 1, 2, curves[k].title, style, "", 0});
  }
  std::ostringstream extra;
  extra << "set xzeroaxis lw 1.5\nset yrange [" << num(-1.3 * top) << ":" << num(1.3 * top) << "]\n";
  const char* dashes[] = {"1", "2", "4"};
  for (size_t i = 0; i < predictions.size(); ++i) {
    const double v = predictions[i].second;
    if (!std::isfinite(v)) continue;
    extra << "set arrow from " << num(v) << ", graph 0 to " << num(v) << ", graph 1 nohead front lw 2 dt " << dashes[i % 3]
          << " lc rgb '#404040'\n"
          << "set label \"" << predictions[i].first << " = " << num(v) << " " << unit << "\" at " << num(v)
          << ", graph 0.03 rotate by 90 offset -0.8,0 left front\n";
  }
  panel.extra = extra.str();
  renderFigures(out, {Figure{"certificate", {panel}}});
}

}  // namespace vmc
