// Every command on every kind of bad input it can be handed: a missing file, a file that is not what
// its name says, an unknown flag. Each is refused with its documented exit code (2 unusable input)
// and, for a refused input, one "error:" line naming the problem.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/run_command.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using testing::run_aisketch;

struct BadRun {
  std::vector<std::string> args;
  std::string says;  // empty: a usage error, checked by its code only
};

}  // namespace

TEST(CommandMatrix, EveryCommandRefusesMissingGarbledAndMisflaggedInputWithCode2) {
  const fs::path dir = testing::temp_dir("matrix");
  fs::create_directories(dir);
  const std::string missing_img = (dir / "missing.jpg").string(), missing_svg = (dir / "missing.svg").string();
  const std::string text = "this is a text file, not what its name says\n";
  for (const char* name : {"garbage.jpg", "garbage.png", "garbage.svg", "garbage.json", "garbage.gcode"})
    std::ofstream(dir / name) << text;
  const std::string out = (dir / "out").string();
  auto g = [&](const std::string& name) { return (dir / name).string(); };
  const std::vector<BadRun> runs = {
      {{"draw", missing_img, "-o", out}, "cannot read"},
      {{"draw", g("garbage.jpg"), "-o", out}, "not a PNG, JPEG"},
      {{"sketch", missing_img, "-o", out}, "cannot read"},
      {{"sketch", g("garbage.jpg"), "-o", out}, "not a PNG, JPEG"},
      {{"plan", missing_img, "-o", out}, "cannot read"},
      {{"plan", g("garbage.png"), "-o", out}, "not a PNG, JPEG"},
      {{"plan", g("garbage.svg"), "-o", out}, "not well-formed XML"},
      {{"sketch", missing_img, "-o", out, "--hair-from", "curly"}, ""},
      {{"draw", missing_img, "-o", out, "--eyes-from", "glass"}, ""},
      {{"strokes", missing_img, "-o", out}, "cannot read"},
      {{"strokes", g("garbage.png"), "-o", out}, "not a PNG, JPEG"},
      {{"strokes", g("garbage.svg"), "-o", out}, "strokes reads raster sketches"},
      {{"serve", "--robot", "emulator", "--terminal", "/dev/ttyACM9", "--port", "0", "--db", g("jobs.db")},
       "old spelling of --terminal"},
      {{"order", missing_svg, "-o", g("o.svg")}, "cannot read"},
      {{"order", g("garbage.svg"), "-o", g("o.svg")}, "not well-formed XML"},
      {{"bench", g("no-such-corpus"), "-o", out}, "neither a file nor a folder"},
      {{"batch", g("no-such-corpus"), "-o", out}, "neither a file nor a folder"},
      {{"tradeoff", g("no-such-corpus"), "-o", out, "--sweep", "detail=0.1:0.5:2"}, ""},
      {{"send", g("missing.gcode")}, "cannot read"},
      {{"send", g("garbage.gcode")}, "malformed word"},
      {{"train", "--config", g("missing.json")}, "cannot read"},
      {{"train", "--config", g("garbage.json")}, "not valid JSON"},
      {{"terminal", "--token-file", g("missing.token")}, "cannot read the terminal token file"},
      {{"calibrate", "--robot", g("missing.json"), "-o", g("mine.json")}, "cannot read"},
      {{"calibrate", "--robot", g("garbage.json"), "-o", g("mine.json")}, "not valid JSON"},
      {{"calibrate", "--port", g("no-such-tty"), "-o", g("mine.json")}, "cannot open serial port"},
  };
  for (const BadRun& run : runs) {
    std::vector<std::string> args = run.args;
    if (args[0] != "train" && args[0] != "strokes") args.push_back("-q");  // these two have no -q
    const auto r = run_aisketch(args);
    const std::string what = args[0] + " " + args[1];
    EXPECT_EQ(r.exit_code, 2) << what << ": " << r.err;
    if (!run.says.empty()) {
      EXPECT_NE(r.err.find("error: "), std::string::npos) << what << ": " << r.err;
      EXPECT_NE(r.err.find(run.says), std::string::npos) << what << ": " << r.err;
    }
  }
  for (const char* command : {"draw", "sketch", "plan", "strokes", "order", "bench", "tradeoff", "batch", "send",
                              "serve", "terminal", "train", "calibrate"}) {
    const auto r = run_aisketch({command, "--no-such-flag"});
    EXPECT_EQ(r.exit_code, 2) << command << " with an unknown flag: " << r.err;
  }
  EXPECT_FALSE(fs::exists(g("jobs.db"))) << "serve refused its flags before opening the database";
  fs::remove_all(dir);
}

TEST(CommandMatrix, ServeNamesItsInProcessTerminalTerminalAndKeepsRobotAsADeprecatedSpelling) {
  const auto help = run_aisketch({"serve", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--terminal"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("Deprecated spelling of --terminal"), std::string::npos) << help.out;
}

}  // namespace aisketch
