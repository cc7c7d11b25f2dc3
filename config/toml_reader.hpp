#pragma once
// Strict reading of configuration: TOML files and tables, and numbers typed on a command line.
//
// Every config and spec reader goes through here, so that every table rejects unknown keys and
// wrong types, every integer is range-checked before it is narrowed (count = 4294967298 is an
// error, not a 2-point sweep), NaN and infinity are refused unless a range says otherwise, and
// every message names the key as the user wrote it ("[[parameter]] 2: count", "mimo.robot_mass",
// "[base] ks", "--wv") with the value and the accepted range, on one line.

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "models/parameter_error.hpp"

namespace vmc {

/// The accepted values of a number: [lo, hi] (either end may be open), optionally +inf as well
/// (a limit that may be "none"). NaN is never accepted.
struct NumberRange {
  double lo = -1e300, hi = 1e300;
  bool lo_open = false, hi_open = false;
  bool allow_infinity = false;
  std::string unit;  ///< for the message: "rad/s", "kg"; may be empty

  bool contains(double v) const;
  /// "in (0, 1e+06] rad/s" or "in [0, 1e+09] N s/m, or inf".
  std::string describe() const;
};

/// The shortest text that reads back as v ("1e+308", "0.7071", "4.9406564584124654e-324").
std::string formatNumber(double v);

/// Throws ParameterError "FIELD = VALUE is invalid: must be a number in RANGE" unless v is in range.
void requireInRange(const std::string& field, double value, const NumberRange& range);

/// A number typed by the user (a flag's value): the whole text must be a number, else
/// ParameterError "FIELD: 'TEXT' is not a number". "nan" and "inf" parse (ranges reject them).
double parseNumber(const std::string& field, const std::string& text);

/// Parses a TOML file; a syntax error names the file, line and column. what names the file's
/// role ("config", "sweep spec", "tune spec").
toml::table parseTomlFile(const std::string& path, const std::string& what);

/// One table of a config or spec, read strictly. The field of key k in messages is prefix + k:
/// "" at a file's top level, "mimo." in a [mimo] table, "[base] " in a spec's base table,
/// "[[parameter]] 2: " in the second parameter of a sweep.
class TomlTableReader {
 public:
  TomlTableReader(const toml::table& table, std::string prefix) : table_(table), prefix_(std::move(prefix)) {}

  std::string field(const std::string& key) const { return prefix_ + key; }
  const std::string& prefix() const { return prefix_; }
  const toml::table& table() const { return table_; }
  bool has(const std::string& key) const { return table_.contains(key); }

  /// Throws ParameterError for the first key that is not listed, naming it and the accepted keys.
  void allowOnly(const std::vector<std::string>& keys) const;

  /// A required number (integer or float in the file) in range; NaN never, inf only if the range says so.
  double number(const std::string& key, const NumberRange& range) const;
  std::optional<double> optionalNumber(const std::string& key, const NumberRange& range) const;
  /// A required integer in [lo, hi]; a float (4.0) is "must be an integer".
  int64_t integer(const std::string& key, int64_t lo, int64_t hi) const;
  std::optional<int64_t> optionalInteger(const std::string& key, int64_t lo, int64_t hi) const;
  /// A required string, one of allowed unless allowed is empty.
  std::string string(const std::string& key, const std::vector<std::string>& allowed = {}) const;
  std::optional<std::string> optionalString(const std::string& key, const std::vector<std::string>& allowed = {}) const;
  /// true or false; anything else (1, "yes") is an error naming the key.
  std::optional<bool> optionalBool(const std::string& key) const;
  /// nullptr if absent; throws if present with another type.
  const toml::array* optionalArray(const std::string& key) const;
  const toml::table* optionalTable(const std::string& key) const;
  /// The tables of an array of tables ([[key]] blocks), in order; empty if absent; throws if
  /// key is not an array of tables.
  std::vector<const toml::table*> tableArray(const std::string& key) const;

 private:
  const toml::table& table_;
  std::string prefix_;
};

/// A TOML node as a number in range, named field in messages.
double tomlNodeNumber(const toml::node& node, const std::string& field, const NumberRange& range);
/// A TOML node as a string, named field in messages.
std::string tomlNodeString(const toml::node& node, const std::string& field, const std::vector<std::string>& allowed = {});

}  // namespace vmc
