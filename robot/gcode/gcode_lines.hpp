// What every G-code writer shares: compact number formatting, the per-segment peak speeds a
// trajectory asks for, and a line writer that numbers lines and enforces the firmware's line length.
#pragma once

#include <sstream>
#include <string>

#include "core/trajectory.hpp"

namespace aisketch {

// Fixed-point with trailing zeros removed ("12.5", "3", "-0.25").
std::string compact_number(double v, int digits);

// Peak joint speed (deg/s) and Cartesian speed (mm/s) on the segment that ends at each waypoint.
struct SegmentPeaks {
  std::vector<double> joint_deg_s, tool_mm_s;  // indexed like trajectory.samples; valid at waypoints
};
SegmentPeaks segment_peaks(const Trajectory& trajectory);

class GcodeLineWriter {
 public:
  // numbered: "#<id> " before each command (uArm firmware); max_chars counts non-space characters (0: no limit).
  GcodeLineWriter(bool numbered, int max_chars) : numbered_(numbered), max_chars_(max_chars) {}
  void comment(const std::string& text);
  // Throws std::runtime_error when the line would exceed the limit.
  void command(const std::string& body);
  std::string str() const { return out_.str(); }

 private:
  bool numbered_;
  int max_chars_;
  std::ostringstream out_;
  int id_ = 1;
};

}  // namespace aisketch
