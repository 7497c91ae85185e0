// A trainer's loss log: one CSV row per logged step (appended, so a resumed run continues the file)
// and a plot of every column against the step, on a log scale, drawn by gnuplot (loss.gp beside the
// CSV renders loss.png and loss.svg; see io/gnuplot_plot.hpp).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aisketch {

class TrainingLog {
 public:
  // Keeps the rows of an existing CSV up to resume_step (a crash may have logged steps past the checkpoint).
  TrainingLog(std::filesystem::path csv, std::vector<std::string> columns, int resume_step);
  void add(int step, const std::vector<double>& values);  // NaN leaves a cell empty
  void plot(const std::filesystem::path& png, const std::string& title) const;

 private:
  void rewrite() const;
  std::filesystem::path csv_;
  std::vector<std::string> columns_;
  std::vector<std::pair<int, std::vector<double>>> rows_;
};

}  // namespace aisketch
