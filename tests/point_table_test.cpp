// PointTable (solvers/point_table.hpp) against std::map on many random point sets: every point gets
// the index of its first insertion, points never inserted are not found, −0 and +0 are one point,
// and growing the table keeps every index.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "solvers/point_table.hpp"

namespace aisketch {
namespace {

TEST(PointTable, AgreesWithAnOrderedMapOnRandomPointSets) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 30; ++trial) {
    PointTable table;
    std::map<PointKey, std::size_t> ref;
    const int n = 1 + int(rng() % 3000);
    std::uniform_int_distribution<int> grid(0, 40);  // many repeats, and round coordinates
    std::uniform_real_distribution<double> u(-300.0, 300.0);
    std::vector<Vec2> asked;
    for (int i = 0; i < n; ++i) {
      const Vec2 p = rng() % 2 ? Vec2(grid(rng) * 0.5, grid(rng) * 0.25) : Vec2(u(rng), u(rng));
      const auto [index, added] = table.insert(p);
      const auto [it, ref_added] = ref.try_emplace(point_key(p), ref.size());
      EXPECT_EQ(added, ref_added);
      EXPECT_EQ(index, it->second);
      asked.push_back(p);
    }
    EXPECT_EQ(table.size(), ref.size());
    for (const Vec2& p : asked) EXPECT_EQ(table.find(p), ref.at(point_key(p)));
    for (int i = 0; i < 200; ++i) {
      const Vec2 q(u(rng) + 1000.0, u(rng));
      EXPECT_EQ(table.find(q), PointTable::npos);
    }
  }
}

TEST(PointTable, NegativeAndPositiveZeroAreOnePointAndReserveKeepsIndices) {
  PointTable table;
  EXPECT_EQ(table.find(Vec2(0.0, 0.0)), PointTable::npos);
  EXPECT_EQ(table.insert(Vec2(0.0, -0.0)), std::make_pair(std::size_t(0), true));
  EXPECT_EQ(table.insert(Vec2(-0.0, 0.0)), std::make_pair(std::size_t(0), false));
  EXPECT_EQ(table.insert(Vec2(1e-300, 0.0)).first, 1u);  // close is not equal
  table.reserve(10000);
  EXPECT_EQ(table.find(Vec2(0.0, 0.0)), 0u);
  EXPECT_EQ(table.find(Vec2(1e-300, 0.0)), 1u);
  EXPECT_EQ(table.size(), 2u);
}

}  // namespace
}  // namespace aisketch
