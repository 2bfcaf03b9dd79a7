// Which bars of a BarIndex are present, with the fast connectivity queries the executor needs:
// "would the structure stay connected and grounded without these bars, and would these other
// bars and nodes still touch it?"
//   StructureState s(index, plan.source.bars);   s.remove(id);
//   std::string why = s.problemWithout(pendingDetaches, pendingAttaches, storageNodes);  // "" when safe
#pragma once

#include <cstddef>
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
  std::string problem() const { return problemWithout({}, {}, {}); }

 private:
  std::size_t find(std::size_t node) const;

  const BarIndex& index_;
  std::vector<char> present_;
  std::vector<std::size_t> degree_;  // present bars at each node
  std::size_t count_ = 0;
  // scratch for problemWithout
  mutable std::vector<std::size_t> parent_;
  mutable std::vector<std::size_t> remainingDegree_;
  mutable std::vector<char> removed_;
};

}  // namespace trussmorph::agents
