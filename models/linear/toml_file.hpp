#pragma once
// Reading a TOML file with the error every config reader reports: the file, line and column.

#include <string>

#include <toml++/toml.h>

#include "models/parameter_error.hpp"

namespace vmc {

/// what names the file's role in the message ("config", "sweep spec", "tune spec").
inline toml::table parseTomlFile(const std::string& path, const std::string& what) {
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw ParameterError(what + " " + path, "malformed TOML at line " + std::to_string(where.line) + ", column " +
                                                std::to_string(where.column) + ": " + std::string(e.description()));
  }
}

/// t[key] as a number; throws ParameterError naming where.key otherwise.
inline double tomlNumber(const toml::table& t, const std::string& key, const std::string& where) {
  const std::optional<double> v = t[key].value<double>();
  if (!v) throw ParameterError(where + "." + key, "must be a number");
  return *v;
}

}  // namespace vmc
