#include "apps/corpus/job_runner.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <thread>

namespace aisketch {

namespace fs = std::filesystem;

std::vector<nlohmann::json> read_rows(const fs::path& file) {
  std::vector<nlohmann::json> rows;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    try {
      nlohmann::json row = nlohmann::json::parse(line);
      if (row.is_object() && row.contains("key")) rows.push_back(std::move(row));
    } catch (const nlohmann::json::exception&) {
      // a line cut short by a kill: its job runs again
    }
  }
  return rows;
}

void write_rows(const fs::path& file, const std::vector<nlohmann::json>& rows) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    for (const auto& r : rows) out << r.dump() << '\n';
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, file);
}

nlohmann::json run_one(const Job& job) {
  nlohmann::json row;
  try {
    row = job.run();
    if (!row.contains("ok")) row["ok"] = true;
  } catch (const std::exception& e) {
    row = {{"ok", false}, {"error", e.what()}};
  }
  row.update(job.fields);
  row["key"] = job.key;
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  row["peak_rss_mb"] = double(usage.ru_maxrss) / 1024.0;
  return row;
}

namespace {

fs::path part_file(const fs::path& results, int worker) { return results.string() + ".part-" + std::to_string(worker); }

std::size_t count_lines(const fs::path& file) {
  std::ifstream in(file);
  return std::size_t(std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n'));
}

}  // namespace

std::vector<nlohmann::json> run_jobs(const std::vector<Job>& jobs, const RunnerOptions& o) {
  // Rows already written by earlier runs, including parts a killed run left behind.
  std::map<std::string, nlohmann::json> done;
  auto absorb = [&](const fs::path& f) {
    for (auto& r : read_rows(f)) done.emplace(r["key"].get<std::string>(), std::move(r));
  };
  absorb(o.results);
  for (int w = 0; w < 256; ++w) {
    if (fs::exists(part_file(o.results, w))) absorb(part_file(o.results, w));
  }
  std::set<std::string> wanted;
  std::vector<const Job*> pending;
  for (const Job& j : jobs) {
    wanted.insert(j.key);
    if (!done.count(j.key)) pending.push_back(&j);
  }
  const int workers = std::max(1, std::min<int>(o.workers, int(pending.size())));
  if (!o.quiet && jobs.size() != pending.size())
    std::cerr << "[" << o.label << "] resuming: " << jobs.size() - pending.size() << " of " << jobs.size()
              << " already done\n";
  // Start from a clean set of part files: their rows are in `done` now.
  write_rows(o.results, [&] {
    std::vector<nlohmann::json> rows;
    for (const Job& j : jobs)
      if (done.count(j.key)) rows.push_back(done[j.key]);
    return rows;
  }());
  for (int w = 0; w < 256; ++w) fs::remove(part_file(o.results, w));

  std::cout.flush();
  std::cerr.flush();
  std::vector<pid_t> pids;
  for (int w = 0; w < workers && !pending.empty(); ++w) {
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("cannot start a worker process");
    if (pid == 0) {
      std::ofstream part(part_file(o.results, w), std::ios::app);
      for (std::size_t i = std::size_t(w); i < pending.size(); i += std::size_t(workers)) {
        part << run_one(*pending[i]).dump() << '\n';
        part.flush();
      }
      part.close();
      std::_Exit(0);
    }
    pids.push_back(pid);
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t last_shown = std::size_t(-1);
  for (std::size_t alive = pids.size(); alive > 0;) {
    for (pid_t& pid : pids) {
      if (pid <= 0) continue;
      int status = 0;
      if (waitpid(pid, &status, WNOHANG) == pid) {
        if (WIFSIGNALED(status))
          std::cerr << "[" << o.label << "] a worker was killed by signal " << WTERMSIG(status)
                    << "; its remaining jobs are not done\n";
        else if (WEXITSTATUS(status) != 0)
          std::cerr << "[" << o.label << "] a worker exited with status " << WEXITSTATUS(status) << "\n";
        pid = 0;
        --alive;
      }
    }
    std::size_t finished = 0;
    for (int w = 0; w < workers; ++w) finished += count_lines(part_file(o.results, w));
    if (!o.quiet && finished != last_shown) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta = finished > 0 ? s / double(finished) * double(pending.size() - finished) : 0.0;
      std::cerr << "[" << o.label << "] " << finished << "/" << pending.size() << " ("
                << (100 * finished / std::max<std::size_t>(1, pending.size())) << "%), " << int(s) << " s"
                << (finished > 0 && finished < pending.size() ? ", ETA " + std::to_string(int(eta)) + " s" : "")
                << "\n";
      last_shown = finished;
    }
    if (alive > 0) std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  for (int w = 0; w < workers; ++w) absorb(part_file(o.results, w));
  // Jobs whose worker died are reported but not stored, so that a rerun tries them again.
  std::vector<nlohmann::json> stored, rows;
  for (const Job& j : jobs) {
    auto it = done.find(j.key);
    if (it != done.end()) {
      stored.push_back(it->second);
      rows.push_back(it->second);
    } else {
      rows.push_back({{"key", j.key}, {"ok", false}, {"error", "the worker process ended before this job finished"}});
    }
  }
  write_rows(o.results, stored);
  for (int w = 0; w < workers; ++w) fs::remove(part_file(o.results, w));
  return rows;
}

}  // namespace aisketch
