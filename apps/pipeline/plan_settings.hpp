// The planner's settings, declared once: each row is a key (what `--set key=value` and `bench`
// variants name), the command-line flag if the setting has one (plan, draw and batch), the range a
// number must lie in, its help and the PlanFlags field it sets. The row drives both the CLI11 flag
// (range check, help, the field's default shown) and `--set`; a new knob is a PlanFlags field and one
// row here (and its use in plan_options_from). Modelled on OMPL's declareParam. The default lives in
// the PlanFlags initializer, once.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/pipeline/plan_flags.hpp"

namespace aisketch {

struct PlanSetting {
  // The field, by type: a number (double, int, long, uint32_t) within [lo, hi], a mode (parsed from its
  // name by parse_plan_mode), or text (a name or a path), which check_text checks when given.
  using Field = std::variant<double PlanFlags::*, int PlanFlags::*, long PlanFlags::*, uint32_t PlanFlags::*,
                             std::string PlanFlags::*, OrderMode PlanFlags::*, TimingMode PlanFlags::*,
                             ExtractorMethod PlanFlags::*, CleanupMode PlanFlags::*, TrajectoryDetail PlanFlags::*>;
  std::string key;   // --set key
  std::string flag;  // "--order-stall"; empty: --set only (a study knob)
  Field field;
  double lo = 0, hi = 0;
  std::string help;
  std::vector<std::string> aliases{};                // older --set names still taken
  void (*check_text)(const std::string&) = nullptr;  // text fields: throws InputError on a bad value
  bool show_default = true;                          // the flag's help shows the field's default
};

// A mode of the planner by its name (the enum's own parser); an InputError that names the flag and
// the choices otherwise ("--order must be 'file', … not 'fastest'").
template <class Mode>
Mode parse_plan_mode(const std::string& name);
template <>
OrderMode parse_plan_mode<OrderMode>(const std::string& name);
template <>
TimingMode parse_plan_mode<TimingMode>(const std::string& name);
template <>
ExtractorMethod parse_plan_mode<ExtractorMethod>(const std::string& name);
template <>
CleanupMode parse_plan_mode<CleanupMode>(const std::string& name);
template <>
TrajectoryDetail parse_plan_mode<TrajectoryDetail>(const std::string& name);

// Every setting, in the order `--help` lists the flags.
const std::vector<PlanSetting>& plan_settings();

// The row `--set` takes for key (a key or an alias); nullptr when none.
const PlanSetting* find_plan_setting(const std::string& key);

// "threshold, simplify_px, …, profile.<field>": the keys for an unknown-key message.
std::string plan_setting_keys();

}  // namespace aisketch
