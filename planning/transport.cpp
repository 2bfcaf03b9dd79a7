#include "planning/transport.hpp"

#include <algorithm>
#include <stdexcept>

namespace trussmorph::planning {

namespace {

constexpr long kUnset = std::numeric_limits<long>::max();
constexpr std::uint32_t kEnd = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kGridArcs = 2 * kDirections;  // cursor positions of a cell's grid steps

}  // namespace

// Node ids: cells [0, C), supply bars [C, C+S), demand bars [C+S, C+S+D), then source, sink.
// A cell's arcs are its present grid steps (cursors 0..12 forward, 13..25 backward, as in
// GridGraph::steps) and then its incident
// supply and demand bars (cursor 26 + entry in items_). A supply bar's arcs go to its two ends; a
// demand bar's go to the sink (cursor 0) and back to its two ends (1, 2); the source's go to each
// supply bar. Flow state: net flow per grid bar, and which end carries each supply's and each
// demand's unit. Bars have unbounded capacity, so a step is always open; it costs -1 while it
// cancels flow in the other direction, +1 otherwise.

TransportSolver::TransportSolver(const LatticeBox& box)
    : cells_(box.cells()), barFlow_(box.cells() * kDirections, 0), itemHead_(box.cells(), -1) {}

std::uint32_t TransportSolver::itemCursor(std::int32_t entry) {
  return entry < 0 ? kEnd : kGridArcs + static_cast<std::uint32_t>(entry);
}

std::uint32_t TransportSolver::first(std::size_t u) const {
  if (u < cells_) {
    const auto [edge, end] = out_edges(u, *graph_);
    return edge != end ? (*edge).step : itemCursor(itemHead_[u]);
  }
  if (u == sink_ || (u == source_ && supplies_.empty())) return kEnd;
  return 0;
}

std::uint32_t TransportSolver::after(std::size_t u, std::uint32_t cursor) const {
  if (u < cells_) {
    if (cursor < kGridArcs) {  // the out-edge after (u, cursor), in GridGraph's out_edges order
      const std::uint32_t rest = graph_->steps(u) & (~0U << (cursor + 1));
      return rest != 0 ? static_cast<std::uint32_t>(__builtin_ctz(rest)) : itemCursor(itemHead_[u]);
    }
    return itemCursor(items_[cursor - kGridArcs].second);
  }
  std::size_t count = supplies_.size();
  if (u < cells_ + supplies_.size()) {
    count = 2;
  } else if (u < source_) {
    count = 3;
  }
  return cursor + 1 < count ? cursor + 1 : kEnd;
}

TransportSolver::Arc TransportSolver::arc(std::size_t u, std::uint32_t k) const {
  if (u < cells_) {
    if (k < kDirections) return {across(u, k), barFlow_[u * kDirections + k] < 0 ? -1 : 1, true};
    if (k < kGridArcs) {
      const std::size_t b = across(u, k);
      return {b, barFlow_[b * kDirections + (k - kDirections)] > 0 ? -1 : 1, true};
    }
    const std::size_t item = items_[k - kGridArcs].first;
    if (item < cells_ + supplies_.size()) {
      const std::size_t i = item - cells_;
      return {item, 0, supplyEnd_[i] == (supplies_[i][0] == u ? 0 : 1)};
    }
    const std::size_t j = item - cells_ - supplies_.size();
    return {item, 0, demandEnd_[j] != (demands_[j][0] == u ? 0 : 1)};
  }
  if (u < cells_ + supplies_.size()) {
    const std::size_t i = u - cells_;
    return {supplies_[i][k], 0, supplyEnd_[i] != static_cast<int>(k)};
  }
  if (u < source_) {
    const std::size_t j = u - cells_ - supplies_.size();
    if (k == 0) return {sink_, 0, demandEnd_[j] == -1};
    return {demands_[j][k - 1], 0, demandEnd_[j] == static_cast<int>(k - 1)};
  }
  return {cells_ + k, 0, supplyEnd_[k] == -1};
}

// Flow entering a supply or a demand bar is recorded by the arc that leaves the supply bar, or
// the one that enters the demand bar; the other arcs of those bars follow from it.
void TransportSolver::push(std::size_t u, std::uint32_t k) {
  if (u < cells_) {
    if (k < kDirections) {
      barFlow_[u * kDirections + k] += 1;
      touchedBars_.push_back(u * kDirections + k);
    } else if (k < kGridArcs) {
      const std::size_t bar = across(u, k) * kDirections + (k - kDirections);
      barFlow_[bar] -= 1;
      touchedBars_.push_back(bar);
    } else if (const std::size_t item = items_[k - kGridArcs].first; item >= cells_ + supplies_.size()) {
      const std::size_t j = item - cells_ - supplies_.size();
      demandEnd_[j] = static_cast<std::int8_t>(demands_[j][0] == u ? 0 : 1);
    }
  } else if (u < cells_ + supplies_.size()) {
    supplyEnd_[u - cells_] = static_cast<std::int8_t>(k);
  }
}

inline void TransportSolver::relax(std::size_t v, long distance) {
  if (distance >= dist_[v]) return;
  if (dist_[v] == kUnset) distTouched_.push_back(v);
  dist_[v] = distance;
  const auto bucket = static_cast<std::size_t>(distance);
  if (bucket >= buckets_.size()) buckets_.resize(bucket + 1);
  buckets_[bucket].push_back(v);
}

bool TransportSolver::shortestPaths() {
  relax(source_, 0);
  bool found = false;
  for (std::size_t b = 0; b < buckets_.size() && !found; ++b) {
    for (std::size_t idx = 0; idx < buckets_[b].size(); ++idx) {
      const std::size_t u = buckets_[b][idx];
      if (dist_[u] != static_cast<long>(b)) continue;
      if (u == sink_) {
        found = true;
        break;
      }
      for (std::uint32_t k = first(u); k != kEnd; k = after(u, k)) {
        const Arc a = arc(u, k);
        if (!a.open) continue;
        const long r = reduced(u, a);
        if (r < 0) throw std::logic_error("transport: negative reduced cost");
        relax(a.to, static_cast<long>(b) + r);
      }
    }
  }
  for (auto& bucket : buckets_) bucket.clear();
  // New potentials: + min(distance, distance of the sink), stored relative to a shift of that
  // distance for every node, so only the nodes closer than the sink change.
  const long reach = dist_[sink_];
  for (std::size_t v : distTouched_) {
    if (found && dist_[v] < reach) {
      if (!potentialDirty_[v]) potentialDirty_[v] = 1, potentialTouched_.push_back(v);
      potential_[v] += dist_[v] - reach;
    }
    dist_[v] = kUnset;
  }
  distTouched_.clear();
  return found;
}

// A lower bound on the cost of sending `remaining` more units: every further augmenting path starts
// at an unused supply bar i and ends at an unused demand bar j, and with non-negative reduced
// costs it costs at least potential(j) - potential(i); the bars differ between paths.
long TransportSolver::remainingBound(long remaining) {
  bestSupplies_.clear();
  bestDemands_.clear();
  for (std::size_t i = 0; i < supplies_.size(); ++i) {
    if (supplyEnd_[i] < 0) bestSupplies_.push_back(-potential_[cells_ + i]);
  }
  for (std::size_t j = 0; j < demands_.size(); ++j) {
    if (demandEnd_[j] < 0) bestDemands_.push_back(potential_[cells_ + supplies_.size() + j]);
  }
  const auto r = static_cast<std::size_t>(remaining);
  long bound = 0;
  for (auto* values : {&bestSupplies_, &bestDemands_}) {
    std::nth_element(values->begin(), values->begin() + static_cast<std::ptrdiff_t>(r - 1), values->end());
    for (std::size_t k = 0; k < r; ++k) bound += (*values)[k];
  }
  return bound;
}

// Augmenting paths along arcs of zero reduced cost (all of them shortest paths), found by one
// depth-first search with current-arc cursors: a node whose arcs are used up is dead for the rest of
// the search, and the nodes of an augmented path become free again. Each path carries one unit
// (the source's arcs have capacity one). Paths this search misses are found by the next search.
long TransportSolver::blockingFlows(long limit) {
  long total = 0;
  auto enter = [&](std::size_t v) {
    if (state_[v] == kFresh) next_[v] = first(v), stateTouched_.push_back(v);
    state_[v] = kOnPath;
    path_.push_back(v);
  };
  path_.clear();
  enter(source_);
  while (!path_.empty() && total < limit) {
    const std::size_t u = path_.back();
    if (u == sink_) {
      for (std::size_t i = 0; i + 1 < path_.size(); ++i) push(path_[i], next_[path_[i]]);
      for (std::size_t v : path_) state_[v] = kFree;
      ++total;
      path_.clear();
      enter(source_);
      continue;
    }
    std::uint32_t& k = next_[u];
    std::size_t to = 0;
    for (; k != kEnd; k = after(u, k)) {
      const Arc a = arc(u, k);
      if (a.open && state_[a.to] != kOnPath && state_[a.to] != kDead && reduced(u, a) == 0) {
        to = a.to;
        break;
      }
    }
    if (k != kEnd) {
      enter(to);
      continue;
    }
    state_[u] = kDead;
    path_.pop_back();
    if (!path_.empty()) next_[path_.back()] = after(path_.back(), next_[path_.back()]);
  }
  for (std::size_t v : stateTouched_) state_[v] = kFresh;
  stateTouched_.clear();
  return total;
}

// Walks every supply's unit along bars with positive flow to the first demand bar that takes it;
// any such decomposition pairs each supply with a demand at exactly their distance.
void TransportSolver::extractPairs(Transport& result) {
  std::vector<char> taken(demands_.size(), 0);
  long hops = 0;
  for (std::size_t i = 0; i < supplies_.size(); ++i) {
    if (supplyEnd_[i] < 0) continue;
    std::size_t c = supplies_[i][static_cast<std::size_t>(supplyEnd_[i])];
    while (true) {
      std::int32_t e = itemHead_[c];
      for (; e >= 0; e = items_[static_cast<std::size_t>(e)].second) {
        const std::size_t item = items_[static_cast<std::size_t>(e)].first;
        if (item < cells_ + supplies_.size()) continue;
        const std::size_t j = item - cells_ - supplies_.size();
        if (!taken[j] && demandEnd_[j] >= 0 && demands_[j][static_cast<std::size_t>(demandEnd_[j])] == c) break;
      }
      if (e >= 0) {
        const std::size_t j = items_[static_cast<std::size_t>(e)].first - cells_ - supplies_.size();
        taken[j] = 1;
        result.pairs.emplace_back(i, j);
        break;
      }
      bool moved = false;
      for (std::size_t d = 0; d < kDirections && !moved; ++d) {
        if (barFlow_[c * kDirections + d] > 0) {
          barFlow_[c * kDirections + d] -= 1;
          c = across(c, static_cast<std::uint32_t>(d));
          moved = true;
        } else if (const std::size_t b = across(c, static_cast<std::uint32_t>(kDirections + d)); barFlow_[b * kDirections + d] < 0) {
          barFlow_[b * kDirections + d] += 1;
          c = b;
          moved = true;
        }
      }
      if (!moved) throw std::logic_error("transport: flow is not conserved");
      ++hops;
    }
  }
  if (hops != result.cost) throw std::logic_error("transport: path lengths differ from the flow's cost");
  std::sort(result.pairs.begin(), result.pairs.end());
}

void TransportSolver::reset() {
  for (std::size_t bar : touchedBars_) barFlow_[bar] = 0;
  touchedBars_.clear();
  for (const auto& ends : {supplies_, demands_}) {
    for (const auto& e : ends) itemHead_[e[0]] = itemHead_[e[1]] = -1;
  }
  items_.clear();
  for (std::size_t v : potentialTouched_) potential_[v] = 0, potentialDirty_[v] = 0;
  potentialTouched_.clear();
}

Transport TransportSolver::solve(const GridGraph& graph, std::span<const std::array<std::size_t, 2>> supplies,
                                 std::span<const std::array<std::size_t, 2>> demands, long budget) {
  if (graph.box().cells() != cells_) throw std::invalid_argument("TransportSolver: graph of another box");
  Transport result;
  const long need = static_cast<long>(std::min(supplies.size(), demands.size()));
  if (need == 0) return result;
  graph_ = &graph;
  supplies_ = supplies;
  demands_ = demands;
  source_ = cells_ + supplies.size() + demands.size();
  sink_ = source_ + 1;
  const std::size_t nodes = sink_ + 1;
  if (potential_.size() < nodes) {
    potential_.resize(nodes, 0);
    potentialDirty_.resize(nodes, 0);
    dist_.resize(nodes, kUnset);
    state_.resize(nodes, kFresh);
    next_.resize(nodes, kEnd);
  }
  supplyEnd_.assign(supplies.size(), -1);
  demandEnd_.assign(demands.size(), -1);
  auto attach = [&](std::size_t node, const std::array<std::size_t, 2>& ends) {
    for (std::size_t c : ends) {
      items_.emplace_back(node, itemHead_[c]);
      itemHead_[c] = static_cast<std::int32_t>(items_.size() - 1);
    }
  };
  for (std::size_t i = 0; i < supplies.size(); ++i) attach(cells_ + i, supplies[i]);
  for (std::size_t j = 0; j < demands.size(); ++j) attach(cells_ + supplies.size() + j, demands[j]);
  long sent = 0;
  while (sent < need) {
    if (!shortestPaths()) {
      result.status = TransportStatus::infeasible;
      break;
    }
    const long pathCost = potential_[sink_] - potential_[source_];
    if (budget != std::numeric_limits<long>::max() && result.cost + remainingBound(need - sent) > budget) {
      result.status = TransportStatus::abandoned;
      break;
    }
    // Search again until a search augments nothing: such a search is a plain depth-first search that
    // visited everything the source reaches at zero reduced cost, so no shortest path is left and
    // the next phase's paths cost more. (One search, whose dead nodes stay dead across its
    // augmentations, misses many; a new phase per search would repeat the whole Dijkstra.)
    long pushed = 0;
    for (long more = 1; more > 0 && sent + pushed < need;) {
      more = blockingFlows(need - sent - pushed);
      pushed += more;
    }
    if (pushed == 0) throw std::logic_error("transport: no flow along a shortest path");
    sent += pushed;
    result.cost += pushed * pathCost;
  }
  if (result.status == TransportStatus::optimal) extractPairs(result);
  if (result.status != TransportStatus::optimal) result.cost = 0;
  reset();
  return result;
}

}  // namespace trussmorph::planning
