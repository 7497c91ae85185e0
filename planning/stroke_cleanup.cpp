#include "planning/stroke_cleanup.hpp"

#include "core/named_enum.hpp"

namespace aisketch {

namespace {

double pen_down_mm(const std::vector<Stroke>& strokes) {
  double total = 0.0;
  for (const Stroke& s : strokes) total += s.length();
  return total;
}

}  // namespace

const std::vector<std::string>& cleanup_mode_names() {
  static const std::vector<std::string> names = {"none", "merge", "bridge", "all"};
  return names;
}

CleanupMode parse_cleanup_mode(const std::string& name) { return parse_named<CleanupMode>(name, cleanup_mode_names(), "cleanup"); }

std::string to_string(CleanupMode mode) { return cleanup_mode_names()[std::size_t(mode)]; }

StrokeCleanupStats clean_up_strokes(std::vector<Stroke>& strokes, double pen_mm, const StrokeCleanupOptions& o, const std::vector<char>& keep) {
  StrokeCleanupStats st;
  st.strokes_before = int(strokes.size());
  st.pen_down_before_mm = pen_down_mm(strokes);
  if (o.mode == CleanupMode::Merge || o.mode == CleanupMode::All) st.merge = merge_double_lines(strokes, pen_mm, o.merge, keep);
  if (o.mode == CleanupMode::Bridge || o.mode == CleanupMode::All) st.bridge = bridge_gaps(strokes, pen_mm, o.bridge);
  st.strokes_after = int(strokes.size());
  st.pen_down_after_mm = pen_down_mm(strokes);
  return st;
}

}  // namespace aisketch
