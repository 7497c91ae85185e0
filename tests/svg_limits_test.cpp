// Hostile SVGs are refused by the stated limits before the expensive work: deep nesting (which would
// overflow the recursive XML reader's stack), too many elements, path commands or points; and the
// nesting count agrees with a tree walk on many random documents.
#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <string>

#include "core/input_error.hpp"
#include "core/input_limits.hpp"
#include "io/svg_reader.hpp"
#include "io/xml_shape.hpp"

namespace aisketch {
namespace {

std::string svg(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<!-- <g><g> in a comment --><svg xmlns=\"http://www.w3.org/2000/svg\" "
         "width=\"100mm\" height=\"100mm\" "
         "viewBox=\"0 0 100 100\">" +
         body + "</svg>";
}

std::string nested(int depth) {
  std::string s;
  for (int i = 0; i < depth; ++i) s += "<g>";
  s += "<path d=\"M0 0 L10 10\"/>";
  for (int i = 0; i < depth; ++i) s += "</g>";
  return svg(s);
}

std::string limit_error_of(const std::string& text, const SvgReadOptions& options = {}) {
  try {
    parse_svg(text, options);
  } catch (const LimitError& e) {
    return e.what();
  }
  return "";
}

// A random element tree written out with the markup a scanner could trip on: quoted '>' and '/>',
// comments, CDATA and self-closing tags. Returns the depth it built (the <svg> root counts as 1).
int random_tree(std::mt19937& rng, int depth, int max_depth, std::string& out, std::size_t& elements) {
  int deepest = depth;
  std::uniform_int_distribution<int> kids(0, 3), kind(0, 5);
  const int n = depth >= max_depth ? 0 : kids(rng);
  for (int i = 0; i < n; ++i) {
    switch (kind(rng)) {
      case 0: out += "<!-- </g> <g> -->"; break;
      case 1: out += "<![CDATA[ <g> ]]>"; break;
      case 2:
        out += "<path d=\"M0 0 L1 1\" data-x=\"a > b /> c\"/>";
        ++elements;
        deepest = std::max(deepest, depth + 1);
        break;
      default: {
        out += "<g class='x>y'>";
        ++elements;
        deepest = std::max(deepest, random_tree(rng, depth + 1, max_depth, out, elements));
        out += "</g>";
      }
    }
  }
  return deepest;
}

}  // namespace

TEST(XmlShape, CountsAgreeWithTheTreeOnRandomDocuments) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    std::string body;
    std::size_t elements = 1;  // the root
    const int depth = random_tree(rng, 1, 1 + int(rng() % 12), body, elements);
    const std::string text = "<?xml version=\"1.0\"?><!DOCTYPE svg [<!ENTITY e \"<g>\">]><svg>" + body + "</svg>";
    const XmlShape shape = measure_xml_shape(text, 1000, 1'000'000);
    ASSERT_EQ(shape.max_depth, depth) << text;
    ASSERT_EQ(shape.elements, elements) << text;
    ASSERT_NO_THROW(parse_svg(text)) << text;
  }
}

TEST(XmlShape, StopsAtTheLimitsItIsGiven) {
  const std::string deep = nested(10'000);
  EXPECT_GT(measure_xml_shape(deep, 50, 1'000'000).max_depth, 50);
  EXPECT_LE(measure_xml_shape(deep, 50, 1'000'000).elements, 52u);  // stopped early
  EXPECT_EQ(measure_xml_shape("", 5, 5).elements, 0u);
  EXPECT_EQ(measure_xml_shape("<svg", 5, 5).max_depth, 1);  // unterminated: counted, left for the parser
}

TEST(SvgLimits, HundredThousandNestedGroupsAreRefusedQuickly) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string why = limit_error_of(nested(100'000));
  EXPECT_NE(why.find("nest deeper than the limit of 256"), std::string::npos) << why;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(SvgLimits, NestingUpToTheLimitIsRead) {
  const SvgDocument doc = parse_svg(nested(kInputLimits.max_svg_depth - 2));  // + <svg> + <path>
  ASSERT_EQ(doc.strokes.size(), 1u);
}

TEST(SvgLimits, ElementsPathCommandsAndPointsHaveLimits) {
  SvgReadOptions small;
  small.limits.max_svg_elements = 100;
  small.limits.max_path_commands = 50;
  small.limits.max_points = 1000;
  std::string many;
  for (int i = 0; i < 200; ++i) many += "<line x1=\"0\" y1=\"0\" x2=\"1\" y2=\"1\"/>";
  EXPECT_NE(limit_error_of(svg(many), small).find("100 elements"), std::string::npos);
  std::string d = "M0 0";
  for (int i = 0; i < 60; ++i) d += " L" + std::to_string(i) + " 1";
  EXPECT_NE(limit_error_of(svg("<path d=\"" + d + "\"/>"), small).find("path commands"), std::string::npos);
  // Each half circle flattens into about 60 points: refused while flattening, not after.
  std::string arcs = "M10 50";
  for (int i = 0; i < 20; ++i) arcs += " A40 40 0 0 1 90 50 A40 40 0 0 1 10 50";
  EXPECT_NE(limit_error_of(svg("<path d=\"" + arcs + "\"/>"), small).find("points after flattening"),
            std::string::npos);
  std::string circles;
  for (int i = 0; i < 10; ++i) circles += "<circle cx=\"50\" cy=\"50\" r=\"40\"/>";  // about 120 points each
  EXPECT_NE(limit_error_of(svg(circles), small).find("points"), std::string::npos);
  std::string pts;
  for (int i = 0; i < 1200; ++i) pts += std::to_string(i % 100) + "," + std::to_string(i / 100) + " ";
  EXPECT_NE(limit_error_of(svg("<polyline points=\"" + pts + "\"/>"), small).find("points"), std::string::npos);
  EXPECT_EQ(limit_error_of(svg("<path d=\"M0 0 L5 5\"/>"), small), "");
}

TEST(SvgLimits, AnOversizedTextIsRefusedBeforeParsing) {
  SvgReadOptions tiny;
  tiny.limits.max_file_bytes = 64;
  EXPECT_NE(limit_error_of(svg("<path d=\"M0 0 L5 5\"/>"), tiny).find("bytes"), std::string::npos);
}

}  // namespace aisketch
