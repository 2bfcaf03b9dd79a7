#include "agents/structure_state.hpp"

#include <algorithm>
#include <numeric>

namespace trussmorph::agents {

namespace {

std::string problemWithCounts(std::size_t remaining, bool grounded) {
  if (remaining == 0) return "no bar would remain";
  if (!grounded) return "the structure would leave the ground";
  return {};
}

// The first bar in `touching` none of whose ends is on the remaining structure, or node in
// `nodes` that is not on it.
template <class OnRemaining>
std::string problemTouching(const BarIndex& index, std::span<const std::size_t> touching,
                            std::span<const std::size_t> nodes, OnRemaining onRemaining) {
  for (std::size_t bar : touching) {
    if (!onRemaining(index.endNode(bar, 0)) && !onRemaining(index.endNode(bar, 1))) {
      return "bar " + planning::toString(index.bar(bar)) + " would not touch the remaining structure";
    }
  }
  for (std::size_t node : nodes) {
    if (!onRemaining(node)) return "node " + planning::toString(index.node(node)) + " would not be on the structure";
  }
  return {};
}

}  // namespace

StructureState::StructureState(const BarIndex& index, const std::vector<planning::Bar>& present)
    : index_(index), present_(index.size(), 0), degree_(index.nodeCount(), 0) {
  for (const planning::Bar& b : present) add(index.id(b));
  parent_.resize(index.nodeCount());
  removed_.assign(index.size(), 0);
  reachedBy_.assign(index.nodeCount(), 0);
}

void StructureState::add(std::size_t bar) {
  if (present_[bar]) return;
  present_[bar] = 1;
  ++count_;
  if (planning::touchesGround(index_.bar(bar))) ++grounded_;
  ++degree_[index_.endNode(bar, 0)];
  ++degree_[index_.endNode(bar, 1)];
  ++changes_;
  lastChange_ = bar;
  lastAdded_ = true;
}

void StructureState::remove(std::size_t bar) {
  if (!present_[bar]) return;
  present_[bar] = 0;
  --count_;
  if (planning::touchesGround(index_.bar(bar))) --grounded_;
  --degree_[index_.endNode(bar, 0)];
  --degree_[index_.endNode(bar, 1)];
  ++changes_;
  lastChange_ = bar;
  lastAdded_ = false;
}

std::string StructureState::problem() const {
  if (soundAt_ && (*soundAt_ == changes_ || (*soundAt_ + 1 == changes_ && stillSound()))) {
    soundAt_ = changes_;
    return {};
  }
  std::string why = problemWithout({}, {}, {});
  if (why.empty()) soundAt_ = changes_;
  return why;
}

// Whether the structure, sound before the last change, is sound after it.
bool StructureState::stillSound() const {
  const std::size_t a = index_.endNode(lastChange_, 0);
  const std::size_t b = index_.endNode(lastChange_, 1);
  if (lastAdded_) return degree_[a] > 1 || degree_[b] > 1;
  if (count_ == 0 || grounded_ == 0) return false;
  // A bar with a free end took nothing else with it.
  if (degree_[a] == 0 || degree_[b] == 0) return true;
  return connectedWithout(a, b);
}

// Whether present bars join node `from` to node `to`: a search from each, grown in turn one
// node at a time, until one reaches a node of the other (joined) or has nowhere left to go
// (its side is cut off).
bool StructureState::connectedWithout(std::size_t from, std::size_t to) const {
  round_ += 2;
  const std::size_t mark[2] = {round_, round_ + 1};
  for (int side = 0; side < 2; ++side) frontier_[side].clear();
  frontier_[0].push_back(from);
  frontier_[1].push_back(to);
  reachedBy_[from] = mark[0];
  reachedBy_[to] = mark[1];
  std::size_t next[2] = {0, 0};
  for (int side = 0;; side = 1 - side) {
    if (next[side] == frontier_[side].size()) return false;
    const std::size_t node = frontier_[side][next[side]++];
    for (std::size_t bar : index_.barsAt(node)) {
      if (!present_[bar]) continue;
      const std::size_t other = index_.endNode(bar, index_.endNode(bar, 0) == node ? 1 : 0);
      if (reachedBy_[other] == mark[1 - side]) return true;
      if (reachedBy_[other] == mark[side]) continue;
      reachedBy_[other] = mark[side];
      frontier_[side].push_back(other);
    }
  }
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
  if (why = problemWithCounts(remaining, grounded); !why.empty()) return why;
  return problemTouching(index_, touching, nodes, [&](std::size_t node) { return remainingDegree_[node] > 0; });
}

RemovalSeries::RemovalSeries(const StructureState& structure, std::vector<std::size_t> order)
    : structure_(structure), order_(std::move(order)) {}

void RemovalSeries::prepare() {
  prepared_ = true;
  const BarIndex& index = structure_.index_;
  const std::size_t n = order_.size();
  std::vector<char> removed(index.size(), 0);
  first_.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t bar = order_[k];
    if (!structure_.present(bar) || removed[bar]) continue;
    removed[bar] = 1;
    first_[k] = 1;
  }
  // Components over the nodes the bars left touch: a bar joins its two nodes.
  std::vector<std::size_t> parent(index.nodeCount());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  std::vector<char> active(index.nodeCount(), 0);
  auto find = [&](std::size_t node) {
    while (parent[node] != node) {
      parent[node] = parent[parent[node]];
      node = parent[node];
    }
    return node;
  };
  std::size_t components = 0;
  std::size_t remaining = 0;
  std::size_t grounded = 0;
  auto addBack = [&](std::size_t bar) {
    const std::size_t a = index.endNode(bar, 0);
    const std::size_t b = index.endNode(bar, 1);
    for (std::size_t node : {a, b}) {
      if (active[node]) continue;
      active[node] = 1;
      ++components;
    }
    const std::size_t ra = find(a);
    const std::size_t rb = find(b);
    if (ra != rb) {
      parent[ra] = rb;
      --components;
    }
    ++remaining;
    if (planning::touchesGround(index.bar(bar))) ++grounded;
  };
  for (std::size_t bar = 0; bar < index.size(); ++bar) {
    if (structure_.present(bar) && !removed[bar]) addBack(bar);
  }
  connected_.assign(n + 1, 0);
  remaining_.assign(n + 1, 0);
  grounded_.assign(n + 1, 0);
  for (std::size_t count = n + 1; count-- > 0;) {
    if (count < n && first_[count]) addBack(order_[count]);
    connected_[count] = components <= 1;
    remaining_[count] = remaining;
    grounded_[count] = grounded;
  }
  cut_.assign(index.nodeCount(), 0);
  cursor_ = 0;
}

void RemovalSeries::moveCursor(std::size_t count) {
  const BarIndex& index = structure_.index_;
  for (; cursor_ < count; ++cursor_) {
    if (!first_[cursor_]) continue;
    ++cut_[index.endNode(order_[cursor_], 0)];
    ++cut_[index.endNode(order_[cursor_], 1)];
  }
  for (; cursor_ > count; --cursor_) {
    if (!first_[cursor_ - 1]) continue;
    --cut_[index.endNode(order_[cursor_ - 1], 0)];
    --cut_[index.endNode(order_[cursor_ - 1], 1)];
  }
}

std::string RemovalSeries::problemWithout(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                                          std::span<const std::size_t> nodes) {
  const std::size_t count = without.size();
  if (count > order_.size() || !std::equal(without.begin(), without.end(), order_.begin())) {
    return structure_.problemWithout(without, touching, nodes);
  }
  if (!prepared_) prepare();
  if (!connected_[count]) return structure_.problemWithout(without, touching, nodes);
  if (std::string why = problemWithCounts(remaining_[count], grounded_[count] > 0); !why.empty()) return why;
  moveCursor(count);
  return problemTouching(structure_.index_, touching, nodes,
                         [&](std::size_t node) { return structure_.degree_[node] > cut_[node]; });
}

}  // namespace trussmorph::agents
