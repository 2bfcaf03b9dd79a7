// Shortest-time robot routes over the bars: Dijkstra (Boost.Graph) on (bar, end) states, where
// moving to the other end of a bar is a translate and moving to another bar at the same node a step.
//   RoutePlanner routes(index, timing);
//   auto r = routes.shortest(sources, [&](const RouteState& s) { return usable(s.bar); }, isGoal);  // nullopt: none
#pragma once

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/detail/d_ary_heap.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/properties.hpp>
#include <boost/graph/relax.hpp>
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
  // It is Dijkstra as Boost.Graph runs it (breadth_first_visit over the graph filtered by
  // `usable`, a 4-ary d_ary_heap_indirect, relax_target on tree and gray-target edges), with the
  // heap, colour, distance, predecessor and heap-position maps owned here and reset through the
  // vertices the search touched; ties go as dijkstra_shortest_paths breaks them.
  template <class Usable, class Goal, class Extra>
  std::optional<Route> shortest(std::span<const RouteState> sources, Usable usable, Goal goal, Extra extra) const;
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
  static constexpr Vertex kNotInHeap = std::numeric_limits<Vertex>::max();
  // One vertex's search state in one record (the search is bound by memory accesses).
  struct Visit {
    double distance = std::numeric_limits<double>::infinity();
    Vertex predecessor = 0;
    Vertex position = kNotInHeap;  // in the heap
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
  // The heap's index map, as std::size_t with -1 for "not in the heap".
  struct PositionMap {
    using key_type = Vertex;
    using value_type = std::size_t;
    using reference = std::size_t;
    using category = boost::read_write_property_map_tag;
    Visit* visits = nullptr;
    std::size_t at(Vertex v) const {
      const Vertex p = visits[v].position;
      return p == kNotInHeap ? static_cast<std::size_t>(-1) : p;
    }
    void set(Vertex v, std::size_t p) const { visits[v].position = static_cast<Vertex>(p); }
    friend std::size_t get(const PositionMap& m, Vertex v) { return m.at(v); }
    friend void put(const PositionMap& m, Vertex v, std::size_t p) { m.set(v, p); }
  };
  // The heap's storage: the planner's vector, kept (with its capacity) between searches.
  struct HeapStore {
    using size_type = std::size_t;
    using value_type = Vertex;
    std::vector<Vertex>* data = nullptr;
    size_type size() const { return data->size(); }
    bool empty() const { return data->empty(); }
    void push_back(Vertex v) const { data->push_back(v); }
    void pop_back() const { data->pop_back(); }
    Vertex& back() const { return data->back(); }
    Vertex& operator[](size_type i) const { return (*data)[i]; }
  };
  using Weights = boost::property_map<Graph, double Arc::*>::const_type;
  using Heap = boost::d_ary_heap_indirect<Vertex, 4, PositionMap, DistanceMap, std::less<double>, HeapStore>;
  // The cheapest goal reached so far (cost = distance + extra).
  struct Best {
    std::optional<Vertex> vertex;
    double cost = std::numeric_limits<double>::infinity();
  };
  // The search's buffer: the heap, read as empty once no state left can beat the best goal.
  struct StoppingQueue {
    Heap& heap;
    const Best& best;
    const Visit* visits;
    bool empty() const { return heap.empty() || (best.vertex && visits[heap.top()].distance >= best.cost); }
    Vertex top() const { return heap.top(); }
    void pop() { heap.pop(); }
    void push(Vertex v) { heap.push(v); }
  };
  // Keeps the arcs into usable states (filtered_graph's vertex predicate looks at targets).
  template <class Usable>
  struct UsableTarget {
    const Usable* usable = nullptr;
    bool operator()(Vertex v) const { return (*usable)(stateOf(v)); }
  };
  // Dijkstra's relaxation on the BFS events, the touched list, and the goal test on examination.
  template <class Goal, class Extra>
  struct Search : boost::default_bfs_visitor {
    Heap* heap;
    Best* best;
    std::vector<Vertex>* touched;
    const Goal* goal;
    const Extra* extra;
    DistanceMap distance;
    PredecessorMap predecessor;
    Weights weights;
    template <class Edge, class G>
    void tree_edge(Edge e, const G& g) const {
      boost::relax_target(e, g, weights, predecessor, distance, std::plus<double>(), std::less<double>());
    }
    template <class Edge, class G>
    void gray_target(Edge e, const G& g) const {
      if (boost::relax_target(e, g, weights, predecessor, distance, std::plus<double>(), std::less<double>())) {
        heap->update(target(e, g));
      }
    }
    template <class G>
    void discover_vertex(Vertex v, const G&) const {
      touched->push_back(v);
    }
    template <class G>
    void examine_vertex(Vertex u, const G&) const {
      const RouteState at = stateOf(u);
      if (!(*goal)(at)) return;
      const double cost = get(distance, u) + (*extra)(at);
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
  mutable std::vector<Vertex> heap_;
  mutable std::vector<Vertex> sources_;
  mutable std::vector<Vertex> touched_;  // vertices discovered in this search
};

template <class Usable, class Goal, class Extra>
std::optional<Route> RoutePlanner::shortest(std::span<const RouteState> sources, Usable usable, Goal goal,
                                            Extra extra) const {
  sources_.clear();
  for (const RouteState& s : sources) {
    if (!usable(s)) continue;
    const Vertex v = vertexOf(s);
    visits_[v].distance = 0.0;
    visits_[v].predecessor = v;
    sources_.push_back(v);
  }
  if (sources_.empty()) return std::nullopt;
  Visit* visits = visits_.data();
  const boost::filtered_graph<Graph, boost::keep_all, UsableTarget<Usable>> g(graph_, boost::keep_all(),
                                                                             UsableTarget<Usable>{&usable});
  Heap heap(DistanceMap{visits}, PositionMap{visits}, std::less<double>(), HeapStore{&heap_});
  Best best;
  StoppingQueue queue{heap, best, visits};
  const Search<Goal, Extra> search{{}, &heap, &best, &touched_, &goal, &extra, DistanceMap{visits}, PredecessorMap{visits},
                                    get(&Arc::seconds, graph_)};
  boost::breadth_first_visit(g, sources_.begin(), sources_.end(), queue, search, ColourMap{visits});
  return finish(best.vertex);
}

}  // namespace trussmorph::agents
