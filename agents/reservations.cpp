#include "agents/reservations.hpp"

#include <algorithm>
#include <utility>

namespace trussmorph::agents {

void Reservations::add(std::size_t bar, std::size_t robot, double from, double to) {
  table_[bar].push_back(Interval{robot, from, to});
  if (to != kForever) return;
  ++forever_[bar];
  foreverChanged_[bar] = ++clock_;
}

void Reservations::close(std::size_t bar, std::size_t robot, double to) {
  for (Interval& i : table_[bar]) {
    if (i.robot != robot || i.to != kForever) continue;
    i.to = to;
    if (to == kForever) continue;
    --forever_[bar];
    foreverChanged_[bar] = ++clock_;
  }
}

void Reservations::prune(std::size_t bar, double now) {
  auto& list = table_[bar];
  list.erase(std::remove_if(list.begin(), list.end(), [&](const Interval& i) { return i.to < now; }), list.end());
}

std::optional<std::size_t> Reservations::findHolderForever(std::size_t bar, std::optional<std::size_t> except) const {
  for (const Interval& i : table_[bar]) {
    if (i.to == kForever && i.robot != except) return i.robot;
  }
  return std::nullopt;
}

bool Reservations::heldBy(std::size_t bar, std::size_t robot, double t) const {
  return std::any_of(table_[bar].begin(), table_[bar].end(),
                     [&](const Interval& i) { return i.robot == robot && i.from <= t + kMargin && t <= i.to + kMargin; });
}

std::optional<double> Reservations::earliestStart(const std::vector<Occupancy>& occupancies,
                                                  std::optional<std::size_t> robot, double now,
                                                  const std::vector<Occupancy>& carried) const {
  // t0 is forbidden in (c - b, d - a) for an occupancy [a, b) and another robot's [c, d); for a
  // carried hold [f, t0 + b) it is forbidden from c - b on when d comes after f.
  std::vector<std::pair<double, double>> forbidden;
  for (const Occupancy& o : occupancies) {
    for (const Interval& i : table_[o.bar]) {
      if (i.robot == robot || i.to < now) continue;
      if (i.to == kForever) return std::nullopt;
      const double lo = o.to == kForever ? -kForever : i.from - o.to - kMargin;
      forbidden.emplace_back(lo, i.to - o.from + kMargin);
    }
  }
  for (const Occupancy& o : carried) {
    for (const Interval& i : table_[o.bar]) {
      if (i.robot == robot || i.to + kMargin <= o.from) continue;
      if (o.to == kForever) return std::nullopt;
      forbidden.emplace_back(i.from - o.to - kMargin, kForever);
    }
  }
  std::sort(forbidden.begin(), forbidden.end());
  double t0 = now;
  for (const auto& [lo, hi] : forbidden) {
    if (lo > t0) break;
    t0 = std::max(t0, hi);
  }
  if (t0 == kForever) return std::nullopt;
  return t0;
}

}  // namespace trussmorph::agents
