#include "kinematics/robot_profile.hpp"

#include <sstream>

#include "core/named_enum.hpp"
#include "io/json_fields.hpp"
#include "kinematics/workcell_check.hpp"

namespace aisketch {

namespace {

MotionCap read_cap(const JsonFields& motion, const std::string& key, double min, double max) {
  JsonFields cap = motion.object(key);
  return MotionCap{cap.number("value", min, max), cap.text("source")};
}

// {"value": v, "source": "document" | "measurement" | "calibration", "reference": "…"}: within
// [min, documented] unless the user's own calibration set it, then within [min, max].
SourcedLimit read_limit(const JsonFields& parent, const std::string& key, const SourcedLimit& fallback, double min,
                        double documented, double max) {
  if (!parent.has(key)) return fallback;
  JsonFields f = parent.object(key);
  SourcedLimit l;
  const std::string source = f.text("source");
  try {
    l.source = parse_limit_source(source);
  } catch (const std::invalid_argument&) {
    f.fail("source", "must be " + quoted_choices(limit_source_names()) + ", not '" + source + "'");
  }
  l.value = f.number("value", min, max);
  if (l.value > documented && l.source != LimitSource::Calibration) {
    std::ostringstream why;
    why << "is " << l.value << ", past the documented " << documented
        << "; only the user's own calibration (\"source\": \"calibration\") may go past it";
    f.fail("value", why.str());
  }
  l.reference = f.text("reference");
  return l;
}

FirmwareSettings read_firmware_settings(const JsonFields& root) {
  FirmwareSettings s;
  if (!root.has("firmware_settings")) return s;
  JsonFields f = root.object("firmware_settings");
  const double doc = FirmwareSettings::kDocumentedMaxG0Accel;
  s.g0_accel = read_limit(f, "g0_accel", s.g0_accel, 0.05, doc, 50.0);
  s.pen_down_base_accel = read_limit(f, "pen_down_base_accel", s.pen_down_base_accel, 0.05, doc, 50.0);
  s.pen_down_arm_accel = read_limit(f, "pen_down_arm_accel", s.pen_down_arm_accel, 0.05, doc, 50.0);
  if (f.has("board_g0_accel")) s.board_g0_accel = f.number("board_g0_accel", 0.0, 1000.0);
  return s;
}

// The gcode section; a firmware 4.x profile may not contradict firmware 4.10's own numbers.
GcodeSettings read_gcode_settings(const JsonFields& gc) {
  GcodeSettings g;
  const std::string dialect = gc.text("dialect");
  try {
    g.dialect = parse_gcode_dialect(dialect);
  } catch (const std::invalid_argument&) {
    gc.fail("dialect", "is '" + dialect + "', expected " + quoted_choices(gcode_dialect_names()));
  }
  g.pen_command = gc.text_or("pen_command", "z");
  if (g.pen_command != "z" && g.pen_command != "m3m5")
    gc.fail("pen_command", "is '" + g.pen_command + "', expected 'z' or 'm3m5'");
  g.servo_down = static_cast<int>(gc.number_or("servo_down", 30, 0, 10000));
  g.work_mode = static_cast<int>(gc.number("work_mode", 0, 9));
  g.max_feedrate = gc.number("max_feedrate", 1.0, 100000.0);
  g.joint_unit_deg = gc.number("joint_unit_deg", 1e-3, 3600.0);
  g.max_line_chars = static_cast<int>(gc.number("max_line_chars", 20, 1000));
  if (g.dialect == GcodeDialect::UarmSwiftPro4) {
    // Firmware 4.10's own numbers: a profile cannot move them, only contradict them.
    auto text = [](double v) {
      std::ostringstream os;
      os << v;
      return os.str();
    };
    if (g.max_feedrate != firmware::kMaxFeed)
      gc.fail("max_feedrate", "is " + text(g.max_feedrate) + ", but firmware 4.10 caps F at " +
                                  text(firmware::kMaxFeed) + " units/min");
    if (g.joint_unit_deg != firmware::kDegPerUnit)
      gc.fail("joint_unit_deg", "is " + text(g.joint_unit_deg) + ", but firmware 4.10's joint unit is " +
                                    text(firmware::kDegPerUnit) + " degrees");
  }
  return g;
}

}  // namespace

const std::vector<std::string>& limit_source_names() {
  static const std::vector<std::string> names{"document", "measurement", "calibration"};
  return names;
}
const std::vector<std::string>& gcode_dialect_names() {
  static const std::vector<std::string> names{"uarm_swift_pro_4", "uarm_swift_pro_3", "grbl"};
  return names;
}
GcodeDialect parse_gcode_dialect(const std::string& name) {
  return parse_named<GcodeDialect>(name, gcode_dialect_names(), "gcode.dialect");
}
const std::string& gcode_dialect_name(GcodeDialect d) { return gcode_dialect_names().at(std::size_t(d)); }

LimitSource parse_limit_source(const std::string& name) {
  return parse_named<LimitSource>(name, limit_source_names(), "a limit's source");
}
const std::string& limit_source_name(LimitSource s) { return limit_source_names().at(std::size_t(s)); }

RobotProfile robot_profile_from_json(const nlohmann::json& j) {
  JsonFields root(j, "");
  RobotProfile p;
  p.name = root.text("name");
  p.model = root.text("model");
  p.firmware = root.text("firmware");
  if (p.firmware != "4.x" && p.firmware != "3.x" && p.firmware != "metal")
    root.fail("firmware", "is '" + p.firmware + "', expected '4.x', '3.x' or 'metal'");

  JsonFields g = root.object("geometry");
  p.geometry.lower_arm_mm = g.number("lower_arm_mm", 10.0, 1000.0);
  p.geometry.upper_arm_mm = g.number("upper_arm_mm", 10.0, 1000.0);
  p.geometry.shoulder_height_mm = g.number("shoulder_height_mm", 0.0, 1000.0);
  p.geometry.base_to_shoulder_mm = g.number("base_to_shoulder_mm", 0.0, 500.0);
  p.geometry.tool_front_mm = g.number("tool_front_mm", 0.0, 500.0);
  p.geometry.tool_height_mm = g.number("tool_height_mm", -500.0, 500.0);

  JsonFields l = root.object("joint_limits_deg");
  p.limits.base = l.range("base", -360.0, 360.0);
  p.limits.lower_arm = l.range("lower_arm", -180.0, 180.0);
  p.limits.upper_arm = l.range("upper_arm", -180.0, 180.0);
  p.limits.elbow_interior = l.range("elbow_interior", 0.0, 180.0);
  if (root.has("reach")) {
    JsonFields reach = root.object("reach");
    if (reach.has("min_y_mm")) p.limits.min_y_mm = reach.number("min_y_mm", -1000.0, 1000.0);
  }

  JsonFields paper = root.object("paper");
  p.paper.x_mm = paper.range("x_mm", -1000.0, 1000.0);
  p.paper.y_mm = paper.range("y_mm", -1000.0, 1000.0);
  p.paper.z_mm = paper.number("z_mm", -500.0, 500.0);
  // A tilted paper (calibrate measures it): at most 0.2 mm of height per mm, about 11°.
  p.paper.slope_x = paper.number_or("slope_x", 0.0, -0.2, 0.2);
  p.paper.slope_y = paper.number_or("slope_y", 0.0, -0.2, 0.2);

  JsonFields pen = root.object("pen");
  p.pen_lift_mm = pen.number("lift_mm", 0.5, 100.0);
  p.pen_width_mm = pen.number("width_mm", 0.05, 20.0);
  p.pen_clearance_mm = pen.number_or("clearance_mm", std::min(1.0, p.pen_lift_mm / 2), 0.0, p.pen_lift_mm / 2);

  auto home = root.vector<3>("home_mm");
  p.home_mm = Vec3(home[0], home[1], home[2]);
  if (p.home_mm.z() < p.paper.z_max() + p.pen_lift_mm) root.fail("home_mm", "must lie at or above the pen-up height");

  JsonFields m = root.object("motion");
  p.motion.draw_speed_mm_s = read_cap(m, "draw_speed_mm_s", 0.1, 2000.0);
  p.motion.travel_speed_mm_s = read_cap(m, "travel_speed_mm_s", 0.1, 5000.0);
  p.motion.cartesian_accel_mm_s2 = read_cap(m, "cartesian_accel_mm_s2", 1.0, 100000.0);
  p.motion.joint_speed_deg_s = read_cap(m, "joint_speed_deg_s", 0.1, 10000.0);
  p.motion.joint_accel_deg_s2 = read_cap(m, "joint_accel_deg_s2", 1.0, 100000.0);

  p.gcode = read_gcode_settings(root.object("gcode"));
  p.firmware_settings = read_firmware_settings(root);
  if (root.has("firmware_settings") && p.gcode.dialect != GcodeDialect::UarmSwiftPro4)
    root.fail("firmware_settings", "applies to firmware 4.x profiles only");
  if (root.has("collision")) {
    JsonFields c = root.object("collision");
    p.link_radius_mm = c.number_or("link_radius_mm", p.link_radius_mm, 0.0, 100.0);
    p.pen_radius_mm = c.number_or("pen_radius_mm", p.pen_radius_mm, 0.0, 50.0);
  }
  if (root.has("obstacles")) {
    const nlohmann::json& list = j.at("obstacles");
    if (!list.is_array()) root.fail("obstacles", "must be an array");
    for (std::size_t i = 0; i < list.size(); ++i) {
      JsonFields o(list[i], "obstacles[" + std::to_string(i) + "]");
      Obstacle ob;
      ob.name = o.text("name");
      const std::string shape = o.text("shape");
      if (shape == "box") {
        const auto lo = o.vector<3>("min_mm"), hi = o.vector<3>("max_mm");
        ob.min_mm = Vec3(lo[0], lo[1], lo[2]);
        ob.max_mm = Vec3(hi[0], hi[1], hi[2]);
        if ((ob.max_mm - ob.min_mm).minCoeff() <= 0) o.fail("max_mm", "must exceed min_mm on every axis");
      } else if (shape == "cylinder") {
        ob.shape = Obstacle::Shape::Cylinder;
        const auto c = o.vector<2>("centre_mm");
        ob.centre_mm = Vec2(c[0], c[1]);
        ob.radius_mm = o.number("radius_mm", 0.1, 1000.0);
        const auto z = o.range("z_mm", -1000.0, 1000.0);
        ob.min_mm = Vec3(c[0] - ob.radius_mm, c[1] - ob.radius_mm, z[0]);
        ob.max_mm = Vec3(c[0] + ob.radius_mm, c[1] + ob.radius_mm, z[1]);
      } else {
        o.fail("shape", "is '" + shape + "', expected 'box' or 'cylinder'");
      }
      p.obstacles.push_back(ob);
    }
  }
  return p;
}

RobotProfile load_robot_profile(const std::string& path) {
  try {
    RobotProfile p = robot_profile_from_json(read_json_file(path));
    validate_workcell(p);
    return p;
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    if (what.rfind("cannot read", 0) == 0 || what.find("is not valid JSON") != std::string::npos) throw;
    throw ConfigError("robot profile '" + path + "': " + what);
  }
}

}  // namespace aisketch
