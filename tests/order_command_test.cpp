// `aisketch order` through the real binary: units and paths kept, pen-up distance not worse than the
// file order, figures on --json, and bad SVGs refused with a line that names the problem.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "io/svg_reader.hpp"
#include "tests/support/run_command.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;

std::string random_svg(uint32_t seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 300);
  std::string body;
  for (int i = 0; i < n; ++i)
    body += "<path d=\"M " + std::to_string(u(rng)) + " " + std::to_string(u(rng)) + " L " + std::to_string(u(rng)) +
            " " + std::to_string(u(rng)) + "\"/>\n";
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4in\" height=\"3in\" viewBox=\"0 0 300 225\">\n" + body +
         "</svg>\n";
}

class OrderCommand : public ::testing::Test {
 protected:
  fs::path dir = testing::temp_dir("order");
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

TEST_F(OrderCommand, ReordersKeepingUnitsAndPaths) {
  const std::string in = write("in.svg", random_svg(3, 150));
  const std::string out = (dir / "out.svg").string();
  const auto base =
      testing::run_aisketch({"order", in, "-o", (dir / "file.svg").string(), "--order", "file", "--json", "-q"});
  const auto r = testing::run_aisketch({"order", in, "-o", out, "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out), jb = nlohmann::json::parse(base.out);
  EXPECT_EQ(j["paths"], 150);
  EXPECT_LT(j["pen_up_distance"].get<double>(), 0.6 * jb["pen_up_distance"].get<double>());
  EXPECT_LE(j["lower_bound"].get<double>(), j["pen_up_cost"].get<double>());
  const SvgDocument a = read_svg(in), b = read_svg(out);
  EXPECT_EQ(b.width_attr, "4in");
  EXPECT_EQ(b.viewbox_attr, "0 0 300 225");
  ASSERT_EQ(b.strokes.size(), a.strokes.size());
  double la = 0, lb = 0;
  for (const auto& s : a.strokes) la += s.length();
  for (const auto& s : b.strokes) lb += s.length();
  EXPECT_NEAR(la, lb, 1e-2);
}

// --objective distance searches from a greedy-edge start with LK chains, says so, and keeps every path.
TEST_F(OrderCommand, DistanceObjectiveNamesItsSearchAndBeatsTheFileOrder) {
  const std::string in = write("in.svg", random_svg(5, 400));
  const auto base =
      testing::run_aisketch({"order", in, "-o", (dir / "file.svg").string(), "--order", "file", "--json", "-q"});
  const auto r =
      testing::run_aisketch({"order", in, "-o", (dir / "d.svg").string(), "--objective", "distance", "--json", "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out), jb = nlohmann::json::parse(base.out);
  EXPECT_EQ(j["search"]["start"], "greedy-edge");
  EXPECT_GT(j["search"]["lk_depth"].get<int>(), 0);
  EXPECT_EQ(j["paths"], 400);
  EXPECT_LT(j["pen_up_distance"].get<double>(), 0.3 * jb["pen_up_distance"].get<double>());
  EXPECT_LE(j["lower_bound"].get<double>(), j["pen_up_cost"].get<double>() + 1e-9);
  EXPECT_EQ(read_svg((dir / "d.svg").string()).strokes.size(), 400u);
  const auto t = testing::run_aisketch({"order", in, "-o", (dir / "t.svg").string(), "--json", "-q"});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_EQ(nlohmann::json::parse(t.out)["search"]["start"], "nearest");
}

TEST_F(OrderCommand, BadInputIsRefused) {
  auto r = testing::run_aisketch(
      {"order", write("nan.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M 1 1 L nan 2\"/></svg>"), "-o",
       (dir / "o.svg").string(), "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not finite"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "o.svg"));
  r = testing::run_aisketch(
      {"order", write("ok.svg", random_svg(1, 3)), "-o", (dir / "o.svg").string(), "--order", "fastest", "-q"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--order must be 'file'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not 'fastest'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace aisketch
