// What a move asks of the structure while it is pending, as lists for a planning::RemovalSeries:
// while its element is on its bar, that bar gone and still touching the bars left; its target bar
// touching them; its target node touched; and, where the move order's epochs ask it, the only node
// of a path without hops touched (docs/simulator.md, "The dependency graph of moves").
//   const StructureAsks asks(task, detached);
//   series.without(asks.detaches(), asks.touching(), asks.nodes());
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>

#include "agents/task.hpp"

namespace trussmorph::agents {

class StructureAsks {
 public:
  // `detached`: the element has left its bar. `hoplessNode`: the node of t's path, asked too, when
  // the path has no hops and the caller asks it.
  StructureAsks(const Task& t, bool detached, std::optional<std::size_t> hoplessNode = std::nullopt) {
    if (t.fromBar && !detached) {
      detach_[detachCount_++] = *t.fromBar;
      touching_[touchingCount_++] = *t.fromBar;
    }
    if (t.toBar) touching_[touchingCount_++] = *t.toBar;
    if (t.toNode) nodes_[nodeCount_++] = *t.toNode;
    if (hoplessNode) nodes_[nodeCount_++] = *hoplessNode;
  }
  std::span<const std::size_t> detaches() const { return std::span(detach_).first(detachCount_); }
  std::span<const std::size_t> touching() const { return std::span(touching_).first(touchingCount_); }
  std::span<const std::size_t> nodes() const { return std::span(nodes_).first(nodeCount_); }

 private:
  std::array<std::size_t, 1> detach_{};
  std::array<std::size_t, 2> touching_{};
  std::array<std::size_t, 2> nodes_{};
  std::size_t detachCount_ = 0;
  std::size_t touchingCount_ = 0;
  std::size_t nodeCount_ = 0;
};

}  // namespace trussmorph::agents
