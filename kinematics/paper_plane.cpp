#include "kinematics/paper_plane.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aisketch {

namespace {

constexpr double kMinSpanMm = 40.0;  // the touched points must spread this far in x and in y
constexpr double kMaxSlope = 0.2;    // robot_profile.cpp accepts no steeper paper

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f mm", v);
  return buf;
}

}  // namespace

PaperPlaneFit fit_paper_plane(const std::vector<Vec3>& touched, const PaperArea& paper) {
  if (touched.size() < 3)
    throw std::invalid_argument("a plane needs at least 3 touched points, got " + std::to_string(touched.size()));
  const double cx = 0.5 * (paper.x_mm[0] + paper.x_mm[1]), cy = 0.5 * (paper.y_mm[0] + paper.y_mm[1]);
  double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
  for (const Vec3& p : touched) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw std::invalid_argument("a touched point is not a finite position");
    x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
    y_lo = std::min(y_lo, p.y()), y_hi = std::max(y_hi, p.y());
  }
  if (x_hi - x_lo < kMinSpanMm || y_hi - y_lo < kMinSpanMm) {
    throw std::invalid_argument("the touched points span " + mm(x_hi - x_lo) + " in x and " + mm(y_hi - y_lo) +
                                " in y; touch spots at least " + mm(kMinSpanMm) +
                                " apart both ways, near the paper's corners");
  }
  // z = z0 + sx (x − cx) + sy (y − cy), least squares.
  Eigen::MatrixXd a(Eigen::Index(touched.size()), 3);
  Eigen::VectorXd b(Eigen::Index(touched.size()));
  for (std::size_t i = 0; i < touched.size(); ++i) {
    a.row(Eigen::Index(i)) << 1.0, touched[i].x() - cx, touched[i].y() - cy;
    b(Eigen::Index(i)) = touched[i].z();
  }
  // Points nearly on one line leave the plane's tilt across that line undetermined: their spread across
  // the line that fits them best must reach a quarter of the required span.
  Eigen::Vector2d mean(0, 0);
  for (const Vec3& p : touched) mean += Eigen::Vector2d(p.x(), p.y());
  mean /= double(touched.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Vec3& p : touched) {
    const Eigen::Vector2d d = Eigen::Vector2d(p.x(), p.y()) - mean;
    cov += d * d.transpose();
  }
  cov /= double(touched.size());
  const double across = std::sqrt(std::max(0.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov).eigenvalues()(0)));
  if (across < 0.25 * kMinSpanMm)
    throw std::invalid_argument("the touched points lie nearly on one line; touch spots at three corners of the paper");
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
  PaperPlaneFit fit;
  fit.z_mm = c(0), fit.slope_x = c(1), fit.slope_y = c(2);
  for (const Vec3& p : touched) {
    const double r = std::abs(p.z() - (fit.z_mm + fit.slope_x * (p.x() - cx) + fit.slope_y * (p.y() - cy)));
    fit.max_residual_mm = std::max(fit.max_residual_mm, r);
  }
  fit.tilt_deg = std::atan(std::hypot(fit.slope_x, fit.slope_y)) * 180.0 / M_PI;
  if (std::abs(fit.slope_x) > kMaxSlope || std::abs(fit.slope_y) > kMaxSlope) {
    char buf[160];
    std::snprintf(buf, sizeof(buf),
                  "the paper tilts %.1f degrees (slopes %.3f, %.3f): lay it flatter, at most %.3f mm per mm",
                  fit.tilt_deg, fit.slope_x, fit.slope_y, kMaxSlope);
    throw std::invalid_argument(buf);
  }
  return fit;
}

std::vector<Vec3> plane_probe_points(const PaperArea& paper, int count, double inset_mm) {
  const double x_far = paper.x_mm[1] - inset_mm, x_near = paper.x_mm[0] + inset_mm;
  const double y_left = paper.y_mm[1] - inset_mm, y_right = paper.y_mm[0] + inset_mm;
  std::vector<Vec3> pts{{x_far, y_left, 0.0}, {x_far, y_right, 0.0}, {x_near, y_left, 0.0}};
  if (count >= 4) pts.emplace_back(x_near, y_right, 0.0);
  for (Vec3& p : pts) p.z() = paper.z_at(p.x(), p.y());
  return pts;
}

}  // namespace aisketch
