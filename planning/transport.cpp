#include "planning/transport.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

namespace trussmorph::planning {

namespace {

// A residual network: arc i and arc i^1 are each other's reverse.
class FlowNetwork {
 public:
  explicit FlowNetwork(std::size_t nodes) : out_(nodes) {}

  void addArc(std::size_t from, std::size_t to, long capacity, long cost) {
    out_[from].push_back(arcs_.size());
    arcs_.push_back({to, capacity, cost, capacity});
    out_[to].push_back(arcs_.size());
    arcs_.push_back({from, 0, -cost, 0});
  }

  // Sends up to `limit` units from s to t at minimum cost; returns (units sent, total cost).
  std::pair<long, long> minCostFlow(std::size_t s, std::size_t t, long limit) {
    const long inf = std::numeric_limits<long>::max() / 4;
    std::vector<long> potential(out_.size(), 0);
    long sent = 0;
    long cost = 0;
    while (sent < limit) {
      std::vector<long> dist(out_.size(), inf);
      using Item = std::pair<long, std::size_t>;
      std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
      dist[s] = 0;
      queue.push({0, s});
      while (!queue.empty()) {
        const auto [d, u] = queue.top();
        queue.pop();
        if (d != dist[u]) continue;
        for (std::size_t a : out_[u]) {
          const Arc& arc = arcs_[a];
          if (arc.residual == 0) continue;
          const long nd = d + arc.cost + potential[u] - potential[arc.to];
          if (nd < dist[arc.to]) {
            dist[arc.to] = nd;
            queue.push({nd, arc.to});
          }
        }
      }
      if (dist[t] >= inf) break;
      for (std::size_t v = 0; v < out_.size(); ++v) potential[v] += std::min(dist[v], dist[t]);
      const long pushed = blockingFlows(s, t, potential, limit - sent);
      sent += pushed;
      cost += pushed * (potential[t] - potential[s]);
    }
    return {sent, cost};
  }

  long flowOn(std::size_t arc) const { return arcs_[arc].capacity - arcs_[arc].residual; }
  std::size_t arcCount() const { return arcs_.size(); }
  std::size_t head(std::size_t arc) const { return arcs_[arc].to; }
  std::span<const std::size_t> arcsFrom(std::size_t node) const { return out_[node]; }
  void take(std::size_t arc, long units) { arcs_[arc].residual += units, arcs_[arc ^ 1].residual -= units; }

 private:
  struct Arc {
    std::size_t to;
    long residual;
    long cost;
    long capacity;
  };

  bool admissible(const Arc& arc, std::size_t from, const std::vector<long>& potential) const {
    return arc.residual > 0 && arc.cost + potential[from] - potential[arc.to] == 0;
  }

  // Dinic's algorithm restricted to arcs of zero reduced cost: all shortest paths at once.
  long blockingFlows(std::size_t s, std::size_t t, const std::vector<long>& potential, long limit) {
    long total = 0;
    std::vector<int> level(out_.size());
    std::vector<std::size_t> next(out_.size());
    while (total < limit) {
      std::fill(level.begin(), level.end(), -1);
      std::queue<std::size_t> queue;
      level[s] = 0;
      queue.push(s);
      while (!queue.empty()) {
        const std::size_t u = queue.front();
        queue.pop();
        for (std::size_t a : out_[u]) {
          if (level[arcs_[a].to] < 0 && admissible(arcs_[a], u, potential)) {
            level[arcs_[a].to] = level[u] + 1;
            queue.push(arcs_[a].to);
          }
        }
      }
      if (level[t] < 0) break;
      std::fill(next.begin(), next.end(), 0);
      while (total < limit) {
        const long pushed = augment(s, t, limit - total, level, next, potential);
        if (pushed == 0) break;
        total += pushed;
      }
    }
    return total;
  }

  // One augmenting path in the level graph, found iteratively (paths can be long).
  long augment(std::size_t s, std::size_t t, long limit, const std::vector<int>& level, std::vector<std::size_t>& next,
               const std::vector<long>& potential) {
    std::vector<std::size_t> path;  // arcs
    std::size_t u = s;
    while (true) {
      if (u == t) {
        long pushed = limit;
        for (std::size_t a : path) pushed = std::min(pushed, arcs_[a].residual);
        for (std::size_t a : path) take(a, -pushed);
        return pushed;
      }
      bool advanced = false;
      for (; next[u] < out_[u].size(); ++next[u]) {
        const std::size_t a = out_[u][next[u]];
        if (level[arcs_[a].to] == level[u] + 1 && admissible(arcs_[a], u, potential)) {
          path.push_back(a);
          u = arcs_[a].to;
          advanced = true;
          break;
        }
      }
      if (advanced) continue;
      if (path.empty()) return 0;
      const std::size_t back = path.back();
      path.pop_back();
      u = arcs_[back ^ 1].to;
      ++next[u];
    }
  }

  std::vector<Arc> arcs_;
  std::vector<std::vector<std::size_t>> out_;
};

}  // namespace

Transport transport(const TrussGraph& graph, std::span<const std::array<std::size_t, 2>> supplies,
                    std::span<const std::array<std::size_t, 2>> demands) {
  Transport result;
  const long need = static_cast<long>(std::min(supplies.size(), demands.size()));
  if (need == 0) return result;
  const std::size_t v = graph.nodeCount();
  const std::size_t firstSupply = v;
  const std::size_t firstDemand = v + supplies.size();
  const std::size_t source = firstDemand + demands.size();
  const std::size_t sink = source + 1;
  FlowNetwork net(sink + 1);
  std::vector<std::size_t> supplyArc(supplies.size());
  for (std::size_t i = 0; i < supplies.size(); ++i) {
    supplyArc[i] = net.arcCount();
    net.addArc(source, firstSupply + i, 1, 0);
    net.addArc(firstSupply + i, supplies[i][0], 1, 0);
    net.addArc(firstSupply + i, supplies[i][1], 1, 0);
  }
  const std::size_t firstGraphArc = net.arcCount();
  for (std::size_t b = 0; b < graph.barCount(); ++b) {
    const auto [p, q] = graph.ends(b);
    net.addArc(p, q, need, 1);
    net.addArc(q, p, need, 1);
  }
  const std::size_t endGraphArcs = net.arcCount();
  for (std::size_t j = 0; j < demands.size(); ++j) {
    net.addArc(demands[j][0], firstDemand + j, 1, 0);
    net.addArc(demands[j][1], firstDemand + j, 1, 0);
    net.addArc(firstDemand + j, sink, 1, 0);
  }
  const auto [sent, cost] = net.minCostFlow(source, sink, need);
  if (sent < need) {
    result.feasible = false;
    return result;
  }
  result.cost = cost;
  // Cancel opposite flows on each bar, then walk every supply's unit of flow to its demand.
  for (std::size_t a = firstGraphArc; a < endGraphArcs; a += 4) {
    const long both = std::min(net.flowOn(a), net.flowOn(a + 2));
    if (both > 0) net.take(a, both), net.take(a + 2, both);
  }
  for (std::size_t i = 0; i < supplies.size(); ++i) {
    if (net.flowOn(supplyArc[i]) == 0) continue;
    std::size_t u = firstSupply + i;
    while (u < firstDemand) {
      const auto arcs = net.arcsFrom(u);
      const auto used = std::find_if(arcs.begin(), arcs.end(), [&](std::size_t a) { return net.flowOn(a) > 0; });
      if (used == arcs.end()) throw std::logic_error("transport: flow is not conserved");
      net.take(*used, 1);
      u = net.head(*used);
    }
    result.pairs.emplace_back(i, u - firstDemand);
  }
  std::sort(result.pairs.begin(), result.pairs.end());
  return result;
}

}  // namespace trussmorph::planning
