#include "apps/pipeline/plan_flags.hpp"

#include "apps/pipeline/data_paths.hpp"
#include "apps/pipeline/pen_catalog.hpp"
#include "apps/pipeline/plan_settings.hpp"
#include "core/input_error.hpp"
#include "core/number_text.hpp"
#include "io/json_fields.hpp"
#include "kinematics/workcell_check.hpp"

#include <optional>
#include <regex>
#include <type_traits>
#include <variant>

namespace aisketch {

void add_plan_flags(CLI::App* cmd, PlanFlags& f) {
  for (const PlanSetting& s : plan_settings()) {
    if (s.flag.empty()) continue;
    std::visit(
        [&](auto member) {
          using T = std::remove_reference_t<decltype(f.*member)>;
          if constexpr (std::is_enum_v<T>) {
            // A mode: parsed as the flag is read, its name's error as CLI11's (exit 2).
            const std::string flag = s.flag;
            CLI::Option* opt = cmd->add_option_function<std::string>(
                s.flag,
                [&f, member](const std::string& name) {
                  try {
                    f.*member = parse_plan_mode<T>(name);
                  } catch (const InputError& e) {
                    throw CLI::ValidationError(e.what());
                  }
                },
                s.help);
            if (s.show_default) opt->default_str(to_string(f.*member));
          } else {
            CLI::Option* opt = cmd->add_option(s.flag, f.*member, s.help);
            if constexpr (!std::is_same_v<T, std::string>) {
              if (s.lo < s.hi) opt->check(CLI::Range(T(s.lo), T(s.hi)));
            }
            if (s.show_default) opt->capture_default_str();
          }
        },
        s.field);
  }
}

PlanOptions plan_options_from(const PlanFlags& f, const std::string& input) {
  PlanOptions options;
  options.input = input;
  options.threshold = f.threshold;
  options.sample_period_s = f.sample_period_s;
  options.extraction.tracer.simplify_px = f.simplify_px;
  options.extraction.method = f.extractor;
  options.order.mode = f.order;
  options.order.time_limit_ms = f.order_time_ms;
  options.order.seed = f.seed;
  options.timing = f.timing;
  options.corner_deviation_mm = f.corner_deviation_mm;
  options.order.max_kicks = f.max_kicks;
  options.order.stall_kicks_per_stroke = f.order_stall_kicks;
  options.simplify_mm = f.detail_mm;
  options.min_stroke_mm = f.min_stroke_mm;
  options.time_budget_s = f.time_budget_s;
  options.extraction.speckle_px = f.speckle_px;
  options.extraction.join_reach_brushes = f.join_reach_brushes;
  options.extraction.join_off_ink_px = f.join_off_ink_px;
  options.extraction.medial.outline_smooth_px = f.outline_smooth_px;
  options.cleanup.mode = f.cleanup;
  options.cleanup.bridge.max_gap_brushes = f.bridge_gap_brushes;
  options.cleanup.bridge.max_turn_deg = f.bridge_turn_deg;
  options.cleanup.merge.max_apart_brushes = f.merge_apart_brushes;
  options.cleanup.merge.min_inner_run_mm = f.merge_inner_run_mm;
  options.cleanup.fit_tolerance_brushes = f.fit_tolerance_brushes;
  options.cleanup.fit_chord_ratio = f.fit_chord_ratio;
  options.measure_fidelity = f.measure_fidelity;
  options.trajectory = f.trajectory;
  const std::string path = resolve_robot_profile(f.robot);
  std::vector<std::pair<std::string, std::string>> overrides = f.profile_overrides;
  if (!f.pen.empty() && f.pen_width_mm > 0)
    throw InputError("--pen " + f.pen + " and --pen-width " + std::to_string(f.pen_width_mm) +
                     " name two pens; give one");
  if (f.pen_width_mm > 0) overrides.emplace_back("pen.width_mm", std::to_string(f.pen_width_mm));
  if (!f.pen.empty())
    overrides.emplace_back("pen.width_mm",
                           std::to_string(find_pen(load_pen_catalog(pen_catalog_path()), f.pen).width_mm));
  if (overrides.empty()) {
    options.profile = load_robot_profile(path);
    return options;
  }
  nlohmann::json j = read_json_file(path);
  for (const auto& [key, value] : overrides) {
    nlohmann::json::json_pointer ptr("/" + std::regex_replace(key, std::regex("\\."), "/"));
    if (!j.contains(ptr)) throw InputError("--set profile." + key + ": the profile has no field '" + key + "'");
    nlohmann::json& slot = j[ptr];
    try {
      slot = slot.is_number() ? nlohmann::json(std::stod(value)) : nlohmann::json(value);
    } catch (const std::exception&) {
      throw InputError("--set profile." + key + "=" + value + ": not a number");
    }
  }
  try {
    options.profile = robot_profile_from_json(j);
    validate_workcell(options.profile);
  } catch (const ConfigError& e) {
    throw InputError(std::string("--set: ") + e.what());
  }
  return options;
}

void apply_setting(PlanFlags& f, const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError("--set '" + kv + "': expected key=value");
  const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
  if (key.rfind("profile.", 0) == 0) {
    f.profile_overrides.emplace_back(key.substr(8), value);
    return;
  }
  const PlanSetting* s = find_plan_setting(key);
  if (!s) throw InputError("--set: unknown key '" + key + "' (" + plan_setting_keys() + ")");
  std::visit(
      [&](auto member) {
        using T = std::remove_reference_t<decltype(f.*member)>;
        if constexpr (std::is_enum_v<T>) {
          f.*member = parse_plan_mode<T>(value);
        } else if constexpr (std::is_same_v<T, std::string>) {
          if (s->check_text) s->check_text(value);
          f.*member = value;
        } else {
          const std::optional<double> parsed = parse_number(value);
          if (!parsed) throw InputError("--set " + key + "=" + value + ": not a number");
          const double v = *parsed;
          if (!(v >= s->lo && v <= s->hi))
            throw InputError("--set " + key + "=" + value + ": outside " + std::to_string(s->lo) + "…" +
                             std::to_string(s->hi));
          f.*member = T(v);
        }
      },
      s->field);
}

}  // namespace aisketch
