#include "agents/dispatch_policy.hpp"

#include <algorithm>

namespace trussmorph::agents {

std::optional<DispatchPolicy> policyFromString(std::string_view name) {
  if (name == "sequential") return DispatchPolicy::sequential;
  if (name == "parallel") return DispatchPolicy::parallel;
  return std::nullopt;
}

std::string_view toString(DispatchPolicy policy) {
  return policy == DispatchPolicy::sequential ? "sequential" : "parallel";
}

std::vector<std::string> policyNames() { return {"sequential", "parallel"}; }

std::size_t lookahead(DispatchPolicy policy, std::size_t robots) {
  return policy == DispatchPolicy::sequential ? 1 : std::min<std::size_t>(4 * robots, 64);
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

std::string describe(const planning::LiveStructure& structure, const planning::Breach& breach) {
  using Kind = planning::Breach::Kind;
  switch (breach.kind) {
    case Kind::none:
      return {};
    case Kind::empty:
      return "no bar would remain";
    case Kind::apart:
      return "the structure would fall apart (bar " + planning::toString(structure.bar(breach.at)) + " cut off)";
    case Kind::ungrounded:
      return "the structure would leave the ground";
    case Kind::barOff:
      return "bar " + planning::toString(structure.bar(breach.at)) + " would not touch the remaining structure";
    case Kind::storedOff:
    case Kind::nodeOff:
      return "node " + planning::toString(structure.node(breach.at)) + " would not be on the structure";
  }
  return {};
}

std::string admission(DispatchPolicy policy, const Task& next, std::span<const Pending> pending,
                      planning::RemovalSeries& structure) {
  if (policy == DispatchPolicy::sequential) {
    for (const Pending& p : pending) {
      if (p.started) return "waits for move " + std::to_string(p.task->move) + " (sequential)";
    }
    return {};
  }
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
  for (const Pending& p : pending) {
    if (const auto dep = dependency(*p.task, next)) {
      return "waits for move " + std::to_string(p.task->move) +
             (dep->sameElement ? " (same element)" : " (shares a bar location)");
    }
  }
  for (const Pending& p : pending) open(*p.task, p.detached);
  open(next, false);
  if (const planning::Breach b = structure.without(detaches, touching, nodes)) {
    return "waits for the moves in flight: " + describe(structure.structure(), b);
  }
  return {};
}

}  // namespace trussmorph::agents
