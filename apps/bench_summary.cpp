#include "apps/bench_summary.hpp"

#include "apps/figure.hpp"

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

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace aisketch {

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::vector<double> values_of(const std::vector<nlohmann::json>& rows, const std::string& variant, const std::string& key) {
  std::vector<double> v;
  for (const auto& r : rows) {
    if (r.value("variant", "") == variant && r.value("ok", false) && r.contains(key) && r[key].is_number()) v.push_back(r[key].get<double>());
  }
  return v;
}

const std::array<cv::Scalar, 6> kColours = {cv::Scalar(180, 119, 31), cv::Scalar(14, 127, 255), cv::Scalar(44, 160, 44),
                                            cv::Scalar(40, 39, 214), cv::Scalar(189, 103, 148), cv::Scalar(75, 86, 140)};

}  // namespace

std::string machine_line() {
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%d", std::gmtime(&now));
  return std::string(host) + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, " + date;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * double(v.size() - 1);
  const std::size_t lo = std::size_t(std::floor(pos)), hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
}

RatioStats per_input_ratio(const std::vector<nlohmann::json>& rows, const std::string& variant, const std::string& baseline, const std::string& metric) {
  std::map<std::string, double> base;
  for (const auto& r : rows) {
    if (r.value("variant", "") == baseline && r.value("ok", false) && r.contains(metric)) base[r["input"].get<std::string>()] = r[metric].get<double>();
  }
  std::vector<double> ratios;
  for (const auto& r : rows) {
    if (r.value("variant", "") != variant || !r.value("ok", false) || !r.contains(metric)) continue;
    const auto it = base.find(r["input"].get<std::string>());
    if (it != base.end() && it->second > 0) ratios.push_back(r[metric].get<double>() / it->second);
  }
  return {ratios.size(), quantile(ratios, 0.5), quantile(ratios, 0.1), quantile(ratios, 0.9)};
}

std::string summary_markdown(const std::vector<nlohmann::json>& rows, const std::vector<std::string>& variants, const std::string& baseline) {
  std::ostringstream md;
  std::set<std::string> inputs;
  for (const auto& r : rows) inputs.insert(r.value("input", ""));
  md << "# Bench summary\n\nMeasured on " << machine_line() << ".\n\n" << inputs.size() << " inputs × " << variants.size() << " variants; times in seconds of the written trajectory; ratios are "
     << "computed per input against `" << baseline << "`, then summarized.\n\n";
  md << "| variant | ok | failed | total s (median) | p10 | p90 | drawing s | travel s | lifts s | strokes | firmware s | vs " << baseline
     << " (median) | p10 | p90 | runtime ms (median) | peak MB (max) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& v : variants) {
    int ok = 0, failed = 0;
    for (const auto& r : rows) {
      if (r.value("variant", "") != v) continue;
      (r.value("ok", false) ? ok : failed)++;
    }
    const auto total = values_of(rows, v, "time_s/total");
    const RatioStats ratio = per_input_ratio(rows, v, baseline);
    const auto mem = values_of(rows, v, "peak_rss_mb");
    md << "| " << v << " | " << ok << " | " << failed << " | " << fixed(quantile(total, 0.5), 1) << " | " << fixed(quantile(total, 0.1), 1) << " | "
       << fixed(quantile(total, 0.9), 1) << " | " << fixed(quantile(values_of(rows, v, "time_s/drawing"), 0.5), 1) << " | "
       << fixed(quantile(values_of(rows, v, "time_s/travel"), 0.5), 1) << " | " << fixed(quantile(values_of(rows, v, "time_s/lifts"), 0.5), 1) << " | "
       << fixed(quantile(values_of(rows, v, "strokes"), 0.5), 0) << " | " << fixed(quantile(values_of(rows, v, "time_s/firmware"), 0.5), 1) << " | "
       << fixed(ratio.median, 3) << " | " << fixed(ratio.p10, 3) << " | " << fixed(ratio.p90, 3) << " | "
       << fixed(quantile(values_of(rows, v, "runtime_ms/total"), 0.5), 0) << " | " << fixed(mem.empty() ? 0.0 : *std::max_element(mem.begin(), mem.end()), 0)
       << " |\n";
  }
  std::vector<std::string> errors;
  for (const auto& r : rows) {
    if (!r.value("ok", false) && errors.size() < 20) errors.push_back("- " + r.value("input", r.value("key", "")) + " (" + r.value("variant", "") + "): " + r.value("error", "outside the limits"));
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

void write_bench_plots(const std::filesystem::path& dir, const std::vector<nlohmann::json>& rows, const std::vector<std::string>& variants) {
  const double left = 70, top = 40, plot_w = 120.0 * double(variants.size()), plot_h = 300;
  // 1. Drawing time per variant: box p25–p75, median, whiskers p10–p90.
  {
    Figure f(int(left + plot_w + 30), int(top + plot_h + 60));
    double ymax = 1;
    for (const auto& v : variants) ymax = std::max(ymax, quantile(values_of(rows, v, "time_s/total"), 0.95));
    ymax *= 1.1;
    auto Y = [&](double s) { return top + plot_h * (1 - s / ymax); };
    f.text(left, 25, "drawing time per portrait (s)");
    f.line(left, top, left, top + plot_h, cv::Scalar(0, 0, 0));
    for (int k = 0; k <= 4; ++k) {
      const double s = ymax * k / 4;
      f.line(left - 4, Y(s), left, Y(s), cv::Scalar(0, 0, 0));
      f.text(5, Y(s) + 4, fixed(s, 0));
    }
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const auto vals = values_of(rows, variants[i], "time_s/total");
      const double x = left + 30 + 120.0 * double(i);
      const cv::Scalar c = kColours[i % kColours.size()];
      if (!vals.empty()) {
        f.line(x + 30, Y(quantile(vals, 0.1)), x + 30, Y(quantile(vals, 0.9)), c);
        f.rect(x, Y(quantile(vals, 0.75)), 60, Y(quantile(vals, 0.25)) - Y(quantile(vals, 0.75)), c, false);
        f.line(x, Y(quantile(vals, 0.5)), x + 60, Y(quantile(vals, 0.5)), c, 2);
      }
      f.text(x, top + plot_h + 20, variants[i]);
    }
    f.save(dir / "boxplot_total");
  }
  // 2. Median time breakdown: drawing, travel, lifts stacked.
  {
    Figure f(int(left + plot_w + 130), int(top + plot_h + 60));
    double ymax = 1;
    for (const auto& v : variants) {
      ymax = std::max(ymax, quantile(values_of(rows, v, "time_s/drawing"), 0.5) + quantile(values_of(rows, v, "time_s/travel"), 0.5) +
                                quantile(values_of(rows, v, "time_s/lifts"), 0.5));
    }
    ymax *= 1.1;
    auto H = [&](double s) { return plot_h * s / ymax; };
    f.text(left, 25, "median time breakdown (s)");
    const std::array<std::string, 3> parts = {"time_s/drawing", "time_s/travel", "time_s/lifts"};
    for (std::size_t i = 0; i < variants.size(); ++i) {
      double y = top + plot_h;
      const double x = left + 30 + 120.0 * double(i);
      for (std::size_t k = 0; k < parts.size(); ++k) {
        const double h = H(quantile(values_of(rows, variants[i], parts[k]), 0.5));
        f.rect(x, y - h, 60, h, kColours[k], true);
        y -= h;
      }
      f.text(x, top + plot_h + 20, variants[i]);
    }
    for (std::size_t k = 0; k < parts.size(); ++k) {
      f.rect(left + plot_w + 20, top + 20.0 * double(k), 12, 12, kColours[k], true);
      f.text(left + plot_w + 38, top + 11 + 20.0 * double(k), parts[k].substr(7));
    }
    f.line(left, top + plot_h, left + plot_w, top + plot_h, cv::Scalar(0, 0, 0));
    f.save(dir / "breakdown");
  }
  // 3. Planning runtime against the number of strokes.
  {
    Figure f(520, 380);
    double xmax = 1, ymax = 1;
    for (const auto& v : variants) {
      for (double s : values_of(rows, v, "strokes")) xmax = std::max(xmax, s);
      for (double t : values_of(rows, v, "runtime_ms/total")) ymax = std::max(ymax, t);
    }
    const double L = 70, T = 40, W = 400, Hh = 280;
    f.text(L, 25, "planning runtime (ms) vs strokes");
    f.line(L, T + Hh, L + W, T + Hh, cv::Scalar(0, 0, 0));
    f.line(L, T, L, T + Hh, cv::Scalar(0, 0, 0));
    f.text(L + W - 40, T + Hh + 20, fixed(xmax, 0));
    f.text(5, T + 10, fixed(ymax, 0));
    for (std::size_t i = 0; i < variants.size(); ++i) {
      for (const auto& r : rows) {
        if (r.value("variant", "") != variants[i] || !r.value("ok", false) || !r.contains("strokes") || !r.contains("runtime_ms/total")) continue;
        f.dot(L + W * r["strokes"].get<double>() / xmax, T + Hh * (1 - r["runtime_ms/total"].get<double>() / ymax), kColours[i % kColours.size()]);
      }
      f.rect(L + 10, T + 10 + 18.0 * double(i), 10, 10, kColours[i % kColours.size()], true);
      f.text(L + 26, T + 19 + 18.0 * double(i), variants[i]);
    }
    f.save(dir / "runtime_scaling");
  }
}

}  // namespace aisketch
