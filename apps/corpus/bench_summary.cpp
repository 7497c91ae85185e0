#include "apps/corpus/bench_summary.hpp"

#include "io/gnuplot_plot.hpp"

#include <unistd.h>

#include <algorithm>
#include <ctime>
#include <thread>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace aisketch {

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::vector<double> values_of(const std::vector<nlohmann::json>& rows, const std::string& variant,
                              const std::string& key) {
  std::vector<double> v;
  for (const auto& r : rows) {
    if (r.value("variant", "") == variant && r.value("ok", false) && r.contains(key) && r[key].is_number())
      v.push_back(r[key].get<double>());
  }
  return v;
}

}  // namespace

std::string machine_line() {
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%d", std::gmtime(&now));
  return std::string(host) + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, " + date;
}

RatioStats per_input_ratio(const std::vector<nlohmann::json>& rows, const std::string& variant,
                           const std::string& baseline, const std::string& metric) {
  std::map<std::string, double> base;
  for (const auto& r : rows) {
    if (r.value("variant", "") == baseline && r.value("ok", false) && r.contains(metric))
      base[r["input"].get<std::string>()] = r[metric].get<double>();
  }
  std::vector<double> ratios;
  for (const auto& r : rows) {
    if (r.value("variant", "") != variant || !r.value("ok", false) || !r.contains(metric)) continue;
    const auto it = base.find(r["input"].get<std::string>());
    if (it != base.end() && it->second > 0) ratios.push_back(r[metric].get<double>() / it->second);
  }
  return {ratios.size(), quantile(ratios, 0.5), quantile(ratios, 0.1), quantile(ratios, 0.9)};
}

std::string summary_markdown(const std::vector<nlohmann::json>& rows, const std::vector<std::string>& variants,
                             const std::string& baseline) {
  std::ostringstream md;
  std::set<std::string> inputs;
  for (const auto& r : rows) inputs.insert(r.value("input", ""));
  md << "# Bench summary\n\nMeasured on " << machine_line() << ".\n\n"
     << inputs.size() << " inputs × " << variants.size()
     << " variants; times in seconds of the written trajectory; ratios are "
     << "computed per input against `" << baseline
     << "`, then summarized. \"On the arm\" is the arm's time (report.json `time_s.on_arm`: the firmware "
     << "4.10 model for firmware 4.x profiles, else the planned time); \"planned\" is the planner's own model of the "
        "trajectory (`time_s.planned`).\n\n";
  md << "| variant | ok | failed | on the arm s (median) | p10 | p90 | on the arm vs " << baseline
     << " (median) | planned s (median) | p10 | p90 | planned drawing s | travel s | lifts s | strokes | planned vs "
     << baseline
     << " (median) | p10 | p90 | runtime ms (median) | peak MB (max) "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& v : variants) {
    int ok = 0, failed = 0;
    for (const auto& r : rows) {
      if (r.value("variant", "") != v) continue;
      (r.value("ok", false) ? ok : failed)++;
    }
    const auto total = values_of(rows, v, "time_s/planned");
    const auto on_arm = values_of(rows, v, "time_s/on_arm");
    const RatioStats ratio = per_input_ratio(rows, v, baseline, "time_s/planned");
    const RatioStats arm_ratio = per_input_ratio(rows, v, baseline, "time_s/on_arm");
    const auto mem = values_of(rows, v, "peak_rss_mb");
    md << "| " << v << " | " << ok << " | " << failed << " | " << fixed(quantile(on_arm, 0.5), 1) << " | "
       << fixed(quantile(on_arm, 0.1), 1) << " | " << fixed(quantile(on_arm, 0.9), 1) << " | "
       << fixed(arm_ratio.median, 3) << " | " << fixed(quantile(total, 0.5), 1) << " | "
       << fixed(quantile(total, 0.1), 1) << " | " << fixed(quantile(total, 0.9), 1) << " | "
       << fixed(quantile(values_of(rows, v, "time_s/planned_drawing"), 0.5), 1) << " | "
       << fixed(quantile(values_of(rows, v, "time_s/planned_travel"), 0.5), 1) << " | "
       << fixed(quantile(values_of(rows, v, "time_s/planned_lifts"), 0.5), 1) << " | "
       << fixed(quantile(values_of(rows, v, "strokes"), 0.5), 0) << " | " << fixed(ratio.median, 3) << " | "
       << fixed(ratio.p10, 3) << " | " << fixed(ratio.p90, 3) << " | "
       << fixed(quantile(values_of(rows, v, "runtime_ms/total"), 0.5), 0) << " | "
       << fixed(mem.empty() ? 0.0 : *std::max_element(mem.begin(), mem.end()), 0) << " |\n";
  }
  std::vector<std::string> errors;
  for (const auto& r : rows) {
    if (!r.value("ok", false) && errors.size() < 20)
      errors.push_back("- " + r.value("input", r.value("key", "")) + " (" + r.value("variant", "") +
                       "): " + r.value("error", "outside the limits"));
  }
  if (!errors.empty()) {
    md << "\nFailures (first " << errors.size() << "):\n\n";
    for (const auto& e : errors) md << e << "\n";
  }
  return md.str();
}

std::string rows_to_csv(const std::vector<nlohmann::json>& rows) {
  std::set<std::string> keys;
  for (const auto& r : rows) {
    for (const auto& [k, v] : r.items()) {
      if (!v.is_structured()) keys.insert(k);
    }
  }
  auto quote = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::ostringstream csv;
  bool first = true;
  for (const auto& k : keys) csv << (first ? "" : ",") << quote(k), first = false;
  csv << "\n";
  for (const auto& r : rows) {
    first = true;
    for (const auto& k : keys) {
      csv << (first ? "" : ",");
      first = false;
      if (!r.contains(k)) continue;
      const auto& v = r[k];
      csv << quote(v.is_string() ? v.get<std::string>() : v.dump());
    }
    csv << "\n";
  }
  return csv.str();
}

void write_bench_plots(const std::filesystem::path& dir, const std::vector<nlohmann::json>& rows,
                       const std::vector<std::string>& variants) {
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream f(dir / name, std::ios::trunc);
    f << text;
    if (!f.flush()) throw std::runtime_error("cannot write " + (dir / name).string());
  };
  // 1. Drawing time per variant: box p25–p75, whiskers p10–p90, median.
  {
    std::ostringstream csv;
    csv << "# index,variant,p10_s,p25_s,median_s,p75_s,p90_s\n";
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const auto v = values_of(rows, variants[i], "time_s/on_arm");
      if (v.empty()) continue;
      csv << i + 1 << "," << csv_text(variants[i]) << "," << quantile(v, 0.1) << "," << quantile(v, 0.25) << ","
          << quantile(v, 0.5) << "," << quantile(v, 0.75) << "," << quantile(v, 0.9) << "\n";
    }
    write("boxplot_total.csv", csv.str());
    render_gnuplot(dir / "boxplot_total",
                   "set title 'Drawing time on the arm per input'\n"
                   "set xlabel 'planner variant'\nset ylabel 'drawing time (s)'\n"
                   "set grid ytics\nset yrange [0:*]\nset xrange [0.4:" +
                       std::to_string(variants.size()) +
                       ".6]\n"
                       "set boxwidth 0.45\nset style fill empty\nset key top right\n"
                       "plot 'boxplot_total.csv' using 1:4:3:7:6:xticlabels(2) with candlesticks whiskerbars 0.5 lw "
                       "1.5 lc rgb '#1f77b4' title 'p25–p75 box, p10–p90 whiskers', \\\n"
                       "     '' using 1:5:5:5:5 with candlesticks lw 3 lc rgb '#d62728' title 'median'\n",
                   {720, 480});
  }
  // 2. Median time breakdown: drawing, travel, lifts stacked.
  {
    std::ostringstream csv;
    csv << "# variant,drawing_s,travel_s,lifts_s (medians)\n";
    for (const auto& v : variants) {
      csv << csv_text(v);
      for (const char* part : {"time_s/planned_drawing", "time_s/planned_travel", "time_s/planned_lifts"})
        csv << "," << quantile(values_of(rows, v, part), 0.5);
      csv << "\n";
    }
    write("breakdown.csv", csv.str());
    render_gnuplot(dir / "breakdown",
                   "set title 'Where the time goes (medians per part)'\n"
                   "set xlabel 'planner variant'\nset ylabel 'median time (s)'\n"
                   "set grid ytics\nset yrange [0:*]\nset key outside right top\n"
                   "set style data histograms\nset style histogram rowstacked\nset style fill solid 0.85 border "
                   "-1\nset boxwidth 0.6\n"
                   "plot 'breakdown.csv' using 2:xtic(1) title 'pen down (drawing)' lc rgb '#1f77b4', \\\n"
                   "     '' using 3 title 'pen-up travel' lc rgb '#ff7f0e', \\\n"
                   "     '' using 4 title 'lifts and drops' lc rgb '#2ca02c'\n",
                   {760, 480});
  }
  // 3. Planning runtime against the number of strokes.
  {
    std::ostringstream csv;
    csv << "# variant,strokes,runtime_ms\n";
    std::string names;
    for (const auto& v : variants) {
      names += (names.empty() ? "" : " ") + v;
      for (const auto& r : rows) {
        if (r.value("variant", "") != v || !r.value("ok", false) || !r.contains("strokes") ||
            !r.contains("runtime_ms/total"))
          continue;
        csv << csv_text(v) << "," << r["strokes"].get<double>() << "," << r["runtime_ms/total"].get<double>() << "\n";
      }
    }
    write("runtime_scaling.csv", csv.str());
    render_gnuplot(
        dir / "runtime_scaling",
        "set title 'Planning runtime against the number of strokes'\n"
        "set xlabel 'strokes planned'\nset ylabel 'planning runtime (ms)'\n"
        "set grid\nset key outside right top\n"
        "variants = '" +
            names +
            "'\n"
            "plot for [i=1:words(variants)] 'runtime_scaling.csv' using 2:(strcol(1) eq word(variants, i) ? $3 : NaN) "
            "with points pt 7 ps 0.6 title word(variants, i)\n",
        {720, 480});
  }
}

}  // namespace aisketch
