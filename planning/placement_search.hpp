// The common ground of the matchers (matcher.hpp): the candidate placements of a target on a
// source and the work they share — the split of each placement into kept, S and T elements, the
// union graph, the exact min-cost-flow solve — and the order in which placements compete.
//   Workspace w(source, orientationsOf(target), Shifts::all);
//   w.forEachPlacement([&](std::size_t k, const Orientation& o, int dx, int dy) { w.split(o, dx, dy); });
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "planning/grid_graph.hpp"
#include "planning/lattice_box.hpp"
#include "planning/matcher.hpp"
#include "planning/placement.hpp"
#include "planning/structure.hpp"
#include "planning/transport.hpp"

namespace trussmorph::planning::matching {

constexpr std::size_t kTypeCount = 3;

inline std::size_t typeIndex(BarType t) { return static_cast<std::size_t>(t) - 1; }
inline Node shifted(const Node& n, int dx, int dy) { return Node{n.x + dx, n.y + dy, n.z}; }
inline Bar shifted(const Bar& b, int dx, int dy) { return Bar{shifted(b.a, dx, dy), shifted(b.b, dx, dy)}; }

// Ordering of placements: cost, then fewer moving elements, then rotation, dx, dy.
using Key = std::tuple<long, std::size_t, int, int, int>;

// The target in one orientation, with a dense index from bar location to bar.
struct Orientation {
  Placement base;  // the placement of these bars as they stand
  std::vector<Bar> bars;
  LatticeBox box;                      // around the bars
  std::vector<std::int32_t> barAt;     // box cell * 13 + direction -> bar index, or -1
  std::vector<std::size_t> type;       // per bar
  std::vector<std::size_t> direction;  // per bar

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

// The target in each of its four rotations, as placed at the origin.
std::vector<Orientation> orientationsOf(const Structure& target);

// The default solve: per type, a min-cost flow over the union graph (transport.hpp). Gives up
// once the cost is proven to exceed `budget`, counting `bounds` for the types not yet solved.
Evaluation evaluateFlow(Workspace& w, const Orientation& o, int dx, int dy, const Split& s,
                        const std::array<long, kTypeCount>& bounds, long budget);

// The matching of one placement and its evaluation.
Matching toMatching(const Structure& source, const std::string& targetName, const Orientation& o, int dx, int dy,
                    const Split& s, Evaluation e, const MatchStats& stats);

// The winning placement of a search: orientation index, shift, its key and its evaluation.
struct Best {
  std::size_t orientation = 0;
  int dx = 0;
  int dy = 0;
  Key key{};
  Evaluation evaluation;
};

inline Key keyOf(long cost, std::size_t pairs, const Orientation& o, int dx, int dy) {
  const Placement p = o.at(dx, dy);
  return {cost, pairs, p.rotationDeg, p.dx, p.dy};
}

}  // namespace trussmorph::planning::matching
