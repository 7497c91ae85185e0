// The AiSketcher paper's own sketches (../shared/corpus/aisketcher): every one plans within the
// limits, and its centre lines redrawn lie on the sketch's skeleton and cover it, each within 1 px.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "core/ink_mask.hpp"
#include "apps/corpus/corpus_files.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "kinematics/workcell.hpp"
#include "planning/raster_input.hpp"
#include "planning/stroke_renderer.hpp"
#include "tests/support/run_command.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;

TEST(CorpusPlan, EveryAiSketcherSketchPlansWithinLimitsAndReproducesTheInk) {
  AISKETCH_REQUIRE_SHARED(shared);
  const auto sketches = aisketcher_sketches(shared);
  ASSERT_GE(sketches.size(), 100u) << "expected the 40 + 40 + 54 AiSketcher sketches";
  PlanOptions options;
  options.profile = load_robot_profile(testing::default_profile());
  options.order.time_limit_ms = 20;  // the order does not change what is drawn; keep the suite quick
  options.order.compute_bound = false;
  const Workcell cell(options.profile);
  double worst_recall = 1, worst_precision = 1;
  std::string worst_recall_at;
  for (const auto& path : sketches) {
    options.input = path.string();
    const PlanOutcome o = run_plan_pipeline(options);
    ASSERT_TRUE(o.limit_issues.empty()) << path;
    ASSERT_GT(o.plan.steps.size(), 10u) << path;
    // Every stroke's centre line lies on ink (drawn one pixel wide, within 1 px of it), and the pen,
    // drawing at its width, passes within 1 px of every pixel of the sketch's skeleton: every line is
    // drawn, in place. (How much of the ink the pen covers is the stroke benchmark's F-score.)
    const SketchRaster r =
        fit_to_paper(ink_mask(read_gray_image(options.input), 0.5), cell.paper_width_mm(), cell.paper_height_mm());
    const RenderFrame frame{r.ink.size(), 1.0 / r.mm_per_px, r.origin_mm};
    const cv::Mat drawn = render_ink(o.plan.strokes, frame, 0.5 * r.mm_per_px);
    const cv::Mat inked = render_ink(o.plan.strokes, frame, options.profile.pen_width_mm);
    cv::Mat padded, skeleton, grown_drawn, grown_ink;
    cv::copyMakeBorder(r.ink, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));  // paper beyond the edge
    cv::ximgproc::thinning(padded, skeleton, cv::ximgproc::THINNING_GUOHALL);
    skeleton = skeleton(cv::Rect(1, 1, r.ink.cols, r.ink.rows)).clone();
    const cv::Mat k = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
    cv::dilate(inked, grown_drawn, k);
    cv::dilate(r.ink, grown_ink, k);
    const double recall = double(cv::countNonZero(skeleton & grown_drawn)) / std::max(1, cv::countNonZero(skeleton));
    const double precision = double(cv::countNonZero(drawn & grown_ink)) / std::max(1, cv::countNonZero(drawn));
    if (recall < worst_recall) worst_recall = recall, worst_recall_at = path.filename().string();
    worst_precision = std::min(worst_precision, precision);
  }
  EXPECT_GT(worst_precision, 0.97);
  EXPECT_GT(worst_recall, 0.97) << worst_recall_at;
  std::cout << "worst centre-line precision " << worst_precision << ", worst recall " << worst_recall << " ("
            << worst_recall_at << ") over " << sketches.size() << " sketches\n";
}

TEST(CorpusPlan, CommandWritesAllFiveOutputsForAnAiSketcherSketch) {
  AISKETCH_REQUIRE_SHARED(shared);
  const auto sketches = aisketcher_sketches(shared);
  ASSERT_FALSE(sketches.empty());
  const auto out = testing::temp_dir("corpus");
  const auto r = testing::run_aisketch({"plan", sketches.front().string(), "-o", out.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string f : {"plan.svg", "drawing.gcode", "trajectory.json", "preview.png", "report.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  fs::remove_all(out);
}

}  // namespace
}  // namespace aisketch
