// The stroke extractors end to end: lines and marks split without loss, a filled disc covered by one
// path, a ring's hole left white, free tips pulled in, and every bad sketch of the issue (empty, all
// ink, one-pixel lines, ink on the border, a self-touching loop, pin-holes, 10,000 specks) giving a
// valid result for every extractor.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <random>

#include <opencv2/imgproc.hpp>

#include "core/ink_mask.hpp"
#include "core/input_error.hpp"
#include "planning/fidelity.hpp"
#include "planning/ink_split.hpp"
#include "planning/mark_fill.hpp"
#include "planning/medial_axis.hpp"
#include "planning/raster_input.hpp"
#include "planning/stroke_extractor.hpp"
#include "planning/stroke_renderer.hpp"
#include "tests/support/synthetic_sketches.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

// Ink 255 on 0, at 0.1 mm per pixel.
SketchRaster raster(const cv::Mat& ink) {
  SketchRaster r;
  r.ink = ink;
  r.mm_per_px = 0.1;
  return r;
}

cv::Mat blank(int w = 300, int h = 240) { return cv::Mat::zeros(h, w, CV_8UC1); }

double covered(const cv::Mat& region, const cv::Mat& drawn) {
  return double(cv::countNonZero(region & drawn)) / std::max(1, cv::countNonZero(region));
}

cv::Mat render(const std::vector<Stroke>& strokes, const SketchRaster& r, double pen_width_mm) {
  return render_ink(strokes, RenderFrame{r.ink.size(), 1.0 / r.mm_per_px, r.origin_mm}, pen_width_mm);
}

void expect_valid(const std::vector<Stroke>& strokes, const SketchRaster& r, const std::string& what) {
  const double w = r.ink.cols * r.mm_per_px, h = r.ink.rows * r.mm_per_px;
  for (const Stroke& s : strokes) {
    ASSERT_FALSE(s.points.empty()) << what;
    for (const Vec2& p : s.points) {
      ASSERT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y())) << what;
      EXPECT_TRUE(p.x() >= -0.1 && p.y() >= -0.1 && p.x() <= w + 0.1 && p.y() <= h + 0.1)
          << what << ": " << p.transpose();
    }
  }
}

TEST(InkSplit, DiscsAreMarksLinesAndThickBarsStayLinesAndNothingIsLost) {
  cv::Mat ink = blank(400, 300);
  cv::circle(ink, {80, 80}, 30, 255, cv::FILLED);  // a black mark
  cv::line(ink, {150, 20}, {380, 40}, 255, 4);     // a line thinner than the pen
  cv::line(ink, {150, 200}, {390, 210}, 255, 34);  // a thick but long bar
  const InkSplit s = split_ink(ink, 12.0);
  EXPECT_EQ(s.mark_count, 1);
  EXPECT_EQ(s.marks.at<uchar>(80, 80), 255);
  EXPECT_EQ(s.marks.at<uchar>(30, 260), 0);
  EXPECT_EQ(s.marks.at<uchar>(205, 270), 0) << "an elongated bar keeps its centre line";
  EXPECT_EQ(cv::countNonZero(s.lines & s.marks), 0);
  EXPECT_EQ(cv::countNonZero((s.lines | s.marks) != ink), 0) << "lines and marks are the ink, no more, no less";
  EXPECT_EQ(split_ink(blank(), 12.0).mark_count, 0);
}

TEST(MarkFill, ADiscIsCoveredByOneFillPathThatStaysInside) {
  for (const int radius : {12, 25, 60}) {
    cv::Mat ink = blank(200, 200);
    cv::circle(ink, {100, 100}, radius, 255, cv::FILLED);
    const SketchRaster r = raster(ink);
    MarkFillStats stats;
    const auto strokes = fill_marks(ink, r, MarkFillOptions{1.2, 0.8, 0.5}, &stats);
    ASSERT_EQ(strokes.size(), 1u) << "radius " << radius << ": one lift per mark";
    EXPECT_EQ(strokes[0].kind, StrokeKind::Fill);
    EXPECT_EQ(stats.raster_fallbacks, 0);
    const cv::Mat drawn = render(strokes, r, 1.2);
    cv::Mat grown;
    cv::dilate(drawn, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
    EXPECT_GT(covered(ink, grown), 0.99) << "radius " << radius;
    cv::Mat outside_tolerance;
    cv::dilate(ink, outside_tolerance, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    EXPECT_EQ(cv::countNonZero(drawn & ~outside_tolerance), 0)
        << "radius " << radius << ": no ink beyond 2 px of the mark";
  }
}

TEST(MarkFill, ARingIsFilledAndItsHoleLeftWhite) {
  cv::Mat ink = blank(240, 240);
  cv::circle(ink, {120, 120}, 90, 255, cv::FILLED);
  cv::circle(ink, {120, 120}, 30, 0, cv::FILLED);
  const SketchRaster r = raster(ink);
  MarkFillStats stats;
  const auto strokes = fill_marks(ink, r, MarkFillOptions{}, &stats);
  ASSERT_FALSE(strokes.empty());
  const cv::Mat drawn = render(strokes, r, 1.2);
  cv::Mat grown;
  cv::dilate(drawn, grown, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
  EXPECT_GT(covered(ink, grown), 0.98);
  cv::Mat hole = blank(240, 240);
  cv::circle(hole, {120, 120}, 27, 255, cv::FILLED);
  EXPECT_EQ(cv::countNonZero(drawn & hole), 0) << "the hole stays paper";
  EXPECT_LE(strokes.size(), 3u);
}

TEST(StrokeExtractor, FillsRecoverBlackMarksAndTipsStopAtTheInk) {
  cv::Mat ink = blank(400, 300);
  cv::circle(ink, {100, 100}, 40, 255, cv::FILLED);
  cv::line(ink, {200, 50}, {380, 60}, 255, 10);  // 1 mm: a line a little under the pen's width
  const SketchRaster r = raster(ink);
  StrokeExtractorOptions thinning, fills;
  thinning.method = ExtractorMethod::Thinning;
  fills.method = ExtractorMethod::Fills;
  ExtractionStats stats;
  const auto a = extract_strokes(r, thinning);
  const auto b = extract_strokes(r, fills, &stats);
  EXPECT_EQ(stats.fill_strokes, 1);
  EXPECT_EQ(stats.marks.marks, 1);
  const Fidelity fa = measure_fidelity(r, a, 1.2), fb = measure_fidelity(r, b, 1.2);
  EXPECT_GT(fb.recall, fa.recall + 0.2) << "the disc is filled, not drawn as a dot";
  EXPECT_GT(fb.f_score, 0.95);
  EXPECT_GT(fb.precision, fa.precision) << "the line's end caps no longer overshoot";
  EXPECT_EQ(stats.trail_floor, 2u);
  EXPECT_THROW(parse_extractor_method("nonsense"), std::invalid_argument);
  for (const std::string& name : extractor_method_names()) EXPECT_EQ(to_string(parse_extractor_method(name)), name);
}

TEST(StrokeExtractor, ALineRunningIntoAMarkGoesOnIntoItsFillWithoutALift) {
  cv::Mat ink = blank(400, 300);
  cv::circle(ink, {100, 150}, 40, 255, cv::FILLED);
  cv::line(ink, {135, 150}, {380, 120}, 255, 8);  // an eye's pupil and the line leading to it
  const SketchRaster r = raster(ink);
  StrokeExtractorOptions fills;
  fills.method = ExtractorMethod::Fills;
  ExtractionStats stats;
  const auto strokes = extract_strokes(r, fills, &stats);
  EXPECT_EQ(stats.lines_into_fills, 1);
  ASSERT_EQ(strokes.size(), 1u) << "one lift for the line and its mark";
  const Fidelity f = measure_fidelity(r, strokes, 1.2);
  EXPECT_GT(f.recall, 0.98);
  EXPECT_GT(f.f_score, 0.95);
}

// Both CGAL sources of the centre lines: the segment Voronoi diagram ("medial") and the straight skeleton.
class MedialAxisSources : public ::testing::TestWithParam<std::string> {};

TEST_P(MedialAxisSources, ThickShapesGiveTheirCentreLinesWithoutSpursAndJunctionsAsOneNode) {
  const std::string method = GetParam();
  const auto extract = [&](const cv::Mat& ink, ExtractionStats* stats = nullptr) {
    StrokeExtractorOptions o;
    o.method = parse_extractor_method(method);
    return extract_strokes(raster(ink), o, stats);
  };
  cv::Mat bar = blank(400, 200);
  cv::line(bar, {40, 100}, {360, 100}, 255, 9);
  ExtractionStats bar_stats;
  const auto one = extract(bar, &bar_stats);
  EXPECT_EQ(bar_stats.medial_fallbacks, 0) << "the bar's outline goes to CGAL, not to thinning";
  ASSERT_EQ(one.size(), 1u) << "a straight bar is one stroke: no spurs at its ends";
  const double length = one[0].length();
  EXPECT_GT(length, 29.0);  // 32 mm between the round caps' centres, ends a half width in
  EXPECT_LT(length, 33.0);
  for (const Vec2& p : one[0].points) EXPECT_NEAR(p.y(), 10.05, 0.2) << "on the centre line";

  cv::Mat plus = blank(300, 300);
  cv::line(plus, {30, 150}, {270, 150}, 255, 9);
  cv::line(plus, {150, 30}, {150, 270}, 255, 9);
  MedialAxisOptions source;
  source.source = method == "medial" ? MedialAxisSource::segment_voronoi : MedialAxisSource::straight_skeleton;
  MedialAxis axis = medial_axis(raster(plus), source);
  std::vector<int> degree(axis.graph.nodes.size(), 0);
  for (const auto& e : axis.graph.edges) ++degree[std::size_t(e.a)], ++degree[std::size_t(e.b)];
  EXPECT_EQ(std::count(degree.begin(), degree.end(), 4), 1) << "the crossing is one node";
  EXPECT_EQ(axis.graph.edges.size(), 4u);
  ExtractionStats stats;
  EXPECT_EQ(extract(plus, &stats).size(), 2u) << "two straight trails through the crossing";

  cv::Mat ring = blank(300, 300);
  cv::circle(ring, {150, 150}, 100, 255, 9);
  const auto loop = extract(ring);
  ASSERT_EQ(loop.size(), 1u);
  EXPECT_TRUE(loop[0].closed);
  EXPECT_NEAR(loop[0].length(), 2 * CV_PI * 10.0, 0.5);
}

// A brush line that tapers to a hairline: its outline has no width left along the hair, so the
// centre line stops where the hair starts; the free end follows the ink on to a pen radius
// short of its end, also round a bend.
TEST_P(MedialAxisSources, FreeEndsFollowTaperingTipsToAPenRadiusShortOfTheirEnd) {
  for (const bool bent : {false, true}) {
    cv::Mat ink = blank(300, 200);
    cv::line(ink, {40, 100}, {200, 100}, 255, 7);
    // Straight: a one-pixel hair. Bent: a two-pixel one (a bent one-pixel hair has a needle for an
    // outline, which CGAL cannot take; that component is thinned instead).
    std::vector<cv::Point> tail{{200, 100}, {205, 100}, {210, 99}, {214, 97}};
    if (!bent) tail = {{200, 100}, {215, 100}};
    cv::polylines(ink, tail, false, 255, bent ? 2 : 1);
    const cv::Point tip = tail.back();
    StrokeExtractorOptions o;
    o.method = parse_extractor_method(GetParam());
    o.pen_width_mm = 0.4;  // 4 px: radius 2
    ExtractionStats stats;
    const auto strokes = extract_strokes(raster(ink), o, &stats);
    EXPECT_EQ(stats.medial_fallbacks, 0) << "bent " << bent;
    ASSERT_EQ(strokes.size(), 1u) << "bent " << bent;
    double nearest = 1e9;
    Vec2 end_px;
    for (const Vec2& end : {strokes[0].points.front(), strokes[0].points.back()}) {
      const double d = (end / 0.1 - Vec2(tip.x + 0.5, tip.y + 0.5)).norm();
      if (d < nearest) nearest = d, end_px = end / 0.1;
    }
    EXPECT_LT(nearest, 2.0 + 1.5) << "bent " << bent << ": an end within a pen radius (and a step) of the hair's end";
    EXPECT_NE(ink.at<uchar>(int(end_px.y()), int(end_px.x())), 0)
        << "bent " << bent << ": the end is on the ink, not past it";
  }
}

INSTANTIATE_TEST_SUITE_P(CentreLines, MedialAxisSources, ::testing::Values("medial", "skeleton"));

TEST(StrokeExtractor, BadSketchesGiveValidResultsForEveryExtractor) {
  std::vector<std::pair<std::string, cv::Mat>> cases;
  cases.emplace_back("empty", blank());
  cases.emplace_back("all ink", cv::Mat(240, 300, CV_8UC1, cv::Scalar(255)));
  cv::Mat thin = blank();
  cv::line(thin, {10, 10}, {290, 200}, 255, 1);
  cv::line(thin, {10, 200}, {290, 10}, 255, 1);
  cases.emplace_back("one-pixel lines", thin);
  cv::Mat border = blank();
  cv::rectangle(border, {0, 0}, {299, 239}, 255, 3);
  cv::circle(border, {0, 120}, 40, 255, cv::FILLED);
  cases.emplace_back("ink on the border", border);
  cv::Mat eight = blank();
  cv::circle(eight, {100, 120}, 50, 255, 3);
  cv::circle(eight, {200, 120}, 50, 255, 3);
  cases.emplace_back("self-touching loop", eight);
  cv::Mat holes = blank();
  cv::circle(holes, {150, 120}, 90, 255, cv::FILLED);
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) holes.at<uchar>(int(30 + rng() % 180), int(60 + rng() % 180)) = 0;
  cases.emplace_back("pin-holes", holes);
  cv::Mat specks = cv::Mat::zeros(1000, 1000, CV_8UC1);
  for (int y = 5; y < 1000; y += 10)
    for (int x = 5; x < 1000; x += 10) specks.at<uchar>(y, x) = 255;  // 10,000 one-pixel specks
  cases.emplace_back("10000 specks", specks);
  for (const auto& [what, ink] : cases) {
    for (const std::string method : {"thinning", "fills", "medial", "skeleton", "paper"}) {
      for (const int speckle : {0, 3}) {
        StrokeExtractorOptions o;
        o.method = parse_extractor_method(method);
        o.speckle_px = speckle;
        ExtractionStats stats;
        const auto t0 = std::chrono::steady_clock::now();
        const auto strokes = extract_strokes(raster(ink), o, &stats);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const std::string label = what + " / " + method + " / speckle " + std::to_string(speckle);
        expect_valid(strokes, raster(ink), label);
        EXPECT_LT(s, 30.0) << label;
        if (what == "empty") {
          EXPECT_TRUE(strokes.empty()) << label;
        }
        if (what == "10000 specks") {
          EXPECT_EQ(stats.specks_removed, speckle > 1 ? 10000 : 0) << label;
        }
        if (what == "10000 specks" && speckle > 1) {
          EXPECT_TRUE(strokes.empty()) << label;
        }
        if (what != "empty" && !(what == "10000 specks" && speckle > 1)) {
          EXPECT_FALSE(strokes.empty()) << label;
        }
        if ((method == "fills" || method == "medial" || method == "skeleton") &&
            (what == "all ink" || what == "pin-holes")) {
          EXPECT_GT(stats.fill_strokes, 0) << label;
        }
      }
    }
  }
}

TEST(StrokeExtractor, TheCentreLineExtractorsReportTheirComponentsAndStopWhenTold) {
  std::mt19937 rng(31);
  for (const ExtractorMethod method : {ExtractorMethod::Medial, ExtractorMethod::Skeleton}) {
    cv::Mat ink = blank(400, 300);
    for (int i = 0; i < 25; ++i) {
      const cv::Point a(std::uniform_int_distribution<int>(10, 390)(rng),
                        std::uniform_int_distribution<int>(10, 290)(rng));
      cv::line(ink, a,
               a + cv::Point(std::uniform_int_distribution<int>(-40, 40)(rng),
                             std::uniform_int_distribution<int>(-40, 40)(rng)),
               255, 3);
    }
    cv::Mat labels;
    const std::size_t components = std::size_t(cv::connectedComponents(ink, labels, 8)) - 1;
    StrokeExtractorOptions o;
    o.method = method;
    std::vector<std::pair<std::size_t, std::size_t>> heard;
    o.progress = [&](std::size_t done, std::size_t total) { heard.emplace_back(done, total); };
    const auto strokes = extract_strokes(raster(ink), o);
    EXPECT_FALSE(strokes.empty());
    ASSERT_FALSE(heard.empty());
    for (std::size_t k = 0; k < heard.size(); ++k) {
      EXPECT_LT(heard[k].first, heard[k].second);
      if (k > 0) {
        EXPECT_GE(heard[k].first, heard[k - 1].first);
      }
    }
    // The line ink is every component here (no marks at this width).
    EXPECT_EQ(heard.back().second, components) << to_string(method);
    // A callback that throws stops the extraction.
    o.progress = [](std::size_t done, std::size_t) {
      if (done >= 3) throw std::runtime_error("stop");
    };
    EXPECT_THROW(extract_strokes(raster(ink), o), std::runtime_error);
  }
}

TEST(StrokeExtractor, AHugeSketchIsRefusedFromItsHeaderBeforeDecoding) {
  // A PNG that says 20,000 x 20,000 (400 megapixels): refused from the header, nothing decoded.
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0dIHDR", 8);
  for (const uint32_t v : {20000u, 20000u})
    for (int shift = 24; shift >= 0; shift -= 8) png += char((v >> shift) & 0xff);
  png += std::string("\x08\0\0\0\0\0\0\0\0", 9);
  png += std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  const testing::ScratchDir dir("huge-sketch");
  const std::string path = dir.write("huge.png", png);
  try {
    read_gray_image(path);
    FAIL() << "a 400-megapixel sketch was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("megapixels"), std::string::npos) << e.what();
  }
}

TEST(StrokeExtractor, RandomDrawingsStayOnTheInkAndMeetTheirFloor) {
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    const auto d = testing::random_line_drawing(seed, {320, 260}, 6, 2 + int(seed % 4) * 3);
    const SketchRaster r = raster(ink_mask(d.image, 0.5));
    for (const std::string method : {"thinning", "fills", "medial", "skeleton"}) {
      const double line_mm = (2 + int(seed % 4) * 3) * r.mm_per_px;
      StrokeExtractorOptions o;
      o.method = parse_extractor_method(method);
      o.pen_width_mm = line_mm;  // a pen as wide as the lines
      ExtractionStats stats;
      const auto strokes = extract_strokes(r, o, &stats);
      expect_valid(strokes, r, method);
      // Below the centre lines' floor only by the lifts that joins and line-into-fill runs saved.
      const std::size_t saved = std::size_t(stats.joins.joins + stats.lines_into_fills);
      EXPECT_GE(strokes.size() + saved, stats.trail_floor) << "seed " << seed << " " << method;
      EXPECT_LE(double(strokes.size() + std::size_t(stats.joins.joins)), 1.05 * double(stats.trail_floor) + 1)
          << "seed " << seed << " " << method;
      EXPECT_GT(measure_fidelity(r, strokes, line_mm).recall, 0.9) << "seed " << seed << " " << method;
    }
  }
}

}  // namespace
}  // namespace aisketch
