// The paper's step engine over an OrderState: Algorithm 2 of Yun et al. (lines 7-32) over the
// path set P. The paper order runs it alone; the default order runs it first and re-plans the
// paths after each greedy step it falls back on.
//   PaperSteps paper(state);
//   while (!state.finished()) if (auto why = paper.advanceOne()) return *why;
#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "planning/order_state.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

class PaperSteps {
 public:
  // P: for every element not done, a shortest path in G1 u G2 from its place to its target.
  explicit PaperSteps(OrderState& state);

  // One pass of the outer loop (lines 7-32): nullopt when an element moved, else why none can.
  // The candidates of line 7 are kept incrementally: an element's standing as a candidate is
  // looked at again only when a bar of its path or at its target's ends came or went, or its
  // place, target or path changed (OrderState's logs); whether it may leave its bar (and, with a
  // structural rule, whether its arrival stands) is asked when its turn comes.
  std::optional<std::string> advanceOne();
  // P again, from every element's current place to its current target.
  void replan();
  // P again for the elements whose paths others' moves made stale: a new place or target, or a
  // bar of the path that is gone and is not an open target (only elements touched since the last
  // call are looked at).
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
  using Key = std::tuple<int, int, std::size_t>;
  bool mayAdvance(std::size_t e) const;
  std::string unready(std::size_t e) const;
  Key pickKey(std::size_t e) const;
  std::string describe(std::size_t e) const;
  void touch(std::size_t e);
  void sync();
  void refresh(std::size_t e);
  std::optional<std::string> select(std::size_t i);
  void exchangeAndSplice(std::size_t i, std::size_t j);
  void moveAlong(std::size_t i);
  std::optional<std::string> advancePredecessor(std::size_t j);

  OrderState& state_;
  TrussSearch unionSearch_;
  std::vector<std::vector<std::size_t>> path_;   // per element: its remaining path, node ids
  std::vector<std::vector<std::size_t>> users_;  // per bar: the elements whose paths run over it
  std::vector<std::size_t> pathTarget_;          // per element: the target its path leads to
  std::vector<std::vector<std::size_t>> nodeTargets_;  // per node: the target bars ending there
  std::set<Key> ready_;                          // elements whose path and target allow a move, by pickKey
  std::vector<std::optional<Key>> key_;          // per element: its key in ready_
  std::vector<char> touched_;                    // per element: in touchedList_
  std::vector<std::size_t> touchedList_;         // elements to refresh at the next sync
  std::vector<char> staleMark_;                  // per element: in staleList_
  std::vector<std::size_t> staleList_;           // elements refreshed since the last replanStale
  std::size_t barsSeen_ = 0;                     // read so far of OrderState's logs
  std::size_t elementsSeen_ = 0;
  std::size_t exchanges_ = 0;
};

}  // namespace trussmorph::planning
