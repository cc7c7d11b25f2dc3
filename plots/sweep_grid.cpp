#include "plots/sweep_grid.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "io/csv.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace {

/// A field vmc wrote (%.17g, inf, -inf or empty) as a number; NaN for anything else.
double number(std::string_view field) {
  double x = NAN;
  const std::from_chars_result r = std::from_chars(field.data(), field.data() + field.size(), x);
  return r.ec == std::errc() && r.ptr == field.data() + field.size() ? x : NAN;
}

QuantityLabel parameterLabel(const SweepSpec& spec, const std::string& name) {
  QuantityLabel q = quantityLabel(name);
  if (q.unit.empty() && spec.job) q.unit = spec.job->parameterUnit(name);
  return q;
}

size_t indexOf(const std::vector<double>& sorted, double v) {
  return std::lower_bound(sorted.begin(), sorted.end(), v) - sorted.begin();
}

}  // namespace

SweepGrid readSweepGrid(const SweepSpec& spec, const std::string& csv_path) {
  if (spec.parameters.size() < 2 || spec.parameters.front().kind == GridKind::LatinHypercube)
    throw ParameterError("plots", "maps need a grid or list sweep of at least two parameters");
  std::ifstream csv(csv_path);
  std::string line;
  if (!csv || !std::getline(csv, line)) throw std::runtime_error("cannot read the sweep's CSV " + csv_path);
  const std::vector<std::string> header = splitCsvLine(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error(csv_path + " has no column '" + name + "'");
    return static_cast<size_t>(it - header.begin());
  };
  SweepGrid g;
  g.x_name = spec.parameters[0].name, g.y_name = spec.parameters[1].name;
  g.x_label = parameterLabel(spec, g.x_name), g.y_label = parameterLabel(spec, g.y_name);
  g.log_x = spec.parameters[0].kind == GridKind::Log, g.log_y = spec.parameters[1].kind == GridKind::Log;
  g.outputs = spec.outputs;
  g.further_parameters = spec.parameters.size() - 2;
  const size_t cx = column(g.x_name), cy = column(g.y_name), ce = column("error");
  std::vector<size_t> further, outputs;
  for (size_t d = 2; d < spec.parameters.size(); ++d) further.push_back(column(spec.parameters[d].name));
  for (const std::string& o : spec.outputs) outputs.push_back(column(o));
  // One pass, keeping only the first slice of the further parameters (the values the first row
  // has) and of each row only its numbers, read from views into the line: the summary of every
  // `vmc sweep` reads its whole CSV here, a serial tail on rank 0 while the other ranks wait
  // (copying every field into a string, and a vector and a string per point, made this 0.35-0.48 s
  // of an 800 000-point sweep of 14 s; now 0.27).
  std::vector<double> xs, ys;
  const size_t slice = spec.parameters[0].valueCount() * spec.parameters[1].valueCount();  // the rows kept from a complete CSV
  xs.reserve(slice), ys.reserve(slice), g.points.reserve(slice), g.values.reserve(slice * outputs.size());
  std::vector<std::string> first_further;
  std::vector<std::string_view> r;
  while (std::getline(csv, line)) {
    if (line.empty()) continue;
    splitCsvFields(line, r);
    if (r.size() < header.size()) throw std::runtime_error(csv_path + ": a row has fewer fields than the header");
    if (first_further.empty() && xs.empty())
      for (size_t c : further) first_further.emplace_back(r[c]);
    bool first = true;
    for (size_t k = 0; k < further.size(); ++k) first = first && r[further[k]] == first_further[k];
    if (!first) continue;
    xs.push_back(number(r[cx])), ys.push_back(number(r[cy]));
    g.points.push_back({0, 0, !r[ce].empty()});
    for (size_t c : outputs) g.values.push_back(number(r[c]));
  }
  for (auto [values, all] : {std::pair{&g.x_values, &xs}, std::pair{&g.y_values, &ys}}) {
    *values = *all;
    std::sort(values->begin(), values->end());
    values->erase(std::unique(values->begin(), values->end()), values->end());
  }
  for (size_t i = 0; i < g.points.size(); ++i) g.points[i].ix = indexOf(g.x_values, xs[i]), g.points[i].iy = indexOf(g.y_values, ys[i]);
  return g;
}

std::vector<double> cellEdges(const std::vector<double>& centres, bool log_axis) {
  const size_t n = centres.size();
  if (n == 0) return {};
  const bool log = log_axis && centres.front() > 0.0;
  const auto to = [log](double v) { return log ? std::log(v) : v; };
  const auto from = [log](double v) { return log ? std::exp(v) : v; };
  std::vector<double> edges(n + 1);
  if (n == 1) {
    const double c = centres[0], half = c != 0.0 ? 0.1 * std::abs(c) : 0.5;
    return {log ? c / 1.1 : c - half, log ? c * 1.1 : c + half};
  }
  for (size_t i = 1; i < n; ++i) edges[i] = from(0.5 * (to(centres[i - 1]) + to(centres[i])));
  edges[0] = from(to(centres[0]) - 0.5 * (to(centres[1]) - to(centres[0])));
  edges[n] = from(to(centres[n - 1]) + 0.5 * (to(centres[n - 1]) - to(centres[n - 2])));
  return edges;
}

}  // namespace vmc
