// The station's job store: the job life cycle and every refusal, the draw queue's order and places,
// a terminal resuming its own job, progress only from the drawing terminal, and all of it surviving
// a reopen of the database.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <random>
#include <thread>

#include "apps/station/job_store.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;

class JobStoreTest : public ::testing::Test {
 protected:
  fs::path dir = testing::temp_dir("jobstore");
  std::string db = (dir / "sub" / "jobs.db").string();
  void TearDown() override { fs::remove_all(dir); }

  static std::vector<Candidate> two_candidates() {
    return {{1, "fine", 30.5, 12, 200, "PNG1", "PRE1", "#1 G0 X200 Y0 Z60\n"},
            {2, "bold", 41.0, 20, 300, "PNG2", "PRE2", "#1 G0 X210 Y0 Z60\n"}};
  }
  std::string ready_job(JobStore& s, int choice = 0) {
    const std::string id = s.create_job("photo bytes", "arm");
    s.set_candidates(id, two_candidates(), false);
    if (choice) s.choose(id, choice);
    return id;
  }
};

TEST_F(JobStoreTest, AJobGoesFromUploadToDoneAndEachStepIsRefusedOutOfTurn) {
  JobStore s(db);
  const std::string id = s.create_job(std::string("\x89PNG\0\1", 6), "arm");
  EXPECT_EQ(id.size(), 32u);  // 128 bits
  EXPECT_EQ(s.photo(id), std::string("\x89PNG\0\1", 6)) << "binary photos are kept byte for byte";
  EXPECT_EQ(s.job(id).state, JobState::Synthesizing);
  EXPECT_THROW(s.choose(id, 1), JobConflict);
  EXPECT_THROW(s.request_draw(id), JobConflict);

  s.set_candidates(id, two_candidates(), false);
  JobRecord r = s.job(id);
  EXPECT_EQ(r.state, JobState::Ready);
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[1].style, "bold");
  EXPECT_TRUE(r.candidates[1].gcode.empty()) << "summaries carry no blobs";
  EXPECT_EQ(s.candidate_file(id, 2, "preview"), "PRE2");
  EXPECT_THROW(s.candidate_file(id, 3, "sketch"), JobNotFound);
  EXPECT_THROW(s.request_draw(id), JobConflict) << "no choice yet";
  EXPECT_THROW(s.choose(id, 3), std::invalid_argument);
  s.choose(id, 1);
  s.choose(id, 2);  // a choice may change until Draw
  s.request_draw(id);
  EXPECT_THROW(s.request_draw(id), JobConflict) << "a job cannot be started twice";
  EXPECT_THROW(s.choose(id, 1), JobConflict);
  EXPECT_EQ(s.job(id).queue_position, 1);

  const auto a = s.take_next("arm-1");
  ASSERT_TRUE(a);
  EXPECT_EQ(a->job, id);
  EXPECT_EQ(a->gcode, "#1 G0 X210 Y0 Z60\n") << "the chosen candidate's G-code";
  EXPECT_EQ(a->from_line, 0);
  EXPECT_FALSE(s.take_next("arm-2")) << "one job, one robot";
  EXPECT_THROW(s.report("arm-2", id, {}), JobConflict);
  EXPECT_FALSE(s.report("arm-1", id, {5, 10, 3.0, JobState::Drawing, ""}));
  EXPECT_FALSE(s.report("arm-1", id, {3, 10, 3.0, JobState::Drawing, ""}));
  EXPECT_EQ(s.job(id).lines_done, 5) << "acknowledged lines never go back";
  EXPECT_FALSE(s.report("arm-1", id, {10, 10, 0.0, JobState::Done, ""}));
  EXPECT_EQ(s.job(id).state, JobState::Done);
  EXPECT_THROW(s.cancel(id), JobConflict);
  EXPECT_THROW(s.request_draw(id), JobConflict);
  EXPECT_THROW(s.job("00000000000000000000000000000000"), JobNotFound);
}

TEST_F(JobStoreTest, TheQueueKeepsArrivalOrderOfDrawRequestsAndShowsPlaces) {
  JobStore s(db);
  std::vector<std::string> ids;
  for (int i = 0; i < 6; ++i) ids.push_back(ready_job(s, 1));
  // Draw is pressed in a shuffled order; that order, not the upload order, is the queue.
  std::vector<std::string> pressed = ids;
  std::shuffle(pressed.begin(), pressed.end(), std::mt19937(7));
  for (const auto& id : pressed) s.request_draw(id);
  for (std::size_t i = 0; i < pressed.size(); ++i) EXPECT_EQ(s.job(pressed[i]).queue_position, int(i) + 1);
  s.cancel(pressed[2]);
  EXPECT_EQ(s.job(pressed[2]).state, JobState::Cancelled);
  EXPECT_EQ(s.job(pressed[3]).queue_position, 3) << "places close up after a cancel";
  std::vector<std::string> taken;
  while (auto a = s.take_next("arm")) {
    taken.push_back(a->job);
    s.report("arm", a->job, {1, 1, 0, JobState::Done, ""});
  }
  std::vector<std::string> expected = pressed;
  expected.erase(expected.begin() + 2);
  EXPECT_EQ(taken, expected);
}

TEST_F(JobStoreTest, AReturningTerminalGetsItsOwnJobBackWhereItWasAcknowledged) {
  JobStore s(db);
  const std::string a = ready_job(s, 1), b = ready_job(s, 2);
  s.request_draw(a);
  s.request_draw(b);
  ASSERT_EQ(s.take_next("arm")->job, a);
  s.report("arm", a, {42, 200, 10, JobState::Drawing, ""});
  // The terminal vanished; when it asks again it resumes a, not the next queued job.
  const auto again = s.take_next("arm");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->job, a);
  EXPECT_TRUE(again->resumed);
  EXPECT_EQ(again->from_line, 42);
  // A cancel while it is away is settled when it returns.
  s.cancel(a);
  EXPECT_TRUE(s.job(a).cancel_requested);
  EXPECT_TRUE(s.report("arm", a, {43, 200, 10, JobState::Drawing, ""})) << "the report answers: abort";
  const auto next = s.take_next("arm");
  EXPECT_EQ(s.job(a).state, JobState::Cancelled);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->job, b);
}

TEST_F(JobStoreTest, EverythingSurvivesReopeningTheDatabase) {
  std::string id;
  {
    JobStore s(db);
    id = ready_job(s, 2);
    s.request_draw(id);
    s.take_next("arm");
    s.report("arm", id, {7, 300, 20, JobState::Drawing, ""});
    s.touch_terminal("arm");
  }
  JobStore s(db);
  const JobRecord r = s.job(id);
  EXPECT_EQ(r.state, JobState::Drawing);
  EXPECT_EQ(r.choice, 2);
  EXPECT_EQ(r.lines_done, 7);
  EXPECT_EQ(r.terminal, "arm");
  EXPECT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(s.photo(id), "photo bytes");
  EXPECT_TRUE(s.terminal_online("arm", 60));
  EXPECT_FALSE(s.terminal_online("other", 60));
  EXPECT_EQ(s.take_next("arm")->from_line, 7);
}

TEST_F(JobStoreTest, EachJobKeepsItsDrawingTimeChoiceAndAnOlderDatabaseGainsIt) {
  {
    JobStore s(db);
    EXPECT_EQ(s.job(s.create_job("p", "arm")).time_budget_s, -1.0) << "no choice: the station's";
    EXPECT_EQ(s.job(s.create_job("p", "arm", 45)).time_budget_s, 45.0);
    EXPECT_EQ(s.job(s.create_job("p", "arm", 0)).time_budget_s, 0.0) << "full detail";
    EXPECT_EQ(s.job(s.create_job("p", "arm", -7)).time_budget_s, -1.0);
  }
  // A database written before jobs had the column: its jobs read as the station's choice.
  const std::string old_db = (dir / "old.db").string();
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(old_db.c_str(), &raw), SQLITE_OK);
  const char* old_schema =
      "CREATE TABLE jobs(id TEXT PRIMARY KEY, seq INTEGER NOT NULL, created REAL NOT NULL, updated REAL NOT NULL, "
      "state TEXT NOT NULL, "
      "profile TEXT NOT NULL, photo BLOB NOT NULL, error TEXT NOT NULL DEFAULT '', universal INTEGER NOT NULL DEFAULT "
      "0, "
      "choice INTEGER NOT NULL DEFAULT 0, queued_seq INTEGER NOT NULL DEFAULT 0, terminal TEXT NOT NULL DEFAULT '', "
      "lines_done INTEGER NOT NULL DEFAULT 0, lines_total INTEGER NOT NULL DEFAULT 0, eta_s REAL NOT NULL DEFAULT 0, "
      "cancel_requested INTEGER NOT NULL DEFAULT 0);"
      "INSERT INTO jobs(id, seq, created, updated, state, profile, photo) VALUES('0123456789abcdef0123456789abcdef', "
      "1, 0, 0, 'synthesizing', 'arm', 'p');";
  ASSERT_EQ(sqlite3_exec(raw, old_schema, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(raw);
  JobStore s(old_db);
  EXPECT_EQ(s.job("0123456789abcdef0123456789abcdef").time_budget_s, -1.0);
  EXPECT_EQ(s.job(s.create_job("p", "arm", 60)).time_budget_s, 60.0);
}

TEST_F(JobStoreTest, WaitersWakeOnChangesAndABadFileIsNamed) {
  JobStore s(db);
  const uint64_t v = s.version();
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    s.create_job("x", "arm");
  });
  EXPECT_NE(s.wait_change(v, 10.0), v);
  t.join();
  EXPECT_EQ(s.wait_change(s.version(), 0.05), s.version()) << "times out without a change";

  const fs::path garbage = dir / "garbage.db";
  std::ofstream(garbage) << "this is not a database, just text that is long enough to have a header";
  try {
    JobStore bad(garbage.string());
    FAIL() << "a non-database file was opened";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.db"), std::string::npos) << e.what();
  }
}

}  // namespace
// The bytes of every file of the database (the main file and its write-ahead log).
static std::string database_bytes(const std::string& db) {
  std::string all;
  for (const std::string& f : {db, db + "-wal"}) all += testing::slurp(f);
  return all;
}

TEST_F(JobStoreTest, OldPhotosAndEndedJobsSketchesLeaveTheDatabaseFile) {
  JobStore s(db);
  const std::string marker = "PHOTO-" + std::string(200, 'q') + "-SECRET";
  const std::string ended = s.create_job(marker, "arm");
  s.set_candidates(ended, two_candidates(), false);
  const std::string waiting = ready_job(s);                  // ready, not ended: its sketches stay
  const std::string making = s.create_job("making", "arm");  // still synthesizing: its photo stays
  s.cancel(ended);
  EXPECT_NE(database_bytes(db).find(marker), std::string::npos) << "the photo is stored before the sweep";
  EXPECT_EQ(s.forget_old_photos(3600.0), 0u) << "nothing is an hour old";
  EXPECT_EQ(s.photo(ended), marker);
  EXPECT_EQ(s.forget_old_photos(0.0), 2u) << "the ended and the ready job's photos";
  EXPECT_EQ(s.photo(ended), "");
  EXPECT_EQ(s.photo(waiting), "");
  EXPECT_EQ(s.photo(making), "making");
  EXPECT_EQ(s.candidate_file(ended, 1, "sketch"), "");
  EXPECT_EQ(s.candidate_file(ended, 2, "preview"), "");
  EXPECT_EQ(s.candidate_file(ended, 1, "gcode"), "#1 G0 X200 Y0 Z60\n") << "the drawing itself is not personal";
  EXPECT_EQ(s.candidate_file(waiting, 1, "sketch"), "PNG1");
  EXPECT_EQ(database_bytes(db).find(marker), std::string::npos) << "vacuumed: the bytes are gone from the file";
  EXPECT_EQ(s.job(ended).state, JobState::Cancelled) << "the job's record stays";
}

}  // namespace aisketch
