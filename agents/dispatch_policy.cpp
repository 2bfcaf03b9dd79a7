#include "agents/dispatch_policy.hpp"

#include <stdexcept>

#include "agents/structure_asks.hpp"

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
  if (structure.kept() > pending.size()) {
    throw std::logic_error("safeWithPending: the pending moves shrank between the questions of one removal series");
  }
  for (const Pending& p : pending.subspan(structure.kept())) {
    const StructureAsks asks(*p.task, p.detached);
    structure.keep(asks.detaches(), asks.touching(), asks.nodes());
  }
  const StructureAsks asks(next, false);
  if (const planning::Breach b = structure.without(asks.detaches(), asks.touching(), asks.nodes())) {
    return "waits for the moves in flight: " + describe(structure.structure(), b);
  }
  return {};
}

}  // namespace trussmorph::agents
