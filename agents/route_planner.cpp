#include "agents/route_planner.hpp"

#include <algorithm>
#include <limits>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>

#include "agents/robot.hpp"

namespace trussmorph::agents {

namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_weight_t, double>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;

std::size_t vertexOf(const RouteState& s) { return 2 * s.bar + static_cast<std::size_t>(s.end); }
RouteState stateOf(std::size_t v) { return RouteState{v / 2, static_cast<int>(v % 2)}; }

struct UsableVertex {
  const std::function<bool(const RouteState&)>* usable = nullptr;
  bool operator()(Vertex v) const { return (*usable)(stateOf(v)); }
};

struct Done {};

// Records the cheapest goal (its distance plus its extra cost) and stops the search once no
// state left in the queue can beat it.
class BestGoal : public boost::default_dijkstra_visitor {
 public:
  BestGoal(const std::function<bool(const RouteState&)>* goal, const std::function<double(const RouteState&)>* extra,
           const std::vector<double>* distance, std::optional<Vertex>* best, double* bestCost)
      : goal_(goal), extra_(extra), distance_(distance), best_(best), bestCost_(bestCost) {}
  template <class G>
  void examine_vertex(Vertex v, const G&) const {
    const double d = (*distance_)[v];
    if (*best_ && d >= *bestCost_) throw Done{};
    if (!(*goal_)(stateOf(v))) return;
    const double cost = d + (*extra_ ? (*extra_)(stateOf(v)) : 0.0);
    if (!*best_ || cost < *bestCost_) {
      *best_ = v;
      *bestCost_ = cost;
    }
  }

 private:
  const std::function<bool(const RouteState&)>* goal_;
  const std::function<double(const RouteState&)>* extra_;
  const std::vector<double>* distance_;
  std::optional<Vertex>* best_;
  double* bestCost_;
};

}  // namespace

struct RoutePlanner::Impl {
  Graph graph;
  mutable std::vector<Vertex> predecessor;
  mutable std::vector<double> distance;
};

RoutePlanner::RoutePlanner(const BarIndex& index, const HingeTiming& timing) : impl_(std::make_unique<Impl>()) {
  Graph& g = impl_->graph;
  g = Graph(2 * index.size());
  for (std::size_t b = 0; b < index.size(); ++b) {
    boost::add_edge(2 * b, 2 * b + 1, timing.translateSeconds(index.bar(b)), g);
  }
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
        boost::add_edge(vertexOf({bars[i], index.endOf(bars[i], node)}), vertexOf({bars[j], index.endOf(bars[j], node)}),
                        weight, g);
      }
    }
  }
  impl_->predecessor.resize(boost::num_vertices(g));
  impl_->distance.resize(boost::num_vertices(g));
}

RoutePlanner::~RoutePlanner() = default;

std::optional<Route> RoutePlanner::shortest(std::span<const RouteState> sources,
                                            const std::function<bool(const RouteState&)>& usable,
                                            const std::function<bool(const RouteState&)>& goal,
                                            const std::function<double(const RouteState&)>& extra) const {
  const boost::filtered_graph<Graph, boost::keep_all, UsableVertex> view(impl_->graph, boost::keep_all(),
                                                                          UsableVertex{&usable});
  std::vector<Vertex> starts;
  for (const RouteState& s : sources) {
    if (usable(s)) starts.push_back(vertexOf(s));
  }
  if (starts.empty()) return std::nullopt;
  std::vector<Vertex>& pred = impl_->predecessor;
  std::vector<double>& dist = impl_->distance;
  const auto index = boost::get(boost::vertex_index, impl_->graph);
  std::optional<Vertex> found;
  double cost = 0;
  try {
    boost::dijkstra_shortest_paths(
        view, starts.begin(), starts.end(), boost::make_iterator_property_map(pred.begin(), index),
        boost::make_iterator_property_map(dist.begin(), index), boost::get(boost::edge_weight, impl_->graph), index,
        std::less<double>(), boost::closed_plus<double>(), std::numeric_limits<double>::infinity(), 0.0,
        BestGoal(&goal, &extra, &dist, &found, &cost));
  } catch (const Done&) {
  }
  if (!found) return std::nullopt;
  Route route;
  for (Vertex v = *found;; v = pred[v]) {
    route.push_back(stateOf(v));
    if (pred[v] == v) break;
  }
  std::reverse(route.begin(), route.end());
  return route;
}

}  // namespace trussmorph::agents
