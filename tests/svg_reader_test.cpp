// SVG reading: every path command, shapes, transforms and units, and bad files refused with a reason.
#include <gtest/gtest.h>

#include <numbers>

#include "core/input_error.hpp"
#include "io/svg_reader.hpp"

namespace aisketch {
namespace {

std::string svg(const std::string& body,
                const std::string& attrs = "width=\"100mm\" height=\"50mm\" viewBox=\"0 0 100 50\"") {
  return "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" " + attrs + ">" + body + "</svg>";
}

std::string error_of(const std::string& text) {
  try {
    parse_svg(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

double total_length(const std::vector<Stroke>& s) {
  double t = 0;
  for (const auto& x : s) t += x.length();
  return t;
}

TEST(SvgReader, LinesAndRelativeCommands) {
  const SvgDocument d = parse_svg(svg("<path d=\"M10 10 L20 10 h5 v5 l-5,0 z m 30 0 H 60 V 30\"/>"));
  ASSERT_EQ(d.strokes.size(), 2u);
  EXPECT_TRUE(d.strokes[0].closed);
  EXPECT_EQ(d.strokes[0].points.size(), 5u);
  EXPECT_NEAR(d.strokes[0].length(), 10 + 5 + 5 + 5 + std::hypot(10, 5), 1e-9);
  EXPECT_FALSE(d.strokes[1].closed);
  // m after z is relative to the subpath start (10, 10).
  EXPECT_DOUBLE_EQ(d.strokes[1].points[0].x(), 40);
  EXPECT_DOUBLE_EQ(d.strokes[1].points.back().y(), 30);
  EXPECT_EQ(d.unit, "mm");
  EXPECT_DOUBLE_EQ(d.mm_per_user_unit, 1.0);
}

TEST(SvgReader, CurvesAndArcsAreFlattenedWithinTolerance) {
  // A full circle as two arcs, and as a <circle>: both have length 2πr.
  const SvgDocument a = parse_svg(svg("<path d=\"M 30 25 A 10 10 0 0 1 50 25 A 10 10 0 1 1 30 25\"/>"));
  EXPECT_NEAR(total_length(a.strokes), 2 * std::numbers::pi * 10, 0.05);
  const SvgDocument c = parse_svg(svg("<circle cx=\"40\" cy=\"25\" r=\"10\"/>"));
  ASSERT_EQ(c.strokes.size(), 1u);
  EXPECT_TRUE(c.strokes[0].closed);
  EXPECT_NEAR(c.strokes[0].length(), 2 * std::numbers::pi * 10, 0.05);
  // A cubic approximating a quarter circle (kappa = 0.5523): length ≈ πr/2.
  const double k = 0.5522847498 * 20;
  const SvgDocument q =
      parse_svg(svg("<path d=\"M 20 0 C 20 " + std::to_string(k) + " " + std::to_string(k) + " 20 0 20\"/>"));
  EXPECT_NEAR(total_length(q.strokes), std::numbers::pi * 10, 0.02);
  // Quadratic, smooth cubic and smooth quadratic parse and end where they should.
  const SvgDocument s = parse_svg(svg("<path d=\"M0 0 Q 10 10 20 0 T 40 0 S 50 10 60 0 s 10 -10 20 0\"/>"));
  ASSERT_EQ(s.strokes.size(), 1u);
  EXPECT_NEAR(s.strokes[0].points.back().x(), 80, 1e-9);
  EXPECT_NEAR(s.strokes[0].points.back().y(), 0, 1e-9);
}

TEST(SvgReader, ShapesAndGroupTransforms) {
  const SvgDocument d =
      parse_svg(svg("<g transform=\"translate(10,5) scale(2)\"><rect x=\"1\" y=\"1\" width=\"4\" height=\"2\"/>"
                    "<line x1=\"0\" y1=\"0\" x2=\"3\" y2=\"4\"/></g>"
                    "<polyline points=\"0,0 1,0 1,1\"/><polygon points=\"5 5 6 5 6 6\"/>"
                    "<g transform=\"rotate(90)\"><line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"0\"/></g>"
                    "<defs><path d=\"M0 0 L 99 99\"/></defs>"));
  ASSERT_EQ(d.strokes.size(), 5u);
  EXPECT_NEAR(d.strokes[0].length(), 2 * (8 + 4), 1e-9);
  EXPECT_DOUBLE_EQ(d.strokes[0].points[0].x(), 12);
  EXPECT_NEAR(d.strokes[1].length(), 10, 1e-9);
  EXPECT_FALSE(d.strokes[2].closed);
  EXPECT_TRUE(d.strokes[3].closed);
  EXPECT_NEAR(d.strokes[4].points[1].x(), 0, 1e-9);
  EXPECT_NEAR(d.strokes[4].points[1].y(), 10, 1e-9);
}

TEST(SvgReader, UnitsAndBoxes) {
  const SvgDocument px = parse_svg(svg("<line x1=\"0\" y1=\"0\" x2=\"96\" y2=\"0\"/>", "width=\"960\" height=\"480\""));
  EXPECT_EQ(px.unit, "px");
  EXPECT_NEAR(px.mm_per_user_unit, 25.4 / 96, 1e-12);
  EXPECT_DOUBLE_EQ(px.view_width, 960);
  const SvgDocument in = parse_svg(
      svg("<line x1=\"0\" y1=\"0\" x2=\"5\" y2=\"0\"/>", "width=\"2in\" height=\"1in\" viewBox=\"0 0 20 10\""));
  EXPECT_NEAR(in.mm_per_user_unit, 2 * 25.4 / 20, 1e-12);
  const SvgDocument bare = parse_svg(svg("<line x1=\"10\" y1=\"20\" x2=\"30\" y2=\"60\"/>", ""));
  EXPECT_DOUBLE_EQ(bare.view_x, 10);
  EXPECT_DOUBLE_EQ(bare.view_height, 40);
  const auto fitted = fit_svg_to_paper(bare, 160, 160);  // 20 × 40 box → scale 4, centred horizontally
  EXPECT_NEAR(fitted[0].points[0].x(), 40, 1e-9);
  EXPECT_NEAR(fitted[0].points[1].y(), 160, 1e-9);
  // A drawing that spills over its page is fitted whole, not cut: the page grows to hold it.
  const SvgDocument spill =
      parse_svg(svg("<line x1=\"-10\" y1=\"5\" x2=\"30\" y2=\"5\"/>", "width=\"20\" height=\"10\""));
  const auto whole = fit_svg_to_paper(spill, 160, 160);  // box −10…30 × 0…10 → scale 4
  EXPECT_NEAR(whole[0].points[0].x(), 0, 1e-9);
  EXPECT_NEAR(whole[0].points[1].x(), 160, 1e-9);
  EXPECT_NEAR(whole[0].points[0].y(), 80, 1e-9);
}

TEST(SvgReader, BadDocumentsAreRefusedWithAReason) {
  EXPECT_NE(error_of("this is not xml <").find("XML"), std::string::npos);
  EXPECT_NE(error_of("<html><body/></html>").find("<svg>"), std::string::npos);
  EXPECT_NE(error_of(svg("<path d=\"M 0 0 L NaN 5\"/>")).find("not finite"), std::string::npos);
  EXPECT_NE(error_of(svg("<path d=\"M 0 0 L 1e300 5\"/>")).find("beyond"), std::string::npos);
  EXPECT_NE(error_of(svg("<line x1=\"0\" y1=\"0\" x2=\"inf\" y2=\"0\"/>")).find("not finite"), std::string::npos);
  EXPECT_NE(error_of(svg("<path d=\"10 10 L 5 5\"/>")).find("start with a command"), std::string::npos);
  EXPECT_NE(error_of(svg("<path d=\"M 0 0 X 5 5\"/>")).find("unknown path command"), std::string::npos);
  EXPECT_NE(error_of(svg("<g transform=\"wobble(3)\"><path d=\"M0 0 L1 1\"/></g>")).find("unknown transform"),
            std::string::npos);
  EXPECT_NE(error_of(svg("", "width=\"10mm\" height=\"10mm\" viewBox=\"0 0 0 10\"")).find("viewBox"),
            std::string::npos);
  // Found by fuzzing: non-finite arc, circle and overflowing numbers (an int cast of NaN was undefined).
  EXPECT_NE(error_of(svg("<path d=\"M10 10 A10 5 30 1 0 95infinity 30\"/>")).find("not finite"), std::string::npos);
  EXPECT_NE(error_of(svg("<path d=\"M10 10 L1e400 5\"/>")).find("not finite"), std::string::npos);
  EXPECT_NE(error_of(svg("<circle cx=\"5\" cy=\"5\" r=\"nan\"/>")).find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace aisketch
