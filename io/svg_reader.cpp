#include "io/svg_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <Eigen/Geometry>

#include "core/input_error.hpp"
#include "io/xml_shape.hpp"

namespace aisketch {

namespace pt = boost::property_tree;
using Affine = Eigen::Affine2d;

namespace {

// ---- number and unit parsing ---------------------------------------------------------------------

class NumberScanner {
 public:
  explicit NumberScanner(const std::string& s) : s_(s) {}
  void skip_separators() {
    while (i_ < s_.size() && (std::isspace(uchar()) || s_[i_] == ',')) ++i_;
  }
  bool at_number() {
    skip_separators();
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    return std::isdigit(uchar()) || c == '-' || c == '+' || c == '.';
  }
  double number() {
    skip_separators();
    const std::size_t start = i_;
    if (i_ < s_.size() && (s_[i_] == '-' || s_[i_] == '+')) ++i_;
    bool dot = false, digits = false;
    while (i_ < s_.size()) {
      if (std::isdigit(uchar())) {
        digits = true;
        ++i_;
      } else if (s_[i_] == '.' && !dot) {
        dot = true;
        ++i_;
      } else
        break;
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E') && digits) {
      std::size_t j = i_ + 1;
      if (j < s_.size() && (s_[j] == '-' || s_[j] == '+')) ++j;
      if (j < s_.size() && std::isdigit(static_cast<unsigned char>(s_[j]))) {
        i_ = j;
        while (i_ < s_.size() && std::isdigit(uchar())) ++i_;
      }
    }
    const std::string token = s_.substr(start, i_ - start);
    if (!digits) {
      // Accept the literal spellings of non-finite values so they can be refused with a clear message.
      for (const char* word : {"nan", "NaN", "NAN", "inf", "Inf", "INF", "infinity", "Infinity"}) {
        const std::size_t n = std::char_traits<char>::length(word);
        if (s_.compare(i_, n, word) == 0) {
          i_ += n;
          return std::numeric_limits<double>::quiet_NaN();
        }
      }
      throw InputError("malformed number near '" + s_.substr(start, 20) + "'");
    }
    return std::strtod(token.c_str(), nullptr);  // overflow gives ±inf, refused as not finite below
  }
  // A number that must be finite (coordinates, radii, angles of path data).
  double finite_number() {
    const double v = number();
    if (!std::isfinite(v)) throw InputError("a path coordinate is not finite");
    return v;
  }
  bool flag() {  // arc flags may be written without separators ("a1 1 0 00 1 1")
    skip_separators();
    if (i_ < s_.size() && (s_[i_] == '0' || s_[i_] == '1')) return s_[i_++] == '1';
    throw InputError("malformed arc flag in path data");
  }
  bool done() {
    skip_separators();
    return i_ >= s_.size();
  }
  char peek() {
    skip_separators();
    return i_ < s_.size() ? s_[i_] : '\0';
  }
  char take() {
    skip_separators();
    return s_[i_++];
  }

 private:
  unsigned char uchar() const { return static_cast<unsigned char>(s_[i_]); }
  const std::string& s_;
  std::size_t i_ = 0;
};

struct Length {
  double value = 0.0;
  std::string unit;
};

Length parse_length(const std::string& text) {
  NumberScanner sc(text);
  Length l;
  l.value = sc.number();
  std::size_t k = text.find_first_not_of("0123456789+-.eE \t");
  l.unit = k == std::string::npos ? "" : text.substr(k);
  l.unit.erase(std::remove_if(l.unit.begin(), l.unit.end(), ::isspace), l.unit.end());
  return l;
}

double mm_per_unit(const std::string& unit) {
  if (unit.empty() || unit == "px") return 25.4 / 96.0;
  if (unit == "mm") return 1.0;
  if (unit == "cm") return 10.0;
  if (unit == "in") return 25.4;
  if (unit == "pt") return 25.4 / 72.0;
  if (unit == "pc") return 25.4 / 6.0;
  if (unit == "q" || unit == "Q") return 0.25;
  throw InputError("unsupported length unit '" + unit + "'");
}

// ---- transforms ----------------------------------------------------------------------------------

Affine parse_transform(const std::string& text) {
  Affine total = Affine::Identity();
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t open = text.find('(', i);
    if (open == std::string::npos) break;
    std::string name = text.substr(i, open - i);
    name.erase(std::remove_if(name.begin(), name.end(),
                              [](char c) { return std::isspace(static_cast<unsigned char>(c)) || c == ','; }),
               name.end());
    const std::size_t close = text.find(')', open);
    if (close == std::string::npos) throw InputError("malformed transform '" + text + "'");
    const std::string args_text = text.substr(open + 1, close - open - 1);
    NumberScanner sc(args_text);
    std::vector<double> a;
    while (sc.at_number()) a.push_back(sc.number());
    Affine t = Affine::Identity();
    auto need = [&](std::size_t lo, std::size_t hi) {
      if (a.size() < lo || a.size() > hi)
        throw InputError("transform " + name + " has " + std::to_string(a.size()) + " arguments");
    };
    constexpr double kDeg = std::numbers::pi / 180.0;
    if (name == "matrix") {
      need(6, 6);
      t.matrix() << a[0], a[2], a[4], a[1], a[3], a[5], 0, 0, 1;
    } else if (name == "translate") {
      need(1, 2);
      t.translate(Eigen::Vector2d(a[0], a.size() > 1 ? a[1] : 0.0));
    } else if (name == "scale") {
      need(1, 2);
      t.scale(Eigen::Vector2d(a[0], a.size() > 1 ? a[1] : a[0]));
    } else if (name == "rotate") {
      need(1, 3);
      if (a.size() == 3) t.translate(Eigen::Vector2d(a[1], a[2]));
      t.rotate(a[0] * kDeg);
      if (a.size() == 3) t.translate(Eigen::Vector2d(-a[1], -a[2]));
    } else if (name == "skewX") {
      need(1, 1);
      t.matrix()(0, 1) = std::tan(a[0] * kDeg);
    } else if (name == "skewY") {
      need(1, 1);
      t.matrix()(1, 0) = std::tan(a[0] * kDeg);
    } else {
      throw InputError("unknown transform '" + name + "'");
    }
    total = total * t;
    i = close + 1;
  }
  return total;
}

// ---- size budget ---------------------------------------------------------------------------------

// What the whole document may still produce; checked as points are made, so that a path of a million
// arcs is refused before it is flattened into billions of points.
struct Budget {
  const InputLimits& limits;
  std::size_t commands = 0, points = 0;
  void command() {
    if (++commands > limits.max_path_commands)
      throw limit_exceeded("path commands in the SVG", commands, limits.max_path_commands);
  }
  void add_points(std::size_t n) {
    points += n;
    if (points > limits.max_points) throw limit_exceeded("points after flattening the SVG", points, limits.max_points);
  }
};

// ---- path flattening -----------------------------------------------------------------------------

class PathBuilder {
 public:
  PathBuilder(double tolerance, Budget& budget) : tol_(tolerance), budget_(budget) {}

  void move_to(Vec2 p) {
    finish(false);
    push(p);
    start_ = p;
  }
  void line_to(Vec2 p) {
    ensure_started();
    push(p);
  }
  void close() {
    if (current_.points.size() > 1 && (current_.points.back() - current_.points.front()).norm() < 1e-12)
      current_.points.pop_back();
    finish(true);
    push(start_);  // drawing continues from the subpath start
    pending_restart_ = true;
  }
  void cubic_to(Vec2 c1, Vec2 c2, Vec2 p) {
    ensure_started();
    cubic(current_.points.back(), c1, c2, p, 0);
  }
  void quad_to(Vec2 c, Vec2 p) {
    ensure_started();
    const Vec2 p0 = current_.points.back();
    cubic(p0, p0 + 2.0 / 3.0 * (c - p0), p + 2.0 / 3.0 * (c - p), p, 0);
  }
  void arc_to(double rx, double ry, double angle_deg, bool large, bool sweep, Vec2 p);
  Vec2 current_point() const { return current_.points.empty() ? start_ : current_.points.back(); }
  std::vector<Stroke> take() {
    finish(false);
    return std::move(out_);
  }

 private:
  void push(Vec2 p) {
    budget_.add_points(1);
    current_.points.push_back(p);
  }
  void ensure_started() {
    if (pending_restart_) {
      current_.points.clear();
      push(start_);
      pending_restart_ = false;
    }
    if (current_.points.empty()) push(start_);
  }
  void finish(bool closed) {
    if (pending_restart_) {
      current_.points.clear();
      pending_restart_ = false;
    }
    if (current_.points.size() >= 2 || (current_.points.size() == 1 && closed)) {
      current_.closed = closed && current_.points.size() >= 3;
      out_.push_back(current_);
    }
    current_ = Stroke{};
  }
  void cubic(Vec2 p0, Vec2 c1, Vec2 c2, Vec2 p3, int depth) {
    const Vec2 d = p3 - p0;
    const double len = d.norm();
    auto dist = [&](Vec2 c) {
      if (len < 1e-12) return (c - p0).norm();
      return std::abs(d.x() * (c.y() - p0.y()) - d.y() * (c.x() - p0.x())) / len;
    };
    if (depth >= 16 || std::max(dist(c1), dist(c2)) <= tol_) {
      push(p3);
      return;
    }
    const Vec2 a = (p0 + c1) / 2, b = (c1 + c2) / 2, c = (c2 + p3) / 2;
    const Vec2 ab = (a + b) / 2, bc = (b + c) / 2, m = (ab + bc) / 2;
    cubic(p0, a, ab, m, depth + 1);
    cubic(m, bc, c, p3, depth + 1);
  }

  double tol_;
  Budget& budget_;
  Stroke current_;
  Vec2 start_{0, 0};
  bool pending_restart_ = false;
  std::vector<Stroke> out_;
};

void PathBuilder::arc_to(double rx, double ry, double angle_deg, bool large, bool sweep, Vec2 p) {
  ensure_started();
  const Vec2 p0 = current_.points.back();
  rx = std::abs(rx);
  ry = std::abs(ry);
  if (rx < 1e-12 || ry < 1e-12 || (p - p0).norm() < 1e-12) {
    line_to(p);
    return;
  }
  const double phi = angle_deg * std::numbers::pi / 180.0, cp = std::cos(phi), sp = std::sin(phi);
  const Vec2 h = (p0 - p) / 2.0;
  const Vec2 q(cp * h.x() + sp * h.y(), -sp * h.x() + cp * h.y());
  const double lambda = q.x() * q.x() / (rx * rx) + q.y() * q.y() / (ry * ry);
  if (lambda > 1.0) {
    rx *= std::sqrt(lambda);
    ry *= std::sqrt(lambda);
  }
  const double num = rx * rx * ry * ry - rx * rx * q.y() * q.y() - ry * ry * q.x() * q.x();
  const double den = rx * rx * q.y() * q.y() + ry * ry * q.x() * q.x();
  double coef = std::sqrt(std::max(0.0, num / den));
  if (large == sweep) coef = -coef;
  const Vec2 cq(coef * rx * q.y() / ry, -coef * ry * q.x() / rx);
  const Vec2 centre(cp * cq.x() - sp * cq.y() + (p0.x() + p.x()) / 2, sp * cq.x() + cp * cq.y() + (p0.y() + p.y()) / 2);
  auto angle = [](Vec2 u, Vec2 v) { return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v)); };
  const Vec2 u((q.x() - cq.x()) / rx, (q.y() - cq.y()) / ry), v((-q.x() - cq.x()) / rx, (-q.y() - cq.y()) / ry);
  const double theta1 = angle(Vec2(1, 0), u);
  double dtheta = angle(u, v);
  if (!sweep && dtheta > 0) dtheta -= 2 * std::numbers::pi;
  if (sweep && dtheta < 0) dtheta += 2 * std::numbers::pi;
  const double r = std::max(rx, ry);
  const double step = 2.0 * std::acos(std::clamp(1.0 - tol_ / r, -1.0, 1.0));
  const double pieces = std::ceil(std::abs(dtheta) / std::max(step, 1e-3));
  if (!std::isfinite(pieces) || !std::isfinite(centre.x()) || !std::isfinite(centre.y()))
    throw InputError("an arc's geometry is not finite");
  const int n = int(std::clamp(pieces, 1.0, 10000.0));
  for (int k = 1; k <= n; ++k) {
    const double t = theta1 + dtheta * k / n;
    const double ex = rx * std::cos(t), ey = ry * std::sin(t);
    push(k == n ? p : Vec2(cp * ex - sp * ey + centre.x(), sp * ex + cp * ey + centre.y()));
  }
}

std::vector<Stroke> parse_path_data(const std::string& d, double tol, Budget& budget) {
  PathBuilder b(tol, budget);
  NumberScanner sc(d);
  char cmd = '\0';
  Vec2 last_control(0, 0);
  char last_cmd = '\0';
  while (!sc.done()) {
    if (std::isalpha(static_cast<unsigned char>(sc.peek())))
      cmd = sc.take();
    else if (cmd == '\0')
      throw InputError("path data must start with a command");
    const bool rel = std::islower(static_cast<unsigned char>(cmd));
    const Vec2 cur = b.current_point();
    auto pt = [&]() {
      const double x = sc.finite_number();
      const double y = sc.finite_number();
      return rel ? cur + Vec2(x, y) : Vec2(x, y);
    };
    const char up = char(std::toupper(static_cast<unsigned char>(cmd)));
    budget.command();
    switch (up) {
      case 'M':
        b.move_to(pt());
        cmd = rel ? 'l' : 'L';
        break;
      case 'L': b.line_to(pt()); break;
      case 'H': {
        const double x = sc.finite_number();
        b.line_to(Vec2(rel ? cur.x() + x : x, cur.y()));
        break;
      }
      case 'V': {
        const double y = sc.finite_number();
        b.line_to(Vec2(cur.x(), rel ? cur.y() + y : y));
        break;
      }
      case 'C': {
        const Vec2 c1 = pt(), c2 = pt(), p = pt();
        b.cubic_to(c1, c2, p);
        last_control = c2;
        break;
      }
      case 'S': {
        const bool smooth = last_cmd == 'C' || last_cmd == 'S';
        const Vec2 c1 = smooth ? 2 * cur - last_control : cur;
        const Vec2 c2 = pt(), p = pt();
        b.cubic_to(c1, c2, p);
        last_control = c2;
        break;
      }
      case 'Q': {
        const Vec2 c = pt(), p = pt();
        b.quad_to(c, p);
        last_control = c;
        break;
      }
      case 'T': {
        const bool smooth = last_cmd == 'Q' || last_cmd == 'T';
        const Vec2 c = smooth ? 2 * cur - last_control : cur;
        const Vec2 p = pt();
        b.quad_to(c, p);
        last_control = c;
        break;
      }
      case 'A': {
        const double rx = sc.finite_number(), ry = sc.finite_number(), ang = sc.finite_number();
        const bool large = sc.flag(), sweep = sc.flag();
        b.arc_to(rx, ry, ang, large, sweep, pt());
        break;
      }
      case 'Z': b.close(); break;
      default: throw InputError(std::string("unknown path command '") + cmd + "'");
    }
    last_cmd = up;
    if (up == 'Z' && sc.at_number()) throw InputError("numbers after Z in path data");
  }
  return b.take();
}

std::vector<Vec2> parse_points(const std::string& text) {
  NumberScanner sc(text);
  std::vector<Vec2> pts;
  while (sc.at_number()) {
    const double x = sc.number();
    if (!sc.at_number()) throw InputError("odd number of coordinates in points");
    pts.emplace_back(x, sc.number());
  }
  return pts;
}

// ---- element walk --------------------------------------------------------------------------------

std::string local_name(const std::string& tag) {
  const std::size_t colon = tag.find(':');
  return colon == std::string::npos ? tag : tag.substr(colon + 1);
}

std::string attr(const pt::ptree& node, const std::string& name, const std::string& fallback = "") {
  return node.get<std::string>("<xmlattr>." + name, fallback);
}

double number_attr(const pt::ptree& node, const std::string& name, double fallback) {
  const std::string s = attr(node, name);
  if (s.empty()) return fallback;
  return parse_length(s).value;
}

std::vector<Stroke> ellipse_strokes(double cx, double cy, double rx, double ry, double tol, Budget& budget) {
  if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(rx) || !std::isfinite(ry))
    throw InputError("a circle or ellipse has a coordinate that is not finite");
  if (rx <= 0 || ry <= 0) return {};
  const double r = std::max(rx, ry);
  const double step = 2.0 * std::acos(std::clamp(1.0 - tol / r, -1.0, 1.0));
  const double pieces = std::ceil(2 * std::numbers::pi / std::max(step, 1e-3));
  const int n = std::isfinite(pieces) ? int(std::clamp(pieces, 8.0, 20000.0)) : 8;
  budget.add_points(std::size_t(n));
  Stroke s;
  s.closed = true;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    s.points.emplace_back(cx + rx * std::cos(t), cy + ry * std::sin(t));
  }
  return {s};
}

struct Walker {
  double tol;
  Budget budget;
  std::vector<Stroke> out;

  void element(const std::string& tag, const pt::ptree& node, const Affine& parent) {
    const std::string name = local_name(tag);
    if (name == "<xmlattr>" || name == "<xmlcomment>" || name == "defs" || name == "clipPath" || name == "mask" ||
        name == "symbol" || name == "marker" || name == "pattern" || name == "metadata" || name == "title" ||
        name == "desc" || name == "style" || name == "text")
      return;
    if (attr(node, "display") == "none") return;
    const std::string tr = attr(node, "transform");
    const Affine t = tr.empty() ? parent : parent * parse_transform(tr);
    std::vector<Stroke> found;
    if (name == "path") {
      found = parse_path_data(attr(node, "d"), tol, budget);
    } else if (name == "polyline" || name == "polygon") {
      Stroke s;
      s.points = parse_points(attr(node, "points"));
      budget.add_points(s.points.size());
      s.closed = name == "polygon" && s.points.size() >= 3;
      if (!s.points.empty()) found.push_back(s);
    } else if (name == "line") {
      Stroke s;
      s.points = {Vec2(number_attr(node, "x1", 0), number_attr(node, "y1", 0)),
                  Vec2(number_attr(node, "x2", 0), number_attr(node, "y2", 0))};
      budget.add_points(2);
      found.push_back(s);
    } else if (name == "rect") {
      const double x = number_attr(node, "x", 0), y = number_attr(node, "y", 0);
      const double w = number_attr(node, "width", 0), h = number_attr(node, "height", 0);
      if (w > 0 && h > 0) {
        Stroke s;
        s.closed = true;
        s.points = {Vec2(x, y), Vec2(x + w, y), Vec2(x + w, y + h), Vec2(x, y + h)};
        budget.add_points(4);
        found.push_back(s);
      }
    } else if (name == "circle") {
      const double r = number_attr(node, "r", 0);
      found = ellipse_strokes(number_attr(node, "cx", 0), number_attr(node, "cy", 0), r, r, tol, budget);
    } else if (name == "ellipse") {
      found = ellipse_strokes(number_attr(node, "cx", 0), number_attr(node, "cy", 0), number_attr(node, "rx", 0),
                              number_attr(node, "ry", 0), tol, budget);
    }
    for (Stroke& s : found) {
      for (Vec2& p : s.points) p = t * p;
      out.push_back(std::move(s));
    }
    for (const auto& [child_tag, child] : node) element(child_tag, child, t);
  }
};

}  // namespace

SvgDocument parse_svg(const std::string& text, const SvgReadOptions& options) {
  const InputLimits& limits = options.limits;
  if (text.size() > limits.max_file_bytes) throw limit_exceeded("bytes of SVG", text.size(), limits.max_file_bytes);
  const XmlShape shape = measure_xml_shape(text, limits.max_svg_depth, limits.max_svg_elements);
  if (shape.max_depth > limits.max_svg_depth)
    throw LimitError("SVG elements nest deeper than the limit of " + std::to_string(limits.max_svg_depth) + " levels");
  if (shape.elements > limits.max_svg_elements)
    throw LimitError("the SVG has more than the limit of " + std::to_string(limits.max_svg_elements) + " elements");
  pt::ptree tree;
  try {
    std::istringstream in(text);
    pt::read_xml(in, tree, pt::xml_parser::no_comments);
  } catch (const pt::xml_parser_error& e) {
    throw InputError(std::string("not well-formed XML: ") + e.message() + " (line " + std::to_string(e.line()) + ")");
  }
  const pt::ptree* root = nullptr;
  for (const auto& [tag, node] : tree)
    if (local_name(tag) == "svg") root = &node;
  if (!root) throw InputError("no <svg> root element");

  SvgDocument doc;
  const std::string w = attr(*root, "width"), h = attr(*root, "height"), vb = attr(*root, "viewBox");
  doc.width_attr = w;
  doc.height_attr = h;
  doc.viewbox_attr = vb;
  Length lw, lh;
  if (!w.empty() && w.find('%') == std::string::npos) lw = parse_length(w);
  if (!h.empty() && h.find('%') == std::string::npos) lh = parse_length(h);
  doc.unit = lw.unit.empty() ? (lh.unit.empty() ? "px" : lh.unit) : lw.unit;
  const double unit_mm = mm_per_unit(doc.unit);
  bool have_box = false;
  if (!vb.empty()) {
    NumberScanner sc(vb);
    double v[4];
    for (double& x : v) {
      if (!sc.at_number()) throw InputError("malformed viewBox '" + vb + "'");
      x = sc.number();
    }
    if (!(v[2] > 0 && v[3] > 0) || !std::isfinite(v[0] + v[1] + v[2] + v[3]))
      throw InputError("viewBox must have a positive, finite size");
    doc.view_x = v[0];
    doc.view_y = v[1];
    doc.view_width = v[2];
    doc.view_height = v[3];
    have_box = true;
    doc.mm_per_user_unit = lw.value > 0 ? lw.value * unit_mm / v[2] : unit_mm;
  } else if (lw.value > 0 && lh.value > 0) {
    doc.view_width = lw.value;
    doc.view_height = lh.value;
    have_box = true;
    doc.mm_per_user_unit = unit_mm;
  } else {
    doc.mm_per_user_unit = unit_mm;
  }

  double diag = have_box ? std::hypot(doc.view_width, doc.view_height) : 1000.0;
  Walker walker{std::max(1e-9, options.flatten_tolerance * diag), Budget{limits}, {}};
  for (const auto& [tag, node] : *root) walker.element(tag, node, Affine::Identity());
  doc.strokes = std::move(walker.out);

  for (const Stroke& s : doc.strokes)
    for (const Vec2& p : s.points)
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || std::abs(p.x()) > options.max_abs_coordinate ||
          std::abs(p.y()) > options.max_abs_coordinate)
        throw InputError("coordinate (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                         ") is not finite or beyond ±" + std::to_string(options.max_abs_coordinate));

  if (!have_box && !doc.strokes.empty()) {
    Vec2 lo(1e300, 1e300), hi(-1e300, -1e300);
    for (const Stroke& s : doc.strokes)
      for (const Vec2& p : s.points) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
    doc.view_x = lo.x();
    doc.view_y = lo.y();
    doc.view_width = std::max(hi.x() - lo.x(), 1e-9);
    doc.view_height = std::max(hi.y() - lo.y(), 1e-9);
  }
  return doc;
}

SvgDocument read_svg(const std::string& path, const SvgReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "'");
  check_file_bytes(path, options.limits.max_file_bytes);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  if (text.empty()) throw InputError("'" + path + "': the file is empty");
  try {
    return parse_svg(text, options);
  } catch (const LimitError& e) {
    throw LimitError("'" + path + "': " + e.what());
  } catch (const InputError& e) {
    throw InputError("'" + path + "': " + e.what());
  } catch (const std::exception& e) {
    throw InputError("'" + path + "': " + e.what());
  }
}

std::vector<Stroke> fit_svg_to_paper(const SvgDocument& doc, double paper_width_mm, double paper_height_mm) {
  std::vector<Stroke> out = doc.strokes;
  if (doc.view_width <= 0 || doc.view_height <= 0) return out;
  // The page, grown to take in any drawing that spills over it (curves often do), so nothing is cut.
  Vec2 lo(doc.view_x, doc.view_y), hi(doc.view_x + doc.view_width, doc.view_y + doc.view_height);
  for (const Stroke& st : out)
    for (const Vec2& p : st.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec2 size = hi - lo;
  const double s = std::min(paper_width_mm / size.x(), paper_height_mm / size.y());
  const Vec2 offset((paper_width_mm - size.x() * s) / 2, (paper_height_mm - size.y() * s) / 2);
  for (Stroke& st : out)
    for (Vec2& p : st.points)
      p = (offset + (p - lo) * s).cwiseMax(Vec2(0, 0)).cwiseMin(Vec2(paper_width_mm, paper_height_mm));
  return out;
}

}  // namespace aisketch
