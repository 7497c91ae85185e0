// Vision front-end benchmark on the photos of ../shared: the share with a face found, the eye-centre
// error against APDrawing's 5-point landmarks, background IoU against APDrawing's masks, and the time
// of pre-processing (detection to M'), synthesis and the whole `draw` per photo (models loaded once).
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/corpus/corpus_files.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "apps/pipeline/portrait_outputs.hpp"
#include "benchmarks/report_format.hpp"
#include "core/stats.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_writer.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::vector<cv::Point2d> read_landmarks5(const fs::path& path) {
  std::ifstream in(path);
  std::vector<cv::Point2d> pts;
  double x, y;
  while (in >> x >> y) pts.emplace_back(x, y);
  return pts;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Vision front-end benchmark on the photos of ../shared"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out;
  bool plan = true;
  std::string only;
  app.add_option("--shared", shared)->capture_default_str();
  app.add_option("--out", out, "Write the Markdown report here");
  app.add_flag("!--no-plan", plan, "Skip the whole-draw timing");
  app.add_option("--only", only, "Run one corpus: aisketcher, apdrawing or cufs");
  CLI11_PARSE(app, argc, argv);

  const auto pipeline = make_portrait_pipeline(PortraitFlags{});
  const FaceLandmarker landmarker;
  PlanOptions plan_options;
  plan_options.profile = load_robot_profile(std::string(AISKETCH_BENCH_DATA_DIR) + "/robots/uarm_swift_pro_v4.json");
  // Warm-up: the first call pays for the models being loaded.
  pipeline->run(cv::Mat(64, 64, CV_8UC3, cv::Scalar(128, 128, 128)));

  std::ostringstream md;
  md << "| corpus | photos | face found | preprocess ms (median) | synthesis ms (median) | draw ms (median, p90) | "
        "drawing time on the arm s (median) |\n"
        "|---|---|---|---|---|---|---|\n";
  std::vector<double> eye_err, pupil_err, iou;
  for (const std::string corpus : {"aisketcher", "apdrawing", "cufs"}) {
    if (!only.empty() && only != corpus) continue;
    const auto photos = corpus_photos(shared, corpus);
    if (photos.empty()) {
      std::cerr << "no " << corpus << " photos under " << shared << "/corpus\n";
      return 2;
    }
    int found = 0, done = 0;
    std::vector<double> pre, synth, draw, drawing_s;
    for (const fs::path& photo_path : photos) {
      const auto t0 = Clock::now();
      const cv::Mat photo = read_photo(photo_path.string());
      const PortraitResult r = pipeline->run(photo);
      found += !r.universal;
      pre.push_back(r.timings.preprocess_ms());
      synth.push_back(r.timings.synthesis_ms);
      if (plan && corpus != "cufs") {
        plan_options.input = photo_path.string();
        plan_options.raster = r.candidates[0].sketch;
        const PlanOutcome o = run_plan_pipeline(plan_options);
        draw.push_back(ms_since(t0));
        // The arm's time (the firmware 4.10 model with the board's CPU), as every bench table reports it;
        // the planned time for a profile without a firmware model.
        const double planned = o.trajectory.samples.empty() ? 0.0 : o.trajectory.samples.back().t;
        drawing_s.push_back(
            o.trajectory.samples.empty()
                ? 0.0
                : seconds_on_board(trajectory_to_gcode(o.trajectory, plan_options.profile), plan_options.profile)
                      .value_or(planned));
      }
      if (corpus == "apdrawing" && !r.universal) {
        const fs::path stem = photo_path.stem();
        const auto truth =
            read_landmarks5(photo_path.parent_path().parent_path() / "landmarks5" / (stem.string() + ".txt"));
        if (truth.size() >= 2) {
          eye_err.push_back(cv::norm(r.landmarks->first_eye() - truth[0]));
          eye_err.push_back(cv::norm(r.landmarks->second_eye() - truth[1]));
          pupil_err.push_back(cv::norm(locate_pupil(photo, *r.landmarks, 36) - truth[0]));
          pupil_err.push_back(cv::norm(locate_pupil(photo, *r.landmarks, 42) - truth[1]));
        }
        const cv::Mat mask =
            cv::imread((photo_path.parent_path().parent_path() / "background_masks" / photo_path.filename()).string(),
                       cv::IMREAD_GRAYSCALE);
        if (!mask.empty()) {
          // The masks are soft, white on the portrait: threshold at half, then bring them into the aligned frame.
          const AlignedFace a = align_face(photo, *r.landmarks);
          cv::Mat warped;
          cv::warpAffine(mask, warped, cv::Mat(a.transform), r.classes.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
          const cv::Mat truth_fg = warped >= 128, ours = r.classes != kBackground;
          iou.push_back(double(cv::countNonZero(truth_fg & ours)) / std::max(1, cv::countNonZero(truth_fg | ours)));
        }
      }
      if (++done % 20 == 0) std::cerr << corpus << ": " << done << "/" << photos.size() << "\n";
    }
    md << "| " << corpus << " | " << photos.size() << " | " << found << " ("
       << fmt(100.0 * found / double(photos.size()), 0) << "%) | " << fmt(median(pre), 0) << " | "
       << fmt(median(synth), 0) << " | "
       << (draw.empty() ? "–" : fmt(median(draw), 0) + ", " + fmt(quantile(draw, 0.9), 0)) << " | "
       << (drawing_s.empty() ? "–" : fmt(median(drawing_s), 1)) << " |\n";
  }
  md << "\nAPDrawing (39 aligned photos): eye-centre error against the 5-point landmarks, median "
     << fmt(median(eye_err), 2) << " px, p90 " << fmt(quantile(eye_err, 0.9), 2)
     << " px with the eye centre as the mean of the six dlib eye-contour points, median " << fmt(median(pupil_err), 2)
     << " px, p90 " << fmt(quantile(pupil_err, 0.9), 2)
     << " px with the located pupil (`locate_pupil`, what alignment uses; at 512 px). Background IoU against "
     << "the masks (soft masks, white on the portrait, thresholded at 128 and warped into the aligned frame): median "
     << fmt(median(iou), 3) << ", p10 " << fmt(quantile(iou, 0.1), 3) << ", worst " << fmt(quantile(iou, 0.0), 3)
     << ".\n";
  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << md.str();
  return 0;
}
