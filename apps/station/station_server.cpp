#include "apps/station/station_server.hpp"

#include <httplib.h>
#include <sys/file.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "apps/pipeline/plan_flags.hpp"
#include "apps/station/request_bodies.hpp"
#include "apps/station/terminal_protocol.hpp"
#include "apps/station/secrets.hpp"
#include "core/input_error.hpp"
#include "io/image_file.hpp"
#include "vision/portrait_pipeline.hpp"

namespace aisketch {

namespace {

using nlohmann::json;

constexpr int kListenBacklog = SOMAXCONN;  // the kernel caps it at net.core.somaxconn
const char* kJobId = "([0-9a-f]{32})";
const char* kTerminal = "([A-Za-z0-9_.-]{1,64})";

void send_json(httplib::Response& res, int status, const json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, status, {{"error", message}});
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError("the station page is missing: cannot read '" + p.string() + "' (use --web DIR)");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The candidate number from a choice body: JSON {"candidate": k} or a form field candidate=k.
int candidate_from(const httplib::Request& req) {
  return choice_from_body(req.body, req.has_param("candidate") ? req.get_param_value("candidate") : std::string());
}

// The page's security headers: scripts and styles only from the station itself (the page has no
// inline script), no framing, no sniffing of content types, no referrer to other sites.
void set_security_headers(httplib::Response& res) {
  res.set_header(
      "Content-Security-Policy",
      "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' blob: data:; connect-src 'self'; "
      "base-uri 'none'; form-action 'self'; frame-ancestors 'none'");
  res.set_header("X-Content-Type-Options", "nosniff");
  res.set_header("X-Frame-Options", "DENY");
  res.set_header("Referrer-Policy", "no-referrer");
}

// New jobs per client address in the last minute.
class RateLimiter {
 public:
  explicit RateLimiter(int per_minute) : per_minute_(per_minute) {}
  // Records a request from `client`; false when it is over the limit (the request is not counted).
  bool admit(const std::string& client) {
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard lock(mutex_);
    auto& times = recent_[client];
    while (!times.empty() && now - times.front() > std::chrono::minutes(1)) times.pop_front();
    if (int(times.size()) >= per_minute_) return false;
    times.push_back(now);
    if (recent_.size() > 10000) prune(now);
    return true;
  }

 private:
  void prune(std::chrono::steady_clock::time_point now) {
    for (auto it = recent_.begin(); it != recent_.end();)
      it = it->second.empty() || now - it->second.back() > std::chrono::minutes(1) ? recent_.erase(it) : std::next(it);
  }
  int per_minute_;
  std::mutex mutex_;
  std::map<std::string, std::deque<std::chrono::steady_clock::time_point>> recent_;
};

// Photos being checked at once, counted while a guard lives.
class UploadSlots {
 public:
  explicit UploadSlots(int max) : max_(max) {}
  bool try_take() {
    int n = busy_.load();
    while (n < max_)
      if (busy_.compare_exchange_weak(n, n + 1)) return true;
    return false;
  }
  void give_back() { --busy_; }

 private:
  int max_;
  std::atomic<int> busy_{0};
};

}  // namespace

// One server per database: an exclusive lock on DB.lock, held for the server's life.
class DatabaseLock {
 public:
  explicit DatabaseLock(const std::string& db) {
    if (db.empty()) throw InputError("--db must name the job database file");
    const std::filesystem::path p(db);
    std::error_code ec;
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
    fd_ = ::open((db + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError("cannot open the job database '" + db + "': its folder is not writable");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw InputError("another station server is using '" + db + "' (stop it, or pass another --db)");
    }
  }
  ~DatabaseLock() { ::close(fd_); }
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

 private:
  int fd_ = -1;
};

struct StationServer::Impl {
  StationOptions o;
  DatabaseLock lock;
  JobStore store;
  std::string robot_name;  // the profile's name, which a terminal must drive
  std::string index_html, app_js, style_css;
  std::unique_ptr<CandidateWorkers> workers;
  httplib::Server http;
  std::atomic<bool> stopping{false};
  RateLimiter job_rate;
  UploadSlots uploads;
  std::mutex sweep_mutex;
  std::condition_variable sweep_cv;
  std::thread sweeper;                         // photo retention
  socket_t listening_socket = INVALID_SOCKET;  // the last socket httplib made to bind: the one it listens on

  explicit Impl(StationOptions options)
      : o(std::move(options)),
        lock(o.db),
        store(o.db),
        job_rate(o.max_jobs_per_minute),
        uploads(o.max_concurrent_uploads) {
    if (!(o.keep_photos_h > 0)) throw InputError("--keep-photos must be a positive number of hours");
    robot_name = plan_options_from(o.candidates.plan, "station").profile.name;
    const std::filesystem::path web(o.web_dir);
    index_html = read_text(web / "index.html");
    app_js = read_text(web / "app.js");
    style_css = read_text(web / "style.css");
    workers = std::make_unique<CandidateWorkers>(store, o.candidates, o.workers);
    routes();
    sweeper = std::thread([this] { sweep_photos(); });
  }

  ~Impl() {
    {
      std::lock_guard guard(sweep_mutex);
      stopping = true;
    }
    sweep_cv.notify_all();
    if (sweeper.joinable()) sweeper.join();
  }

  // Deletes what is past the retention, at once and then every tenth of it (at most every minute).
  void sweep_photos() {
    const double keep_s = o.keep_photos_h * 3600.0;
    const auto every = std::chrono::duration<double>(std::clamp(keep_s / 10.0, 0.1, 60.0));
    std::unique_lock guard(sweep_mutex);
    while (!stopping) {
      guard.unlock();
      try {
        store.forget_old_photos(keep_s);
      } catch (const std::exception& e) {
        std::fprintf(stderr, "warning: photo retention sweep failed: %s\n", e.what());
      }
      guard.lock();
      sweep_cv.wait_for(guard, every, [this] { return stopping.load(); });
    }
  }

  bool terminal_authorized(const httplib::Request& req) const {
    const std::string header = req.get_header_value("Authorization");
    const std::string prefix = "Bearer ";
    if (o.terminal_token.empty() || header.rfind(prefix, 0) != 0) return false;
    return constant_time_equal(header.substr(prefix.size()), o.terminal_token);
  }

  json job_json(const JobRecord& r) const {
    json candidates = json::array();
    for (const Candidate& c : r.candidates) {
      const std::string base = "/api/jobs/" + r.id + "/candidates/" + std::to_string(c.index);
      candidates.push_back({{"index", c.index},
                            {"style", c.style},
                            {"seconds", c.seconds},
                            {"strokes", c.strokes},
                            {"lines", c.lines},
                            {"sketch", base + "/sketch.png"},
                            {"preview", base + "/preview.png"},
                            {"gcode", base + "/drawing.gcode"}});
    }
    const double percent = r.state == JobState::Done ? 100.0
                           : r.lines_total > 0       ? 100.0 * double(r.lines_done) / double(r.lines_total)
                                                     : 0.0;
    json j = {
        {"id", r.id},
        {"state", to_string(r.state)},
        {"created", r.created},
        {"updated", r.updated},
        {"error", r.error},
        {"path", r.universal ? "universal" : "face"},
        {"robot", r.profile},
        {"choice", r.choice},
        {"cancel_requested", r.cancel_requested},
        {"queue_position", r.queue_position},
        {"progress",
         {{"lines_done", r.lines_done}, {"lines_total", r.lines_total}, {"percent", percent}, {"eta_s", r.eta_s}}},
        {"time_budget_s", r.time_budget_s < 0 ? o.candidates.plan.time_budget_s : r.time_budget_s},
        {"candidates", candidates}};
    if (!r.terminal.empty())
      j["terminal"] = {{"name", r.terminal}, {"online", store.terminal_online(r.terminal, o.terminal_timeout_s)}};
    return j;
  }

  // Runs a handler, mapping the store's refusals to HTTP statuses.
  template <class F>
  void guarded(httplib::Response& res, F&& body) {
    try {
      body();
    } catch (const JobNotFound& e) {
      send_error(res, 404, e.what());
    } catch (const JobConflict& e) {
      send_error(res, 409, e.what());
    } catch (const std::invalid_argument& e) {
      send_error(res, 400, e.what());
    } catch (const std::out_of_range& e) {
      send_error(res, 400, e.what());
    }
  }

  void create_job(const httplib::Request& req, httplib::Response& res) {
    if (!uploads.try_take()) {
      res.set_header("Retry-After", "5");
      return send_error(res, 429,
                        "the station is checking " + std::to_string(o.max_concurrent_uploads) +
                            " photos already; try again in a few seconds");
    }
    struct Slot {
      UploadSlots& s;
      ~Slot() { s.give_back(); }
    } slot{uploads};
    if (!req.is_multipart_form_data() || !req.has_file("photo"))
      return send_error(res, 400, "upload the photo as multipart/form-data field 'photo'");
    const std::string& bytes = req.get_file_value("photo").content;  // the client's file name is not used
    if (bytes.size() > o.max_upload_bytes)
      return send_error(res, 413, "the photo is over " + std::to_string(o.max_upload_bytes >> 20) + " MB");
    if (bytes.empty()) return send_error(res, 400, "the photo is empty");
    // The user's drawing time (a refusal is std::invalid_argument: 400); without one, the station's.
    const double time_budget_s =
        req.has_file("time_budget") ? time_budget_from_field(req.get_file_value("time_budget").content) : -1.0;
    try {
      sniff_image_header(bytes);
    } catch (const InputError& e) {
      return send_error(res, 415, std::string("not an image the station can read: ") + e.what());
    }
    try {
      decode_photo(bytes, "the photo");
    } catch (const InputError& e) {
      return send_error(res, 422, e.what());
    }
    const std::string id = store.create_job(bytes, robot_name, time_budget_s);
    workers->enqueue(id);
    res.set_header("Location", "/api/jobs/" + id);
    send_json(res, 201, job_json(store.job(id)));
  }

  void events(const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1];
    store.job(id);  // 404 before the stream opens
    res.set_header("Cache-Control", "no-cache");
    res.set_header("X-Accel-Buffering", "no");
    struct State {
      uint64_t seen = ~uint64_t(0);
      std::string last;
      std::chrono::steady_clock::time_point sent = std::chrono::steady_clock::now();
    };
    auto st = std::make_shared<State>();
    res.set_chunked_content_provider("text/event-stream", [this, id, st](std::size_t, httplib::DataSink& sink) {
      if (stopping) {
        sink.done();
        return true;
      }
      st->seen = store.wait_change(st->seen, 0.5);
      JobRecord r;
      try {
        r = store.job(id);
      } catch (const JobNotFound&) {
        sink.done();
        return true;
      }
      const std::string data = job_json(r).dump();
      std::string out;
      if (data != st->last) {
        out = "event: job\ndata: " + data + "\n\n";
        st->last = data;
      } else if (std::chrono::steady_clock::now() - st->sent > std::chrono::seconds(15)) {
        out = ": keep-alive\n\n";
      }
      if (!out.empty()) {
        if (!sink.is_writable() || !sink.write(out.data(), out.size())) return false;
        st->sent = std::chrono::steady_clock::now();
      }
      if (is_final(r.state)) sink.done();
      return true;
    });
  }

  void routes() {
    configure_server();
    page_and_job_routes();
    terminal_routes();
  }

  // Sockets, timeouts, the checks before a body is read, and the error and exception replies.
  void configure_server() {
    // SO_REUSEADDR only: httplib's default SO_REUSEPORT would let a second server share the port.
    http.set_socket_options([this](socket_t sock) {
      int yes = 1;
      setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
      listening_socket = sock;
    });
    http.new_task_queue = [n = o.http_threads] { return new httplib::ThreadPool(std::size_t(n)); };
    http.set_read_timeout(o.request_timeout_s, 0);
    http.set_write_timeout(o.request_timeout_s, 0);
    // cpp-httplib waits this long for every request on a connection, the first one too: a shorter
    // wait than the request timeout closed, without a reply, the connections of clients that got no
    // CPU for a few seconds between connecting and sending.
    http.set_keep_alive_timeout(o.request_timeout_s);
    // Before a body is read: terminals must show the token, and a client over its job rate is refused
    // without its upload being received.
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      set_security_headers(res);
      if (req.path.rfind("/api/terminals/", 0) == 0 && !terminal_authorized(req)) {
        res.set_header("WWW-Authenticate", "Bearer realm=\"aisketch-terminals\"");
        send_error(res, 401, "a robot terminal must send the station's terminal token (terminal --token-file)");
        return httplib::Server::HandlerResponse::Handled;
      }
      if (req.method == "POST" && req.path == "/api/jobs" && !job_rate.admit(req.remote_addr)) {
        res.set_header("Retry-After", "60");
        send_error(
            res, 429,
            "more than " + std::to_string(o.max_jobs_per_minute) + " photos a minute from this address; wait a minute");
        return httplib::Server::HandlerResponse::Handled;
      }
      return httplib::Server::HandlerResponse::Unhandled;
    });
    http.set_payload_max_length(o.max_upload_bytes + (1u << 20));
    http.set_error_handler(
        httplib::Server::HandlerWithResponse([this](const httplib::Request&, httplib::Response& res) {
          if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
          if (res.status == 413)
            send_error(res, 413, "the upload is over " + std::to_string(o.max_upload_bytes >> 20) + " MB");
          else if (res.status == 404)
            send_error(res, 404, "no such page or API endpoint");
          else if (res.status == 400)
            send_error(res, 400, "malformed request (a POST needs a body, or Content-Length: 0)");
          else
            send_error(res, res.status, "request refused (HTTP " + std::to_string(res.status) + ")");
          return httplib::Server::HandlerResponse::Handled;
        }));
    http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
      std::string what = "internal error";
      try {
        std::rethrow_exception(ep);
      } catch (const std::exception& e) {
        what = std::string("internal error: ") + e.what();
      } catch (...) {
      }
      send_error(res, 500, what);
    });
  }

  // The page, its health, and a phone's jobs: upload, candidates, choice, draw, cancel, events.
  void page_and_job_routes() {
    http.Get("/", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(index_html, "text/html; charset=utf-8");
    });
    http.Get("/app.js", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(app_js, "text/javascript; charset=utf-8");
    });
    http.Get("/style.css", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(style_css, "text/css; charset=utf-8");
    });
    http.Get("/api/health", [this](const httplib::Request&, httplib::Response& res) {
      send_json(res, 200,
                {{"ok", true},
                 {"robot", robot_name},
                 {"queued", store.jobs_in_state(JobState::Queued).size()},
                 {"keep_photos_h", o.keep_photos_h},
                 {"time_budget_s", o.candidates.plan.time_budget_s},
                 {"time_budget_choices", o.time_budget_choices}});
    });

    http.Post("/api/jobs", [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { create_job(req, res); });
    });
    http.Get(std::string("/api/jobs/") + kJobId, [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] { send_json(res, 200, job_json(store.job(req.matches[1]))); });
    });
    http.Get(std::string("/api/jobs/") + kJobId + "/candidates/([0-9]{1,3})/(sketch|preview)\\.png",
             [this](const httplib::Request& req, httplib::Response& res) {
               guarded(res, [&] {
                 const std::string png =
                     store.candidate_file(req.matches[1], std::stoi(req.matches[2]), req.matches[3]);
                 if (png.empty())
                   return send_error(
                       res, 410,
                       "deleted: the station keeps photos and sketches for " + std::to_string(o.keep_photos_h) + " h");
                 res.set_content(png, "image/png");
                 res.set_header("Cache-Control", "private, max-age=3600");
               });
             });
    http.Get(std::string("/api/jobs/") + kJobId + "/candidates/([0-9]{1,3})/drawing\\.gcode",
             [this](const httplib::Request& req, httplib::Response& res) {
               guarded(res, [&] {
                 res.set_content(store.candidate_file(req.matches[1], std::stoi(req.matches[2]), "gcode"),
                                 "text/plain; charset=utf-8");
                 res.set_header("Content-Disposition", "attachment; filename=drawing.gcode");
               });
             });
    http.Post(std::string("/api/jobs/") + kJobId + "/choice",
              [this](const httplib::Request& req, httplib::Response& res) {
                guarded(res, [&] {
                  const std::string id = req.matches[1];
                  store.job(id);
                  store.choose(id, candidate_from(req));
                  send_json(res, 200, job_json(store.job(id)));
                });
              });
    http.Post(std::string("/api/jobs/") + kJobId + "/draw",
              [this](const httplib::Request& req, httplib::Response& res) {
                guarded(res, [&] {
                  store.request_draw(req.matches[1]);
                  send_json(res, 202, job_json(store.job(req.matches[1])));
                });
              });
    http.Post(std::string("/api/jobs/") + kJobId + "/cancel",
              [this](const httplib::Request& req, httplib::Response& res) {
                guarded(res, [&] {
                  store.cancel(req.matches[1]);
                  send_json(res, 200, job_json(store.job(req.matches[1])));
                });
              });
    http.Get(std::string("/api/jobs/") + kJobId + "/events",
             [this](const httplib::Request& req, httplib::Response& res) { guarded(res, [&] { events(req, res); }); });
  }

  // The robot terminals: hello, the next job, progress (and the answer whether to cancel).
  void terminal_routes() {
    http.Post(std::string("/api/terminals/") + kTerminal, [this](const httplib::Request& req, httplib::Response& res) {
      guarded(res, [&] {
        store.touch_terminal(req.matches[1]);
        send_json(res, 200,
                  {{"name", req.matches[1]},
                   {"robot", robot_name},
                   {"queued", store.jobs_in_state(JobState::Queued).size()}});
      });
    });
    http.Post(std::string("/api/terminals/") + kTerminal + "/next",
              [this](const httplib::Request& req, httplib::Response& res) {
                guarded(res, [&] {
                  const std::string name = req.matches[1];
                  store.touch_terminal(name);
                  const auto a = store.take_next(name);
                  if (!a) {
                    res.status = 204;
                    return;
                  }
                  send_json(res, 200, to_json(*a));
                });
              });
    http.Post(std::string("/api/terminals/") + kTerminal + "/progress",
              [this](const httplib::Request& req, httplib::Response& res) {
                guarded(res, [&] {
                  const std::string name = req.matches[1];
                  store.touch_terminal(name);
                  const auto [job, p] = progress_from_body(req.body);
                  send_json(res, 200, {{"cancel", store.report(name, job, p)}});
                });
              });
  }
};

StationServer::StationServer(StationOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

StationServer::~StationServer() { stop(); }

int StationServer::bind() {
  auto& o = impl_->o;
  if (o.port == 0) {
    const int port = impl_->http.bind_to_any_port(o.host);
    if (port <= 0) throw InputError("cannot listen on " + o.host);
    o.port = port;
  } else if (!impl_->http.bind_to_port(o.host, o.port)) {
    throw InputError("cannot listen on " + o.host + ":" + std::to_string(o.port) +
                     " (in use, or not an address of this machine)");
  }
  // cpp-httplib 0.11 listens with a backlog of 5: twenty phones uploading at once overflow it while
  // the accepting thread waits for a core, and the kernel drops their connections. Listening again
  // on the bound socket sets the kernel's full backlog.
  if (::listen(impl_->listening_socket, kListenBacklog) != 0)
    throw InputError("cannot listen on " + o.host + ":" + std::to_string(o.port));
  return o.port;
}

void StationServer::run() { impl_->http.listen_after_bind(); }

void StationServer::stop() {
  impl_->stopping = true;
  impl_->http.stop();
}

JobStore& StationServer::store() { return impl_->store; }

}  // namespace aisketch
