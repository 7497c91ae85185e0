// Stroke clean-up: gap bridging and double-line merging on hand-made cases (a broken line, a corner,
// a gap too wide, a nearly closed curve, a doubled line, a dash beside its line, lines too far apart,
// a crossing) and on random stroke sets checked against invariants: every point drawn before is drawn
// after, in order; every added step is a bridge within reach; a merged line stays within reach of the
// strokes it came from and they within reach of it; fills are never touched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "planning/double_line_merge.hpp"
#include "planning/gap_bridging.hpp"
#include "planning/polyline_frames.hpp"
#include "planning/stroke_cleanup.hpp"

namespace aisketch {
namespace {

constexpr double kPen = 1.2;

Stroke line(std::vector<Vec2> points) {
  Stroke s;
  s.points = std::move(points);
  return s;
}

Stroke straight(Vec2 a, Vec2 b, int pieces = 4) {
  Stroke s;
  for (int k = 0; k <= pieces; ++k) s.points.push_back(a + (b - a) * (double(k) / pieces));
  return s;
}

double total_length(const std::vector<Stroke>& strokes) {
  double t = 0;
  for (const Stroke& s : strokes) t += s.length();
  return t;
}

double distance_to(const Vec2& p, const Stroke& s) {
  double best = 1e18;
  if (s.points.size() == 1) return (p - s.points.front()).norm();
  const std::size_t n = s.points.size();
  for (std::size_t i = 0; i + 1 < n + (s.closed ? 1 : 0); ++i) {
    const Vec2 a = s.points[i], b = s.points[(i + 1) % n];
    const Vec2 d = b - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * d - p).norm());
  }
  return best;
}

double distance_to(const Vec2& p, const std::vector<Stroke>& strokes) {
  double best = 1e18;
  for (const Stroke& s : strokes) best = std::min(best, distance_to(p, s));
  return best;
}

bool kept_as_it_was(const Stroke& s, const std::vector<Stroke>& out) {
  return std::find_if(out.begin(), out.end(), [&](const Stroke& x) {
           return x.kind == s.kind && x.closed == s.closed && x.points.size() == s.points.size() &&
                  std::equal(x.points.begin(), x.points.end(), s.points.begin());
         }) != out.end();
}

TEST(GapBridging, ALineBrokenInTwoIsDrawnInOneGo) {
  std::vector<Stroke> s = {straight({10, 10}, {30, 10}),
                           straight({61, 10}, {32, 10})};  // the second one drawn backwards
  const GapBridgeStats st = bridge_gaps(s, kPen, {});
  ASSERT_EQ(st.bridges, 1);
  EXPECT_NEAR(st.bridged_mm, 2.0, 1e-9);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].length(), 20 + 2 + 29, 1e-9);
  for (std::size_t i = 1; i < s[0].points.size(); ++i)
    EXPECT_GT(s[0].points[i].x(), s[0].points[i - 1].x());  // monotone: no back and forth
}

TEST(GapBridging, OnlyEndsThatContinueEachOtherAreBridgedUnlessThePenCoversTheGap) {
  // A right angle with a 2 mm gap: the line does not continue across it.
  std::vector<Stroke> corner = {straight({10, 10}, {30, 10}), straight({32, 10}, {32, 40})};
  EXPECT_EQ(bridge_gaps(corner, kPen, {}).bridges, 0);
  // The same corner with ends 0.4 mm apart: the pen covers the gap, the corner is drawn in one go.
  std::vector<Stroke> tight = {straight({10, 10}, {30, 10}), straight({30.4, 10}, {30.4, 40})};
  EXPECT_EQ(bridge_gaps(tight, kPen, {}).bridges, 1);
  EXPECT_EQ(tight.size(), 1u);
  // Collinear but 4 mm apart: beyond three pen widths.
  std::vector<Stroke> wide = {straight({10, 10}, {30, 10}), straight({34, 10}, {50, 10})};
  EXPECT_EQ(bridge_gaps(wide, kPen, {}).bridges, 0);
  GapBridgeOptions reach;
  reach.max_gap_brushes = 3.5;
  EXPECT_EQ(bridge_gaps(wide, kPen, reach).bridges, 1);
  // Side by side, ends level: the gap runs across both lines' directions.
  std::vector<Stroke> beside = {straight({10, 10}, {30, 10}), straight({10, 12}, {30, 12})};
  EXPECT_EQ(bridge_gaps(beside, kPen, {}).bridges, 0);
}

TEST(GapBridging, ANearlyClosedCurveAndFillsAreLeftAlone) {
  Stroke c;
  for (int k = 0; k <= 40; ++k) {
    const double a = 2 * M_PI * (0.02 + 0.96 * k / 40.0);  // a ring with a gap of 4% (0.75 mm at radius 3)
    c.points.emplace_back(50 + 3 * std::cos(a), 50 + 3 * std::sin(a));
  }
  std::vector<Stroke> ring = {c};
  EXPECT_EQ(bridge_gaps(ring, kPen, {}).bridges, 0);
  Stroke fill = straight({32, 10}, {40, 10});
  fill.kind = StrokeKind::Fill;
  std::vector<Stroke> with_fill = {straight({10, 10}, {31, 10}), fill};
  EXPECT_EQ(bridge_gaps(with_fill, kPen, {}).bridges, 0);
}

TEST(GapBridging, ARowOfDashesBecomesOneStroke) {
  std::vector<Stroke> s;
  for (int k = 0; k < 8; ++k) s.push_back(straight({10.0 + 6 * k, 20}, {14.5 + 6 * k, 20.3}, 2));
  std::shuffle(s.begin(), s.end(), std::mt19937(4));
  const GapBridgeStats st = bridge_gaps(s, kPen, {});
  EXPECT_EQ(st.bridges, 7);
  ASSERT_EQ(s.size(), 1u);
}

// Every input stroke appears whole and in order (or reversed) inside exactly one output stroke, and the
// steps between input strokes are bridges within reach.
TEST(GapBridging, RandomStrokeSetsKeepEveryPointAndAddOnlyShortBridges) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(0, 60), unit(-1, 1), len(0.2, 12);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Stroke> in;
    const int n = 2 + int(rng() % 30);
    for (int i = 0; i < n; ++i) {
      Stroke s;
      Vec2 p(pos(rng), pos(rng)), dir(unit(rng), unit(rng));
      if (dir.norm() < 1e-3) dir = Vec2(1, 0);
      dir.normalize();
      const int pts = 1 + int(rng() % 6);
      s.points.push_back(p);
      for (int k = 1; k < pts; ++k) {
        dir = (dir + 0.4 * Vec2(unit(rng), unit(rng))).normalized();
        p += dir * len(rng) / pts;
        s.points.push_back(p);
      }
      s.closed = rng() % 10 == 0 && pts > 2;
      if (rng() % 8 == 0) s.kind = StrokeKind::Fill;
      in.push_back(s);
    }
    std::vector<Stroke> out = in;
    const GapBridgeStats st = bridge_gaps(out, kPen, {});
    ASSERT_EQ(out.size(), in.size() - std::size_t(st.bridges)) << trial;
    EXPECT_NEAR(total_length(out), total_length(in) + st.bridged_mm, 1e-6) << trial;
    // Locate each input stroke as a contiguous run of an output stroke.
    std::vector<int> found(in.size(), 0);
    for (const Stroke& o : out) {
      std::size_t at = 0;
      while (at < o.points.size()) {
        bool matched = false;
        for (std::size_t i = 0; i < in.size() && !matched; ++i) {
          if (found[i] || in[i].kind != o.kind || in[i].closed != o.closed) continue;
          for (const bool reversed : {false, true}) {
            std::vector<Vec2> p = in[i].points;
            if (reversed) std::reverse(p.begin(), p.end());
            if (at + p.size() > o.points.size()) continue;
            if (!std::equal(p.begin(), p.end(), o.points.begin() + long(at),
                            [](const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-9; }))
              continue;
            if (at > 0) {
              EXPECT_LE((o.points[at] - o.points[at - 1]).norm(), GapBridgeOptions{}.max_gap_brushes * kPen + 1e-9)
                  << trial;
            }
            found[i] = 1;
            at += p.size();
            matched = true;
            break;
          }
        }
        ASSERT_TRUE(matched) << "trial " << trial << ": an output point belongs to no input stroke";
      }
    }
    for (std::size_t i = 0; i < in.size(); ++i)
      EXPECT_TRUE(found[i]) << "trial " << trial << ": stroke " << i << " lost";
    for (const Stroke& s : in)
      if (s.kind == StrokeKind::Fill || s.closed) {
        EXPECT_TRUE(kept_as_it_was(s, out)) << trial;
      }
  }
}

TEST(DoubleLineMerge, ALineDrawnTwiceSideBySideBecomesItsCentreLine) {
  std::vector<Stroke> s = {straight({10, 10}, {40, 10}, 6), straight({10.5, 11.5}, {39, 11.5}, 6)};
  const DoubleLineStats st = merge_double_lines(s, kPen, {});
  EXPECT_EQ(st.merges, 1);
  EXPECT_EQ(st.strokes_removed, 1);
  EXPECT_NEAR(st.merged_mm, 28.5, 0.6);
  ASSERT_EQ(s.size(), 1u);
  for (const Vec2& p : s[0].points)
    if (p.x() > 14 && p.x() < 36) {
      EXPECT_NEAR(p.y(), 10.75, 0.05) << p.transpose();
    }
  EXPECT_NEAR(s[0].points.front().x(), 10.0, 1e-9);
  EXPECT_NEAR(s[0].points.back().x(), 40.0, 1e-9);
}

TEST(DoubleLineMerge, ADashBesideItsLineGoesAndTheLineBendsOnlyThere) {
  std::vector<Stroke> s = {straight({0, 0}, {80, 0}, 8), straight({35, 1.2}, {45, 1.2}, 2)};
  const DoubleLineStats st = merge_double_lines(s, kPen, {});
  EXPECT_EQ(st.merges, 1);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].length(), 80.0, 0.5);
  for (const Vec2& p : s[0].points) {
    if (p.x() < 30 || p.x() > 50) {
      EXPECT_NEAR(p.y(), 0.0, 1e-6);
    }
    if (p.x() > 38 && p.x() < 42) {
      EXPECT_NEAR(p.y(), 0.6, 0.05);
    }
  }
}

TEST(DoubleLineMerge, StrokesToKeepAreNeitherCutNorMoved) {
  const std::vector<Stroke> lips = {straight({10, 10}, {40, 10}, 6), straight({10.5, 11.5}, {39, 11.5}, 6),
                                    straight({10, 30}, {40, 30}, 6), straight({10.5, 31.5}, {39, 31.5}, 6)};
  std::vector<Stroke> s = lips;
  const DoubleLineStats st = merge_double_lines(s, kPen, {}, {1, 1, 0, 0});
  EXPECT_EQ(st.merges, 1);  // only the second pair
  ASSERT_EQ(s.size(), 3u);
  EXPECT_TRUE(kept_as_it_was(lips[0], s));
  EXPECT_TRUE(kept_as_it_was(lips[1], s));
}

TEST(DoubleLineMerge, LinesFartherApartCrossingOrFillsAreLeftAlone) {
  std::vector<Stroke> apart = {straight({10, 10}, {40, 10}), straight({10, 13}, {40, 13})};  // 3 mm > 2.25 pen widths
  EXPECT_EQ(merge_double_lines(apart, kPen, {}).merges, 0);
  std::vector<Stroke> crossing = {straight({10, 10}, {40, 10}), straight({25, 0}, {25, 20})};
  EXPECT_EQ(merge_double_lines(crossing, kPen, {}).merges, 0);
  Stroke fill = straight({10.5, 11.5}, {39, 11.5});
  fill.kind = StrokeKind::Fill;
  std::vector<Stroke> with_fill = {straight({10, 10}, {40, 10}), fill};
  EXPECT_EQ(merge_double_lines(with_fill, kPen, {}).merges, 0);
  EXPECT_EQ(with_fill.size(), 2u);
}

TEST(DoubleLineMerge, AShortDoubledStretchInsideALineIsNotCutOutButOneAtItsEndIs) {
  // The bent line runs 1.5 mm beside the 100 mm one only between x = 47 and 53 (its middle), then
  // turns away: cutting that stretch, shorter than an inside run must be, would split it in two.
  DoubleLineOptions o;
  o.min_inner_run_mm = 12.0;
  Stroke bent = line({{30, 20}, {47, 1.5}, {53, 1.5}, {70, 20}});
  std::vector<Stroke> middle = {straight({0, 0}, {100, 0}, 10), bent};
  EXPECT_EQ(merge_double_lines(middle, kPen, o).merges, 0);
  // The same 6 mm stretch at its end: cut, and the rest of the line kept.
  Stroke hook = line({{30, 20}, {47, 1.5}, {53, 1.5}});
  std::vector<Stroke> end = {straight({0, 0}, {100, 0}, 10), hook};
  const DoubleLineStats st = merge_double_lines(end, kPen, o);
  EXPECT_EQ(st.merges, 1);
  EXPECT_EQ(st.strokes_removed, 0);
  ASSERT_EQ(end.size(), 2u);
  EXPECT_LT(end[1].points.back().y(), 4.0);  // the kept piece still reaches toward the line
  EXPECT_GT(end[1].length(), 20.0);
}

TEST(DoubleLineMerge, RandomStrokeSetsStayWithinReachBothWays) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(0, 40), unit(-1, 1), len(1, 30), off(-2.6, 2.6);
  const DoubleLineOptions o;
  const double reach = o.max_apart_brushes * kPen;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Stroke> in;
    const int n = 2 + int(rng() % 12);
    for (int i = 0; i < n; ++i) {
      Stroke s;
      if (i > 0 && rng() % 2) {  // a copy of an earlier line, shifted sideways and trimmed: a double line
        const Stroke& base = in[rng() % in.size()];
        const Vec2 shift(off(rng), off(rng));
        for (const Vec2& p : base.points) s.points.push_back(p + shift);
        if (s.points.size() > 3 && rng() % 2) s.points.pop_back();
      } else {
        Vec2 p(pos(rng), pos(rng)), dir(unit(rng), unit(rng));
        if (dir.norm() < 1e-3) dir = Vec2(1, 0);
        const int pts = 2 + int(rng() % 5);
        const double l = len(rng);
        s.points.push_back(p);
        for (int k = 1; k < pts; ++k) {
          dir = (dir.normalized() + 0.3 * Vec2(unit(rng), unit(rng))).normalized();
          p += dir * l / pts;
          s.points.push_back(p);
        }
      }
      if (rng() % 10 == 0) s.kind = StrokeKind::Fill;
      in.push_back(s);
    }
    std::vector<Stroke> out = in;
    const DoubleLineStats st = merge_double_lines(out, kPen, o);
    EXPECT_LE(st.merged_mm, total_length(in) + 1e-9);
    EXPECT_LE(total_length(out), total_length(in) + 1e-6) << trial;
    // Nothing leaves the strokes' bounding box (the paper); nothing is drawn where there was no line;
    // no line is left undrawn farther than the reach (plus a leftover piece too short to keep).
    Vec2 lo = Vec2::Constant(1e300), hi = Vec2::Constant(-1e300);
    for (const Stroke& s : in)
      for (const Vec2& p : s.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    for (const Stroke& s : out)
      for (const Vec2& p : s.points)
        ASSERT_TRUE((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all())
            << trial << ": " << p.transpose();
    for (const Stroke& s : out)
      for (const PolylineSample& q : resample_polyline(s.points, s.closed, 0.5))
        ASSERT_LE(distance_to(q.p, in), 0.5 * reach + 0.1) << trial;
    for (const Stroke& s : in)
      for (const PolylineSample& q : resample_polyline(s.points, s.closed, 0.5))
        ASSERT_LE(distance_to(q.p, out), reach + o.min_piece_mm + 0.1) << trial;
    for (const Stroke& s : in)
      if (s.kind == StrokeKind::Fill) {
        EXPECT_TRUE(kept_as_it_was(s, out)) << trial;
      }
  }
}

TEST(StrokeCleanup, FittingDrawsACurveWithFewerVerticesWithinTheTolerance) {
  Stroke arc;
  for (int k = 0; k <= 200; ++k)
    arc.points.emplace_back(50 + 20 * std::cos(k * M_PI / 200), 50 + 20 * std::sin(k * M_PI / 200));
  Stroke loop;
  loop.closed = true;
  for (int k = 0; k < 100; ++k)
    loop.points.emplace_back(100 + 5 * std::cos(k * 2 * M_PI / 100), 50 + 5 * std::sin(k * 2 * M_PI / 100));
  Stroke dot = line({{10, 10}, {10.05, 10}});
  std::vector<Stroke> s = {arc, loop, dot};
  StrokeCleanupOptions o;
  o.mode = CleanupMode::Fit;
  const StrokeCleanupStats st = clean_up_strokes(s, kPen, o);
  EXPECT_EQ(st.strokes_after, 3);
  EXPECT_EQ(st.vertices_before, 201u + 100u + 2u);
  EXPECT_LT(st.vertices_after, 60u);
  EXPECT_EQ(s[0].points.front(), arc.points.front());
  EXPECT_EQ(s[0].points.back(), arc.points.back());
  for (std::size_t i = 0; i < 2; ++i) {
    const Stroke& in = i == 0 ? arc : loop;
    for (const Vec2& p : in.points) EXPECT_LE(distance_to(p, s[i]), o.fit_tolerance_brushes * kPen + 1e-6);
    EXPECT_GE(s[i].points.size(), i == 0 ? 2u : 3u);
  }
  EXPECT_EQ(s[2].points.size(), 2u);
  // A stroke to keep as traced keeps every vertex.
  std::vector<Stroke> kept = {arc, loop};
  clean_up_strokes(kept, kPen, o, [&](const Stroke& x) { return x.closed; });
  EXPECT_LT(kept[0].points.size(), arc.points.size());
  EXPECT_EQ(kept[1].points.size(), loop.points.size());
}

// The chord limit (off by default) keeps more vertices on a plain sketch's tight curve; where the
// features are known it never applies. Either way the fit stays within the tolerance.
TEST(StrokeCleanup, AChordLimitKeepsMoreVerticesOnAPlainSketchsTightCurve) {
  Stroke eye;  // half an eye's outline, radius 3 mm
  for (int k = 0; k <= 60; ++k)
    eye.points.emplace_back(50 + 3 * std::cos(k * M_PI / 60), 50 + 3 * std::sin(k * M_PI / 60));
  StrokeCleanupOptions o;
  o.mode = CleanupMode::Fit;
  EXPECT_EQ(o.fit_chord_ratio, 0.0) << "off by default";
  std::vector<Stroke> plain = {eye}, parsed = {eye}, limited = {eye}, limited_parsed = {eye};
  clean_up_strokes(plain, kPen, o);
  clean_up_strokes(parsed, kPen, o, [](const Stroke&) { return false; });  // features known: this one is not one
  EXPECT_EQ(plain[0].points.size(), parsed[0].points.size());
  o.fit_chord_ratio = 0.04;
  clean_up_strokes(limited, kPen, o);
  clean_up_strokes(limited_parsed, kPen, o, [](const Stroke&) { return false; });
  EXPECT_GT(limited[0].points.size(), plain[0].points.size() + 4);
  EXPECT_EQ(limited_parsed[0].points.size(), parsed[0].points.size());
  for (const Stroke* s : {&plain[0], &parsed[0], &limited[0], &limited_parsed[0]})
    for (const Vec2& p : eye.points) EXPECT_LE(distance_to(p, *s), o.fit_tolerance_brushes * kPen + 1e-6);
}

TEST(StrokeCleanup, RandomStrokesFitWithinTheToleranceAndKeepTheirEnds) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> pos(0, 60), step(-0.6, 0.6);
  StrokeCleanupOptions o;
  o.mode = CleanupMode::Fit;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Stroke> in(1 + rng() % 6);
    for (Stroke& s : in) {
      Vec2 p(pos(rng), pos(rng));
      const int n = 1 + int(rng() % 80);
      for (int k = 0; k < n; ++k) s.points.push_back(p += Vec2(step(rng) + 0.3, step(rng)));
      s.closed = n > 3 && rng() % 5 == 0;
      if (rng() % 6 == 0) s.kind = StrokeKind::Fill;
    }
    std::vector<Stroke> out = in;
    clean_up_strokes(out, kPen, o);
    ASSERT_EQ(out.size(), in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      EXPECT_LE(out[i].points.size(), in[i].points.size());
      EXPECT_EQ(out[i].closed, in[i].closed);
      EXPECT_EQ(out[i].kind, in[i].kind);
      if (!in[i].closed) {
        EXPECT_EQ(out[i].points.front(), in[i].points.front()) << trial;
        EXPECT_EQ(out[i].points.back(), in[i].points.back()) << trial;
      }
      for (const Vec2& p : in[i].points)
        ASSERT_LE(distance_to(p, out[i]), o.fit_tolerance_brushes * kPen + 1e-3) << trial;
    }
  }
}

TEST(StrokeCleanup, ModesParseByNameAndEachRunsOnlyItsSteps) {
  for (const std::string& name : cleanup_mode_names()) EXPECT_EQ(to_string(parse_cleanup_mode(name)), name);
  EXPECT_THROW(parse_cleanup_mode("merge+bridge"), std::invalid_argument);
  EXPECT_EQ(to_string(kDefaultCleanup), "auto");
  const std::vector<Stroke> doubled_and_broken = {
      straight({10, 10}, {40, 10}, 6), straight({10.5, 11.5}, {39, 11.5}, 6), straight({41.5, 10}, {60, 10})};
  auto run = [&](CleanupMode m) {
    std::vector<Stroke> s = doubled_and_broken;
    StrokeCleanupOptions o;
    o.mode = m;
    const StrokeCleanupStats st = clean_up_strokes(s, kPen, o);
    EXPECT_EQ(st.strokes_before, 3);
    EXPECT_EQ(st.strokes_after, int(s.size()));
    return st;
  };
  EXPECT_EQ(run(CleanupMode::None).strokes_after, 3);
  EXPECT_EQ(run(CleanupMode::Merge).merge.merges, 1);
  EXPECT_EQ(run(CleanupMode::Merge).bridge.bridges, 0);
  EXPECT_EQ(run(CleanupMode::Bridge).merge.merges, 0);
  EXPECT_EQ(run(CleanupMode::Fit).strokes_after, 3);
  EXPECT_LT(run(CleanupMode::Fit).vertices_after, run(CleanupMode::Fit).vertices_before);
  EXPECT_EQ(run(CleanupMode::Bridge).vertices_after, run(CleanupMode::Bridge).vertices_before);
  const StrokeCleanupStats all = run(CleanupMode::All);
  EXPECT_EQ(all.merge.merges, 1);
  EXPECT_EQ(all.bridge.bridges, 1);
  EXPECT_EQ(all.strokes_after, 1);
  EXPECT_LT(all.pen_down_after_mm, all.pen_down_before_mm);
  // Auto: everything where the features are known, no merging in a plain sketch.
  std::vector<Stroke> plain = doubled_and_broken, ranked = doubled_and_broken;
  StrokeCleanupOptions automatic;
  const StrokeCleanupStats p = clean_up_strokes(plain, kPen, automatic);
  EXPECT_EQ(p.mode, CleanupMode::BridgeFit);
  EXPECT_EQ(p.merge.merges, 0);
  EXPECT_EQ(p.bridge.bridges, 1);
  const StrokeCleanupStats r = clean_up_strokes(ranked, kPen, automatic, [](const Stroke&) { return false; });
  EXPECT_EQ(r.mode, CleanupMode::All);
  EXPECT_EQ(r.merge.merges, 1);
}

}  // namespace
}  // namespace aisketch
