#include "io/csv.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace vmc {

std::string csvText(const std::vector<std::string>& header, const std::vector<Row>& rows, int significant_digits) {
  std::ostringstream f;
  for (size_t i = 0; i < header.size(); ++i) f << (i ? "," : "") << header[i];
  f << "\n" << std::setprecision(significant_digits);
  for (const Row& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) f << ",";
      if (std::isfinite(row[i])) f << row[i];
    }
    f << "\n";
  }
  return f.str();
}

void writeCsv(const OutputDirectory& out, const std::string& name, const std::vector<std::string>& header,
              const std::vector<Row>& rows) {
  out.writeFile(name, csvText(header, rows));
}

std::string csvQuoted(const std::string& field) {
  if (field.find_first_of(",\"\n\r") == std::string::npos) return field;
  std::string q = "\"";
  for (char c : field) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
  return q + "\"";
}

void splitCsvFields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  if (line.find('"') == std::string_view::npos) {  // no quotes (every number field): cut at the commas
    for (size_t start = 0;;) {
      const size_t comma = line.find(',', start);
      fields.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) return;
      start = comma + 1;
    }
  }
  bool quoted = false;  // "" inside quotes toggles twice: no special case needed to find the commas
  size_t start = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '"') quoted = !quoted;
    else if (line[i] == ',' && !quoted) fields.push_back(line.substr(start, i - start)), start = i + 1;
  }
  fields.push_back(line.substr(start));
}

std::string csvUnquoted(std::string_view field) {
  std::string text;
  bool quoted = false;
  for (size_t i = 0; i < field.size(); ++i) {
    const char c = field[i];
    if (quoted && c == '"' && i + 1 < field.size() && field[i + 1] == '"') text += field[++i];
    else if (c == '"') quoted = !quoted;
    else text += c;
  }
  return text;
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string_view> views;
  splitCsvFields(line, views);
  std::vector<std::string> fields;
  fields.reserve(views.size());
  for (std::string_view v : views) fields.push_back(csvUnquoted(v));
  return fields;
}

}  // namespace vmc
