#include "planning/matcher.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "planning/assignment.hpp"
#include "planning/log.hpp"
#include "planning/transport.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

namespace {

constexpr std::array<BarType, 3> kTypes{BarType::side, BarType::diagonal, BarType::body};
constexpr std::array<int, 4> kRotations{0, 90, 180, 270};

std::size_t typeIndex(BarType t) { return static_cast<std::size_t>(t) - 1; }

// One candidate placement with its split into kept, S (source-only) and T (target-only) per type.
struct Candidate {
  Placement placement;
  std::vector<Bar> placedBars;
  std::vector<std::size_t> kept;                  // source elements
  std::array<std::vector<std::size_t>, 3> moving;  // source elements of S per type
  std::array<std::vector<std::size_t>, 3> open;    // placed-bar indices of T per type
  std::size_t pairs = 0;                          // sum over types of min(|S|, |T|)
  long lowerBound = 0;
};

// Ordering of placements: cost, then fewer moving elements, then rotation, dx, dy.
using Key = std::tuple<long, std::size_t, int, int, int>;
Key keyOf(long cost, const Candidate& c) {
  return {cost, c.pairs, c.placement.rotationDeg, c.placement.dx, c.placement.dy};
}

Candidate split(const Structure& source, const std::unordered_map<Bar, std::size_t, BarHash>& sourceIndex,
                const Placement& placement, std::vector<Bar> placedBars) {
  Candidate c{placement, std::move(placedBars), {}, {}, {}, 0, 0};
  std::vector<char> isKept(source.bars.size(), 0);
  for (std::size_t j = 0; j < c.placedBars.size(); ++j) {
    const auto it = sourceIndex.find(c.placedBars[j]);
    if (it != sourceIndex.end()) {
      isKept[it->second] = 1;
      c.kept.push_back(it->second);
    } else {
      c.open[typeIndex(typeOf(c.placedBars[j]))].push_back(j);
    }
  }
  std::sort(c.kept.begin(), c.kept.end());
  for (std::size_t i = 0; i < source.bars.size(); ++i) {
    if (!isKept[i]) c.moving[typeIndex(typeOf(source.bars[i]))].push_back(i);
  }
  for (std::size_t t = 0; t < kTypes.size(); ++t) c.pairs += std::min(c.moving[t].size(), c.open[t].size());
  return c;
}

// The bound search stops at this radius: farther elements count this much, still a lower bound.
constexpr int kBoundRadius = 3;

// Occupancy of lattice nodes in a box, for fast nearest-node searches.
class NodeGrid {
 public:
  explicit NodeGrid(const std::vector<Node>& nodes) {
    lo_ = hi_ = nodes.front();
    for (const Node& n : nodes) {
      lo_ = Node{std::min(lo_.x, n.x), std::min(lo_.y, n.y), std::min(lo_.z, n.z)};
      hi_ = Node{std::max(hi_.x, n.x), std::max(hi_.y, n.y), std::max(hi_.z, n.z)};
    }
    size_ = Node{hi_.x - lo_.x + 1, hi_.y - lo_.y + 1, hi_.z - lo_.z + 1};
    cells_.assign(static_cast<std::size_t>(size_.x) * size_.y * size_.z, 0);
    for (const Node& n : nodes) cells_[index(n)] = 1;
  }

  bool contains(const Node& n) const {
    if (n.x < lo_.x || n.y < lo_.y || n.z < lo_.z || n.x > hi_.x || n.y > hi_.y || n.z > hi_.z) return false;
    return cells_[index(n)] != 0;
  }

  // Chebyshev distance to the nearest occupied node, searched in growing shells up to `cap`
  // (returned when nothing is closer).
  int nearest(const Node& from, int cap) const {
    for (int r = 0; r < cap; ++r) {
      for (int dx = -r; dx <= r; ++dx) {
        for (int dy = -r; dy <= r; ++dy) {
          const bool rim = std::abs(dx) == r || std::abs(dy) == r;
          for (int dz = -r; dz <= r; dz += rim ? 1 : 2 * std::max(r, 1)) {
            if (contains(Node{from.x + dx, from.y + dy, from.z + dz})) return r;
          }
        }
      }
    }
    return cap;
  }

 private:
  std::size_t index(const Node& n) const {
    return (static_cast<std::size_t>(n.z - lo_.z) * size_.y + (n.y - lo_.y)) * size_.x + (n.x - lo_.x);
  }
  Node lo_, hi_, size_;
  std::vector<char> cells_;
};

// Every element of the smaller side is assigned to a distinct partner at hop cost >= the Chebyshev
// distance between the bars (a bar changes each coordinate by at most one), which is at least the
// distance from one of its ends to the nearest end of any bar of the other side. The sum of those
// minima therefore bounds the optimum from below.
long lowerBound(const Structure& source, const Candidate& c) {
  long bound = 0;
  for (std::size_t t = 0; t < kTypes.size(); ++t) {
    const auto& s = c.moving[t];
    const auto& o = c.open[t];
    if (s.empty() || o.empty()) continue;
    const bool fromSource = s.size() <= o.size();
    const auto& smaller = fromSource ? s : o;
    const auto& larger = fromSource ? o : s;
    auto barOf = [&](bool isSource, std::size_t i) -> const Bar& {
      return isSource ? source.bars[i] : c.placedBars[i];
    };
    std::vector<Node> ends;
    ends.reserve(larger.size() * 2);
    for (std::size_t i : larger) {
      ends.push_back(barOf(!fromSource, i).a);
      ends.push_back(barOf(!fromSource, i).b);
    }
    const NodeGrid grid(ends);
    for (std::size_t i : smaller) {
      const Bar& bar = barOf(fromSource, i);
      const int first = grid.nearest(bar.a, kBoundRadius);
      bound += std::min(first, grid.nearest(bar.b, first));
    }
  }
  return bound;
}

struct Evaluation {
  bool feasible = true;
  long cost = 0;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (source element, placed bar index)
};

// The baseline's per-type solve: the dense |S|x|T| matrix of hop distances (one BFS per element of
// the smaller side) and the Hungarian method, as in the paper.
bool denseAssignment(const TrussGraph& graph, const std::vector<std::array<std::size_t, 2>>& s,
                     const std::vector<std::array<std::size_t, 2>>& o, Assignment& out) {
  std::vector<long> costs(s.size() * o.size(), 0);
  const bool fromSource = s.size() <= o.size();
  const auto& smaller = fromSource ? s : o;
  const auto& larger = fromSource ? o : s;
  for (std::size_t i = 0; i < smaller.size(); ++i) {
    const std::vector<int> dist = graph.distances(smaller[i]);
    for (std::size_t j = 0; j < larger.size(); ++j) {
      const int d0 = dist[larger[j][0]];
      const int d1 = dist[larger[j][1]];
      if (d0 == TrussGraph::unreachable && d1 == TrussGraph::unreachable) return false;
      const int d = d0 == TrussGraph::unreachable ? d1 : (d1 == TrussGraph::unreachable ? d0 : std::min(d0, d1));
      costs[fromSource ? i * o.size() + j : j * o.size() + i] = d;
    }
  }
  out = solveAssignment(costs, s.size(), o.size());
  return true;
}

// Exact per-type assignment over hop distances in the union graph (source ∪ placed target): the
// baseline builds the dense matrix; the pruned matcher solves a min-cost flow over the graph.
Evaluation evaluate(const Structure& source, const Candidate& c, MatcherKind kind) {
  std::vector<Bar> unionBars = source.bars;
  std::vector<std::size_t> openUnion(c.placedBars.size(), 0);
  for (const auto& open : c.open) {
    for (std::size_t j : open) {
      openUnion[j] = unionBars.size();
      unionBars.push_back(c.placedBars[j]);
    }
  }
  const TrussGraph graph(unionBars);
  auto ends = [&](std::size_t unionBar) {
    const auto [a, b] = graph.ends(unionBar);
    return std::array<std::size_t, 2>{a, b};
  };
  Evaluation result;
  for (std::size_t t = 0; t < kTypes.size(); ++t) {
    const auto& s = c.moving[t];
    const auto& o = c.open[t];
    if (s.empty() || o.empty()) continue;
    std::vector<std::array<std::size_t, 2>> supplies;
    std::vector<std::array<std::size_t, 2>> demands;
    for (std::size_t e : s) supplies.push_back(ends(e));
    for (std::size_t j : o) demands.push_back(ends(openUnion[j]));
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    if (kind == MatcherKind::baseline) {
      Assignment a;
      if (!denseAssignment(graph, supplies, demands, a)) return Evaluation{false, 0, {}};
      result.cost += a.cost;
      pairs = std::move(a.pairs);
    } else {
      Transport flow = transport(graph, supplies, demands);
      if (!flow.feasible) return Evaluation{false, 0, {}};
      result.cost += flow.cost;
      pairs = std::move(flow.pairs);
    }
    for (const auto& [row, col] : pairs) result.pairs.emplace_back(s[row], o[col]);
  }
  std::sort(result.pairs.begin(), result.pairs.end());
  return result;
}

std::unordered_map<Bar, std::size_t, BarHash> indexOf(const Structure& source) {
  std::unordered_map<Bar, std::size_t, BarHash> sourceIndex;
  sourceIndex.reserve(source.bars.size() * 2);
  for (std::size_t i = 0; i < source.bars.size(); ++i) sourceIndex.emplace(source.bars[i], i);
  return sourceIndex;
}

std::vector<Candidate> candidates(const Structure& source, const Structure& target) {
  const auto sourceIndex = indexOf(source);
  int minX = std::numeric_limits<int>::max();
  int minY = minX;
  int maxX = std::numeric_limits<int>::min();
  int maxY = maxX;
  for (const Bar& bar : source.bars) {
    for (const Node& n : {bar.a, bar.b}) {
      minX = std::min(minX, n.x);
      maxX = std::max(maxX, n.x);
      minY = std::min(minY, n.y);
      maxY = std::max(maxY, n.y);
    }
  }
  std::vector<Candidate> result;
  for (int rotation : kRotations) {
    const Structure cornered = place(target, Placement{rotation, 0, 0});
    int width = 0;
    int depth = 0;
    for (const Bar& b : cornered.bars) {
      width = std::max({width, b.a.x, b.b.x});
      depth = std::max({depth, b.a.y, b.b.y});
    }
    for (int dx = minX - width; dx <= maxX; ++dx) {
      for (int dy = minY - depth; dy <= maxY; ++dy) {
        std::vector<Bar> placed;
        placed.reserve(cornered.bars.size());
        for (const Bar& b : cornered.bars) {
          placed.push_back(Bar{Node{b.a.x + dx, b.a.y + dy, b.a.z}, Node{b.b.x + dx, b.b.y + dy, b.b.z}});
        }
        result.push_back(split(source, sourceIndex, Placement{rotation, dx, dy}, std::move(placed)));
      }
    }
  }
  return result;
}

Matching toMatching(const Structure& source, const Structure& target, Candidate c, Evaluation e, MatchStats stats) {
  Matching m;
  m.placement = c.placement;
  m.placed = Structure{target.name, std::move(c.placedBars)};
  m.kept = std::move(c.kept);
  m.pairs = std::move(e.pairs);
  m.cost = e.cost;
  m.stats = stats;
  std::vector<char> assignedSource(source.bars.size(), 0);
  std::vector<char> assignedTarget(m.placed.bars.size(), 0);
  for (const auto& [s, t] : m.pairs) assignedSource[s] = assignedTarget[t] = 1;
  for (std::size_t t = 0; t < kTypes.size(); ++t) {
    for (std::size_t s : c.moving[t]) {
      if (!assignedSource[s]) m.leftovers.push_back(s);
    }
    for (std::size_t o : c.open[t]) {
      if (!assignedTarget[o]) m.unbuilt.push_back(o);
    }
  }
  std::sort(m.leftovers.begin(), m.leftovers.end());
  std::sort(m.unbuilt.begin(), m.unbuilt.end());
  return m;
}

}  // namespace

std::optional<MatcherKind> matcherFromString(std::string_view name) {
  if (name == "baseline") return MatcherKind::baseline;
  if (name == "pruned") return MatcherKind::pruned;
  return std::nullopt;
}

std::string_view toString(MatcherKind kind) { return kind == MatcherKind::baseline ? "baseline" : "pruned"; }

Matching reassign(const Structure& source, const Matching& matching, const std::vector<std::size_t>& leftovers) {
  Candidate c = split(source, indexOf(source), matching.placement, matching.placed.bars);
  for (auto& moving : c.moving) {
    std::erase_if(moving, [&](std::size_t e) { return std::find(leftovers.begin(), leftovers.end(), e) != leftovers.end(); });
  }
  Evaluation e = evaluate(source, c, MatcherKind::pruned);
  Matching result = toMatching(source, matching.placed, std::move(c), std::move(e), matching.stats);
  result.leftovers.insert(result.leftovers.end(), leftovers.begin(), leftovers.end());
  std::sort(result.leftovers.begin(), result.leftovers.end());
  return result;
}

std::optional<Matching> match(const Structure& source, const Structure& target, MatcherKind kind) {
  std::vector<Candidate> all = candidates(source, target);
  MatchStats stats;
  stats.placements = all.size();
  if (kind == MatcherKind::pruned) {
    for (Candidate& c : all) c.lowerBound = lowerBound(source, c);
    std::sort(all.begin(), all.end(),
              [](const Candidate& a, const Candidate& b) { return keyOf(a.lowerBound, a) < keyOf(b.lowerBound, b); });
  }
  std::optional<std::size_t> best;
  Evaluation bestEvaluation;
  Key bestKey{};
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (kind == MatcherKind::pruned && best && keyOf(all[i].lowerBound, all[i]) > bestKey) {
      stats.pruned += all.size() - i;
      break;
    }
    Evaluation e = evaluate(source, all[i], kind);
    ++stats.evaluated;
    if (!e.feasible) {
      ++stats.infeasible;
      continue;
    }
    const Key key = keyOf(e.cost, all[i]);
    if (!best || key < bestKey) {
      best = i;
      bestKey = key;
      bestEvaluation = std::move(e);
    }
  }
  planningLog().debug("matcher {}: {} placements, {} evaluated, {} pruned, {} infeasible", toString(kind),
                      stats.placements, stats.evaluated, stats.pruned, stats.infeasible);
  if (!best) return std::nullopt;
  return toMatching(source, target, std::move(all[*best]), std::move(bestEvaluation), stats);
}

}  // namespace trussmorph::planning
