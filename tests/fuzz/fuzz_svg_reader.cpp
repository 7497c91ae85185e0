// libFuzzer harness: any bytes as an SVG document. Refusals (InputError, LimitError) are answers;
// anything else escaping, a crash, a leak or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/input_error.hpp"
#include "io/svg_reader.hpp"

// scripts/fuzz builds this as libFuzzer's entry point; ctest's replay (FuzzRegressions) gives it a
// name of its own.
#ifndef AISKETCH_FUZZ_ENTRY
#define AISKETCH_FUZZ_ENTRY LLVMFuzzerTestOneInput
#endif

extern "C" int AISKETCH_FUZZ_ENTRY(const uint8_t* data, std::size_t size) {
  aisketch::SvgReadOptions options;
  options.limits.max_points = 200'000;  // keeps each run short; the limit logic is the same
  try {
    const aisketch::SvgDocument doc =
        aisketch::parse_svg(std::string(reinterpret_cast<const char*>(data), size), options);
    (void)aisketch::fit_svg_to_paper(doc, 200.0, 150.0);
  } catch (const aisketch::InputError&) {
  } catch (const aisketch::LimitError&) {
  }
  return 0;
}
