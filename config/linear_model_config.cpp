#include "config/linear_model_config.hpp"

#include <algorithm>
#include <cmath>

#include "lti/state_space_to_tf.hpp"
#include "config/toml_reader.hpp"
#include "models/parameter_error.hpp"

namespace vmc {

namespace {

// Coefficients and matrix entries: finite and bounded like the scalars they generalise.
const NumberRange kEntry{-1e24, 1e24, false, false, false, ""};
constexpr size_t kMaxOrder = 20;  // a typed model; beyond this the coefficient form loses digits

/// Coefficients in descending powers of s (MATLAB's and python-control's order), returned ascending;
/// leading zeros are an error (they hide the order the user meant).
Polynomial readCoefficients(const toml::table& t, const std::string& key, const std::string& field) {
  const toml::array* a = t.get(key) ? t.get(key)->as_array() : nullptr;
  if (!t.get(key)) throw ParameterError(field, "is missing (coefficients in descending powers of s, e.g. [1.0, 42.4, 900.0])");
  if (!a || a->empty() || a->size() > kMaxOrder + 1)
    throw ParameterError(field, "must be a non-empty array of at most " + std::to_string(kMaxOrder + 1) +
                                    " numbers (descending powers of s)");
  std::vector<double> ascending(a->size());
  for (size_t i = 0; i < a->size(); ++i)
    ascending[a->size() - 1 - i] = tomlNodeNumber((*a)[i], field + "[" + std::to_string(i + 1) + "]", kEntry);
  if (ascending.back() == 0.0 && ascending.size() > 1)
    throw ParameterError(field, "leading coefficient is 0 (drop it: coefficients are in descending powers of s)");
  return Polynomial(ascending);
}

Eigen::MatrixXd readMatrix(const toml::table& t, const std::string& key, const std::string& field) {
  const toml::node* node = t.get(key);
  if (!node) throw ParameterError(field, "is missing (a matrix as an array of rows, e.g. [[0.0, 1.0], [-4.0, -1.0]])");
  const toml::array* rows = node->as_array();
  if (!rows || rows->empty()) throw ParameterError(field, "must be a non-empty array of rows, e.g. [[0.0, 1.0]]");
  const toml::array* first = (*rows)[0].as_array();
  if (!first || first->empty()) throw ParameterError(field, "row 1 must be a non-empty array of numbers");
  Eigen::MatrixXd m(rows->size(), first->size());
  for (size_t i = 0; i < rows->size(); ++i) {
    const toml::array* row = (*rows)[i].as_array();
    if (!row || row->size() != first->size())
      throw ParameterError(field, "row " + std::to_string(i + 1) + " must have " + std::to_string(first->size()) +
                                      " numbers, as row 1 has");
    for (size_t j = 0; j < row->size(); ++j)
      m(i, j) = tomlNodeNumber((*row)[j], field + " (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")", kEntry);
  }
  return m;
}

std::string dims(const Eigen::MatrixXd& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

/// A, B, C, D that fit together: A n x n, B n x m, C p x n, D p x m.
StateSpace readStateSpace(const toml::table& t, const std::string& field, int inputs, int outputs) {
  StateSpace s{readMatrix(t, "A", field + ".A"), readMatrix(t, "B", field + ".B"), readMatrix(t, "C", field + ".C"),
               readMatrix(t, "D", field + ".D")};
  const Eigen::Index n = s.A.rows();
  if (s.A.cols() != n) throw ParameterError(field + ".A", "is " + dims(s.A) + ": must be square");
  if (n > static_cast<Eigen::Index>(2 * kMaxOrder)) throw ParameterError(field + ".A", "has more than 40 states");
  const auto need = [&field, n](const Eigen::MatrixXd& m, const char* name, Eigen::Index r, Eigen::Index c) {
    if (m.rows() != r || m.cols() != c)
      throw ParameterError(field + "." + name, "is " + dims(m) + " but must be " + std::to_string(r) + "x" + std::to_string(c) +
                                                  " (A is " + std::to_string(n) + "x" + std::to_string(n) + ")");
  };
  need(s.B, "B", n, inputs);
  need(s.C, "C", outputs, n);
  need(s.D, "D", outputs, inputs);
  return s;
}

/// num/den or A/B/C/D, not both.
bool isStateSpace(const toml::table& t, const std::string& field) {
  const bool tf = t.contains("num") || t.contains("den");
  const bool ss = t.contains("A") || t.contains("B") || t.contains("C") || t.contains("D");
  if (tf && ss) throw ParameterError(field, "give either num and den (a transfer function) or A, B, C, D (a state space), not both");
  if (!tf && !ss) throw ParameterError(field, "needs num and den (a transfer function) or A, B, C, D (a state space)");
  return ss;
}

}  // namespace

TransferFunction readSisoModel(const toml::node& node, const std::string& field, Properness properness) {
  const toml::table* t = node.as_table();
  if (!t) throw ParameterError(field, "must be a table: { num = [...], den = [...] } or { A = ..., B = ..., C = ..., D = ... }");
  TomlTableReader(*t, field + ".").allowOnly({"num", "den", "A", "B", "C", "D"});
  TransferFunction tf;
  if (isStateSpace(*t, field)) tf = transferFunctionOf(readStateSpace(*t, field, 1, 1));
  else tf = TransferFunction(readCoefficients(*t, "num", field + ".num"), readCoefficients(*t, "den", field + ".den"));
  if (tf.den().degree() < 0 || tf.den().degree() == 0 && tf.den()[0] == 0.0)
    throw ParameterError(field + ".den", "must not be zero");
  const int excess = tf.num().degree() - tf.den().degree();
  if (excess > properness.max_excess_zeros)
    throw ParameterError(field, "has " + std::to_string(tf.num().degree()) + " zeros and " + std::to_string(tf.den().degree()) +
                                    " poles: it must be " + (properness.max_excess_zeros == 0 ? "proper (deg num <= deg den)"
                                                                                              : "at most one zero more than poles"));
  return tf;
}

namespace {

LinearRobot robotFromTransferFunction(const TransferFunction& r, const std::string& field) {
  if (r.num().degree() != 0 || r.den().degree() != 2)
    throw ParameterError(field, "a robot transfer function must be num0 / (a2 s^2 + a1 s + a0): torque to position of a "
                                "mass, damper and spring (got " + std::to_string(r.num().degree()) + " zeros, " +
                                std::to_string(r.den().degree()) + " poles)");
  const double k = r.num()[0];
  LinearRobot robot;
  robot.mass = Eigen::MatrixXd::Constant(1, 1, r.den()[2] / k);
  robot.damping = Eigen::MatrixXd::Constant(1, 1, r.den()[1] / k);
  robot.stiffness = Eigen::MatrixXd::Constant(1, 1, r.den()[0] / k);
  if (!(robot.mass(0, 0) > 0.0)) throw ParameterError(field, "a2 / num0 is the mass (inertia) and must be > 0");
  return robot;
}

LinearRobot robotFromStateSpace(const toml::table& t, const std::string& field) {
  const Eigen::MatrixXd A = readMatrix(t, "A", field + ".A");
  if (A.rows() % 2 != 0 || A.rows() != A.cols())
    throw ParameterError(field + ".A", "is " + dims(A) + ": a robot of n joints has 2n states [q; q_dot] (square, even size)");
  const int n = static_cast<int>(A.rows() / 2);
  const StateSpace s = readStateSpace(t, field, n, n);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n), Z = Eigen::MatrixXd::Zero(n, n);
  const double tol = 1e-12 * std::max(1.0, A.cwiseAbs().maxCoeff());
  const auto require = [&](bool ok, const char* key, const char* what) {
    if (!ok) throw ParameterError(field + "." + key, std::string("must have the mechanical form with states [q; q_dot]: ") + what);
  };
  require((A.topLeftCorner(n, n) - Z).cwiseAbs().maxCoeff() <= tol && (A.topRightCorner(n, n) - I).cwiseAbs().maxCoeff() <= tol,
          "A", "the top rows must be [0 I]");
  require(s.B.topRows(n).cwiseAbs().maxCoeff() <= tol, "B", "the top n rows must be 0");
  require((s.C.leftCols(n) - I).cwiseAbs().maxCoeff() <= tol && s.C.rightCols(n).cwiseAbs().maxCoeff() <= tol, "C", "C must be [I 0]");
  require(s.D.cwiseAbs().maxCoeff() == 0.0, "D", "D must be 0");
  const Eigen::MatrixXd inv_mass = s.B.bottomRows(n);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(inv_mass);
  require(lu.isInvertible(), "B", "its bottom block M^-1 must be invertible");
  LinearRobot robot;
  robot.mass = lu.inverse();
  robot.stiffness = -robot.mass * A.bottomLeftCorner(n, n);
  robot.damping = -robot.mass * A.bottomRightCorner(n, n);
  robot.mass = 0.5 * (robot.mass + robot.mass.transpose()).eval();
  return robot;
}

}  // namespace

LinearRobot readRobotModel(const toml::table& t, const std::string& prefix) {
  const std::string field = prefix.substr(0, prefix.size() - 1);  // "robot." -> "robot"
  TomlTableReader(t, prefix).allowOnly({"num", "den", "A", "B", "C", "D"});
  if (isStateSpace(t, field)) return robotFromStateSpace(t, field);
  return robotFromTransferFunction(
      TransferFunction(readCoefficients(t, "num", field + ".num"), readCoefficients(t, "den", field + ".den")), field);
}

}  // namespace vmc
