// `aisketch serve` and `aisketch terminal` as separate processes on 127.0.0.1: the whole flow with
// the robot terminal in its own process, and a bounded load test: 20 clients upload at once, every
// one gets its candidates without an error, the draw queue keeps the order Draw was pressed in, and
// the server's peak memory stays under 1 GB.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tests/support/image_bytes.hpp"
#include "tests/support/station_fixture.hpp"

namespace aisketch {
namespace {

using nlohmann::json;

// An aisketch command in a child process; with `serve --json`, the port it printed.
struct ChildProcess {
  pid_t pid = -1;
  int port = 0;
  explicit ChildProcess(const std::vector<std::string>& args, bool read_port = true) {
    int out[2];
    if (::pipe(out) != 0) return;
    pid = ::fork();
    if (pid == 0) {
      ::dup2(out[1], 1);
      ::close(out[0]);
      std::vector<char*> argv;
      const std::string bin = testing::aisketch_binary();
      argv.push_back(const_cast<char*>(bin.c_str()));
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(bin.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    if (!read_port) {
      ::close(out[0]);
      return;
    }
    std::string line;
    char c;
    while (::read(out[0], &c, 1) == 1 && c != '\n') line += c;
    ::close(out[0]);
    const json j = json::parse(line, nullptr, false);
    if (j.is_object()) port = j.value("port", 0);
  }
  long peak_rss_kb() const {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string key;
    long value = -1;
    while (in >> key) {
      if (key == "VmHWM:") {
        in >> value;
        return value;
      }
    }
    return -1;
  }
  int stop() {
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  int wait() {
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~ChildProcess() {
    if (pid > 0) stop();
  }
};

TEST(StationProcesses, ServerAndRobotTerminalAsTwoProcessesDrawAJob) {
  const testing::ScratchDir dir("station-two");  // before the server: removed after it stops
  ChildProcess server({"serve", "--port", "0", "--json", "-q", "--db", (dir / "jobs.db").string(), "--candidates", "1",
                       "--workers", "1"});
  ASSERT_GT(server.port, 0) << "the server did not print its port";
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port);
  ChildProcess terminal({"terminal", "--server", url, "--token-file", (dir / "jobs.db.terminal-token").string(),
                         "--port", "emulator", "--emulator-speed", "50", "--jobs", "1", "--poll", "0.1", "-q"},
                        false);

  httplib::Client c("127.0.0.1", server.port);
  c.set_read_timeout(60, 0);
  const auto r = c.Post("/api/jobs",
                        httplib::MultipartFormDataItems{{"photo", testing::demo_face_bytes(), "me.jpg", "image/jpeg"}});
  ASSERT_TRUE(r && r->status == 201);
  const std::string id = json::parse(r->body)["id"];
  auto state = [&] { return json::parse(c.Get(("/api/jobs/" + id).c_str())->body); };
  for (int i = 0; i < 600 && state()["state"] == "synthesizing"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(state()["state"], "ready");
  ASSERT_EQ(c.Post(("/api/jobs/" + id + "/choice").c_str(), R"({"candidate": 1})", "application/json")->status, 200);
  ASSERT_EQ(c.Post(("/api/jobs/" + id + "/draw").c_str(), "", "application/json")->status, 202);
  EXPECT_EQ(terminal.wait(), 0) << "the terminal stops after its one job";
  const json done = state();
  EXPECT_EQ(done["state"], "done");
  EXPECT_EQ(done["terminal"]["name"], "arm-1");
  EXPECT_EQ(done["progress"]["lines_done"], done["progress"]["lines_total"]);
  EXPECT_EQ(server.stop(), 0);
}

TEST(StationProcesses, AKilledTerminalResumesFromItsOwnRecordOfTheArm) {
  const testing::ScratchDir dir("station-kill");  // before the server: removed after it stops
  ChildProcess server({"serve", "--port", "0", "--json", "-q", "--db", (dir / "jobs.db").string(), "--candidates", "1",
                       "--workers", "1"});
  ASSERT_GT(server.port, 0);
  const std::string url = "http://127.0.0.1:" + std::to_string(server.port), state = (dir / "arm.json").string();
  const std::string token = (dir / "jobs.db.terminal-token").string();
  httplib::Client c("127.0.0.1", server.port);
  c.set_read_timeout(60, 0);
  const auto r = c.Post("/api/jobs",
                        httplib::MultipartFormDataItems{{"photo", testing::demo_face_bytes(), "me.jpg", "image/jpeg"}});
  ASSERT_TRUE(r && r->status == 201);
  const std::string id = json::parse(r->body)["id"];
  auto job = [&] { return json::parse(c.Get(("/api/jobs/" + id).c_str())->body); };
  for (int i = 0; i < 600 && job()["state"] == "synthesizing"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_EQ(c.Post(("/api/jobs/" + id + "/choice").c_str(), R"({"candidate": 1})", "application/json")->status, 200);
  ASSERT_EQ(c.Post(("/api/jobs/" + id + "/draw").c_str(), "", "application/json")->status, 202);
  {
    ChildProcess first({"terminal", "--server", url, "--token-file", token, "--port", "emulator", "--emulator-speed",
                        "8", "--name", "arm-9", "--state", state, "--poll", "0.1", "-q"},
                       false);
    for (int i = 0; i < 600 && job()["progress"]["percent"].get<double>() < 25; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ::kill(first.pid, SIGKILL);  // no last word to the server
    first.wait();
  }
  const std::size_t reported = job()["progress"]["lines_done"];
  std::ifstream in(state);
  const json saved = json::parse(in, nullptr, false);
  ASSERT_TRUE(saved.is_object()) << "the terminal keeps its record";
  EXPECT_EQ(saved["job"], id);
  const std::size_t acknowledged = saved["next_line"];
  EXPECT_GE(acknowledged, reported) << "the arm is at least as far as the server was told";
  EXPECT_EQ(job()["state"], "drawing");

  const auto second = testing::run_aisketch({"terminal", "--server", url, "--token-file", token, "--port", "emulator",
                                             "--emulator-speed", "50", "--name", "arm-9", "--state", state, "--jobs",
                                             "1", "--poll", "0.1", "--json", "-q"});
  ASSERT_EQ(second.exit_code, 0) << second.err;
  bool resumed = false;
  std::istringstream lines(second.out);
  for (std::string line; std::getline(lines, line);) {
    const json e = json::parse(line, nullptr, false);
    if (e.is_object() && e["event"] == "resume") {
      resumed = true;
      EXPECT_EQ(e["lines_done"].get<std::size_t>(), acknowledged) << "resumed from the terminal's own record";
    }
  }
  EXPECT_TRUE(resumed) << second.out;
  EXPECT_EQ(job()["state"], "done");
  EXPECT_FALSE(std::filesystem::exists(state)) << "the record goes with the finished job";
  EXPECT_EQ(server.stop(), 0);
}

// A station that cannot accept for a moment (here: stopped with SIGSTOP; in use: its accepting thread
// waiting for a core while candidate workers hold both) must still have the kernel complete and queue
// the connections of a crowd of phones. cpp-httplib's own backlog of 5 let the sixth and later wait
// for SYN retransmissions, and under load some were dropped.
TEST(StationProcesses, ConnectionsArrivingWhileTheStationIsBusyAreQueuedAndServed) {
  const testing::ScratchDir dir("station-backlog");  // before the server: removed after it stops
  ChildProcess server({"serve", "--port", "0", "--json", "-q", "--db", (dir / "jobs.db").string(), "--candidates", "1",
                       "--workers", "1"});
  ASSERT_GT(server.port, 0) << "the server did not print its port";
  ASSERT_EQ(::kill(server.pid, SIGSTOP), 0);
  const int n = 40;
  std::vector<int> socks;
  for (int i = 0; i < n; ++i) {
    const int s = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    ASSERT_GE(s, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(uint16_t(server.port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const int rc = ::connect(s, reinterpret_cast<const sockaddr*>(&a), sizeof(a));
    ASSERT_TRUE(rc == 0 || errno == EINPROGRESS) << std::strerror(errno);
    socks.push_back(s);
  }
  // The kernel completes a queued connection at once; one it has no room for stays in progress.
  int connected = 0;
  for (int s : socks) {
    pollfd p{s, POLLOUT, 0};
    int err = 0;
    socklen_t len = sizeof(err);
    if (::poll(&p, 1, 2000) == 1 && ::getsockopt(s, SOL_SOCKET, SO_ERROR, &err, &len) == 0 && err == 0) ++connected;
  }
  EXPECT_EQ(connected, n) << "connections the kernel completed while the station could not accept";
  ASSERT_EQ(::kill(server.pid, SIGCONT), 0);
  int served = 0;
  const std::string request = "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
  for (int s : socks) {
    if (::send(s, request.data(), request.size(), MSG_NOSIGNAL) != ssize_t(request.size())) continue;
    std::string reply;
    char buf[512];
    for (pollfd p{s, POLLIN, 0}; ::poll(&p, 1, 10000) == 1;) {
      const ssize_t got = ::recv(s, buf, sizeof(buf), 0);
      if (got <= 0) break;
      reply.append(buf, std::size_t(got));
    }
    if (reply.rfind("HTTP/1.1 200", 0) == 0) ++served;
  }
  for (int s : socks) ::close(s);
  EXPECT_EQ(served, n);
}

TEST(StationProcesses, TwentyClientsUploadingAtOnceAllGetTheirCandidatesInBoundedMemory) {
  const testing::ScratchDir dir("station-load");  // before the server: removed after it stops
  // Twenty uploads at once from one address: within this test's own upload and rate limits.
  ChildProcess server({"serve", "--port", "0", "--json", "-q", "--db", (dir / "jobs.db").string(), "--candidates", "2",
                       "--workers", "2", "--uploads", "20", "--jobs-per-minute", "100", "--request-timeout", "60"});
  ASSERT_GT(server.port, 0) << "the server did not print its port";
  const int clients = 20;
  // Each client sends its own photo: the project's face at a different size.
  const cv::Mat face = cv::imread(testing::data_dir() + "/fixtures/demo_face.jpg");
  std::vector<std::string> photos;
  for (int i = 0; i < clients; ++i) {
    cv::Mat scaled;
    cv::resize(face, scaled, {}, 0.8 + 0.02 * i, 0.8 + 0.02 * i, cv::INTER_AREA);
    photos.push_back(testing::encode(scaled, ".jpg"));
  }
  std::vector<std::string> ids(clients);
  std::vector<std::string> errors(clients);
  std::atomic<int> go{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < clients; ++i) {
    threads.emplace_back([&, i] {
      httplib::Client c("127.0.0.1", server.port);
      // Generous timeouts all round: this test is about every client being served in bounded memory,
      // not how fast; with other work on the 2 cores an upload once waited past the 5 s write default.
      c.set_read_timeout(60, 0);
      c.set_write_timeout(60, 0);
      c.set_connection_timeout(60, 0);
      go.fetch_add(1);
      while (go.load() < clients) std::this_thread::yield();  // all at once
      // Each upload is sent once and must be answered: a dropped connection is a failure.
      auto r = c.Post("/api/jobs",
                      httplib::MultipartFormDataItems{{"photo", photos[std::size_t(i)], "p.jpg", "image/jpeg"}});
      if (!r || r->status != 201) {
        errors[std::size_t(i)] =
            r ? r->body : std::string("no reply to the upload: ").append(httplib::to_string(r.error()));
        return;
      }
      const std::string id = json::parse(r->body)["id"];
      ids[std::size_t(i)] = id;
      const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(5);
      int dropped = 0;  // a kept-alive connection the server closes as the next poll goes out: retried
      while (std::chrono::steady_clock::now() < until) {
        const auto g = c.Get(("/api/jobs/" + id).c_str());
        if (!g && ++dropped <= 3) {
          std::this_thread::sleep_for(std::chrono::milliseconds(200));
          continue;
        }
        if (!g || g->status != 200) {
          errors[std::size_t(i)] = g ? g->body : "no reply (4 times)";
          return;
        }
        dropped = 0;
        const json j = json::parse(g->body);
        if (j["state"] == "ready") {
          if (j["candidates"].size() != 2) errors[std::size_t(i)] = "candidates: " + j["candidates"].dump();
          return;
        }
        if (j["state"] != "synthesizing") {
          errors[std::size_t(i)] = j.dump();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
      errors[std::size_t(i)] = "timed out";
    });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < clients; ++i) EXPECT_EQ(errors[std::size_t(i)], "") << "client " << i;

  // Draw is pressed in reverse upload order; the queue holds that order.
  httplib::Client c("127.0.0.1", server.port);
  for (int i = clients - 1; i >= 0; --i) {
    if (ids[std::size_t(i)].empty()) continue;
    ASSERT_EQ(
        c.Post(("/api/jobs/" + ids[std::size_t(i)] + "/choice").c_str(), R"({"candidate": 1})", "application/json")
            ->status,
        200);
    ASSERT_EQ(c.Post(("/api/jobs/" + ids[std::size_t(i)] + "/draw").c_str(), "", "application/json")->status, 202);
  }
  for (int i = 0; i < clients; ++i) {
    if (ids[std::size_t(i)].empty()) continue;
    EXPECT_EQ(json::parse(c.Get(("/api/jobs/" + ids[std::size_t(i)]).c_str())->body)["queue_position"], clients - i);
  }
  const long peak_kb = server.peak_rss_kb();
  EXPECT_GT(peak_kb, 0);
  EXPECT_LT(peak_kb, 1024 * 1024) << "server peak memory " << peak_kb / 1024 << " MB";
  std::cout << "station load: " << clients << " clients, server peak RSS " << peak_kb / 1024 << " MB" << std::endl;
  EXPECT_EQ(server.stop(), 0) << "SIGTERM stops the server cleanly";
}

}  // namespace
}  // namespace aisketch
