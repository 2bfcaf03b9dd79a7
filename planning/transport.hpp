// Exact minimum-cost assignment when costs are hop distances in a truss graph, solved as a
// min-cost flow over the graph itself (primal-dual: bucket Dijkstra potentials, then blocking
// flows on zero-reduced-cost arcs), so no |S|x|T| cost matrix is ever built. The grid part of its
// network is GridGraph's Boost.Graph out-edges; it stays our own because it gives up on a dual bound
// (Boost.Graph's successive_shortest_path_nonnegative_weights, which cannot, is its test oracle).
//   TransportSolver solver(graph.box());                          // buffers, reused across solves
//   Transport t = solver.solve(graph, supplyEnds, demandEnds);    // ends: the cells of each bar
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "planning/grid_graph.hpp"

namespace trussmorph::planning {

enum class TransportStatus {
  optimal,     // cost and pairs are an optimum
  infeasible,  // some needed pair cannot be connected
  abandoned,   // stopped early: every assignment costs more than the budget
};

struct Transport {
  TransportStatus status = TransportStatus::optimal;
  long cost = 0;                                           // when optimal
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (supply index, demand index), sorted
};

class TransportSolver {
 public:
  explicit TransportSolver(const LatticeBox& box);

  // Pairs min(|supplies|, |demands|) supply bars with distinct demand bars at minimum total hop
  // distance between nearest ends. Gives up (abandoned) as soon as a lower bound on that total
  // exceeds `budget`. The ends must be cells of the solver's box that the graph's bars touch.
  Transport solve(const GridGraph& graph, std::span<const std::array<std::size_t, 2>> supplies,
                  std::span<const std::array<std::size_t, 2>> demands,
                  long budget = std::numeric_limits<long>::max());

 private:
  struct Arc {
    std::size_t to = 0;
    int cost = 0;
    bool open = false;  // has residual capacity
  };
  // Arcs are walked with cursors: first(u), then after(u, cursor) until it returns the end. A
  // cell's first cursors are its GridGraph out-edges (cell, step), in out_edges order, the cursor
  // being the step; across() is the edge's target.
  std::size_t across(std::size_t cell, std::uint32_t step) const { return target(GridGraph::Step{cell, step}, *graph_); }
  std::uint32_t first(std::size_t u) const;
  std::uint32_t after(std::size_t u, std::uint32_t cursor) const;
  Arc arc(std::size_t u, std::uint32_t cursor) const;
  static std::uint32_t itemCursor(std::int32_t entry);
  void push(std::size_t u, std::uint32_t cursor);
  long reduced(std::size_t u, const Arc& a) const { return a.cost + potential_[u] - potential_[a.to]; }
  bool shortestPaths();  // Dijkstra from the source, then potentials; false when the sink is unreachable
  void relax(std::size_t v, long distance);
  long remainingBound(long remaining);
  long blockingFlows(long limit);
  void extractPairs(Transport& result);
  void reset();

  const GridGraph* graph_ = nullptr;
  std::span<const std::array<std::size_t, 2>> supplies_;
  std::span<const std::array<std::size_t, 2>> demands_;
  std::size_t cells_ = 0;
  std::size_t source_ = 0;
  std::size_t sink_ = 0;

  std::vector<std::int32_t> barFlow_;                      // net flow along (cell, direction), per bar
  std::vector<std::size_t> touchedBars_;
  std::vector<std::int8_t> supplyEnd_;                     // end carrying the supply's unit, or -1
  std::vector<std::int8_t> demandEnd_;                     // end receiving the demand's unit, or -1
  std::vector<std::int32_t> itemHead_;                     // per cell: first incident item entry, or -1
  std::vector<std::pair<std::size_t, std::int32_t>> items_;  // (item node, next entry) per (item, end)
  std::vector<long> potential_;
  std::vector<std::size_t> potentialTouched_;
  std::vector<char> potentialDirty_;
  std::vector<long> dist_;
  std::vector<std::size_t> distTouched_;
  std::vector<std::vector<std::size_t>> buckets_;
  enum : std::int8_t { kFresh, kOnPath, kFree, kDead };  // per node, within one search
  std::vector<std::int8_t> state_;
  std::vector<std::uint32_t> next_;
  std::vector<std::size_t> stateTouched_;
  std::vector<std::size_t> path_;
  std::vector<long> bestSupplies_;
  std::vector<long> bestDemands_;
};

}  // namespace trussmorph::planning
