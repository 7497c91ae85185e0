// A paper point as an exact hash key: the bits of its two coordinates (−0 and +0 are one point). The
// prepared move costs look up the stroke ends they were prepared for by it.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <utility>

#include "core/geometry.hpp"

namespace aisketch {

using PointKey = std::pair<uint64_t, uint64_t>;

inline PointKey point_key(const Vec2& p) {
  PointKey k;
  const double x = p.x() == 0.0 ? 0.0 : p.x(), y = p.y() == 0.0 ? 0.0 : p.y();
  std::memcpy(&k.first, &x, sizeof x);
  std::memcpy(&k.second, &y, sizeof y);
  return k;
}

struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const {
    return std::size_t(k.first * 0x9E3779B97F4A7C15ull ^ (k.second + 0x7F4A7C159E3779B9ull + (k.first << 6)));
  }
};

}  // namespace aisketch
