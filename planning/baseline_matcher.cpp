// The baseline matcher, the paper's method: every placement is evaluated, each by a dense cost
// matrix of hop distances and the Hungarian method.
#include <memory>

#include "planning/assignment.hpp"
#include "planning/placement_search.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

namespace {

using namespace matching;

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

class BaselineMatcher final : public Matcher {
 public:
  std::optional<Best> best(Workspace& w, MatchStats& stats) const override {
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
};

}  // namespace

std::unique_ptr<Matcher> makeBaselineMatcher() { return std::make_unique<BaselineMatcher>(); }

}  // namespace trussmorph::planning
