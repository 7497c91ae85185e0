// What a bench run reports from its rows: summary.md (median, p10, p90 per variant and ratios against
// a baseline computed per input), results.csv, and plots drawn by gnuplot as PNG and SVG, each with its
// data (CSV) and script (.gp) beside it (drawing-time box plots, the time breakdown, runtime scaling).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/stats.hpp"

namespace aisketch {

struct RatioStats {
  std::size_t inputs = 0;  // inputs where both the variant and the baseline succeeded
  double median = 0, p10 = 0, p90 = 0;
};

// time(variant) / time(baseline) per input, over the inputs both planned; `metric` is a row field.
RatioStats per_input_ratio(const std::vector<nlohmann::json>& rows, const std::string& variant,
                           const std::string& baseline, const std::string& metric = "time_s/on_arm");

// "host, N cores, YYYY-MM-DD" for result files.
std::string machine_line();

std::string summary_markdown(const std::vector<nlohmann::json>& rows, const std::vector<std::string>& variants,
                             const std::string& baseline);

// Every field of every row as a column (the union, sorted), one row per line.
std::string rows_to_csv(const std::vector<nlohmann::json>& rows);

// Writes boxplot_total, breakdown and runtime_scaling as .png and .svg into dir.
void write_bench_plots(const std::filesystem::path& dir, const std::vector<nlohmann::json>& rows,
                       const std::vector<std::string>& variants);

}  // namespace aisketch
