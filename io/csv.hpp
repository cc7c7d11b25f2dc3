#pragma once
// CSV tables: every CSV vmc writes (plots' data, histories, traces, sweep rows) is formatted and
// parsed here, and written through the checked writes of checked_write.hpp.

#include <string>
#include <vector>

#include "io/output_directory.hpp"

namespace vmc {

using Row = std::vector<double>;

/// A header line, then one line per row; a value prints with `significant_digits` (general
/// format), a non-finite value as an empty field (gnuplot skips it, a spreadsheet shows a gap).
std::string csvText(const std::vector<std::string>& header, const std::vector<Row>& rows, int significant_digits = 12);

/// Writes csvText(header, rows) as `name` in the output folder; throws IoError.
void writeCsv(const OutputDirectory& out, const std::string& name, const std::vector<std::string>& header,
              const std::vector<Row>& rows);

/// A field quoted where it holds a comma, a quote or a line break (RFC 4180); line breaks become spaces.
std::string csvQuoted(const std::string& field);

/// The fields of one line, quotes removed ("" inside quotes is one quote).
std::vector<std::string> splitCsvLine(const std::string& line);
/// The same into `fields`, reusing its strings' storage: for reading many lines (a sweep's CSV and
/// journals, 10^5-10^6 rows), where a fresh vector of fresh strings per line was most of the reading.
void splitCsvLine(const std::string& line, std::vector<std::string>& fields);

}  // namespace vmc
