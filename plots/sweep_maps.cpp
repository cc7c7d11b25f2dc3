#include "plots/sweep_maps.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "models/parameter_error.hpp"
#include "plots/plot_writer.hpp"

namespace vmc {

namespace {

double boundaryLevel(const std::string& output) {
  if (output == "small_gain_margin") return 1.0;
  if (output == "passivity_min_eig" || output == "passivity_margin" || output == "passivity_index" || output == "cl_max_re")
    return 0.0;
  if (output == "steps") return 7.5;  // section 9.3's success: at least 8 steps
  return 0.5;  // 0/1 flags
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

}  // namespace

void writeSweepMaps(const OutputDirectory& out, const SweepSpec& spec, const std::string& csv_path) {
  if (spec.parameters.size() < 2 || spec.parameters.front().kind == GridKind::LatinHypercube)
    throw ParameterError("plots", "maps need a grid or list sweep of at least two parameters");
  std::ifstream csv(csv_path);
  std::string line;
  std::getline(csv, line);  // header
  const size_t np = spec.parameters.size();
  std::vector<std::vector<std::string>> rows;
  while (std::getline(csv, line)) rows.push_back(splitCsv(line));
  std::vector<Figure> figures;
  for (size_t k = 0; k < spec.outputs.size(); ++k) {
    const std::string& name = spec.outputs[k];
    std::ostringstream data;
    std::string previous_x;
    for (const auto& r : rows) {
      if (np > 2 && r.size() > 3) {  // a map shows the first slice of any further parameters
        bool first_slice = true;
        for (size_t d = 2; d < np; ++d) first_slice = first_slice && r[1 + d] == rows.front()[1 + d];
        if (!first_slice) continue;
      }
      if (!previous_x.empty() && r[1] != previous_x) data << "\n";  // pm3d needs a blank line per scan
      previous_x = r[1];
      const std::string& z = r[1 + np + k];
      data << r[1] << "," << r[2] << "," << (z.empty() || z == "inf" ? "NaN" : z) << "\n";
    }
    const std::string file = "map_" + name + ".csv";
    std::ofstream(out.file(file)) << "# " << spec.parameters[0].name << "," << spec.parameters[1].name << "," << name
                                  << "\n" << data.str();
    std::ostringstream g;
    const bool log_x = spec.parameters[0].kind == GridKind::Log, log_y = spec.parameters[1].kind == GridKind::Log;
    g << "set title '" << name << " over " << spec.parameters[0].name << " and " << spec.parameters[1].name
      << " (line: boundary at " << boundaryLevel(name) << ")'\n"
      << "set xlabel '" << spec.parameters[0].name << "'\nset ylabel '" << spec.parameters[1].name << "'\n"
      << (log_x ? "set logscale x\n" : "") << (log_y ? "set logscale y\n" : "")
      << (name == "small_gain_margin" || name == "d_vm" || name == "d_cl" ? "set logscale cb\n" : "")
      << "set autoscale xfix\nset autoscale yfix\nset view map\nset pm3d at b\nset contour base\nset cntrparam levels discrete " << boundaryLevel(name)
      << "\nunset surface\nset key off\nset datafile missing 'NaN'\n"
      << "splot '" << file << "' using 1:2:3 with pm3d, '' using 1:2:3 with lines lw 3 nosurface\n";
    figures.push_back({"map_" + name, {}, g.str()});
  }
  renderFigures(out, figures);
}

}  // namespace vmc
