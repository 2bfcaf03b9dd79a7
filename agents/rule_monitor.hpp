// The rule monitor: an execution observer that re-checks the simulator's rules as a run goes
// (docs/simulator.md, "Rules checked"): after every detach and attach the structure is connected
// and grounded, stored elements rest on it, every robot grips only present bars it holds; a robot
// lets go of the structure only at the ground; and at the end the structure is the plan's.
//   RuleMonitor monitor(plan, index, structure, reservations, robots, options.check);
//   if (!monitor.failure().empty()) ...   // "t=12.000000 s: robot 1 detached element 4: ..."
#pragma once

#include <string>
#include <vector>

#include "agents/bar_index.hpp"
#include "agents/execution_observer.hpp"
#include "agents/reservations.hpp"
#include "planning/live_structure.hpp"
#include "planning/plan.hpp"

namespace trussmorph::agents {

class RuleMonitor : public ExecutionObserver {
 public:
  // With `check` false only the ground rule is checked (the structure's checks are skipped).
  RuleMonitor(const planning::Plan& plan, const BarIndex& index, planning::LiveStructure& structure,
              const Reservations& reservations, const std::vector<RobotState>& robots, bool check)
      : plan_(plan), index_(index), structure_(structure), reservations_(reservations), robots_(robots), check_(check) {}

  void onActionEnded(const RobotState& robot, const Op& op, double start, double end) override;

  // The first broken rule, prefixed with its time; empty while none.
  const std::string& failure() const { return failure_; }
  // At the end of a run with every move done: the broken final rule, or empty (nothing when
  // `check` is false).
  std::string atEnd() const;

 private:
  void fail(double now, const std::string& why);
  void structureChanged(double now, const std::string& what);

  const planning::Plan& plan_;
  const BarIndex& index_;
  planning::LiveStructure& structure_;  // only check()ed (which keeps its incremental state)
  const Reservations& reservations_;
  const std::vector<RobotState>& robots_;
  bool check_;
  std::string failure_;
};

}  // namespace trussmorph::agents
