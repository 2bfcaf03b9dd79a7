#include "agents/structure_state.hpp"

#include <numeric>

namespace trussmorph::agents {

StructureState::StructureState(const BarIndex& index, const std::vector<planning::Bar>& present)
    : index_(index), present_(index.size(), 0), degree_(index.nodeCount(), 0) {
  for (const planning::Bar& b : present) add(index.id(b));
  parent_.resize(index.nodeCount());
  removed_.assign(index.size(), 0);
}

void StructureState::add(std::size_t bar) {
  if (present_[bar]) return;
  present_[bar] = 1;
  ++count_;
  ++degree_[index_.endNode(bar, 0)];
  ++degree_[index_.endNode(bar, 1)];
}

void StructureState::remove(std::size_t bar) {
  if (!present_[bar]) return;
  present_[bar] = 0;
  --count_;
  --degree_[index_.endNode(bar, 0)];
  --degree_[index_.endNode(bar, 1)];
}

std::vector<planning::Bar> StructureState::bars() const {
  std::vector<planning::Bar> out;
  out.reserve(count_);
  for (std::size_t id = 0; id < present_.size(); ++id) {
    if (present_[id]) out.push_back(index_.bar(id));
  }
  return out;
}

bool StructureState::nodeTouched(std::size_t nodeId) const { return degree_[nodeId] > 0; }

std::size_t StructureState::find(std::size_t node) const {
  while (parent_[node] != node) {
    parent_[node] = parent_[parent_[node]];
    node = parent_[node];
  }
  return node;
}

std::string StructureState::problemWithout(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                                           std::span<const std::size_t> nodes) const {
  remainingDegree_ = degree_;
  for (std::size_t bar : without) {
    if (!present_[bar] || removed_[bar]) continue;
    removed_[bar] = 1;
    --remainingDegree_[index_.endNode(bar, 0)];
    --remainingDegree_[index_.endNode(bar, 1)];
  }
  std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  std::size_t remaining = 0;
  bool grounded = false;
  for (std::size_t id = 0; id < present_.size(); ++id) {
    if (!present_[id] || removed_[id]) continue;
    ++remaining;
    grounded = grounded || planning::touchesGround(index_.bar(id));
    parent_[find(index_.endNode(id, 0))] = find(index_.endNode(id, 1));
  }
  std::string why;
  std::size_t root = parent_.size();
  for (std::size_t id = 0; id < present_.size() && why.empty(); ++id) {
    if (!present_[id] || removed_[id]) continue;
    const std::size_t r = find(index_.endNode(id, 0));
    if (root == parent_.size()) root = r;
    if (r != root) why = "the structure would fall apart (bar " + planning::toString(index_.bar(id)) + " cut off)";
  }
  for (std::size_t bar : without) removed_[bar] = 0;
  if (!why.empty()) return why;
  if (remaining == 0) return "no bar would remain";
  if (!grounded) return "the structure would leave the ground";
  auto onRemaining = [&](std::size_t node) { return remainingDegree_[node] > 0; };
  for (std::size_t bar : touching) {
    if (!onRemaining(index_.endNode(bar, 0)) && !onRemaining(index_.endNode(bar, 1))) {
      return "bar " + planning::toString(index_.bar(bar)) + " would not touch the remaining structure";
    }
  }
  for (std::size_t node : nodes) {
    if (!onRemaining(node)) return "node " + planning::toString(index_.node(node)) + " would not be on the structure";
  }
  return {};
}

}  // namespace trussmorph::agents
