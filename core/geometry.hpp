// Vector aliases every stage uses: paper and robot coordinates are millimetres, angles degrees.
#pragma once

#include <Eigen/Core>

namespace aisketch {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

}  // namespace aisketch
