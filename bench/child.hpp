// Isolated measurement: one case runs in a forked child (or as a command) under a time limit.
//   ChildRun r = runInChild([&] { return std::vector<double>{double(work())}; }, 60.0);
//   if (r.end == ChildEnd::finished) use(r.wallSeconds, r.peakRssKiB, r.values);
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace trussmorph::bench {

enum class ChildEnd { finished, failed, timedOut };

struct ChildRun {
  ChildEnd end = ChildEnd::failed;
  double wallSeconds = 0;   // the work alone (runInChild) or the whole command (runCommand)
  double cpuSeconds = 0;    // CPU time (user + system) over the same span; less sensitive to a busy machine
  long peakRssKiB = 0;      // the child's ru_maxrss from wait4, also when it was killed
  std::vector<double> values;  // what the work returned
  std::string error;        // why it failed: the exception's message or the exit status
};

// Forks; the child times `work` (steady clock and process CPU clock) and sends back its values. The child starts
// from a copy of this process, so inputs built before the call are outside the timed region and
// its peak RSS includes this process's resident pages at the fork (see baselineRssKiB). Past
// `limitSeconds` the child is killed and the run ends timedOut.
ChildRun runInChild(const std::function<std::vector<double>()>& work, double limitSeconds);

// Runs argv[0] (a path) with stdout and stderr sent to /dev/null; failed unless it exits 0.
ChildRun runCommand(const std::vector<std::string>& argv, double limitSeconds);

// The peak RSS of a child that does nothing: what every runInChild figure starts from.
long baselineRssKiB();

}  // namespace trussmorph::bench
