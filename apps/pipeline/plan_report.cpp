#include "apps/pipeline/plan_report.hpp"

#include "kinematics/uarm_kinematics.hpp"
#include "robot/firmware/firmware_pen_up_cost.hpp"
#include "robot/motion/safety_check.hpp"

namespace aisketch {

nlohmann::json cleanup_report(CleanupMode asked, const StrokeCleanupStats& c) {
  return {{"mode", to_string(asked)},
          {"steps", to_string(c.mode)},
          {"strokes_before", c.strokes_before},
          {"strokes_after", c.strokes_after},
          {"pen_down_before_mm", c.pen_down_before_mm},
          {"pen_down_after_mm", c.pen_down_after_mm},
          {"merges", c.merge.merges},
          {"merged_mm", c.merge.merged_mm},
          {"lines_merged_whole", c.merge.strokes_removed},
          {"bridges", c.bridge.bridges},
          {"bridged_mm", c.bridge.bridged_mm},
          {"vertices_before", c.vertices_before},
          {"vertices_after", c.vertices_after}};
}

namespace {

// report.json's "order": the mode run, the cost it minimized (named), its figures and its bound.
nlohmann::json order_report(const PlanOptions& options, const OrderStats& order) {
  return {{"mode", order.mode},
          {"cost", FirmwarePenUpCost::applies_to(options.profile) ? "firmware 4.10 time of the written pen-up moves"
                                                                  : "planned pen-up move time"},
          {"pen_up_time_s", order.pen_up_cost},
          {"pen_up_distance_mm", order.pen_up_distance},
          {"lower_bound_s", order.bound},
          {"bound_method", order.bound_method},
          {"gap_percent", order.gap_percent},
          {"exact", order.exact},
          {"kicks", order.kicks},
          {"last_improving_kick", order.last_improving_kick},
          {"hit_time_limit", order.hit_time_limit},
          {"stalled", order.stalled},
          {"runtime_ms", order.runtime_ms}};
}

// Milliseconds per stage (a stage run more than once, a time budget's retries, sums) and in all.
nlohmann::json runtime_report(const StageTimes& stages) {
  nlohmann::json runtime = nlohmann::json::object();
  double total_ms = 0;
  for (const auto& [stage, ms] : stages) {
    runtime[stage] = runtime.value(stage, 0.0) + ms;
    total_ms += ms;
  }
  runtime["total"] = total_ms;
  return runtime;
}

}  // namespace

nlohmann::json make_plan_report(const PlanOptions& options, const PlanOutcome& o) {
  using nlohmann::json;
  const auto& samples = o.trajectory.samples;
  double down_mm = 0, up_mm = 0;
  int lifts = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double d = (samples[i].tool_mm - samples[i - 1].tool_mm).norm();
    if (samples[i].phase == MotionPhase::Draw) down_mm += d;
    if (samples[i].phase == MotionPhase::Travel) up_mm += d;
    if (samples[i - 1].pen_down && !samples[i].pen_down) ++lifts;
  }
  const PhaseTimes t = o.trajectory.phase_times();
  const json runtime = runtime_report(o.runtime_ms);
  json limits = {{"ok", o.limit_issues.empty()}, {"violations", o.limit_issues.size()}};
  if (!o.limit_issues.empty()) {
    const LimitIssue& f = o.limit_issues.front();
    limits["first"] = {{"t_s", f.t},
                       {"tool_mm", {f.tool_mm.x(), f.tool_mm.y(), f.tool_mm.z()}},
                       {"violation", to_string(f.violation)}};
  }
  const json safety = safety_report_json(o.safety);
  json report = {
      {"input", options.input},
      {"input_kind", to_string(o.format)},
      {"robot", options.profile.name},
      {"pen_width_mm", options.profile.pen_width_mm},
      {"extractor", extractor_description(options.extraction.method)},
      {"order", order_report(options, o.order)},
      {"filters",
       {{"specks_removed", o.extraction.specks_removed}, {"short_strokes_dropped", o.short_strokes_dropped}}},
      {"cleanup", cleanup_report(options.cleanup.mode, o.cleanup)},
      {"extraction",
       {{"line_strokes", o.extraction.line_strokes},
        {"fill_strokes", o.extraction.fill_strokes},
        {"marks", o.extraction.marks.marks},
        {"fill_loops", o.extraction.marks.loops},
        {"fill_raster_fallbacks", o.extraction.marks.raster_fallbacks},
        {"joins", o.extraction.joins.joins},
        {"joins_mm", o.extraction.joins.joined_mm}}},
      {"pen_up_routing",
       {{"obstacles", options.profile.obstacles.size()},
        {"moves_checked", o.routing.checked},
        {"moves_rerouted", o.routing.blocked},
        {"runtime_ms", o.routing.planning_ms}}},
      {"timing", options.timing == TimingMode::Optimal ? "topp-ra with blended corners (pen down), trapezoid (pen up)"
                                                       : "trapezoid per segment"},
      {"strokes", o.plan.steps.size()},
      {"pen_lifts", lifts},
      {"pen_down_mm", down_mm},
      {"pen_up_mm", up_mm},
      // The arm's time is the planner's own until write_plan_outputs has the firmware model's
      // (set_time_on_arm); on_arm_clock says which it is.
      {"time_s",
       {{"on_arm", o.trajectory.duration()},
        {"on_arm_clock", "planned"},
        {"planned", o.trajectory.duration()},
        {"planned_drawing", t.draw},
        {"planned_travel", t.travel},
        {"planned_lifts", t.lift}}},
      {"trajectory_samples", samples.size()},
      {"limits", limits},
      {"safety", safety},
      {"runtime_ms", runtime},
      {"warnings", o.warnings},
      {"mode_rewrites", o.mode_rewrites},
  };
  if (o.format == SketchFormat::Raster)
    report["sketch"] = {{"width_px", o.sketch.width_px},
                        {"height_px", o.sketch.height_px},
                        {"mm_per_px", o.sketch.mm_per_px},
                        {"ink_fraction", o.sketch.ink_fraction}};
  if (o.budget) {
    const TimeBudgetReport& b = *o.budget;
    report["time_budget"] = {{"budget_s", b.budget_s},
                             {"planned_s", b.planned_s},
                             {"on_arm_s", b.on_arm_s},
                             {"full_s", b.full_s},
                             {"fitted_s", b.fitted_s},
                             {"shortest_s", b.shortest_s},
                             {"strokes_kept", b.strokes_kept},
                             {"strokes_dropped", b.strokes_dropped},
                             {"strokes_oversized", b.strokes_oversized},
                             {"essential", b.essential},
                             {"length_kept_mm", b.length_kept_mm},
                             {"length_dropped_mm", b.length_dropped_mm},
                             {"probes", b.probes},
                             {"f_full", b.f_full},
                             {"f_kept", b.f_kept},
                             {"met", b.on_arm_s <= b.budget_s}};
  }
  if (o.fidelity)
    report["fidelity"] = {
        {"recall", o.fidelity->recall}, {"precision", o.fidelity->precision}, {"f_score", o.fidelity->f_score}};
  return report;
}

}  // namespace aisketch
