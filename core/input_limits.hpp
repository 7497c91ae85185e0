// The stated size limits of every input the planner accepts, and the error that refuses one (exit
// code 3). Each limit is checked before the work it bounds, so hostile input is refused in well under
// a second instead of exhausting the stack, the memory or the user's patience. Named once here;
// docs/reliability.md lists them.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace aisketch {

struct InputLimits {
  std::size_t max_file_bytes = 64u << 20;       // an SVG or G-code file on disk
  double max_megapixels = 50.0;                 // a photo or raster sketch, from its header before decoding
  int max_svg_depth = 256;                      // element nesting (the XML reader recurses)
  std::size_t max_svg_elements = 200'000;       // elements in one SVG
  std::size_t max_path_commands = 1'000'000;    // path-data commands (M, L, C, A, …) in one SVG
  std::size_t max_points = 300'000;             // polyline vertices after flattening or extraction
  std::size_t max_strokes = 150'000;            // strokes handed to ordering
  std::size_t max_plan_samples = 3'000'000;     // trajectory samples (about 16 h at the 20 ms default period)
  std::size_t max_gcode_lines = 800'000;        // lines of a G-code file streamed by `send` (its control
                                                // commands are numbered from 900000)
  std::size_t max_firmware_pieces = 2'000'000;  // planner pieces firmware 4.10 would cut a `send` file into
};

inline constexpr InputLimits kInputLimits{};

// Input larger than a stated limit: refused with exit code 3, naming the limit and the size found.
class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline LimitError limit_exceeded(const std::string& what, std::size_t found, std::size_t limit) {
  return LimitError(what + ": " + std::to_string(found) + " exceeds the limit of " + std::to_string(limit));
}

// Refuses a file on disk larger than `limit` bytes before it is read (a size that cannot be read is
// left for the reader to report).
inline void check_file_bytes(const std::string& path, std::size_t limit) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > limit) throw LimitError("'" + path + "': " + limit_exceeded("bytes", bytes, limit).what());
}

}  // namespace aisketch
