#include "engine/simulation.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using trussmorph::engine::EventHandle;
using trussmorph::engine::Observer;
using trussmorph::engine::Simulation;
using trussmorph::engine::Time;
using Catch::Matchers::Contains;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
const double quietNaN = std::numeric_limits<double>::quiet_NaN();

// The what() of the std::invalid_argument that f throws; fails the test if it throws nothing else.
template <class F>
std::string invalidArgumentMessage(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  FAIL("expected std::invalid_argument");
  return {};
}

// Records every observer call as text, e.g. "advance 0->1.5", "fired 1.5 #2", "finished 3".
class RecordingObserver : public Observer {
 public:
  explicit RecordingObserver(const Simulation* sim = nullptr) : sim_(sim) {}
  void onTimeAdvanced(Time from, Time to) override {
    log("advance " + text(from) + "->" + text(to));
    if (sim_ != nullptr) nowAtAdvance.push_back(sim_->now());
  }
  void onEventFired(Time time, std::uint64_t sequence) override {
    log("fired " + text(time) + " #" + std::to_string(sequence));
  }
  void onRunFinished(Time time) override { log("finished " + text(time)); }

  std::vector<std::string> calls;
  std::vector<Time> nowAtAdvance;

 private:
  static std::string text(Time t) {
    std::ostringstream out;
    out << t;
    return out.str();
  }
  void log(std::string call) { calls.push_back(std::move(call)); }
  const Simulation* sim_;
};

// A deterministic workload: chains of events that reschedule themselves with delays drawn from
// the workload's own generator, in steps of 0.5 s so that times collide. Records each firing.
class Chains {
 public:
  Chains(Simulation& sim, std::uint64_t seed, int chains, int length)
      : sim_(sim), rng_(seed), length_(length) {
    for (int c = 0; c < chains; ++c) sim_.schedule(0.5 * (c % 3), [this, c] { fire(c, 0); });
  }
  Chains(const Chains&) = delete;
  Chains& operator=(const Chains&) = delete;

  std::vector<std::string> trace;

 private:
  void fire(int chain, int hop) {
    std::ostringstream entry;
    entry << sim_.now() << " chain " << chain << " hop " << hop;
    trace.push_back(entry.str());
    if (hop + 1 < length_) {
      const double delay = static_cast<double>(rng_() % 4) * 0.5;
      sim_.schedule(delay, [this, chain, hop] { fire(chain, hop + 1); });
    }
  }

  Simulation& sim_;
  std::mt19937_64 rng_;
  int length_;
};

// The firing trace and the observer's calls of one workload run alone to completion.
std::pair<std::vector<std::string>, std::vector<std::string>> runAlone(std::uint64_t seed) {
  Simulation sim;
  RecordingObserver observer;
  sim.addObserver(observer);
  Chains chains(sim, seed, 5, 40);
  sim.run();
  return {chains.trace, observer.calls};
}

// The reference for the randomized test: a std::map keyed by (time, sequence), sharing no code
// with the kernel. Linear cancel is fine at test sizes.
class ReferenceKernel {
 public:
  using Handle = std::uint64_t;

  Handle schedule(double delay, std::function<void()> handler) {
    const Handle sequence = next_++;
    events_.emplace(std::pair{now_ + delay, sequence}, std::move(handler));
    return sequence;
  }
  bool cancel(Handle handle) {
    for (auto it = events_.begin(); it != events_.end(); ++it) {
      if (it->first.second == handle) {
        events_.erase(it);
        return true;
      }
    }
    return false;
  }
  bool step() {
    if (events_.empty()) return false;
    const auto first = events_.begin();
    now_ = first->first.first;
    auto handler = std::move(first->second);
    events_.erase(first);
    handler();
    return true;
  }
  void runUntil(double t) {
    while (!events_.empty() && events_.begin()->first.first <= t) step();
    now_ = t;
  }
  double now() const { return now_; }
  std::size_t pending() const { return events_.size(); }

 private:
  std::map<std::pair<double, std::uint64_t>, std::function<void()>> events_;
  double now_ = 0.0;
  Handle next_ = 1;
};

// Adapts Simulation to ReferenceKernel's interface.
class KernelUnderTest {
 public:
  using Handle = EventHandle;
  Handle schedule(double delay, std::function<void()> handler) {
    return sim_.schedule(delay, std::move(handler));
  }
  bool cancel(Handle handle) { return sim_.cancel(handle); }
  bool step() { return sim_.step(); }
  void runUntil(double t) { sim_.runUntil(t); }
  double now() const { return sim_.now(); }
  std::size_t pending() const { return sim_.pending(); }

 private:
  Simulation sim_;
};

// Drives a kernel with random top-level operations and random handler behaviour (schedule
// children, cancel others) from one seeded generator; both kernels see the same decisions
// as long as they fire the same events in the same order. Returns everything observable.
template <class Kernel>
std::vector<std::string> randomTrace(std::uint64_t seed, int operations) {
  Kernel kernel;
  std::mt19937_64 rng(seed);
  std::vector<typename Kernel::Handle> handles;  // by event id, in creation order
  std::vector<std::string> trace;
  const auto chance = [&rng](int percent) { return static_cast<int>(rng() % 100) < percent; };
  const auto delay = [&rng] {
    const auto pick = rng() % 10;
    if (pick < 2) return 0.0;
    if (pick < 8) return static_cast<double>(rng() % 8) * 0.25;  // exact, so times tie often
    return std::uniform_real_distribution<double>(0.0, 3.0)(rng);
  };
  const auto someId = [&]() -> std::size_t {
    if (chance(50)) return handles.size() - 1 - rng() % std::min<std::size_t>(handles.size(), 50);
    return rng() % handles.size();
  };
  const auto cancel = [&] {
    if (handles.empty()) return;
    const std::size_t id = someId();
    trace.push_back("cancel " + std::to_string(id) + " " +
                    (kernel.cancel(handles[id]) ? "true" : "false"));
  };
  std::function<void(double)> spawn = [&](double d) {
    const std::size_t id = handles.size();
    handles.push_back(kernel.schedule(d, [&, id] {
      std::ostringstream entry;
      entry << std::setprecision(17) << "fire " << id << " at " << kernel.now();
      trace.push_back(entry.str());
      if (chance(40)) spawn(delay());
      if (chance(15)) spawn(delay());
      if (chance(15)) cancel();
    }));
  };

  for (int op = 0; op < operations; ++op) {
    const auto pick = rng() % 100;
    if (pick < 35) {
      spawn(delay());
    } else if (pick < 50) {
      cancel();
    } else if (pick < 52) {
      for (int i = 0; i < 60; ++i) spawn(100.0 + delay());  // far future, mostly cancelled below
    } else if (pick < 54) {
      for (int i = 0; i < 60; ++i) cancel();
    } else if (pick < 85) {
      trace.push_back(kernel.step() ? "step" : "step none");
    } else {
      kernel.runUntil(kernel.now() + static_cast<double>(rng() % 6) * 0.25);
    }
    std::ostringstream state;
    state << std::setprecision(17) << "now " << kernel.now() << " pending " << kernel.pending();
    trace.push_back(state.str());
  }
  while (kernel.step()) {
  }
  return trace;
}

}  // namespace

TEST_CASE("events fire in time order whatever order they were scheduled in") {
  Simulation sim;
  std::vector<double> fired;
  for (double t : {3.0, 1.0, 2.5, 0.0, 2.0, 10.0, 0.5}) {
    sim.scheduleAt(t, [&sim, &fired] { fired.push_back(sim.now()); });
  }
  CHECK(sim.run() == 7);
  CHECK(fired == std::vector<double>{0.0, 0.5, 1.0, 2.0, 2.5, 3.0, 10.0});
  CHECK(sim.now() == 10.0);
}

TEST_CASE("events at equal times fire in insertion order") {
  Simulation sim;
  std::vector<int> fired;
  sim.scheduleAt(2.0, [&] { fired.push_back(1); });
  sim.scheduleAt(1.0, [&] { fired.push_back(0); });
  sim.scheduleAt(2.0, [&] { fired.push_back(2); });
  sim.schedule(2.0, [&] { fired.push_back(3); });
  sim.scheduleAt(3.0, [&] { fired.push_back(5); });
  sim.scheduleAt(2.0, [&] { fired.push_back(4); });
  sim.run();
  CHECK(fired == std::vector<int>{0, 1, 2, 3, 4, 5});
}

TEST_CASE("many events at one time fire in insertion order") {
  Simulation sim;
  std::vector<int> fired;
  for (int i = 0; i < 1000; ++i) sim.schedule(1.0, [&fired, i] { fired.push_back(i); });
  sim.run();
  REQUIRE(fired.size() == 1000);
  for (int i = 0; i < 1000; ++i) REQUIRE(fired[static_cast<std::size_t>(i)] == i);
}

TEST_CASE("a zero delay event scheduled by a handler fires after the events already due then") {
  Simulation sim;
  std::vector<std::string> fired;
  sim.schedule(1.0, [&] {
    fired.push_back("a");
    sim.schedule(0.0, [&] { fired.push_back("a's child"); });
  });
  sim.schedule(1.0, [&] { fired.push_back("b"); });
  sim.schedule(1.0, [&] { fired.push_back("c"); });
  sim.schedule(1.5, [&] { fired.push_back("later"); });
  sim.run();
  CHECK(fired == std::vector<std::string>{"a", "b", "c", "a's child", "later"});
}

TEST_CASE("events scheduled by handlers fire at the handler's time plus their delay") {
  Simulation sim;
  std::vector<double> fired;
  std::function<void()> tick = [&] {
    fired.push_back(sim.now());
    if (fired.size() < 4) sim.schedule(0.25, tick);
  };
  sim.schedule(1.0, tick);
  sim.run();
  CHECK(fired == std::vector<double>{1.0, 1.25, 1.5, 1.75});
}

TEST_CASE("handles carry sequence numbers from 1 and a default handle is invalid") {
  Simulation sim;
  const EventHandle none;
  CHECK_FALSE(none.valid());
  const EventHandle first = sim.schedule(5.0, [] {});
  const EventHandle second = sim.scheduleAt(1.0, [] {});
  CHECK(first.valid());
  CHECK(first.sequence == 1);
  CHECK(second.sequence == 2);
  CHECK(first < second);
  CHECK(first != second);
}

TEST_CASE("step fires one event at a time and returns false when none is pending") {
  Simulation sim;
  int fired = 0;
  sim.schedule(1.0, [&] { ++fired; });
  sim.schedule(2.0, [&] { ++fired; });
  CHECK(sim.step());
  CHECK(fired == 1);
  CHECK(sim.now() == 1.0);
  CHECK(sim.pending() == 1);
  CHECK(sim.step());
  CHECK(fired == 2);
  CHECK(sim.now() == 2.0);
  CHECK_FALSE(sim.step());
  CHECK(sim.now() == 2.0);
  CHECK(sim.eventsFired() == 2);
}

TEST_CASE("run returns how many events it fired and eventsFired accumulates across calls") {
  Simulation sim;
  for (int i = 0; i < 3; ++i) sim.schedule(i, [] {});
  CHECK(sim.run() == 3);
  CHECK(sim.run() == 0);
  sim.schedule(1.0, [&] { sim.schedule(1.0, [] {}); });
  CHECK(sim.run() == 2);
  CHECK(sim.eventsFired() == 5);
  CHECK(sim.empty());
}

TEST_CASE("cancelling a pending event stops it firing and destroys its handler") {
  Simulation sim;
  auto token = std::make_shared<int>(0);
  bool fired = false;
  const EventHandle h = sim.schedule(1.0, [token, &fired] { fired = true; });
  sim.schedule(2.0, [] {});
  REQUIRE(token.use_count() == 2);
  CHECK(sim.cancel(h));
  CHECK(token.use_count() == 1);
  CHECK(sim.run() == 1);
  CHECK_FALSE(fired);
  CHECK(sim.now() == 2.0);
}

TEST_CASE("cancelling a fired, cancelled, unknown or default handle returns false") {
  Simulation sim;
  const EventHandle fired = sim.schedule(1.0, [] {});
  const EventHandle cancelled = sim.schedule(2.0, [] {});
  const EventHandle pending = sim.schedule(3.0, [] {});
  sim.step();
  CHECK_FALSE(sim.cancel(fired));
  CHECK(sim.cancel(cancelled));
  CHECK_FALSE(sim.cancel(cancelled));
  CHECK_FALSE(sim.cancel(EventHandle{}));
  CHECK_FALSE(sim.cancel(EventHandle{99, 0}));
  CHECK_FALSE(sim.cancel(EventHandle{pending.sequence, pending.slot + 1000}));
  CHECK_FALSE(sim.cancel(EventHandle{pending.sequence + 1, pending.slot}));
  CHECK(sim.pending() == 1);
  CHECK(sim.cancel(pending));
  CHECK(sim.empty());
}

TEST_CASE("a handle whose slot was reused by a later event does not cancel that event") {
  Simulation sim;
  const EventHandle first = sim.schedule(1.0, [] {});
  REQUIRE(sim.cancel(first));
  bool laterFired = false;
  const EventHandle later = sim.schedule(1.0, [&] { laterFired = true; });
  REQUIRE(later.slot == first.slot);
  CHECK_FALSE(sim.cancel(first));
  sim.run();
  CHECK(laterFired);
}

TEST_CASE("a handler can cancel a later event, and cancelling itself returns false") {
  Simulation sim;
  EventHandle self;
  EventHandle victim;
  bool victimFired = false;
  bool cancelledSelf = true;
  bool cancelledVictim = false;
  self = sim.schedule(1.0, [&] {
    cancelledSelf = sim.cancel(self);
    cancelledVictim = sim.cancel(victim);
  });
  victim = sim.schedule(1.0, [&] { victimFired = true; });
  CHECK(sim.run() == 1);
  CHECK_FALSE(cancelledSelf);
  CHECK(cancelledVictim);
  CHECK_FALSE(victimFired);
}

TEST_CASE("cancelled events are counted by neither pending nor empty") {
  Simulation sim;
  const EventHandle a = sim.schedule(1.0, [] {});
  const EventHandle b = sim.schedule(2.0, [] {});
  CHECK(sim.pending() == 2);
  sim.cancel(a);
  CHECK(sim.pending() == 1);
  CHECK_FALSE(sim.empty());
  sim.cancel(b);
  CHECK(sim.pending() == 0);
  CHECK(sim.empty());
  CHECK_FALSE(sim.step());
  CHECK(sim.now() == 0.0);
  CHECK(sim.eventsFired() == 0);
}

TEST_CASE("cancelling most of many far-future events leaves the rest firing in order") {
  Simulation sim;
  std::vector<int> fired;
  std::vector<EventHandle> handles;
  for (int i = 0; i < 3000; ++i) {
    handles.push_back(sim.scheduleAt(1000.0 - i % 7, [&fired, i] { fired.push_back(i); }));
  }
  std::vector<int> expected;
  for (int i = 0; i < 3000; ++i) {
    if (i % 10 == 0) continue;
    REQUIRE(sim.cancel(handles[static_cast<std::size_t>(i)]));
  }
  for (int back = 6; back >= 0; --back) {
    for (int i = 0; i < 3000; i += 10) {
      if (i % 7 == back) expected.push_back(i);
    }
  }
  CHECK(sim.pending() == 300);
  CHECK(sim.run() == 300);
  CHECK(fired == expected);
}

TEST_CASE("runUntil fires events at exactly t, leaves later ones and advances now to t") {
  Simulation sim;
  std::vector<double> fired;
  for (double t : {1.0, 2.0, 2.0, 2.0000000000000004, 3.0}) {
    sim.scheduleAt(t, [&sim, &fired] { fired.push_back(sim.now()); });
  }
  CHECK(sim.runUntil(2.0) == 3);
  CHECK(fired == std::vector<double>{1.0, 2.0, 2.0});
  CHECK(sim.now() == 2.0);
  CHECK(sim.pending() == 2);
  CHECK(sim.runUntil(2.5) == 1);
  CHECK(sim.now() == 2.5);
  CHECK(sim.runUntil(2.5) == 0);
  CHECK(sim.runUntil(7.0) == 1);
  CHECK(sim.now() == 7.0);
  CHECK(sim.empty());
}

TEST_CASE("runUntil at now fires what is due now, including zero delay events it schedules") {
  Simulation sim;
  int fired = 0;
  sim.runUntil(1.0);
  sim.schedule(0.0, [&] {
    ++fired;
    sim.schedule(0.0, [&] { ++fired; });
    sim.schedule(0.5, [&] { ++fired; });
  });
  CHECK(sim.runUntil(1.0) == 2);
  CHECK(fired == 2);
  CHECK(sim.pending() == 1);
  CHECK(sim.now() == 1.0);
}

TEST_CASE("events scheduled after runUntil are relative to the new now") {
  Simulation sim;
  sim.runUntil(4.0);
  double firedAt = -1.0;
  sim.schedule(1.0, [&] { firedAt = sim.now(); });
  sim.run();
  CHECK(firedAt == 5.0);
}

TEST_CASE("negative, NaN and infinite delays are rejected naming the value and now") {
  Simulation sim;
  sim.runUntil(2.5);
  const std::string negative = invalidArgumentMessage([&] { sim.schedule(-1.0, [] {}); });
  CHECK_THAT(negative, Contains("schedule") && Contains("delay = -1") && Contains("now = 2.5"));
  const std::string tiny = invalidArgumentMessage([&] { sim.schedule(-1e-300, [] {}); });
  CHECK_THAT(tiny, Contains("delay = -1e-300") && Contains("now = 2.5"));
  CHECK_THAT(invalidArgumentMessage([&] { sim.schedule(quietNaN, [] {}); }),
             Contains("delay must be finite and >= 0") && Contains("delay = nan") &&
                 Contains("now = 2.5"));
  CHECK_THAT(invalidArgumentMessage([&] { sim.schedule(inf, [] {}); }),
             Contains("delay = inf") && Contains("now = 2.5"));
  CHECK_THAT(invalidArgumentMessage([&] { sim.schedule(-inf, [] {}); }),
             Contains("delay = -inf") && Contains("now = 2.5"));
}

TEST_CASE("a delay that makes now plus delay overflow is rejected") {
  Simulation sim;
  sim.runUntil(1e308);
  CHECK_THAT(invalidArgumentMessage([&] { sim.schedule(1e308, [] {}); }),
             Contains("delay = 1e+308") && Contains("now = 1e+308"));
}

TEST_CASE("scheduleAt in the past or at a non-finite time is rejected naming the time and now") {
  Simulation sim;
  sim.runUntil(3.0);
  CHECK_THAT(invalidArgumentMessage([&] { sim.scheduleAt(2.0, [] {}); }),
             Contains("scheduleAt") && Contains("time = 2") && Contains("now = 3"));
  CHECK_THAT(invalidArgumentMessage([&] { sim.scheduleAt(2.9999999999999996, [] {}); }),
             Contains("time = 2.9999999999999996"));
  CHECK_THAT(invalidArgumentMessage([&] { sim.scheduleAt(quietNaN, [] {}); }), Contains("time = nan"));
  CHECK_THAT(invalidArgumentMessage([&] { sim.scheduleAt(inf, [] {}); }), Contains("time = inf"));
  CHECK_NOTHROW(sim.scheduleAt(3.0, [] {}));
}

TEST_CASE("runUntil in the past or at a non-finite time is rejected naming the time and now") {
  Simulation sim;
  sim.scheduleAt(5.0, [] {});
  sim.runUntil(4.0);
  CHECK_THAT(invalidArgumentMessage([&] { sim.runUntil(3.5); }),
             Contains("runUntil") && Contains("time = 3.5") && Contains("now = 4"));
  CHECK_THAT(invalidArgumentMessage([&] { sim.runUntil(quietNaN); }), Contains("time = nan"));
  CHECK_THAT(invalidArgumentMessage([&] { sim.runUntil(inf); }), Contains("time = inf"));
  CHECK(sim.now() == 4.0);
  CHECK(sim.pending() == 1);
}

TEST_CASE("a rejected schedule leaves the simulation as it was") {
  Simulation sim;
  sim.schedule(1.0, [] {});
  CHECK_THROWS_AS(sim.schedule(-1.0, [] {}), std::invalid_argument);
  CHECK_THROWS_AS(sim.scheduleAt(quietNaN, [] {}), std::invalid_argument);
  CHECK(sim.pending() == 1);
  CHECK(sim.schedule(1.0, [] {}).sequence == 2);
}

TEST_CASE("an event scheduled at minus zero fires at time zero in sequence order") {
  Simulation sim;
  std::vector<int> fired;
  sim.scheduleAt(0.0, [&] { fired.push_back(1); });
  sim.scheduleAt(-0.0, [&] { fired.push_back(2); });
  sim.scheduleAt(1e-300, [&] { fired.push_back(4); });
  sim.scheduleAt(0.0, [&] { fired.push_back(3); });
  sim.run();
  CHECK(fired == std::vector<int>{1, 2, 3, 4});
  CHECK_FALSE(std::signbit(sim.now()));
}

TEST_CASE("observers see time advances, fired events and run ends with their arguments") {
  Simulation sim;
  RecordingObserver observer(&sim);
  sim.addObserver(observer);
  sim.scheduleAt(1.5, [] {});
  sim.scheduleAt(1.5, [] {});
  sim.scheduleAt(0.0, [] {});
  sim.scheduleAt(3.0, [] {});
  sim.step();
  CHECK(sim.runUntil(2.0) == 2);
  sim.run();
  CHECK(observer.calls == std::vector<std::string>{
                              "fired 0 #3",
                              "advance 0->1.5", "fired 1.5 #1", "fired 1.5 #2",
                              "advance 1.5->2", "finished 2",
                              "advance 2->3", "fired 3 #4", "finished 3"});
  CHECK(observer.nowAtAdvance == std::vector<Time>{1.5, 2.0, 3.0});
}

TEST_CASE("observers are told of an event before its handler runs") {
  Simulation sim;
  RecordingObserver observer;
  sim.addObserver(observer);
  std::size_t callsSeenByHandler = 0;
  sim.schedule(1.0, [&] { callsSeenByHandler = observer.calls.size(); });
  sim.run();
  CHECK(callsSeenByHandler == 2);
  CHECK(observer.calls.size() == 3);
}

TEST_CASE("a removed observer is no longer called and adding one twice registers it once") {
  Simulation sim;
  RecordingObserver kept;
  RecordingObserver removed;
  sim.addObserver(kept);
  sim.addObserver(kept);
  sim.addObserver(removed);
  sim.schedule(1.0, [] {});
  sim.run();
  sim.removeObserver(removed);
  sim.removeObserver(removed);
  sim.schedule(1.0, [] {});
  sim.run();
  CHECK(kept.calls == std::vector<std::string>{"advance 0->1", "fired 1 #1", "finished 1",
                                               "advance 1->2", "fired 2 #2", "finished 2"});
  CHECK(removed.calls == std::vector<std::string>{"advance 0->1", "fired 1 #1", "finished 1"});
}

TEST_CASE("a handler may add and remove observers") {
  Simulation sim;
  RecordingObserver observer;
  sim.schedule(1.0, [&] { sim.addObserver(observer); });
  sim.schedule(2.0, [&] { sim.removeObserver(observer); });
  sim.schedule(3.0, [] {});
  sim.run();
  CHECK(observer.calls == std::vector<std::string>{"advance 1->2", "fired 2 #2"});
}

TEST_CASE("an observer callback that adds or removes observers gets a logic_error") {
  struct Meddler : Observer {
    Simulation* sim = nullptr;
    Observer* other = nullptr;
    bool add = true;
    void onEventFired(Time, std::uint64_t) override {
      if (add) {
        sim->addObserver(*other);
      } else {
        sim->removeObserver(*this);
      }
    }
  };
  for (bool add : {true, false}) {
    Simulation sim;
    RecordingObserver other;
    Meddler meddler;
    meddler.sim = &sim;
    meddler.other = &other;
    meddler.add = add;
    sim.addObserver(meddler);
    sim.schedule(1.0, [] {});
    CHECK_THROWS_AS(sim.run(), std::logic_error);
    sim.removeObserver(meddler);
    sim.schedule(1.0, [] {});
    CHECK(sim.run() == 1);
    CHECK(other.calls.empty());
  }
}

TEST_CASE("step, run and runUntil called from a handler throw logic_error") {
  Simulation sim;
  int caught = 0;
  sim.schedule(1.0, [&] {
    try {
      sim.step();
    } catch (const std::logic_error& e) {
      if (std::string(e.what()).find("step") != std::string::npos) ++caught;
    }
    try {
      sim.run();
    } catch (const std::logic_error&) {
      ++caught;
    }
    try {
      sim.runUntil(5.0);
    } catch (const std::logic_error&) {
      ++caught;
    }
  });
  sim.schedule(2.0, [] {});
  CHECK(sim.run() == 2);
  CHECK(caught == 3);
}

TEST_CASE("an exception from a handler propagates, the event counts and the simulation goes on") {
  Simulation sim;
  std::vector<int> fired;
  sim.schedule(1.0, [&] {
    fired.push_back(1);
    throw std::runtime_error("boom");
  });
  sim.schedule(2.0, [&] { fired.push_back(2); });
  CHECK_THROWS_WITH(sim.run(), "boom");
  CHECK(sim.eventsFired() == 1);
  CHECK(sim.pending() == 1);
  CHECK(sim.now() == 1.0);
  CHECK(sim.run() == 1);
  CHECK(fired == std::vector<int>{1, 2});
}

TEST_CASE("pending handlers are destroyed with their simulation") {
  auto token = std::make_shared<int>(0);
  {
    Simulation sim;
    sim.schedule(1.0, [token] {});
    sim.schedule(2.0, [token] {});
    REQUIRE(token.use_count() == 3);
  }
  CHECK(token.use_count() == 1);
}

TEST_CASE("a moved simulation keeps its time, pending events and counts") {
  Simulation original;
  std::vector<int> fired;
  original.schedule(1.0, [&] { fired.push_back(1); });
  const EventHandle second = original.schedule(2.0, [&] { fired.push_back(2); });
  original.schedule(3.0, [&] { fired.push_back(3); });
  original.step();
  Simulation moved(std::move(original));
  CHECK(moved.now() == 1.0);
  CHECK(moved.pending() == 2);
  CHECK(moved.cancel(second));
  Simulation assigned;
  assigned = std::move(moved);
  CHECK(assigned.run() == 1);
  CHECK(assigned.eventsFired() == 2);
  CHECK(fired == std::vector<int>{1, 3});
}

TEST_CASE("two simulations interleaved step by step give the same results as run separately") {
  const auto [aloneA, callsA] = runAlone(1);
  const auto [aloneB, callsB] = runAlone(2);
  REQUIRE(aloneA.size() == 200);
  REQUIRE(aloneA != aloneB);  // the workloads differ, so a mix-up would show

  Simulation a;
  Simulation b;
  RecordingObserver observerA;
  RecordingObserver observerB;
  a.addObserver(observerA);
  b.addObserver(observerB);
  Chains chainsA(a, 1, 5, 40);
  Chains chainsB(b, 2, 5, 40);
  bool more = true;
  while (more) {
    more = a.step();
    more = b.step() || more;
    more = b.step() || more;
  }
  a.run();
  b.run();
  CHECK(chainsA.trace == aloneA);
  CHECK(chainsB.trace == aloneB);
  CHECK(observerA.calls == callsA);
  CHECK(observerB.calls == callsB);
}

TEST_CASE("simulations on separate threads give the same results as run one after another") {
  constexpr int count = 4;
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> sequential;
  for (int i = 0; i < count; ++i) sequential.push_back(runAlone(10 + i));
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> parallel(count);
  std::vector<std::thread> threads;
  for (int i = 0; i < count; ++i) {
    threads.emplace_back([&parallel, i] {
      for (int repeat = 0; repeat < 20; ++repeat) parallel[static_cast<std::size_t>(i)] = runAlone(10 + i);
    });
  }
  for (auto& thread : threads) thread.join();
  CHECK(parallel == sequential);
}

TEST_CASE("random schedules and cancels fire in the same order as a sorted map reference") {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    INFO("seed " << seed);
    const auto expected = randomTrace<ReferenceKernel>(seed, 3000);
    const auto actual = randomTrace<KernelUnderTest>(seed, 3000);
    std::size_t firstDifference = 0;
    while (firstDifference < expected.size() && firstDifference < actual.size() &&
           expected[firstDifference] == actual[firstDifference]) {
      ++firstDifference;
    }
    INFO("first difference at trace entry " << firstDifference);
    REQUIRE(actual.size() == expected.size());
    REQUIRE(firstDifference == expected.size());
  }
}

TEST_CASE("the randomized workload exercises ties, cancels of every kind and nested events") {
  const auto trace = randomTrace<ReferenceKernel>(1, 3000);
  const auto count = [&trace](const std::string& prefix) {
    return std::count_if(trace.begin(), trace.end(), [&prefix](const std::string& entry) {
      return entry.rfind(prefix, 0) == 0;
    });
  };
  CHECK(count("fire ") > 1000);
  CHECK(count("cancel ") > 1000);
  CHECK(std::count_if(trace.begin(), trace.end(), [](const std::string& entry) {
          return entry.rfind("cancel ", 0) == 0 && entry.ends_with(" true");
        }) > 300);
  CHECK(std::count_if(trace.begin(), trace.end(), [](const std::string& entry) {
          return entry.rfind("cancel ", 0) == 0 && entry.ends_with(" false");
        }) > 300);
  std::map<std::string, int> firesPerTime;
  for (const auto& entry : trace) {
    if (entry.rfind("fire ", 0) == 0) ++firesPerTime[entry.substr(entry.find(" at "))];
  }
  CHECK(std::count_if(firesPerTime.begin(), firesPerTime.end(),
                      [](const auto& item) { return item.second > 1; }) > 100);
}
