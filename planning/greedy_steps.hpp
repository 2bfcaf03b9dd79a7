// The greedy step engine over an OrderState: a direct move without excess over the matching,
// else the cheapest exchange of targets, else a temporary store. The greedy order runs it alone;
// the default order falls back on it where the paper's steps are stuck.
//   GreedySteps greedy(state);
//   while (!state.finished() && greedy.step(state.bridges())) {}
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <tuple>
#include <vector>

#include "planning/order_state.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

class GreedySteps {
 public:
  explicit GreedySteps(OrderState& state);

  // One move (or an exchange and a move); false when none of the three kinds of step is possible.
  bool step(const std::vector<char>& bridge);
  std::size_t exchanges() const { return exchanges_; }

 private:
  struct OwnDistance {
    std::size_t place = OrderState::none;
    bool stored = false;
    std::size_t target = OrderState::none;
    int hops = TrussGraph::unreachable;
  };

  const TrussGraph& graph() const { return state_.graph(); }
  std::size_t narrow() const;
  int unionDistance(std::size_t e, std::size_t bar);
  const std::vector<int>& targetDistances(std::size_t bar);
  std::optional<std::vector<std::size_t>> pathTo(std::size_t e, std::span<const std::size_t> to,
                                                 int maxHops = TrussSearch::unlimited);
  std::tuple<int, int, std::size_t> fromPreference(std::size_t e) const;
  std::tuple<int, std::tuple<int, int, std::size_t>> preference(std::size_t e, std::size_t toBar) const;
  bool moveDirect(const std::vector<char>& bridge);
  std::vector<std::size_t> movable(const std::vector<char>& bridge) const;
  bool exchange(const std::vector<char>& bridge);
  bool buffer(const std::vector<char>& bridge);
  bool unblocks(std::size_t e);

  OrderState& state_;
  TrussSearch search_;       // through present bars
  TrussSearch unionSearch_;  // through all bars
  std::vector<OwnDistance> ownDistance_;           // per element, see unionDistance
  std::vector<std::vector<int>> targetDistances_;  // per bar, empty until asked for
  std::size_t exchanges_ = 0;
};

}  // namespace trussmorph::planning
