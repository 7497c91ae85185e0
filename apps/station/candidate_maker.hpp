// Photo → the candidate portraits a station user picks from: one sketch per style, each planned into
// checked G-code with its drawing time and a preview. CandidateWorkers runs it over the job store's
// uploads on a few threads, which plan in parallel and share one portrait pipeline (portrait_queue.hpp).
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "apps/pipeline/plan_flags.hpp"
#include "apps/pipeline/portrait_outputs.hpp"
#include "apps/station/job_store.hpp"
#include "apps/station/portrait_queue.hpp"

namespace aisketch {

struct CandidateSettings {
  PortraitFlags portrait;  // portrait.alternatives is the number of candidates
  PlanFlags plan;
  double preview_px_per_mm = 3.0;
};

struct MadeCandidates {
  std::vector<Candidate> candidates;  // those within the robot's limits, renumbered 1…
  bool universal = false;
};

class CandidateMaker {
 public:
  // Starts loading the portrait pipeline on its queue's thread and returns at once.
  explicit CandidateMaker(const CandidateSettings& settings);
  ~CandidateMaker();
  // Throws InputError when the photo cannot be used or no candidate can be drawn. `time_budget_s`: the
  // user's drawing-time choice in seconds on the arm (0: full detail; below 0: settings.plan's).
  // Safe to call from several threads at once.
  MadeCandidates make(const std::string& photo_bytes, double time_budget_s = -1) const;

 private:
  CandidateSettings settings_;
  std::unique_ptr<PortraitQueue> portraits_;
};

class CandidateWorkers {
 public:
  // Re-enqueues the jobs a previous server left synthesizing.
  CandidateWorkers(JobStore& store, const CandidateSettings& settings, int threads);
  ~CandidateWorkers();
  CandidateWorkers(const CandidateWorkers&) = delete;
  CandidateWorkers& operator=(const CandidateWorkers&) = delete;
  void enqueue(const std::string& job);

 private:
  void work();
  JobStore& store_;
  CandidateSettings settings_;
  CandidateMaker maker_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::string> queue_;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace aisketch
