// FK∘IK = identity, IK∘FK = identity, the Jacobian against finite differences, and every joint limit
// accepted just inside its edge and rejected just outside, on the default uArm Swift Pro profile.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/robot_profile.hpp"
#include "kinematics/uarm_kinematics.hpp"
#include "kinematics/workcell.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

class KinematicsTest : public ::testing::Test {
 protected:
  RobotProfile profile = load_robot_profile(testing::default_profile());
  UarmKinematics kin{profile};

  JointAngles random_valid_joints(std::mt19937& rng) {
    const JointLimits& l = profile.limits;
    std::uniform_real_distribution<double> base(l.base[0], l.base[1]), a(l.lower_arm[0], l.lower_arm[1]),
        b(l.upper_arm[0], l.upper_arm[1]);
    while (true) {
      JointAngles q{base(rng), a(rng), b(rng)};
      if (kin.check(q) == LimitViolation::None) return q;
    }
  }
};

TEST_F(KinematicsTest, ForwardOfInverseIsIdentityOnRandomReachablePoints) {
  std::mt19937 rng(1);
  int checked = 0;
  double worst = 0;
  while (checked < 10000) {
    const Vec3 p = kin.forward(random_valid_joints(rng));
    JointAngles q;
    ASSERT_EQ(kin.solve(p, q), LimitViolation::None) << p.transpose();
    worst = std::max(worst, (kin.forward(q) - p).norm());
    ++checked;
  }
  EXPECT_LE(worst, 1e-6);
}

TEST_F(KinematicsTest, InverseOfForwardRecoversTheJoints) {
  std::mt19937 rng(2);
  for (int i = 0; i < 10000; ++i) {
    const JointAngles q = random_valid_joints(rng);
    auto back = kin.inverse(kin.forward(q));
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->base, q.base, 1e-7);
    EXPECT_NEAR(back->lower, q.lower, 1e-7);
    EXPECT_NEAR(back->upper, q.upper, 1e-7);
  }
}

TEST_F(KinematicsTest, WholePaperIsReachableAtPenDownAndPenUpHeights) {
  const Workcell cell(profile);
  for (double u = 0; u <= cell.paper_width_mm(); u += 2.0)
    for (double v = 0; v <= cell.paper_height_mm(); v += 2.0)
      for (double h : {0.0, profile.pen_lift_mm}) {
        JointAngles q;
        ASSERT_EQ(kin.solve(cell.paper_to_robot({u, v}, h), q), LimitViolation::None) << u << "," << v;
      }
  JointAngles q;
  EXPECT_EQ(kin.solve(cell.home(), q), LimitViolation::None);
}

TEST_F(KinematicsTest, PenModeReachAtPaperHeightMatchesTheFirmware) {
  // About 125…367 mm from the base axis at z = 0 (SwiftProForArduino).
  double inner = 1e9, outer = 0;
  for (double r = 50; r < 450; r += 0.25) {
    JointAngles q;
    if (kin.solve({r, 0, 0}, q) == LimitViolation::None) {
      inner = std::min(inner, r);
      outer = std::max(outer, r);
    }
  }
  EXPECT_NEAR(outer, 367, 2.0);
  EXPECT_GT(inner, 100);
  EXPECT_LT(inner, 140);
}

TEST_F(KinematicsTest, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(3);
  constexpr double h = 1e-6, deg = 180.0 / 3.14159265358979323846;
  for (int i = 0; i < 500; ++i) {
    const JointAngles q = random_valid_joints(rng);
    const Eigen::Matrix3d J = kin.jacobian(q);
    for (int j = 0; j < 3; ++j) {
      JointAngles qp = q, qm = q;
      double* cp = j == 0 ? &qp.base : j == 1 ? &qp.lower : &qp.upper;
      double* cm = j == 0 ? &qm.base : j == 1 ? &qm.lower : &qm.upper;
      *cp += h * deg;
      *cm -= h * deg;
      const Vec3 fd = (kin.forward(qp) - kin.forward(qm)) / (2 * h);
      EXPECT_LT((fd - J.col(j)).norm(), 1e-4 * (1 + fd.norm()));
    }
  }
}

TEST_F(KinematicsTest, EveryLimitIsAcceptedAtItsEdgeAndRejectedJustBeyond) {
  const JointLimits& l = profile.limits;
  const double eps = 1e-6;
  const JointAngles mid{90.0, 60.0, 40.0};
  ASSERT_EQ(kin.check(mid), LimitViolation::None);
  for (int which = 0; which < 3; ++which)
    for (int side = 0; side < 2; ++side) {
      JointAngles q = mid;
      double& v = which == 0 ? q.base : which == 1 ? q.lower : q.upper;
      const auto& range = which == 0 ? l.base : which == 1 ? l.lower_arm : l.upper_arm;
      const LimitViolation expect = which == 0   ? LimitViolation::Base
                                    : which == 1 ? LimitViolation::LowerArm
                                                 : LimitViolation::UpperArm;
      // Keep the elbow angle legal while pushing one joint to its edge.
      if (which == 1) q.upper = side == 0 ? 60.0 : 10.0;
      if (which == 2) q.lower = side == 0 ? 60.0 : 20.0;
      v = range[side];
      EXPECT_EQ(kin.check(q), LimitViolation::None) << which << "/" << side;
      v = range[side] + (side == 0 ? -eps : eps);
      EXPECT_EQ(kin.check(q), expect) << which << "/" << side;
      // The same through IK: the pose that FK gives for the outside angles is refused.
      JointAngles solved;
      if (which != 0) {
        EXPECT_EQ(kin.solve(kin.forward(q), solved), expect) << which << "/" << side;
      }
    }
  // Elbow interior 180 − θa − θb at both edges.
  for (int side = 0; side < 2; ++side) {
    const double interior = l.elbow_interior[side];
    JointAngles q{90.0, (180.0 - interior) / 2.0, (180.0 - interior) / 2.0};
    ASSERT_GE(q.upper, l.upper_arm[0]);
    ASSERT_LE(q.upper, l.upper_arm[1]);
    EXPECT_EQ(kin.check(q), LimitViolation::None) << side;
    q.upper += side == 0 ? eps : -eps;
    EXPECT_EQ(kin.check(q), LimitViolation::ElbowInterior) << side;
  }
}

TEST_F(KinematicsTest, PointsBeyondTheLinksAreUnreachable) {
  JointAngles q;
  EXPECT_EQ(kin.solve({600, 0, 0}, q), LimitViolation::Unreachable);
  EXPECT_EQ(kin.solve({0, 0, 1e9}, q), LimitViolation::Unreachable);
  EXPECT_EQ(kin.solve({std::nan(""), 0, 0}, q), LimitViolation::Unreachable);
  EXPECT_EQ(kin.solve({-200, 0, 0}, q), LimitViolation::Base);  // behind the base
}

TEST_F(KinematicsTest, PaperFrameRoundTrips) {
  const Workcell cell(profile);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, cell.paper_width_mm()), v(0, cell.paper_height_mm());
  for (int i = 0; i < 1000; ++i) {
    const Vec2 p(u(rng), v(rng));
    EXPECT_LT((cell.robot_to_paper(cell.paper_to_robot(p, 3.0)) - p).norm(), 1e-12);
  }
  // Top-left of the drawing is far from the base and on the arm's left.
  const Vec3 tl = cell.paper_to_robot({0, 0});
  EXPECT_DOUBLE_EQ(tl.x(), profile.paper.x_mm[1]);
  EXPECT_DOUBLE_EQ(tl.y(), profile.paper.y_mm[1]);
}

}  // namespace
}  // namespace aisketch
