// kinematics/paper_plane: the fit recovers random planes from 3 or 4 touched spots (exactly through
// 3, least squares through 4 with the residual reported), refuses spots that span too little, lie on
// one line or describe too steep a paper; the workcell then maps the paper onto that plane.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/paper_plane.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/workcell.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {

TEST(PaperPlane, RecoversRandomPlanesFromTheProbeSpots) {
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  std::mt19937 rng(39);
  std::uniform_real_distribution<double> z0(-3, 3), slope(-0.05, 0.05), noise(-0.3, 0.3);
  for (int i = 0; i < 200; ++i) {
    PaperArea truth = profile.paper;
    truth.z_mm = z0(rng), truth.slope_x = slope(rng), truth.slope_y = slope(rng);
    const int count = 3 + i % 2;
    std::vector<Vec3> touched = plane_probe_points(profile.paper, count);
    for (Vec3& p : touched) p.z() = truth.z_at(p.x(), p.y());
    const PaperPlaneFit exact = fit_paper_plane(touched, profile.paper);
    EXPECT_NEAR(exact.z_mm, truth.z_mm, 1e-9) << i;
    EXPECT_NEAR(exact.slope_x, truth.slope_x, 1e-9) << i;
    EXPECT_NEAR(exact.slope_y, truth.slope_y, 1e-9) << i;
    EXPECT_LT(exact.max_residual_mm, 1e-9) << i;
    // An uneven paper under 4 spots: the residual says by how much, never more than the bumps.
    if (count == 4) {
      double bump = 0;
      for (Vec3& p : touched) {
        const double e = noise(rng);
        p.z() += e;
        bump = std::max(bump, std::abs(e));
      }
      const PaperPlaneFit fit = fit_paper_plane(touched, profile.paper);
      EXPECT_LE(fit.max_residual_mm, 2 * bump + 1e-9) << i;
      EXPECT_GT(fit.max_residual_mm, 0.0) << i;
    }
  }
}

TEST(PaperPlane, RefusesSpotsThatCannotFixAPlane) {
  const PaperArea paper = load_robot_profile(testing::default_profile()).paper;
  auto refused = [&](const std::vector<Vec3>& pts, const std::string& says) {
    try {
      fit_paper_plane(pts, paper);
      ADD_FAILURE() << "accepted; expected: " << says;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused({{200, 0, 0}, {250, 50, 0}}, "at least 3");
  refused({{200, 0, 0}, {210, 5, 0}, {205, 30, 0}}, "span");
  refused({{150, -60, 0}, {210, 0, 0}, {270, 60.5, 0}}, "one line");
  refused({{145, 65, 0}, {275, 65, 40}, {275, -65, 40}}, "tilts");
  refused({{145, 65, 0}, {275, 65, std::nan("")}, {275, -65, 0}}, "finite");
}

TEST(PaperPlane, TheWorkcellPutsThePaperOnItsPlane) {
  RobotProfile profile = load_robot_profile(testing::default_profile());
  profile.paper.z_mm = 1.0, profile.paper.slope_x = 0.02, profile.paper.slope_y = -0.01;
  const Workcell cell(profile);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, cell.paper_width_mm()), v(0, cell.paper_height_mm()), h(0, 10);
  for (int i = 0; i < 100; ++i) {
    const Vec2 uv(u(rng), v(rng));
    const double above = h(rng);
    const Vec3 p = cell.paper_to_robot(uv, above);
    EXPECT_NEAR(p.z(), 1.0 + 0.02 * (p.x() - 210.0) - 0.01 * p.y() + above, 1e-9);
    EXPECT_NEAR(cell.height_above_paper(p), above, 1e-9);
    EXPECT_LT((cell.robot_to_paper(p) - uv).norm(), 1e-9);
    EXPECT_GE(p.z() - above, profile.paper.z_min() - 1e-9);
    EXPECT_LE(p.z() - above, profile.paper.z_max() + 1e-9);
  }
}

}  // namespace aisketch
