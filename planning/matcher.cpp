#include "planning/matcher.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <queue>
#include <tuple>

#include "planning/assignment.hpp"
#include "planning/grid_graph.hpp"
#include "planning/lattice_box.hpp"
#include "planning/log.hpp"
#include "planning/transport.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

namespace {

constexpr std::size_t kTypeCount = 3;
constexpr std::array<int, 4> kRotations{0, 90, 180, 270};

std::size_t typeIndex(BarType t) { return static_cast<std::size_t>(t) - 1; }
Node shifted(const Node& n, int dx, int dy) { return Node{n.x + dx, n.y + dy, n.z}; }
Bar shifted(const Bar& b, int dx, int dy) { return Bar{shifted(b.a, dx, dy), shifted(b.b, dx, dy)}; }

// Ordering of placements: cost, then fewer moving elements, then rotation, dx, dy.
using Key = std::tuple<long, std::size_t, int, int, int>;

// Chebyshev distances from every node of a box (its unpadded part) to the nearest end of a set of
// bars: hop distances in the box's full 26-neighbour lattice. A bar changes each coordinate by at
// most one per hop, so these distances never exceed hop distances.
class DistanceField {
 public:
  DistanceField(const GridGraph& lattice, const std::vector<Bar>& bars, BarType type) : box_(lattice.box()) {
    std::vector<std::size_t> ends;
    for (const Bar& b : bars) {
      if (typeOf(b) != type) continue;
      ends.push_back(box_.cell(b.a));
      ends.push_back(box_.cell(b.b));
    }
    dist_ = lattice.distances(ends);
  }

  // A lower bound on the distance from n (anywhere) to the set: exact inside the box; outside, the
  // larger of the distance to the box and the nearest box node's distance less that.
  long atLeast(const Node& n) const {
    const Node lo = box_.lo();
    const Node hi = box_.hi();
    const Node q{std::clamp(n.x, lo.x, hi.x), std::clamp(n.y, lo.y, hi.y), std::clamp(n.z, lo.z, hi.z)};
    const int out = std::max({std::abs(n.x - q.x), std::abs(n.y - q.y), std::abs(n.z - q.z)});
    const int inside = dist_[box_.cell(q)];
    if (inside == GridGraph::unreachable) return out;  // no bar of the type
    return std::max(out, inside - out);
  }
  long atLeast(const Bar& b) const { return std::min(atLeast(b.a), atLeast(b.b)); }

 private:
  LatticeBox box_;
  std::vector<int> dist_;
};

// The sum of the k smallest values: a lower bound when k of them must be paired.
long sumOfSmallest(std::vector<long>& values, std::size_t k) {
  if (k < values.size()) std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  long sum = 0;
  for (std::size_t i = 0; i < k; ++i) sum += values[i];
  return sum;
}

// The target in one orientation, with a dense index from bar location to bar.
struct Orientation {
  Placement base;  // the placement of these bars as they stand
  std::vector<Bar> bars;
  LatticeBox box;                      // around the bars
  std::vector<std::int32_t> barAt;     // box cell * 13 + direction -> bar index, or -1
  std::vector<std::size_t> type;       // per bar
  std::vector<std::size_t> direction;  // per bar
  // The same bars as an orientation of smaller rotation (a symmetric target): each of its
  // placements ties that one's on cost and moving count, and loses on rotation.
  bool repeatsEarlier = false;

  Orientation(Placement placementOfBars, std::vector<Bar> placedBars)
      : base(placementOfBars), bars(std::move(placedBars)), box(LatticeBox::around(bars)) {
    barAt.assign(box.cells() * kDirections, -1);
    for (std::size_t j = 0; j < bars.size(); ++j) {
      direction.push_back(directionOf(bars[j]));
      barAt[box.cell(bars[j].a) * kDirections + direction[j]] = static_cast<std::int32_t>(j);
      type.push_back(typeIndex(typeOf(bars[j])));
    }
  }

  Placement at(int dx, int dy) const { return Placement{base.rotationDeg, base.dx + dx, base.dy + dy}; }
};

// One placement's split into kept, S (source-only) and T (target-only) elements per type.
struct Split {
  std::vector<std::size_t> kept;                           // source elements
  std::array<std::vector<std::size_t>, kTypeCount> moving;  // source elements of S per type
  std::array<std::vector<std::size_t>, kTypeCount> open;    // placed-bar indices of T per type
  std::size_t pairs = 0;                                   // sum over types of min(|S|, |T|)
};

struct Evaluation {
  TransportStatus status = TransportStatus::optimal;
  long cost = 0;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (source element, placed bar index)
};

// Which shifts of each orientation are tried.
enum class Shifts {
  all,   // every (dx, dy) whose footprint touches or overlaps the source's bounding box
  none,  // only the orientation as it stands
};

struct ShiftRange {
  int x0, x1, y0, y1;
};

// Everything the placements of one pair share: a box holding the source and every placement of
// the target, the source as a grid graph, and dense indexes from bar locations to bars.
class Workspace {
 public:
  Workspace(const Structure& source, std::vector<Orientation> orientations, Shifts shifts)
      : source_(source),
        orientations_(std::move(orientations)),
        ranges_(rangesOf(source, orientations_, shifts)),
        box_(enclosing()),
        sourceGraph_(box_, source.bars),
        unionGraph_(box_),
        solver_(box_) {
    for (const Bar& b : source.bars) {
      sourceDirection_.push_back(directionOf(b));
      sourceType_.push_back(typeIndex(typeOf(b)));
      sourceEnds_.push_back({box_.cell(b.a), box_.cell(b.b)});
    }
  }

  const Structure& source() const { return source_; }
  const std::vector<Orientation>& orientations() const { return orientations_; }
  // Calls f(orientation index, orientation, dx, dy) for every placement, in a fixed order.
  template <class F>
  void forEachPlacement(F&& f) const {
    for (std::size_t k = 0; k < orientations_.size(); ++k) {
      const ShiftRange& r = ranges_[k];
      for (int dx = r.x0; dx <= r.x1; ++dx) {
        for (int dy = r.y0; dy <= r.y1; ++dy) f(k, orientations_[k], dx, dy);
      }
    }
  }
  const LatticeBox& box() const { return box_; }
  TransportSolver& solver() { return solver_; }

  const Split& split(const Orientation& o, int dx, int dy) {
    split_.kept.clear();
    split_.pairs = 0;
    for (auto& v : split_.moving) v.clear();
    for (auto& v : split_.open) v.clear();
    targetKept_.assign(o.bars.size(), 0);
    for (std::size_t i = 0; i < source_.bars.size(); ++i) {
      const Node a = shifted(source_.bars[i].a, -dx, -dy);
      const std::int32_t j =
          o.box.contains(a) ? o.barAt[o.box.cell(a) * kDirections + sourceDirection_[i]] : std::int32_t{-1};
      if (j >= 0) {
        targetKept_[static_cast<std::size_t>(j)] = 1;
        split_.kept.push_back(i);
      } else {
        split_.moving[sourceType_[i]].push_back(i);
      }
    }
    for (std::size_t j = 0; j < o.bars.size(); ++j) {
      if (!targetKept_[j]) split_.open[o.type[j]].push_back(j);
    }
    for (std::size_t t = 0; t < kTypeCount; ++t) split_.pairs += std::min(split_.moving[t].size(), split_.open[t].size());
    return split_;
  }

  // The union of the source and the placed target, as a grid graph.
  const GridGraph& unionGraph(const Orientation& o, int dx, int dy, const Split& s) {
    unionGraph_ = sourceGraph_;
    for (const auto& open : s.open) {
      for (std::size_t j : open) unionGraph_.add(box_.cell(shifted(o.bars[j].a, dx, dy)), o.direction[j]);
    }
    return unionGraph_;
  }

  std::array<std::size_t, 2> sourceEnds(std::size_t i) const { return sourceEnds_[i]; }
  std::array<std::size_t, 2> targetEnds(const Orientation& o, int dx, int dy, std::size_t j) const {
    return {box_.cell(shifted(o.bars[j].a, dx, dy)), box_.cell(shifted(o.bars[j].b, dx, dy))};
  }

 private:
  static std::vector<ShiftRange> rangesOf(const Structure& source, const std::vector<Orientation>& orientations,
                                          Shifts shifts) {
    const LatticeBox around = LatticeBox::around(source.bars);
    const Node lo = around.lo();
    const Node hi = around.hi();
    std::vector<ShiftRange> ranges;
    for (const Orientation& o : orientations) {
      if (shifts == Shifts::none) {
        ranges.push_back({0, 0, 0, 0});
      } else {
        ranges.push_back({lo.x - o.box.hi().x, hi.x - o.box.lo().x, lo.y - o.box.hi().y, hi.y - o.box.lo().y});
      }
    }
    return ranges;
  }

  LatticeBox enclosing() const {
    const LatticeBox around = LatticeBox::around(source_.bars);
    Node lo = around.lo();
    Node hi = around.hi();
    for (std::size_t k = 0; k < orientations_.size(); ++k) {
      const Node olo = orientations_[k].box.lo();
      const Node ohi = orientations_[k].box.hi();
      const ShiftRange& r = ranges_[k];
      lo = Node{std::min(lo.x, olo.x + r.x0), std::min(lo.y, olo.y + r.y0), std::min(lo.z, olo.z)};
      hi = Node{std::max(hi.x, ohi.x + r.x1), std::max(hi.y, ohi.y + r.y1), std::max(hi.z, ohi.z)};
    }
    return LatticeBox(lo, hi);
  }

  const Structure& source_;
  std::vector<Orientation> orientations_;
  std::vector<ShiftRange> ranges_;
  LatticeBox box_;
  GridGraph sourceGraph_;
  GridGraph unionGraph_;
  TransportSolver solver_;
  std::vector<std::size_t> sourceDirection_;
  std::vector<std::size_t> sourceType_;
  std::vector<std::array<std::size_t, 2>> sourceEnds_;
  std::vector<char> targetKept_;
  Split split_;
};

// The baseline's solve, as in the paper: per type, the dense |S|x|T| matrix of hop distances (one
// BFS per element of the smaller side) and the Hungarian method.
Evaluation evaluateDense(const Structure& source, const Orientation& o, int dx, int dy, const Split& s) {
  std::vector<Bar> unionBars = source.bars;
  std::vector<std::size_t> openUnion(o.bars.size(), 0);
  for (const auto& open : s.open) {
    for (std::size_t j : open) {
      openUnion[j] = unionBars.size();
      unionBars.push_back(shifted(o.bars[j], dx, dy));
    }
  }
  const TrussGraph graph(unionBars);
  Evaluation result;
  for (std::size_t t = 0; t < kTypeCount; ++t) {
    const auto& moving = s.moving[t];
    const auto& open = s.open[t];
    if (moving.empty() || open.empty()) continue;
    const bool fromSource = moving.size() <= open.size();
    std::vector<long> costs(moving.size() * open.size(), 0);
    const std::size_t smaller = fromSource ? moving.size() : open.size();
    const std::size_t larger = fromSource ? open.size() : moving.size();
    auto unionBar = [&](bool isSource, std::size_t k) { return isSource ? moving[k] : openUnion[open[k]]; };
    for (std::size_t i = 0; i < smaller; ++i) {
      const auto [p, q] = graph.ends(unionBar(fromSource, i));
      const std::vector<int> dist = graph.distances(std::array{p, q});
      for (std::size_t j = 0; j < larger; ++j) {
        const auto [a, b] = graph.ends(unionBar(!fromSource, j));
        const int d0 = dist[a];
        const int d1 = dist[b];
        if (d0 == TrussGraph::unreachable && d1 == TrussGraph::unreachable) return {TransportStatus::infeasible, 0, {}};
        const int d = d0 == TrussGraph::unreachable ? d1 : (d1 == TrussGraph::unreachable ? d0 : std::min(d0, d1));
        costs[fromSource ? i * open.size() + j : j * open.size() + i] = d;
      }
    }
    const Assignment a = solveAssignment(costs, moving.size(), open.size());
    result.cost += a.cost;
    for (const auto& [row, col] : a.pairs) result.pairs.emplace_back(moving[row], open[col]);
  }
  std::sort(result.pairs.begin(), result.pairs.end());
  return result;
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

// Every element that is paired is paired at least as far as the nearest element of the other side
// in the union graph. Per type: one BFS from each side, and the larger of the two sums over the k
// = min(|S|, |T|) nearest elements of the other. nullopt when fewer than k elements of a side
// reach the other side at all (the placement is infeasible).
std::optional<std::array<long, kTypeCount>> graphBounds(Workspace& w, const Orientation& o, int dx, int dy,
                                                        const Split& s) {
  const GridGraph& graph = w.unionGraph(o, dx, dy, s);
  std::array<long, kTypeCount> bounds{};
  std::vector<std::size_t> from;
  std::vector<long> values;
  for (std::size_t t = 0; t < kTypeCount; ++t) {
    const std::size_t k = std::min(s.moving[t].size(), s.open[t].size());
    if (k == 0) continue;
    std::array<std::vector<std::array<std::size_t, 2>>, 2> ends;  // S, T
    for (std::size_t i : s.moving[t]) ends[0].push_back(w.sourceEnds(i));
    for (std::size_t j : s.open[t]) ends[1].push_back(w.targetEnds(o, dx, dy, j));
    for (std::size_t side = 0; side < 2; ++side) {
      from.clear();
      for (const auto& e : ends[1 - side]) from.insert(from.end(), e.begin(), e.end());
      const std::vector<int> dist = graph.distances(from);
      values.clear();
      for (const auto& [p, q] : ends[side]) {
        const int d = dist[p] < 0 ? dist[q] : (dist[q] < 0 ? dist[p] : std::min(dist[p], dist[q]));
        if (d >= 0) values.push_back(d);
      }
      if (values.size() < k) return std::nullopt;
      bounds[t] = std::max(bounds[t], sumOfSmallest(values, k));
    }
  }
  return bounds;
}

// The bound of one axis's projection. A pair's hop cost is at least the gap between the two bars'
// extents on the axis, and with c = the sum of a bar's two end coordinates, gap >= (|c_s - c_t| - 2)
// / 2. Between neighbouring values of c, the pairs must carry the difference of the matched S and
// T elements below: the S count minus the T count, less the unmatched elements, which number at
// most |S| - k of one side and |T| - k of the other. So the sum over the cuts of that difference's
// distance to [-(|T| - k), |S| - k] is at most the sum of |c_s - c_t| over the pairs.
class ProjectionBound {
 public:
  long operator()(const std::vector<int>& source, const std::vector<int>& target, std::size_t k) {
    const auto [sLo, sHi] = std::minmax_element(source.begin(), source.end());
    const auto [tLo, tHi] = std::minmax_element(target.begin(), target.end());
    const int lo = std::min(*sLo, *tLo);
    const int hi = std::max(*sHi, *tHi);
    counts_.assign(static_cast<std::size_t>(hi - lo + 1), 0);
    for (int c : source) ++counts_[static_cast<std::size_t>(c - lo)];
    for (int c : target) --counts_[static_cast<std::size_t>(c - lo)];
    const long sourceSpare = static_cast<long>(source.size() - k);
    const long targetSpare = static_cast<long>(target.size() - k);
    long below = 0;
    long crossings = 0;
    for (std::size_t c = 0; c + 1 < counts_.size(); ++c) {
      below += counts_[c];
      crossings += std::max({0L, below - sourceSpare, -targetSpare - below});
    }
    const long doubled = crossings - 2 * static_cast<long>(k);
    return doubled > 0 ? (doubled + 1) / 2 : 0;
  }

 private:
  std::vector<long> counts_;
};

// Per type, cheap lower bounds for every placement: from precomputed Chebyshev distance fields
// (each S element to the nearest target bar of its type, each T bar to the nearest source bar),
// and from the projections on x, y and z.
class FieldBounds {
 public:
  explicit FieldBounds(const Workspace& w) {
    const GridGraph lattice = GridGraph::filled(w.box());
    for (std::size_t t = 0; t < kTypeCount; ++t) {
      sourceFields_.emplace_back(lattice, w.source().bars, static_cast<BarType>(t + 1));
    }
    for (const Orientation& o : w.orientations()) {
      const GridGraph orientationLattice = GridGraph::filled(o.box);
      auto& fields = targetFields_.emplace_back();
      for (std::size_t t = 0; t < kTypeCount; ++t) {
        fields.emplace_back(orientationLattice, o.bars, static_cast<BarType>(t + 1));
      }
    }
  }

  std::array<long, kTypeCount> operator()(const Workspace& w, std::size_t orientation, int dx, int dy,
                                          const Split& s) {
    const Orientation& o = w.orientations()[orientation];
    std::array<long, kTypeCount> bounds{};
    for (std::size_t t = 0; t < kTypeCount; ++t) {
      const std::size_t k = std::min(s.moving[t].size(), s.open[t].size());
      if (k == 0) continue;
      fromSource_.clear();
      fromTarget_.clear();
      for (auto& c : sourceSums_) c.clear();
      for (auto& c : targetSums_) c.clear();
      for (std::size_t i : s.moving[t]) {
        const Bar& b = w.source().bars[i];
        fromSource_.push_back(targetFields_[orientation][t].atLeast(shifted(b, -dx, -dy)));
        sourceSums_[0].push_back(b.a.x + b.b.x);
        sourceSums_[1].push_back(b.a.y + b.b.y);
        sourceSums_[2].push_back(b.a.z + b.b.z);
      }
      for (std::size_t j : s.open[t]) {
        const Bar b = shifted(o.bars[j], dx, dy);
        fromTarget_.push_back(sourceFields_[t].atLeast(b));
        targetSums_[0].push_back(b.a.x + b.b.x);
        targetSums_[1].push_back(b.a.y + b.b.y);
        targetSums_[2].push_back(b.a.z + b.b.z);
      }
      bounds[t] = std::max(sumOfSmallest(fromSource_, k), sumOfSmallest(fromTarget_, k));
      for (std::size_t axis = 0; axis < 3; ++axis) {
        bounds[t] = std::max(bounds[t], projection_(sourceSums_[axis], targetSums_[axis], k));
      }
    }
    return bounds;
  }

 private:
  std::vector<DistanceField> sourceFields_;
  std::vector<std::vector<DistanceField>> targetFields_;
  std::vector<long> fromSource_;
  std::vector<long> fromTarget_;
  std::array<std::vector<int>, 3> sourceSums_;  // per axis, the sum of each S element's two ends
  std::array<std::vector<int>, 3> targetSums_;
  ProjectionBound projection_;
};

long total(const std::array<long, kTypeCount>& bounds) { return bounds[0] + bounds[1] + bounds[2]; }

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

struct Best {
  std::size_t orientation = 0;
  int dx = 0;
  int dy = 0;
  Key key{};
  Evaluation evaluation;
};

Key keyOf(long cost, std::size_t pairs, const Orientation& o, int dx, int dy) {
  const Placement p = o.at(dx, dy);
  return {cost, pairs, p.rotationDeg, p.dx, p.dy};
}

std::optional<Best> matchBaseline(Workspace& w, MatchStats& stats) {
  std::optional<Best> best;
  w.forEachPlacement([&](std::size_t k, const Orientation& o, int dx, int dy) {
    const Split& s = w.split(o, dx, dy);
    Evaluation e = evaluateDense(w.source(), o, dx, dy, s);
    ++stats.evaluated;
    if (e.status != TransportStatus::optimal) {
      ++stats.infeasible;
      return;
    }
    const Key key = keyOf(e.cost, s.pairs, o, dx, dy);
    if (!best || key < best->key) best = Best{k, dx, dy, key, std::move(e)};
  });
  return best;
}

// Best-first over lower bounds that tighten lazily: every placement starts with its field and
// projection bounds; when it comes first it gets the (stronger, dearer) graph bound; when it comes
// first again it is solved exactly, and the solve gives up once it cannot beat the best found. The
// search stops when the first pending bound is above the best exact key. Orientations that repeat
// an earlier one are skipped (counted as pruned).
std::optional<Best> matchPruned(Workspace& w, MatchStats& stats) {
  struct Pending {
    Key key;
    int level = 0;  // 0: field bound, 1: graph bound
    std::array<long, kTypeCount> bounds{};
    std::size_t orientation = 0;
    int dx = 0;
    int dy = 0;
    bool operator>(const Pending& other) const { return key > other.key; }
  };
  FieldBounds fieldBounds(w);
  std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue;
  w.forEachPlacement([&](std::size_t k, const Orientation& o, int dx, int dy) {
    if (o.repeatsEarlier) return;
    const Split& s = w.split(o, dx, dy);
    const auto bounds = fieldBounds(w, k, dx, dy, s);
    queue.push({keyOf(total(bounds), s.pairs, o, dx, dy), 0, bounds, k, dx, dy});
  });
  std::optional<Best> best;
  while (!queue.empty()) {
    Pending p = queue.top();
    if (best && p.key > best->key) break;
    queue.pop();
    const Orientation& o = w.orientations()[p.orientation];
    const Split& s = w.split(o, p.dx, p.dy);
    if (p.level == 0) {
      const auto graph = graphBounds(w, o, p.dx, p.dy, s);
      if (!graph) {
        ++stats.evaluated;
        ++stats.infeasible;
        continue;
      }
      for (std::size_t t = 0; t < kTypeCount; ++t) p.bounds[t] = std::max(p.bounds[t], (*graph)[t]);
      p.level = 1;
      std::get<0>(p.key) = total(p.bounds);
      queue.push(p);
      continue;
    }
    ++stats.evaluated;
    // The placement can only win with a total up to the best's cost, or one less when the best's
    // tie-break fields (moving count, rotation, dx, dy) come first.
    long budget = std::numeric_limits<long>::max();
    if (best) {
      const Key tieAtBest = keyOf(std::get<0>(best->key), s.pairs, o, p.dx, p.dy);
      budget = std::get<0>(best->key) - (tieAtBest < best->key ? 0 : 1);
    }
    Evaluation e = evaluateFlow(w, o, p.dx, p.dy, s, p.bounds, budget);
    if (e.status == TransportStatus::infeasible) ++stats.infeasible;
    if (e.status != TransportStatus::optimal) continue;
    const Key key = keyOf(e.cost, s.pairs, o, p.dx, p.dy);
    if (!best || key < best->key) best = Best{p.orientation, p.dx, p.dy, key, std::move(e)};
  }
  stats.pruned = stats.placements - stats.evaluated;
  return best;
}

std::size_t placementCount(const Workspace& w) {
  std::size_t count = 0;
  w.forEachPlacement([&](std::size_t, const Orientation&, int, int) { ++count; });
  return count;
}

}  // namespace

std::optional<MatcherKind> matcherFromString(std::string_view name) {
  if (name == "baseline") return MatcherKind::baseline;
  if (name == "pruned") return MatcherKind::pruned;
  return std::nullopt;
}

std::string_view toString(MatcherKind kind) { return kind == MatcherKind::baseline ? "baseline" : "pruned"; }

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

std::optional<Matching> match(const Structure& source, const Structure& target, MatcherKind kind) {
  std::vector<Orientation> orientations;
  std::vector<std::vector<Bar>> barSets;
  for (int rotation : kRotations) {
    Orientation& o = orientations.emplace_back(Placement{rotation, 0, 0}, place(target, {rotation, 0, 0}).bars);
    std::vector<Bar> sorted = o.bars;
    std::sort(sorted.begin(), sorted.end());
    o.repeatsEarlier = std::find(barSets.begin(), barSets.end(), sorted) != barSets.end();
    barSets.push_back(std::move(sorted));
  }
  Workspace w(source, std::move(orientations), Shifts::all);
  MatchStats stats;
  stats.placements = placementCount(w);
  std::optional<Best> best = kind == MatcherKind::baseline ? matchBaseline(w, stats) : matchPruned(w, stats);
  planningLog().debug("matcher {}: {} placements, {} evaluated, {} pruned, {} infeasible", toString(kind),
                      stats.placements, stats.evaluated, stats.pruned, stats.infeasible);
  if (!best) return std::nullopt;
  const Orientation& o = w.orientations()[best->orientation];
  const Split s = w.split(o, best->dx, best->dy);
  return toMatching(source, target.name, o, best->dx, best->dy, s, std::move(best->evaluation), stats);
}

}  // namespace trussmorph::planning
