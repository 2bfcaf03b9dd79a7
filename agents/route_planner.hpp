// Shortest-time robot routes over the bars: Dijkstra (Boost.Graph) on (bar, end) states, where
// moving to the other end of a bar is a translate and moving to another bar at the same node a step.
//   RoutePlanner routes(index, timing);
//   auto r = routes.shortest(sources, [&](const RouteState& s) { return usable(s.bar); }, isGoal);  // nullopt: none
#pragma once

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/properties.hpp>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "agents/bar_index.hpp"
#include "agents/hinge_timing.hpp"

namespace trussmorph::agents {

// A robot gripping `bar` with its hinge at the bar's end `end` (0: bar.a, 1: bar.b).
struct RouteState {
  std::size_t bar = 0;
  int end = 0;
  bool operator==(const RouteState&) const = default;
};

// Consecutive states differ either in the end (translate) or in the bar at the same node (step).
using Route = std::vector<RouteState>;

class RoutePlanner {
 public:
  // Step weights estimate a step as grip + release + a swing from straight to the bars' angle;
  // the executor times the real motion from the robot's pose (docs/simulator.md).
  RoutePlanner(const BarIndex& index, const HingeTiming& timing);

  // The cheapest route from any of `sources` (distinct) to a state satisfying `goal`, over
  // states for which `usable` holds (unusable sources are skipped); reaching a goal state g
  // costs `extra(g)` seconds more. The route starts at the source it used. The search stops
  // once no state left can beat the best goal, and costs O(states visited), not O(all states).
  // It is boost::dijkstra_shortest_paths_no_init over the graph filtered by `usable`, with the
  // colour, distance and predecessor maps owned here and reset through the vertices the search
  // touched; its visitor tests goals and stops it by throwing (docs/decisions.md, #9 graph layer).
  template <class Usable, class Goal, class Extra>
  std::optional<Route> shortest(std::span<const RouteState> sources, Usable usable, Goal goal, Extra extra) const {
    return within(sources, usable, goal, extra, std::numeric_limits<double>::infinity()).route;
  }
  // The same search for goals costing less than `limit` seconds: it stops once every state left is
  // `limit` away (`cut`: a goal might lie farther; no route then).
  struct Found {
    std::optional<Route> route;
    bool cut = false;
  };
  template <class Usable, class Goal, class Extra>
  Found within(std::span<const RouteState> sources, Usable usable, Goal goal, Extra extra, double limit) const;
  template <class Usable, class Goal>
  std::optional<Route> shortest(std::span<const RouteState> sources, Usable usable, Goal goal) const {
    return shortest(sources, usable, goal, [](const RouteState&) { return 0.0; });
  }

 private:
  using Vertex = std::uint32_t;
  struct Arc {
    double seconds = 0;
  };
  // States 2 * bar + end; each vertex's arcs in the order its edges were made.
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Arc, boost::no_property,
                                                   Vertex, Vertex>;
  // One vertex's search state in one record (the search is bound by memory accesses).
  struct Visit {
    double distance = std::numeric_limits<double>::infinity();
    Vertex predecessor = 0;
    boost::default_color_type colour = boost::white_color;
  };
  // A property map onto one member of the visits.
  template <class T, T Visit::*Member>
  struct VisitMap {
    using key_type = Vertex;
    using value_type = T;
    using reference = T&;
    using category = boost::lvalue_property_map_tag;
    Visit* visits = nullptr;
    T& operator[](Vertex v) const { return visits[v].*Member; }
    friend T get(const VisitMap& m, Vertex v) { return m[v]; }
    friend void put(const VisitMap& m, Vertex v, T value) { m[v] = value; }
  };
  using DistanceMap = VisitMap<double, &Visit::distance>;
  using PredecessorMap = VisitMap<Vertex, &Visit::predecessor>;
  using ColourMap = VisitMap<boost::default_color_type, &Visit::colour>;
  // Keeps the arcs into usable states (filtered_graph's vertex predicate looks at targets). A
  // state is the target of about as many arcs as its node has bars, so the caller's test is asked
  // once per state and search, its answer kept in `known` (reset through `asked`).
  enum class Known : std::uint8_t { unasked, usable, unusable };
  template <class Usable>
  struct UsableTarget {
    const Usable* usable = nullptr;
    Known* known = nullptr;
    std::vector<Vertex>* asked = nullptr;
    bool operator()(Vertex v) const {
      if (known[v] == Known::unasked) {
        known[v] = (*usable)(stateOf(v)) ? Known::usable : Known::unusable;
        asked->push_back(v);
      }
      return known[v] == Known::usable;
    }
  };
  // The cheapest goal reached so far (cost = distance + extra).
  struct Best {
    std::optional<Vertex> vertex;
    double cost = std::numeric_limits<double>::infinity();
  };
  // Thrown by the visitor once no state left can beat the best goal, or all are `limit` away.
  struct NothingBetter {};
  struct Limit {};
  // Records the touched vertices; on examining a vertex (taken off the heap, so no cheaper one is
  // left) stops when it cannot beat the best goal or is `limit` away, else tests it as a goal.
  template <class Goal, class Extra>
  struct Search : boost::default_dijkstra_visitor {
    Best* best = nullptr;
    std::vector<Vertex>* touched = nullptr;
    const Goal* goal = nullptr;
    const Extra* extra = nullptr;
    const Visit* visits = nullptr;
    double limit = std::numeric_limits<double>::infinity();
    template <class G>
    void discover_vertex(Vertex v, const G&) const {
      touched->push_back(v);
    }
    template <class G>
    void examine_vertex(Vertex u, const G&) const {
      const double d = visits[u].distance;
      if (best->vertex && d >= best->cost) throw NothingBetter{};
      if (d >= limit) throw Limit{};
      const RouteState at = stateOf(u);
      if (!(*goal)(at)) return;
      const double cost = d + (*extra)(at);
      if (!best->vertex || cost < best->cost) {
        best->vertex = u;
        best->cost = cost;
      }
    }
  };

  static Vertex vertexOf(const RouteState& s) { return static_cast<Vertex>(2 * s.bar + static_cast<std::size_t>(s.end)); }
  static RouteState stateOf(Vertex v) { return RouteState{v / 2, static_cast<int>(v % 2)}; }

  // The route to `v` back from its source, if any; every search state is reset for the next search.
  std::optional<Route> finish(std::optional<Vertex> v) const;

  Graph graph_;
  // search state, white / infinite outside a search
  mutable std::vector<Visit> visits_;
  mutable std::vector<Vertex> sources_;
  mutable std::vector<Vertex> touched_;  // vertices discovered in this search
  mutable std::vector<Known> known_;     // per vertex: the usable test's answer in this search
  mutable std::vector<Vertex> asked_;    // vertices whose answer is kept
};

template <class Usable, class Goal, class Extra>
RoutePlanner::Found RoutePlanner::within(std::span<const RouteState> sources, Usable usable, Goal goal, Extra extra,
                                         double limit) const {
  sources_.clear();
  for (const RouteState& s : sources) {
    if (!usable(s)) continue;
    const Vertex v = vertexOf(s);
    visits_[v].distance = 0.0;
    visits_[v].predecessor = v;
    sources_.push_back(v);
  }
  if (sources_.empty()) return {};
  Visit* visits = visits_.data();
  const boost::filtered_graph<Graph, boost::keep_all, UsableTarget<Usable>> g(
      graph_, boost::keep_all(), UsableTarget<Usable>{&usable, known_.data(), &asked_});
  Best best;
  Search<Goal, Extra> search;
  search.best = &best;
  search.touched = &touched_;
  search.goal = &goal;
  search.extra = &extra;
  search.visits = visits;
  search.limit = limit;
  bool cut = false;
  try {
    boost::dijkstra_shortest_paths_no_init(g, sources_.begin(), sources_.end(), PredecessorMap{visits},
                                           DistanceMap{visits}, get(&Arc::seconds, graph_),
                                           boost::typed_identity_property_map<Vertex>(), std::less<double>(),
                                           std::plus<double>(), 0.0, search, ColourMap{visits});
  } catch (const NothingBetter&) {
  } catch (const Limit&) {
    cut = true;
  }
  return Found{finish(cut ? std::nullopt : best.vertex), cut};
}

}  // namespace trussmorph::agents
