// One plan move as the executor sees it: its element, where it comes from and goes to, and the
// bars of its path, all as BarIndex ids; plus when two moves may run at the same time.
//   std::vector<Task> tasks = tasksFromPlan(plan, index);
//   if (auto bar = sharedBar(tasks[3], tasks[5])) ...   // they depend on each other
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "agents/bar_index.hpp"
#include "planning/plan.hpp"

namespace trussmorph::agents {

struct Task {
  std::size_t move = 0;
  std::size_t element = 0;
  planning::BarType type = planning::BarType::side;  // the element's
  std::optional<std::size_t> fromBar;   // detach here, or
  std::optional<std::size_t> fromNode;  // retrieve here (node id)
  std::optional<std::size_t> toBar;     // attach here, or
  std::optional<std::size_t> toNode;    // store here (node id)
  std::vector<planning::Node> path;
  std::vector<std::size_t> pathBars;    // path[i]-path[i+1]
};

// Expects a plan that passed planning::checkPlan (bars on the path are lattice bars).
std::vector<Task> tasksFromPlan(const planning::Plan& plan, const BarIndex& index);

// A bar location one task removes, fills or travels over that the other removes or fills,
// or the element when both move the same one (as a bar id; nullopt when independent).
struct Dependency {
  bool sameElement = false;
  std::optional<std::size_t> bar;
};
std::optional<Dependency> dependency(const Task& first, const Task& second);

}  // namespace trussmorph::agents
