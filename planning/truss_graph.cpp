#include "planning/truss_graph.hpp"

#include <algorithm>

#include "planning/bfs_distances.hpp"

namespace trussmorph::planning {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

}  // namespace

TrussGraph::TrussGraph(std::span<const Bar> bars) : bars_(bars.begin(), bars.end()) {
  ids_.reserve(bars.size() * 2);
  auto id = [&](const Node& n) {
    const auto [it, inserted] = ids_.try_emplace(n, nodes_.size());
    if (inserted) nodes_.push_back(n);
    return it->second;
  };
  ends_.reserve(bars.size());
  for (const Bar& b : bars) {
    const std::size_t a = id(b.a);
    const std::size_t c = id(b.b);
    ends_.emplace_back(a, c);
  }
  firstArc_.assign(nodes_.size() + 1, 0);
  for (const auto& [a, c] : ends_) {
    ++firstArc_[a + 1];
    ++firstArc_[c + 1];
  }
  for (std::size_t n = 0; n < nodes_.size(); ++n) firstArc_[n + 1] += firstArc_[n];
  arcs_.resize(2 * ends_.size());
  std::vector<std::size_t> next(firstArc_.begin(), firstArc_.end() - 1);
  for (std::size_t i = 0; i < ends_.size(); ++i) {
    const auto [a, c] = ends_[i];
    arcs_[next[a]++] = TrussArc{c, i};
    arcs_[next[c]++] = TrussArc{a, i};
  }
}

std::optional<std::size_t> TrussGraph::nodeId(const Node& node) const {
  const auto it = ids_.find(node);
  if (it == ids_.end()) return std::nullopt;
  return it->second;
}

std::vector<int> TrussGraph::distances(std::span<const std::size_t> from, std::span<const char> mask) const {
  return bfsDistances(present(mask), nodeCount(), from);
}

std::optional<std::vector<std::size_t>> TrussGraph::shortestPath(std::span<const std::size_t> from,
                                                                  std::span<const std::size_t> to,
                                                                  std::span<const char> present) const {
  TrussSearch search(*this);
  search.run(from, present, to);
  if (!search.nearest()) return std::nullopt;
  return search.pathTo(*search.nearest());
}

std::vector<char> TrussGraph::bridges(std::span<const char> present) const {
  const std::size_t n = nodes_.size();
  std::vector<char> isBridge(bars_.size(), 0);
  std::vector<int> order(n, -1);
  std::vector<int> low(n, 0);
  int counter = 0;
  struct Frame {
    std::size_t node;
    std::size_t viaBar;  // bar used to enter the node, or kNone for a root
    std::size_t next;    // next arc to look at
  };
  std::vector<Frame> stack;
  auto isPresent = [&](std::size_t bar) { return present.empty() || present[bar] != 0; };
  for (std::size_t root = 0; root < n; ++root) {
    if (order[root] != -1) continue;
    order[root] = low[root] = counter++;
    stack.push_back({root, kNone, firstArc_[root]});
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < firstArc_[f.node + 1]) {
        const auto [other, bar] = arcs_[f.next++];
        if (!isPresent(bar) || bar == f.viaBar) continue;
        if (order[other] == -1) {
          order[other] = low[other] = counter++;
          stack.push_back({other, bar, firstArc_[other]});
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

TrussSearch::TrussSearch(const TrussGraph& graph)
    : graph_(&graph),
      dist_(graph.nodeCount(), TrussGraph::unreachable),
      parent_(graph.nodeCount(), 0),
      goal_(graph.nodeCount(), 0) {}

void TrussSearch::run(std::span<const std::size_t> from, std::span<const char> present,
                      std::span<const std::size_t> to, int maxHops) {
  for (std::size_t n : queue_) dist_[n] = TrussGraph::unreachable;
  queue_.assign(from.begin(), from.end());
  std::sort(queue_.begin(), queue_.end());
  queue_.erase(std::unique(queue_.begin(), queue_.end()), queue_.end());
  nearest_.reset();
  for (std::size_t t : to) goal_[t] = 1;
  // The nearest goal so far: once one is reached at distance d, the nodes at distance d are all
  // reached when the first node at distance d is taken off the queue.
  int stop = maxHops;
  auto reach = [&](std::size_t n, int d) {
    dist_[n] = d;
    if (goal_[n] && (!nearest_ || d < stop || n < *nearest_)) {
      nearest_ = n;
      stop = d;
    }
  };
  for (std::size_t s : queue_) reach(s, 0);
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const std::size_t u = queue_[head];
    const int d = dist_[u];
    if (d >= stop) break;
    for (const auto& [v, bar] : graph_->arcs(u)) {
      if (dist_[v] != TrussGraph::unreachable || (!present.empty() && present[bar] == 0)) continue;
      parent_[v] = u;
      queue_.push_back(v);
      reach(v, d + 1);
    }
  }
  for (std::size_t t : to) goal_[t] = 0;
}

std::vector<std::size_t> TrussSearch::pathTo(std::size_t node) const {
  std::vector<std::size_t> path{node};
  while (dist_[path.back()] > 0) path.push_back(parent_[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace trussmorph::planning
