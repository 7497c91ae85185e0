#include "solvers/topp/joint_path.hpp"

#include <stdexcept>
#include <string>

namespace aisketch {

JointPath joint_path(const SampledPath& path, const Workcell& cell, const UarmKinematics& kin, double height) {
  JointPath j;
  const std::size_t n = path.p.size();
  j.s = path.s;
  j.q.resize(n);
  j.dq.assign(n, Eigen::Vector3d::Zero());
  j.ddq.assign(n, Eigen::Vector3d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const auto q = kin.inverse(cell.paper_to_robot(path.p[i], height));
    if (!q) throw std::invalid_argument("path point " + std::to_string(i) + " is out of the arm's reach");
    j.q[i] = Eigen::Vector3d(q->base, q->lower, q->upper);
  }
  if (n < 2) return j;
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || i + 1 == n) {
      const std::size_t a = i == 0 ? 0 : n - 2, b = a + 1;
      j.dq[i] = (j.q[b] - j.q[a]) / (j.s[b] - j.s[a]);
      continue;
    }
    const double h1 = j.s[i] - j.s[i - 1], h2 = j.s[i + 1] - j.s[i];
    j.dq[i] = (j.q[i + 1] - j.q[i - 1]) / (h1 + h2);
    j.ddq[i] = 2.0 * ((j.q[i + 1] - j.q[i]) / h2 - (j.q[i] - j.q[i - 1]) / h1) / (h1 + h2);
  }
  if (n > 2) {
    j.ddq[0] = j.ddq[1];
    j.ddq[n - 1] = j.ddq[n - 2];
  }
  return j;
}

}  // namespace aisketch
