// The pruned matcher (the default): exact like the baseline, but placements whose proven lower
// bound cannot beat the best found are skipped, and each assignment is a min-cost flow over the
// truss graph (transport.hpp); same placement and cost as the baseline.
#include <algorithm>
#include <limits>
#include <memory>
#include <queue>
#include <tuple>

#include "planning/placement_search.hpp"

namespace trussmorph::planning {

namespace {

using namespace matching;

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

// The lattice isometries of the plane that map the source onto itself (as a rotation or mirror
// followed by a translation; z stays). Such a map carries each placement of the target onto
// another placement of an orientation, when the target's image is one, with the same union graph
// up to the map: the same cost, moving count and feasibility. So a placement is never the best when
// one of its images comes before it in the key order (rotation, dx, dy), and is skipped.
class SourceSymmetries {
 public:
  explicit SourceSymmetries(const Workspace& w) {
    const std::vector<Bar> source = sorted(w.source().bars);
    std::vector<std::vector<Bar>> orientationBars;
    for (const Orientation& o : w.orientations()) orientationBars.push_back(sorted(o.bars));
    images_.resize(w.orientations().size());
    const Node sourceLow = lowest(w.source().bars);
    for (const PlaneMap& m : kPlaneMaps) {
      const auto [mapped, low] = image(m, w.source().bars);
      const Node shift{sourceLow.x - low.x, sourceLow.y - low.y, 0};
      if (moved(mapped, shift) != source) continue;
      for (std::size_t k = 0; k < orientationBars.size(); ++k) {
        const auto [bars, lowK] = image(m, w.orientations()[k].bars);
        const std::vector<Bar> normal = moved(bars, Node{-lowK.x, -lowK.y, 0});
        for (std::size_t n = 0; n < orientationBars.size(); ++n) {
          if (orientationBars[n] == normal) images_[k].push_back({n, m, lowK.x + shift.x, lowK.y + shift.y});
        }
      }
    }
  }

  // Whether an image of placement (orientation k, dx, dy) comes first in the key order.
  bool hasEarlierImage(const Workspace& w, std::size_t k, int dx, int dy) const {
    const Placement p = w.orientations()[k].at(dx, dy);
    for (const Image& i : images_[k]) {
      const Node d = apply(i.map, Node{dx, dy, 0});
      const Placement q = w.orientations()[i.orientation].at(d.x + i.x, d.y + i.y);
      if (std::tuple{q.rotationDeg, q.dx, q.dy} < std::tuple{p.rotationDeg, p.dx, p.dy}) return true;
    }
    return false;
  }

 private:
  struct PlaneMap {  // (x, y) -> (xx x + xy y, yx x + yy y)
    int xx, xy, yx, yy;
  };
  static constexpr std::array<PlaneMap, 8> kPlaneMaps{{{1, 0, 0, 1}, {0, -1, 1, 0}, {-1, 0, 0, -1}, {0, 1, -1, 0},
                                                       {-1, 0, 0, 1}, {1, 0, 0, -1}, {0, 1, 1, 0}, {0, -1, -1, 0}}};
  struct Image {  // placement (k, d) maps to (orientation, map(d) + (x, y))
    std::size_t orientation;
    PlaneMap map;
    int x, y;
  };

  static Node apply(const PlaneMap& m, const Node& n) { return {m.xx * n.x + m.xy * n.y, m.yx * n.x + m.yy * n.y, n.z}; }
  static Node lowest(const std::vector<Bar>& bars) {
    Node low{std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), 0};
    for (const Bar& b : bars) {
      low = Node{std::min({low.x, b.a.x, b.b.x}), std::min({low.y, b.a.y, b.b.y}), 0};
    }
    return low;
  }
  static std::vector<Bar> sorted(std::vector<Bar> bars) {
    std::sort(bars.begin(), bars.end());
    return bars;
  }
  // The bars under the map (endpoints in makeBar's order) and their lowest x and y.
  static std::pair<std::vector<Bar>, Node> image(const PlaneMap& m, const std::vector<Bar>& bars) {
    std::vector<Bar> out;
    out.reserve(bars.size());
    for (const Bar& b : bars) out.push_back(*makeBar(apply(m, b.a), apply(m, b.b)));
    const Node low = lowest(out);
    return {std::move(out), low};
  }
  static std::vector<Bar> moved(const std::vector<Bar>& bars, const Node& by) {
    std::vector<Bar> out;
    out.reserve(bars.size());
    for (const Bar& b : bars) out.push_back(*makeBar(Node{b.a.x + by.x, b.a.y + by.y, b.a.z}, Node{b.b.x + by.x, b.b.y + by.y, b.b.z}));
    return sorted(std::move(out));
  }

  std::vector<std::vector<Image>> images_;  // per orientation
};

// Best-first over lower bounds that tighten lazily: every placement starts with its field and
// projection bounds; when it comes first it gets the (stronger, dearer) graph bound; when it comes
// first again it is solved exactly, and the solve gives up once it cannot beat the best found. The
// search stops when the first pending bound is above the best exact key. Placements with an earlier
// image under a symmetry of the source (SourceSymmetries, which includes an orientation repeating an
// earlier one) are skipped, counted as pruned.
class PrunedMatcher final : public Matcher {
 public:
  std::optional<Best> best(Workspace& w, MatchStats& stats) const override {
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
    const SourceSymmetries symmetries(w);
    std::priority_queue<Pending, std::vector<Pending>, std::greater<>> queue;
    w.forEachPlacement([&](std::size_t k, const Orientation& o, int dx, int dy) {
      if (symmetries.hasEarlierImage(w, k, dx, dy)) return;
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
};

}  // namespace

std::unique_ptr<Matcher> makePrunedMatcher() { return std::make_unique<PrunedMatcher>(); }

}  // namespace trussmorph::planning
