// Double-line merging: where a line runs beside another, near parallel and closer than about two pen
// widths, the sketch drew one line twice (a doubled outline, a dash beside its line). That stretch is
// drawn once: it is cut from the shorter line and the longer line moves halfway toward it, onto the
// centre line between the two, tapering back to its own path beyond the stretch. A stretch at an end
// of the shorter line is merged from a few millimetres; one inside it only when long, since cutting
// it splits the line and costs a lift. Fills are left alone. Units: paper millimetres, degrees.
#pragma once

#include <vector>

#include "core/stroke.hpp"

namespace aisketch {

struct DoubleLineOptions {
  double max_apart_brushes = 2.25;  // centre lines closer than this (pen widths) are one line drawn twice
  double max_angle_deg = 25.0;      // and this near parallel
  double min_end_run_mm = 3.0;      // a doubled stretch at an end of the shorter line is merged from this long
  double min_inner_run_mm = 5.0;    // one inside it only from this long
  double min_piece_mm = 2.0;        // what is left of the shorter line is dropped when shorter
  double step_mm = 0.5;             // sampling along the lines
  double simplify_mm = 0.05;        // Douglas–Peucker tolerance of a moved line
};

struct DoubleLineStats {
  int merges = 0;           // doubled stretches drawn once
  double merged_mm = 0.0;   // their length on the shorter lines (pen-down length saved)
  int strokes_removed = 0;  // shorter lines merged whole
  int pieces_dropped = 0;   // leftovers shorter than min_piece_mm
};

// Merges in place; strokes untouched keep their order, leftover pieces come last. Every point stays
// within the bounding box of the strokes given. Strokes whose
// entry in `keep` is set (e.g. a facial feature's: an upper lip beside the line between the lips)
// are neither cut nor moved; an empty `keep` protects none.
DoubleLineStats merge_double_lines(std::vector<Stroke>& strokes, double pen_mm, const DoubleLineOptions& options,
                                   const std::vector<char>& keep = {});

}  // namespace aisketch
