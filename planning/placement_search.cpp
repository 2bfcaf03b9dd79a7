#include "planning/placement_search.hpp"

#include "planning/log.hpp"

namespace trussmorph::planning {

namespace matching {

namespace {

constexpr std::array<int, 4> kRotations{0, 90, 180, 270};

std::size_t placementCount(const Workspace& w) {
  std::size_t count = 0;
  w.forEachPlacement([&](std::size_t, const Orientation&, int, int) { ++count; });
  return count;
}

}  // namespace

std::vector<Orientation> orientationsOf(const Structure& target) {
  std::vector<Orientation> orientations;
  for (int rotation : kRotations) orientations.emplace_back(Placement{rotation, 0, 0}, place(target, {rotation, 0, 0}).bars);
  return orientations;
}

// The default solve: per type, a min-cost flow over the union graph (transport.hpp). Gives up
// once the cost is proven to exceed `budget`, counting `bounds` for the types not yet solved.
Evaluation evaluateFlow(Workspace& w, const Orientation& o, int dx, int dy, const Split& s,
                        const std::array<long, kTypeCount>& bounds, long budget) {
  const GridGraph& graph = w.unionGraph(o, dx, dy, s);
  Evaluation result;
  std::vector<std::array<std::size_t, 2>> supplies;
  std::vector<std::array<std::size_t, 2>> demands;
  for (std::size_t t = 0; t < kTypeCount; ++t) {
    const auto& moving = s.moving[t];
    const auto& open = s.open[t];
    if (moving.empty() || open.empty()) continue;
    supplies.clear();
    demands.clear();
    for (std::size_t i : moving) supplies.push_back(w.sourceEnds(i));
    for (std::size_t j : open) demands.push_back(w.targetEnds(o, dx, dy, j));
    long later = 0;
    for (std::size_t u = t + 1; u < kTypeCount; ++u) later += bounds[u];
    const long typeBudget =
        budget == std::numeric_limits<long>::max() ? budget : budget - result.cost - later;
    Transport flow = w.solver().solve(graph, supplies, demands, typeBudget);
    if (flow.status != TransportStatus::optimal) return {flow.status, 0, {}};
    result.cost += flow.cost;
    for (const auto& [row, col] : flow.pairs) result.pairs.emplace_back(moving[row], open[col]);
  }
  std::sort(result.pairs.begin(), result.pairs.end());
  return result;
}

Matching toMatching(const Structure& source, const std::string& targetName, const Orientation& o, int dx, int dy,
                    const Split& s, Evaluation e, const MatchStats& stats) {
  Matching m;
  m.placement = o.at(dx, dy);
  m.placed.name = targetName;
  for (const Bar& b : o.bars) m.placed.bars.push_back(shifted(b, dx, dy));
  m.kept = s.kept;
  m.pairs = std::move(e.pairs);
  m.cost = e.cost;
  m.stats = stats;
  std::vector<char> assignedSource(source.bars.size(), 0);
  std::vector<char> assignedTarget(m.placed.bars.size(), 0);
  for (const auto& [i, j] : m.pairs) assignedSource[i] = assignedTarget[j] = 1;
  for (std::size_t t = 0; t < kTypeCount; ++t) {
    for (std::size_t i : s.moving[t]) {
      if (!assignedSource[i]) m.leftovers.push_back(i);
    }
    for (std::size_t j : s.open[t]) {
      if (!assignedTarget[j]) m.unbuilt.push_back(j);
    }
  }
  std::sort(m.leftovers.begin(), m.leftovers.end());
  std::sort(m.unbuilt.begin(), m.unbuilt.end());
  return m;
}

}  // namespace matching

using namespace matching;

Matching reassign(const Structure& source, const Matching& matching, const std::vector<std::size_t>& leftovers) {
  std::vector<Orientation> asPlaced;
  asPlaced.emplace_back(matching.placement, matching.placed.bars);
  Workspace w(source, std::move(asPlaced), Shifts::none);
  const Orientation& o = w.orientations().front();
  Split s = w.split(o, 0, 0);
  for (auto& moving : s.moving) {
    std::erase_if(moving, [&](std::size_t e) { return std::find(leftovers.begin(), leftovers.end(), e) != leftovers.end(); });
  }
  Evaluation e = evaluateFlow(w, o, 0, 0, s, {}, std::numeric_limits<long>::max());
  Matching result = toMatching(source, matching.placed.name, o, 0, 0, s, std::move(e), matching.stats);
  result.leftovers.insert(result.leftovers.end(), leftovers.begin(), leftovers.end());
  std::sort(result.leftovers.begin(), result.leftovers.end());
  return result;
}

std::optional<Matching> match(const Structure& source, const Structure& target, const MatcherEntry& matcher) {
  Workspace w(source, orientationsOf(target), Shifts::all);
  MatchStats stats;
  stats.placements = placementCount(w);
  std::optional<Best> best = matcher.make()->best(w, stats);
  planningLog().debug("matcher {}: {} placements, {} evaluated, {} pruned, {} infeasible", matcher.name,
                      stats.placements, stats.evaluated, stats.pruned, stats.infeasible);
  if (!best) return std::nullopt;
  const Orientation& o = w.orientations()[best->orientation];
  const Split s = w.split(o, best->dx, best->dy);
  return toMatching(source, target.name, o, best->dx, best->dy, s, std::move(best->evaluation), stats);
}

}  // namespace trussmorph::planning
