#include "engine/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/number_format.hpp"

namespace trussmorph::engine {

namespace {

// Sets a flag for the lifetime of the guard, also when an exception leaves the scope.
class FlagGuard {
 public:
  explicit FlagGuard(bool& flag) : flag_(flag) { flag_ = true; }
  FlagGuard(const FlagGuard&) = delete;
  FlagGuard& operator=(const FlagGuard&) = delete;
  ~FlagGuard() { flag_ = false; }

 private:
  bool& flag_;
};

// "trussmorph::engine::Simulation::schedule: delay must be finite and >= 0; delay = nan, now = 2.5"
[[noreturn]] void throwBadTime(const char* function, const char* rule, const char* name,
                               Time value, Time now) {
  throw std::invalid_argument(std::string("trussmorph::engine::Simulation::") + function + ": " +
                              rule + "; " + name + " = " + core::shortestDouble(value) +
                              ", now = " + core::shortestDouble(now));
}

}  // namespace

template <class Call>
void Simulation::notify(Call call) {
  if (observers_.empty()) return;
  const FlagGuard notifying(notifying_);
  for (Observer* observer : observers_) call(*observer);
}

EventHandle Simulation::schedule(Time delay, Handler handler) {
  if (!(delay >= 0.0) || !std::isfinite(delay)) {
    throwBadTime("schedule", "delay must be finite and >= 0", "delay", delay, now_);
  }
  const Time time = now_ + delay;
  if (!std::isfinite(time)) {
    throwBadTime("schedule", "now + delay must be finite", "delay", delay, now_);
  }
  return insert(time, std::move(handler));
}

EventHandle Simulation::scheduleAt(Time time, Handler handler) {
  if (!(time >= now_) || !std::isfinite(time)) {
    throwBadTime("scheduleAt", "time must be finite and >= now", "time", time, now_);
  }
  return insert(time, std::move(handler));
}

EventHandle Simulation::insert(Time time, Handler&& handler) {
  const std::uint32_t slot = acquireSlot();
  const std::uint64_t sequence = nextSequence_++;
  slots_[slot].handler = std::move(handler);
  slots_[slot].sequence = sequence;
  queue_.push({time + 0.0, sequence, slot});  // + 0.0 turns -0.0 into +0.0, as earlier() needs
  ++live_;
  return {sequence, slot};
}

bool Simulation::cancel(EventHandle handle) {
  if (!handle.valid() || handle.slot >= slots_.size() ||
      slots_[handle.slot].sequence != handle.sequence) {
    return false;
  }
  // Destroyed last: the handler's captures may run code that uses this simulation.
  Handler doomed;
  doomed.swap(slots_[handle.slot].handler);
  releaseSlot(handle.slot);
  --live_;
  ++cancelledInQueue_;
  // Compact once cancelled keys are the majority: amortised O(1) per cancel, bounded memory.
  if (2 * cancelledInQueue_ > queue_.size()) {
    queue_.retain([this](const EventKey& key) { return isLive(key); });
    cancelledInQueue_ = 0;
  }
  return true;
}

bool Simulation::step() {
  requireIdle("step");
  const FlagGuard busy(busy_);
  if (!dropCancelledTop()) return false;
  fireTop();
  return true;
}

std::uint64_t Simulation::run() {
  requireIdle("run");
  const FlagGuard busy(busy_);
  std::uint64_t count = 0;
  while (dropCancelledTop()) {
    fireTop();
    ++count;
  }
  notify([this](Observer& o) { o.onRunFinished(now_); });
  return count;
}

std::uint64_t Simulation::runUntil(Time t) {
  requireIdle("runUntil");
  if (!(t >= now_) || !std::isfinite(t)) {
    throwBadTime("runUntil", "time must be finite and >= now", "time", t, now_);
  }
  const FlagGuard busy(busy_);
  std::uint64_t count = 0;
  while (dropCancelledTop() && queue_.top().time <= t) {
    fireTop();
    ++count;
  }
  advanceTo(t);
  notify([this](Observer& o) { o.onRunFinished(now_); });
  return count;
}

void Simulation::addObserver(Observer& observer) {
  if (notifying_) {
    throw std::logic_error("trussmorph::engine::Simulation::addObserver called from an observer");
  }
  if (std::find(observers_.begin(), observers_.end(), &observer) == observers_.end()) {
    observers_.push_back(&observer);
  }
}

void Simulation::removeObserver(Observer& observer) {
  if (notifying_) {
    throw std::logic_error("trussmorph::engine::Simulation::removeObserver called from an observer");
  }
  std::erase(observers_, &observer);
}

std::uint32_t Simulation::acquireSlot() {
  if (!freeSlots_.empty()) {
    const std::uint32_t slot = freeSlots_.back();
    freeSlots_.pop_back();
    return slot;
  }
  if (slots_.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("trussmorph::engine::Simulation: more than 2^32 pending events");
  }
  slots_.emplace_back();
  return static_cast<std::uint32_t>(slots_.size() - 1);
}

void Simulation::releaseSlot(std::uint32_t slot) {
  slots_[slot].sequence = 0;
  freeSlots_.push_back(slot);
}

// Pops keys of cancelled events off the top; true when a pending event remains.
bool Simulation::dropCancelledTop() {
  while (!queue_.empty() && !isLive(queue_.top())) {
    queue_.pop();
    --cancelledInQueue_;
  }
  return !queue_.empty();
}

// Precondition: the top key is live. The slot is freed before the handler runs, so the
// handler may schedule (reusing the slot) and cancelling the firing event returns false.
void Simulation::fireTop() {
  const EventKey key = queue_.top();
  queue_.pop();
  Handler handler;
  handler.swap(slots_[key.slot].handler);
  releaseSlot(key.slot);
  --live_;
  advanceTo(key.time);
  ++fired_;
  notify([&key](Observer& o) { o.onEventFired(key.time, key.sequence); });
  handler();
}

void Simulation::advanceTo(Time t) {
  if (t == now_) return;
  const Time from = now_;
  now_ = t;
  notify([from, t](Observer& o) { o.onTimeAdvanced(from, t); });
}

void Simulation::requireIdle(const char* operation) const {
  if (busy_) {
    throw std::logic_error(std::string("trussmorph::engine::Simulation::") + operation +
                           " called from a handler or observer while the simulation is running");
  }
}

}  // namespace trussmorph::engine
