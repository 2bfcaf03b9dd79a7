// Dense ids for every bar location a plan can touch and for their nodes, with node incidence,
// so the executor and the route planner work on vectors instead of hash maps; and the plan's
// starting structure over those ids.
//   BarIndex index(plan);   std::size_t id = index.id(bar);   for (auto b : index.barsAt(index.nodeId(n))) ...
//   planning::LiveStructure live = liveStructure(index, plan);   // the source bars present
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "planning/lattice.hpp"
#include "planning/live_structure.hpp"
#include "planning/plan.hpp"

namespace trussmorph::agents {

class BarIndex {
 public:
  // The source bars, every move's destination bar and every path bar, sorted.
  explicit BarIndex(const planning::Plan& plan);

  std::size_t size() const { return bars_.size(); }
  const planning::Bar& bar(std::size_t id) const { return bars_[id]; }
  std::optional<std::size_t> find(const planning::Bar& bar) const;
  std::size_t id(const planning::Bar& bar) const;  // the bar must be in the index

  std::size_t nodeCount() const { return nodes_.size(); }
  const planning::Node& node(std::size_t nodeId) const { return nodes_[nodeId]; }
  std::optional<std::size_t> findNode(const planning::Node& node) const;
  std::size_t nodeId(const planning::Node& node) const;  // the node must be in the index
  // end 0 is bar.a, end 1 is bar.b.
  std::size_t endNode(std::size_t barId, int end) const { return ends_[2 * barId + static_cast<std::size_t>(end)]; }
  int endOf(std::size_t barId, const planning::Node& node) const { return bars_[barId].a == node ? 0 : 1; }
  const std::vector<std::size_t>& barsAt(std::size_t nodeId) const { return incident_[nodeId]; }

 private:
  std::vector<planning::Bar> bars_;
  std::vector<planning::Node> nodes_;
  std::vector<std::size_t> ends_;
  std::vector<std::vector<std::size_t>> incident_;
};

// The index's bars and nodes as a LiveStructure (same ids), the plan's source bars present.
planning::LiveStructure liveStructure(const BarIndex& index, const planning::Plan& plan);

}  // namespace trussmorph::agents
