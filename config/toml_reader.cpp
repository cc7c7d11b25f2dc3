#include "config/toml_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace vmc {

bool NumberRange::contains(double v) const {
  if (std::isnan(v)) return false;
  if (v == INFINITY && allow_infinity) return true;
  if (!std::isfinite(v)) return false;
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string NumberRange::describe() const {
  std::string s = "in " + std::string(lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
                  (hi_open ? ")" : "]");
  if (!unit.empty()) s += " " + unit;
  if (allow_infinity) s += ", or inf";
  return s;
}

std::string formatNumber(double v) {
  char buf[40];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::isnan(v) || std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

namespace {

std::string quoted(const std::string& text) {
  constexpr size_t kShown = 40;  // a huge string stays a one-line message
  std::string shown = text.size() > kShown ? text.substr(0, kShown) + "..." : text;
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return "'" + shown + "'";
}

}  // namespace

void requireInRange(const std::string& field, double value, const NumberRange& range) {
  if (!range.contains(value))
    throw ParameterError(field, formatNumber(value), "must be a number " + range.describe());
}

double parseNumber(const std::string& field, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  const bool whole = !text.empty() && end == begin + text.size() && !std::isspace(static_cast<unsigned char>(text[0]));
  if (!whole) throw ParameterError(field, quoted(text) + " is not a number");
  // strtod returns +-HUGE_VAL with ERANGE for 1e999: say it overflows rather than pass infinity on.
  if (errno == ERANGE && std::isinf(v)) throw ParameterError(field, quoted(text), "overflows a double");
  return v;
}

toml::table parseTomlFile(const std::string& path, const std::string& what) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    std::string description(e.description());
    std::replace(description.begin(), description.end(), '\n', ' ');
    throw ParameterError(what + " " + path, "malformed TOML at line " + std::to_string(where.line) + ", column " +
                                                std::to_string(where.column) + ": " + description);
  }
}

namespace {

std::string typeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    default: return "a date or time";
  }
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

double tomlNodeNumber(const toml::node& node, const std::string& field, const NumberRange& range) {
  double v = 0.0;
  if (const auto* i = node.as_integer()) v = static_cast<double>(i->get());
  else if (const auto* f = node.as_floating_point()) v = f->get();
  else throw ParameterError(field, "must be a number " + range.describe() + ", got " + typeName(node));
  requireInRange(field, v, range);
  return v;
}

std::string tomlNodeString(const toml::node& node, const std::string& field, const std::vector<std::string>& allowed) {
  const auto* s = node.as_string();
  if (!s) throw ParameterError(field, "must be a string" + (allowed.empty() ? "" : " (" + list(allowed) + ")") +
                                          ", got " + typeName(node));
  const std::string value = s->get();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), value) == allowed.end())
    throw ParameterError(field, quoted(value), "must be one of " + list(allowed));
  return value;
}

void TomlTableReader::allowOnly(const std::vector<std::string>& keys) const {
  for (const auto& [raw, node] : table_) {
    const std::string key(raw.str());
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      throw ParameterError(field(key), "unknown key (accepted: " + list(keys) + ")");
  }
}

std::optional<double> TomlTableReader::optionalNumber(const std::string& key, const NumberRange& range) const {
  const toml::node* node = table_.get(key);
  if (!node) return std::nullopt;
  return tomlNodeNumber(*node, field(key), range);
}

double TomlTableReader::number(const std::string& key, const NumberRange& range) const {
  const std::optional<double> v = optionalNumber(key, range);
  if (!v) throw ParameterError(field(key), "is missing (a number " + range.describe() + ")");
  return *v;
}

std::optional<int64_t> TomlTableReader::optionalInteger(const std::string& key, int64_t lo, int64_t hi) const {
  const toml::node* node = table_.get(key);
  if (!node) return std::nullopt;
  const std::string range = "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const auto* i = node->as_integer();
  if (!i) throw ParameterError(field(key), range + ", got " + typeName(*node));
  if (i->get() < lo || i->get() > hi) throw ParameterError(field(key), std::to_string(i->get()), range);
  return i->get();
}

int64_t TomlTableReader::integer(const std::string& key, int64_t lo, int64_t hi) const {
  const std::optional<int64_t> v = optionalInteger(key, lo, hi);
  if (!v)
    throw ParameterError(field(key), "is missing (an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "])");
  return *v;
}

std::optional<std::string> TomlTableReader::optionalString(const std::string& key,
                                                           const std::vector<std::string>& allowed) const {
  const toml::node* node = table_.get(key);
  if (!node) return std::nullopt;
  return tomlNodeString(*node, field(key), allowed);
}

std::optional<bool> TomlTableReader::optionalBool(const std::string& key) const {
  const toml::node* node = table_.get(key);
  if (!node) return std::nullopt;
  if (const std::optional<bool> b = node->value_exact<bool>()) return *b;
  throw ParameterError(field(key), "must be true or false, got " + typeName(*node));
}

std::string TomlTableReader::string(const std::string& key, const std::vector<std::string>& allowed) const {
  const std::optional<std::string> v = optionalString(key, allowed);
  if (!v) throw ParameterError(field(key), "is missing (a string" + (allowed.empty() ? "" : ": " + list(allowed)) + ")");
  return *v;
}

const toml::array* TomlTableReader::optionalArray(const std::string& key) const {
  const toml::node* node = table_.get(key);
  if (!node) return nullptr;
  if (!node->as_array()) throw ParameterError(field(key), "must be an array, got " + typeName(*node));
  return node->as_array();
}

const toml::table* TomlTableReader::optionalTable(const std::string& key) const {
  const toml::node* node = table_.get(key);
  if (!node) return nullptr;
  if (!node->as_table()) throw ParameterError(field(key), "must be a table, got " + typeName(*node));
  return node->as_table();
}

std::vector<const toml::table*> TomlTableReader::tableArray(const std::string& key) const {
  std::vector<const toml::table*> tables;
  if (const toml::array* array = optionalArray(key))
    for (const toml::node& element : *array) {
      if (!element.as_table()) throw ParameterError(field(key), "every [[" + key + "]] must be a table");
      tables.push_back(element.as_table());
    }
  return tables;
}

}  // namespace vmc
