#pragma once
// One exception type for every invalid user-facing parameter, so that the command line can
// print a one-line message that names the field, its value and the rule it broke.

#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vmc {

class ParameterError : public std::invalid_argument {
 public:
  ParameterError(const std::string& field, double value, const std::string& rule)
      : std::invalid_argument(format(field, value, rule)), field_(field) {}
  ParameterError(const std::string& field, const std::string& message)
      : std::invalid_argument(field + ": " + message), field_(field) {}
  /// The value as the user wrote it (a flag's text, an integer too large for a double's 6 digits).
  ParameterError(const std::string& field, const std::string& value_text, const std::string& rule)
      : std::invalid_argument(field + " = " + value_text + " is invalid: " + rule), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  static std::string format(const std::string& field, double value, const std::string& rule) {
    std::ostringstream out;
    out << field << " = " << value << " is invalid: " << rule;
    return out.str();
  }
  std::string field_;
};

// The checks take string views: they run on hot paths (an SEA's gains at every right-hand side of a
// simulation, every sweep point's actuator), where building two std::strings per passing check was
// an allocation each; the strings are made only when the check fails.

/// Throws ParameterError unless value > 0 (NaN fails too).
inline void requirePositive(std::string_view field, double value, std::string_view unit) {
  if (!(value > 0.0) || value == std::numeric_limits<double>::infinity())
    throw ParameterError(std::string(field), value, "must be a finite number > 0 (" + std::string(unit) + ")");
}
/// Throws ParameterError unless value >= 0.
inline void requireNonNegative(std::string_view field, double value, std::string_view unit) {
  if (!(value >= 0.0) || value == std::numeric_limits<double>::infinity())
    throw ParameterError(std::string(field), value, "must be a finite number >= 0 (" + std::string(unit) + ")");
}

}  // namespace vmc
