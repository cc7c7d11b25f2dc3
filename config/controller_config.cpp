#include "config/controller_config.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "config/toml_reader.hpp"

namespace vmc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const NumberRange kGain{0.0, 1e9, false, false, false, ""};
const NumberRange kAny{-1e9, 1e9, false, false, false, ""};
const NumberRange kTime{0.0, 1e6, false, false, false, "s"};

std::string lineOf(const toml::node& node) {
  const auto line = node.source().begin.line;
  return line > 0 ? " (line " + std::to_string(line) + ")" : "";
}

/// The reader of table `key` ([key]) or an empty table when absent, prefixed "key (line N) ".
struct SubTable {
  const toml::table* table = nullptr;
  std::string prefix;
};
SubTable subTable(const TomlTableReader& top, const std::string& key) {
  SubTable s;
  s.table = top.optionalTable(key);
  s.prefix = "[" + key + "]" + (s.table ? lineOf(*s.table) : "") + " ";
  static const toml::table kEmpty;
  if (!s.table) s.table = &kEmpty;
  return s;
}

std::vector<double> numbers(const TomlTableReader& r, const std::string& key, const NumberRange& range) {
  std::vector<double> out;
  if (const toml::array* a = r.optionalArray(key))
    for (size_t i = 0; i < a->size(); ++i) out.push_back(tomlNodeNumber(*a->get(i), r.field(key) + "[" + std::to_string(i) + "]", range));
  return out;
}

std::vector<std::string> strings(const TomlTableReader& r, const std::string& key) {
  std::vector<std::string> out;
  if (!r.has(key)) return out;
  if (const auto* single = r.table().get(key)->as_string()) return {single->get()};
  if (const toml::array* a = r.optionalArray(key))
    for (size_t i = 0; i < a->size(); ++i) out.push_back(tomlNodeString(*a->get(i), r.field(key) + "[" + std::to_string(i) + "]"));
  return out;
}

bool boolean(const TomlTableReader& r, const std::string& key, bool fallback) {
  const toml::node* node = r.table().get(key);
  if (!node) return fallback;
  if (!node->as_boolean()) throw ParameterError(r.field(key), "must be true or false");
  return node->as_boolean()->get();
}

/// Per-axis numbers: one number for every axis, or an array of one per axis.
std::vector<double> perAxis(const TomlTableReader& r, const std::string& key, size_t n, const NumberRange& range, bool required) {
  if (!r.has(key)) {
    if (required) throw ParameterError(r.field(key), "is missing (a number, or one per axis)");
    return std::vector<double>(n, 0.0);
  }
  if (!r.table().get(key)->as_array()) return std::vector<double>(n, r.number(key, range));
  std::vector<double> v = numbers(r, key, range);
  if (v.size() != n)
    throw ParameterError(r.field(key), "has " + std::to_string(v.size()) + " values for " + std::to_string(n) + " axes");
  return v;
}

/// A component's or state's name becomes trace columns and quantities: a plain identifier.
std::string identifier(const TomlTableReader& r, const std::string& key) {
  const std::string name = r.string(key);
  const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char ch) {
    return std::isalnum(ch) || ch == '_' || ch == '-';
  });
  if (!plain) throw ParameterError(r.field(key), "'" + name + "'", "must be letters, digits, _ or - (it names trace columns)");
  return name;
}

VirtualAxis parseAxis(const toml::node& node, const std::string& field) {
  static const std::vector<std::string> names = {"x", "y", "z", "roll", "pitch", "yaw"};
  const std::string s = tomlNodeString(node, field, names);
  return static_cast<VirtualAxis>(std::find(names.begin(), names.end(), s) - names.begin());
}

std::vector<VirtualAxis> axes(const TomlTableReader& r, const std::string& key) {
  std::vector<VirtualAxis> out;
  if (const toml::array* a = r.optionalArray(key))
    for (size_t i = 0; i < a->size(); ++i) {
      out.push_back(parseAxis(*a->get(i), r.field(key) + "[" + std::to_string(i) + "]"));
      if (std::count(out.begin(), out.end(), out.back()) > 1) throw ParameterError(r.field(key), "lists '" + axisName(out.back()) + "' twice");
    }
  return out;
}

TimeFunction timeFunction(const toml::node& node, const std::string& field) {
  if (!node.as_table()) return TimeFunction::constant(tomlNodeNumber(node, field, kAny));
  const TomlTableReader r(*node.as_table(), field + ".");
  TimeFunction f;
  const std::string type = r.string("type", {"constant", "ramp", "sinusoid", "piecewise_linear"});
  if (type == "constant") {
    r.allowOnly({"type", "value"});
    f.value = r.number("value", kAny);
  } else if (type == "ramp") {
    r.allowOnly({"type", "from", "to", "t0", "t1"});
    f.kind = TimeFunction::Kind::kRamp;
    f.from = r.number("from", kAny);
    f.to = r.number("to", kAny);
    f.t0_s = r.number("t0", kTime);
    f.t1_s = r.number("t1", kTime);
    if (!(f.t1_s > f.t0_s)) throw ParameterError(r.field("t1"), f.t1_s, "must be after t0 (s)");
  } else if (type == "sinusoid") {
    r.allowOnly({"type", "mean", "amplitude", "period", "phase"});
    f.kind = TimeFunction::Kind::kSinusoid;
    f.mean = r.number("mean", kAny);
    f.amplitude = r.number("amplitude", kAny);
    f.period_s = r.number("period", {1e-6, 1e6, false, false, false, "s"});
    f.phase_rad = r.optionalNumber("phase", {-1e3, 1e3, false, false, false, "rad"}).value_or(0.0);
  } else {
    r.allowOnly({"type", "times", "values"});
    f.kind = TimeFunction::Kind::kPiecewiseLinear;
    f.times_s = numbers(r, "times", kTime);
    f.values = numbers(r, "values", kAny);
    if (f.times_s.empty()) throw ParameterError(r.field("times"), "needs at least one time (s)");
    if (f.values.size() != f.times_s.size())
      throw ParameterError(r.field("values"), "has " + std::to_string(f.values.size()) + " values for " + std::to_string(f.times_s.size()) + " times");
    for (size_t i = 1; i < f.times_s.size(); ++i)
      if (!(f.times_s[i] > f.times_s[i - 1])) throw ParameterError(r.field("times"), "must increase strictly (s)");
  }
  return f;
}

JointActuatorSpec actuator(const toml::table& t, size_t index) {
  const std::string at = "[[actuator]] " + std::to_string(index + 1) + lineOf(t) + ": ";
  TomlTableReader r(t, at);
  r.allowOnly({"joint", "type", "torque_limit", "velocity_limit", "ks", "wn", "zn", "mm", "bw"});
  JointActuatorSpec a;
  a.joint = r.string("joint");
  a.kind = parseActuatorKind(r.field("type"), r.optionalString("type").value_or("ideal"));
  const NumberRange limit{0.0, 1e9, true, false, true, ""};
  a.torque_limit_n_m = r.optionalNumber("torque_limit", limit).value_or(kInf);
  a.velocity_limit_rad_s = r.optionalNumber("velocity_limit", limit).value_or(kInf);
  const NumberRange positive{0.0, 1e9, true, false, false, ""};
  a.sea_spring_n_m_per_rad = r.optionalNumber("ks", positive).value_or(a.sea_spring_n_m_per_rad);
  a.sea_natural_frequency_rad_s = r.optionalNumber("wn", positive).value_or(a.sea_natural_frequency_rad_s);
  a.sea_damping_ratio = r.optionalNumber("zn", positive).value_or(a.sea_damping_ratio);
  a.sea_motor_inertia_kg_m2 = r.optionalNumber("mm", positive).value_or(a.sea_motor_inertia_kg_m2);
  a.bandwidth_rad_s = r.optionalNumber("bw", positive).value_or(a.bandwidth_rad_s);
  for (const char* key : {"ks", "wn", "zn", "mm"})
    if (r.has(key) && a.kind != ActuatorKind::kSea) throw ParameterError(r.field(key), "applies to type = \"sea\" only");
  if (r.has("bw") && a.kind != ActuatorKind::kBandlimited) throw ParameterError(r.field("bw"), "applies to type = \"bandlimited\" only");
  try {
    validate(a);
  } catch (const ParameterError& e) {
    throw ParameterError(at + "type", e.what());
  }
  return a;
}

ComponentDescription component(const toml::table& t, size_t index) {
  ComponentDescription c;
  const TomlTableReader named(t, "[[component]] " + std::to_string(index + 1) + lineOf(t) + ": ");
  c.name = identifier(named, "name");
  c.where = "[[component]] '" + c.name + "'" + lineOf(t) + ": ";
  const TomlTableReader r(t, c.where);
  const std::string type = r.string("type", {"spring_damper", "polynomial", "constant_force", "virtual_mass"});
  std::vector<std::string> keys = {"name", "type", "from", "to", "axes", "frame", "free_axes", "equal_torques"};
  c.from = strings(r, "from");
  if (c.from.empty()) throw ParameterError(r.field("from"), "is missing (a frame: body, site or \"world\"; or an array of them)");
  c.to = r.string("to");
  c.axes = axes(r, "axes");
  c.in_reaction_frame = r.optionalString("frame", {"world", "from"}).value_or("world") == "from";
  if (c.in_reaction_frame && (c.from.size() != 1 || c.from[0] == "world"))
    throw ParameterError(r.field("frame"), "= \"from\" needs one reaction frame (a body or site) in from");
  if (c.axes.empty()) throw ParameterError(r.field("axes"), "is missing (some of x, y, z, roll, pitch, yaw)");
  const size_t n = c.axes.size();
  c.free_axes = axes(r, "free_axes");
  if (const toml::array* pairs = r.optionalArray("equal_torques"))
    for (size_t i = 0; i < pairs->size(); ++i) {
      const std::string f = r.field("equal_torques") + "[" + std::to_string(i) + "]";
      const toml::array* pair = pairs->get(i)->as_array();
      if (!pair || pair->size() != 2) throw ParameterError(f, "must be a pair of joint names, e.g. [\"left_hip\", \"right_hip\"]");
      c.equal_torques.push_back({tomlNodeString(*pair->get(0), f), tomlNodeString(*pair->get(1), f)});
    }
  auto setPoint = [&] {
    if (!r.has("set_point")) return std::vector<TimeFunction>(n, TimeFunction::constant(0.0));
    const toml::node& node = *t.get("set_point");
    if (!node.as_array()) return std::vector<TimeFunction>(n, timeFunction(node, r.field("set_point")));
    const toml::array& a = *node.as_array();
    if (a.size() != n) throw ParameterError(r.field("set_point"), "has " + std::to_string(a.size()) + " entries for " + std::to_string(n) + " axes");
    std::vector<TimeFunction> out;
    for (size_t i = 0; i < n; ++i) out.push_back(timeFunction(*a.get(i), r.field("set_point") + "[" + std::to_string(i) + "]"));
    return out;
  };
  if (type == "spring_damper") {
    keys.insert(keys.end(), {"stiffness", "damping", "set_point", "damper_follows_set_point"});
    r.allowOnly(keys);
    c.kind = ComponentDescription::Kind::kSpringDamper;
    c.stiffness = perAxis(r, "stiffness", n, kGain, false);
    c.damping = perAxis(r, "damping", n, kGain, false);
    c.set_point = setPoint();
    c.damper_follows_set_point = boolean(r, "damper_follows_set_point", true);
  } else if (type == "polynomial") {
    keys.insert(keys.end(), {"spring", "damper", "set_point", "damper_follows_set_point"});
    r.allowOnly(keys);
    c.kind = ComponentDescription::Kind::kPolynomialSpringDamper;
    c.spring_coefficients = numbers(r, "spring", kGain);
    c.damping_coefficients = numbers(r, "damper", kGain);
    for (const char* key : {"spring", "damper"}) {
      const std::vector<double>& k = std::string(key) == "spring" ? c.spring_coefficients : c.damping_coefficients;
      for (size_t p = 1; p < k.size(); p += 2)
        if (k[p] != 0.0) throw ParameterError(r.field(key) + "[" + std::to_string(p) + "]", k[p], "must be 0: the coefficient of an even power (odd powers keep the component passive)");
    }
    c.set_point = setPoint();
    c.damper_follows_set_point = boolean(r, "damper_follows_set_point", true);
  } else if (type == "virtual_mass") {
    keys.insert(keys.end(), {"mass", "stiffness", "damping"});
    r.allowOnly(keys);
    c.kind = ComponentDescription::Kind::kVirtualMass;
    c.mass_kg = r.number("mass", {0.0, 1e6, true, false, false, "kg"});
    c.stiffness = {r.number("stiffness", kGain)};
    c.damping = {r.optionalNumber("damping", kGain).value_or(0.0)};
  } else {
    keys.push_back("force");
    r.allowOnly(keys);
    c.kind = ComponentDescription::Kind::kConstantForce;
    c.force = perAxis(r, "force", n, kAny, true);
  }
  return c;
}

StateDescription state(const toml::table& t, size_t index) {
  StateDescription s;
  s.name = identifier(TomlTableReader(t, "[[state]] " + std::to_string(index + 1) + lineOf(t) + ": "), "name");
  s.where = "[[state]] '" + s.name + "'" + lineOf(t) + ": ";
  const TomlTableReader r(t, s.where);
  r.allowOnly({"name", "components", "zero_torque", "hold_torque"});
  s.components = strings(r, "components");
  s.zero_torque = strings(r, "zero_torque");
  s.hold_torque = strings(r, "hold_torque");
  for (const std::string& j : s.zero_torque)
    if (std::count(s.hold_torque.begin(), s.hold_torque.end(), j)) throw ParameterError(r.field("hold_torque"), "'" + j + "' is zeroed as well");
  return s;
}

TransitionDescription transition(const toml::table& t, size_t index) {
  TransitionDescription d;
  d.where = "[[transition]] " + std::to_string(index + 1) + lineOf(t) + ": ";
  const TomlTableReader r(t, d.where);
  r.allowOnly({"from", "to", "contact", "no_contact", "after", "quantity", "above", "below"});
  d.from = r.string("from");
  d.to = r.string("to");
  d.contact = strings(r, "contact");
  d.no_contact = strings(r, "no_contact");
  d.after_s = r.optionalNumber("after", kTime).value_or(0.0);
  d.quantity = r.optionalString("quantity").value_or("");
  d.above = r.optionalNumber("above", kAny).value_or(-kInf);
  d.below = r.optionalNumber("below", kAny).value_or(kInf);
  if (d.quantity.empty() && (r.has("above") || r.has("below"))) throw ParameterError(r.field("quantity"), "is missing (above / below need a quantity)");
  if (!d.quantity.empty() && !r.has("above") && !r.has("below")) throw ParameterError(r.field("quantity"), "needs above or below (a threshold)");
  if (d.contact.empty() && d.no_contact.empty() && !r.has("after") && d.quantity.empty())
    throw ParameterError(d.where + "to", "the transition has no condition (contact, no_contact, after, quantity)");
  return d;
}

CriterionDescription criterion(const toml::table& t, size_t index) {
  CriterionDescription c;
  c.where = "[[criterion]] " + std::to_string(index + 1) + lineOf(t) + ": ";
  const TomlTableReader r(t, c.where);
  r.allowOnly({"name", "column", "statistic", "from", "to", "min", "max"});
  c.column = r.string("column");
  c.statistic = r.string("statistic", {"max", "min", "mean", "max_abs", "rms", "final", "range"});
  c.name = r.optionalString("name").value_or(c.statistic + " " + c.column);
  c.from_s = r.optionalNumber("from", kTime).value_or(0.0);
  c.to_s = r.optionalNumber("to", {0.0, 1e6, false, false, true, "s"}).value_or(kInf);
  const NumberRange bound{-1e300, 1e300, false, false, false, ""};
  c.min = r.optionalNumber("min", bound).value_or(-kInf);
  c.max = r.optionalNumber("max", bound).value_or(kInf);
  if (!r.has("min") && !r.has("max")) throw ParameterError(r.field("max"), "is missing (a criterion needs min, max or both)");
  if (c.min > c.max) throw ParameterError(r.field("min"), c.min, "must not exceed max");
  if (!(c.to_s > c.from_s)) throw ParameterError(r.field("to"), c.to_s, "must be after from (s)");
  return c;
}

void readSimulation(const TomlTableReader& top, RunDescription& run) {
  const SubTable s = subTable(top, "simulation");
  const TomlTableReader r(*s.table, s.prefix);
  run.where = s.prefix;
  r.allowOnly({"duration", "keyframe", "initial_qpos", "initial_qvel", "rtol", "atol", "trace_points"});
  run.duration_s = r.optionalNumber("duration", {0.0, 86400.0, true, false, false, "s"}).value_or(run.duration_s);
  run.keyframe = r.optionalString("keyframe").value_or("");
  run.initial_qpos = numbers(r, "initial_qpos", kAny);
  run.initial_qvel = numbers(r, "initial_qvel", kAny);
  if (!run.keyframe.empty() && r.has("initial_qpos")) throw ParameterError(r.field("keyframe"), "and initial_qpos are exclusive");
  run.relative_tolerance = r.optionalNumber("rtol", {1e-14, 0.1, false, false, false, ""}).value_or(0.0);
  run.absolute_tolerance = r.optionalNumber("atol", {1e-300, 1.0, false, false, false, ""}).value_or(0.0);
  run.trace_points = strings(r, "trace_points");
}

void readContact(const TomlTableReader& top, ContactParameters& c) {
  const SubTable s = subTable(top, "contact");
  const TomlTableReader r(*s.table, s.prefix);
  r.allowOnly({"stiffness", "restitution", "reference_mass", "friction", "slip_velocity"});
  c.stiffness_n_per_m = r.optionalNumber("stiffness", {0.0, 1e9, true, false, false, "N/m"}).value_or(c.stiffness_n_per_m);
  c.restitution = r.optionalNumber("restitution", {0.0, 1.0, true, false, false, ""}).value_or(c.restitution);
  c.reference_mass_kg = r.optionalNumber("reference_mass", {0.0, 1e6, true, false, false, "kg"}).value_or(c.reference_mass_kg);
  c.friction_coefficient = r.optionalNumber("friction", {0.0, 100.0, false, false, false, ""}).value_or(c.friction_coefficient);
  c.slip_velocity_m_s = r.optionalNumber("slip_velocity", {0.0, 10.0, true, false, false, "m/s"}).value_or(c.slip_velocity_m_s);
}

void readSensors(const TomlTableReader& top, ControllerDescription& c) {
  const SubTable s = subTable(top, "sensors");
  const TomlTableReader r(*s.table, s.prefix);
  r.allowOnly({"encoders", "pitch_joint", "imu_body", "contact_sites", "contact_threshold"});
  c.encoders = strings(r, "encoders");
  c.pitch_joint = r.optionalString("pitch_joint").value_or("");
  c.imu_body = r.optionalString("imu_body").value_or("");
  c.contact_sites = strings(r, "contact_sites");
  c.contact_threshold_n = r.optionalNumber("contact_threshold", {0.0, 1e9, false, false, false, "N"}).value_or(c.contact_threshold_n);
}

}  // namespace

SimulationDescription readControllerTable(const toml::table& table) {
  const TomlTableReader top(table, "");
  top.allowOnly({"simulation", "contact", "sensors", "actuator", "component", "state", "transition", "criterion"});
  SimulationDescription d;
  readSimulation(top, d.run);
  readContact(top, d.run.contact);
  readSensors(top, d.controller);
  const auto actuators = top.tableArray("actuator");
  if (actuators.empty()) throw ParameterError("[[actuator]]", "is missing (one table per driven joint: joint, type, torque_limit ...)");
  for (size_t i = 0; i < actuators.size(); ++i) d.controller.actuators.push_back(actuator(*actuators[i], i));
  const auto components = top.tableArray("component");
  for (size_t i = 0; i < components.size(); ++i) d.controller.components.push_back(component(*components[i], i));
  const auto states = top.tableArray("state");
  for (size_t i = 0; i < states.size(); ++i) d.controller.states.push_back(state(*states[i], i));
  const auto transitions = top.tableArray("transition");
  if (!transitions.empty() && states.empty()) throw ParameterError("[[transition]]", "needs [[state]] tables to go between");
  for (size_t i = 0; i < transitions.size(); ++i) d.controller.transitions.push_back(transition(*transitions[i], i));
  const auto criteria = top.tableArray("criterion");
  for (size_t i = 0; i < criteria.size(); ++i) d.run.criteria.push_back(criterion(*criteria[i], i));
  return d;
}

SimulationDescription readControllerFile(const std::string& path) {
  return readControllerTable(parseTomlFile(path, "controller"));
}

}  // namespace vmc
