#pragma once
// JSON has no infinity or NaN: such values are written as null.

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "lti/polynomial.hpp"

namespace vmc {

inline nlohmann::json jsonNumber(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

/// [[re, im], ...]
inline nlohmann::json jsonComplexList(const std::vector<Complex>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const Complex& v : values) out.push_back({jsonNumber(v.real()), jsonNumber(v.imag())});
  return out;
}

}  // namespace vmc
