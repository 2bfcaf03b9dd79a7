#include "bench/child.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace trussmorph::bench {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double processCpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double cpuOf(const rusage& usage) {
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// Child → parent message: a status byte, then either the wall and CPU times, a count and the
// values, or an error text up to the end of the pipe.
constexpr char kOk = 'k';
constexpr char kError = 'e';

void writeAll(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) _exit(3);
    p += n;
    size -= static_cast<std::size_t>(n);
  }
}

[[noreturn]] void childMain(int fd, const std::function<std::vector<double>()>& work) {
  try {
    const double cpuStart = processCpuSeconds();
    const auto start = Clock::now();
    const std::vector<double> values = work();
    const double times[2] = {secondsSince(start), processCpuSeconds() - cpuStart};
    const std::size_t count = values.size();
    writeAll(fd, &kOk, 1);
    writeAll(fd, times, sizeof times);
    writeAll(fd, &count, sizeof count);
    writeAll(fd, values.data(), count * sizeof(double));
    _exit(0);
  } catch (const std::exception& e) {
    writeAll(fd, &kError, 1);
    writeAll(fd, e.what(), std::strlen(e.what()));
    _exit(1);
  }
}

void flushAll() {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
}

pid_t forkOrThrow() {
  flushAll();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  return pid;
}

// Reads the pipe until EOF or the deadline; false when the deadline passed first.
bool readUntil(int fd, Clock::time_point deadline, std::string& bytes) {
  char buffer[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return false;
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1'000'000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
}

// Waits for the child, killing it first when `kill` is set; fills the end state and peak RSS and
// returns the child's CPU time.
double reap(pid_t pid, bool kill, ChildRun& run) {
  if (kill) ::kill(pid, SIGKILL);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  run.peakRssKiB = usage.ru_maxrss;
  if (kill) {
    run.end = ChildEnd::timedOut;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    run.end = ChildEnd::finished;
  } else {
    run.end = ChildEnd::failed;
    if (run.error.empty()) {
      run.error = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                    : "killed by signal " + std::to_string(WTERMSIG(status));
    }
  }
  return cpuOf(usage);
}

void decode(const std::string& bytes, ChildRun& run) {
  if (bytes.empty()) return;
  if (bytes[0] == kError) {
    run.error = bytes.substr(1);
    return;
  }
  std::size_t at = 1;
  std::size_t count = 0;
  double times[2] = {0, 0};
  if (bytes.size() < at + sizeof times + sizeof count) return;
  std::memcpy(times, bytes.data() + at, sizeof times);
  at += sizeof times;
  std::memcpy(&count, bytes.data() + at, sizeof count);
  at += sizeof count;
  if (bytes.size() != at + count * sizeof(double)) return;
  run.wallSeconds = times[0];
  run.cpuSeconds = times[1];
  run.values.resize(count);
  std::memcpy(run.values.data(), bytes.data() + at, count * sizeof(double));
}

}  // namespace

ChildRun runInChild(const std::function<std::vector<double>()>& work, double limitSeconds) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = forkOrThrow();
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], work);
  }
  ::close(fds[1]);
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limitSeconds));
  std::string bytes;
  const bool done = readUntil(fds[0], deadline, bytes);
  ::close(fds[0]);
  ChildRun run;
  decode(bytes, run);
  reap(pid, !done, run);
  return run;
}

ChildRun runCommand(const std::vector<std::string>& argv, double limitSeconds) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const auto start = Clock::now();
  const pid_t pid = forkOrThrow();
  if (pid == 0) {
    ::close(fds[0]);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    ::execv(args[0], args.data());
    _exit(127);
  }
  // The write end stays open in the command only, so EOF on the pipe means the command ended.
  ::close(fds[1]);
  const auto deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limitSeconds));
  std::string ignored;
  const bool done = readUntil(fds[0], deadline, ignored);
  ::close(fds[0]);
  ChildRun run;
  run.cpuSeconds = reap(pid, !done, run);
  run.wallSeconds = secondsSince(start);
  return run;
}

long baselineRssKiB() { return runInChild([] { return std::vector<double>{}; }, 60).peakRssKiB; }

}  // namespace trussmorph::bench
