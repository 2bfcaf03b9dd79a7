// Sweep progress on stderr: on a terminal one line redrawn in place (done/total, failures,
// elapsed, ETA); otherwise a log line every `interval` seconds and at the end; nothing when quiet.
//   SweepProgress progress(total, resumed, progressMode(quiet), 10.0);
//   progress.runFinished(failed);  ...  progress.finish();
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <mutex>
#include <string>

#include <spdlog/logger.h>

namespace trussmorph::experiments {

enum class ProgressMode { quiet, terminal, log };
// quiet when asked, terminal when stderr is a TTY, log otherwise.
ProgressMode progressMode(bool quiet);

class SweepProgress {
 public:
  // `total` runs in this sweep (or shard), `resumed` of them already done before this process.
  SweepProgress(std::size_t total, std::size_t resumed, ProgressMode mode, double intervalSeconds);
  void runFinished(bool failed);  // thread-safe
  void finish();
  // "37/120 runs, 2 failed, 12 s elapsed, ETA 27 s"
  std::string line() const;

 private:
  using Clock = std::chrono::steady_clock;
  void report(bool final);

  std::size_t total_;
  std::size_t resumed_;
  std::size_t done_ = 0;  // in this process
  std::size_t failed_ = 0;
  ProgressMode mode_;
  double interval_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
  std::shared_ptr<spdlog::logger> log_;
  mutable std::mutex mutex_;
};

}  // namespace trussmorph::experiments
