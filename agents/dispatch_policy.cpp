#include "agents/dispatch_policy.hpp"

namespace trussmorph::agents {

Assignment DispatchPolicy::prepare(const DispatchSetup& setup) {
  Assignment a;
  a.robotsUsed = setup.robots;
  return a;
}

std::vector<const Task*> DispatchPolicy::offer(std::span<const Task> tasks, std::span<const char> started,
                                               std::size_t first, std::size_t robots) const {
  const std::size_t window = lookahead(robots);
  std::vector<const Task*> moves;
  for (std::size_t m = first; m < tasks.size() && moves.size() < window; ++m) {
    if (!started[m]) moves.push_back(&tasks[m]);
  }
  return moves;
}

std::string independentAndSafe(const Task& next, std::span<const Pending> pending, planning::RemovalSeries& structure) {
  for (const Pending& p : pending) {
    if (const auto dep = dependency(*p.task, next)) {
      return "waits for move " + std::to_string(p.task->move) +
             (dep->sameElement ? " (same element)" : " (shares a bar location)");
    }
  }
  return safeWithPending(next, pending, structure);
}

std::string safeWithPending(const Task& next, std::span<const Pending> pending, planning::RemovalSeries& structure) {
  std::vector<std::size_t> detaches;
  std::vector<std::size_t> touching;
  std::vector<std::size_t> nodes;
  auto open = [&](const Task& t, bool detached) {
    if (t.fromBar && !detached) {
      detaches.push_back(*t.fromBar);
      touching.push_back(*t.fromBar);
    }
    if (t.toBar) touching.push_back(*t.toBar);
    if (t.toNode) nodes.push_back(*t.toNode);
  };
  for (const Pending& p : pending) open(*p.task, p.detached);
  open(next, false);
  if (const planning::Breach b = structure.without(detaches, touching, nodes)) {
    return "waits for the moves in flight: " + describe(structure.structure(), b);
  }
  return {};
}

std::vector<std::size_t> pendingDetaches(std::span<const Pending> pending, std::span<const Task* const> offered) {
  std::vector<std::size_t> bars;
  for (const Pending& p : pending) {
    if (p.task->fromBar && !p.detached) bars.push_back(*p.task->fromBar);
  }
  for (const Task* t : offered) {
    if (t->fromBar) bars.push_back(*t->fromBar);
  }
  return bars;
}

}  // namespace trussmorph::agents
