// libFuzzer harness: any bytes as a G-code file, read for each dialect the project writes (uArm
// 4.x, uArm 3.x, GRBL), and as `send` takes it: parsed, renumbered and checked against firmware 4.10.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinematics/robot_profile.hpp"
#include "robot/gcode/gcode_parser.hpp"
#include "robot/gcode/gcode_precheck.hpp"
#include "robot/driver/uarm_driver.hpp"

namespace {
const std::vector<aisketch::RobotProfile>& profiles() {
  static const std::vector<aisketch::RobotProfile> p = [] {
    std::vector<aisketch::RobotProfile> v;
    for (const char* name : {"uarm_swift_pro_v4", "uarm_swift_pro_v3"})
      v.push_back(aisketch::load_robot_profile(std::string(AISKETCH_FUZZ_DATA_DIR) + "/robots/" + name + ".json"));
    v.push_back(v.front());
    v.back().gcode.dialect = aisketch::GcodeDialect::Grbl;
    return v;
  }();
  return p;
}
}  // namespace

// scripts/fuzz builds this as libFuzzer's entry point; ctest's replay (FuzzRegressions) gives it a
// name of its own.
#ifndef AISKETCH_FUZZ_ENTRY
#define AISKETCH_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int AISKETCH_FUZZ_ENTRY(const uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)aisketch::parse_gcode(text);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  for (const aisketch::RobotProfile& profile : profiles()) {
    try {
      (void)aisketch::gcode_toolpath(text, profile);
    } catch (const std::invalid_argument&) {
    }
  }
  try {
    const aisketch::GcodeProgram program = aisketch::GcodeProgram::parse(text, profiles().front());
    (void)aisketch::precheck_program(program, profiles().front());
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
