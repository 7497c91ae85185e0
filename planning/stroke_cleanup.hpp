// Stroke clean-up between extraction and ordering: double-line merging (planning/double_line_merge.hpp),
// then gap bridging (planning/gap_bridging.hpp), each switchable. Both make fewer, longer strokes from
// what the extractor traced: a doubled outline drawn once, a broken line drawn in one go.
#pragma once

#include <string>
#include <vector>

#include "core/stroke.hpp"
#include "planning/double_line_merge.hpp"
#include "planning/gap_bridging.hpp"

namespace aisketch {

enum class CleanupMode { None, Merge, Bridge, All };  // All: merge, then bridge
inline constexpr CleanupMode kDefaultCleanup = CleanupMode::All;

// Throws std::invalid_argument naming the modes when `name` is not one of them.
CleanupMode parse_cleanup_mode(const std::string& name);
std::string to_string(CleanupMode mode);
const std::vector<std::string>& cleanup_mode_names();  // in enum order

struct StrokeCleanupOptions {
  CleanupMode mode = kDefaultCleanup;
  DoubleLineOptions merge;
  GapBridgeOptions bridge;
};

struct StrokeCleanupStats {
  int strokes_before = 0, strokes_after = 0;
  double pen_down_before_mm = 0.0, pen_down_after_mm = 0.0;
  DoubleLineStats merge;
  GapBridgeStats bridge;
};

// In place; pen_mm is the pen's width (the steps' reaches are in pen widths). Strokes set in `keep`
// are not merged (see merge_double_lines); bridging may still join them to a line they continue.
StrokeCleanupStats clean_up_strokes(std::vector<Stroke>& strokes, double pen_mm, const StrokeCleanupOptions& options, const std::vector<char>& keep = {});

}  // namespace aisketch
