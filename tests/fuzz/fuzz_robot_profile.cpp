// libFuzzer harness: any bytes as a robot profile (JSON, validated field by field on load); a
// refusal names the bad field (ConfigError or InputError), nothing else may escape.
#include <cstddef>
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "io/json_fields.hpp"
#include "kinematics/robot_profile.hpp"

// scripts/fuzz builds this as libFuzzer's entry point; ctest's replay (FuzzRegressions) gives it a
// name of its own.
#ifndef AISKETCH_FUZZ_ENTRY
#define AISKETCH_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int AISKETCH_FUZZ_ENTRY(const uint8_t* data, std::size_t size) {
  const nlohmann::json j =
      nlohmann::json::parse(std::string(reinterpret_cast<const char*>(data), size), nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    (void)aisketch::robot_profile_from_json(j);
  } catch (const aisketch::ConfigError&) {
  } catch (const aisketch::InputError&) {
  }
  return 0;
}
