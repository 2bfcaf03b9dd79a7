#include "agents/move_dependencies.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <utility>

#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/topological_sort.hpp>
#include <boost/range/iterator_range.hpp>

#include "agents/structure_asks.hpp"

namespace trussmorph::agents {

namespace {

using Edge = std::pair<std::size_t, std::size_t>;

// The element and bar edges: every pair of moves, earlier first, for which dependency() holds.
// Only pairs that share an element, or a bar location one of them removes or fills, can depend
// on each other, so those are the pairs asked about.
void orderEdges(std::span<const Task> tasks, std::size_t barCount, std::vector<Edge>& edges,
                std::vector<DependencyEdge>& kinds) {
  std::vector<std::vector<std::size_t>> touching(barCount);
  std::vector<std::vector<std::size_t>> changing(barCount);
  std::vector<std::vector<std::size_t>> byElement;
  for (const Task& t : tasks) {
    std::vector<std::size_t> bars = t.pathBars;
    for (const std::optional<std::size_t>& changed : {t.fromBar, t.toBar}) {
      if (!changed) continue;
      bars.push_back(*changed);
      changing[*changed].push_back(t.move);
    }
    std::sort(bars.begin(), bars.end());
    bars.erase(std::unique(bars.begin(), bars.end()), bars.end());
    for (std::size_t bar : bars) touching[bar].push_back(t.move);
    if (byElement.size() <= t.element) byElement.resize(t.element + 1);
    byElement[t.element].push_back(t.move);
  }
  std::vector<Edge> candidates;
  auto pair = [&](std::size_t x, std::size_t y) {
    if (x != y) candidates.emplace_back(std::min(x, y), std::max(x, y));
  };
  for (std::size_t bar = 0; bar < barCount; ++bar) {
    for (std::size_t c : changing[bar]) {
      for (std::size_t t : touching[bar]) pair(c, t);
    }
  }
  for (const std::vector<std::size_t>& moves : byElement) {
    for (std::size_t i = 0; i < moves.size(); ++i) {
      for (std::size_t j = i + 1; j < moves.size(); ++j) pair(moves[i], moves[j]);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (const auto& [first, second] : candidates) {
    if (const auto dep = dependency(tasks[first], tasks[second])) {
      edges.emplace_back(first, second);
      kinds.push_back(DependencyEdge{dep->sameElement ? DependencyEdge::Kind::element : DependencyEdge::Kind::bar});
    }
  }
}

// The epochs: from the plan's state S at an epoch's start, the longest run of moves for which
// Z = S minus every detach of the run is sound (LiveStructure's rules) and every bar the run
// detaches or attaches, every node it stores at and the only node of each of its paths without
// hops touches Z. A single move is always an epoch.
std::vector<std::size_t> epochs(std::span<const Task> tasks, planning::LiveStructure live) {
  std::vector<std::size_t> starts;
  std::size_t s = 0;
  while (s < tasks.size()) {
    planning::RemovalSeries series(live);
    std::size_t e = s;
    while (e < tasks.size()) {
      const Task& t = tasks[e];
      const StructureAsks asks(t, false, t.path.size() == 1 ? live.findNode(t.path.front()) : std::nullopt);
      if (e > s && series.without(asks.detaches(), asks.touching(), asks.nodes())) break;
      series.keep(asks.detaches(), asks.touching(), asks.nodes());
      ++e;
    }
    for (std::size_t m = s; m < e; ++m) {
      const Task& t = tasks[m];
      if (t.fromBar) live.remove(*t.fromBar);
      if (t.fromNode) live.unstore(*t.fromNode, t.type);
      if (t.toBar) live.add(*t.toBar);
      if (t.toNode) live.store(*t.toNode, t.type);
    }
    starts.push_back(s);
    s = e;
  }
  return starts;
}

// The edges a critical path follows (a filtered_graph predicate).
struct Followed {
  const DependencyGraph* graph = nullptr;
  EdgeKinds kinds = EdgeKinds::all;
  bool operator()(const boost::graph_traits<DependencyGraph>::edge_descriptor& e) const {
    return kinds == EdgeKinds::all || (*graph)[e].kind != DependencyEdge::Kind::structural;
  }
};

// The graph of the order edges plus, when there is more than one epoch, the joins between them.
MoveDependencies build(std::span<const Task> tasks, std::size_t barCount, std::vector<std::size_t> epochStart) {
  MoveDependencies deps;
  deps.moves = tasks.size();
  deps.epochStart = std::move(epochStart);
  std::vector<Edge> edges;
  std::vector<DependencyEdge> kinds;
  orderEdges(tasks, barCount, edges, kinds);
  const std::size_t epochCount = deps.epochStart.size();
  for (std::size_t k = 0; k + 1 < epochCount; ++k) {
    const std::size_t join = tasks.size() + k;
    const std::size_t end = deps.epochStart[k + 1];
    const std::size_t next = k + 2 < epochCount ? deps.epochStart[k + 2] : tasks.size();
    for (std::size_t m = deps.epochStart[k]; m < end; ++m) edges.emplace_back(m, join);
    for (std::size_t m = end; m < next; ++m) edges.emplace_back(join, m);
    kinds.resize(edges.size(), DependencyEdge{DependencyEdge::Kind::structural});
  }
  const std::size_t vertices = tasks.size() + (epochCount > 0 ? epochCount - 1 : 0);
  deps.graph = DependencyGraph(boost::edges_are_unsorted_multi_pass, edges.begin(), edges.end(), kinds.begin(),
                               vertices);
  return deps;
}

}  // namespace

MoveDependencies moveDependencies(std::span<const Task> tasks, const planning::LiveStructure& source) {
  return build(tasks, source.barCount(), epochs(tasks, source));
}

MoveDependencies orderDependencies(std::span<const Task> tasks, std::size_t barCount) {
  return build(tasks, barCount, {0});
}

CriticalPath criticalPath(const MoveDependencies& deps, std::span<const double> seconds, EdgeKinds kinds) {
  const DependencyGraph& g = deps.graph;
  const boost::filtered_graph<DependencyGraph, Followed> graph(g, Followed{&g, kinds});
  const std::size_t n = boost::num_vertices(g);
  std::vector<std::size_t> reversed;
  reversed.reserve(n);
  boost::topological_sort(graph, std::back_inserter(reversed));
  const auto duration = [&](std::size_t v) { return v < deps.moves ? seconds[v] : 0.0; };
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<double> begin(n, 0.0);  // earliest start: the longest chain before the vertex
  std::vector<std::size_t> before(n, kNone);
  std::size_t last = kNone;
  double longest = 0;
  for (auto v = reversed.rbegin(); v != reversed.rend(); ++v) {
    const double end = begin[*v] + duration(*v);
    if (last == kNone || end > longest) {
      longest = end;
      last = *v;
    }
    for (const auto e : boost::make_iterator_range(boost::out_edges(*v, graph))) {
      const std::size_t w = boost::target(e, graph);
      if (end > begin[w]) {
        begin[w] = end;
        before[w] = *v;
      }
    }
  }
  CriticalPath path;
  path.seconds = longest;
  for (std::size_t v = last; v != kNone; v = before[v]) {
    if (v < deps.moves) path.moves.push_back(v);
  }
  std::reverse(path.moves.begin(), path.moves.end());
  return path;
}

MinimumPhases minimumPhases(const Task& t, const BarIndex& index, const HingeTiming& timing) {
  MinimumPhases p;
  p.take = t.fromBar ? timing.grip_s + timing.detach_s : timing.retrieve_s;
  p.seconds = p.take;
  for (std::size_t i = 0; i < t.pathBars.size(); ++i) {
    const double translate = timing.translateSeconds(index.bar(t.pathBars[i]));
    if (i == 0) p.firstTranslate = translate;
    p.lastTranslate = translate;
    p.seconds += translate;
    if (i + 1 < t.pathBars.size() && t.pathBars[i + 1] != t.pathBars[i]) p.seconds += timing.grip_s + timing.release_s;
  }
  p.put = t.toBar ? timing.attach_s : timing.store_s;
  p.seconds += p.put;
  return p;
}

std::vector<double> minimumSeconds(std::span<const Task> tasks, const BarIndex& index, const HingeTiming& timing) {
  std::vector<double> out;
  out.reserve(tasks.size());
  for (const Task& t : tasks) out.push_back(minimumPhases(t, index, timing).seconds);
  return out;
}

}  // namespace trussmorph::agents
