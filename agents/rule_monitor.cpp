#include "agents/rule_monitor.hpp"

#include "planning/check_plan.hpp"

namespace trussmorph::agents {

void RuleMonitor::onActionEnded(const RobotState& robot, const Op& op, double, double end) {
  const std::string who = "robot " + std::to_string(robot.id);
  switch (op.action) {
    case Action::release:
      if (robot.grips.empty() && (!planning::touchesGround(index_.bar(*op.bar)) || op.node.z != 0)) {
        fail(end, who + " let go of the structure away from the ground");
      }
      break;
    case Action::detach:
      structureChanged(end, who + " detached element " + std::to_string(*op.element));
      break;
    case Action::attach:
      structureChanged(end, who + " attached element " + std::to_string(*op.element));
      break;
    default:
      break;
  }
}

void RuleMonitor::fail(double now, const std::string& why) {
  if (failure_.empty()) failure_ = "t=" + std::to_string(now) + " s: " + why;
}

// Rules 1, 3 and 4 of docs/simulator.md after a detach or an attach.
void RuleMonitor::structureChanged(double now, const std::string& what) {
  if (!check_) return;
  if (const planning::Breach b = structure_.check()) {
    if (b.kind == planning::Breach::Kind::storedOff) {
      return fail(now, what + ": elements stored at " + planning::toString(index_.node(b.at)) + " are off the structure");
    }
    return fail(now, what + ": " + describe(structure_, b));
  }
  for (const RobotState& robot : robots_) {
    for (std::size_t bar : robot.grips) {
      if (!structure_.present(bar)) {
        return fail(now, what + ": robot " + std::to_string(robot.id) + " grips " + planning::toString(index_.bar(bar)) +
                             ", which is not present");
      }
      if (!reservations_.heldBy(bar, robot.id, now)) {
        return fail(now, what + ": robot " + std::to_string(robot.id) + " grips " + planning::toString(index_.bar(bar)) +
                             " without holding it");
      }
    }
    if (robot.pose && robot.grips.empty()) return fail(now, what + ": robot " + std::to_string(robot.id) + " grips nothing");
  }
}

std::string RuleMonitor::atEnd() const {
  if (!check_) return {};
  if (const planning::Breach b = structure_.check()) return "at the end: " + describe(structure_, b);
  if (structure_.bars() != planning::finalBars(plan_)) return "at the end: the structure differs from the plan's final structure";
  return {};
}

}  // namespace trussmorph::agents
