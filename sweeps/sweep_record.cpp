#include "sweeps/sweep_record.hpp"

#include <charconv>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "vmc_version.hpp"

namespace vmc {

namespace {

const char* gridName(GridKind kind) {
  switch (kind) {
    case GridKind::Linear: return "linear";
    case GridKind::Log: return "log";
    case GridKind::List: return "list";
    case GridKind::LatinHypercube: return "lhs";
  }
  return "?";
}

std::string joined(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& item : items) s += (s.empty() ? "" : ", ") + item;
  return s;
}

}  // namespace

std::string exactNumber(double x) {
  if (std::isnan(x)) return "";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  // What printf's "%.17g" prints (C++17 to_chars with a precision is specified as printf), about
  // 3x faster: formatting the rows was an eighth of an analysis sweep's CPU.
  char buf[40];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  return std::string(buf, r.ptr);
}

SweepRecord sweepRecord(const SweepSpec& spec) {
  SweepRecord r = {{"vmc version", kVersion}};
  const std::vector<std::string> names = spec.parameterNames();
  const std::set<std::string> swept(names.begin(), names.end());
  for (const auto& [key, value] : spec.job->record()) {
    // A swept parameter's base value is overwritten at every point: it does not change a row.
    if (key.rfind("base.", 0) == 0 && swept.count(key.substr(5))) continue;
    r.emplace_back(key, value);
  }
  r.emplace_back("parameters", joined(names));
  bool lhs = false;
  for (const SweepParameter& p : spec.parameters) {
    const std::string at = "parameter " + p.name;
    r.emplace_back(at + " grid", gridName(p.kind));
    if (p.kind == GridKind::List) {
      std::vector<std::string> values;
      for (double v : p.values) values.push_back(exactNumber(v));
      r.emplace_back(at + " values", joined(values));
      continue;
    }
    r.emplace_back(at + " range", exactNumber(p.from) + " .. " + exactNumber(p.to));
    if (p.kind == GridKind::LatinHypercube) lhs = true;
    else r.emplace_back(at + " count", std::to_string(p.count));
  }
  if (lhs) {
    r.emplace_back("samples", std::to_string(spec.samples));
    r.emplace_back("seed", std::to_string(spec.seed));
  }
  r.emplace_back("outputs", joined(spec.outputs));
  r.emplace_back("points", std::to_string(spec.points().size()));
  return r;
}

std::string recordText(const SweepRecord& record) {
  std::string text;
  for (const auto& [key, value] : record) text += key + " = " + value + "\n";
  return text;
}

SweepRecord parseRecord(const std::string& text) {
  SweepRecord r;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    const size_t eq = line.find(" = ");
    if (eq == std::string::npos) r.emplace_back(line, "");
    else r.emplace_back(line.substr(0, eq), line.substr(eq + 3));
  }
  return r;
}

std::string recordHash(const SweepRecord& record) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bit
  for (const unsigned char c : recordText(record)) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string recordChanges(const SweepRecord& was, const SweepRecord& now) {
  const std::map<std::string, std::string> before(was.begin(), was.end()), after(now.begin(), now.end());
  std::vector<std::string> changes;
  for (const auto& [key, value] : now) {
    const auto old = before.find(key);
    if (old == before.end()) changes.push_back(key + " (new: " + value + ")");
    else if (old->second != value) changes.push_back(key + " (was " + old->second + ", now " + value + ")");
  }
  for (const auto& [key, value] : was)
    if (!after.count(key)) changes.push_back(key + " (was " + value + ", now gone)");
  std::string text;
  for (size_t i = 0; i < changes.size() && i < 3; ++i) text += (i ? ", " : "") + changes[i];
  if (changes.size() > 3) text += " and " + std::to_string(changes.size() - 3) + " more";
  return text;
}

}  // namespace vmc
