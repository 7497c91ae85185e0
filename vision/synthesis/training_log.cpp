#include "vision/synthesis/training_log.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/gnuplot_plot.hpp"

namespace aisketch {

TrainingLog::TrainingLog(std::filesystem::path csv, std::vector<std::string> columns, int resume_step)
    : csv_(std::move(csv)), columns_(std::move(columns)) {
  std::ifstream in(csv_);
  std::string line;
  if (in && std::getline(in, line)) {
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string cell;
      if (!std::getline(ss, cell, ',')) continue;
      const int step = std::atoi(cell.c_str());
      if (step > resume_step) break;
      std::vector<double> v;
      while (std::getline(ss, cell, ',')) v.push_back(cell.empty() ? std::nan("") : std::atof(cell.c_str()));
      v.resize(columns_.size(), std::nan(""));
      rows_.emplace_back(step, v);
    }
  }
  rewrite();
}

void TrainingLog::rewrite() const {
  std::ofstream out(csv_, std::ios::trunc);
  out << "step";
  for (const auto& c : columns_) out << ',' << c;
  out << '\n';
  for (const auto& [step, v] : rows_) {
    out << step;
    for (double x : v) {
      out << ',';
      if (!std::isnan(x)) out << x;
    }
    out << '\n';
  }
}

void TrainingLog::add(int step, const std::vector<double>& values) {
  rows_.emplace_back(step, values);
  rows_.back().second.resize(columns_.size(), std::nan(""));
  std::ofstream out(csv_, std::ios::app);
  out << step;
  for (double x : rows_.back().second) {
    out << ',';
    if (!std::isnan(x)) out << x;
  }
  out << '\n';
}

void TrainingLog::plot(const std::filesystem::path& png, const std::string& title) const {
  // The log itself is the plot's data: loss.gp beside loss.csv renders loss.png and loss.svg.
  std::filesystem::path base = png;
  base.replace_extension();
  std::string gp_title;
  for (char c : title) gp_title += c == '\'' ? std::string("''") : std::string(1, c);
  std::ostringstream body;
  body << "set title '" << gp_title << "' noenhanced\n"
       << "set xlabel 'training step'\nset ylabel 'loss (log scale)'\n"
       << "set logscale y\nset format y '10^{%L}'\nset grid\nset key outside right top noenhanced\n"
       << "plot for [c=2:" << columns_.size() + 1 << "] '" << csv_.filename().string()
       << "' using 1:(column(c) > 0 ? column(c) : NaN) "
       << "with lines lw 1.5 title columnhead(c)\n";
  if (csv_.parent_path() != base.parent_path()) throw std::invalid_argument("the loss plot goes beside its CSV");
  render_gnuplot(base, body.str(), {900, 520});
}

}  // namespace aisketch
