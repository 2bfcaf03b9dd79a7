// Which bars of a BarIndex are present, with the fast connectivity queries the executor needs:
// "would the structure stay connected and grounded without these bars, and would these other
// bars and nodes still touch it?"
//   StructureState s(index, plan.source.bars);   s.remove(id);
//   std::string why = s.problemWithout(pendingDetaches, pendingAttaches, storageNodes);  // "" when safe
//   RemovalSeries series(s, order);   series.problemWithout(first k of order, ...)   // the same, fast
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "agents/bar_index.hpp"

namespace trussmorph::agents {

class StructureState {
 public:
  StructureState(const BarIndex& index, const std::vector<planning::Bar>& present);

  bool present(std::size_t bar) const { return present_[bar] != 0; }
  void add(std::size_t bar);
  void remove(std::size_t bar);
  std::size_t count() const { return count_; }
  std::vector<planning::Bar> bars() const;  // sorted
  bool nodeTouched(std::size_t nodeId) const;

  // Empty when the present bars minus `without` are non-empty, connected and grounded, every
  // bar in `touching` shares a node with them and every node in `nodes` is one of theirs;
  // otherwise what fails.
  std::string problemWithout(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                             std::span<const std::size_t> nodes) const;
  // problemWithout({}, {}, {}). When the previous call found nothing and one add() or remove()
  // came since, only that change is looked at: an added bar must meet the structure, and the
  // two ends of a removed one (both still on it) must stay connected, found by two searches
  // grown from them in turn until they meet or one runs out. The full pass runs otherwise and
  // to say what fails.
  std::string problem() const;

 private:
  friend class RemovalSeries;
  std::size_t find(std::size_t node) const;
  bool stillSound() const;
  bool connectedWithout(std::size_t from, std::size_t to) const;

  const BarIndex& index_;
  std::vector<char> present_;
  std::vector<std::size_t> degree_;  // present bars at each node
  std::size_t count_ = 0;
  std::size_t grounded_ = 0;          // present bars touching the ground
  std::size_t changes_ = 0;           // add() and remove() calls that changed something
  std::size_t lastChange_ = 0;        // the bar they last changed
  bool lastAdded_ = false;
  mutable std::optional<std::size_t> soundAt_;  // changes_ when problem() last found nothing
  // scratch for connectedWithout: per node the search that reached it, marked by round
  mutable std::vector<std::size_t> reachedBy_;
  mutable std::size_t round_ = 0;
  mutable std::vector<std::size_t> frontier_[2];
  // scratch for problemWithout
  mutable std::vector<std::size_t> parent_;
  mutable std::vector<std::size_t> remainingDegree_;
  mutable std::vector<char> removed_;
};

// StructureState::problemWithout for `without` lists that are prefixes of one removal order, as
// one dispatch attempt asks it for move after move. The first question runs one union-find pass
// over the bars left without the whole order and adds the order's bars back from its end, which
// gives the connectivity of every prefix; each question then costs O(its lists) and, when the
// bars left fall apart, the full pass that names the bar cut off. A `without` that is not a
// prefix of the order gets the full pass. The structure must not change meanwhile.
class RemovalSeries {
 public:
  RemovalSeries(const StructureState& structure, std::vector<std::size_t> order);

  // Exactly structure.problemWithout(without, touching, nodes).
  std::string problemWithout(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                             std::span<const std::size_t> nodes);

 private:
  void prepare();
  void moveCursor(std::size_t count);

  const StructureState& structure_;
  std::vector<std::size_t> order_;
  bool prepared_ = false;
  std::vector<char> first_;            // order_[k] is present and not earlier in the order
  // per prefix length: the bars left form at most one component; how many are left, on the ground
  std::vector<char> connected_;
  std::vector<std::size_t> remaining_;
  std::vector<std::size_t> grounded_;
  std::vector<std::size_t> cut_;       // per node: bars of order_[0, cursor_) removed there
  std::size_t cursor_ = 0;
};

}  // namespace trussmorph::agents
