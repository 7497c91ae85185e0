// Stroke clean-up between extraction and ordering: double-line merging (planning/double_line_merge.hpp),
// then gap bridging (planning/gap_bridging.hpp), then fitting, each switchable. The first two make
// fewer, longer strokes from what the extractor traced: a doubled outline drawn once, a broken line
// drawn in one go. Fitting redraws each whole stroke with as few vertices as stay within a fraction of
// the pen's width of it (Douglas–Peucker over the stroke, not over each traced branch): every vertex is
// a G-code line, and firmware 4.10 spends at least 10 planner blocks (47 ms of its CPU) on each, so a
// drawing of short lines runs at the board's pace rather than the arm's.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/stroke.hpp"
#include "planning/double_line_merge.hpp"
#include "planning/gap_bridging.hpp"

namespace aisketch {

// All: merge, bridge, then fit. Auto: All where the features are known (a `keep` test is given: our
// portraits, ranked by their face parsing), BridgeFit otherwise: a plain sketch's close parallel
// lines (an artist's eyelids, a brow's hatching) are meant, so they are not merged.
enum class CleanupMode { None, Merge, Bridge, Fit, BridgeFit, All, Auto };
inline constexpr CleanupMode kDefaultCleanup = CleanupMode::Auto;

// Throws std::invalid_argument naming the modes when `name` is not one of them.
CleanupMode parse_cleanup_mode(const std::string& name);
std::string to_string(CleanupMode mode);
const std::vector<std::string>& cleanup_mode_names();  // in enum order

struct StrokeCleanupOptions {
  CleanupMode mode = kDefaultCleanup;
  double fit_tolerance_brushes = 0.25;  // fit: the most a fitted stroke may stray from the traced one, pen widths
  // fit, where no `keep` test knows the features: a chord may also stray by at most this share of its
  // own length (0: no such limit), keeping more vertices on tight curves. Off by default: measured on
  // the paper's sketches it kept F the same and made the drawings slower on the arm, each vertex being
  // a G1 line the board's CPU is slow to plan; the pen, four times wider than the fit's tolerance,
  // hides the corners. With a `keep` test the features
  // are drawn as traced and it never applies.
  double fit_chord_ratio = 0.0;
  DoubleLineOptions merge;
  GapBridgeOptions bridge;
};

struct StrokeCleanupStats {
  CleanupMode mode = CleanupMode::None;  // the steps run (Auto resolved)
  int strokes_before = 0, strokes_after = 0;
  double pen_down_before_mm = 0.0, pen_down_after_mm = 0.0;
  DoubleLineStats merge;
  GapBridgeStats bridge;
  std::size_t vertices_before = 0, vertices_after = 0;  // all strokes' points before and after the clean-up
};

// Strokes to keep as traced (e.g. a facial feature's: an upper lip lies beside the line between the
// lips, and an eye's small curves need every vertex): neither merged nor fitted; bridging may still
// join them to a line they continue.
using KeepAsTraced = std::function<bool(const Stroke&)>;

// In place; pen_mm is the pen's width (the steps' reaches are in pen widths).
StrokeCleanupStats clean_up_strokes(std::vector<Stroke>& strokes, double pen_mm, const StrokeCleanupOptions& options,
                                    const KeepAsTraced& keep = {});

}  // namespace aisketch
