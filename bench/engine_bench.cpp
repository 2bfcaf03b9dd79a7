#include "bench/engine_bench.hpp"

#include <chrono>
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

// Fills the queue and warms it up for as many events as are pending, then times `events` steps.
std::vector<double> timeHold(const std::vector<double>& delays, std::size_t pending, std::size_t events) {
  HoldModel model;
  model.delays = &delays;
  for (std::size_t i = 0; i < pending; ++i) model.hold();
  for (std::size_t i = 0; i < pending; ++i) model.sim.step();
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < events; ++i) model.sim.step();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {seconds, static_cast<double>(model.sim.pending())};
}

}  // namespace

PartResult benchEngine(const BenchConfig& config) {
  PartResult result{Table("engine: hold model (pop one event, schedule one at now + Exp(1))",
                          {"pending", "events_timed", "runs", "events_per_s", "ns_per_event"}),
                    {}};
  const std::vector<double> delays = exponentialDelays();
  const std::size_t events = config.quick ? 200'000 : 5'000'000;
  for (std::size_t pending : {std::size_t{10}, std::size_t{1'000}, std::size_t{100'000}}) {
    const Repeated r = repeatInChildren([&] { return timeHold(delays, pending, events); },
                                        Budget{config.repetitions, 120, 60}, [](const ChildRun& run) { return run.values[0]; });
    if (!r.ok()) {
      result.failures.push_back("engine, " + std::to_string(pending) + " pending: " + r.why());
      result.table.add({Cell::integer(static_cast<long long>(pending)), Cell::integer(static_cast<long long>(events)),
                        Cell::integer(r.runs), Cell::of(r.why())});
      continue;
    }
    if (r.values[1] != static_cast<double>(pending)) {
      result.failures.push_back("engine: the hold model lost events at " + std::to_string(pending) + " pending");
    }
    const double count = static_cast<double>(events);
    result.table.add({Cell::integer(static_cast<long long>(pending)), Cell::integer(static_cast<long long>(events)),
                      Cell::integer(r.runs), Cell::spread(ratesOf(r.seconds, count), 0),
                      Cell::spread(scaled(r.seconds, 1e9 / count), 1)});
  }
  result.table.note("target: >= 10,000,000 events/s at 1,000 pending (one core)");
  return result;
}

}  // namespace trussmorph::bench
