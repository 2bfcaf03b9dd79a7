#include "bench/engine_bench.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "bench/repeat.hpp"
#include "engine/simulation.hpp"

namespace trussmorph::bench {

namespace {

// The delays, drawn once before the timed loop: exponential with mean 1, cycled through.
constexpr std::size_t kDelayCount = 1 << 16;

std::vector<double> exponentialDelays() {
  std::mt19937_64 random(20240605);
  std::exponential_distribution<double> delay(1.0);
  std::vector<double> delays(kDelayCount);
  for (double& d : delays) d = delay(random);
  return delays;
}

// Every fired event schedules one more at now + delay, so the pending count stays constant.
struct HoldModel {
  engine::Simulation sim;
  const std::vector<double>* delays = nullptr;
  std::size_t next = 0;

  void hold() {
    const double d = (*delays)[next++ % kDelayCount];
    sim.schedule(d, [this] { hold(); });
  }
};

}  // namespace

PartResult benchEngine(const BenchConfig& config) {
  PartResult result{Table("engine: hold model (pop one event, schedule one at now + Exp(1))",
                          {"pending", "events_timed", "runs", "events_per_s", "events_per_cpu_s", "cpu_ns_per_event"}),
                    {}};
  const std::vector<double> delays = exponentialDelays();
  const std::size_t events = config.quick ? 200'000 : 5'000'000;
  for (std::size_t pending : {std::size_t{10}, std::size_t{1'000}, std::size_t{100'000}}) {
    // Filled here, outside the timed region; every child steps its own copy.
    HoldModel model;
    model.delays = &delays;
    for (std::size_t i = 0; i < pending; ++i) model.hold();
    const Repeated r = repeatInChildren(
        [&] {
          for (std::size_t i = 0; i < events; ++i) model.sim.step();
          return std::vector<double>{static_cast<double>(model.sim.pending())};
        },
        Budget{config.repetitions, 120, 60});
    const Cell first = Cell::integer(static_cast<long long>(pending));
    const Cell timed = Cell::integer(static_cast<long long>(events));
    if (!r.ok()) {
      result.failures.push_back("engine, " + std::to_string(pending) + " pending: " + r.why());
      result.table.add({first, timed, Cell::integer(r.runs), Cell::of(r.why())});
      continue;
    }
    if (r.values[0] != static_cast<double>(pending)) {
      result.failures.push_back("engine: the hold model lost events at " + std::to_string(pending) + " pending");
    }
    const double count = static_cast<double>(events);
    result.table.add({first, timed, Cell::integer(r.runs), Cell::spread(ratesOf(r.wall, count), 0),
                      Cell::spread(ratesOf(r.cpu, count), 0), Cell::spread(scaled(r.cpu, 1e9 / count), 1)});
  }
  result.table.note("target: >= 10,000,000 events/s at 1,000 pending (one core)");
  return result;
}

}  // namespace trussmorph::bench
