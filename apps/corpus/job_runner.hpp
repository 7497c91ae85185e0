// Runs independent jobs (one input, or one input × variant) over a pool of worker processes, with
// progress and ETA, appending each finished row to a JSON-lines file so that a killed run resumes
// where it stopped: nothing done twice, nothing lost.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aisketch {

struct Job {
  std::string key;                                   // unique; the row's "key"
  std::function<nlohmann::json()> run;               // a row; what it throws becomes {"ok": false, "error": …}
  nlohmann::json fields = nlohmann::json::object();  // set on the row either way (input, variant, …)
};

struct RunnerOptions {
  int workers = 1;
  std::filesystem::path results;  // the JSON-lines file (rows of earlier runs are kept)
  std::string label = "run";
  bool quiet = false;
};

// Rows of every job (earlier ones read back from `results`), in job order; each row has "key", "ok"
// and "peak_rss_mb" (the worker's peak resident memory when the row was written).
std::vector<nlohmann::json> run_jobs(const std::vector<Job>& jobs, const RunnerOptions& options);

// Complete rows of a JSON-lines file (a torn last line from a killed run is ignored).
std::vector<nlohmann::json> read_rows(const std::filesystem::path& file);

// The row for one job in this process (used by each worker and by MPI ranks).
nlohmann::json run_one(const Job& job);

// Rewrites `file` atomically with these rows.
void write_rows(const std::filesystem::path& file, const std::vector<nlohmann::json>& rows);

}  // namespace aisketch
