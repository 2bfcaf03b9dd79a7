#include "agents/bar_index.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace trussmorph::agents {

BarIndex::BarIndex(const planning::Plan& plan) {
  bars_ = plan.source.bars;
  for (const planning::Move& m : plan.moves) {
    if (const auto* to = std::get_if<planning::Bar>(&m.to)) bars_.push_back(*to);
    for (std::size_t i = 0; i + 1 < m.path.size(); ++i) {
      if (auto bar = planning::makeBar(m.path[i], m.path[i + 1])) bars_.push_back(*bar);
    }
  }
  std::sort(bars_.begin(), bars_.end());
  bars_.erase(std::unique(bars_.begin(), bars_.end()), bars_.end());
  for (const planning::Bar& b : bars_) {
    nodes_.push_back(b.a);
    nodes_.push_back(b.b);
  }
  std::sort(nodes_.begin(), nodes_.end());
  nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
  incident_.resize(nodes_.size());
  ends_.reserve(2 * bars_.size());
  for (std::size_t id = 0; id < bars_.size(); ++id) {
    for (const planning::Node& n : {bars_[id].a, bars_[id].b}) {
      const std::size_t nid = *findNode(n);
      ends_.push_back(nid);
      incident_[nid].push_back(id);
    }
  }
}

std::optional<std::size_t> BarIndex::find(const planning::Bar& bar) const {
  const auto it = std::lower_bound(bars_.begin(), bars_.end(), bar);
  if (it == bars_.end() || *it != bar) return std::nullopt;
  return static_cast<std::size_t>(it - bars_.begin());
}

std::size_t BarIndex::id(const planning::Bar& bar) const {
  const auto found = find(bar);
  if (!found) throw std::out_of_range("bar " + planning::toString(bar) + " is not in the bar index");
  return *found;
}

std::optional<std::size_t> BarIndex::findNode(const planning::Node& node) const {
  const auto it = std::lower_bound(nodes_.begin(), nodes_.end(), node);
  if (it == nodes_.end() || *it != node) return std::nullopt;
  return static_cast<std::size_t>(it - nodes_.begin());
}

}  // namespace trussmorph::agents

namespace trussmorph::agents {

std::size_t BarIndex::nodeId(const planning::Node& node) const {
  const auto found = findNode(node);
  if (!found) throw std::out_of_range("node " + planning::toString(node) + " is not in the bar index");
  return *found;
}

planning::LiveStructure liveStructure(const BarIndex& index, const planning::Plan& plan) {
  std::vector<planning::Bar> bars;
  std::vector<planning::Node> nodes;
  for (std::size_t id = 0; id < index.size(); ++id) bars.push_back(index.bar(id));
  for (std::size_t id = 0; id < index.nodeCount(); ++id) nodes.push_back(index.node(id));
  planning::LiveStructure live(bars, nodes);
  for (const planning::Bar& b : plan.source.bars) live.add(index.id(b));
  return live;
}

}  // namespace trussmorph::agents
