// The firmware's time against ours: every corpus plan (the AiSketcher paper's sketches, the plotter
// SVGs, our portraits) is written as firmware 4.x G-code and run through ../shared/tools/fwsim (the
// firmware's own planner, a separate GPL program) and through robot/firmware_time_estimator, with and
// without the board's CPU cost. Prints, against the targets of issue 18: firmware errors, the
// estimator's worst relative error, the firmware time of `ours` and of `naive`, and their ratio, and
// every plan against a lower bound for the firmware (robot/firmware/firmware_time_bound.hpp), corpus by corpus and
// part by part, and that the bound never exceeds fwsim.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "apps/corpus/corpus_files.hpp"
#include "apps/corpus/corpus_inputs.hpp"
#include "apps/pipeline/plan_pipeline.hpp"
#include "apps/corpus/plan_variants.hpp"
#include "benchmarks/report_format.hpp"
#include "robot/firmware/firmware_time_bound.hpp"
#include "robot/firmware/firmware_time_estimator.hpp"
#include "robot/gcode/feedrate.hpp"
#include "robot/gcode/gcode_lines.hpp"
#include "robot/gcode/gcode_writer.hpp"

namespace fs = std::filesystem;
using namespace aisketch;

namespace {

// fwsim's JSON for one file; empty when it failed.
nlohmann::json run_fwsim(const std::string& fwsim, const fs::path& gcode, const Vec3& start, bool cpu) {
  std::ostringstream cmd;
  cmd << "'" << fwsim << "' '" << gcode.string() << "' --start " << start.x() << "," << start.y() << "," << start.z()
      << (cpu ? " --avr-cpu" : "") << " 2>/dev/null";
  FILE* p = popen(cmd.str().c_str(), "r");
  if (!p) return {};
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  if (pclose(p) != 0) return {};
  return nlohmann::json::parse(out, nullptr, false);
}

// The writer before this one, as the baseline: one G1 per trajectory waypoint, F the plan's peak joint
// speed on the segment (without the M204 line firmware 4.10 refuses).
std::string per_waypoint_gcode(const Trajectory& trajectory, const RobotProfile& profile) {
  GcodeLineWriter w(true, profile.gcode.max_line_chars);
  w.command("M2400 S" + std::to_string(profile.gcode.work_mode));
  const SegmentPeaks peaks = segment_peaks(trajectory);
  for (std::size_t i = 0; i < trajectory.samples.size(); ++i) {
    const TrajectorySample& s = trajectory.samples[i];
    if (!s.waypoint) continue;
    const double f =
        i == 0 ? profile.gcode.max_feedrate : feedrate_for_joint_speed(peaks.joint_deg_s[i], profile.gcode);
    w.command("G1 X" + compact_number(s.tool_mm.x(), 2) + " Y" + compact_number(s.tool_mm.y(), 2) + " Z" +
              compact_number(s.tool_mm.z(), 2) + " F" + compact_number(f, 2));
  }
  return w.str();
}

struct Row {
  std::string corpus, input, variant;
  double fw = 0, fw_cpu = 0, est = 0, est_cpu = 0, planned = 0, baseline_cpu = 0;
  double fw_cpu_pen_down = 0;                                          // fwsim's pen-down share of fw_cpu
  double bound = 0, bound_down = 0, bound_up = 0, bound_up_order = 0;  // robot/firmware_time_bound
  double order_gap_percent = 0;  // the ordering's own gap (solvers/order_bound.hpp under its cost)
  int fw_errors = 0, est_errors = 0, lines = 0;
  // fwsim's board_wear: setting saves (M204, $N=), EEPROM bytes written, M204s outside A = 0~5; and
  // the estimator's count of saves after the first move.
  int saves = 0, eeprom_bytes = 0, m204_outside = 0, saves_after_first_move = 0;
  double m204_max = 0;
  std::vector<double> accel_alt_s{};  // the same plan written under each of kAccelAlternatives (fwsim, CPU on)
};

// The same plans written under other G0 accelerations than the profile's documented default, to show
// what staying within A = 0~5 costs: the G0 acceleration, and the cap on a pen-down G0's base joint.
struct AccelAlternative {
  const char* name;
  double g0_accel, pen_down_base_accel;
};
constexpr AccelAlternative kAccelAlternatives[] = {
    {"A10 throughout (a fresh board's default, past the documented 0~5)", 10.0, 10.0},
    {"A5, the base held to 1.3 in pen-down G0s (firmware 4.10's cap on a G1's base)", 5.0, 1.3},
    {"A1.3 throughout (the protocol document's suggestion)", 1.3, 1.3},
};

double rel(double a, double b) { return b > 0 ? std::abs(a - b) / b : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Firmware 4.10 time of every corpus plan: fwsim against our estimator, ours against naive"};
  std::string shared = std::getenv("AISKETCH_SHARED") ? std::getenv("AISKETCH_SHARED") : "../shared", out, json_out,
              portraits;
  std::string variants_spec = "ours,naive";
  std::size_t limit = 0;
  app.add_option("--shared", shared, "The shared data folder (corpora, tools/fwsim)")->capture_default_str();
  app.add_option("--variants", variants_spec,
                 "Planner variants (apps/plan_variants); the first is the one measured against the others")
      ->capture_default_str();
  app.add_option("--portraits", portraits, "A folder of our own portrait sketches (PNG) to include");
  app.add_option("--limit", limit, "Plan at most this many inputs per corpus (0: all)");
  std::string only = "aisketcher,plotter_svg,portraits";
  app.add_option("--corpora", only, "Which corpora to run")->capture_default_str();
  app.add_option("--out", out, "Write the Markdown report here");
  app.add_option("--json", json_out, "Write every row as JSON here");
  CLI11_PARSE(app, argc, argv);

  const std::string fwsim = shared + "/tools/fwsim/fwsim";
  if (!fs::exists(fwsim)) {
    std::cerr << "bench_firmware: no fwsim at " << fwsim << " (set --shared or AISKETCH_SHARED); nothing measured\n";
    return 2;
  }
  std::vector<std::pair<std::string, std::vector<InputFile>>> corpora;
  {
    std::vector<InputFile> sketches;
    for (const fs::path& p : aisketcher_sketches(shared))
      sketches.push_back({fs::relative(p, shared + "/corpus").string(), p});
    corpora.emplace_back("aisketcher", sketches);
    std::vector<InputFile> svgs;
    if (fs::is_directory(shared + "/corpus/plotter_svg"))
      svgs = collect_inputs({shared + "/corpus/plotter_svg"}, InputKind::Svg);
    corpora.emplace_back("plotter_svg", svgs);
    std::vector<InputFile> ours = {
        {"demo_portrait.png", fs::path(AISKETCH_BENCH_DATA_DIR) / "fixtures/demo_portrait.png"}};
    if (!portraits.empty()) {
      for (const InputFile& f : collect_inputs({portraits}, InputKind::Sketch)) ours.push_back(f);
    }
    corpora.emplace_back("portraits", ours);
  }
  const std::vector<Variant> variants = parse_variants(variants_spec, {});
  const fs::path tmp = fs::temp_directory_path() / ("bench_firmware_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  std::vector<Row> rows;
  for (const auto& [corpus, inputs] : corpora) {
    if (("," + only + ",").find("," + corpus + ",") == std::string::npos) continue;
    std::size_t done = 0;
    for (const InputFile& input : inputs) {
      if (limit && done >= limit) break;
      ++done;
      for (const Variant& v : variants) {
        PlanOptions options = plan_options_from(v.flags, input.path.string());
        PlanOutcome o;
        try {
          o = run_plan_pipeline(options);
        } catch (const std::exception& e) {
          std::cerr << "  " << input.id << " (" << v.label << "): " << e.what() << "\n";
          continue;
        }
        if (!o.limit_issues.empty() || !o.safety.ok()) {
          std::cerr << "  " << input.id << " (" << v.label << "): plan outside the limits, skipped\n";
          continue;
        }
        const std::string gcode = trajectory_to_gcode(o.trajectory, options.profile);
        const fs::path file = tmp / "drawing.gcode";
        std::ofstream(file) << gcode;
        Row r{corpus, input.id, v.label};
        r.planned = o.trajectory.duration();
        const Vec3 start = options.profile.home_mm;
        const nlohmann::json a = run_fwsim(fwsim, file, start, false), b = run_fwsim(fwsim, file, start, true);
        if (!a.is_object() || !b.is_object()) {
          std::cerr << "  " << input.id << ": fwsim failed\n";
          continue;
        }
        r.fw = a.value("total_s", 0.0);
        r.fw_cpu = b.value("total_s", 0.0);
        r.fw_cpu_pen_down = b.value("pen_down_s", 0.0);
        r.fw_errors = a.contains("errors") ? a["errors"].value("count", 0) : 0;
        if (b.contains("board_wear")) {
          const nlohmann::json& w = b["board_wear"];
          r.saves = w.value("lines_that_saved_settings", 0);
          r.eeprom_bytes = w.value("eeprom_byte_writes", 0);
          if (w.contains("m204")) {
            r.m204_outside = w["m204"].value("outside_documented_0_to_5", 0);
            r.m204_max = w["m204"].value("max_a", 0.0);
          }
        }
        FirmwareModel ideal, avr;
        avr.cpu = FirmwareCpu::avr();
        const FirmwareEstimate e = estimate_firmware_time(gcode, options.profile, ideal);
        r.est = e.total_s;
        r.est_errors = int(e.errors.size());
        const FirmwareEstimate ec = estimate_firmware_time(gcode, options.profile, avr);
        r.est_cpu = ec.total_s;
        r.saves_after_first_move = ec.board_wear.saves_after_first_move;
        r.lines = e.moves;
        {
          const FirmwareTimeBound bound = firmware_time_bound(o.plan, gcode, options.profile);
          r.bound = bound.total_s();
          r.bound_down = bound.pen_down_s;
          r.bound_up = bound.pen_up_s;
          r.bound_up_order = bound.pen_up_order_s;
          r.order_gap_percent = o.order.gap_percent;
        }
        if (&v == &variants.front()) {
          if (corpus == "aisketcher") {
            for (const AccelAlternative& alt : kAccelAlternatives) {
              RobotProfile p = options.profile;
              p.firmware_settings.g0_accel.value = alt.g0_accel;
              p.firmware_settings.pen_down_base_accel.value = alt.pen_down_base_accel;
              p.firmware_settings.pen_down_arm_accel.value =
                  std::max(alt.g0_accel, p.firmware_settings.pen_down_arm_accel.value);
              std::ofstream(file) << trajectory_to_gcode(o.trajectory, p);
              const nlohmann::json alt_run = run_fwsim(fwsim, file, start, true);
              r.accel_alt_s.push_back(alt_run.is_object() ? alt_run.value("total_s", 0.0) : 0.0);
            }
          }
          std::ofstream(file) << per_waypoint_gcode(o.trajectory, options.profile);
          const nlohmann::json base = run_fwsim(fwsim, file, start, true);
          if (base.is_object()) r.baseline_cpu = base.value("total_s", 0.0);
        }
        rows.push_back(r);
        std::cerr << "  " << corpus << " " << input.id << " " << v.label << ": fwsim " << fmt(r.fw, 2) << " / "
                  << fmt(r.fw_cpu, 2) << " s, ours " << fmt(r.est, 2) << " / " << fmt(r.est_cpu, 2) << " s\n";
      }
    }
  }
  fs::remove_all(tmp);

  std::ostringstream md;
  md << "# Firmware 4.10 time: fwsim against robot/firmware_time_estimator\n\n"
        "Every plan written as firmware 4.x G-code; fwsim from the profile's home (`--start`), without and with "
        "`--avr-cpu`. "
        "The board-wear columns are fwsim's `board_wear` (with `--avr-cpu`): lines that saved a setting to the EEPROM, "
        "the bytes they wrote, "
        "and the M204 accelerations against the documented A = 0~5.\n\n"
        "| corpus | variant | files | planned s | fwsim s | fwsim+CPU s | estimator err max | err max (CPU) | err "
        "median | fw errors | setting saves per file, max | EEPROM bytes per file, max | M204 A max | M204 outside 0–5 "
        "|\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  int most_saves = 0, outside_total = 0, late_saves = 0;
  double worst = 0, worst_cpu = 0;
  int fw_errors = 0;
  std::map<std::string, std::map<std::string, std::vector<double>>> by;  // corpus → variant → fw_cpu
  std::map<std::pair<std::string, std::string>, double> fw_cpu_of;
  for (const auto& [corpus, inputs] : corpora) {
    (void)inputs;
    for (const Variant& v : variants) {
      std::vector<double> planned, fw, fwc, err, errc;
      int errors = 0, saves = 0, bytes = 0, outside = 0;
      double a_max = 0;
      for (const Row& r : rows) {
        if (r.corpus != corpus || r.variant != v.label) continue;
        planned.push_back(r.planned);
        fw.push_back(r.fw);
        fwc.push_back(r.fw_cpu);
        err.push_back(rel(r.est, r.fw));
        errc.push_back(rel(r.est_cpu, r.fw_cpu));
        errors += r.fw_errors;
        saves = std::max(saves, r.saves), bytes = std::max(bytes, r.eeprom_bytes), outside += r.m204_outside,
        a_max = std::max(a_max, r.m204_max);
        late_saves += r.saves_after_first_move;
        fw_cpu_of[{r.input, r.variant}] = r.fw_cpu;
      }
      if (fw.empty()) continue;
      const double emax = *std::max_element(err.begin(), err.end()),
                   ecmax = *std::max_element(errc.begin(), errc.end());
      worst = std::max(worst, emax);
      worst_cpu = std::max(worst_cpu, ecmax);
      fw_errors += errors;
      by[corpus][v.label] = fwc;
      md << "| " << corpus << " | " << v.label << " | " << fw.size() << " | " << fmt(median(planned)) << " | "
         << fmt(median(fw)) << " | " << fmt(median(fwc)) << " | " << fmt(100 * emax, 2) << "% | " << fmt(100 * ecmax, 2)
         << "% | " << fmt(100 * median(err), 2) << "% | " << errors << " | " << saves << " | " << bytes << " | "
         << fmt(a_max, 1) << " | " << outside << " |\n";
      most_saves = std::max(most_saves, saves);
      outside_total += outside;
    }
  }
  md << "\nTimes are medians over the files.\n\n## Targets\n\n| target | measured | met |\n|---|---|---|\n";
  md << "| 0 firmware errors over every corpus plan | " << fw_errors << " | " << (fw_errors == 0 ? "yes" : "no")
     << " |\n";
  md << "| at most 1 setting save per file (fwsim board_wear), none after the first move | " << most_saves
     << " at most, " << late_saves << " after a move | " << (most_saves <= 1 && late_saves == 0 ? "yes" : "no")
     << " |\n";
  md << "| 0 accelerations outside the documented A = 0~5 | " << outside_total << " | "
     << (outside_total == 0 ? "yes" : "no") << " |\n";
  md << "| estimator within 2% of fwsim on every file, without the CPU model | " << fmt(100 * worst, 2) << "% | "
     << (worst <= 0.02 ? "yes" : "no") << " |\n";
  md << "| estimator within 2% of fwsim on every file, with the CPU model | " << fmt(100 * worst_cpu, 2) << "% | "
     << (worst_cpu <= 0.02 ? "yes" : "no") << " |\n";
  // Each missed target with by how much and, from the same figures, why.
  std::vector<std::string> misses;
  double vs_naive = -1;
  // Ours against every other variant, per file, then the median; issue 18's target is 0.40× naive.
  for (std::size_t k = 1; k < variants.size(); ++k) {
    std::vector<double> ratio;
    for (const Row& r : rows) {
      if (r.variant != variants[0].label) continue;
      const auto it = fw_cpu_of.find({r.input, variants[k].label});
      if (it != fw_cpu_of.end() && it->second > 0) ratio.push_back(r.fw_cpu / it->second);
    }
    const double m = median(ratio);
    const bool targeted = variants[k].label == "naive";
    if (targeted) vs_naive = m;
    md << "| firmware time (CPU on) of " << variants[0].label << (targeted ? " ≤ 0.40× " : " against ")
       << variants[k].label << ", median per file | " << fmt(m, 3) << "× | "
       << (targeted ? (m <= 0.40 ? "yes" : "no") : "(no target)") << " |\n";
  }
  std::ostringstream bound_md;
  {
    // Against the firmware's lower bound (robot/firmware/firmware_time_bound.hpp), per file, then the median; and
    // per part, to show where the gap is: pen down (fwsim's pen-down time over its bound), pen up
    // (fwsim's other time over its bound), and within pen up the plan's order under the bound's move
    // cost over the bound (what a better order could win at most). The bound must never exceed fwsim.
    bound_md
        << "\n## Against the lower bound\n\n"
           "robot/firmware/firmware_time_bound.hpp: the least time firmware 4.10 can take for each plan's strokes in "
           "any order and direction "
           "(report.json `time_s.on_arm_lower_bound`). Medians of per-file ratios, fwsim with the CPU; the last two "
           "columns are the "
           "highest bound over fwsim's time of any file (at most 1 where the bound holds).\n\n"
           "| corpus | variant | files | fwsim+CPU over the bound | pen down | pen up | the plan's order over the "
           "pen-up bound | order gap (the ordering's own bound) | bound over fwsim+CPU, max | bound over fwsim, max |\n"
           "|---|---|---|---|---|---|---|---|---|---|\n";
    double worst_valid = 0;
    for (const auto& [corpus, inputs] : corpora) {
      (void)inputs;
      for (const Variant& v : variants) {
        std::vector<double> ratio, down, up, order, gap;
        double over_cpu = 0, over = 0;
        for (const Row& r : rows) {
          if (r.corpus != corpus || r.variant != v.label || r.bound <= 0) continue;
          ratio.push_back(r.fw_cpu / r.bound);
          if (r.bound_down > 0) down.push_back(r.fw_cpu_pen_down / r.bound_down);
          if (r.bound_up > 0)
            up.push_back((r.fw_cpu - r.fw_cpu_pen_down) / r.bound_up), order.push_back(r.bound_up_order / r.bound_up);
          gap.push_back(r.order_gap_percent);
          over_cpu = std::max(over_cpu, r.bound / r.fw_cpu);
          over = std::max(over, r.bound / r.fw);
        }
        if (ratio.empty()) continue;
        worst_valid = std::max({worst_valid, over_cpu, over});
        bound_md << "| " << corpus << " | " << v.label << " | " << ratio.size() << " | " << fmt(median(ratio), 3)
                 << "× | " << fmt(median(down), 3) << "× | " << fmt(median(up), 3) << "× | " << fmt(median(order), 3)
                 << "× | " << fmt(median(gap), 1) << "% | " << fmt(over_cpu, 3) << " | " << fmt(over, 3) << " |\n";
      }
    }
    std::vector<double> ratio, down, up, floor_vs_naive;
    for (const Row& r : rows) {
      if (r.corpus != "aisketcher" || r.variant != variants[0].label || r.bound <= 0) continue;
      ratio.push_back(r.fw_cpu / r.bound);
      down.push_back(r.fw_cpu_pen_down / r.bound_down);
      up.push_back((r.fw_cpu - r.fw_cpu_pen_down) / r.bound_up);
      const auto it = fw_cpu_of.find({r.input, "naive"});
      if (it != fw_cpu_of.end() && it->second > 0) floor_vs_naive.push_back(r.bound / it->second);
    }
    md << "| the lower bound never above fwsim's time (with and without the CPU), over every corpus plan: the highest "
          "ratio | "
       << fmt(worst_valid, 3) << " | " << (worst_valid <= 1.0 ? "yes" : "no") << " |\n";
    if (!ratio.empty()) {
      const double m = median(ratio);
      md << "| firmware time (CPU on) of the AiSketcher sketches ≤ 1.08× the lower bound (moonshot 1.05×), median per "
            "file | "
         << fmt(m, 3) << "× (pen down " << fmt(median(down), 3) << "× its bound, pen up " << fmt(median(up), 3)
         << "×) | "
         << (m <= 1.05   ? "yes, and the moonshot"
             : m <= 1.08 ? "yes"
                         : "no")
         << " |\n";
      if (m > 1.08)
        misses.push_back("≤ 1.08× the lower bound: missed by " + fmt(m - 1.08, 3) + "×. The pen-down part is " +
                         fmt(median(down), 3) + "× its bound; the pen-up part " + fmt(median(up), 3) +
                         "× (the table below splits it).");
      if (!floor_vs_naive.empty()) {
        const double floor = median(floor_vs_naive);
        md << "| the lower bound of " << variants[0].label
           << " over naive's firmware time, median per file (the least ratio these strokes allow) | " << fmt(floor, 3)
           << "× | (no target) |\n";
        if (vs_naive > 0.40)
          misses.push_back("≤ 0.40× naive: missed by " + fmt(vs_naive - 0.40, 3) +
                           "×. It cannot be met with these strokes under the profile's caps: the lower bound of " +
                           variants[0].label + " is already " + fmt(floor, 3) +
                           "× naive's time (its pen-down length at the drawing cap takes that long); only fewer "
                           "pen-down millimetres or a "
                           "higher drawing cap would reach it.");
      }
    }
  }
  {
    std::vector<double> ratio, base;
    for (const Row& r : rows) {
      if (r.corpus != "aisketcher" || r.variant != variants[0].label || r.baseline_cpu <= 0) continue;
      ratio.push_back(r.fw_cpu / r.baseline_cpu);
      base.push_back(r.baseline_cpu);
    }
    if (!ratio.empty()) {
      const double m = median(ratio);
      md << "| firmware time (CPU on) of the AiSketcher sketches ≤ 0.85× the per-waypoint G-code of the same plans, "
            "median | "
         << fmt(m, 3) << "× (" << fmt(median(by["aisketcher"][variants[0].label])) << " s against " << fmt(median(base))
         << " s) | " << (m <= 0.85 ? "yes" : "no") << " |\n";
    }
  }
  {
    // What the documented limits cost: the first variant's plans of the AiSketcher sketches, written
    // under each alternative, against the default (fwsim with the CPU, medians of per-file ratios).
    std::vector<double> base;
    std::vector<std::vector<double>> alt(std::size(kAccelAlternatives)), ratio(std::size(kAccelAlternatives));
    for (const Row& r : rows) {
      if (r.corpus != "aisketcher" || r.variant != variants[0].label ||
          r.accel_alt_s.size() != std::size(kAccelAlternatives))
        continue;
      base.push_back(r.fw_cpu);
      for (std::size_t k = 0; k < r.accel_alt_s.size(); ++k) {
        alt[k].push_back(r.accel_alt_s[k]);
        if (r.fw_cpu > 0 && r.accel_alt_s[k] > 0) ratio[k].push_back(r.accel_alt_s[k] / r.fw_cpu);
      }
    }
    if (!base.empty()) {
      md << "\n## What the documented limits cost\n\n"
         << variants[0].label << "'s plans of the " << base.size()
         << " AiSketcher sketches, each written again under another G0 acceleration (fwsim with the CPU, medians).\n\n"
         << "| G0 acceleration | time on the arm | against the default, median per file |\n|---|---|---|\n"
         << "| **A5 (the default: the documented maximum, one M204 per drawing)** | " << fmt(median(base))
         << " s | 1 |\n";
      for (std::size_t k = 0; k < alt.size(); ++k)
        md << "| " << kAccelAlternatives[k].name << " | " << fmt(median(alt[k])) << " s | " << fmt(median(ratio[k]), 3)
           << "× |\n";
    }
  }
  md << bound_md.str();
  if (!misses.empty()) {
    md << "\nMissed, and why:\n\n";
    for (const std::string& m : misses) md << "- " << m << "\n";
  }
  std::cout << md.str();
  if (!out.empty()) std::ofstream(out) << md.str();
  if (!json_out.empty()) {
    nlohmann::json j = nlohmann::json::array();
    for (const Row& r : rows) {
      j.push_back({{"corpus", r.corpus},
                   {"input", r.input},
                   {"variant", r.variant},
                   {"planned_s", r.planned},
                   {"fwsim_s", r.fw},
                   {"fwsim_cpu_s", r.fw_cpu},
                   {"estimate_s", r.est},
                   {"estimate_cpu_s", r.est_cpu},
                   {"fwsim_cpu_pen_down_s", r.fw_cpu_pen_down},
                   {"bound_s", r.bound},
                   {"bound_pen_down_s", r.bound_down},
                   {"bound_pen_up_s", r.bound_up},
                   {"bound_pen_up_order_s", r.bound_up_order},
                   {"order_gap_percent", r.order_gap_percent},
                   {"fwsim_errors", r.fw_errors},
                   {"estimate_errors", r.est_errors},
                   {"lines", r.lines},
                   {"setting_saves", r.saves},
                   {"eeprom_byte_writes", r.eeprom_bytes},
                   {"m204_max_a", r.m204_max},
                   {"m204_outside_documented", r.m204_outside},
                   {"saves_after_first_move", r.saves_after_first_move},
                   {"accel_alternatives_s", r.accel_alt_s}});
    }
    std::ofstream(json_out) << j.dump(1) << "\n";
  }
  return 0;
}
