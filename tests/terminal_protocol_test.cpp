// The station ↔ terminal wire format (apps/station/terminal_protocol.hpp): random assignments and
// progress reports survive a round trip through their JSON text, and malformed bodies are refused
// naming the field; the job states' names parse back to themselves.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include <nlohmann/json.hpp>

#include "apps/station/terminal_protocol.hpp"

namespace aisketch {
namespace {

std::string random_text(std::mt19937& rng, std::size_t max_len) {
  std::uniform_int_distribution<int> len(0, int(max_len)), ch(1, 255);
  std::string s(std::size_t(len(rng)), ' ');
  for (char& c : s) c = char(ch(rng) < 128 ? ch(rng) % 95 + 32 : '\n');
  return s;
}

TEST(TerminalProtocol, RandomAssignmentsAndReportsSurviveTheWire) {
  std::mt19937 rng(5);
  const std::vector<JobState> reportable = {JobState::Drawing, JobState::Done, JobState::Failed, JobState::Cancelled};
  for (int trial = 0; trial < 300; ++trial) {
    Assignment a;
    a.job = "j" + random_text(rng, 40);
    a.profile = random_text(rng, 20);
    a.gcode = random_text(rng, 500);
    a.from_line = std::uniform_int_distribution<int64_t>(0, 1'000'000)(rng);
    a.resumed = trial % 2 == 0;
    const Assignment b = assignment_from_json(nlohmann::json::parse(to_json(a).dump()));
    EXPECT_EQ(b.job, a.job);
    EXPECT_EQ(b.profile, a.profile);
    EXPECT_EQ(b.gcode, a.gcode);
    EXPECT_EQ(b.from_line, a.from_line);
    EXPECT_EQ(b.resumed, a.resumed);

    ProgressMessage m;
    m.job = a.job;
    m.report.lines_total = std::uniform_int_distribution<int64_t>(0, 1'000'000)(rng);
    m.report.lines_done = std::uniform_int_distribution<int64_t>(0, m.report.lines_total)(rng);
    m.report.eta_s = std::uniform_real_distribution<double>(0, 3600)(rng);
    m.report.status = reportable[std::size_t(trial) % reportable.size()];
    m.report.error = random_text(rng, 80);
    const ProgressMessage n = progress_from_json(nlohmann::json::parse(to_json(m).dump()));
    EXPECT_EQ(n.job, m.job);
    EXPECT_EQ(n.report.lines_done, m.report.lines_done);
    EXPECT_EQ(n.report.lines_total, m.report.lines_total);
    EXPECT_DOUBLE_EQ(n.report.eta_s, m.report.eta_s);
    EXPECT_EQ(n.report.status, m.report.status);
    EXPECT_EQ(n.report.error, m.report.error);
  }
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(TerminalProtocol, MalformedBodiesAreRefusedNamingTheField) {
  using nlohmann::json;
  const json good = {{"job", "a1"}, {"profile", "uArm"}, {"gcode", "G0 X1\n"}, {"from_line", 3}, {"resumed", true}};
  EXPECT_NO_THROW(assignment_from_json(good));
  EXPECT_NE(refusal([] { assignment_from_json(json::array()); }).find("JSON object"), std::string::npos);
  for (const char* key : {"job", "profile", "gcode"}) {
    json missing = good;
    missing.erase(key);
    EXPECT_NE(refusal([&] { assignment_from_json(missing); }).find(std::string("'") + key + "' is missing"),
              std::string::npos)
        << key;
    json wrong = good;
    wrong[key] = 7;
    EXPECT_NE(refusal([&] { assignment_from_json(wrong); }).find(std::string("'") + key + "' must be"),
              std::string::npos)
        << key;
  }
  json negative = good;
  negative["from_line"] = -1;
  EXPECT_NE(refusal([&] { assignment_from_json(negative); }).find("'from_line' must be a count"), std::string::npos);
  json defaults = good;
  defaults.erase("from_line");
  defaults.erase("resumed");
  EXPECT_EQ(assignment_from_json(defaults).from_line, 0);
  EXPECT_FALSE(assignment_from_json(defaults).resumed);

  const json report = {{"job", "a1"},  {"lines_done", 5},     {"lines_total", 10},
                       {"eta_s", 1.5}, {"status", "drawing"}, {"error", ""}};
  EXPECT_NO_THROW(progress_from_json(report));
  for (const char* status : {"ready", "queued", "synthesizing", "finished", ""}) {
    json r = report;
    r["status"] = status;
    EXPECT_NE(refusal([&] { progress_from_json(r); }).find("'status' must be drawing, done, failed or cancelled"),
              std::string::npos)
        << status;
  }
  json over = report;
  over["lines_done"] = 11;
  EXPECT_NE(refusal([&] { progress_from_json(over); }).find("lines_done must be within"), std::string::npos);
  json text = report;
  text["eta_s"] = "soon";
  EXPECT_NE(refusal([&] { progress_from_json(text); }).find("'eta_s' must be a number"), std::string::npos);
  EXPECT_NE(refusal([] { progress_from_json(json::parse("{\"lines_done\": 1}")); }).find("\"job\""), std::string::npos);
}

TEST(JobStates, NamesParseBackAndOnlyTheLastThreeAreFinal) {
  for (std::size_t i = 0; i < job_state_names().size(); ++i) {
    const JobState s = JobState(i);
    EXPECT_EQ(parse_job_state(to_string(s)), s);
    EXPECT_EQ(is_final(s), s == JobState::Done || s == JobState::Failed || s == JobState::Cancelled) << to_string(s);
  }
  EXPECT_THROW(parse_job_state("Drawing"), std::invalid_argument);
}

}  // namespace
}  // namespace aisketch
