#include "bench/simulator_bench.hpp"

#include <cstdio>
#include <iostream>

#include "agents/executor.hpp"
#include "bench/pairs.hpp"
#include "bench/repeat.hpp"
#include "planning/plan_io.hpp"
#include "planning/planner.hpp"

namespace trussmorph::bench {

namespace {

constexpr int kRobotCounts[] = {1, 4, 16, 64};

std::vector<double> simulateOnce(const planning::Plan& plan, int robots) {
  agents::SimOptions options;
  options.robots = robots;
  options.policy = agents::findDispatchPolicy("window");
  const agents::SimResult r = agents::simulate(plan, options);
  return {static_cast<double>(r.events), r.makespan, static_cast<double>(r.status), static_cast<double>(r.movesDone)};
}

class SimulatorBench {
 public:
  explicit SimulatorBench(const BenchConfig& config)
      : config_(config),
        result_{Table("simulator: window dispatch, self-check on (the defaults but the policy)",
                      {"pair", "bars", "moves", "robots", "runs", "wall_s", "cpu_s", "events", "events_per_cpu_s",
                       "makespan_s", "status"}),
                {}} {}

  PartResult run() {
    const std::vector<int> sizes = config_.quick ? std::vector<int>{100} : std::vector<int>{1000, 10000};
    for (int size : sizes) runPair(benchPairs(size).front());
    result_.table.note("target: K = 64 on the ~10,000-bar pair < 30 s wall (one core)");
    return std::move(result_);
  }

 private:
  double limitSeconds() const { return config_.quick ? 30 : 120; }

  struct Planned {
    std::optional<planning::Plan> plan;
    std::string why;      // when there is no plan
    bool failed = false;  // planning broke (rather than ran out of time)
  };

  // Plans in a child (bounded like everything else), which hands the plan over as a plan file.
  Planned planFor(const BenchPair& pair) {
    const std::string path = config_.outDir + "/plan-" + pair.family + "-" + std::to_string(pair.nominalBars) + ".json";
    const ChildRun planned = runInChild(
        [&] {
          const planning::PlanOutcome out = planning::plan(pair.source, pair.target, planning::PlanOptions{});
          if (out.status != planning::PlanStatus::ok) throw std::runtime_error("no plan: " + out.reason);
          planning::writePlan(out.plan, path);
          return std::vector<double>{};
        },
        config_.quick ? 30 : 600);
    if (planned.end == ChildEnd::finished) return {planning::readPlan(path), "", false};
    if (planned.end == ChildEnd::failed) return {std::nullopt, "planning failed: " + planned.error, true};
    char text[64];
    std::snprintf(text, sizeof text, "planning exceeded %g s", config_.quick ? 30.0 : 600.0);
    return {std::nullopt, text, false};
  }

  void runPair(const BenchPair& pair) {
    const Planned planned = planFor(pair);
    const std::optional<planning::Plan>& plan = planned.plan;
    const Cell name = Cell::of(pair.name());
    const Cell bars = Cell::integer(static_cast<long long>(pair.bars()));
    if (!plan) {
      if (planned.failed) result_.failures.push_back("simulator " + pair.name() + ": " + planned.why);
      result_.table.note(pair.name() + ": " + planned.why + ", no simulation");
      result_.table.add({name, bars, Cell::of(""), Cell::of("all"), Cell::integer(0), Cell::of(planned.why)});
      return;
    }
    const Cell moves = Cell::integer(static_cast<long long>(plan->moves.size()));
    for (int robots : kRobotCounts) {
      std::cerr << "simulator: " << pair.name() << ", K = " << robots << "\n";
      const Repeated r = repeatInChildren([&] { return simulateOnce(*plan, robots); },
                                          Budget{config_.repetitions, limitSeconds(), config_.quick ? 3.0 : 60.0});
      if (!r.ok()) {
        if (r.end == ChildEnd::failed) result_.failures.push_back("simulator " + pair.name() + " K=" + std::to_string(robots) + ": " + r.why());
        result_.table.add({name, bars, moves, Cell::integer(robots), Cell::integer(r.runs), Cell::of(r.why()), Cell::of(""),
                           Cell::of(""), Cell::of(""), Cell::of(""), Cell::of(r.why())});
        if (r.end == ChildEnd::timedOut) {
          result_.table.note(pair.name() + ", K = " + std::to_string(robots) + ": " + r.why() + " (killed; not repeated)");
        }
        continue;
      }
      const double events = r.values[0];
      const auto status = static_cast<agents::SimStatus>(static_cast<int>(r.values[2]));
      if (status == agents::SimStatus::violation) {
        result_.failures.push_back("simulator " + pair.name() + " K=" + std::to_string(robots) + ": rule violation");
      }
      result_.table.add({name, bars, moves, Cell::integer(robots), Cell::integer(r.runs), Cell::spread(r.wall, 3),
                         Cell::spread(r.cpu, 3), Cell::integer(static_cast<long long>(events)),
                         Cell::spread(ratesOf(r.cpu, events), 0),
                         Cell::number(r.values[1], 1), Cell::of(std::string(agents::toString(status)))});
    }
  }

  const BenchConfig& config_;
  PartResult result_;
};

}  // namespace

PartResult benchSimulator(const BenchConfig& config) { return SimulatorBench(config).run(); }

}  // namespace trussmorph::bench
