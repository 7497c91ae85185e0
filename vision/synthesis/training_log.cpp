#include "vision/synthesis/training_log.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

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
  const int W = 900, H = 520, left = 70, right = 170, top = 40, bottom = 50;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar::all(255));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  int max_step = 1;
  for (const auto& [step, v] : rows_) {
    max_step = std::max(max_step, step);
    for (double x : v)
      if (x > 0 && std::isfinite(x)) lo = std::min(lo, std::log10(x)), hi = std::max(hi, std::log10(x));
  }
  cv::putText(img, title, {left, 25}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar::all(0), 1, cv::LINE_AA);
  cv::rectangle(img, {left, top}, {W - right, H - bottom}, cv::Scalar::all(0));
  if (std::isfinite(lo)) {
    lo = std::floor(lo), hi = std::max(lo + 1, std::ceil(hi));
    auto px = [&](int step, double y) {
      return cv::Point(left + int((W - left - right) * double(step) / max_step), H - bottom - int((H - top - bottom) * (y - lo) / (hi - lo)));
    };
    for (double e = lo; e <= hi; e += 1) {
      const cv::Point p = px(0, e);
      cv::line(img, p, {W - right, p.y}, cv::Scalar::all(220));
      cv::putText(img, "1e" + std::to_string(int(e)), {8, p.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar::all(0), 1, cv::LINE_AA);
    }
    cv::putText(img, "step " + std::to_string(max_step), {W - right - 90, H - bottom + 30}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar::all(0), 1,
                cv::LINE_AA);
    const cv::Scalar colours[] = {{200, 60, 20}, {30, 140, 30}, {20, 20, 200}, {160, 30, 160}, {20, 150, 200}, {90, 90, 90}, {0, 0, 0}};
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const cv::Scalar colour = colours[c % std::size(colours)];
      std::vector<cv::Point> pts;
      for (const auto& [step, v] : rows_)
        if (v[c] > 0 && std::isfinite(v[c])) pts.push_back(px(step, std::log10(v[c])));
      if (pts.size() == 1) cv::circle(img, pts[0], 3, colour, cv::FILLED);
      if (pts.size() > 1) cv::polylines(img, pts, false, colour, 1, cv::LINE_AA);
      cv::putText(img, columns_[c], {W - right + 10, top + 20 + 22 * int(c)}, cv::FONT_HERSHEY_SIMPLEX, 0.5, colour, 1, cv::LINE_AA);
    }
  }
  cv::imwrite(png.string(), img);
}

}  // namespace aisketch
