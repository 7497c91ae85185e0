#include "apps/commands/tradeoff_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "apps/corpus/bench_summary.hpp"
#include "apps/commands/command_guard.hpp"
#include "apps/corpus/corpus_inputs.hpp"
#include "apps/pipeline/exit_codes.hpp"
#include "io/gnuplot_plot.hpp"
#include "apps/corpus/job_runner.hpp"
#include "apps/corpus/plan_variants.hpp"
#include "core/input_error.hpp"

namespace aisketch {

namespace fs = std::filesystem;

std::pair<std::string, std::vector<double>> parse_sweep(const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--sweep '" + spec + "': expected key=lo:hi:n or key=v1,v2,…");
  const std::string key = spec.substr(0, eq), rest = spec.substr(eq + 1);
  auto num = [&](const std::string& t) {
    try {
      std::size_t used = 0;
      const double v = std::stod(t, &used);
      if (used == t.size()) return v;
    } catch (const std::exception&) {
    }
    throw InputError("--sweep '" + spec + "': '" + t + "' is not a number");
  };
  std::vector<double> values;
  if (rest.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(rest);
    for (std::string t; std::getline(ss, t, ':');) parts.push_back(t);
    if (parts.size() != 3) throw InputError("--sweep '" + spec + "': a range is lo:hi:n");
    const double lo = num(parts[0]), hi = num(parts[1]);
    const int n = int(num(parts[2]));
    if (n < 1 || hi < lo || (n > 1 && hi == lo))
      throw InputError("--sweep '" + spec + "': the range is empty (need lo < hi and n ≥ 2, or n = 1)");
    for (int i = 0; i < n; ++i) values.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
  } else {
    std::stringstream ss(rest);
    for (std::string t; std::getline(ss, t, ',');) values.push_back(num(t));
  }
  if (values.empty()) throw InputError("--sweep '" + spec + "': no values");
  return {key, values};
}

std::vector<std::size_t> pareto_front(const std::vector<std::pair<double, double>>& p) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < p.size(); ++i) {
    bool dominated = false;
    for (std::size_t j = 0; j < p.size() && !dominated; ++j) {
      dominated = j != i && p[j].first <= p[i].first && p[j].second >= p[i].second &&
                  (p[j].first < p[i].first || p[j].second > p[i].second);
    }
    if (!dominated) front.push_back(i);
  }
  return front;
}

namespace {

struct TradeoffArgs {
  std::vector<std::string> inputs, sweeps, settings;
  std::string outdir, from = "sketch", variant = "ours", pattern;
  int jobs = 1;
  bool json = false, quiet = false;
};

// pareto.gp over pareto_portraits.csv (every input at every setting), pareto_settings.csv (the corpus
// medians, numbered as in summary.md) and pareto_front.csv (the settings on the corpus front).
void plot_pareto(const fs::path& base, const std::vector<std::pair<double, double>>& corpus,
                 const std::vector<std::size_t>& front, const std::vector<std::pair<double, double>>& all) {
  // The axes frame the corpus medians (with room around them); portrait points outside are left out.
  double tmin = 1e18, tmax = 0, fmin = 1, fmax = 0;
  for (const auto& [t, f] : corpus)
    tmin = std::min(tmin, t), tmax = std::max(tmax, t), fmin = std::min(fmin, f), fmax = std::max(fmax, f);
  const double dt = std::max(2.0, tmax - tmin), df = std::max(0.01, fmax - fmin);
  tmin = std::max(0.0, tmin - 0.6 * dt), tmax += 0.6 * dt, fmin -= 0.6 * df, fmax = std::min(1.0, fmax + 0.6 * df);
  const fs::path dir = base.parent_path();
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream f(dir / name, std::ios::trunc);
    f << text;
    if (!f.flush()) throw std::runtime_error("cannot write " + (dir / name).string());
  };
  std::ostringstream portraits, settings, on_front;
  portraits << "# time_s,f_score (one input at one setting)\n";
  for (const auto& [t, f] : all) portraits << t << "," << f << "\n";
  settings << "# time_s,f_score,setting (corpus medians; the number is the row of summary.md)\n";
  for (std::size_t i = 0; i < corpus.size(); ++i)
    settings << corpus[i].first << "," << corpus[i].second << "," << i + 1 << "\n";
  std::vector<std::size_t> f = front;
  std::sort(f.begin(), f.end(), [&](std::size_t x, std::size_t y) { return corpus[x].first < corpus[y].first; });
  on_front << "# time_s,f_score,setting (the corpus front, by time)\n";
  for (std::size_t k : f) on_front << corpus[k].first << "," << corpus[k].second << "," << k + 1 << "\n";
  write("pareto_portraits.csv", portraits.str());
  write("pareto_settings.csv", settings.str());
  write("pareto_front.csv", on_front.str());
  std::ostringstream gp;
  gp << "set title 'Fidelity against drawing time'\n"
     << "set xlabel 'drawing time on the arm (s)'\nset ylabel 'fidelity F (strokes against sketch, 1 px)'\n"
     << "set grid\nset key bottom right\n"
     << "set xrange [" << tmin << ":" << tmax << "]\nset yrange [" << fmin << ":" << fmax << "]\n"
     << "plot 'pareto_portraits.csv' using 1:2 with points pt 7 ps 0.3 lc rgb '#c8c8c8' title 'one input at one "
        "setting', \\\n"
     << "     'pareto_settings.csv' using 1:2 with points pt 7 ps 1.2 lc rgb '#1f77b4' title 'a setting, corpus median "
        "(number: summary.md row)', \\\n"
     << "     '' using 1:2:3 with labels offset 1.2,0.8 font ',9' notitle, \\\n"
     << "     'pareto_front.csv' using 1:2 with linespoints lw 2 pt 6 ps 1.8 lc rgb '#d62728' title 'Pareto front of "
        "the medians'\n";
  render_gnuplot(base, gp.str(), {800, 540});
}

using SweepPoint = std::vector<std::pair<std::string, double>>;

// The grid: every combination of the sweeps' values.
std::vector<SweepPoint> sweep_grid(const std::vector<std::pair<std::string, std::vector<double>>>& sweeps) {
  std::vector<SweepPoint> points{{}};
  for (const auto& [key, values] : sweeps) {
    std::vector<std::vector<std::pair<std::string, double>>> next;
    for (const auto& p : points)
      for (double v : values) {
        auto q = p;
        q.emplace_back(key, v);
        next.push_back(q);
      }
    points.swap(next);
  }
  return points;
}

// One variant a grid point: the base variant with the point's settings, its label "key=value …".
std::vector<Variant> sweep_variants(const TradeoffArgs& a, const std::vector<SweepPoint>& points,
                                    std::vector<std::string>& labels) {
  std::vector<Variant> variants;
  for (const auto& p : points) {
    std::ostringstream label;
    std::vector<std::string> settings = a.settings;
    for (const auto& [k, v] : p) {
      label << (label.tellp() > 0 ? " " : "") << k << "=" << v;
      std::ostringstream kv;
      kv << k << "=" << v;
      settings.push_back(kv.str());
    }
    Variant v = parse_variants(a.variant, settings).front();
    v.label = label.str();
    v.flags.measure_fidelity = true;
    plan_options_from(v.flags, "");  // a bad key fails here, once
    labels.push_back(v.label);
    variants.push_back(std::move(v));
  }
  return variants;
}

int run_tradeoff(const TradeoffArgs& a) {
  if (a.sweeps.empty()) throw InputError("give at least one --sweep key=lo:hi:n");
  const InputKind kind = parse_input_kind(a.from);
  const std::vector<InputFile> inputs = collect_inputs(a.inputs, kind, a.pattern);
  std::vector<std::pair<std::string, std::vector<double>>> sweeps;
  for (const auto& s : a.sweeps) sweeps.push_back(parse_sweep(s));
  const std::vector<SweepPoint> points = sweep_grid(sweeps);
  std::vector<std::string> labels;
  const std::vector<Variant> variants = sweep_variants(a, points, labels);
  std::error_code ec;
  fs::create_directories(a.outdir, ec);
  if (ec || !fs::is_directory(a.outdir)) throw InputError("cannot create the output folder '" + a.outdir + "'");
  std::vector<Job> jobs;
  for (const InputFile& in : inputs) {
    for (std::size_t i = 0; i < variants.size(); ++i) {
      nlohmann::json fields = {{"input", in.id}, {"variant", labels[i]}};
      for (const auto& [k, x] : points[i]) fields["sweep/" + k] = x;
      jobs.push_back(
          {in.id + " | " + labels[i], [in, kind, v = variants[i]] { return plan_row(in, kind, v); }, fields});
    }
  }
  RunnerOptions ro;
  ro.workers = a.jobs;
  ro.results = fs::path(a.outdir) / "results.jsonl";
  ro.label = "tradeoff";
  ro.quiet = a.quiet;
  const std::vector<nlohmann::json> rows = run_jobs(jobs, ro);
  std::ofstream(fs::path(a.outdir) / "results.csv") << rows_to_csv(rows);

  // The arm's time: the firmware's, where the profile's dialect has a firmware model, else the planned one.
  auto drawing_time = [](const nlohmann::json& r) { return r["time_s/on_arm"].get<double>(); };
  std::vector<std::pair<double, double>> corpus, all;
  for (const std::string& l : labels) {
    std::vector<double> t, f;
    for (const auto& r : rows) {
      if (r.value("variant", "") != l || !r.value("ok", false) || !r.contains("fidelity/f_score")) continue;
      t.push_back(drawing_time(r));
      f.push_back(r["fidelity/f_score"].get<double>());
      all.emplace_back(t.back(), f.back());
    }
    corpus.emplace_back(quantile(t, 0.5), quantile(f, 0.5));
  }
  const std::vector<std::size_t> front = pareto_front(corpus);
  // Per portrait: how often each point is on that portrait's own front.
  std::map<std::string, std::vector<std::pair<double, double>>> per_input;
  std::map<std::string, std::vector<std::size_t>> per_input_label;
  for (const auto& r : rows) {
    if (!r.value("ok", false) || !r.contains("fidelity/f_score")) continue;
    const std::size_t li =
        std::size_t(std::find(labels.begin(), labels.end(), r["variant"].get<std::string>()) - labels.begin());
    per_input[r["input"].get<std::string>()].emplace_back(drawing_time(r), r["fidelity/f_score"].get<double>());
    per_input_label[r["input"].get<std::string>()].push_back(li);
  }
  std::vector<int> on_front(labels.size(), 0);
  for (const auto& [in, pts] : per_input) {
    for (std::size_t k : pareto_front(pts)) ++on_front[per_input_label[in][k]];
  }
  std::ostringstream md;
  md << "# Drawing time against fidelity\n\nMeasured on " << machine_line() << ".\n\n"
     << inputs.size() << " inputs, " << labels.size() << " settings of `" << a.variant
     << "`; medians over the inputs; F is the F-score (1 px) of the strokes at brush width against the sketch.\n\n"
     << "| # | setting | time on the arm s (median) | F (median) | on the corpus front | on portraits' own fronts "
        "|\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < labels.size(); ++i) {
    md << "| " << i + 1 << " | " << labels[i] << " | " << cv::format("%.1f", corpus[i].first) << " | "
       << cv::format("%.4f", corpus[i].second) << " | "
       << (std::find(front.begin(), front.end(), i) != front.end() ? "yes" : "") << " | " << on_front[i] << " of "
       << per_input.size() << " |\n";
  }
  std::ofstream(fs::path(a.outdir) / "summary.md") << md.str();
  plot_pareto(fs::path(a.outdir) / "pareto", corpus, front, all);
  if (a.json) {
    nlohmann::json j = nlohmann::json::array();
    for (std::size_t i = 0; i < labels.size(); ++i) {
      j.push_back({{"setting", labels[i]},
                   {"time_s", corpus[i].first},
                   {"f_score", corpus[i].second},
                   {"on_front", std::find(front.begin(), front.end(), i) != front.end()}});
    }
    std::cout << j.dump(2) << std::endl;
  } else {
    std::cout << md.str() << "\nresults in " << a.outdir
              << "/ (results.csv, results.jsonl, summary.md, pareto.png, pareto.svg, pareto.gp and its CSV data)"
              << std::endl;
  }
  return exit_code::ok;
}

}  // namespace

void add_tradeoff_command(CLI::App& app, int* exit_code) {
  auto a = std::make_shared<TradeoffArgs>();
  CLI::App* cmd = app.add_subcommand(
      "tradeoff", "Drawing time against fidelity over a sweep of detail knobs, with the Pareto front");
  cmd->add_option("CORPUS", a->inputs, "Folders (searched recursively) or files")->required();
  cmd->add_option("-o,--output", a->outdir, "Output folder; an earlier run there is resumed")->required();
  cmd->add_option("--sweep", a->sweeps,
                  "key=lo:hi:n or key=v1,v2 (detail, min_stroke_mm, speckle_px or any --set key); repeatable")
      ->required();
  cmd->add_option("--variant", a->variant, "The planner variant swept (naive, greedy, ours)")->capture_default_str();
  cmd->add_option("--set", a->settings, "key=value for every point (repeatable)");
  cmd->add_option("--from", a->from, "sketch or photo")->capture_default_str();
  cmd->add_option("--pattern", a->pattern, "Only file names matching this regular expression");
  cmd->add_option("-j,--jobs", a->jobs, "Worker processes")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_flag("--json", a->json, "Print the corpus points as JSON");
  cmd->add_flag("-q,--quiet", a->quiet, "No progress on stderr");
  cmd->callback([a, exit_code] { *exit_code = run_guarded([&] { return run_tradeoff(*a); }); });
}

}  // namespace aisketch
