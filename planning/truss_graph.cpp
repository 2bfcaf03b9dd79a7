#include "planning/truss_graph.hpp"

#include <algorithm>
#include <unordered_map>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/visitors.hpp>
#include <boost/pending/queue.hpp>

namespace trussmorph::planning {

namespace {

using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                    boost::property<boost::edge_index_t, std::size_t>>;
using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
using Edge = boost::graph_traits<Graph>::edge_descriptor;

// Keeps the edges whose bar is present; an empty mask keeps all.
struct PresentEdges {
  const Graph* graph = nullptr;
  std::span<const char> present;
  bool operator()(const Edge& e) const {
    return present.empty() || present[boost::get(boost::edge_index, *graph, e)] != 0;
  }
};

}  // namespace

struct TrussGraph::Impl {
  std::vector<Bar> bars;
  std::vector<Node> nodes;
  std::unordered_map<Node, std::size_t, NodeHash> ids;
  std::vector<std::pair<std::size_t, std::size_t>> ends;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> incident;
  Graph graph;

  // Multi-source BFS over present bars; fills hop distances and, if asked, BFS-tree parents.
  void bfs(std::span<const std::size_t> from, std::span<const char> present, std::vector<int>& dist,
           std::vector<Vertex>* parent) const {
    dist.assign(nodes.size(), unreachable);
    if (from.empty()) return;
    const PresentEdges filter{&graph, present};
    const boost::filtered_graph<Graph, PresentEdges> view(graph, filter);
    std::vector<boost::default_color_type> colour(nodes.size(), boost::white_color);
    auto colourMap = boost::make_iterator_property_map(colour.begin(), boost::get(boost::vertex_index, graph));
    std::vector<Vertex> sources(from.begin(), from.end());
    std::sort(sources.begin(), sources.end());
    sources.erase(std::unique(sources.begin(), sources.end()), sources.end());
    for (Vertex s : sources) dist[s] = 0;
    auto distMap = boost::make_iterator_property_map(dist.begin(), boost::get(boost::vertex_index, graph));
    boost::queue<Vertex> queue;
    if (parent) {
      parent->assign(nodes.size(), boost::graph_traits<Graph>::null_vertex());
      auto parentMap = boost::make_iterator_property_map(parent->begin(), boost::get(boost::vertex_index, graph));
      boost::breadth_first_search(
          view, sources.begin(), sources.end(), queue,
          boost::make_bfs_visitor(std::make_pair(boost::record_distances(distMap, boost::on_tree_edge()),
                                                 boost::record_predecessors(parentMap, boost::on_tree_edge()))),
          colourMap);
    } else {
      boost::breadth_first_search(
          view, sources.begin(), sources.end(), queue,
          boost::make_bfs_visitor(boost::record_distances(distMap, boost::on_tree_edge())), colourMap);
    }
  }
};

TrussGraph::TrussGraph(std::span<const Bar> bars) : impl_(std::make_unique<Impl>()) {
  Impl& g = *impl_;
  g.bars.assign(bars.begin(), bars.end());
  g.ids.reserve(bars.size() * 2);
  auto id = [&](const Node& n) {
    const auto [it, inserted] = g.ids.try_emplace(n, g.nodes.size());
    if (inserted) g.nodes.push_back(n);
    return it->second;
  };
  g.ends.reserve(bars.size());
  for (const Bar& b : bars) {
    const std::size_t a = id(b.a);
    const std::size_t c = id(b.b);
    g.ends.emplace_back(a, c);
  }
  g.graph = Graph(g.nodes.size());
  g.incident.resize(g.nodes.size());
  for (std::size_t i = 0; i < g.ends.size(); ++i) {
    const auto [a, c] = g.ends[i];
    boost::add_edge(a, c, i, g.graph);
    g.incident[a].emplace_back(c, i);
    g.incident[c].emplace_back(a, i);
  }
}

TrussGraph::~TrussGraph() = default;
TrussGraph::TrussGraph(TrussGraph&&) noexcept = default;
TrussGraph& TrussGraph::operator=(TrussGraph&&) noexcept = default;

std::size_t TrussGraph::nodeCount() const { return impl_->nodes.size(); }
std::size_t TrussGraph::barCount() const { return impl_->bars.size(); }

std::optional<std::size_t> TrussGraph::nodeId(const Node& node) const {
  const auto it = impl_->ids.find(node);
  if (it == impl_->ids.end()) return std::nullopt;
  return it->second;
}

const Node& TrussGraph::node(std::size_t id) const { return impl_->nodes[id]; }
const Bar& TrussGraph::bar(std::size_t id) const { return impl_->bars[id]; }
std::pair<std::size_t, std::size_t> TrussGraph::ends(std::size_t bar) const { return impl_->ends[bar]; }

std::span<const std::pair<std::size_t, std::size_t>> TrussGraph::incident(std::size_t node) const {
  return impl_->incident[node];
}

std::vector<int> TrussGraph::distances(std::span<const std::size_t> from, std::span<const char> present) const {
  std::vector<int> dist;
  impl_->bfs(from, present, dist, nullptr);
  return dist;
}

std::optional<std::vector<std::size_t>> TrussGraph::shortestPath(std::span<const std::size_t> from,
                                                                  std::span<const std::size_t> to,
                                                                  std::span<const char> present) const {
  std::vector<int> dist;
  std::vector<Vertex> parent;
  impl_->bfs(from, present, dist, &parent);
  std::optional<std::size_t> best;
  for (std::size_t t : to) {
    if (dist[t] == unreachable) continue;
    if (!best || dist[t] < dist[*best] || (dist[t] == dist[*best] && t < *best)) best = t;
  }
  if (!best) return std::nullopt;
  std::vector<std::size_t> path{*best};
  while (dist[path.back()] > 0) path.push_back(parent[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

std::vector<char> TrussGraph::bridges(std::span<const char> present) const {
  const Impl& g = *impl_;
  const std::size_t n = g.nodes.size();
  std::vector<char> isBridge(g.bars.size(), 0);
  std::vector<int> order(n, -1);
  std::vector<int> low(n, 0);
  int counter = 0;
  struct Frame {
    std::size_t node;
    std::size_t viaBar;  // bar used to enter the node, or barCount() for a root
    std::size_t next;    // next incident entry to look at
  };
  std::vector<Frame> stack;
  auto isPresent = [&](std::size_t bar) { return present.empty() || present[bar] != 0; };
  for (std::size_t root = 0; root < n; ++root) {
    if (order[root] != -1) continue;
    order[root] = low[root] = counter++;
    stack.push_back({root, g.bars.size(), 0});
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < g.incident[f.node].size()) {
        const auto [other, bar] = g.incident[f.node][f.next++];
        if (!isPresent(bar) || bar == f.viaBar) continue;
        if (order[other] == -1) {
          order[other] = low[other] = counter++;
          stack.push_back({other, bar, 0});
        } else {
          low[f.node] = std::min(low[f.node], order[other]);
        }
        continue;
      }
      const Frame done = f;
      stack.pop_back();
      if (!stack.empty()) {
        Frame& parent = stack.back();
        low[parent.node] = std::min(low[parent.node], low[done.node]);
        if (low[done.node] > order[parent.node]) isBridge[done.viaBar] = 1;
      }
    }
  }
  return isBridge;
}

}  // namespace trussmorph::planning
