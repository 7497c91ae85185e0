// A chart drawn twice from the same primitives: into a PNG (OpenCV) and an SVG document. The bench
// and trade-off plots use it.
#pragma once

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace aisketch {

class Figure {
 public:
  Figure(int w, int h) : png_(h, w, CV_8UC3, cv::Scalar(255, 255, 255)), w_(w), h_(h) {
    svg_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\" viewBox=\"0 0 " << w << " " << h
         << "\"><rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  }
  void rect(double x, double y, double w, double h, cv::Scalar bgr, bool fill) {
    cv::rectangle(png_, cv::Point(int(x), int(y)), cv::Point(int(x + w), int(y + h)), bgr, fill ? -1 : 1);
    svg_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h << "\" " << (fill ? "fill" : "fill=\"none\" stroke") << "=\"" << hex(bgr)
         << "\"/>\n";
  }
  void line(double x0, double y0, double x1, double y1, cv::Scalar bgr, int width = 1) {
    cv::line(png_, cv::Point(int(x0), int(y0)), cv::Point(int(x1), int(y1)), bgr, width, cv::LINE_AA);
    svg_ << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x1 << "\" y2=\"" << y1 << "\" stroke=\"" << hex(bgr) << "\" stroke-width=\"" << width << "\"/>\n";
  }
  void dot(double x, double y, cv::Scalar bgr, int radius = 3, bool fill = true, int width = 1) {
    cv::circle(png_, cv::Point(int(x), int(y)), radius, bgr, fill ? -1 : width, cv::LINE_AA);
    svg_ << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << radius << "\" " << (fill ? "fill" : "fill=\"none\" stroke-width=\"" + std::to_string(width) + "\" stroke")
         << "=\"" << hex(bgr) << "\"/>\n";
  }
  void text(double x, double y, const std::string& s, double size = 0.45) {
    cv::putText(png_, s, cv::Point(int(x), int(y)), cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    std::string esc;
    for (char c : s) esc += c == '<' ? std::string("&lt;") : c == '&' ? std::string("&amp;") : std::string(1, c);
    svg_ << "<text x=\"" << x << "\" y=\"" << y << "\" font-family=\"sans-serif\" font-size=\"" << int(size * 28) << "\">" << esc << "</text>\n";
  }
  void save(const std::filesystem::path& base) {
    cv::imwrite(base.string() + ".png", png_);
    std::ofstream(base.string() + ".svg") << svg_.str() << "</svg>\n";
  }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  static std::string hex(cv::Scalar bgr) {
    std::ostringstream os;
    os << "#" << std::hex << std::setfill('0') << std::setw(2) << int(bgr[2]) << std::setw(2) << int(bgr[1]) << std::setw(2) << int(bgr[0]);
    return os.str();
  }
  cv::Mat png_;
  std::ostringstream svg_;
  int w_, h_;
};


}  // namespace aisketch
