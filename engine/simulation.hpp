// The discrete-event kernel: simulated time, events ordered by (time, insertion sequence).
//   Simulation sim;  auto h = sim.schedule(1.5, [&] { ... });  sim.cancel(h);
//   sim.run();  // fires events in (time, sequence) order until none is pending
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/event_queue.hpp"
#include "engine/time.hpp"

namespace trussmorph::engine {

// Identifies one scheduled event; a default-constructed handle refers to none.
// Only handles returned by schedule/scheduleAt identify events; any other is "unknown".
struct EventHandle {
  std::uint64_t sequence = 0;  // insertion sequence, starting at 1
  std::uint32_t slot = 0;      // where the kernel keeps the handler; opaque to users
  bool valid() const { return sequence != 0; }
  auto operator<=>(const EventHandle&) const = default;
};

// Hooks for metrics; the kernel calls them, it never knows what they measure.
// Per event: onTimeAdvanced (only when the time changes; now() already equals `to`),
// then onEventFired, then the event's handler. runUntil reports the final advance to its t.
// Callbacks must not add or remove observers (std::logic_error) nor step or run the simulation.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void onTimeAdvanced(Time /*from*/, Time /*to*/) {}
  virtual void onEventFired(Time /*time*/, std::uint64_t /*sequence*/) {}
  // At the end of run() and runUntil(), unless an exception ended them; never from step().
  virtual void onRunFinished(Time /*time*/) {}
};

// A plain value: no globals, so independent simulations may run on separate threads.
// One simulation is not thread-safe. Movable, not copyable; after a move, handlers that
// captured the old object still refer to it.
// An exception from a handler or observer propagates out of step/run/runUntil; the event
// counts as fired (its handler is skipped if onEventFired threw) and the simulation stays usable.
class Simulation {
 public:
  using Handler = std::function<void()>;

  Simulation() = default;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;
  Simulation(Simulation&&) noexcept = default;
  Simulation& operator=(Simulation&&) noexcept = default;
  ~Simulation() = default;

  Time now() const { return now_; }
  // Delay must be finite and >= 0; throws std::invalid_argument otherwise.
  // Delay 0 fires after every event already pending at now(), by sequence.
  EventHandle schedule(Time delay, Handler handler);
  // Absolute time, must be finite and >= now(); throws std::invalid_argument otherwise.
  EventHandle scheduleAt(Time time, Handler handler);
  // True when the event was pending and is now cancelled (its handler destroyed);
  // false if fired, being fired, cancelled or unknown.
  bool cancel(EventHandle handle);

  // Fires the next event; false when none is pending.
  bool step();
  // Fires events until none is pending; returns how many fired. Observers get onRunFinished.
  std::uint64_t run();
  // Fires every event with time <= t, then advances now() to t; returns how many fired.
  // t must be finite and >= now(), else std::invalid_argument. Observers get onRunFinished.
  std::uint64_t runUntil(Time t);
  // step, run and runUntil throw std::logic_error when called from a handler or observer.

  // Cancelled events are not counted.
  bool empty() const { return live_ == 0; }
  std::size_t pending() const { return live_; }
  std::uint64_t eventsFired() const { return fired_; }

  // Observers are not owned; they must outlive their registration.
  // Adding an observer twice registers it once; removing an unregistered one does nothing.
  void addObserver(Observer& observer);
  void removeObserver(Observer& observer);

 private:
  struct Slot {
    Handler handler;
    std::uint64_t sequence = 0;  // of the pending event stored here; 0 when free
  };

  EventHandle insert(Time time, Handler&& handler);
  std::uint32_t acquireSlot();
  void releaseSlot(std::uint32_t slot);
  bool isLive(const EventKey& key) const { return slots_[key.slot].sequence == key.sequence; }
  bool dropCancelledTop();
  void fireTop();
  void advanceTo(Time t);
  template <class Call>
  void notify(Call call);
  void requireIdle(const char* operation) const;

  EventQueue queue_;  // may still hold keys of cancelled events; isLive tells them apart
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> freeSlots_;
  std::vector<Observer*> observers_;
  Time now_ = 0.0;
  std::uint64_t nextSequence_ = 1;
  std::uint64_t fired_ = 0;
  std::size_t live_ = 0;
  std::size_t cancelledInQueue_ = 0;
  bool busy_ = false;       // inside step/run/runUntil
  bool notifying_ = false;  // inside an observer callback
};

}  // namespace trussmorph::engine
