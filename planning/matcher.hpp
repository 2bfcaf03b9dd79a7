// Algorithm 1: the placement of the target and the per-type assignment of minimum total hop cost,
// found by a matcher: an object behind one interface, each in its own file, listed in matchers.hpp.
//   std::optional<Matching> m = match(source, target, defaultMatcher());
//   m->cost, m->placement, m->pairs[k] = {source element, placed target bar index}
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "planning/placement.hpp"
#include "core/registry.hpp"
#include "planning/structure.hpp"

namespace trussmorph::planning {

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

namespace matching {
class Workspace;
struct Best;
}  // namespace matching

// A search over the placements of a pair (placement_search.hpp) for the best by the key order
// there: lowest cost, then fewest moving elements, then rotation, dx, dy. Every matcher finds the
// same best placement and cost; they differ in how much work it takes. Counts what it evaluates,
// prunes and finds infeasible in `stats`; nullopt when no placement is feasible.
class Matcher {
 public:
  virtual ~Matcher() = default;
  virtual std::optional<matching::Best> best(matching::Workspace& placements, MatchStats& stats) const = 0;
};

using MatcherEntry = core::RegistryEntry<std::unique_ptr<Matcher> (*)()>;

// nullopt when every placement is infeasible (no placed target shares a node with the source
// while elements must move).
std::optional<Matching> match(const Structure& source, const Structure& target, const MatcherEntry& matcher);

}  // namespace trussmorph::planning
