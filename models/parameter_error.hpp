#pragma once
// One exception type for every invalid user-facing parameter, so that the command line can
// print a one-line message that names the field, its value and the rule it broke.

#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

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

/// Throws ParameterError unless value > 0 (NaN fails too).
inline void requirePositive(const std::string& field, double value, const std::string& unit) {
  if (!(value > 0.0) || value == std::numeric_limits<double>::infinity())
    throw ParameterError(field, value, "must be a finite number > 0 (" + unit + ")");
}
/// Throws ParameterError unless value >= 0.
inline void requireNonNegative(const std::string& field, double value, const std::string& unit) {
  if (!(value >= 0.0) || value == std::numeric_limits<double>::infinity())
    throw ParameterError(field, value, "must be a finite number >= 0 (" + unit + ")");
}

}  // namespace vmc
