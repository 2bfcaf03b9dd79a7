#include "agents/dispatch_policy.hpp"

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

std::string admission(DispatchPolicy policy, const Task& next, std::span<const InFlight> inFlight,
                      const StructureState& structure, std::span<const std::size_t> storage) {
  if (policy == DispatchPolicy::sequential) {
    if (!inFlight.empty()) return "waits for move " + std::to_string(inFlight.front().task->move) + " (sequential)";
    return {};
  }
  std::vector<std::size_t> detaches;
  std::vector<std::size_t> touching;
  std::vector<std::size_t> nodes(storage.begin(), storage.end());
  auto pending = [&](const Task& t, bool detached) {
    if (t.fromBar && !detached) {
      detaches.push_back(*t.fromBar);
      touching.push_back(*t.fromBar);
    }
    if (t.toBar) touching.push_back(*t.toBar);
    if (t.toNode) nodes.push_back(*t.toNode);
  };
  for (const InFlight& f : inFlight) {
    if (const auto dep = dependency(*f.task, next)) {
      return "waits for move " + std::to_string(f.task->move) +
             (dep->sameElement ? " (same element)" : " (shares a bar location)");
    }
    pending(*f.task, f.detached);
  }
  pending(next, false);
  if (std::string why = structure.problemWithout(detaches, touching, nodes); !why.empty()) {
    return "waits for the moves in flight: " + why;
  }
  return {};
}

}  // namespace trussmorph::agents
