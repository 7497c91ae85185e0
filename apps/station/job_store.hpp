// The drawing station's jobs in SQLite: the uploaded photo, its candidate portraits, the user's choice,
// the draw queue and the drawing's progress, so that all of it survives a server restart.
// Thread-safe; every change wakes the threads waiting in wait_change (the event streams).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/station/job_state.hpp"

struct sqlite3;

namespace aisketch {

// A request the job's state does not allow (HTTP 409) or a job that does not exist (404).
class JobConflict : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
class JobNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Candidate {
  int index = 0;  // 1-based
  std::string style;
  double seconds = 0.0;  // planned drawing time
  int strokes = 0, lines = 0;
  std::string sketch_png, preview_png, gcode;  // left empty in job() summaries
};

struct JobRecord {
  std::string id;
  JobState state = JobState::Synthesizing;
  std::string error, terminal, profile;
  double created = 0, updated = 0;
  int choice = 0;  // 1-based; 0: none yet
  bool universal = false, cancel_requested = false;
  int64_t lines_done = 0, lines_total = 0;
  double eta_s = 0;
  int queue_position = 0;     // 1 = next to be drawn; 0 when not queued
  double time_budget_s = -1;  // the user's choice in seconds on the arm; 0: full detail; -1: the station's
  std::vector<Candidate> candidates;
};

// What a robot terminal is given to draw: the chosen candidate's G-code from line `from_line` on.
struct Assignment {
  std::string job, profile, gcode;
  int64_t from_line = 0;
  bool resumed = false;
};

struct ProgressReport {
  int64_t lines_done = 0, lines_total = 0;
  double eta_s = 0;
  JobState status = JobState::Drawing;  // drawing, done, failed or cancelled
  std::string error;
};

class JobStore {
 public:
  // Opens or creates the database (and its folder); throws std::runtime_error naming the file.
  explicit JobStore(const std::string& path);
  ~JobStore();
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  // `time_budget_s`: the user's drawing-time choice (0: full detail, below 0: the station's default).
  std::string create_job(const std::string& photo_bytes, const std::string& profile, double time_budget_s = -1);
  JobRecord job(const std::string& id) const;  // throws JobNotFound
  std::string photo(const std::string& id) const;
  // A candidate's sketch or planned preview (PNG) or its G-code: which = "sketch", "preview" or
  // "gcode"; throws JobNotFound.
  std::string candidate_file(const std::string& id, int index, const std::string& which) const;
  std::vector<std::string> jobs_in_state(JobState state) const;  // oldest first

  void set_candidates(const std::string& id, const std::vector<Candidate>& candidates, bool universal);
  void fail(const std::string& id, const std::string& error);
  // Photo retention: deletes the photos of jobs created more than `older_than_s` ago (once their
  // candidates are made) and the sketches and previews of those that have ended, then vacuums so that
  // the bytes are gone from the database file. Returns the number of photos deleted.
  std::size_t forget_old_photos(double older_than_s);
  void choose(const std::string& id, int index);  // throws JobConflict / std::invalid_argument
  void request_draw(const std::string& id);       // queues it; a job is drawn once
  void cancel(const std::string& id);             // drawing jobs stop at the terminal's next report

  // The terminal's job: its own unfinished drawing first (resumed where it was acknowledged), else
  // the oldest queued one. Empty when there is nothing to draw.
  std::optional<Assignment> take_next(const std::string& terminal);
  // Accepted only from the terminal drawing the job; returns true when the terminal must abort.
  bool report(const std::string& terminal, const std::string& id, const ProgressReport& progress);
  void touch_terminal(const std::string& terminal);
  bool terminal_online(const std::string& terminal, double within_s) const;

  uint64_t version() const;
  // Waits until version() differs from `seen` or the timeout passes; returns the version.
  uint64_t wait_change(uint64_t seen, double timeout_s) const;

 private:
  void changed();  // call with mutex_ held
  sqlite3* db_ = nullptr;
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  uint64_t version_ = 0;
};

}  // namespace aisketch
