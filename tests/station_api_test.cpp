// The drawing station over HTTP: every /api endpoint and its refusals, a whole job drawn on the
// emulator through a robot terminal with live events, queue order, cancel while drawing, a server
// restart mid-drawing, and a terminal that drops off and resumes with nothing drawn twice or skipped;
// and the security model: terminal tokens, secrets, photo retention on the file's bytes, the job
// rate, socket timeouts and the page's headers.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <iterator>

#include <atomic>
#include <fstream>
#include <mutex>
#include <set>

#include <opencv2/core.hpp>

#include "apps/station/robot_terminal.hpp"
#include "apps/station/secrets.hpp"
#include "core/input_error.hpp"
#include "tests/support/drawn_segments.hpp"
#include "tests/support/image_bytes.hpp"
#include "tests/support/station_fixture.hpp"

namespace aisketch {
namespace {

using nlohmann::json;
using Station = testing::StationFixture;

bool is_png(const std::string& b) { return b.size() > 8 && b.compare(0, 4, "\x89PNG") == 0; }

// A robot terminal on its own emulator, run on a thread; records the jobs it started, in order.
struct TerminalRun {
  std::unique_ptr<RobotTerminal> terminal;
  std::atomic<bool> stop{false};
  std::thread thread;
  std::mutex m;
  std::vector<std::string> started;
  std::function<void(const TerminalEvent&)> extra;

  TerminalRun(const std::string& server, double speed, int max_jobs, const std::string& name = "arm-1",
              std::function<void(const TerminalEvent&)> on_event = {})
      : extra(std::move(on_event)) {
    TerminalOptions o;
    o.server = server;
    o.name = name;
    o.profile = testing::default_profile();
    o.emulator_speed = speed;
    o.poll_s = 0.1;
    o.report_period_s = 0.05;
    o.max_jobs = max_jobs;
    o.token = testing::kTerminalToken;
    terminal = std::make_unique<RobotTerminal>(o, [this](const TerminalEvent& e) {
      if (e.what == "start" || e.what == "resume") {
        std::lock_guard lock(m);
        started.push_back(e.job);
      }
      if (extra) extra(e);
    });
    thread = std::thread([this] { terminal->run(stop); });
  }
  ~TerminalRun() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  void join() { thread.join(); }
};

TEST_F(Station, AnUploadGetsCandidatesWithDrawingTimesImagesAndGcode) {
  start_server();
  const auto r = upload(testing::demo_face_bytes());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json created = body(r);
  const std::string id = created["id"];
  EXPECT_EQ(created["state"], "synthesizing");
  EXPECT_EQ(r->get_header_value("Location"), "/api/jobs/" + id);
  const json j = wait_state(id, "ready");
  EXPECT_EQ(j["path"], "face");
  ASSERT_EQ(j["candidates"].size(), 2u);
  std::set<std::string> styles;
  for (const auto& c : j["candidates"]) {
    styles.insert(c["style"].get<std::string>());
    EXPECT_GT(c["seconds"].get<double>(), 1.0);
    EXPECT_GT(c["lines"].get<int>(), 10);
    EXPECT_GT(c["strokes"].get<int>(), 0);
    const auto sketch = client().Get(c["sketch"].get<std::string>().c_str());
    const auto preview = client().Get(c["preview"].get<std::string>().c_str());
    const auto gcode = client().Get(c["gcode"].get<std::string>().c_str());
    ASSERT_TRUE(sketch && preview && gcode);
    EXPECT_TRUE(is_png(sketch->body));
    EXPECT_TRUE(is_png(preview->body));
    EXPECT_EQ(sketch->get_header_value("Content-Type"), "image/png");
    EXPECT_EQ(GcodeProgram::parse(gcode->body, load_robot_profile(testing::default_profile())).lines.size(),
              c["lines"].get<std::size_t>());
  }
  EXPECT_EQ(styles.size(), 2u) << "one style per candidate";
  EXPECT_EQ(client().Get(("/api/jobs/" + id + "/candidates/3/sketch.png").c_str())->status, 404);

  const auto page = client().Get("/");
  ASSERT_TRUE(page);
  EXPECT_NE(page->body.find("AiSketch"), std::string::npos);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  EXPECT_EQ(client().Get("/app.js")->status, 200);
  EXPECT_EQ(client().Get("/style.css")->status, 200);
  const auto health = body(client().Get("/api/health"));
  EXPECT_EQ(health["ok"], true);
}

TEST_F(Station, WithATimeBudgetEveryPortraitOfferedFitsIt) {
  configure = [](StationOptions& o) { o.candidates.plan.time_budget_s = 30; };
  start_server();
  const auto r = upload(testing::demo_face_bytes());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json j = wait_state(body(r)["id"], "ready");
  ASSERT_GE(j["candidates"].size(), 1u);
  for (const auto& c : j["candidates"]) {
    EXPECT_LE(c["seconds"].get<double>(), 30.0) << c;  // the time on the arm, by the firmware model
    EXPECT_GT(c["strokes"].get<int>(), 0);
  }
}

// The page's drawing-time choice travels with the upload: each job is planned to its own budget, and a
// choice outside what the station accepts is refused before anything is stored.
TEST_F(Station, EachUploadCarriesItsOwnDrawingTimeChoice) {
  configure = [](StationOptions& o) { o.max_jobs_per_minute = 100; };  // eleven uploads from one address
  start_server();
  const json health = body(client().Get("/api/health"));
  EXPECT_EQ(health["time_budget_s"], 0.0) << "full detail unless serve --time-budget says otherwise";
  EXPECT_EQ(health["time_budget_choices"], json::array({45.0, 60.0, 90.0}));
  auto upload_with = [&](const std::string& budget) {
    return client().Post("/api/jobs",
                         httplib::MultipartFormDataItems{{"photo", testing::demo_face_bytes(), "me.jpg", "image/jpeg"},
                                                         {"time_budget", budget, "", ""}});
  };
  const auto short_one = upload_with("20");
  ASSERT_TRUE(short_one);
  ASSERT_EQ(short_one->status, 201) << short_one->body;
  EXPECT_EQ(body(short_one)["time_budget_s"], 20.0);
  const auto full = upload_with("full");
  ASSERT_TRUE(full);
  ASSERT_EQ(full->status, 201) << full->body;
  EXPECT_EQ(body(full)["time_budget_s"], 0.0);
  const json a = wait_state(body(short_one)["id"], "ready");
  const json b = wait_state(body(full)["id"], "ready");
  ASSERT_GE(a["candidates"].size(), 1u);
  for (const auto& c : a["candidates"]) EXPECT_LE(c["seconds"].get<double>(), 20.0) << c;
  double longest = 0;
  for (const auto& c : b["candidates"]) longest = std::max(longest, c["seconds"].get<double>());
  EXPECT_GT(longest, 20.0) << "full detail of the demo face takes longer than 20 s";
  for (const std::string bad : {"", "abc", "3", "-5", "1e9", "nan", "inf", "45s", "99999999999999999"}) {
    const auto r = upload_with(bad);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << "'" << bad << "': " << r->body;
    EXPECT_NE(body(r)["error"].get<std::string>().find("time_budget"), std::string::npos) << r->body;
  }
}

TEST_F(Station, BadRequestsAreRefusedWithAStatusAndAMessage) {
  start_server();
  auto expect_error = [&](const httplib::Result& r, int status, const std::string& says) {
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, status) << r->body;
    const json j = body(r);
    ASSERT_TRUE(j.is_object() && j.contains("error")) << r->body;
    EXPECT_NE(j["error"].get<std::string>().find(says), std::string::npos) << j["error"];
  };
  expect_error(post("/api/jobs", {{"photo", "x"}}), 400, "multipart");
  expect_error(upload(testing::demo_face_bytes(), "file"), 400, "'photo'");
  expect_error(upload(""), 400, "empty");
  expect_error(upload("just some text, not a picture at all"), 415, "not an image");
  expect_error(upload(std::string(21u << 20, 'x')), 413, "20 MB");
  expect_error(upload(testing::encode(cv::Mat(8, 8, CV_8UC3, cv::Scalar::all(128)), ".png")), 422, "at least");
  expect_error(client().Get("/api/jobs/0123456789abcdef0123456789abcdef"), 404, "no job");
  expect_error(client().Get("/api/jobs/..%2F..%2Fetc"), 404, "no such");
  expect_error(client().Get("/nothing/here"), 404, "no such");

  // A job still synthesizing (made in the store, so no worker picks it up).
  const std::string waiting = server->store().create_job(testing::demo_face_bytes(), "uArm Swift Pro (firmware 4.x)");
  expect_error(post("/api/jobs/" + waiting + "/choice", {{"candidate", 1}}), 409, "ready");
  expect_error(post("/api/jobs/" + waiting + "/draw"), 409, "not ready");

  const std::string id = ready_job();
  expect_error(client().Post(("/api/jobs/" + id + "/choice").c_str(), "{not json", "application/json"), 400,
               "candidate");
  expect_error(post("/api/jobs/" + id + "/choice", {{"candidate", 9}}), 400, "does not exist");
  expect_error(post("/api/jobs/" + id + "/draw"), 409, "choose");
  ASSERT_EQ(post("/api/jobs/" + id + "/choice", {{"candidate", 2}})->status, 200);
  const auto drawn = post("/api/jobs/" + id + "/draw");
  ASSERT_EQ(drawn->status, 202);
  EXPECT_EQ(body(drawn)["queue_position"], 1);
  expect_error(post("/api/jobs/" + id + "/draw"), 409, "cannot be started again");
  expect_error(post("/api/jobs/" + id + "/choice", {{"candidate", 1}}), 409, "queued");

  // Terminal endpoints.
  const auto reg = terminal_post("/api/terminals/arm-1");
  ASSERT_EQ(reg->status, 200);
  EXPECT_EQ(body(reg)["robot"], "uArm Swift Pro (firmware 4.x)");
  expect_error(client().Post("/api/terminals/arm 1/next", {{"Authorization", "Bearer " + testing::kTerminalToken}}, "",
                             "application/json"),
               404, "no such");
  const auto next = terminal_post("/api/terminals/arm-1/next");
  ASSERT_EQ(next->status, 200);
  EXPECT_EQ(body(next)["job"], id);
  EXPECT_EQ(terminal_post("/api/terminals/arm-2/next")->status, 204) << "nothing else to draw";
  expect_error(terminal_post("/api/terminals/arm-2/progress", {{"job", id}, {"lines_done", 1}, {"lines_total", 10}}),
               409, "arm-1");
  expect_error(terminal_post("/api/terminals/arm-1/progress", {{"lines_done", 1}}), 400, "job");
  expect_error(terminal_post("/api/terminals/arm-1/progress", {{"job", id}, {"lines_done", 11}, {"lines_total", 10}}),
               400, "lines_done");
  expect_error(terminal_post("/api/terminals/arm-1/progress",
                             {{"job", id}, {"lines_done", 1}, {"lines_total", 10}, {"status", "exploded"}}),
               400, "status");

  const auto cancelled = post("/api/jobs/" + id + "/cancel");
  ASSERT_EQ(cancelled->status, 200);
  EXPECT_EQ(body(cancelled)["cancel_requested"], true);
  EXPECT_EQ(body(terminal_post("/api/terminals/arm-1/progress",
                               {{"job", id}, {"lines_done", 2}, {"lines_total", 10}}))["cancel"],
            true);
  ASSERT_EQ(terminal_post("/api/terminals/arm-1/progress",
                          {{"job", id}, {"lines_done", 2}, {"lines_total", 10}, {"status", "cancelled"}})
                ->status,
            200);
  expect_error(post("/api/jobs/" + id + "/cancel"), 409, "already cancelled");

  // The client's file name is never used as a path: only the database is written.
  ASSERT_EQ(upload(testing::demo_face_bytes(), "photo", "../../escaped.jpg")->status, 201);
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().rfind("jobs.db", 0), 0u) << e.path();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.parent_path() / "escaped.jpg"));
}

TEST_F(Station, AChosenPortraitIsDrawnOnTheEmulatorWithLiveEventsAndExactlyAsPlanned) {
  start_server();
  const std::string id = ready_job(1);
  std::vector<json> seen;
  std::thread listener([&] {
    std::string buffer;
    client().Get(("/api/jobs/" + id + "/events").c_str(), [&](const char* data, std::size_t n) {
      buffer.append(data, n);
      for (auto end = buffer.find("\n\n"); end != std::string::npos; end = buffer.find("\n\n")) {
        const std::string event = buffer.substr(0, end);
        buffer.erase(0, end + 2);
        const auto at = event.find("data: ");
        if (at != std::string::npos) seen.push_back(json::parse(event.substr(at + 6)));
      }
      return true;
    });
  });
  ASSERT_EQ(post("/api/jobs/" + id + "/draw")->status, 202);
  TerminalRun t(url(), 100.0, 1);
  t.join();
  listener.join();  // the stream ends with the job
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back()["state"], "done");
  EXPECT_EQ(seen.back()["progress"]["percent"], 100.0);
  bool saw_drawing = false;
  double last_percent = 0;
  for (const auto& e : seen) {
    if (e["state"] != "drawing") continue;
    saw_drawing = true;
    EXPECT_GE(e["progress"]["percent"].get<double>(), last_percent) << "progress only goes forward";
    last_percent = e["progress"]["percent"];
  }
  EXPECT_TRUE(saw_drawing);

  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const GcodeProgram program = GcodeProgram::parse(server->store().candidate_file(id, 1, "gcode"), profile);
  EXPECT_EQ(testing::pen_down(testing::executed_moves(*t.terminal->emulator()), profile.paper.z_mm),
            testing::pen_down(testing::planned_moves(program, profile), profile.paper.z_mm));
}

TEST_F(Station, JobsAreDrawnInTheOrderDrawWasPressedAndACancelStopsTheArm) {
  start_server();
  const std::string a = ready_job(1), b = ready_job(2);
  ASSERT_EQ(post("/api/jobs/" + b + "/draw")->status, 202);
  ASSERT_EQ(post("/api/jobs/" + a + "/draw")->status, 202);
  EXPECT_EQ(job(b)["queue_position"], 1);
  EXPECT_EQ(job(a)["queue_position"], 2);
  std::atomic<bool> cancel_sent{false};
  TerminalRun t(url(), 20.0, 2, "arm-1", [&](const TerminalEvent& e) {
    if (e.job == b && e.what == "progress" && e.progress.lines_done > e.progress.lines_total / 4 &&
        !cancel_sent.exchange(true)) {
      std::thread([this, b] { post("/api/jobs/" + b + "/cancel"); }).detach();
    }
  });
  t.join();
  EXPECT_EQ(t.started, (std::vector<std::string>{b, a}));
  const json jb = job(b), ja = job(a);
  EXPECT_EQ(jb["state"], "cancelled");
  EXPECT_LT(jb["progress"]["lines_done"].get<int>(), jb["progress"]["lines_total"].get<int>());
  EXPECT_EQ(ja["state"], "done") << ja.dump() << " lost " << t.terminal->emulator()->stats().bytes_lost << " busy "
                                 << t.terminal->emulator()->stats().busy_replies;
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  EXPECT_LT((t.terminal->emulator()->position() - profile.home_mm).norm(), 0.01) << "the arm ends at home";
}

TEST_F(Station, AServerRestartLosesNothingAndTheDrawingGoesOn) {
  start_server();
  const std::string id = ready_job(1);
  ASSERT_EQ(post("/api/jobs/" + id + "/draw")->status, 202);
  std::atomic<bool> restarted{false};
  TerminalRun t(url(), 5.0, 1);
  wait_for(id, [](const json& j) { return j["state"] == "drawing" && j["progress"]["percent"].get<double>() > 10; });
  const int at_port = port;
  stop_server();
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // the terminal keeps drawing meanwhile
  {
    // A photo left synthesizing by the old server is picked up by the new one.
    JobStore store(db);
    store.create_job(testing::demo_face_bytes(), "uArm Swift Pro (firmware 4.x)");
  }
  start_server(at_port);
  t.join();
  const json j = job(id);
  EXPECT_EQ(j["state"], "done") << j.dump() << " lost " << t.terminal->emulator()->stats().bytes_lost << " busy "
                                << t.terminal->emulator()->stats().busy_replies;
  EXPECT_EQ(j["choice"], 1);
  EXPECT_EQ(j["candidates"].size(), 2u);
  const auto waiting = server->store().jobs_in_state(JobState::Synthesizing);
  for (const auto& w : waiting) wait_state(w, "ready");
  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const GcodeProgram program = GcodeProgram::parse(server->store().candidate_file(id, 1, "gcode"), profile);
  EXPECT_EQ(testing::pen_down(testing::executed_moves(*t.terminal->emulator()), profile.paper.z_mm),
            testing::pen_down(testing::planned_moves(program, profile), profile.paper.z_mm));
}

TEST_F(Station, ATerminalThatDropsOffMidJobResumesItWithNothingDrawnTwiceOrSkipped) {
  start_server();
  const std::string id = ready_job(2);
  ASSERT_EQ(post("/api/jobs/" + id + "/draw")->status, 202);
  std::unique_ptr<TerminalRun> first;
  first = std::make_unique<TerminalRun>(url(), 20.0, 1, "arm-7", [&](const TerminalEvent& e) {
    if (e.what == "progress" && e.progress.lines_done > e.progress.lines_total * 2 / 5) first->stop = true;
  });
  first->join();
  const json mid = job(id);
  EXPECT_EQ(mid["state"], "drawing") << "left for its terminal to resume";
  EXPECT_GT(mid["progress"]["lines_done"].get<int>(), 0);

  TerminalRun second(url(), 40.0, 1, "arm-7");
  second.join();
  EXPECT_EQ(second.started, std::vector<std::string>{id});
  EXPECT_EQ(job(id)["state"], "done");

  const RobotProfile profile = load_robot_profile(testing::default_profile());
  const GcodeProgram program = GcodeProgram::parse(server->store().candidate_file(id, 2, "gcode"), profile);
  auto drawn = testing::pen_down(testing::executed_moves(*first->terminal->emulator()), profile.paper.z_mm);
  const auto after = testing::pen_down(testing::executed_moves(*second.terminal->emulator()), profile.paper.z_mm);
  EXPECT_FALSE(drawn.empty());
  EXPECT_FALSE(after.empty());
  drawn.insert(after.begin(), after.end());
  const auto planned = testing::pen_down(testing::planned_moves(program, profile), profile.paper.z_mm);
  std::vector<testing::Segment> extra, missing;
  std::set_difference(drawn.begin(), drawn.end(), planned.begin(), planned.end(), std::back_inserter(extra));
  std::set_difference(planned.begin(), planned.end(), drawn.begin(), drawn.end(), std::back_inserter(missing));
  EXPECT_TRUE(extra.empty() && missing.empty())
      << extra.size() << " segments drawn twice or not planned, " << missing.size() << " planned and not drawn, of "
      << planned.size() << " (first run "
      << testing::pen_down(testing::executed_moves(*first->terminal->emulator()), profile.paper.z_mm).size()
      << ", second " << after.size() << ")";
}

TEST_F(Station, ATerminalRefusesABadNameAMissingArmAndAnotherRobot) {
  TerminalOptions o;
  o.name = "no spaces please";
  EXPECT_THROW(RobotTerminal(o, {}), InputError);
  o.name = "arm";
  o.server = "ftp://nowhere";
  EXPECT_THROW(RobotTerminal(o, {}), InputError);
  o.server = "http://127.0.0.1:9";
  o.port = "/dev/ttyACM-does-not-exist";
  o.profile = testing::default_profile();
  RobotTerminal t(o, {});
  std::atomic<bool> stop{false};
  try {
    t.run(stop);
    FAIL() << "ran without an arm";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ttyACM-does-not-exist"), std::string::npos) << e.what();
  }
  // A terminal for another arm than the server plans for is refused at registration.
  start_server();
  o.server = url();
  o.port = "emulator";
  json other = json::parse(testing::slurp(testing::default_profile()));
  other["name"] = "another Swift Pro";
  std::ofstream(dir / "other.json") << other.dump();
  o.profile = (dir / "other.json").string();
  o.token = testing::kTerminalToken;
  RobotTerminal metal(o, {});
  try {
    metal.run(stop);
    FAIL() << "a Metal terminal registered with a Swift Pro server";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plans for"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aisketch

namespace aisketch {
namespace {

TEST_F(Station, OneServerPerDatabaseAndPortAndBadSettingsAreNamed) {
  start_server();
  StationOptions o;
  o.db = db;
  o.web_dir = std::string(AISKETCH_TEST_SOURCE_DIR) + "/web";
  o.candidates.plan.robot = testing::default_profile();
  try {
    StationServer second(o);
    FAIL() << "a second server opened the same database";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("another station server"), std::string::npos) << e.what();
  }
  o.db = (dir / "other.db").string();
  o.port = port;
  StationServer other(o);
  EXPECT_THROW(other.bind(), InputError) << "the port is taken";
  o.db = (dir / "third.db").string();
  o.web_dir = (dir / "no-web").string();
  EXPECT_THROW(StationServer bad(o), InputError);
}

TEST_F(Station, EveryTerminalEndpointRefusesAMissingOrWrongToken) {
  start_server();
  const std::string id = ready_job(1);
  ASSERT_EQ(post("/api/jobs/" + id + "/draw")->status, 202);
  const std::vector<std::string> paths = {"/api/terminals/arm-1", "/api/terminals/arm-1/next",
                                          "/api/terminals/arm-1/progress"};
  for (const std::string& path : paths) {
    const auto none = client().Post(path.c_str(), "{}", "application/json");
    ASSERT_TRUE(none);
    EXPECT_EQ(none->status, 401) << path;
    EXPECT_NE(none->body.find("terminal token"), std::string::npos) << none->body;
    for (const std::string& wrong :
         {std::string("wrong"), testing::kTerminalToken + "x", testing::kTerminalToken.substr(1), std::string()}) {
      const auto r = terminal_post(path, {{"job", id}, {"lines_done", 0}, {"lines_total", 1}}, wrong);
      ASSERT_TRUE(r);
      EXPECT_EQ(r->status, 401) << path << " with '" << wrong << "'";
    }
    const auto basic =
        client().Post(path.c_str(), {{"Authorization", "Basic " + testing::kTerminalToken}}, "{}", "application/json");
    EXPECT_EQ(basic->status, 401) << path;
  }
  EXPECT_EQ(server->store().job(id).state, JobState::Queued) << "no refused request took the job";
  EXPECT_EQ(terminal_post("/api/terminals/arm-1")->status, 200);
  EXPECT_EQ(terminal_post("/api/terminals/arm-1/next")->status, 200);
}

TEST_F(Station, ATerminalWithAWrongOrMissingTokenStopsWithExitCode2) {
  start_server();
  TerminalOptions o;
  o.server = url();
  o.profile = testing::default_profile();
  o.token = "not-the-station-token-at-all";
  RobotTerminal wrong(o, {});
  std::atomic<bool> stop{false};
  try {
    wrong.run(stop);
    FAIL() << "a terminal with a wrong token registered";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("token"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "wrong.token") << "not-the-station-token-at-all\n";
  const auto bad = testing::run_aisketch(
      {"terminal", "--server", url(), "--token-file", (dir / "wrong.token").string(), "--jobs", "1", "-q"});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("refused this terminal's token"), std::string::npos) << bad.err;
  const auto missing = testing::run_aisketch(
      {"terminal", "--server", url(), "--token-file", (dir / "absent.token").string(), "--jobs", "1", "-q"});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("cannot read the terminal token file"), std::string::npos) << missing.err;
}

TEST_F(Station, AStationWithoutATokenAdmitsNoTerminal) {
  configure = [](StationOptions& o) { o.terminal_token.clear(); };
  start_server();
  EXPECT_EQ(terminal_post("/api/terminals/arm-1", json::object(), "")->status, 401);
  EXPECT_EQ(client().Post("/api/terminals/arm-1", {{"Authorization", "Bearer "}}, "{}", "application/json")->status,
            401);
}

TEST_F(Station, TheSecretsComeFromTheOsGeneratorAndCompareInConstantTime) {
  std::set<std::string> seen;
  for (int i = 0; i < 200; ++i) {
    const std::string h = random_hex(16);
    ASSERT_EQ(h.size(), 32u);
    ASSERT_EQ(h.find_first_not_of("0123456789abcdef"), std::string::npos);
    seen.insert(h);
  }
  EXPECT_EQ(seen.size(), 200u);
  EXPECT_TRUE(constant_time_equal("abc", "abc"));
  EXPECT_FALSE(constant_time_equal("abc", "abd"));
  EXPECT_FALSE(constant_time_equal("abc", "abcd"));
  EXPECT_FALSE(constant_time_equal("", "a"));
  EXPECT_TRUE(constant_time_equal("", ""));
  const std::string file = (dir / "token").string();
  const std::string token = read_or_create_token(file);
  EXPECT_EQ(token.size(), 64u);
  EXPECT_EQ(read_or_create_token(file), token) << "an existing token is kept";
  EXPECT_EQ(std::filesystem::status(file).permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  std::ofstream(dir / "short") << "abc\n";
  EXPECT_THROW(read_token((dir / "short").string()), InputError);
  EXPECT_THROW(read_token((dir / "absent").string()), InputError);
}

TEST_F(Station, AClientOverItsJobRateGets429) {
  configure = [](StationOptions& o) { o.max_jobs_per_minute = 2; };
  start_server();
  EXPECT_EQ(upload(testing::demo_face_bytes())->status, 201);
  EXPECT_EQ(upload(testing::demo_face_bytes())->status, 201);
  const auto third = upload(testing::demo_face_bytes());
  ASSERT_TRUE(third);
  EXPECT_EQ(third->status, 429) << third->body;
  EXPECT_EQ(third->get_header_value("Retry-After"), "60");
  EXPECT_NE(third->body.find("a minute"), std::string::npos) << third->body;
  EXPECT_EQ(client().Get("/api/health")->status, 200) << "reading is not limited";
}

TEST_F(Station, UploadsBeyondTheConcurrentCapGet429) {
  configure = [](StationOptions& o) { o.max_concurrent_uploads = 0; };  // every slot taken
  start_server();
  const auto r = upload(testing::demo_face_bytes());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 429) << r->body;
  EXPECT_EQ(r->get_header_value("Retry-After"), "5");
  EXPECT_NE(r->body.find("photos already"), std::string::npos) << r->body;
  EXPECT_TRUE(server->store().jobs_in_state(JobState::Synthesizing).empty()) << "no job was made";
}

TEST_F(Station, ASlowClientIsDisconnectedAfterTheRequestTimeout) {
  configure = [](StationOptions& o) { o.request_timeout_s = 1; };
  start_server();
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(std::uint16_t(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const std::string partial = "POST /api/jobs HTTP/1.1\r\nHost: x\r\nContent-Length: 100000\r\n\r\nsome";
  ASSERT_EQ(::send(fd, partial.data(), partial.size(), 0), ssize_t(partial.size()));
  timeval wait{5, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &wait, sizeof wait);
  const auto t0 = std::chrono::steady_clock::now();
  char buf[512];
  while (::recv(fd, buf, sizeof buf, 0) > 0) {
  }
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ::close(fd);
  EXPECT_LT(waited, 4.0) << "the server held a stalled upload open";
  EXPECT_EQ(client().Get("/api/health")->status, 200);
}

TEST_F(Station, ThePageAndTheApiCarrySecurityHeaders) {
  start_server();
  for (const char* path : {"/", "/app.js", "/api/health", "/nothing/here"}) {
    const auto r = client().Get(path);
    ASSERT_TRUE(r);
    const std::string csp = r->get_header_value("Content-Security-Policy");
    EXPECT_NE(csp.find("script-src 'self'"), std::string::npos) << path << ": " << csp;
    EXPECT_EQ(csp.find("unsafe-inline"), std::string::npos) << path;
    EXPECT_NE(csp.find("frame-ancestors 'none'"), std::string::npos) << path;
    EXPECT_EQ(r->get_header_value("X-Content-Type-Options"), "nosniff") << path;
    EXPECT_EQ(r->get_header_value("X-Frame-Options"), "DENY") << path;
  }
  const std::string page = client().Get("/")->body;
  EXPECT_EQ(page.find("<script>"), std::string::npos) << "no inline script: the policy would block it";
  EXPECT_EQ(page.find(" onclick="), std::string::npos);
  EXPECT_NE(page.find("deletes your photo"), std::string::npos) << "the page states the retention";
}

TEST_F(Station, PhotosPastTheRetentionAreGoneFromTheDatabaseFile) {
  configure = [](StationOptions& o) { o.keep_photos_h = 1.0 / 3600.0; };  // one second
  start_server();
  const std::string photo = testing::demo_face_bytes();
  const std::string id = ready_job();
  const json j = job(id);
  ASSERT_EQ(post("/api/jobs/" + id + "/cancel")->status, 200);
  const std::string chunk = photo.substr(photo.size() / 2, 256);
  json after;
  for (int i = 0; i < 100; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (server->store().photo(id).empty()) break;
  }
  EXPECT_EQ(server->store().photo(id), "");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::string bytes;
  for (const std::string& f : {db, db + "-wal"}) bytes += testing::slurp(f);
  EXPECT_EQ(bytes.find(chunk), std::string::npos) << "the photo's bytes are still in the database file";
  const auto sketch = client().Get(j["candidates"][0]["sketch"].get<std::string>().c_str());
  ASSERT_TRUE(sketch);
  EXPECT_EQ(sketch->status, 410) << "an ended job's sketch is deleted too";
  EXPECT_EQ(job(id)["state"], "cancelled");
}

}  // namespace
}  // namespace aisketch
