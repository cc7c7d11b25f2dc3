#pragma once
// CSV tables: every CSV vmc writes (plots' data, histories, traces, sweep rows) is formatted and
// parsed here, and written through the checked writes of checked_write.hpp.

#include <string>
#include <string_view>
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

/// The fields of one line as views into it, each as written (a quoted field keeps its quotes:
/// csvUnquoted gives its text); a comma inside quotes does not split. For reading many lines (a
/// sweep's CSV and journals, 10^6 rows and more), where copying every field into a string was
/// most of the reading: on rank 0 after every rank has finished, so the others wait for it.
void splitCsvFields(std::string_view line, std::vector<std::string_view>& fields);

/// A field as splitCsvFields gives it, without its quotes ("" inside quotes is one quote).
std::string csvUnquoted(std::string_view field);

}  // namespace vmc
