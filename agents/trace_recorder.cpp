#include "agents/trace_recorder.hpp"

#include <algorithm>
#include <utility>

namespace trussmorph::agents {

void TraceRecorder::onActionEnded(const RobotState& robot, const Op& op, double start, double end) {
  TraceRow row{robot.id, op.action, start, end, op.element, op.node, std::nullopt};
  if (op.bar) row.b = otherEnd(index_.bar(*op.bar), op.node);
  if ((op.action == Action::wait || op.action == Action::start) && !op.bar) row.a.reset();  // in the depot
  if (row.end > row.start || op.action != Action::wait) trace_.push_back(row);
}

Trace TraceRecorder::finish() {
  std::stable_sort(trace_.begin(), trace_.end(), [](const TraceRow& x, const TraceRow& y) {
    return x.start != y.start ? x.start < y.start : x.robot < y.robot;
  });
  return std::exchange(trace_, {});
}

}  // namespace trussmorph::agents
