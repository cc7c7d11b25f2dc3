// The quadruped MJCF (models/robots/zhang_quadruped.xml) against the controller's closed forms of
// Zhang et al. 2016 (models/mechanisms/quadruped_trot.hpp) and its sensors' estimator
// (simulation/controllers/quadruped_estimator.hpp), through MuJoCo at random configurations:
// Table 1, eq 1 (foot positions), eq 4 (leg Jacobian, corrected), eq 17's Q (the wrench the feet's
// forces make on the torso) against MuJoCo's generalized forces and against finite differences of
// virtual work, the IMU's Euler angles and rates, and leg odometry against the base's true velocity.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "models/mechanisms/quadruped_trot.hpp"
#include "simulation/controllers/quadruped_estimator.hpp"
#include "simulation/controllers/quadruped_trot_controller.hpp"
#include "simulation/engine/robot_model.hpp"

namespace vmc {
namespace {

const QuadrupedGeometry kG;
constexpr std::array<Leg, 4> kLegs = {Leg::FL, Leg::FR, Leg::HL, Leg::HR};

struct Pose {
  Eigen::VectorXd qpos, qvel;
};

/// A random state: torso anywhere, tilted up to 0.5 rad, legs over the trot's joint ranges.
Pose randomPose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), roll(-0.5, 0.5), hip(-1.2, 0.6), knee(0.2, 2.2), rate(-3.0, 3.0);
  const Eigen::Quaterniond q = Eigen::AngleAxisd(2.0 * u(rng), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.5 * u(rng), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(0.5 * u(rng), Eigen::Vector3d::UnitX());
  Pose p;
  p.qpos.resize(19);
  p.qpos << u(rng), u(rng), 0.6 + 0.1 * u(rng), q.w(), q.x(), q.y(), q.z(), Eigen::VectorXd::Zero(12);
  for (int leg = 0; leg < 4; ++leg) p.qpos.segment<3>(7 + 3 * leg) = Eigen::Vector3d(roll(rng), hip(rng), knee(rng));
  p.qvel.resize(18);
  for (int i = 0; i < 18; ++i) p.qvel(i) = rate(rng);
  return p;
}

Eigen::Matrix3d torsoRotation(const RobotData& d, int torso) { return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d.mj()->xmat + 9 * torso); }

Sensors sensorsOf(const Pose& p) {
  Sensors s;
  s.joint_angles_rad = p.qpos.tail(12);
  s.joint_rates_rad_s = p.qvel.tail(12);
  s.body_attitude = p.qpos.segment<4>(3);
  s.body_gyro_rad_s = p.qvel.segment<3>(3);  // MuJoCo: a free joint's angular velocity is in the body frame
  return s;
}

class QuadrupedModel : public ::testing::Test {
 protected:
  std::shared_ptr<const RobotModel> model = RobotModel::load("zhang_quadruped");
  RobotData data{model};
  int torso = model->bodyId("torso");
  int legDof(Leg leg) const { return model->dofAddress(legName(leg) + "_hip_roll"); }
  /// f(pose, torso rotation, leg, the leg's joints) for every leg at `trials` random poses.
  template <typename F>
  void forEachLegAtRandomPoses(unsigned seed, int trials, F f) {
    std::mt19937 rng(seed);
    for (int trial = 0; trial < trials; ++trial) {
      const Pose p = randomPose(rng);
      data.setState(p.qpos, p.qvel);
      const Eigen::Matrix3d R = torsoRotation(data, torso);
      for (Leg leg : kLegs) f(p, R, leg, Eigen::Vector3d(p.qpos.segment<3>(7 + 3 * static_cast<int>(leg))));
    }
  }
};

TEST_F(QuadrupedModel, IsTable1WithAFreeBaseAndEighteenDof) {
  EXPECT_EQ(model->nq(), 19);
  EXPECT_EQ(model->nv(), 18);
  const mjModel* m = model->mj();
  EXPECT_EQ(m->jnt_type[model->jointId("root")], mjJNT_FREE);
  EXPECT_NEAR(model->totalMass(), 140.0, 1e-12);
  EXPECT_DOUBLE_EQ(m->body_mass[torso], 100.0);
  const std::vector<std::string> joints = quadrupedJointNames();
  ASSERT_EQ(joints.size(), 12u);
  for (size_t i = 0; i < joints.size(); ++i) EXPECT_EQ(model->dofAddress(joints[i]), 6 + static_cast<int>(i)) << joints[i];
  for (Leg leg : kLegs) {
    const std::string n = legName(leg);
    EXPECT_DOUBLE_EQ(m->body_mass[model->bodyId(n + "_hip")], 2.0);
    EXPECT_DOUBLE_EQ(m->body_mass[model->bodyId(n + "_thigh")], 4.0);
    EXPECT_DOUBLE_EQ(m->body_mass[model->bodyId(n + "_shank")], 4.0);
    const int site = model->siteId(n + "_foot");
    EXPECT_DOUBLE_EQ(m->site_size[3 * site], 0.02);
    const int geom = mj_name2id(m, mjOBJ_GEOM, (n + "_foot").c_str());
    ASSERT_GE(geom, 0);
    EXPECT_DOUBLE_EQ(m->geom_friction[3 * geom], 0.6);  // Table 2
  }
  EXPECT_DOUBLE_EQ(m->geom_friction[3 * mj_name2id(m, mjOBJ_GEOM, "floor")], 0.6);
}

TEST_F(QuadrupedModel, FootPositionsOfEq1MatchMuJoCoAtRandomConfigurations) {
  forEachLegAtRandomPoses(3, 50, [&](const Pose& p, const Eigen::Matrix3d& R, Leg leg, const Eigen::Vector3d& q) {
    const Eigen::Vector3d mujoco = R.transpose() * (data.sitePosition(model->siteId(legName(leg) + "_foot")) - p.qpos.head<3>());
    EXPECT_LT((mujoco - footPosition(kG, leg, q)).norm(), 1e-12) << legName(leg);
  });
}

TEST_F(QuadrupedModel, LegJacobianMatchesMuJoCoAndFiniteDifferencesAtRandomConfigurations) {
  forEachLegAtRandomPoses(5, 50, [&](const Pose&, const Eigen::Matrix3d& R, Leg leg, const Eigen::Vector3d& q) {
    // The leg's columns of MuJoCo's world-frame site Jacobian, in the torso frame.
    const Eigen::Matrix3d mujoco = R.transpose() * data.siteJacobian(model->siteId(legName(leg) + "_foot")).middleCols<3>(legDof(leg));
    const Eigen::Matrix3d J = legJacobian(kG, leg, q);
    EXPECT_LT((mujoco - J).norm(), 1e-12) << legName(leg);
    Eigen::Matrix3d fd;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d dq = Eigen::Vector3d::Zero();
      dq(j) = 1e-6;
      fd.col(j) = (footPosition(kG, leg, q + dq) - footPosition(kG, leg, q - dq)) / 2e-6;
    }
    EXPECT_LT((fd - J).norm(), 1e-8) << legName(leg);
  });
}

/// The torso wrench rows of eq 17 (F_x, F_z, T_x, T_y, T_z) for ground forces on the feet.
Eigen::Matrix<double, 5, 1> wrenchRowsOfQ(const Eigen::Vector3d& pf, const Eigen::Vector3d& ph, const Eigen::Vector3d& ff,
                                          const Eigen::Vector3d& fh) {
  Eigen::Matrix<double, 6, 1> f;
  f << ff, fh;
  return (supportMatrix(pf, ph) * f).head<5>();
}

TEST_F(QuadrupedModel, SupportMatrixQIsTheWrenchMuJoCoGetsFromTheFootForces) {
  // A force f (torso frame) on each support foot: MuJoCo's generalized force on the free joint is the
  // net force (world frame) and the moment about the torso origin (body frame); eq 17's first five
  // rows must give the same (F_x, F_z, T_x, T_y, T_z). The leg rows are J^T f (eq 5).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> force(-800.0, 800.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Pose p = randomPose(rng);
    data.setState(p.qpos, p.qvel);
    const Eigen::Matrix3d R = torsoRotation(data, torso);
    for (const auto& [front, hind] : {std::pair{Leg::FL, Leg::HR}, std::pair{Leg::FR, Leg::HL}}) {
      const Eigen::Vector3d ff(force(rng), force(rng), force(rng)), fh(force(rng), force(rng), force(rng));
      Eigen::VectorXd qfrc = Eigen::VectorXd::Zero(18);
      for (const auto& [leg, f] : {std::pair{front, ff}, std::pair{hind, fh}}) {
        const int site = model->siteId(legName(leg) + "_foot");
        const Eigen::Vector3d f_world = R * f, point = data.sitePosition(site);
        mj_applyFT(model->mj(), data.mj(), f_world.data(), Eigen::Vector3d::Zero().eval().data(), point.data(),
                   model->mj()->site_bodyid[site], qfrc.data());
      }
      const Eigen::Vector3d net = R.transpose() * qfrc.head<3>(), moment = qfrc.segment<3>(3);
      const Eigen::Vector3d pf = footPosition(kG, front, p.qpos.segment<3>(7 + 3 * static_cast<int>(front)));
      const Eigen::Vector3d ph = footPosition(kG, hind, p.qpos.segment<3>(7 + 3 * static_cast<int>(hind)));
      const Eigen::Matrix<double, 5, 1> q_rows = wrenchRowsOfQ(pf, ph, ff, fh);
      Eigen::Matrix<double, 5, 1> mujoco;
      mujoco << net.x(), net.z(), moment;
      EXPECT_LT((q_rows - mujoco).norm(), 1e-9 * (1.0 + mujoco.norm())) << "trial " << trial;
      for (const auto& [leg, f] : {std::pair{front, ff}, std::pair{hind, fh}}) {
        const Eigen::Vector3d q = p.qpos.segment<3>(7 + 3 * static_cast<int>(leg));
        EXPECT_LT((qfrc.segment<3>(legDof(leg)) - legJacobian(kG, leg, q).transpose() * f).norm(), 1e-9 * f.norm());
      }
    }
  }
}

TEST_F(QuadrupedModel, LegGravityTorquesAreMuJoCosGravityOnTheLegJoints) {
  // At rest MuJoCo's bias force is the gravity generalized force: on a leg's joints, what its own
  // links weigh about them (the torso above them does not load them).
  std::mt19937 rng(23);
  for (int trial = 0; trial < 30; ++trial) {
    Pose p = randomPose(rng);
    p.qvel.setZero();
    data.setState(p.qpos, p.qvel);
    const Eigen::Vector3d gravity_body = torsoRotation(data, torso).transpose() * Eigen::Vector3d(0.0, 0.0, -9.81);
    for (Leg leg : kLegs) {
      const Eigen::Vector3d q = p.qpos.segment<3>(7 + 3 * static_cast<int>(leg));
      const Eigen::Vector3d mujoco = data.biasForces().segment<3>(legDof(leg));
      EXPECT_LT((legGravityTorques(kG, QuadrupedLegMasses{}, leg, q, gravity_body) - mujoco).norm(), 1e-10) << legName(leg);
    }
  }
}

TEST(QuadrupedSupportMatrix, MomentRowsAreTheVirtualWorkOfRotatingTheFeet) {
  // T_i = d/de sum f . (R(e axis_i) p) at e = 0; F_i = d/de sum f . (p + e axis_i).
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Vector3d pf(0.45 + 0.2 * u(rng), 0.17 + 0.1 * u(rng), -0.6 + 0.1 * u(rng));
    const Eigen::Vector3d ph(-0.45 + 0.2 * u(rng), -0.17 + 0.1 * u(rng), -0.6 + 0.1 * u(rng));
    const Eigen::Vector3d ff = 500.0 * Eigen::Vector3d(u(rng), u(rng), u(rng)), fh = 500.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const auto work = [&](const Eigen::Matrix3d& R, const Eigen::Vector3d& shift) {
      return ff.dot(R * pf + shift) + fh.dot(R * ph + shift);
    };
    const double e = 1e-6;
    Eigen::Matrix<double, 5, 1> fd;
    const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    fd(0) = (work(Eigen::Matrix3d::Identity(), e * axes[0]) - work(Eigen::Matrix3d::Identity(), -e * axes[0])) / (2 * e);
    fd(1) = (work(Eigen::Matrix3d::Identity(), e * axes[2]) - work(Eigen::Matrix3d::Identity(), -e * axes[2])) / (2 * e);
    for (int i = 0; i < 3; ++i)
      fd(2 + i) = (work(Eigen::AngleAxisd(e, axes[i]).toRotationMatrix(), Eigen::Vector3d::Zero()) -
                   work(Eigen::AngleAxisd(-e, axes[i]).toRotationMatrix(), Eigen::Vector3d::Zero())) / (2 * e);
    EXPECT_LT((wrenchRowsOfQ(pf, ph, ff, fh) - fd).norm(), 1e-6) << "trial " << trial;
  }
}

TEST_F(QuadrupedModel, ImuEulerAnglesAreTheTorsoRotation) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const double roll = 0.6 * u(rng), pitch = 0.6 * u(rng), yaw = 3.0 * u(rng);
    const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
    Pose p = randomPose(rng);
    p.qpos.segment<4>(3) << q.w(), q.x(), q.y(), q.z();
    data.setState(p.qpos, p.qvel);
    const TorsoAttitude a = attitudeFromQuaternion(p.qpos.segment<4>(3));
    EXPECT_NEAR(a.roll_rad, roll, 1e-12);
    EXPECT_NEAR(a.pitch_rad, pitch, 1e-12);
    EXPECT_NEAR(a.yaw_rad, yaw, 1e-12);
    EXPECT_LT((a.R_WB - torsoRotation(data, torso)).norm(), 1e-12);
    // Pitch > 0 is nose down: the front of the torso is lower than its centre.
    const Eigen::Vector3d nose = a.R_WB * Eigen::Vector3d::UnitX();
    EXPECT_EQ(nose.z() < 0.0, pitch > 0.0);
  }
}

TEST(QuadrupedEstimator, EulerRatesAreTheDerivativesOfTheAnglesAlongTheBodyRate) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::Quaterniond q = Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.6 * u(rng), Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(0.6 * u(rng), Eigen::Vector3d::UnitX());
    const Eigen::Vector3d w(u(rng), u(rng), u(rng));
    const double h = 1e-6;
    auto angles = [&](double t) {
      const Eigen::Quaterniond qt = q * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * t, w.normalized()));  // body-frame rate
      const TorsoAttitude a = attitudeFromQuaternion(Eigen::Vector4d(qt.w(), qt.x(), qt.y(), qt.z()));
      return Eigen::Vector3d(a.roll_rad, a.pitch_rad, a.yaw_rad);
    };
    Eigen::Vector3d fd = (angles(h) - angles(-h)) / (2 * h);
    fd.z() = std::remainder(fd.z() * 2 * h, 2 * M_PI) / (2 * h);  // yaw may wrap at +-pi
    const TorsoAttitude a = attitudeFromQuaternion(Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
    EXPECT_LT((eulerRates(a, w) - fd).norm(), 1e-6) << "trial " << trial;
  }
}

TEST_F(QuadrupedModel, LegOdometryGivesTheTorsoVelocityWhenTheFootStandsStill) {
  // A state where one foot's world velocity is zero: the base's linear velocity cancels what the
  // joints and the body rate give the foot. The estimate from the sensors must be that velocity.
  std::mt19937 rng(19);
  for (int trial = 0; trial < 30; ++trial)
    for (Leg leg : kLegs) {
      Pose p = randomPose(rng);
      p.qvel.head<3>().setZero();
      data.setState(p.qpos, p.qvel);
      const int site = model->siteId(legName(leg) + "_foot");
      const Eigen::Vector3d foot_velocity = data.siteJacobian(site) * p.qvel;  // with the base not translating
      p.qvel.head<3>() = -foot_velocity;                                        // now the foot stands still
      data.setState(p.qpos, p.qvel);
      ASSERT_LT((data.siteJacobian(site) * p.qvel).norm(), 1e-12);
      const Eigen::Matrix3d R = torsoRotation(data, torso);
      const Eigen::Vector3d truth_body = R.transpose() * p.qvel.head<3>();
      EXPECT_LT((plantedLegVelocity(kG, sensorsOf(p), leg) - truth_body).norm(), 1e-12) << legName(leg);
      std::array<bool, 4> planted{};
      planted[static_cast<int>(leg)] = true;
      EXPECT_LT((*legOdometry(kG, sensorsOf(p), planted) - truth_body).norm(), 1e-12);
      const TorsoAttitude a = attitudeFromQuaternion(p.qpos.segment<4>(3));
      const Eigen::Vector3d heading = Eigen::AngleAxisd(-a.yaw_rad, Eigen::Vector3d::UnitZ()) * p.qvel.head<3>();
      EXPECT_LT((headingFrame(a, truth_body) - heading).norm(), 1e-12);
    }
  EXPECT_FALSE(legOdometry(kG, Sensors{}, {false, false, false, false}).has_value());
}

}  // namespace
}  // namespace vmc
