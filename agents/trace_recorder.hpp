// The trace recorder: an execution observer that writes one trace row per robot action.
//   TraceRecorder recorder(index);   // registered with the executor's observers
//   Trace trace = recorder.finish(); // sorted by (t_start, robot)
#pragma once

#include "agents/bar_index.hpp"
#include "agents/execution_observer.hpp"
#include "agents/trace.hpp"

namespace trussmorph::agents {

class TraceRecorder : public ExecutionObserver {
 public:
  explicit TraceRecorder(const BarIndex& index) : index_(index) {}
  // One row (docs/simulator.md, Trace CSV); a wait that took no time is not written.
  void onActionEnded(const RobotState& robot, const Op& op, double start, double end) override;
  // The rows sorted by (t_start, robot), each robot's rows in order; the recorder is left empty.
  Trace finish();

 private:
  const BarIndex& index_;
  Trace trace_;
};

}  // namespace trussmorph::agents
