// Algorithm 1: the placement of the target and the per-type assignment of minimum total hop cost.
//   Matching m = match(source, target, MatcherKind::pruned);
//   m.cost, m.placement, m.assigned[k] = {source element, target bar index}
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "planning/placement.hpp"
#include "planning/structure.hpp"

namespace trussmorph::planning {

// baseline: every placement, dense cost matrix, Hungarian (the paper's method).
// pruned: skips placements whose proven lower bound cannot beat the best found, and solves each
// assignment as a min-cost flow over the truss graph (transport.hpp); same placement and cost.
enum class MatcherKind { baseline, pruned };
std::optional<MatcherKind> matcherFromString(std::string_view name);
std::string_view toString(MatcherKind kind);

struct MatchStats {
  std::size_t placements = 0;  // candidate placements considered
  std::size_t evaluated = 0;   // placements whose assignment was solved or found infeasible
  std::size_t pruned = 0;      // placements skipped by the lower bound
  std::size_t infeasible = 0;  // evaluated placements with an unreachable needed pair
};

struct Matching {
  Placement placement;
  Structure placed;                                         // target as placed
  std::vector<std::size_t> kept;                            // source elements already at a target bar
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (source element, placed target bar index)
  std::vector<std::size_t> leftovers;                       // source elements with no target
  std::vector<std::size_t> unbuilt;                         // placed target bars with no element
  long cost = 0;                                            // sum of hop distances of the pairs
  MatchStats stats;
};

// The optimal assignment for the matching's placement when the elements in `leftovers` must not
// move: the exact optimum of that restricted problem (>= matching.cost).
Matching reassign(const Structure& source, const Matching& matching, const std::vector<std::size_t>& leftovers);

// nullopt when every placement is infeasible (no placed target shares a node with the source
// while elements must move).
std::optional<Matching> match(const Structure& source, const Structure& target, MatcherKind kind);

}  // namespace trussmorph::planning
