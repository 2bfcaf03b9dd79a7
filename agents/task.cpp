#include "agents/task.hpp"

#include <algorithm>

namespace trussmorph::agents {

namespace {

// A bar location `changer` empties or fills that `reader` empties, fills or travels over.
std::optional<std::size_t> touchedBy(const Task& reader, const Task& changer) {
  for (const std::optional<std::size_t>& changed : {changer.fromBar, changer.toBar}) {
    if (!changed) continue;
    const std::size_t bar = *changed;
    const bool onPath = std::find(reader.pathBars.begin(), reader.pathBars.end(), bar) != reader.pathBars.end();
    if (onPath || reader.fromBar == bar || reader.toBar == bar) return bar;
  }
  return std::nullopt;
}

}  // namespace

std::vector<Task> tasksFromPlan(const planning::Plan& plan, const BarIndex& index) {
  std::vector<Task> tasks;
  tasks.reserve(plan.moves.size());
  for (std::size_t i = 0; i < plan.moves.size(); ++i) {
    const planning::Move& m = plan.moves[i];
    Task t;
    t.move = i;
    t.element = m.element;
    t.type = m.type;
    if (const auto* bar = std::get_if<planning::Bar>(&m.from)) {
      t.fromBar = index.id(*bar);
    } else {
      t.fromNode = index.nodeId(std::get<planning::Node>(m.from));
    }
    if (const auto* bar = std::get_if<planning::Bar>(&m.to)) {
      t.toBar = index.id(*bar);
    } else {
      t.toNode = index.nodeId(std::get<planning::Node>(m.to));
    }
    t.path = m.path;
    for (std::size_t k = 0; k + 1 < m.path.size(); ++k) t.pathBars.push_back(index.id(*planning::makeBar(m.path[k], m.path[k + 1])));
    tasks.push_back(std::move(t));
  }
  return tasks;
}

std::optional<Dependency> dependency(const Task& first, const Task& second) {
  if (first.element == second.element) return Dependency{true, std::nullopt};
  if (auto bar = touchedBy(second, first)) return Dependency{false, bar};
  if (auto bar = touchedBy(first, second)) return Dependency{false, bar};
  return std::nullopt;
}

}  // namespace trussmorph::agents
