#include "robot/driver/stream_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <thread>

#include "robot/firmware/firmware_vocabulary.hpp"

namespace aisketch {

StreamSession::StreamSession(DriverLink& link, const GcodeProgram& program, std::size_t from, StreamControl* control,
                             const std::function<void(const StreamProgress&)>& progress)
    : link_(link),
      program_(program),
      opt_(link.options),
      control_(control),
      progress_(progress),
      n_(program.lines.size()),
      from_(from),
      next_(from),
      rewind_(program.lines.size()),
      acked_(n_, false),
      sent_(n_, false),
      resends_(n_, 0),
      taken_at_(n_, 0.0),
      done_at_(n_, 0.0),
      t0_(Clock::now()),
      last_heard_(Clock::now()),
      chain_base_(from),
      // The margin has a floor in wall-clock time too (5 ms), for a sped-up emulator on a loaded machine.
      margin_s_(std::max(opt_.pace_margin_s, 0.005 / opt_.time_scale)),
      stretch_(1.0 + opt_.pace_slack),
      last_done_reported_(n_ + 1) {
  for (std::size_t i = 0; i < n_; ++i) index_of_[program.ids[i]] = i;
}

double StreamSession::board_time() const {
  return std::chrono::duration<double>(Clock::now() - t0_).count() / opt_.time_scale;
}

void StreamSession::predict(std::size_t k, double now_s) {
  const bool first = k == chain_base_;
  const double ready_before = k > 0 ? program_.ready_s[k - 1] : 0.0;
  const double taken_before = first ? 0.0 : taken_at_[k - 1], done_before = first ? 0.0 : done_at_[k - 1];
  taken_at_[k] = std::max(now_s, taken_before + stretch_ * std::max(0.0, program_.ready_s[k] - ready_before));
  done_at_[k] = std::max(done_before, taken_at_[k]) + stretch_ * program_.seconds[k];
}

bool StreamSession::taken(std::size_t i) const { return acked_[i] || board_time() >= taken_at_[i] + margin_s_; }
bool StreamSession::ran(std::size_t i) const { return acked_[i] || board_time() >= done_at_[i] + margin_s_; }

std::size_t StreamSession::first_unacked() const {
  std::size_t i = from_;
  while (i < n_ && acked_[i]) ++i;
  return i;
}

bool StreamSession::in_flight() const {
  return std::any_of(sent_.begin(), sent_.end(), [](bool b) { return b; });
}

void StreamSession::report(bool force) {
  if (!progress_) return;
  StreamProgress p;
  p.lines_total = n_;
  for (std::size_t i = 0; i < n_; ++i) {
    if (i < from_ || acked_[i] || (sent_[i] && ran(i)))
      ++p.lines_done;
    else
      p.eta_s += program_.seconds[i];
  }
  if (!force && p.lines_done == last_done_reported_) return;
  last_done_reported_ = p.lines_done;
  progress_(p);
}

std::string StreamSession::xyz(const Vec3& p) const {
  char buf[80];
  std::snprintf(buf, sizeof(buf), "X%.2f Y%.2f Z%.2f", p.x(), p.y(), p.z());
  return std::string(buf);
}

void StreamSession::drain_stale_replies() {
  // Replies still pending from an earlier stream (a previous job's lines share these numbers) would
  // be taken for this one's.
  link_.stash.clear();
  while (link_.port.read_line(0.001)) {
  }
}

void StreamSession::resume_over_last_line() {
  const double lift = link_.profile.pen_lift_mm;
  // Where the arm stands, straight up, over the last line it ran, and down onto it.
  Vec3 here = program_.target[from_ - 1];
  bool known = false;
  try {
    if (const auto at = link_.position(5.0)) here = *at, known = true;
  } catch (const std::runtime_error&) {
  }
  // `from` is predicted; the line the arm last ran is the one nearest to it whose target is where
  // the arm stands (motion lines only, so a line that does not move cannot be taken for it).
  if (known) {
    const std::size_t reach = 64;
    std::size_t best = from_ - 1;
    long best_gap = -1;
    for (std::size_t k = from_ - 1 >= reach ? from_ - 1 - reach : 0; k < n_ && k <= from_ - 1 + reach; ++k) {
      if (!program_.motion[k] || (program_.target[k] - here).norm() >= 0.05) continue;
      const long gap = std::labs(long(k) - long(from_ - 1));
      if (best_gap < 0 || gap < best_gap || (gap == best_gap && k > best)) best = k, best_gap = gap;
    }
    if (best_gap >= 0) from_ = best + 1;
  }
  next_ = from_;
  const Vec3 back = program_.target[from_ - 1];
  const std::string f = " F" + std::to_string(int(link_.profile.gcode.max_feedrate));
  link_.command("G1 " + xyz(here + Vec3(0, 0, lift)) + f, opt_.reply_timeout_s);
  link_.command("G1 " + xyz(back + Vec3(0, 0, lift)) + f, opt_.reply_timeout_s);
  link_.command("G1 " + xyz(back) + f, opt_.reply_timeout_s);
}

// The board never notices a lost step, but P2220 reads its joint encoders: once the drawing has run,
// the arm should stand on its last target.
void StreamSession::check_where_the_arm_stands() {
  std::size_t last = n_;
  while (last > 0 && !program_.motion[last - 1]) --last;
  if (last == 0) return;
  try {
    const auto here = link_.position(5.0);
    if (!here) return;
    result_.end_position = *here;
    result_.end_offset_mm = (*here - program_.target[last - 1]).norm();
  } catch (const std::runtime_error&) {
    // No answer: nothing known either way.
  }
}

StreamResult StreamSession::abort_and_home() {
  // Let what was sent finish (the answers come once the arm is idle), then pen up and home.
  link_.command(firmware::kPauseQueue, 5.0);
  while (in_flight()) {
    const auto line = link_.read_line(opt_.reply_timeout_s);
    if (!line) break;
    if (line->size() > 1 && (*line)[0] == '$') {
      auto it = index_of_.find(std::atoi(line->c_str() + 1));
      if (it != index_of_.end() && sent_[it->second]) {
        if (line->find(" ok") != std::string::npos) acked_[it->second] = true;
        sent_[it->second] = false;
      }
    }
  }
  link_.command(firmware::kResumeQueue, 5.0);
  const double lift = link_.profile.pen_lift_mm;
  const std::size_t last = first_unacked();
  const Vec3 at = last > 0 ? program_.target[last - 1] : link_.profile.home_mm;
  link_.command("G1 " + xyz(at + Vec3(0, 0, lift)) + " F100", opt_.reply_timeout_s);
  link_.command("G1 " + xyz(link_.profile.home_mm) + " F100", opt_.reply_timeout_s);
  result_.aborted = true;
  result_.next_line = first_unacked();
  return result_;
}

bool StreamSession::resend_from_refused_line() {
  // The arm is idle and every answer is in: resend from the refused line, unless a later one ran.
  for (std::size_t j = rewind_ + 1; j < n_; ++j) {
    if (acked_[j]) {
      result_.error = "line " + std::to_string(program_.ids[rewind_]) + " was refused and line " +
                      std::to_string(program_.ids[j]) + " after it had already run; the drawing has a gap at line " +
                      std::to_string(program_.ids[rewind_]);
      result_.next_line = rewind_;
      return false;
    }
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(opt_.busy_backoff_s));
  next_ = rewind_;
  rewind_ = n_;
  // The board starts again from rest: its clock restarts at the resent line.
  chain_base_ = next_;
  t0_ = Clock::now();
  return true;
}

void StreamSession::send_what_fits() {
  // Send while what the board has not yet taken fits its receive buffer and its queue.
  while (!paused_ && rewind_ == n_ && next_ < n_) {
    std::size_t bytes = program_.lines[next_].size() + 1, lines = 1;
    for (std::size_t k = next_; k-- > from_ && sent_[k] && !taken(k);) bytes += program_.lines[k].size() + 1, ++lines;
    if (next_ > from_ && (bytes > std::size_t(opt_.rx_bytes) || lines > std::size_t(opt_.window))) break;
    link_.port.write_line(program_.lines[next_]);
    predict(next_, board_time());
    sent_[next_++] = true;
  }
}

bool StreamSession::silent_too_long() {
  const std::size_t last_sent = next_ > from_ ? next_ - 1 : from_;
  const double due = (done_at_[std::min(last_sent, n_ - 1)] + margin_s_) * opt_.time_scale;
  const double quiet = std::chrono::duration<double>(Clock::now() - last_heard_).count();
  const double since_start = std::chrono::duration<double>(Clock::now() - t0_).count();
  if (!(in_flight() && !paused_ && quiet > opt_.reply_timeout_s && since_start > due + opt_.reply_timeout_s))
    return false;
  std::size_t waiting_for = 0;
  while (waiting_for < n_ && !sent_[waiting_for]) ++waiting_for;
  result_.error = "no reply from the arm for " + std::to_string(int(opt_.reply_timeout_s)) +
                  " s past the drawing's predicted end (waiting for line " +
                  std::to_string(program_.ids[std::min(waiting_for, n_ - 1)]) + ")";
  result_.next_line = first_unacked();
  return true;
}

bool StreamSession::take_reply(const std::string& text) {
  static const std::regex reply(R"(^\$(\d{1,9}) (ok|E\d+).*$)");
  std::smatch m;
  if (!std::regex_match(text, m, reply)) return true;  // events, echoes and noise
  const auto it = index_of_.find(std::stoi(m[1]));
  if (it == index_of_.end()) return true;
  const std::size_t i = it->second;
  if (!sent_[i]) return true;  // a reply to a line no longer in flight
  sent_[i] = false;
  const std::string code = m[2];
  if (code == firmware::kOk) {
    acked_[i] = true;
    return true;
  }
  if (firmware::worth_resending(code)) {
    if (++resends_[i] > opt_.max_resends) {
      result_.refusal = code;
      result_.error = "line " + std::to_string(program_.ids[i]) + " ('" + program_.lines[i] + "'): " + code + " " +
                      firmware::meaning(code) + ", " + std::to_string(resends_[i]) + " times";
      result_.next_line = first_unacked();
      return false;
    }
    rewind_ = std::min(rewind_, i);
    return true;
  }
  result_.refusal = code;
  result_.error = "line " + std::to_string(program_.ids[i]) + " ('" + program_.lines[i] + "'): " + code + " " +
                  firmware::meaning(code) + "; stopped";
  result_.next_line = std::min(first_unacked(), i);
  return false;
}

StreamResult StreamSession::run(bool lift_first) {
  try {
    drain_stale_replies();
    if (lift_first && from_ > 0) resume_over_last_line();
    chain_base_ = from_;
    last_heard_ = Clock::now();
    t0_ = Clock::now();
    report(true);
    while (true) {
      if (control_ && control_->abort) return abort_and_home();
      const bool want_pause = control_ && control_->pause;
      if (want_pause != paused_) {
        link_.command(want_pause ? firmware::kPauseQueue : firmware::kResumeQueue, 5.0);
        paused_ = want_pause;
      }
      if (rewind_ < n_ && !in_flight() && !resend_from_refused_line()) return result_;
      send_what_fits();
      report(false);
      if (next_ >= n_ && !in_flight() && rewind_ == n_) break;
      // Wake when the oldest line the board has not taken is due to be taken, so the next goes out in time.
      double wait_s = 0.01;
      std::size_t oldest = next_;
      for (std::size_t k = next_; k-- > from_ && sent_[k] && !taken(k);) oldest = k;
      if (oldest < next_)
        wait_s = std::clamp((taken_at_[oldest] + margin_s_ - board_time()) * opt_.time_scale, 0.001, 0.01);
      const auto line = link_.read_line(wait_s);
      if (!line) {
        if (silent_too_long()) return result_;
        continue;
      }
      last_heard_ = Clock::now();
      if (!take_reply(*line)) return result_;
    }
    result_.completed = true;
    result_.next_line = n_;
    report(true);
    check_where_the_arm_stands();
  } catch (const PortClosed& e) {
    result_.disconnected = true;
    // The answers never came (the arm was not idle): the model says how far it got.
    std::size_t k = first_unacked();
    while (k < next_ && k < n_ && sent_[k] && ran(k)) ++k;
    result_.next_line = k;
    result_.error = std::string(e.what()) + " after line " +
                    (k > 0 ? std::to_string(program_.ids[k - 1]) : std::string("(none)")) + " (predicted)";
  }
  return result_;
}

}  // namespace aisketch
