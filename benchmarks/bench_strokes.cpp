// Stroke-extractor benchmark on the AiSketcher paper's sketches: fidelity (strokes rendered at the
// pen's width against the binarized sketch, 1 px tolerance), strokes against the trail floor,
// pen-down length against the paper extractor's, and extraction time, for ours and the paper's way.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/ink_mask.hpp"
#include "apps/corpus/corpus_files.hpp"
#include "kinematics/robot_profile.hpp"
#include "kinematics/workcell.hpp"
#include "planning/fidelity.hpp"
#include "planning/raster_input.hpp"
#include "planning/stroke_extractor.hpp"
#include "core/stats.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

namespace {

struct Row {
  std::vector<double> f, recall, precision, ms, length;
  std::size_t strokes = 0, floor = 0, fills = 0, joins = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Stroke-extractor benchmark on the AiSketcher sketches"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out, json_out;
  int repeats = 3;
  double outline_px = MedialAxisOptions{}.outline_simplify_px, smooth_px = MedialAxisOptions{}.outline_smooth_px;
  double join_reach = StrokeExtractorOptions{}.join_reach_brushes,
         join_off_ink = StrokeExtractorOptions{}.join_off_ink_px;
  app.add_option("--shared", shared)->capture_default_str();
  app.add_option("--repeats", repeats, "Timed extractions per sketch (the fastest counts)")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  app.add_option("--outline-simplify", outline_px, "medial: outline simplification in sketch px")
      ->capture_default_str();
  app.add_option("--outline-smooth", smooth_px, "medial: Gaussian smoothing along the outline in sketch px (0: none)")
      ->capture_default_str();
  app.add_option("--join-reach", join_reach,
                 "medial, skeleton: pen-down joins between odd nodes this close, in brush widths (0: none)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  app.add_option("--join-off-ink", join_off_ink, "medial: how much of a join may leave the ink, sketch px")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  app.add_option("--out", out, "Write the Markdown table here");
  app.add_option("--json", json_out, "Write per-sketch figures here");
  CLI11_PARSE(app, argc, argv);

  const std::vector<fs::path> sketches = aisketcher_sketches(shared);
  if (sketches.empty()) {
    std::cerr << "no AiSketcher sketches under " << shared << "/corpus/aisketcher\n";
    return 2;
  }
  const RobotProfile profile =
      load_robot_profile(std::string(AISKETCH_BENCH_DATA_DIR) + "/robots/uarm_swift_pro_v4.json");
  const Workcell cell(profile);
  const std::vector<std::string>& methods = extractor_method_names();
  std::map<std::string, Row> rows;
  nlohmann::json per = nlohmann::json::array();
  std::size_t done = 0;
  for (const fs::path& file : sketches) {
    const SketchRaster sketch =
        fit_to_paper(ink_mask(read_gray_image(file.string(), {kInputLimits.max_megapixels, 0.5}), 0.5),
                     cell.paper_width_mm(), cell.paper_height_mm());
    nlohmann::json entry = {{"sketch", file.filename().string()}};
    std::map<std::string, double> length;
    for (const std::string& m : methods) {
      StrokeExtractorOptions o;
      o.method = parse_extractor_method(m);
      o.pen_width_mm = profile.pen_width_mm;
      o.speckle_px = 3;
      o.medial.outline_simplify_px = outline_px;
      o.medial.outline_smooth_px = smooth_px;
      o.join_reach_brushes = join_reach;
      o.join_off_ink_px = join_off_ink;
      ExtractionStats stats;
      std::vector<Stroke> strokes;
      double best_ms = 1e30;
      for (int r = 0; r < repeats; ++r) {
        const auto t0 = std::chrono::steady_clock::now();
        strokes = extract_strokes(sketch, o, &stats);
        best_ms =
            std::min(best_ms, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      }
      if (m == "paper")
        stats.trail_floor = std::size_t(entry["thinning"]["floor"]);  // the same drawing's thinning graph
      const Fidelity f = measure_fidelity(sketch, strokes, profile.pen_width_mm);
      double len = 0;
      for (const Stroke& s : strokes) len += s.length();
      length[m] = len;
      Row& row = rows[m];
      row.f.push_back(f.f_score);
      row.recall.push_back(f.recall);
      row.precision.push_back(f.precision);
      row.ms.push_back(best_ms);
      row.strokes += strokes.size();
      row.fills += std::size_t(stats.fill_strokes);
      row.joins += std::size_t(stats.joins.joins);
      row.floor += stats.trail_floor;  // each extractor's own graph (fills: lines and marks; paper: the thinning graph)
      entry[m] = {{"f", f.f_score},
                  {"recall", f.recall},
                  {"precision", f.precision},
                  {"strokes", strokes.size()},
                  {"fills", stats.fill_strokes},
                  {"floor", stats.trail_floor},
                  {"joins", stats.joins.joins},
                  {"join_candidates", stats.joins.candidates},
                  {"pen_down_mm", len},
                  {"ms", best_ms}};
    }
    for (const std::string& m : methods) rows[m].length.push_back(length[m] / std::max(1e-9, length["paper"]));
    per.push_back(entry);
    if (++done % 20 == 0) std::cerr << "bench_strokes: " << done << "/" << sketches.size() << "\n";
  }
  std::ostringstream md;
  md << std::fixed;
  md << "| extractor | sketches | median F | min F | below 0.93 | median recall | median precision | strokes | fills | "
        "joins | trail floor | strokes / floor | vs paper strokes | pen-down vs paper (median) | median ms | max ms |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& m : methods) {
    const Row& r = rows[m];
    const auto below = std::count_if(r.f.begin(), r.f.end(), [](double f) { return f < 0.93; });
    md << "| "
       << (m == "medial"     ? "medial (default: CGAL segment Voronoi, joins, fills)"
           : m == "skeleton" ? "skeleton (CGAL straight skeleton, joins, fills)"
           : m == "fills"    ? "fills (tips, marks filled)"
           : m == "thinning" ? "thinning"
                             : "paper")
       << " | " << r.f.size() << " | " << std::setprecision(3) << median(r.f) << " | "
       << *std::min_element(r.f.begin(), r.f.end()) << " | " << below << " | " << median(r.recall) << " | "
       << median(r.precision) << " | " << r.strokes << " | " << r.fills << " | " << r.joins << " | " << r.floor << " | "
       << double(r.strokes) / double(std::max<std::size_t>(1, r.floor)) << " | "
       << double(r.strokes) / double(std::max<std::size_t>(1, rows["paper"].strokes)) << " | " << median(r.length)
       << " | " << std::setprecision(1) << median(r.ms) << " | " << *std::max_element(r.ms.begin(), r.ms.end())
       << " |\n";
  }
  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << md.str();
  if (!json_out.empty()) std::ofstream(json_out) << per.dump(1) << "\n";
  return 0;
}
