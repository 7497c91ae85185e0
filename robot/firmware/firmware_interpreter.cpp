#include "robot/firmware/firmware_interpreter.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "kinematics/firmware_constants.hpp"
#include "robot/firmware/firmware_vocabulary.hpp"

namespace aisketch {

namespace {

using firmware::kStepsPerDeg;
constexpr double kG1MaxFeed = firmware::kMaxFeed;
constexpr unsigned kMinPieces = 10;
constexpr double kPiecesPerMmPerFeed = 30.0;

std::string code_name(char letter, int number) {
  std::string s(1, letter);
  s += std::to_string(number);
  return s;
}

struct Word {
  char letter;
  double value;
};

// A number as Grbl's read_float reads it: an optional sign, digits and at most one point (no exponent,
// no hex, so "G0X200" is G0 and X200).
bool read_number(const std::string& s, std::size_t& i, double& value) {
  const std::size_t start = i;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  bool digits = false, point = false;
  while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || (s[i] == '.' && !point))) {
    if (s[i] == '.')
      point = true;
    else
      digits = true;
    ++i;
  }
  if (!digits) return false;
  value = std::strtod(s.substr(start, i - start).c_str(), nullptr);
  return std::isfinite(value);
}

// The integer code of a G or M word (the firmware truncates the number); -1 when no code is that
// large, so that a hostile "M2e10" is refused instead of overflowing an int.
int command_code(double value) { return value >= 0.0 && value < 100000.0 ? int(value) : -1; }

// Letter–number pairs; false on anything else.
bool split_words(const std::string& s, std::vector<Word>& words) {
  std::size_t i = 0;
  while (i < s.size()) {
    const char letter = s[i++];
    if (letter < 'A' || letter > 'Z') return false;
    double v = 0;
    if (!read_number(s, i, v)) return false;
    words.push_back({letter, v});
  }
  return true;
}

}  // namespace

std::optional<std::string> firmware_preprocess(const std::string& raw) {
  std::string out;
  int comment = 0;  // 1: parentheses, 2: semicolon
  for (const char ch : raw) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '\n' || c == '\r') break;
    if (comment) {
      if (c == ')' && comment == 1) comment = 0;
    } else if (c <= ' ' || c == '/') {
    } else if (c == '(') {
      comment = 1;
    } else if (c == ';') {
      comment = 2;
    } else if (int(out.size()) >= FirmwareLimits::kLineBuffer - 1) {
      return std::nullopt;
    } else {
      out.push_back(c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : char(c));
    }
  }
  return out;
}

unsigned firmware_g1_pieces(double length_mm, double feed) {
  const double f = std::min(feed, kG1MaxFeed);
  if (!(f > 0.0)) return kMinPieces;
  return unsigned(std::clamp(length_mm * kPiecesPerMmPerFeed / f, double(kMinPieces), 1e6));
}

FirmwareInterpreter::FirmwareInterpreter(const RobotProfile& profile, const Vec3& start_mm, double g0_accel)
    : arm_(profile), commanded_(start_mm), g0_accel_(g0_accel), initial_g0_accel_(g0_accel) {
  const auto q = arm_.inverse(start_mm);
  if (!q) throw std::invalid_argument("the firmware model's start position is out of the arm's reach");
  init_ = *q;
}

Vec3 FirmwareInterpreter::tool_mm() const { return tool_at({double(steps_[0]), double(steps_[1]), double(steps_[2])}); }

JointAngles FirmwareInterpreter::joints_at(const std::array<double, 3>& steps) const {
  JointAngles q = init_;
  q.lower += steps[0] / kStepsPerDeg;
  q.upper += steps[1] / kStepsPerDeg;
  q.base += steps[2] / kStepsPerDeg;
  return q;
}

std::array<std::int32_t, 3> FirmwareInterpreter::to_steps(const JointAngles& q) const {
  return {std::int32_t((q.lower - init_.lower) * kStepsPerDeg), std::int32_t((q.upper - init_.upper) * kStepsPerDeg),
          std::int32_t((q.base - init_.base) * kStepsPerDeg)};
}

FirmwareLine FirmwareInterpreter::interpret(const std::string& raw, int line_no) {
  FirmwareLine out;
  out.target = commanded_;
  const std::optional<std::string> line = firmware_preprocess(raw);
  if (!line || line->empty()) return out;
  std::string body = *line;
  if (body[0] == '$') {
    out.kind = FirmwareLine::Kind::Setting;
    out.body = body;
    setting(body, out);
    return out;
  }
  if (body[0] == '#') {
    std::size_t k = 1;
    while (k < body.size() && std::isdigit(static_cast<unsigned char>(body[k]))) ++k;
    if (k > 1 && k - 1 <= 9) out.id = std::atoi(body.substr(1, k - 1).c_str());
    body = body.substr(k);
  } else if (!(body[0] == 'G' || body[0] == 'M' || body[0] == 'P' || body[0] == 'S')) {
    return out;
  }
  if (body.empty()) return out;
  out.body = body;
  out.kind = body[0] == 'P' || body[0] == 'S' ? FirmwareLine::Kind::Async : FirmwareLine::Kind::Command;
  if (out.kind == FirmwareLine::Kind::Command) execute(out, line_no);
  out.target = commanded_;
  return out;
}

void FirmwareInterpreter::setting(const std::string& body, FirmwareLine& out) {
  const auto eq = body.find('=');
  if (eq == std::string::npos) return;  // "$$", "$#", …: reports, no motion
  const long n = std::strtol(body.c_str() + 1, nullptr, 10);
  const double v = std::strtod(body.c_str() + eq + 1, nullptr);
  if (n == 11)
    junction_deviation_ = v;
  else if (n >= 120 && n <= 122)
    g0_accel_ = v;
  out.saves_settings = true;
  out.eeprom_bytes = store_setting(n, v);
}

// The bytes of setting n's float that change when it becomes v (Grbl's checksum byte seldom changes:
// fwsim, which runs the firmware's own settings code, is the authority). Settings 120–122 are stored
// as units/min² (×3600). A setting no line set before holds, as
// far as this model knows, the fresh board's value: the G0 acceleration the interpreter started with,
// else something other than v.
int FirmwareInterpreter::store_setting(long n, double v) {
  const float scale = n >= 120 && n <= 122 ? 3600.0f : 1.0f;
  const float now = float(v) * scale;
  auto it = std::find_if(stored_.begin(), stored_.end(), [n](const auto& e) { return e.first == n; });
  std::optional<float> before;
  if (it != stored_.end())
    before = it->second;
  else if (n >= 120 && n <= 122)
    before = float(initial_g0_accel_) * scale;
  int bytes = 4;
  if (before) {
    unsigned char a[4], b[4];
    std::memcpy(a, &*before, 4);
    std::memcpy(b, &now, 4);
    bytes = 0;
    for (int k = 0; k < 4; ++k) bytes += a[k] != b[k];
  }
  if (it != stored_.end())
    it->second = now;
  else
    stored_.emplace_back(n, now);
  return bytes;
}

void FirmwareInterpreter::execute(FirmwareLine& out, int line_no) {
  auto fail = [&](const std::string& code, std::string why) {
    out.error = FirmwareError{line_no, code, std::move(why)};
  };
  std::vector<Word> words;
  if (!split_words(out.body, words) || words.empty())
    return fail(firmware::code(firmware::Error::NotRecognized), "not a command the firmware parses");
  const Word& first = words.front();
  const int code = command_code(first.value);
  if (first.letter == 'M') return m_command(code, out, line_no);
  if (first.letter != 'G') return fail(firmware::code(firmware::Error::NotRecognized), "unknown command");
  if (code >= 2000) return;  // uArm G2xxx codes: accepted, not modelled
  int motion = -1;
  std::optional<double> x, y, z, f, p;
  for (const Word& w : words) {
    switch (w.letter) {
      case 'G': {
        const int g = command_code(w.value);
        if (g == 0 || g == 1)
          motion = g;
        else if (g == 20)
          inches_ = true;
        else if (g == 21)
          inches_ = false;
        else if (g == 90)
          relative_ = false;
        else if (g == 91)
          relative_ = true;
        else if (g != 4 && g != 94 && g != 17 && g != 54)
          return fail(firmware::code(firmware::Error::NotRecognized), code_name('G', g) + " is not supported");
        break;
      }
      case 'X': x = w.value; break;
      case 'Y': y = w.value; break;
      case 'Z': z = w.value; break;
      case 'F': f = w.value; break;
      case 'P': p = w.value; break;
      default:
        return fail(firmware::code(firmware::Error::NotRecognized),
                    std::string("word ") + w.letter + " is not supported");
    }
  }
  const double scale = inches_ ? 25.4 : 1.0;
  if (f) feed_ = *f * scale;
  if (code == 4) {
    out.sync = true;
    out.dwell_s = p.value_or(0.0);
    return;
  }
  if (motion >= 0) modal_motion_ = motion;
  if (!x && !y && !z) return;
  Vec3 target = commanded_;
  if (x) target.x() = relative_ ? target.x() + *x * scale : *x * scale;
  if (y) target.y() = relative_ ? target.y() + *y * scale : *y * scale;
  if (z) target.z() = relative_ ? target.z() + *z * scale : *z * scale;
  commanded_ = target;
  if (modal_motion_ >= 0) move(modal_motion_, target, out, line_no);
}

void FirmwareInterpreter::m_command(int code, FirmwareLine& out, int line_no) {
  const std::string rest = out.body.substr(1 + std::to_string(code).size());
  auto fail = [&](const std::string& c, std::string why) { out.error = FirmwareError{line_no, c, std::move(why)}; };
  switch (code) {
    case 204: {  // uarm_cmd_m204 reads only "A<accel>"
      std::size_t i = 1;
      double a = 0;
      if (rest.size() < 2 || rest[0] != 'A' || !read_number(rest, i, a))
        return fail(firmware::code(firmware::Error::BadParameters), "M204 takes only A<acceleration> on firmware 4.10");
      g0_accel_ = a;
      // settings_store_global_setting(120 … 122, A): three saves of the settings block.
      out.saves_settings = true;
      out.m204_accel = a;
      for (long n = 120; n <= 122; ++n) out.eeprom_bytes += store_setting(n, a);
      return;
    }
    case 2400:
      if (rest.size() < 2 || rest[0] != 'S' || rest[1] < '0')
        fail(firmware::code(firmware::Error::BadParameters), "M2400 takes S<mode>");
      return;
    case 17: motors_on_ = true; return;
    case 18:
    case 2019: motors_on_ = false; return;
    case 2:
    case 30: out.sync = true; return;
    default:
      if (code >= 2000 || code == 3 || code == 5) return;  // uArm and end-effector codes: no motion
      fail(firmware::code(firmware::Error::NotRecognized), code_name('M', code) + " is not a firmware 4.10 command");
  }
}

void FirmwareInterpreter::move(int mode, const Vec3& target, FirmwareLine& out, int line_no) {
  if (!motors_on_) {
    out.error = FirmwareError{line_no, firmware::code(firmware::Error::MotorsOff), "the motors are off"};
    return;
  }
  JointAngles q;
  if (arm_.solve(target, q) != LimitViolation::None) {
    out.error = FirmwareError{line_no, firmware::code(firmware::Error::OutOfReach),
                              "target out of the arm's reach or joint limits"};
    return;
  }
  out.mode = mode;
  if (feed_ == 0) return;
  const Vec3 from = tool_mm();
  double feed = feed_;
  unsigned pieces = 1;
  std::array<double, 3> accel;
  if (mode == 0) {
    accel.fill(g0_accel_ * 3600.0);
  } else {
    feed = std::min(feed, kG1MaxFeed);
    pieces = firmware_g1_pieces((target - from).norm(), feed);
    const double a = firmware::g1_accel(feed) * 3600.0;
    accel = {a, a, std::min(a, firmware::kG1BaseAccelCap * 3600.0)};
  }
  const Vec3 delta = (target - from) / double(pieces);
  out.pieces.reserve(pieces);
  Vec3 last = from;
  for (unsigned i = 1; i <= pieces; ++i) {
    JointAngles qi;
    const Vec3 p = from + delta * double(i);
    if (arm_.solve(p, qi) != LimitViolation::None) continue;  // skipped silently, as mc_line does
    steps_ = to_steps(qi);
    out.pieces.push_back({steps_, feed, accel, (p - last).norm()});
    last = p;
  }
}

}  // namespace aisketch
