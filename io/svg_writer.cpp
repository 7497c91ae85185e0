#include "io/svg_writer.hpp"

#include <iomanip>
#include <sstream>

namespace aisketch {

namespace {
void write_number(std::ostringstream& os, double v) {
  std::ostringstream n;
  n << std::fixed << std::setprecision(3) << v;
  std::string s = n.str();
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  os << s;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"')
      out += "&quot;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string plan_to_svg(const Plan& plan, double paper_width_mm, double paper_height_mm, double pen_width_mm) {
  std::ostringstream w, h, vb;
  write_number(w, paper_width_mm);
  write_number(h, paper_height_mm);
  vb << "0 0 ";
  write_number(vb, paper_width_mm);
  vb << ' ';
  write_number(vb, paper_height_mm);
  return plan_to_svg_document(plan, w.str() + "mm", h.str() + "mm", vb.str(), pen_width_mm);
}

std::string plan_to_svg_document(const Plan& plan, const std::string& width, const std::string& height,
                                 const std::string& viewbox, double stroke_width) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\"";
  if (!width.empty()) os << " width=\"" << xml_escape(width) << "\"";
  if (!height.empty()) os << " height=\"" << xml_escape(height) << "\"";
  if (!viewbox.empty()) os << " viewBox=\"" << xml_escape(viewbox) << "\"";
  os << ">\n<g fill=\"none\" stroke=\"black\" stroke-linecap=\"round\" stroke-linejoin=\"round\" stroke-width=\"";
  write_number(os, stroke_width);
  os << "\">\n";
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    const Stroke& s = plan.strokes[step.stroke];
    std::vector<Vec2> pts = plan.drawn_points(step);
    if (s.closed && pts.size() > 1) pts.pop_back();
    os << "<path d=\"";
    for (std::size_t i = 0; i < pts.size(); ++i) {
      os << (i == 0 ? "M" : " L");
      write_number(os, pts[i].x());
      os << ' ';
      write_number(os, pts[i].y());
    }
    if (pts.size() == 1) os << " Z";  // a dot: a closed zero-length path
    if (s.closed && pts.size() >= 3) os << " Z";
    os << "\"" << (s.kind == StrokeKind::Fill ? " class=\"fill\"" : "") << "/>\n";
  }
  os << "</g>\n</svg>\n";
  return os.str();
}

}  // namespace aisketch
