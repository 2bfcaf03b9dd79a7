// The paper's step engine over an OrderState: Algorithm 2 of Yun et al. (lines 7-32) over the
// path set P. The paper order runs it alone; the default order runs it first and re-plans the
// paths after each greedy step it falls back on.
//   PaperSteps paper(state);
//   while (!state.finished()) if (auto why = paper.advanceOne(state.bridges())) return *why;
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "planning/order_state.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

class PaperSteps {
 public:
  enum class Queue { allowed, never };
  // P: for every element not done, a shortest path in G1 u G2 from its place to its target. With
  // Queue::never a deepest predecessor that cannot reach its target is not stored on its way:
  // advanceOne says why nothing moved instead.
  explicit PaperSteps(OrderState& state, Queue queue = Queue::allowed);

  // One pass of the outer loop (lines 7-32): nullopt when an element moved, else why none can.
  std::optional<std::string> advanceOne(const std::vector<char>& bridge);
  // P again, from every element's current place to its current target.
  void replan();
  // P again for the elements whose paths others' moves made stale: a new place or target, or a
  // bar of the path that is gone and is not an open target.
  void replanStale();
  std::size_t exchanges() const { return exchanges_; }

 private:
  const TrussGraph& graph() const { return state_.graph(); }
  std::size_t barBetween(std::size_t u, std::size_t v) const;
  void setPath(std::size_t e, std::vector<std::size_t> nodes);
  void planPath(std::size_t e);
  bool stale(std::size_t e) const;
  void clearPath(std::size_t e);
  std::vector<std::size_t> pathsThrough(std::size_t e) const;
  bool pathPresent(std::size_t e) const;
  std::string unready(std::size_t e, const std::vector<char>& bridge) const;
  std::tuple<int, int, std::size_t> pickKey(std::size_t e) const;
  std::string describe(std::size_t e) const;
  std::optional<std::string> select(std::size_t i, const std::vector<char>& bridge);
  void exchangeAndSplice(std::size_t i, std::size_t j);
  void moveAlong(std::size_t i);
  std::optional<std::string> advancePredecessor(std::size_t j, const std::vector<char>& bridge);

  OrderState& state_;
  Queue queue_;
  TrussSearch unionSearch_;
  std::vector<std::vector<std::size_t>> path_;   // per element: its remaining path, node ids
  std::vector<std::vector<std::size_t>> users_;  // per bar: the elements whose paths run over it
  std::vector<std::size_t> pathTarget_;          // per element: the target its path leads to
  std::size_t exchanges_ = 0;
};

}  // namespace trussmorph::planning
