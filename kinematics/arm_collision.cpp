#include "kinematics/arm_collision.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <fcl/fcl.h>

namespace aisketch {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct Named {
  std::string name;
  std::shared_ptr<fcl::CollisionObjectd> object;
};

// A capsule between two points (FCL capsules lie along their local z axis, centred).
fcl::Transform3d segment_pose(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  const Eigen::Vector3d d = b - a;
  tf.translation() = 0.5 * (a + b);
  if (d.norm() > 1e-12)
    tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d.normalized()).toRotationMatrix();
  return tf;
}

}  // namespace

struct ArmCollisionChecker::Impl {
  RobotProfile profile;
  UarmKinematics kin;
  std::vector<Named> obstacles;  // the table last
  explicit Impl(const RobotProfile& p) : profile(p), kin(p) {}

  // Joint positions in the robot frame: shoulder, elbow, wrist, tool head, pen tip.
  std::array<Eigen::Vector3d, 5> joints(const JointAngles& q) const {
    const ArmGeometry& g = profile.geometry;
    const double a = q.lower * kDeg, b = q.upper * kDeg, phi = (q.base - 90.0) * kDeg;
    const Eigen::Vector3d dir(std::cos(phi), std::sin(phi), 0.0);
    auto at = [&](double r, double z) { return Eigen::Vector3d(dir * r + Eigen::Vector3d(0, 0, z)); };
    const double r_s = g.base_to_shoulder_mm, z_s = g.shoulder_height_mm;
    const double r_e = r_s + g.lower_arm_mm * std::cos(a), z_e = z_s + g.lower_arm_mm * std::sin(a);
    const double r_w = r_e + g.upper_arm_mm * std::cos(b), z_w = z_e - g.upper_arm_mm * std::sin(b);
    const double r_t = r_w + g.tool_front_mm;
    return {at(r_s, z_s), at(r_e, z_e), at(r_w, z_w), at(r_t, z_w), at(r_t, z_w - g.tool_height_mm)};
  }
};

ArmCollisionChecker::ArmCollisionChecker(const RobotProfile& profile) : impl_(std::make_unique<Impl>(profile)) {
  for (const Obstacle& o : profile.obstacles) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    std::shared_ptr<fcl::CollisionGeometryd> shape;
    const Eigen::Vector3d lo = o.min_mm, hi = o.max_mm;
    if (o.shape == Obstacle::Shape::Box) {
      shape = std::make_shared<fcl::Boxd>(hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z());
      tf.translation() = 0.5 * (lo + hi);
    } else {
      shape = std::make_shared<fcl::Cylinderd>(o.radius_mm, hi.z() - lo.z());
      tf.translation() = Eigen::Vector3d(o.centre_mm.x(), o.centre_mm.y(), 0.5 * (lo.z() + hi.z()));
    }
    impl_->obstacles.push_back({o.name, std::make_shared<fcl::CollisionObjectd>(shape, tf)});
  }
  // The table: everything below the paper's plane (n·x <= d).
  const PaperArea& paper = profile.paper;
  const Eigen::Vector3d normal = Eigen::Vector3d(-paper.slope_x, -paper.slope_y, 1.0).normalized();
  const Eigen::Vector3d centre(0.5 * (paper.x_mm[0] + paper.x_mm[1]), 0.5 * (paper.y_mm[0] + paper.y_mm[1]),
                               paper.z_mm);
  impl_->obstacles.push_back(
      {"table", std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Halfspaced>(normal, normal.dot(centre)),
                                                        fcl::Transform3d::Identity())});
}

ArmCollisionChecker::ArmCollisionChecker(ArmCollisionChecker&&) noexcept = default;
ArmCollisionChecker::~ArmCollisionChecker() = default;

bool ArmCollisionChecker::has_obstacles() const { return impl_->obstacles.size() > 1; }

std::optional<CollisionHit> ArmCollisionChecker::check(const JointAngles& q) const {
  const auto j = impl_->joints(q);
  const double rl = impl_->profile.link_radius_mm, rp = impl_->profile.pen_radius_mm;
  struct Part {
    const char* name;
    Eigen::Vector3d a, b;
    double radius;
    bool may_touch_table;
  };
  // The pen stops short of its tip by its radius so that touching the paper is not a collision.
  const Eigen::Vector3d tip_top = j[4] + Eigen::Vector3d(0, 0, rp + 0.5);
  const std::array<Part, 4> parts = {{{"lower arm", j[0], j[1], rl, false},
                                      {"upper arm", j[1], j[2], rl, false},
                                      {"tool head", j[2], j[3], rl, false},
                                      {"pen", j[3], tip_top, rp, true}}};
  fcl::CollisionRequestd request;
  for (const Part& p : parts) {
    const double len = (p.b - p.a).norm();
    if (len < 1e-9 && p.radius <= 0) continue;
    fcl::CollisionObjectd link(std::make_shared<fcl::Capsuled>(std::max(p.radius, 1e-3), len), segment_pose(p.a, p.b));
    for (const Named& o : impl_->obstacles) {
      const bool table = &o == &impl_->obstacles.back();
      if (table && p.may_touch_table) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(&link, o.object.get(), request, result) > 0) return CollisionHit{p.name, o.name};
    }
  }
  // The pen itself against obstacles (not the table) down to its tip.
  if (has_obstacles()) {
    fcl::CollisionObjectd tip(std::make_shared<fcl::Sphered>(std::max(rp, 1e-3)),
                              fcl::Transform3d(Eigen::Translation3d(j[4] + Eigen::Vector3d(0, 0, rp))));
    for (std::size_t k = 0; k + 1 < impl_->obstacles.size(); ++k) {
      fcl::CollisionResultd result;
      if (fcl::collide(&tip, impl_->obstacles[k].object.get(), request, result) > 0)
        return CollisionHit{"pen", impl_->obstacles[k].name};
    }
  }
  return std::nullopt;
}

std::optional<CollisionHit> ArmCollisionChecker::check_segment(const Vec3& from, const Vec3& to, double step_mm) const {
  const int n = std::max(1, int(std::ceil((to - from).norm() / std::max(step_mm, 1e-3))));
  for (int i = 0; i <= n; ++i) {
    const Vec3 p = from + (to - from) * (double(i) / n);
    const auto q = impl_->kin.inverse(p);
    if (!q) continue;
    if (auto hit = check(*q)) return hit;
  }
  return std::nullopt;
}

}  // namespace aisketch
