// One run of UarmDriver::stream, in named steps: drain the replies of an earlier stream, resume over
// the last line run (after a disconnect), then loop: obey pause and abort, resend refused lines once
// the arm is idle, send while the board's buffer and queue have room by the firmware model's clock,
// and take the replies. Times are the board's model seconds since the current chain of lines began.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "robot/driver/driver_link.hpp"
#include "robot/driver/uarm_driver.hpp"

namespace aisketch {

class StreamSession {
 public:
  StreamSession(DriverLink& link, const GcodeProgram& program, std::size_t from, StreamControl* control,
                const std::function<void(const StreamProgress&)>& progress);
  StreamResult run(bool lift_first);

 private:
  using Clock = std::chrono::steady_clock;

  // The model clock. Each line sent gets the time the board will have taken it (planned it and gone
  // on to the next) and the time its motion will have run: no earlier than it was sent, and one model
  // step (stretched by the slack) after the line before, so that a line sent late shifts what follows
  // instead of the prediction running ahead.
  double board_time() const;
  void predict(std::size_t k, double now_s);
  bool taken(std::size_t i) const;  // the board has it out of its buffer (acknowledged, or by the model)
  bool ran(std::size_t i) const;    // its motion has run (acknowledged, or by the model)
  std::size_t first_unacked() const;
  bool in_flight() const;  // a line sent whose reply has not come
  void report(bool force);

  void drain_stale_replies();
  void check_where_the_arm_stands();  // P2220 (the encoders) against the last target: result_.end_offset_mm
  void resume_over_last_line();       // lift where the arm stands, move over the last line run and down
  StreamResult abort_and_home();
  bool resend_from_refused_line();  // false (and result_ filled) when a later line already ran
  void send_what_fits();
  bool silent_too_long();                    // true (and result_ filled) past the predicted end plus the timeout
  bool take_reply(const std::string& line);  // false when the reply stops the stream (result_ filled)
  std::string xyz(const Vec3& p) const;

  DriverLink& link_;
  const GcodeProgram& program_;
  const DriverOptions& opt_;
  StreamControl* control_;
  const std::function<void(const StreamProgress&)>& progress_;
  const std::size_t n_;
  std::size_t from_, next_, rewind_;  // rewind_: the earliest line turned away, to resend once idle (n_: none)
  std::vector<bool> acked_, sent_;
  std::vector<int> resends_;
  std::map<int, std::size_t> index_of_;
  std::vector<double> taken_at_, done_at_;
  Clock::time_point t0_, last_heard_;
  std::size_t chain_base_;  // the first line of the current chain
  const double margin_s_, stretch_;
  bool paused_ = false;
  std::size_t last_done_reported_;
  StreamResult result_;
};

}  // namespace aisketch
