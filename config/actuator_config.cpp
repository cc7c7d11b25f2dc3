#include "config/actuator_config.hpp"

#include <algorithm>
#include <cmath>

#include "config/linear_model_config.hpp"
#include "config/toml_reader.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace {
// 1 + K_p derived for sea-physical keeps at least 8 significant digits (see buildActuator).
constexpr double kMinOnePlusKp = 1e-8;
// The highest corner frequency a parameter combination may put in the problem (see buildActuator).
constexpr double kMaxCornerRadS = 1e12;
}  // namespace

const std::vector<std::string>& actuatorTypes() {
  static const std::vector<std::string> types = {"sea", "sea-physical", "ideal", "bandlimited", "tf"};
  return types;
}

const std::vector<std::string>& actuatorParameterKeys() {
  static const std::vector<std::string> keys = {"ks", "wn", "zn", "mm", "bs", "kp", "kd", "bw"};
  return keys;
}

ActuatorSpec readActuatorTable(const toml::table& table, const std::string& prefix,
                               const std::function<void(const std::string&, double, const std::string&)>& check) {
  TomlTableReader t(table, prefix);
  std::vector<std::string> keys = {"type", "G", "Z"};
  for (const std::string& k : actuatorParameterKeys()) keys.push_back(k);
  t.allowOnly(keys);
  ActuatorSpec spec;
  spec.prefix = prefix;
  spec.type = t.optionalString("type", actuatorTypes()).value_or("");
  for (const std::string& k : actuatorParameterKeys())
    if (const toml::node* node = table.get(k)) {
      const double v = tomlNodeNumber(*node, t.field(k), NumberRange{-1e300, 1e300, false, false, true, ""});
      check(k, v, t.field(k));
      spec.values[k] = v;
    }
  const bool own = spec.type == "tf";
  if (!own && (table.contains("G") || table.contains("Z")))
    throw ParameterError(t.field(table.contains("G") ? "G" : "Z"), "is only read with type = \"tf\" (got type = \"" +
                                                                       (spec.type.empty() ? std::string("the config's actuator") : spec.type) + "\")");
  if (own) {
    if (!table.get("G")) throw ParameterError(t.field("G"), "is missing (type = \"tf\" needs G and Z)");
    if (!table.get("Z")) throw ParameterError(t.field("Z"), "is missing (type = \"tf\" needs G and Z; Z = { num = [0.0], den = [1.0] } for none)");
    spec.G = readSisoModel(*table.get("G"), t.field("G"), Properness{0});
    spec.Z = readSisoModel(*table.get("Z"), t.field("Z"), Properness{1});
    if (!spec.values.empty())
      throw ParameterError(t.field(spec.values.begin()->first), "is not used by type = \"tf\" (G and Z say it all)");
  }
  return spec;
}

ActuatorModel buildActuator(const ActuatorSpec& spec, const std::string& fallback_type,
                            const std::map<std::string, double>& fallback) {
  const std::string type = spec.type.empty() ? fallback_type : spec.type;
  const std::string& pre = spec.prefix;
  const auto value = [&](const std::string& k) {
    const auto own = spec.values.find(k);
    return own != spec.values.end() ? own->second : fallback.at(k);
  };
  if (type == "tf") {
    if (!spec.G || !spec.Z) throw ParameterError(pre + "type", "\"tf\" needs G and Z in an [[actuator]] table");
    return {"tf", *spec.G, *spec.Z};
  }
  if (type == "ideal") return idealTorqueSource();
  if (type == "bandlimited") return bandlimitedTorqueSource(value("bw"));
  const double ks = value("ks"), wn = value("wn"), zn = value("zn"), mm = value("mm"), bs = value("bs");
  const double kp = value("kp"), kd = value("kd");
  if (type == "sea") return seaNormalized(ks, wn, zn);
  // Derived K_p (eq 6.2: w_n^2 = k_s (1 + K_p) / M_m) is stored as K_p and used as 1 + K_p, so
  // 1 + K_p = M_m w_n^2 / k_s must stay well above round-off of 1: at 9e-19 (M_m = 1e-9 kg on
  // k_s = 1e12 N/m) it came back as K_p = -1 exactly, an invalid compensator the user never gave.
  if (std::isnan(kp)) {
    const double one_plus_kp = mm * wn * wn / ks;
    if (!(one_plus_kp >= kMinOnePlusKp))
      throw ParameterError(pre + "mm, wn, ks", formatNumber(mm) + ", " + formatNumber(wn) + ", " + formatNumber(ks),
                           "the derived 1 + K_p = mm wn^2 / ks = " + formatNumber(one_plus_kp) + " must be >= " +
                               formatNumber(kMinOnePlusKp) + " (or give kp)");
  }
  // B_s > 0 makes K(s) = k_s + B_s s, and Z improper, with its corner at w = k_s / B_s: a B_s of
  // 1e-300 put a root near 1e301 rad/s, where the frequency search overflows. Keep the corner
  // inside the analysed band (<= 1e12 rad/s, the wenv limit), or B_s = 0 exactly.
  if (bs > 0.0 && !(ks / bs <= kMaxCornerRadS))
    throw ParameterError(pre + "bs", formatNumber(bs),
                         "with ks = " + formatNumber(ks) + " the spring's corner ks / bs = " + formatNumber(ks / bs) +
                             " rad/s must be <= " + formatNumber(kMaxCornerRadS) + " (bs >= ks * 1e-12, or bs = 0)");
  SeaPhysicalParameters p = seaPhysicalFromNormalized(ks, wn, zn, mm);
  p.spring_damping_n_s_per_m = bs;
  if (!std::isnan(kp)) p.compensator_kp = kp;
  if (!std::isnan(kd)) p.compensator_kd_s = kd;
  // Likewise the compensator 1 + K_c(s) = (1 + K_p) + K_d s has its zero at (1 + K_p) / K_d: a
  // K_d of 1e-300 put it at 5e300 rad/s. Derived K_p and K_d keep it at w_n / (2 zeta_n) <= 5e11;
  // a given K_p with a derived K_d may not.
  const double one_plus_kp = 1.0 + p.compensator_kp;
  if (p.compensator_kd_s > 0.0 && !(one_plus_kp / p.compensator_kd_s <= kMaxCornerRadS))
    throw ParameterError(pre + (std::isnan(kd) ? "kd (derived: 2 zn wn mm / ks)" : "kd"), formatNumber(p.compensator_kd_s),
                         "the compensator's corner (1 + kp) / kd = " + formatNumber(one_plus_kp / p.compensator_kd_s) +
                             " rad/s must be <= " + formatNumber(kMaxCornerRadS) + " (or kd = 0)");
  return seaPhysical(p);
}

}  // namespace vmc
