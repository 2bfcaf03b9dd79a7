#include "agents/dispatch_policy.hpp"

#include <array>
#include <stdexcept>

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

namespace {

// What a pending or offered move asks of the structure: while its element is on its bar (not
// `detached`), that bar gone and still touching the bars left; its target bar touching them; its
// target node touched.
struct Asks {
  std::array<std::size_t, 1> detach{};
  std::array<std::size_t, 2> touching{};
  std::array<std::size_t, 1> nodes{};
  std::size_t detaches = 0;
  std::size_t touches = 0;
  std::size_t nodeCount = 0;

  Asks(const Task& t, bool detached) {
    if (t.fromBar && !detached) {
      detach[detaches++] = *t.fromBar;
      touching[touches++] = *t.fromBar;
    }
    if (t.toBar) touching[touches++] = *t.toBar;
    if (t.toNode) nodes[nodeCount++] = *t.toNode;
  }
  std::span<const std::size_t> detachList() const { return std::span(detach).first(detaches); }
  std::span<const std::size_t> touchingList() const { return std::span(touching).first(touches); }
  std::span<const std::size_t> nodeList() const { return std::span(nodes).first(nodeCount); }
};

}  // namespace

std::string safeWithPending(const Task& next, std::span<const Pending> pending, planning::RemovalSeries& structure) {
  if (structure.kept() > pending.size()) {
    throw std::logic_error("safeWithPending: the pending moves shrank between the questions of one removal series");
  }
  for (const Pending& p : pending.subspan(structure.kept())) {
    const Asks asks(*p.task, p.detached);
    structure.keep(asks.detachList(), asks.touchingList(), asks.nodeList());
  }
  const Asks asks(next, false);
  if (const planning::Breach b = structure.without(asks.detachList(), asks.touchingList(), asks.nodeList())) {
    return "waits for the moves in flight: " + describe(structure.structure(), b);
  }
  return {};
}

}  // namespace trussmorph::agents
