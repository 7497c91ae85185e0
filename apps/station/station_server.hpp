// The drawing station's HTTP server (cpp-httplib): the phone page from web/, the JSON API under /api
// for users (upload, candidates, choice, draw, live events, cancel) and for robot terminals (next
// job, progress), the job store and the candidate workers. See README "Drawing station".
#pragma once

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "apps/station/candidate_maker.hpp"
#include "apps/station/job_store.hpp"
#include "apps/station/request_bodies.hpp"

namespace aisketch {

struct StationOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: any free port
  std::string db;   // SQLite file
  std::string web_dir;
  CandidateSettings candidates;
  int workers = 2;
  int http_threads = 48;  // each open event stream holds one
  std::size_t max_upload_bytes = 20u << 20;
  double terminal_timeout_s = 10.0;  // a terminal silent this long is shown offline
  // Security (docs/station.md "Security"): every /api/terminals/* request must carry this token as
  // "Authorization: Bearer TOKEN" (401 otherwise); an empty token refuses every terminal.
  std::string terminal_token;
  std::vector<double> time_budget_choices = {45, 60, 90};  // the page's drawing-time choices (s), besides full detail
  double keep_photos_h = 24.0;                             // photos, and ended jobs' sketches, are deleted after this
  int max_concurrent_uploads = 4;                          // photos being checked at once; more get 429
  int max_jobs_per_minute = 10;                            // new jobs per client address per minute; more get 429
  int request_timeout_s = 10;  // socket read and write timeouts: a slow client cannot hold a thread
};

class StationServer {
 public:
  // Opens the database, reads the page and starts the candidate workers; throws InputError.
  explicit StationServer(StationOptions options);
  ~StationServer();
  StationServer(const StationServer&) = delete;
  StationServer& operator=(const StationServer&) = delete;

  int bind();  // the port bound; throws InputError when it cannot be
  void run();  // serves until stop()
  void stop();
  JobStore& store();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aisketch
