#include "experiments/sweep/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include <spdlog/sinks/stdout_sinks.h>

namespace trussmorph::experiments {

namespace {

std::string duration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  if (s < 60) return std::to_string(s) + " s";
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  return text;
}

}  // namespace

ProgressMode progressMode(bool quiet) {
  if (quiet) return ProgressMode::quiet;
  return ::isatty(STDERR_FILENO) ? ProgressMode::terminal : ProgressMode::log;
}

SweepProgress::SweepProgress(std::size_t total, std::size_t resumed, ProgressMode mode, double intervalSeconds)
    : total_(total), resumed_(resumed), mode_(mode), interval_(intervalSeconds) {
  if (mode_ == ProgressMode::log) {
    log_ = std::make_shared<spdlog::logger>("sweep", std::make_shared<spdlog::sinks::stderr_sink_mt>());
    log_->set_level(spdlog::level::info);
  }
}

std::string SweepProgress::line() const {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  std::string text = std::to_string(resumed_ + done_) + "/" + std::to_string(total_) + " runs, " +
                     std::to_string(failed_) + " failed, " + duration(elapsed) + " elapsed";
  const std::size_t left = total_ - resumed_ - done_;
  if (done_ > 0 && left > 0) text += ", ETA " + duration(elapsed / static_cast<double>(done_) * static_cast<double>(left));
  if (resumed_ > 0) text += " (" + std::to_string(resumed_) + " resumed)";
  return text;
}

void SweepProgress::report(bool final) {
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (mode_ == ProgressMode::terminal && (final || since >= 0.1)) {
    std::fprintf(stderr, "\r[sweep] %s\033[K%s", line().c_str(), final ? "\n" : "");
    std::fflush(stderr);
    last_ = now;
  } else if (mode_ == ProgressMode::log && (final || since >= interval_)) {
    log_->info("{}{}", final ? "done: " : "", line());
    last_ = now;
  }
}

void SweepProgress::runFinished(bool failed) {
  const std::lock_guard lock(mutex_);
  ++done_;
  if (failed) ++failed_;
  report(false);
}

void SweepProgress::finish() {
  const std::lock_guard lock(mutex_);
  report(true);
}

}  // namespace trussmorph::experiments
