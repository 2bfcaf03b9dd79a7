#include "agents/route_planner.hpp"

#include <algorithm>

#include "agents/robot.hpp"

namespace trussmorph::agents {

namespace {

struct Edge {
  std::uint32_t u = 0;
  std::uint32_t v = 0;
  double seconds = 0;
};

}  // namespace

RoutePlanner::RoutePlanner(const BarIndex& index, const HingeTiming& timing) {
  std::vector<Edge> edges;
  for (std::size_t b = 0; b < index.size(); ++b) edges.push_back(Edge{static_cast<Vertex>(2 * b), static_cast<Vertex>(2 * b + 1), timing.translateSeconds(index.bar(b))});
  for (std::size_t n = 0; n < index.nodeCount(); ++n) {
    const planning::Node& node = index.node(n);
    const std::vector<std::size_t>& bars = index.barsAt(n);
    for (std::size_t i = 0; i < bars.size(); ++i) {
      for (std::size_t j = i + 1; j < bars.size(); ++j) {
        const planning::Bar& first = index.bar(bars[i]);
        const planning::Bar& second = index.bar(bars[j]);
        if (!hingeReaches(first, second, node)) continue;
        const double weight = timing.grip_s + timing.release_s +
                              timing.swingSeconds(kMaxHingeDeg - angleAtNodeDeg(first, second, node));
        edges.push_back(Edge{vertexOf({bars[i], index.endOf(bars[i], node)}),
                             vertexOf({bars[j], index.endOf(bars[j], node)}), weight});
      }
    }
  }
  // Each vertex's arcs in the order its edges were made, as an adjacency list would keep them:
  // the edges sorted by source, stably, for the sorted CSR constructor.
  const std::size_t vertices = 2 * index.size();
  std::vector<std::size_t> first(vertices + 1, 0);
  for (const Edge& e : edges) {
    ++first[e.u + 1];
    ++first[e.v + 1];
  }
  for (std::size_t v = 0; v < vertices; ++v) first[v + 1] += first[v];
  std::vector<std::pair<Vertex, Vertex>> arcs(first.back());
  std::vector<Arc> weights(first.back());
  for (const Edge& e : edges) {
    for (const auto& [from, to] : {std::pair{e.u, e.v}, std::pair{e.v, e.u}}) {
      arcs[first[from]] = {from, to};
      weights[first[from]++] = Arc{e.seconds};
    }
  }
  graph_ = Graph(boost::edges_are_sorted, arcs.begin(), arcs.end(), weights.begin(), static_cast<Vertex>(vertices));
  visits_.assign(vertices, Visit{});
  known_.assign(vertices, Known::unasked);
}

std::optional<Route> RoutePlanner::finish(std::optional<Vertex> v) const {
  std::optional<Route> route;
  if (v) {
    route.emplace();
    for (Vertex at = *v;; at = visits_[at].predecessor) {
      route->push_back(stateOf(at));
      if (visits_[at].predecessor == at) break;
    }
    std::reverse(route->begin(), route->end());
  }
  for (Vertex t : touched_) visits_[t] = Visit{};
  touched_.clear();
  for (Vertex v : asked_) known_[v] = Known::unasked;
  asked_.clear();
  return route;
}

}  // namespace trussmorph::agents
