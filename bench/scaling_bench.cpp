#include "bench/scaling_bench.hpp"

#include <cstdio>
#include <iostream>
#include <map>

#include "agents/executor.hpp"
#include "bench/pairs.hpp"
#include "bench/repeat.hpp"
#include "planning/planner.hpp"

namespace trussmorph::bench {

namespace {

struct Run {
  bool ok = false;
  double makespan = 0;
  double bound = 0;
  double wall = 0;
  std::string status;
};

std::string formatted(const char* format, double a, double b = 0, double c = 0) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

// Seconds one simulation may take in a full run: K = 256 on the 10k box pair takes minutes since
// 72a138f put all its robots to work (docs/simulator.md "Known limits").
constexpr double kFullBudget = 1200;

class ScalingBench {
 public:
  explicit ScalingBench(const BenchConfig& config)
      : config_(config),
        result_{Table("scaling: makespan by robots K, every policy in one run (default timing, seed 0, self-check on)",
                      {"pair", "moves", "policy", "robots", "makespan_s", "lower_bound_s", "efficiency", "speedup",
                       "wall_s", "status"}),
                {}} {}

  PartResult run() {
    std::vector<BenchPair> builtins = builtinPairs();
    if (config_.quick) builtins.resize(2);
    const std::vector<int> small = config_.quick ? std::vector<int>{1, 2, 4, 8} : std::vector<int>{1, 2, 4, 8, 16, 32};
    for (const BenchPair& pair : builtins) runPair(pair, small, small);
    if (!config_.quick) {
      runPair(benchPairs(1000).front(), small, small);
      runPair(benchPairs(10000).front(), {1, 2, 4, 8, 16, 32, 64, 128, 256}, {1, 16, 64});
    }
    targets(builtins);
    return std::move(result_);
  }

 private:
  // Simulates in a child, once: a simulation is deterministic.
  Run simulateOnce(const planning::Plan& plan, const agents::DispatchPolicyEntry& policy, int robots) {
    const Repeated r = repeatInChildren(
        [&] {
          agents::SimOptions options;
          options.robots = robots;
          options.policy = &policy;
          const agents::SimResult s = agents::simulate(plan, options);
          return std::vector<double>{s.makespan, s.bound.seconds, static_cast<double>(s.status)};
        },
        Budget{1, config_.quick ? 30.0 : kFullBudget, 1});
    Run run;
    if (!r.ok()) {
      run.status = r.why();
      if (r.end == ChildEnd::failed) result_.failures.push_back("scaling: " + std::string(policy.name) + " K=" + std::to_string(robots) + ": " + r.why());
      return run;
    }
    const auto status = static_cast<agents::SimStatus>(static_cast<int>(r.values[2]));
    run.status = std::string(agents::toString(status));
    run.ok = status == agents::SimStatus::completed;
    if (status == agents::SimStatus::violation) result_.failures.push_back("scaling: rule violation, " + std::string(policy.name));
    run.makespan = r.values[0];
    run.bound = r.values[1];
    run.wall = r.wall.median;
    return run;
  }

  // Every policy at `robots`; the policies other than the default only at `others`.
  void runPair(const BenchPair& pair, const std::vector<int>& robots, const std::vector<int>& others) {
    const planning::PlanOutcome out = planning::plan(pair.source, pair.target, planning::PlanOptions{});
    if (out.status != planning::PlanStatus::ok) {
      result_.failures.push_back("scaling: no plan for " + pair.name() + ": " + out.reason);
      return;
    }
    for (const agents::DispatchPolicyEntry& policy : agents::dispatchPolicies()) {
      const bool main = &policy == &agents::defaultDispatchPolicy();
      for (int k : main ? robots : others) {
        std::cerr << "scaling: " << pair.name() << ", " << policy.name << ", K = " << k << "\n";
        const Run r = simulateOnce(out.plan, policy, k);
        runs_[{pair.name(), std::string(policy.name)}][k] = r;
        const Run& single = runs_[{pair.name(), std::string(policy.name)}][1];
        result_.table.add({Cell::of(pair.name()), Cell::integer(static_cast<long long>(out.plan.moves.size())),
                           Cell::of(std::string(policy.name)), Cell::integer(k),
                           r.ok ? Cell::number(r.makespan, 0) : Cell::of(""), r.ok ? Cell::number(r.bound, 0) : Cell::of(""),
                           r.ok ? Cell::number(r.bound / r.makespan, 2) : Cell::of(""),
                           r.ok && single.ok ? Cell::number(single.makespan / r.makespan, 2) : Cell::of(""),
                           Cell::number(r.wall, 2), Cell::of(r.status)});
      }
    }
  }

  // The worst doubling K -> 2K (K < 64) of a policy over the pairs: (lengthening, where).
  std::pair<double, std::string> worstDoubling(const std::string& policy) const {
    std::pair<double, std::string> worst{-1, ""};
    for (const auto& [key, byK] : runs_) {
      if (key.second != policy) continue;
      for (const auto& [k, r] : byK) {
        const auto next = byK.find(2 * k);
        if (k >= 64 || next == byK.end() || !r.ok || !next->second.ok) continue;
        const double longer = next->second.makespan / r.makespan - 1;
        if (longer > worst.first) worst = {longer, key.first + " K=" + std::to_string(k) + "->" + std::to_string(2 * k)};
      }
    }
    return worst;
  }

  double speedup(const std::string& pair, const std::string& policy, int k) const {
    const auto found = runs_.find({pair, policy});
    if (found == runs_.end()) return 0;
    const auto one = found->second.find(1);
    const auto at = found->second.find(k);
    if (one == found->second.end() || at == found->second.end() || !one->second.ok || !at->second.ok) return 0;
    return one->second.makespan / at->second.makespan;
  }

  void targets(const std::vector<BenchPair>& builtins) {
    for (const agents::DispatchPolicyEntry& policy : agents::dispatchPolicies()) {
      const std::string name(policy.name);
      const auto [longer, where] = worstDoubling(name);
      double sum = 0;
      for (const BenchPair& pair : builtins) sum += speedup(pair.name(), name, 8);
      const double mean = sum / static_cast<double>(builtins.size());
      result_.table.note(name + ": worst doubling " + formatted("%+.2f %%", 100 * longer) + " (" + where +
                         "; target <= +0.5 %: " + (longer <= 0.005 ? "holds" : "does not hold") + "); mean T(1)/T(8) over the " +
                         std::to_string(builtins.size()) + " built-in pairs " + formatted("%.2fx", mean) +
                         " (target >= 3.5x: " + (mean >= 3.5 ? "holds" : "does not hold") + ")");
    }
    if (config_.quick) return;
    const std::string big = benchPairs(10000).front().name();
    const std::string main(agents::defaultDispatchPolicy().name);
    std::string line = main + " on " + big + ":";
    for (const auto& [k, target] : std::vector<std::pair<int, double>>{{16, 12}, {64, 30}, {256, 50}}) {
      const double s = speedup(big, main, k);
      line += formatted(" T(1)/T(%g) %.1fx", k, s) + formatted(" (>= %gx: ", target) + (s >= target ? "holds)" : "does not hold)");
    }
    const auto found = runs_.find({big, main});
    if (found != runs_.end() && found->second.count(256)) {
      const Run& r = found->second.at(256);
      line += r.ok ? formatted("; K = 256 simulated in %.1f s wall (< 60 s: ", r.wall) + (r.wall < 60 ? "holds)" : "does not hold)")
                   : "; K = 256 did not complete (" + r.status + "; < 60 s: does not hold)";
    }
    result_.table.note(line);
  }

  const BenchConfig& config_;
  PartResult result_;
  std::map<std::pair<std::string, std::string>, std::map<int, Run>> runs_;  // (pair, policy) -> K -> run
};

}  // namespace

PartResult benchScaling(const BenchConfig& config) { return ScalingBench(config).run(); }

}  // namespace trussmorph::bench
