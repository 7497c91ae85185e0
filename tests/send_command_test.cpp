// `aisketch send` on every kind of bad G-code: the whole file is checked before the arm moves, and
// each kind of refusal has its documented exit code (2 unusable input, 3 beyond a limit or a target
// the arm refuses); files whose "#n" numbers repeat, go backwards or are missing still stream exactly.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using testing::run_aisketch;

class SendCommand : public ::testing::Test {
 protected:
  fs::path dir = testing::temp_dir("send");
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  }
  testing::CommandResult send(const std::string& file) {
    return run_aisketch({"send", file, "--port", "emulator", "--emulator-speed", "200", "--json", "-q"});
  }
};

}  // namespace

TEST_F(SendCommand, EveryKindOfBadFileHasItsExitCodeAndOneLine) {
  const std::string reachable = "G1 X200 Y0 Z60 F50\n";
  const std::vector<std::tuple<std::string, std::string, int, std::string>> cases = {
      {"missing", "", 2, "cannot read"},
      {"empty.gcode", "", 2, "no G-code commands"},
      {"comments.gcode", "; only a comment\n(and another)\n", 2, "no G-code commands"},
      {"binary.gcode", std::string("#1 G1 X1\0\x7f\x80", 11), 2, "NUL bytes"},
      {"word.gcode", "#1 G1 X1 Yfoo\n", 2, "malformed word"},
      {"nan.gcode", "#1 G1 X200 Ynan Z60 F50\n", 2, "not a finite number"},
      {"huge.gcode", "#1 G1 X1e400 Y0 Z60 F50\n", 2, "malformed word"},
      {"number.gcode", "#99999999999999 " + reachable, 2, "malformed line number"},
      {"letters.gcode", "#x1 " + reachable, 2, "malformed line number"},
      {"m204.gcode", "#1 M204 P800 R800 T800\n" + reachable, 2, "E21"},
      {"unknown.gcode", "#1 G77 X1\n", 2, "E20"},
      {"long.gcode", "#1 G1 X200.000000000 Y0.0000000000 Z60.0000000000 F50.0000000000\n", 2, "command slot"},
      {"reach.gcode", "#1 " + reachable + "#2 G1 X450 Y0 Z0 F50\n", 3, "E22"},
      // Long moves at a tiny F: the firmware model would cut each into a million pieces.
      {"crawl.gcode", "#1 " + reachable + "#2 G1 X250 Y50 Z60 F0.001\n#3 G1 X200 Y0 Z60\n#4 G1 X250 Y50 Z60\n", 3,
       "planner pieces"},
  };
  for (const auto& [name, text, code, reason] : cases) {
    const std::string file = name == "missing" ? (dir / "nothing-here.gcode").string() : write(name, text);
    const auto r = send(file);
    EXPECT_EQ(r.exit_code, code) << name << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << name << ": " << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << name << ": nothing was sent, so no report";
  }
}

TEST_F(SendCommand, RepeatedBackwardAndMissingLineNumbersStreamExactly) {
  // Two drawings joined by hand: both start at #1; a line with no number; one going backwards.
  const std::string first = "#1 G0 X200 Y0 Z60 F3000\n#2 G1 X200 Y10 Z60 F50\n#3 G1 X210 Y10 Z60 F50\n";
  const std::string second =
      "#1 G1 X200 Y0 Z60 F50\nG1 X205 Y5 Z60 F50\n#7 G1 X200 Y0 Z60 F50\n#4 G1 X201 Y0 Z60 F50\n";
  const auto r = send(write("joined.gcode", first + second));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["completed"].get<bool>());
  EXPECT_EQ(j["lines"], 7);
  EXPECT_EQ(j["next_line"], 7);
}

}  // namespace aisketch
