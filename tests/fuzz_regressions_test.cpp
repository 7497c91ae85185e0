// Replays every fuzzing seed and every committed finding (tests/fuzz/seeds/<harness>/ and
// tests/fuzz/regressions/<harness>/) through the harnesses themselves, built here without libFuzzer:
// an input that once crashed or hung must now be refused or read, within a time bound.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

#include "tests/support/run_command.hpp"

extern "C" {
int aisketch_fuzz_svg_reader(const uint8_t*, std::size_t);
int aisketch_fuzz_image_decode(const uint8_t*, std::size_t);
int aisketch_fuzz_gcode_parser(const uint8_t*, std::size_t);
int aisketch_fuzz_safetensors(const uint8_t*, std::size_t);
int aisketch_fuzz_robot_profile(const uint8_t*, std::size_t);
int aisketch_fuzz_train_config(const uint8_t*, std::size_t);
int aisketch_fuzz_station_bodies(const uint8_t*, std::size_t);
}

namespace aisketch {
namespace {

namespace fs = std::filesystem;
using Harness = int (*)(const uint8_t*, std::size_t);

// Runs each input of the harness's seed and regression folders; returns how many ran.
int replay(const std::string& name, Harness harness) {
  int ran = 0;
  for (const char* kind : {"seeds", "regressions"}) {
    const fs::path dir = fs::path(AISKETCH_TEST_SOURCE_DIR) / "tests/fuzz" / kind / name;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_regular_file() || e.path().filename().string().front() == '.') continue;
      const std::string bytes = testing::slurp(e.path());
      const auto t0 = std::chrono::steady_clock::now();
      EXPECT_EQ(harness(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0) << e.path();
      EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0)
          << e.path() << " took too long";
      ++ran;
    }
  }
  return ran;
}

}  // namespace

TEST(FuzzRegressions, SvgReader) { EXPECT_GT(replay("svg_reader", aisketch_fuzz_svg_reader), 0); }
TEST(FuzzRegressions, ImageDecode) { EXPECT_GT(replay("image_decode", aisketch_fuzz_image_decode), 0); }
TEST(FuzzRegressions, GcodeParser) { EXPECT_GT(replay("gcode_parser", aisketch_fuzz_gcode_parser), 0); }
TEST(FuzzRegressions, Safetensors) { EXPECT_GT(replay("safetensors", aisketch_fuzz_safetensors), 0); }
TEST(FuzzRegressions, RobotProfile) { EXPECT_GT(replay("robot_profile", aisketch_fuzz_robot_profile), 0); }
TEST(FuzzRegressions, TrainConfig) { EXPECT_GT(replay("train_config", aisketch_fuzz_train_config), 0); }
TEST(FuzzRegressions, StationBodies) { EXPECT_GT(replay("station_bodies", aisketch_fuzz_station_bodies), 0); }

}  // namespace aisketch
