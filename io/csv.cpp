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

void splitCsvLine(const std::string& line, std::vector<std::string>& fields) {
  size_t n = 0;
  const auto next = [&]() -> std::string& {
    if (n == fields.size()) fields.emplace_back();
    std::string& f = fields[n++];
    f.clear();
    return f;
  };
  if (line.find('"') == std::string::npos) {  // no quotes (every number field): cut at the commas
    for (size_t start = 0;; ) {
      const size_t comma = line.find(',', start);
      next().assign(line, start, comma == std::string::npos ? std::string::npos : comma - start);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  } else {
    std::string* field = &next();
    bool quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') *field += line[++i];
      else if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) field = &next();
      else *field += c;
    }
  }
  fields.resize(n);
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  splitCsvLine(line, fields);
  return fields;
}

}  // namespace vmc
