// The MJCF robot models (models/robots) against the controller's own closed-form kinematics
// (models/mechanisms/spring_turkey, foot_kinematics) and the thesis's equations, through MuJoCo's C API.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "models/mechanisms/foot_kinematics.hpp"
#include "models/mechanisms/spring_turkey.hpp"

namespace vmc {
namespace {

using RowJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;

std::string robotPath(const std::string& stem) { return std::string(VMC_SOURCE_DIR) + "/models/robots/" + stem + ".xml"; }

/// A loaded model and one mjData, freed together.
class Mj {
 public:
  explicit Mj(const std::string& stem) {
    char error[1000] = "";
    m_ = mj_loadXML(robotPath(stem).c_str(), nullptr, error, sizeof error);
    if (!m_) throw std::runtime_error(stem + ".xml does not load: " + error);
    d_ = mj_makeData(m_);
  }
  ~Mj() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  Mj(const Mj&) = delete;
  Mj& operator=(const Mj&) = delete;

  const mjModel* m() const { return m_; }
  mjData* d() { return d_; }
  int id(mjtObj type, const std::string& name) const {
    const int i = mj_name2id(m_, type, name.c_str());
    if (i < 0) throw std::runtime_error("no object named " + name);
    return i;
  }
  int dof(const std::string& joint) const { return m_->jnt_dofadr[id(mjOBJ_JOINT, joint)]; }
  int qpos(const std::string& joint) const { return m_->jnt_qposadr[id(mjOBJ_JOINT, joint)]; }

  /// Positions, then what the Jacobians need (cdof and subtree centres of mass).
  void kinematics(const Eigen::VectorXd& qpos) {
    Eigen::Map<Eigen::VectorXd>(d_->qpos, m_->nq) = qpos;
    mj_kinematics(m_, d_);
    mj_comPos(m_, d_);
  }
  Eigen::Vector3d site(const std::string& name) const {
    return Eigen::Map<const Eigen::Vector3d>(d_->site_xpos + 3 * id(mjOBJ_SITE, name));
  }
  Eigen::Vector3d body(const std::string& name) const {
    return Eigen::Map<const Eigen::Vector3d>(d_->xpos + 3 * id(mjOBJ_BODY, name));
  }
  /// Rotation about +y of a body (MuJoCo's sign: +z toward +x), from its world rotation matrix.
  double bodyPitch(const std::string& name) const {
    const mjtNum* r = d_->xmat + 9 * id(mjOBJ_BODY, name);
    return std::atan2(r[2], r[0]);
  }
  RowJacobian siteJacobian(const std::string& name) const {
    RowJacobian j(3, m_->nv);
    mj_jacSite(m_, d_, j.data(), nullptr, id(mjOBJ_SITE, name));
    return j;
  }
  RowJacobian bodyJacobian(const std::string& name, bool rotational = false) const {
    RowJacobian jp(3, m_->nv), jr(3, m_->nv);
    mj_jacBody(m_, d_, jp.data(), jr.data(), id(mjOBJ_BODY, name));
    return rotational ? jr : jp;
  }
  double totalMass() const {
    double sum = 0.0;
    for (int b = 0; b < m_->nbody; ++b) sum += m_->body_mass[b];
    return sum;
  }

 private:
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
};

std::mt19937 rng(20240607);
double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

/// Largest error seen by a test, printed so that the report can quote it.
struct MaxError {
  std::string what;
  double value = 0.0;
  void see(double e) { value = std::max(value, e); }
  ~MaxError() { std::cout << "  max error, " << what << ": " << value << "\n"; }
};

double wrapToPi(double a) { return std::remainder(a, 2.0 * M_PI); }

// ---------------------------------------------------------------------------------------------
// Every model loads, with its coordinates in the documented qpos order.

struct ModelSpec {
  std::string stem;
  int nq, nv;
  std::vector<std::string> joints;  // in qpos order
};

class MjcfEveryModel : public ::testing::TestWithParam<ModelSpec> {};

TEST_P(MjcfEveryModel, LoadsWithItsJointsInTheDocumentedQposOrder) {
  const ModelSpec& spec = GetParam();
  Mj mj(spec.stem);
  EXPECT_EQ(mj.m()->nq, spec.nq);
  EXPECT_EQ(mj.m()->nv, spec.nv);
  EXPECT_EQ(mj.m()->nu, 0) << "no MJCF actuators: torques go through qfrc_applied";
  ASSERT_EQ(mj.m()->njnt, static_cast<int>(spec.joints.size()));
  int expected_qpos = 0;
  for (int j = 0; j < mj.m()->njnt; ++j) {
    EXPECT_EQ(std::string(mj_id2name(mj.m(), mjOBJ_JOINT, j)), spec.joints[j]);
    EXPECT_EQ(mj.m()->jnt_qposadr[j], expected_qpos);
    expected_qpos += mj.m()->jnt_type[j] == mjJNT_FREE ? 7 : 1;
  }
  for (int v = 0; v < mj.m()->nv; ++v) {
    EXPECT_EQ(mj.m()->dof_damping[v], 0.0);
    EXPECT_EQ(mj.m()->dof_armature[v], 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, MjcfEveryModel,
    ::testing::Values(
        ModelSpec{"spring_turkey", 7, 7,
                  {"root_x", "root_z", "root_pitch", "left_hip", "left_knee", "right_hip", "right_knee"}},
        ModelSpec{"foot", 5, 5, {"root_x", "root_z", "root_pitch", "toe", "ankle"}},
        ModelSpec{"double_pendulum", 2, 2, {"shoulder", "elbow"}}, ModelSpec{"ball", 7, 6, {"root"}},
        ModelSpec{"tumbling_box", 7, 6, {"root"}}),
    [](const ::testing::TestParamInfo<ModelSpec>& info) { return info.param.stem; });

// ---------------------------------------------------------------------------------------------
// Spring Turkey.

const SpringTurkeyGeometry kTurkey;

struct Leg {
  std::string side, hip, knee, foot;
};
const std::vector<Leg> kLegs = {{"left", "left_hip", "left_knee", "left_foot"},
                                {"right", "right_hip", "right_knee", "right_foot"}};

TEST(MjcfSpringTurkey, JointAxesAreTheBoomPlaneOnes) {
  Mj mj("spring_turkey");
  const auto axis = [&](const std::string& joint) {
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(mj.m()->jnt_axis + 3 * mj.id(mjOBJ_JOINT, joint)));
  };
  const auto type = [&](const std::string& joint) { return mj.m()->jnt_type[mj.id(mjOBJ_JOINT, joint)]; };
  EXPECT_EQ(type("root_x"), mjJNT_SLIDE);
  EXPECT_EQ(type("root_z"), mjJNT_SLIDE);
  EXPECT_EQ(axis("root_x"), Eigen::Vector3d::UnitX());
  EXPECT_EQ(axis("root_z"), Eigen::Vector3d::UnitZ());
  for (const std::string j : {"root_pitch", "left_hip", "left_knee", "right_hip", "right_knee"}) {
    EXPECT_EQ(type(j), mjJNT_HINGE) << j;
    EXPECT_EQ(axis(j), Eigen::Vector3d::UnitY()) << j;
  }
  EXPECT_EQ(mj.m()->opt.timestep, 0.001);
  EXPECT_EQ(Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(mj.m()->opt.gravity)), Eigen::Vector3d(0, 0, -9.81));
}

TEST(MjcfSpringTurkey, WeighsTenKgWithTheTorsoCentreOfMassAtTheHip) {
  Mj mj("spring_turkey");
  EXPECT_NEAR(mj.totalMass(), kTurkey.total_mass_kg, 1e-12);
  const int torso = mj.id(mjOBJ_BODY, "torso");
  EXPECT_NEAR(mj.m()->body_mass[torso], kTurkey.torso_mass_kg, 1e-12);
  EXPECT_EQ(Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(mj.m()->body_ipos + 3 * torso)), Eigen::Vector3d(0, 0, kTurkey.torso_com_above_hip_m));
  const double l = kTurkey.thigh_m;
  for (const std::string b : {"left_thigh", "left_shin", "right_thigh", "right_shin"}) {
    const int id = mj.id(mjOBJ_BODY, b);
    EXPECT_NEAR(mj.m()->body_mass[id], 0.5, 1e-12) << b;
    EXPECT_NEAR(mj.m()->body_ipos[3 * id + 2], -l / 2, 1e-12) << b << ": centre of mass at mid-length";
  }
  // The whole robot's centre of mass with straight legs hanging: (8 * 0.05 + 2 * 0.5 * (-0.15) + 2 * 0.5 * (-0.45)) / 10.
  mj.kinematics(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(mj.d()->subtree_com[3 * torso + 2], (8 * 0.05 - 0.15 - 0.45) / 10.0, 1e-12);
}

TEST(MjcfSpringTurkey, OnlyTheFeetAndTheFloorCollide) {
  Mj mj("spring_turkey");
  std::vector<std::string> colliding;
  for (int g = 0; g < mj.m()->ngeom; ++g)
    if (mj.m()->geom_contype[g] || mj.m()->geom_conaffinity[g]) colliding.push_back(mj_id2name(mj.m(), mjOBJ_GEOM, g));
  EXPECT_EQ(colliding, (std::vector<std::string>{"floor", "left_foot", "right_foot"}));
  const int floor = mj.id(mjOBJ_GEOM, "floor");
  EXPECT_EQ(mj.m()->geom_type[floor], mjGEOM_PLANE);
  EXPECT_EQ(mj.m()->geom_friction[3 * floor], 0.8);
  for (const Leg& leg : kLegs) {
    const int geom = mj.id(mjOBJ_GEOM, leg.foot), site = mj.id(mjOBJ_SITE, leg.foot);
    EXPECT_EQ(mj.m()->geom_size[3 * geom], kTurkey.foot_radius_m);
    EXPECT_EQ(mj.m()->site_size[3 * site], kTurkey.foot_radius_m) << "site size is the contact radius";
    // MuJoCo takes the larger friction of a pair: the feet must not raise the floor's 0.8.
    EXPECT_EQ(mj.m()->geom_friction[3 * geom], 0.8);
  }
}

TEST(MjcfSpringTurkey, StraightLegsStandAtLegLengthPlusFootRadius) {
  Mj mj("spring_turkey");
  EXPECT_DOUBLE_EQ(kTurkey.straightLegHipHeight_m(), 0.61);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(mj.qpos("root_z")) = kTurkey.straightLegHipHeight_m();
  mj.kinematics(q);
  for (const Leg& leg : kLegs) EXPECT_NEAR(mj.site(leg.foot).z() - kTurkey.foot_radius_m, 0.0, 1e-12) << leg.side;
  // 5 mm lower, MuJoCo's own collision finds exactly the two feet 5 mm into the floor.
  q(mj.qpos("root_z")) -= 0.005;
  Eigen::Map<Eigen::VectorXd>(mj.d()->qpos, 7) = q;
  mj_forward(mj.m(), mj.d());
  ASSERT_EQ(mj.d()->ncon, 2);
  for (int c = 0; c < mj.d()->ncon; ++c) {
    EXPECT_NEAR(mj.d()->contact[c].dist, -0.005, 1e-12);
    EXPECT_EQ(mj.d()->contact[c].geom1, mj.id(mjOBJ_GEOM, "floor"));
  }
}

TEST(MjcfSpringTurkey, PositiveKneeBendsTheKneeForwardOfTheHipFootLine) {
  Mj mj("spring_turkey");
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
    q(2) = uniform(-0.5, 0.5);
    q(3) = uniform(-1.0, 1.0);
    q(4) = (trial % 2 ? 1.0 : -1.0) * uniform(0.1, 2.5);
    mj.kinematics(q);
    const Eigen::Vector3d hip = mj.body("torso"), knee = mj.body("left_shin"), foot = mj.site("left_foot");
    const Eigen::Vector2d along(foot.x() - hip.x(), foot.z() - hip.z()), to_knee(knee.x() - hip.x(), knee.z() - hip.z());
    // "Forward" of a line pointing from the hip down to the foot: the line turned a quarter counter-clockwise
    // (for a vertical leg that is +x).
    const Eigen::Vector2d forward(-along.y(), along.x());
    EXPECT_EQ(forward.dot(to_knee) > 0.0, q(4) > 0.0) << "knee " << q(4);
  }
}

/// A random Spring Turkey configuration anywhere in the plane.
Eigen::VectorXd randomTurkeyQpos() {
  Eigen::VectorXd q(7);
  q << uniform(-1, 1), uniform(0.2, 1.0), uniform(-0.7, 0.7), uniform(-1.5, 1.5), uniform(-2.5, 2.5),
      uniform(-1.5, 1.5), uniform(-2.5, 2.5);
  return q;
}

/// MuJoCo's d(foot - hip)/d(qvel), 3 x nv: the foot site's minus the torso origin's (the hip point).
RowJacobian footFromHipJacobian(const Mj& mj, const Leg& leg) {
  return mj.siteJacobian(leg.foot) - mj.bodyJacobian("torso");
}

SpringTurkeyLegJoints legJoints(const Mj& mj, const Eigen::VectorXd& q, const Leg& leg) {
  return {q(mj.qpos("root_pitch")), q(mj.qpos(leg.hip)), q(mj.qpos(leg.knee))};
}

TEST(MjcfSpringTurkey, ClosedFormFootPositionAndJacobianMatchMuJoCo) {
  Mj mj("spring_turkey");
  MaxError position{"Spring Turkey foot - hip (m)"}, jacobian{"Spring Turkey d(foot - hip)/d(pitch, hip, knee) (m/rad)"};
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomTurkeyQpos();
    mj.kinematics(q);
    for (const Leg& leg : kLegs) {
      const Eigen::Vector3d mj_rel = mj.site(leg.foot) - mj.body("torso");
      const Eigen::Vector2d closed = springTurkeyFootFromHip(kTurkey, legJoints(mj, q, leg));
      const double e_pos = (Eigen::Vector2d(mj_rel.x(), mj_rel.z()) - closed).cwiseAbs().maxCoeff();
      position.see(e_pos);
      EXPECT_LT(e_pos, 1e-9) << leg.side << " trial " << trial;
      EXPECT_NEAR(std::abs(mj_rel.y()), 0.08, 1e-12) << "legs stay in their planes";

      const RowJacobian j = footFromHipJacobian(mj, leg);
      Eigen::Matrix<double, 2, 3> mj_j;
      const int cols[3] = {mj.dof("root_pitch"), mj.dof(leg.hip), mj.dof(leg.knee)};
      for (int c = 0; c < 3; ++c) mj_j.col(c) << j(0, cols[c]), j(2, cols[c]);
      const double e_jac = (mj_j - springTurkeyFootJacobian(kTurkey, legJoints(mj, q, leg))).cwiseAbs().maxCoeff();
      jacobian.see(e_jac);
      EXPECT_LT(e_jac, 1e-9) << leg.side << " trial " << trial;
      // The remaining columns: translating the root moves both points alike, the other leg not at all.
      EXPECT_LT(j.row(1).cwiseAbs().maxCoeff(), 1e-12) << "no motion out of the x-z plane";
      for (int c = 0; c < mj.m()->nv; ++c) {
        const bool leg_column = c == cols[0] || c == cols[1] || c == cols[2];
        if (!leg_column) {
          EXPECT_LT(j.col(c).cwiseAbs().maxCoeff(), 1e-12) << c;
        }
      }
    }
  }
}

TEST(MjcfSpringTurkey, ThesisSingleLegChainMatchesMuJoCoThroughTheChainRule) {
  Mj mj("spring_turkey");
  MaxError x_err{"eq 3.1 X vs MuJoCo"}, j_err{"eq 3.2 J * d(thesis)/d(mujoco) vs MuJoCo"};
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomTurkeyQpos();
    mj.kinematics(q);
    for (const Leg& leg : kLegs) {
      const SpringTurkeyLegJoints joints = legJoints(mj, q, leg);
      const SerialChain chain = springTurkeyLegChain(kTurkey, joints.pitch_rad, joints.hip_rad, joints.knee_rad);
      // X = (x, z, theta) of {B} (hip) from {A} (foot), {A} parallel to the world.
      const Eigen::Vector3d hip_from_foot = mj.body("torso") - mj.site(leg.foot);
      const Eigen::Vector3d mj_x(hip_from_foot.x(), hip_from_foot.z(), mj.bodyPitch("torso"));
      const double ex = (chain.X - mj_x).cwiseAbs().maxCoeff();
      x_err.see(ex);
      EXPECT_LT(ex, 1e-9) << leg.side << " trial " << trial;

      // dX/d(pitch, hip, knee) from MuJoCo: translational rows of -(foot - hip), rotational y row of the torso.
      const RowJacobian jt = footFromHipJacobian(mj, leg), jr = mj.bodyJacobian("torso", true);
      Eigen::Matrix3d mj_dx;
      const int cols[3] = {mj.dof("root_pitch"), mj.dof(leg.hip), mj.dof(leg.knee)};
      for (int c = 0; c < 3; ++c) mj_dx.col(c) << -jt(0, cols[c]), -jt(2, cols[c]), jr(1, cols[c]);
      // Chain rule: dX/d(mujoco) = J(thesis) * d(thesis)/d(mujoco).
      const double ej = (chain.J * thesisLegAnglesJacobian() - mj_dx).cwiseAbs().maxCoeff();
      j_err.see(ej);
      EXPECT_LT(ej, 1e-9) << leg.side << " trial " << trial;
    }
  }
}

TEST(MjcfSpringTurkey, ThesisAnglesAreTheHandDerivedOnes) {
  // theta_a = -(pitch + hip + knee), theta_k = knee, theta_h = hip; theta_a = -theta - theta_h - theta_k of section 3.1.
  const Eigen::Vector3d t = thesisLegAngles({0.1, -0.3, 0.7});
  EXPECT_NEAR(t(0), -(0.1 - 0.3 + 0.7), 1e-15);
  EXPECT_NEAR(t(1), 0.7, 1e-15);
  EXPECT_NEAR(t(2), -0.3, 1e-15);
  EXPECT_NEAR(springTurkeyLegChain(kTurkey, 0.1, -0.3, 0.7).X(2), 0.1, 1e-15) << "theta of eq 3.1 is the pitch";
}

TEST(MjcfSpringTurkey, InverseKinematicsRoundTripsThroughMuJoCo) {
  Mj mj("spring_turkey");
  MaxError angles{"inverse kinematics joint angles (rad)"}, foot{"inverse kinematics foot position (m)"};
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q = randomTurkeyQpos();
    q(mj.qpos("left_knee")) = uniform(0.05, 3.0);      // the knee-forward branch: recovered exactly
    q(mj.qpos("right_knee")) = -uniform(0.05, 3.0);    // knee backward: the mirror image is returned
    mj.kinematics(q);
    const double pitch = q(mj.qpos("root_pitch"));
    for (const Leg& leg : kLegs) {
      const Eigen::Vector3d rel = mj.site(leg.foot) - mj.body("torso");
      const SpringTurkeyHipKnee ik = springTurkeyLegInverseKinematics(kTurkey, pitch, Eigen::Vector2d(rel.x(), rel.z()));
      EXPECT_GE(ik.knee_rad, 0.0);
      if (leg.side == "left") {
        const double e = std::max(std::abs(wrapToPi(ik.hip_rad - q(mj.qpos(leg.hip)))),
                                  std::abs(ik.knee_rad - q(mj.qpos(leg.knee))));
        angles.see(e);
        EXPECT_LT(e, 1e-9) << "trial " << trial;
      } else {
        EXPECT_NEAR(ik.knee_rad, -q(mj.qpos(leg.knee)), 1e-9);
      }
      Eigen::VectorXd q_ik = q;
      q_ik(mj.qpos(leg.hip)) = ik.hip_rad;
      q_ik(mj.qpos(leg.knee)) = ik.knee_rad;
      mj.kinematics(q_ik);
      const double e_foot = (mj.site(leg.foot) - mj.body("torso") - rel).norm();
      foot.see(e_foot);
      EXPECT_LT(e_foot, 1e-9) << leg.side << " trial " << trial;
      mj.kinematics(q);
    }
  }
}

TEST(MjcfSpringTurkey, InverseKinematicsNamesUnreachableTargets) {
  const auto name = [](const SpringTurkeyGeometry& g, const Eigen::Vector2d& target) -> std::string {
    try {
      springTurkeyLegInverseKinematics(g, 0.2, target);
    } catch (const SingularConfiguration& e) {
      return e.name();
    }
    return "";
  };
  EXPECT_EQ(name(kTurkey, {0.0, -0.61}).rfind("foot out of reach", 0), 0u);
  EXPECT_EQ(name(kTurkey, {0.4, -0.5}).rfind("foot out of reach", 0), 0u);
  EXPECT_EQ(name(kTurkey, {0.0, 0.0}), "foot at the hip (hip angle undefined)");
  SpringTurkeyGeometry unequal;
  unequal.thigh_m = 0.3;
  unequal.shin_m = 0.2;
  EXPECT_EQ(name(unequal, {0.0, -0.05}).rfind("foot too close to the hip", 0), 0u);
  // The boundary itself is reachable: straight leg along the foot direction.
  const SpringTurkeyHipKnee straight = springTurkeyLegInverseKinematics(kTurkey, 0.2, {0.0, -0.60});
  EXPECT_NEAR(straight.knee_rad, 0.0, 1e-6);
  EXPECT_NEAR(straight.hip_rad, -0.2, 1e-6);
}

TEST(MjcfSpringTurkey, CrouchKeyframePutsBothFeetUnderTheHipAtTheWalkingHeight) {
  Mj mj("spring_turkey");
  const int key = mj.id(mjOBJ_KEY, "crouch_52cm");
  mj.kinematics(Eigen::Map<const Eigen::VectorXd>(mj.m()->key_qpos + 7 * key, 7));
  for (const Leg& leg : kLegs) {
    EXPECT_NEAR(mj.site(leg.foot).x(), 0.0, 1e-12);
    EXPECT_NEAR(mj.site(leg.foot).z(), kTurkey.foot_radius_m, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// The chapter-4 foot.

const FootModelGeometry kFoot;

Eigen::VectorXd randomFootQpos() {
  Eigen::VectorXd q(kFootNq);
  q << uniform(-1, 1), uniform(0, 0.5), uniform(-1.0, 1.0), uniform(-1.5, 1.5), uniform(-3.0, -0.2);
  return q;
}

Eigen::Vector2d xz(const Eigen::Vector3d& v) { return {v.x(), v.z()}; }

TEST(MjcfFoot, TopFromToeJointMatchesEq321) {
  Mj mj("foot");
  MaxError err{"foot top - toe joint vs eq 3.21 (m)"};
  const double l1 = kFoot.links.toe_to_ankle_m;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomFootQpos();
    mj.kinematics(q);
    const FootAngles a = footAnglesFromQpos(q);
    const Eigen::Vector2d ball = xz(mj.site("ball"));
    EXPECT_LT((ball - Eigen::Vector2d(q(kFootRootX), q(kFootRootZ))).norm(), 1e-12) << "root = toe joint";
    const double e = (xz(mj.site("top")) - ball - footTopFromToeJoint(kFoot.links, a)).cwiseAbs().maxCoeff();
    err.see(e);
    EXPECT_LT(e, 1e-9) << "trial " << trial;
    // The other links, written out from eq 3.20 by hand: heel = toe joint - L1 R_OA (cos t, sin t),
    // toe tip = toe joint + toe length R_OA (1, 0).
    const double f = a.foot_rad, t = a.toe_rad;
    EXPECT_LT((xz(mj.site("heel")) - ball - l1 * Eigen::Vector2d(-std::cos(f - t), std::sin(f - t))).norm(), 1e-12);
    EXPECT_LT((xz(mj.site("toe_tip")) - ball - kFoot.toe_length_m * Eigen::Vector2d(std::cos(f), -std::sin(f))).norm(),
              1e-12);
  }
}

TEST(MjcfFoot, JacobianMatchesEq322AndTheFootAngleColumn) {
  Mj mj("foot");
  MaxError err{"foot Jacobian vs eq 3.22 (m/rad)"};
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomFootQpos();
    mj.kinematics(q);
    const FootAngles a = footAnglesFromQpos(q);
    const RowJacobian j = mj.siteJacobian("top") - mj.siteJacobian("ball");
    Eigen::Matrix2d mj_j;
    mj_j << j(0, kFootToe), j(0, kFootAnkle), j(2, kFootToe), j(2, kFootAnkle);
    const Eigen::Matrix2d closed = footTopJacobianInWorld(kFoot.links, a);
    const double e = (mj_j - closed).cwiseAbs().maxCoeff();
    err.see(e);
    EXPECT_LT(e, 1e-9) << "trial " << trial;
    // Eq 3.22 holds theta_f fixed; turning {A} clockwise by theta_f is the toe joint turning the other way.
    EXPECT_LT((Eigen::Vector2d(j(0, kFootPitch), j(2, kFootPitch)) + closed.col(0)).norm(), 1e-9);
    // The determinant stated after eq 3.24.
    EXPECT_NEAR(mj_j.determinant(), kFoot.links.toe_to_ankle_m * kFoot.links.ankle_to_body_m * std::sin(a.ankle_rad),
                1e-12);
  }
}

TEST(MjcfFoot, BodyAngleOfTheSubstitutionIsTheUpperLinkPitchPlusHalfPi) {
  Mj mj("foot");
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomFootQpos();
    mj.kinematics(q);
    EXPECT_NEAR(wrapToPi(mj.bodyPitch("upper_link") - (footAnglesFromQpos(q).body_rad() - M_PI / 2)), 0.0, 1e-12);
  }
}

TEST(MjcfFoot, MassSitesAndTheFlatKeyframe) {
  Mj mj("foot");
  EXPECT_NEAR(mj.totalMass(), 3.25, 1e-12);
  EXPECT_GT(mj.m()->body_mass[mj.id(mjOBJ_BODY, "upper_link")], 0.9 * mj.totalMass());
  for (const std::string s : {"toe_tip", "ball", "heel"})
    EXPECT_EQ(mj.m()->site_size[3 * mj.id(mjOBJ_SITE, s)], kFoot.contact_radius_m) << s;
  // qpos0 is the upright upper link (the ankle's ref): theta_a = -pi/2.
  EXPECT_NEAR(mj.m()->qpos0[kFootAnkle], -M_PI / 2, 1e-15);
  const int key = mj.id(mjOBJ_KEY, "flat");
  mj.kinematics(Eigen::Map<const Eigen::VectorXd>(mj.m()->key_qpos + kFootNq * key, kFootNq));
  for (const std::string s : {"toe_tip", "ball", "heel"}) EXPECT_NEAR(mj.site(s).z(), kFoot.contact_radius_m, 1e-12) << s;
  EXPECT_NEAR(mj.site("top").x() - mj.site("heel").x(), 0.0, 1e-12);
  EXPECT_NEAR(mj.site("top").z() - mj.site("heel").z(), kFoot.links.ankle_to_body_m, 1e-12);
  EXPECT_THROW(footAnglesFromQpos(Eigen::VectorXd::Zero(4)), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// The engine-test models.

TEST(MjcfDoublePendulum, OneMetreOneKilogramRodsWithoutContacts) {
  Mj mj("double_pendulum");
  EXPECT_TRUE(mj.m()->opt.disableflags & mjDSBL_CONTACT);
  EXPECT_EQ(mj.m()->opt.gravity[2], -9.81);
  for (const std::string b : {"upper_link", "lower_link"}) {
    const int id = mj.id(mjOBJ_BODY, b);
    EXPECT_EQ(mj.m()->body_mass[id], 1.0);
    EXPECT_NEAR(mj.m()->body_inertia[3 * id + 1], 1.0 / 12.0, 1e-15) << "thin rod about the hinge axis";
    EXPECT_NEAR(mj.m()->body_ipos[3 * id + 2], -0.5, 1e-15);
  }
  Eigen::VectorXd q(2);
  q << 0.3, -0.8;
  mj.kinematics(q);
  // Tip at (-sin q1 - sin(q1 + q2), -cos q1 - cos(q1 + q2)).
  EXPECT_NEAR(mj.site("tip").x(), -std::sin(0.3) - std::sin(-0.5), 1e-12);
  EXPECT_NEAR(mj.site("tip").z(), -std::cos(0.3) - std::cos(-0.5), 1e-12);
}

TEST(MjcfBall, FreeOneKilogramSphereRestingOnTheFloor) {
  Mj mj("ball");
  EXPECT_EQ(mj.m()->jnt_type[0], mjJNT_FREE);
  EXPECT_EQ(mj.totalMass(), 1.0);
  const int site = mj.id(mjOBJ_SITE, "contact"), geom = mj.id(mjOBJ_GEOM, "ball");
  EXPECT_EQ(mj.m()->site_size[3 * site], 0.05);
  EXPECT_EQ(mj.m()->geom_size[3 * geom], 0.05);
  EXPECT_NEAR(mj.m()->body_inertia[3 * mj.id(mjOBJ_BODY, "ball")], 0.4 * 1.0 * 0.05 * 0.05, 1e-15);
  mj.kinematics(Eigen::Map<const Eigen::VectorXd>(mj.m()->qpos0, 7));
  EXPECT_NEAR(mj.site("contact").z(), 0.05, 1e-15) << "qpos0 touches the floor";
  EXPECT_NEAR(Eigen::Map<const Eigen::Vector4d>(mj.m()->qpos0 + 3).norm(), 1.0, 1e-15);
  EXPECT_NO_THROW(mj.id(mjOBJ_GEOM, "floor"));
}

TEST(MjcfTumblingBox, DistinctPrincipalInertiasNoGravityNoContacts) {
  Mj mj("tumbling_box");
  EXPECT_TRUE(mj.m()->opt.disableflags & mjDSBL_CONTACT);
  EXPECT_EQ(Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(mj.m()->opt.gravity)), Eigen::Vector3d::Zero());
  const int box = mj.id(mjOBJ_BODY, "box");
  EXPECT_EQ(mj.m()->body_mass[box], 2.0);
  const Eigen::Vector3d inertia(Eigen::Map<const Eigen::Vector3d>(mj.m()->body_inertia + 3 * box));
  const Eigen::Vector3d box_formula = 2.0 / 12.0 * Eigen::Vector3d(0.04 + 0.01, 0.16 + 0.01, 0.16 + 0.04);
  EXPECT_LT((inertia - box_formula).norm(), 1e-12);
  // MuJoCo keeps the principal axes where the body frame has them (no reordering by the compiler).
  const Eigen::Vector4d iquat(Eigen::Map<const Eigen::Vector4d>(mj.m()->body_iquat + 4 * box));
  EXPECT_LT((iquat - Eigen::Vector4d(1, 0, 0, 0)).norm(), 1e-12);
  EXPECT_GT(inertia(1) - inertia(0), 0.5 * inertia(0));
  EXPECT_GT(inertia(2) - inertia(1), 0.1 * inertia(1));
}

}  // namespace
}  // namespace vmc
