// The problem description's new forms: kv/bv, per-joint actuators (tables and per-key arrays),
// the user's own G, Z and robot as TF or state space, joint kinds; and the messages that name the key.

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <toml++/toml.h>

#include "analysis/realisability/realisability_report.hpp"
#include "two_joint_fixture.hpp"
#include "config/problem_config.hpp"
#include "models/linear/chapter8.hpp"

namespace vmc {
namespace {

ProblemConfig fromToml(const std::string& text) {
  ProblemConfig c = ProblemConfig::defaults();
  c.mergeTable(toml::parse(text), "");
  return c;
}

/// The ParameterError message of building the config (empty if none).
std::string buildError(const std::string& text) {
  try {
    fromToml(text).build();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

const char* const kTwoJoints = vmc_test::kTwoJointMimo;

TEST(VirtualModelGains, KvBvGiveTheSameProblemAsTheirWvZv) {
  const double kv = 10.0 * 5.0 * 5.0, bv = 2.0 * 0.7071 * 5.0 * 10.0;  // eq 8.3 at the defaults
  const LinearVmcProblem p = fromToml("kv = " + std::to_string(kv) + "\nbv = " + std::to_string(bv)).build();
  EXPECT_NEAR(p.virtual_model.stiffness(0, 0), kv, 1e-12);
  EXPECT_NEAR(p.virtual_model.damping(0, 0), bv, 1e-12);
  const RealisabilityReport a = analyzeRealisability(p, 10.0, HUGE_VAL);
  const RealisabilityReport b = analyzeRealisability(ProblemConfig::defaults().build(), 10.0, HUGE_VAL);
  EXPECT_NEAR(a.small_gain.margin, b.small_gain.margin, 1e-4 * b.small_gain.margin);
}

TEST(VirtualModelGains, KvAloneHasNoDampingAndWvNoLongerMatters) {
  const ProblemConfig c = fromToml("kv = 50.0");
  EXPECT_EQ(c.build().virtual_model.damping(0, 0), 0.0);
  EXPECT_FALSE(c.affectsProblem("wv"));
  EXPECT_TRUE(c.affectsProblem("kv"));
  EXPECT_FALSE(ProblemConfig::defaults().affectsProblem("kv"));
}

TEST(VirtualModelGains, BothFormsAreAnErrorNamingBothKeys) {
  const std::string e = buildError("kv = 50.0\nwv = 3.0");
  EXPECT_NE(e.find("kv"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot be combined with wv"), std::string::npos) << e;
}

TEST(PerJointActuators, PerKeyArraysGiveEachJointItsOwn) {
  const LinearVmcProblem p = fromToml(std::string("ks = [300.0, 50.0]\nactuator = [\"sea\", \"ideal\"]\n") + kTwoJoints).build();
  ASSERT_EQ(p.actuators.size(), 2u);
  EXPECT_EQ(p.actuators[0].name, "sea");
  EXPECT_EQ(p.actuators[1].name, "ideal");
  EXPECT_NEAR(-p.actuators[0].Z.num()[2] / p.actuators[0].Z.den()[2], 300.0, 1e-12);
}

TEST(PerJointActuators, OneTableAppliesToEveryJoint) {
  const LinearVmcProblem p = fromToml(std::string("[[actuator]]\ntype = \"bandlimited\"\nbw = 12.0\n") + kTwoJoints).build();
  ASSERT_EQ(p.actuators.size(), 2u);
  for (const ActuatorModel& a : p.actuators) {
    EXPECT_NEAR(a.G.dcGain(), 1.0, 1e-12);
    EXPECT_EQ(a.name, "bandlimited");
  }
}

TEST(PerJointActuators, WrongCountNamesTheKey) {
  EXPECT_NE(buildError(std::string("ks = [1.0, 2.0, 3.0]\n") + kTwoJoints).find("ks"), std::string::npos);
  const std::string e = buildError(std::string("ks = [1.0, 2.0, 3.0]\n") + kTwoJoints);
  EXPECT_NE(e.find("3"), std::string::npos) << e;
  EXPECT_NE(e.find("2 joints"), std::string::npos) << e;
  EXPECT_NE(buildError("ks = [1.0, -2.0]").find("ks[2]"), std::string::npos);
}

TEST(PerJointActuators, TableValuesAreRangeCheckedWithTheirIndex) {
  const std::string e = buildError(std::string("[[actuator]]\nks = 3.0\n[[actuator]]\nwn = -1.0\n") + kTwoJoints);
  EXPECT_NE(e.find("[[actuator]] 2: wn"), std::string::npos) << e;
}

const char* kChapter8AsTf = R"(
[[actuator]]
type = "tf"
G = { num = [42.426, 900.0], den = [1.0, 42.426, 900.0] }
Z = { A = [[0.0, 1.0], [-900.0, -42.426]], B = [[0.0], [1.0]], C = [[9000.0, 424.26]], D = [[-10.0]] }
[robot]
num = [1.0]
den = [10.0, 0.0, 0.0]
)";

TEST(UserModels, ChapterEightTypedAsTfAndStateSpaceIsChapterEight) {
  // G = (2 zn wn s + wn^2) / den, Z = -ks s^2 / den = -ks + ks (2 zn wn s + wn^2) / den, zn wn = 21.213
  const RealisabilityReport typed = analyzeRealisability(fromToml(kChapter8AsTf).build(), 10.0, HUGE_VAL);
  const RealisabilityReport built = analyzeRealisability(ProblemConfig::defaults().build(), 10.0, HUGE_VAL);
  EXPECT_NEAR(typed.small_gain.margin, built.small_gain.margin, 1e-4 * built.small_gain.margin);
  EXPECT_EQ(typed.passivity.pass, built.passivity.pass);
  EXPECT_EQ(typed.cl_actual_poles.size(), built.cl_actual_poles.size());
}

TEST(UserModels, ImproperGAndNonMechanicalRobotAreRefusedByKey) {
  std::string e = buildError("[[actuator]]\ntype = \"tf\"\nG = { num = [1.0, 0.0], den = [1.0] }\nZ = { num = [0.0], den = [1.0] }");
  EXPECT_NE(e.find("[[actuator]] 1: G"), std::string::npos) << e;
  EXPECT_NE(e.find("proper"), std::string::npos) << e;
  e = buildError("[robot]\nnum = [1.0]\nden = [1.0, 2.0, 3.0, 4.0]");
  EXPECT_NE(e.find("robot"), std::string::npos) << e;
  e = buildError("[[actuator]]\ntype = \"tf\"\nG = { num = [1.0], den = [1.0], A = [[1.0]] }\nZ = { num = [0.0], den = [1.0] }");
  EXPECT_NE(e.find("not both"), std::string::npos) << e;
  e = buildError("[[actuator]]\ntype = \"tf\"\nG = { A = [[-1.0]], B = [[1.0], [2.0]], C = [[1.0]], D = [[0.0]] }\nZ = { num = [0.0], den = [1.0] }");
  EXPECT_NE(e.find("G.B"), std::string::npos) << e;
  e = buildError("[[actuator]]\ntype = \"sea\"\nG = { num = [1.0], den = [1.0] }");
  EXPECT_NE(e.find("[[actuator]] 1: G"), std::string::npos) << e;
}

TEST(UserModels, RobotStateSpaceGivesBackMassDampingStiffness) {
  // M = diag(2, 1), D = [[1, 0.2], [0.2, 0.5]], K = diag(4, 3): A = [0 I; -M^-1 K, -M^-1 D], B = [0; M^-1]
  const ProblemConfig c = fromToml(R"(
[robot]
A = [[0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0], [-2.0, 0.0, -0.5, -0.1], [0.0, -3.0, -0.2, -0.5]]
B = [[0.0, 0.0], [0.0, 0.0], [0.5, 0.0], [0.0, 1.0]]
C = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]
D = [[0.0, 0.0], [0.0, 0.0]]
[mimo]
vm_stiffness = [[50.0, 0.0], [0.0, 20.0]]
vm_damping = [[10.0, 0.0], [0.0, 5.0]]
)");
  const LinearVmcProblem p = c.build();
  Eigen::MatrixXd M(2, 2), D(2, 2), K(2, 2);
  M << 2.0, 0.0, 0.0, 1.0;
  D << 1.0, 0.2, 0.2, 0.5;
  K << 4.0, 0.0, 0.0, 3.0;
  EXPECT_LT((p.robot.mass - M).norm(), 1e-12);
  EXPECT_LT((p.robot.damping - D).norm(), 1e-12);
  EXPECT_LT((p.robot.stiffness - K).norm(), 1e-12);
  const std::string e = buildError("[robot]\nA = [[1.0, 1.0], [0.0, 0.0]]\nB = [[0.0], [1.0]]\nC = [[1.0, 0.0]]\nD = [[0.0]]");
  EXPECT_NE(e.find("robot.A"), std::string::npos) << e;
}

TEST(JointKinds, OnePerJointOrOneForAll) {
  EXPECT_EQ(fromToml(std::string("joint_kind = \"rotary\"\n") + kTwoJoints).build().joint_kinds,
            (std::vector<JointKind>{JointKind::rotary, JointKind::rotary}));
  EXPECT_EQ(fromToml(std::string("joint_kind = [\"linear\", \"rotary\"]\n") + kTwoJoints).build().joint_kinds,
            (std::vector<JointKind>{JointKind::linear, JointKind::rotary}));
  EXPECT_NE(buildError("joint_kind = \"prismatic\"").find("joint_kind"), std::string::npos);
  EXPECT_EQ(jointUnits(JointKind::rotary).stiffness, "N m/rad");
  EXPECT_EQ(jointUnits(JointKind::rotary).inertia, "kg m^2");
}

TEST(Verdict, OrdersStabilityPassivityAndCertification) {
  const auto verdict = [](const std::string& text) {
    return verdictOf(analyzeRealisability(fromToml(text).build(), 10.0, HUGE_VAL));
  };
  EXPECT_EQ(verdict(""), Verdict::realisable);
  EXPECT_EQ(verdict("wv = 32.0"), Verdict::not_passive);
  EXPECT_EQ(verdict("wv = 60.0"), Verdict::unstable);
  // every pole of CL' stable and the port passive, but the sufficient small-gain test fails
  const RealisabilityReport r = analyzeRealisability(fromToml("wv = 80.0\nzv = 3.0").build(), 10.0, HUGE_VAL);
  EXPECT_FALSE(r.small_gain.pass);
  for (const Complex& pole : r.cl_actual_poles) EXPECT_LT(pole.real(), 0.0);
  EXPECT_EQ(verdictOf(r), Verdict::stable_not_certified);
  EXPECT_EQ(verdictName(verdictOf(r)), "stable but not certified");
}

TEST(Passivity, BoundedMinimumAndTheInfimumAtInfinity) {
  const RealisabilityReport r = analyzeRealisability(ProblemConfig::defaults().build(), 10.0, HUGE_VAL);
  ASSERT_TRUE(r.passivity.pass);
  EXPECT_TRUE(r.passivity.infimum_at_infinity);
  EXPECT_GE(r.passivity.bounded_min_eig, 0.0);
  EXPECT_GE(r.passivity.bounded_min_eig_w_rad_s, r.passivity.bounded_lo_rad_s);
  EXPECT_LE(r.passivity.bounded_min_eig_w_rad_s, r.passivity.bounded_hi_rad_s);
  EXPECT_TRUE(std::isfinite(r.passivity.bounded_hi_rad_s));
}

}  // namespace
}  // namespace vmc
