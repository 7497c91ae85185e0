#include "planning/stroke_cleanup.hpp"

#include "core/named_enum.hpp"
#include "planning/polyline_frames.hpp"

namespace aisketch {

namespace {

double pen_down_mm(const std::vector<Stroke>& strokes) {
  double total = 0.0;
  for (const Stroke& s : strokes) total += s.length();
  return total;
}

std::size_t vertices(const std::vector<Stroke>& strokes) {
  std::size_t n = 0;
  for (const Stroke& s : strokes) n += s.points.size();
  return n;
}

}  // namespace

const std::vector<std::string>& cleanup_mode_names() {
  static const std::vector<std::string> names = {"none", "merge", "bridge", "fit", "bridge+fit", "all", "auto"};
  return names;
}

CleanupMode parse_cleanup_mode(const std::string& name) {
  return parse_named<CleanupMode>(name, cleanup_mode_names(), "cleanup");
}

std::string to_string(CleanupMode mode) { return cleanup_mode_names()[std::size_t(mode)]; }

StrokeCleanupStats clean_up_strokes(std::vector<Stroke>& strokes, double pen_mm, const StrokeCleanupOptions& o,
                                    const KeepAsTraced& keep) {
  auto kept = [&] {
    std::vector<char> k(strokes.size(), 0);
    if (keep)
      for (std::size_t i = 0; i < strokes.size(); ++i) k[i] = keep(strokes[i]) ? 1 : 0;
    return k;
  };
  StrokeCleanupStats st;
  const CleanupMode mode = o.mode == CleanupMode::Auto ? (keep ? CleanupMode::All : CleanupMode::BridgeFit) : o.mode;
  st.mode = mode;
  st.strokes_before = int(strokes.size());
  st.pen_down_before_mm = pen_down_mm(strokes);
  st.vertices_before = vertices(strokes);
  if (mode == CleanupMode::Merge || mode == CleanupMode::All)
    st.merge = merge_double_lines(strokes, pen_mm, o.merge, kept());
  if (mode == CleanupMode::Bridge || mode == CleanupMode::BridgeFit || mode == CleanupMode::All)
    st.bridge = bridge_gaps(strokes, pen_mm, o.bridge);
  if ((mode == CleanupMode::Fit || mode == CleanupMode::BridgeFit || mode == CleanupMode::All) &&
      o.fit_tolerance_brushes > 0) {
    const std::vector<char> k = kept();
    const double chord_ratio = keep ? 0.0 : o.fit_chord_ratio;
    for (std::size_t i = 0; i < strokes.size(); ++i)
      if (!k[i])
        strokes[i].points =
            simplify_polyline(strokes[i].points, strokes[i].closed, o.fit_tolerance_brushes * pen_mm, chord_ratio);
  }
  st.strokes_after = int(strokes.size());
  st.pen_down_after_mm = pen_down_mm(strokes);
  st.vertices_after = vertices(strokes);
  return st;
}

}  // namespace aisketch
