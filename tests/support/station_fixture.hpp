// A drawing station served in-process on a free port of 127.0.0.1 over a scratch database, with an
// HTTP client and helpers to upload the project's face photo and wait for a job's state.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/station/station_server.hpp"
// After the headers that use Eigen: <resolv.h>, which httplib includes, defines _res.
#include <httplib.h>
#include "tests/support/run_command.hpp"
#include "tests/support/test_paths.hpp"

namespace aisketch::testing {

// The terminal token of the in-process test station.
inline const std::string kTerminalToken = "test-terminal-token-0123456789abcdef";

inline std::string demo_face_bytes() { return slurp(data_dir() + "/fixtures/demo_face.jpg"); }

class StationFixture : public ::testing::Test {
 protected:
  std::filesystem::path dir = temp_dir("station");
  std::string db = (dir / "jobs.db").string();
  std::unique_ptr<StationServer> server;
  std::thread thread;
  int port = 0;
  std::function<void(StationOptions&)> configure;  // a test's own limits, set before start_server

  void TearDown() override {
    stop_server();
    std::filesystem::remove_all(dir);
  }

  void start_server(int at_port = 0) {
    StationOptions o;
    o.port = at_port;
    o.db = db;
    o.web_dir = std::string(AISKETCH_TEST_SOURCE_DIR) + "/web";
    o.workers = 1;
    o.candidates.portrait.alternatives = 2;
    o.candidates.plan.robot = default_profile();
    o.terminal_token = kTerminalToken;
    if (configure) configure(o);
    server = std::make_unique<StationServer>(o);
    port = server->bind();
    thread = std::thread([this] { server->run(); });
  }

  void stop_server() {
    if (!server) return;
    server->stop();
    thread.join();
    server.reset();
  }

  std::string url() const { return "http://127.0.0.1:" + std::to_string(port); }

  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(30, 0);
    return c;
  }

  static nlohmann::json body(const httplib::Result& r) {
    if (!r) return nullptr;
    return nlohmann::json::parse(r->body, nullptr, false);
  }

  httplib::Result upload(const std::string& bytes, const std::string& field = "photo",
                         const std::string& filename = "me.jpg") {
    httplib::MultipartFormDataItems items = {{field, bytes, filename, "image/jpeg"}};
    return client().Post("/api/jobs", items);
  }

  httplib::Result post(const std::string& path, const nlohmann::json& j = nlohmann::json::object()) {
    return client().Post(path.c_str(), j.dump(), "application/json");
  }

  // A robot terminal's request, with the station's token.
  httplib::Result terminal_post(const std::string& path, const nlohmann::json& j = nlohmann::json::object(),
                                const std::string& token = kTerminalToken) {
    return client().Post(path.c_str(), {{"Authorization", "Bearer " + token}}, j.dump(), "application/json");
  }

  nlohmann::json job(const std::string& id) { return body(client().Get(("/api/jobs/" + id).c_str())); }

  // Polls the job until pred holds (returns the job) or the timeout fails the test.
  nlohmann::json wait_for(const std::string& id, const std::function<bool(const nlohmann::json&)>& pred,
                          double timeout_s = 120) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    nlohmann::json j;
    while (std::chrono::steady_clock::now() < until) {
      j = job(id);
      if (j.is_object() && pred(j)) return j;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ADD_FAILURE() << "timed out waiting on job " << id << ", last seen: " << j.dump().substr(0, 400);
    return j;
  }
  nlohmann::json wait_state(const std::string& id, const std::string& state, double timeout_s = 120) {
    return wait_for(
        id, [&](const nlohmann::json& j) { return j["state"] == state; }, timeout_s);
  }

  // Uploads the face photo and waits for its candidates; returns the job id.
  std::string ready_job(int choice = 0) {
    const auto r = upload(demo_face_bytes());
    EXPECT_TRUE(r && r->status == 201) << (r ? r->body : "no reply");
    const std::string id = body(r)["id"];
    wait_state(id, "ready");
    if (choice) {
      EXPECT_EQ(post("/api/jobs/" + id + "/choice", {{"candidate", choice}})->status, 200);
    }
    return id;
  }
};

}  // namespace aisketch::testing
