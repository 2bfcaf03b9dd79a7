// The reservation table: which robot holds which bar (or node) over which interval of simulated
// time, and the earliest start of a run of actions whose holds miss other robots' intervals (an
// idle robot or a bar about to be detached holds an open-ended one).
//   Reservations table(index.size());
//   auto t0 = table.earliestStart(occupancies, robot, now);   // nullopt: blocked for good
//   table.add(bar, robot, t0 + a, t0 + b);
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace trussmorph::agents {

inline constexpr double kForever = std::numeric_limits<double>::infinity();

// A bar held from `from` to `to` seconds after an itinerary starts (to may be kForever).
struct Occupancy {
  std::size_t bar = 0;
  double from = 0;
  double to = 0;
};

class Reservations {
 public:
  // Intervals are kept apart by this margin so that rounding in the engine's sums of
  // durations can never make two robots' holds overlap.
  static constexpr double kMargin = 1e-6;

  explicit Reservations(std::size_t bars) : table_(bars), forever_(bars, 0), foreverChanged_(bars, 0) {}

  void add(std::size_t bar, std::size_t robot, double from, double to);
  // Ends `robot`'s open-ended hold of `bar` at `to`.
  void close(std::size_t bar, std::size_t robot, double to);
  void clear(std::size_t bar) {
    if (forever_[bar] != 0) foreverChanged_[bar] = ++clock_;
    table_[bar].clear();
    forever_[bar] = 0;
  }
  // Drops intervals that ended before `now`.
  void prune(std::size_t bar, double now);

  // The robot (other than `except`) holding `bar` open-endedly, if any.
  std::optional<std::size_t> holderForever(std::size_t bar, std::optional<std::size_t> except) const {
    if (forever_[bar] == 0) return std::nullopt;
    return findHolderForever(bar, except);
  }
  bool heldBy(std::size_t bar, std::size_t robot, double t) const;

  // A count of the changes to open-ended holds so far, and its value at the last change of
  // `bar`'s (an add, close or clear of one): nobody's open-ended hold of `bar` has changed since
  // a moment when changes() read c while foreverChangedAt(bar) <= c (how the robot assigner
  // knows a search it keeps still holds).
  std::uint64_t changes() const { return clock_; }
  std::uint64_t foreverChangedAt(std::size_t bar) const { return foreverChanged_[bar]; }

  // The earliest t0 >= now at which every occupancy, shifted by t0, misses the intervals of
  // robots other than `robot`, and so does every `carried` one, held from its absolute `from` to
  // t0 + its `to` (a hold the robot already has and keeps while it waits); nullopt when an
  // open-ended hold is in the way or a carried hold cannot be kept long enough.
  std::optional<double> earliestStart(const std::vector<Occupancy>& occupancies, std::optional<std::size_t> robot,
                                      double now, const std::vector<Occupancy>& carried = {}) const;

 private:
  std::optional<std::size_t> findHolderForever(std::size_t bar, std::optional<std::size_t> except) const;

  struct Interval {
    std::size_t robot = 0;
    double from = 0;
    double to = 0;
  };
  std::vector<std::vector<Interval>> table_;
  std::vector<std::size_t> forever_;  // per bar: how many of its intervals are open-ended
  std::vector<std::uint64_t> foreverChanged_;  // per bar: clock_ at the last change of its open-ended intervals
  std::uint64_t clock_ = 0;
};

}  // namespace trussmorph::agents
