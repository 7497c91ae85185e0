#include "apps/station/job_store.hpp"

#include "apps/station/secrets.hpp"

#include <sqlite3.h>

#include <chrono>
#include <filesystem>

namespace aisketch {

namespace {

double now_s() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

// One prepared statement: bind by position (1-based), step, read columns.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &st_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("job store: ") + sqlite3_errmsg(db));
  }
  ~Statement() { sqlite3_finalize(st_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(st_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind_blob(int i, const std::string& v) {
    sqlite3_bind_blob(st_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, int64_t v) {
    sqlite3_bind_int64(st_, i, v);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(st_, i, v);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(st_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw std::runtime_error(std::string("job store: ") + sqlite3_errmsg(db_));
  }
  std::string text(int c) const {
    const auto* p = static_cast<const char*>(sqlite3_column_blob(st_, c));
    return p ? std::string(p, std::size_t(sqlite3_column_bytes(st_, c))) : std::string();
  }
  int64_t integer(int c) const { return sqlite3_column_int64(st_, c); }
  double real(int c) const { return sqlite3_column_double(st_, c); }

 private:
  sqlite3* db_;
  sqlite3_stmt* st_ = nullptr;
};

void exec(sqlite3* db, const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw std::runtime_error("job store: " + msg);
  }
}

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS jobs(
  id TEXT PRIMARY KEY, seq INTEGER NOT NULL, created REAL NOT NULL, updated REAL NOT NULL,
  state TEXT NOT NULL, profile TEXT NOT NULL, photo BLOB NOT NULL, error TEXT NOT NULL DEFAULT '',
  universal INTEGER NOT NULL DEFAULT 0, choice INTEGER NOT NULL DEFAULT 0, queued_seq INTEGER NOT NULL DEFAULT 0,
  terminal TEXT NOT NULL DEFAULT '', lines_done INTEGER NOT NULL DEFAULT 0, lines_total INTEGER NOT NULL DEFAULT 0,
  eta_s REAL NOT NULL DEFAULT 0, cancel_requested INTEGER NOT NULL DEFAULT 0, time_budget_s REAL NOT NULL DEFAULT -1);
CREATE TABLE IF NOT EXISTS candidates(
  job TEXT NOT NULL, idx INTEGER NOT NULL, style TEXT NOT NULL, seconds REAL NOT NULL, strokes INTEGER NOT NULL,
  lines INTEGER NOT NULL, sketch_png BLOB NOT NULL, preview_png BLOB NOT NULL, gcode TEXT NOT NULL, PRIMARY KEY(job, idx));
CREATE TABLE IF NOT EXISTS terminals(name TEXT PRIMARY KEY, last_seen REAL NOT NULL);
CREATE TABLE IF NOT EXISTS counters(name TEXT PRIMARY KEY, value INTEGER NOT NULL);
INSERT OR IGNORE INTO counters VALUES('seq', 0);
)sql";

// A database made before jobs had their own time budget gains the column (-1: the station's).
void add_missing_columns(sqlite3* db) {
  Statement s(db, "SELECT COUNT(*) FROM pragma_table_info('jobs') WHERE name = 'time_budget_s'");
  s.step();
  if (s.integer(0) == 0) exec(db, "ALTER TABLE jobs ADD COLUMN time_budget_s REAL NOT NULL DEFAULT -1");
}

int64_t next_seq(sqlite3* db) {
  exec(db, "UPDATE counters SET value = value + 1 WHERE name = 'seq'");
  Statement s(db, "SELECT value FROM counters WHERE name = 'seq'");
  s.step();
  return s.integer(0);
}

// 128 bits from the operating system's cryptographic generator: a job's id is all it takes to see
// its photo's sketches, so it must not be guessable.
std::string random_id() { return random_hex(16); }

}  // namespace

JobStore::JobStore(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);
  }
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX,
                      nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error("cannot open the job database '" + path + "': " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  try {
    exec(db_, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA secure_delete=ON;");
    exec(db_, kSchema);
    add_missing_columns(db_);
  } catch (const std::runtime_error& e) {
    sqlite3_close(db_);
    throw std::runtime_error("'" + path + "' is not a usable job database: " + e.what());
  }
}

JobStore::~JobStore() { sqlite3_close(db_); }

void JobStore::changed() {
  ++version_;
  cv_.notify_all();
}

uint64_t JobStore::version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

uint64_t JobStore::wait_change(uint64_t seen, double timeout_s) const {
  std::unique_lock lock(mutex_);
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return version_ != seen; });
  return version_;
}

std::string JobStore::create_job(const std::string& photo_bytes, const std::string& profile, double time_budget_s) {
  std::lock_guard lock(mutex_);
  const std::string id = random_id();
  const double t = now_s();
  Statement s(db_,
              "INSERT INTO jobs(id, seq, created, updated, state, profile, photo, time_budget_s) VALUES(?, ?, ?, ?, ?, "
              "?, ?, ?)");
  s.bind(1, id)
      .bind(2, next_seq(db_))
      .bind(3, t)
      .bind(4, t)
      .bind(5, to_string(JobState::Synthesizing))
      .bind(6, profile)
      .bind_blob(7, photo_bytes);
  s.bind(8, time_budget_s < 0 ? -1.0 : time_budget_s).step();
  changed();
  return id;
}

JobRecord JobStore::job(const std::string& id) const {
  std::lock_guard lock(mutex_);
  Statement s(db_,
              "SELECT id, state, error, terminal, profile, created, updated, choice, universal, cancel_requested, "
              "lines_done, lines_total, eta_s, "
              "queued_seq, time_budget_s FROM jobs WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) throw JobNotFound("no job '" + id + "'");
  JobRecord r;
  r.id = s.text(0);
  r.state = parse_job_state(s.text(1));
  r.error = s.text(2);
  r.terminal = s.text(3);
  r.profile = s.text(4);
  r.created = s.real(5);
  r.updated = s.real(6);
  r.choice = int(s.integer(7));
  r.universal = s.integer(8) != 0;
  r.cancel_requested = s.integer(9) != 0;
  r.lines_done = s.integer(10);
  r.lines_total = s.integer(11);
  r.eta_s = s.real(12);
  r.time_budget_s = s.real(14);
  if (r.state == JobState::Queued) {
    Statement q(db_, "SELECT COUNT(*) FROM jobs WHERE state = 'queued' AND queued_seq <= ?");
    q.bind(1, s.integer(13)).step();
    r.queue_position = int(q.integer(0));
  }
  Statement c(db_, "SELECT idx, style, seconds, strokes, lines FROM candidates WHERE job = ? ORDER BY idx");
  c.bind(1, id);
  while (c.step())
    r.candidates.push_back({int(c.integer(0)), c.text(1), c.real(2), int(c.integer(3)), int(c.integer(4)), {}, {}, {}});
  return r;
}

std::string JobStore::photo(const std::string& id) const {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT photo FROM jobs WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) throw JobNotFound("no job '" + id + "'");
  return s.text(0);
}

std::string JobStore::candidate_file(const std::string& id, int index, const std::string& which) const {
  const char* sql = which == "sketch"    ? "SELECT sketch_png FROM candidates WHERE job = ? AND idx = ?"
                    : which == "preview" ? "SELECT preview_png FROM candidates WHERE job = ? AND idx = ?"
                    : which == "gcode"   ? "SELECT gcode FROM candidates WHERE job = ? AND idx = ?"
                                         : nullptr;
  if (!sql) throw std::invalid_argument("a candidate has a sketch, a preview and G-code, not '" + which + "'");
  std::lock_guard lock(mutex_);
  Statement s(db_, sql);
  s.bind(1, id).bind(2, int64_t(index));
  if (!s.step()) throw JobNotFound("job '" + id + "' has no candidate " + std::to_string(index));
  return s.text(0);
}

std::vector<std::string> JobStore::jobs_in_state(JobState state) const {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT id FROM jobs WHERE state = ? ORDER BY seq");
  s.bind(1, to_string(state));
  std::vector<std::string> ids;
  while (s.step()) ids.push_back(s.text(0));
  return ids;
}

void JobStore::set_candidates(const std::string& id, const std::vector<Candidate>& candidates, bool universal) {
  std::lock_guard lock(mutex_);
  exec(db_, "BEGIN");
  try {
    Statement d(db_, "DELETE FROM candidates WHERE job = ?");
    d.bind(1, id).step();
    for (const Candidate& c : candidates) {
      Statement s(db_, "INSERT INTO candidates VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?)");
      s.bind(1, id)
          .bind(2, int64_t(c.index))
          .bind(3, c.style)
          .bind(4, c.seconds)
          .bind(5, int64_t(c.strokes))
          .bind(6, int64_t(c.lines));
      s.bind_blob(7, c.sketch_png).bind_blob(8, c.preview_png).bind(9, c.gcode).step();
    }
    Statement u(db_,
                "UPDATE jobs SET state = 'ready', universal = ?, updated = ? WHERE id = ? AND state = 'synthesizing'");
    u.bind(1, int64_t(universal)).bind(2, now_s()).bind(3, id).step();
    exec(db_, "COMMIT");
  } catch (...) {
    exec(db_, "ROLLBACK");
    throw;
  }
  changed();
}

std::size_t JobStore::forget_old_photos(double older_than_s) {
  std::lock_guard lock(mutex_);
  const double cut = now_s() - older_than_s;
  Statement photos(db_,
                   "UPDATE jobs SET photo = x'' WHERE created < ? AND length(photo) > 0 AND state != 'synthesizing'");
  photos.bind(1, cut).step();
  const auto forgotten = std::size_t(sqlite3_changes(db_));
  Statement sketches(db_,
                     "UPDATE candidates SET sketch_png = x'', preview_png = x'' WHERE length(sketch_png) + "
                     "length(preview_png) > 0 AND job IN "
                     "(SELECT id FROM jobs WHERE created < ? AND state IN ('done', 'failed', 'cancelled'))");
  sketches.bind(1, cut).step();
  const auto pictures = std::size_t(sqlite3_changes(db_));
  if (forgotten + pictures > 0) {
    // secure_delete zeroes the freed pages; VACUUM rebuilds the file without them, and the checkpoint
    // empties the write-ahead log, so that the bytes are gone from disk and not merely unlinked.
    exec(db_, "VACUUM; PRAGMA wal_checkpoint(TRUNCATE);");
    changed();
  }
  return forgotten;
}

void JobStore::fail(const std::string& id, const std::string& error) {
  std::lock_guard lock(mutex_);
  Statement s(db_, "UPDATE jobs SET state = 'failed', error = ?, updated = ? WHERE id = ?");
  s.bind(1, error).bind(2, now_s()).bind(3, id).step();
  changed();
}

namespace {

JobState state_of(sqlite3* db, const std::string& id) {
  Statement s(db, "SELECT state FROM jobs WHERE id = ?");
  s.bind(1, id);
  if (!s.step()) throw JobNotFound("no job '" + id + "'");
  return parse_job_state(s.text(0));
}

}  // namespace

void JobStore::choose(const std::string& id, int index) {
  std::lock_guard lock(mutex_);
  const JobState state = state_of(db_, id);
  if (state != JobState::Ready)
    throw JobConflict("job is " + to_string(state) + "; a portrait can be chosen only while the job is ready");
  Statement c(db_, "SELECT COUNT(*) FROM candidates WHERE job = ? AND idx = ?");
  c.bind(1, id).bind(2, int64_t(index)).step();
  if (c.integer(0) == 0) throw std::invalid_argument("candidate " + std::to_string(index) + " does not exist");
  Statement s(db_, "UPDATE jobs SET choice = ?, updated = ? WHERE id = ?");
  s.bind(1, int64_t(index)).bind(2, now_s()).bind(3, id).step();
  changed();
}

void JobStore::request_draw(const std::string& id) {
  std::lock_guard lock(mutex_);
  const JobState state = state_of(db_, id);
  if (state != JobState::Ready) {
    throw JobConflict(state == JobState::Synthesizing
                          ? "the candidates are not ready yet"
                          : "job is already " + to_string(state) + "; it cannot be started again");
  }
  Statement c(db_, "SELECT choice FROM jobs WHERE id = ?");
  c.bind(1, id).step();
  if (c.integer(0) == 0) throw JobConflict("choose a portrait first (POST /api/jobs/" + id + "/choice)");
  Statement s(db_, "UPDATE jobs SET state = 'queued', queued_seq = ?, updated = ? WHERE id = ?");
  s.bind(1, next_seq(db_)).bind(2, now_s()).bind(3, id).step();
  changed();
}

void JobStore::cancel(const std::string& id) {
  std::lock_guard lock(mutex_);
  const JobState state = state_of(db_, id);
  if (is_final(state)) throw JobConflict("job is already " + to_string(state));
  if (state == JobState::Drawing) {
    Statement s(db_, "UPDATE jobs SET cancel_requested = 1, updated = ? WHERE id = ?");
    s.bind(1, now_s()).bind(2, id).step();
  } else {
    Statement s(db_, "UPDATE jobs SET state = 'cancelled', updated = ? WHERE id = ?");
    s.bind(1, now_s()).bind(2, id).step();
  }
  changed();
}

void JobStore::touch_terminal(const std::string& terminal) {
  std::lock_guard lock(mutex_);
  Statement s(db_, "INSERT INTO terminals VALUES(?, ?) ON CONFLICT(name) DO UPDATE SET last_seen = excluded.last_seen");
  s.bind(1, terminal).bind(2, now_s()).step();
}

bool JobStore::terminal_online(const std::string& terminal, double within_s) const {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT last_seen FROM terminals WHERE name = ?");
  s.bind(1, terminal);
  return s.step() && now_s() - s.real(0) <= within_s;
}

std::optional<Assignment> JobStore::take_next(const std::string& terminal) {
  std::lock_guard lock(mutex_);
  // A job this terminal was drawing when it dropped off: resume it, or settle a cancel asked meanwhile.
  {
    Statement own(
        db_,
        "SELECT id, cancel_requested FROM jobs WHERE state = 'drawing' AND terminal = ? ORDER BY queued_seq LIMIT 1");
    own.bind(1, terminal);
    if (own.step()) {
      const std::string id = own.text(0);
      if (own.integer(1) != 0) {
        Statement s(db_, "UPDATE jobs SET state = 'cancelled', updated = ? WHERE id = ?");
        s.bind(1, now_s()).bind(2, id).step();
        changed();
      } else {
        Statement g(db_,
                    "SELECT j.profile, c.gcode, j.lines_done FROM jobs j JOIN candidates c ON c.job = j.id AND c.idx = "
                    "j.choice WHERE j.id = ?");
        g.bind(1, id).step();
        return Assignment{id, g.text(0), g.text(1), g.integer(2), true};
      }
    }
  }
  Statement q(db_,
              "SELECT j.id, j.profile, c.gcode FROM jobs j JOIN candidates c ON c.job = j.id AND c.idx = j.choice "
              "WHERE j.state = 'queued' ORDER BY j.queued_seq LIMIT 1");
  if (!q.step()) return std::nullopt;
  Assignment a{q.text(0), q.text(1), q.text(2), 0, false};
  Statement s(db_, "UPDATE jobs SET state = 'drawing', terminal = ?, lines_done = 0, updated = ? WHERE id = ?");
  s.bind(1, terminal).bind(2, now_s()).bind(3, a.job).step();
  changed();
  return a;
}

bool JobStore::report(const std::string& terminal, const std::string& id, const ProgressReport& p) {
  std::lock_guard lock(mutex_);
  Statement j(db_, "SELECT state, terminal, cancel_requested, lines_done FROM jobs WHERE id = ?");
  j.bind(1, id);
  if (!j.step()) throw JobNotFound("no job '" + id + "'");
  if (parse_job_state(j.text(0)) != JobState::Drawing) return true;  // cancelled or finished meanwhile: stop
  if (j.text(1) != terminal)
    throw JobConflict("job '" + id + "' is drawn by terminal '" + j.text(1) + "', not '" + terminal + "'");
  const bool cancel = j.integer(2) != 0;
  if (p.status != JobState::Drawing && !is_final(p.status))
    throw std::invalid_argument("status must be drawing, done, failed or cancelled");
  const int64_t done_lines = std::max(j.integer(3), p.lines_done);  // acknowledged lines never go back
  Statement s(
      db_,
      "UPDATE jobs SET state = ?, lines_done = ?, lines_total = ?, eta_s = ?, error = ?, updated = ? WHERE id = ?");
  s.bind(1, to_string(p.status))
      .bind(2, done_lines)
      .bind(3, p.lines_total)
      .bind(4, p.eta_s)
      .bind(5, p.error)
      .bind(6, now_s())
      .bind(7, id)
      .step();
  changed();
  return cancel;
}

}  // namespace aisketch
