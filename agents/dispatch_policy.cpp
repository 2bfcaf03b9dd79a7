#include "agents/dispatch_policy.hpp"

namespace trussmorph::agents {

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

}  // namespace trussmorph::agents
