#include "apps/station/candidate_maker.hpp"

#include <algorithm>
#include <iostream>

#include "apps/pipeline/plan_outputs.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "apps/pipeline/stroke_ranks.hpp"
#include "core/input_error.hpp"
#include "core/input_limits.hpp"
#include "kinematics/workcell.hpp"
#include "planning/stroke_renderer.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/gcode_writer.hpp"

namespace aisketch {

CandidateMaker::CandidateMaker(const CandidateSettings& settings)
    : settings_(settings), portraits_(std::make_unique<PortraitQueue>(settings.portrait)) {}

CandidateMaker::~CandidateMaker() = default;

MadeCandidates CandidateMaker::make(const std::string& photo_bytes, double time_budget_s) const {
  PlanFlags plan = settings_.plan;
  if (time_budget_s >= 0) plan.time_budget_s = time_budget_s;
  const cv::Mat photo = decode_photo(photo_bytes, "the uploaded photo");
  const PortraitResult portrait = portraits_->run(photo);
  MadeCandidates made;
  made.universal = portrait.universal;
  std::string last_refusal;
  for (std::size_t i = 0; i < portrait.candidates.size(); ++i) {
    PlanOptions options = plan_options_from(plan, "candidate " + std::to_string(i + 1));
    options.raster = portrait.candidates[i].sketch;
    options.stroke_ranks =
        stroke_ranks_from_parsing(portrait.classes, options.raster.size());  // what a time budget keeps
    PlanOutcome o;
    try {
      o = run_plan_pipeline(options);
    } catch (const InputError& e) {
      last_refusal = e.what();
      continue;
    } catch (const LimitError& e) {  // a time budget too short for this portrait's features
      last_refusal = e.what();
      continue;
    }
    if (!o.limit_issues.empty() || !o.safety.ok() || o.plan.steps.empty()) {
      last_refusal = o.plan.steps.empty() ? "the sketch has no strokes to draw" : "the plan leaves the robot's limits";
      continue;
    }
    const Workcell cell(options.profile);
    Candidate c;
    c.index = int(made.candidates.size()) + 1;
    c.style = portrait.candidates[i].style;
    c.strokes = int(o.plan.steps.size());
    c.gcode = o.gcode.empty() ? trajectory_to_gcode(o.trajectory, options.profile) : o.gcode;
    c.seconds = seconds_on_board(c.gcode, options.profile)
                    .value_or(o.trajectory.duration());  // what the arm takes, not the plan
    c.lines = int(std::count(c.gcode.begin(), c.gcode.end(), '#'));
    c.sketch_png = png_bytes(portrait.candidates[i].sketch);
    c.preview_png = png_bytes(render_plan_preview(o.plan, cell.paper_width_mm(), cell.paper_height_mm(),
                                                  options.profile.pen_width_mm, settings_.preview_px_per_mm));
    made.candidates.push_back(std::move(c));
  }
  if (made.candidates.empty()) throw InputError("no portrait of this photo can be drawn: " + last_refusal);
  return made;
}

CandidateWorkers::CandidateWorkers(JobStore& store, const CandidateSettings& settings, int threads)
    : store_(store), settings_(settings), maker_(settings) {
  for (const std::string& id : store_.jobs_in_state(JobState::Synthesizing)) queue_.push_back(id);
  for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { work(); });
}

CandidateWorkers::~CandidateWorkers() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  for (auto& t : threads_) t.join();
}

void CandidateWorkers::enqueue(const std::string& job) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(job);
  }
  cv_.notify_one();
}

void CandidateWorkers::work() {
  for (;;) {
    std::string id;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      id = queue_.front();
      queue_.pop_front();
    }
    try {
      const JobRecord job = store_.job(id);
      if (job.state != JobState::Synthesizing) continue;  // cancelled while waiting
      const MadeCandidates made = maker_.make(store_.photo(id), job.time_budget_s);
      store_.set_candidates(id, made.candidates, made.universal);
    } catch (const JobNotFound&) {
    } catch (const std::exception& e) {
      store_.fail(id, e.what());
    }
  }
}

}  // namespace aisketch
