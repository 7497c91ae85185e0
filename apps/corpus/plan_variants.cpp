#include "apps/corpus/plan_variants.hpp"

#include <chrono>
#include <memory>
#include <sstream>

#include "apps/pipeline/plan_outputs.hpp"
#include "apps/pipeline/plan_report.hpp"
#include "apps/pipeline/portrait_outputs.hpp"
#include "core/input_error.hpp"
#include "robot/gcode/gcode_writer.hpp"

namespace aisketch {

std::vector<Variant> parse_variants(const std::string& spec, const std::vector<std::string>& common) {
  std::vector<Variant> out;
  std::stringstream list(spec);
  for (std::string token; std::getline(list, token, ',');) {
    if (token.empty()) continue;
    std::string label, rest = token;
    if (const auto eq = token.find('='); eq != std::string::npos && eq < token.find(':')) {
      label = token.substr(0, eq);
      rest = token.substr(eq + 1);
    }
    std::stringstream parts(rest);
    std::string base;
    std::getline(parts, base, ':');
    Variant v;
    v.label = label.empty() ? rest : label;
    const auto set = [&](ExtractorMethod extractor, OrderMode order, TimingMode timing, CleanupMode cleanup) {
      v.flags.extractor = extractor;
      v.flags.cleanup = cleanup;
      v.flags.order = order;
      v.flags.timing = timing;
    };
    if (base == "naive")
      set(ExtractorMethod::Paper, OrderMode::Paper, TimingMode::Trapezoid, CleanupMode::None);
    else if (base == "greedy")
      set(ExtractorMethod::Paper, OrderMode::Greedy, TimingMode::Trapezoid, CleanupMode::None);
    else if (base == "ours")
      set(kDefaultExtractor, OrderMode::Time, kDefaultTiming, kDefaultCleanup);
    else
      throw InputError("--variants: unknown variant '" + base + "' in '" + token + "' (naive, greedy, ours)");
    for (const auto& kv : common) apply_setting(v.flags, kv);
    for (std::string kv; std::getline(parts, kv, ':');) apply_setting(v.flags, kv);
    for (const auto& other : out) {
      if (other.label == v.label)
        throw InputError("--variants: '" + v.label + "' appears twice; give one a label (label=base:key=value)");
    }
    out.push_back(std::move(v));
  }
  if (out.empty()) throw InputError("--variants is empty");
  return out;
}

nlohmann::json plan_row(const InputFile& input, InputKind kind, const Variant& variant) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  PlanOptions options = plan_options_from(variant.flags, input.path.string());
  nlohmann::json vision;
  if (kind == InputKind::Photo) {
    const PortraitResult r = default_portrait_pipeline().run(read_photo(input.path.string()));
    options.raster = r.candidates.front().sketch;
    vision = {{"path", r.universal ? "universal" : "face"},
              {"preprocess_ms", r.timings.preprocess_ms()},
              {"synthesis_ms", r.timings.synthesis_ms}};
  }
  PlanOutcome o = run_plan_pipeline(options);
  nlohmann::json report = make_plan_report(options, o);
  report.erase("warnings");
  report.erase("input");
  if (o.limit_issues.empty() && o.safety.ok()) {
    // Writing the G-code (and the firmware estimate of report.json) is a stage of `plan` too.
    const auto tw = Clock::now();
    const std::string gcode = o.gcode.empty() ? trajectory_to_gcode(o.trajectory, options.profile) : o.gcode;
    report["firmware_estimate"] = firmware_estimate_report(gcode, o.trajectory, options.profile, &o.plan);
    report["firmware_estimate"].erase("largest_excess_lines");
    report["firmware_estimate"].erase("model");
    report["firmware_estimate"]["errors"] = report["firmware_estimate"].value("errors", nlohmann::json::array()).size();
    set_time_on_arm(report, report["firmware_estimate"]);
    const double write_ms = std::chrono::duration<double, std::milli>(Clock::now() - tw).count();
    report["runtime_ms"]["write"] = write_ms;
    report["runtime_ms"]["total"] = report["runtime_ms"]["total"].get<double>() + write_ms;
  }
  if (!vision.is_null()) report["vision"] = vision;
  nlohmann::json row = {
      {"input", input.id}, {"variant", variant.label}, {"ok", o.limit_issues.empty() && o.safety.ok()}};
  const nlohmann::json flat = report.flatten();
  for (const auto& [k, v] : flat.items()) row[k.substr(1)] = v;  // "/time_s/on_arm" → "time_s/on_arm"
  row["wall_ms"] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return row;
}

}  // namespace aisketch
