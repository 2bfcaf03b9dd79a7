// The sequential policy (the baseline): the first unstarted move starts once no move is in flight,
// so moves run one at a time in plan order.
#include <memory>

#include "agents/dispatch_policy.hpp"

namespace trussmorph::agents {

namespace {

class SequentialPolicy final : public DispatchPolicy {
 public:
  std::size_t lookahead(std::size_t) const override { return 1; }

  std::string admission(const Task&, std::span<const Pending> pending, planning::RemovalSeries&) const override {
    for (const Pending& p : pending) {
      if (p.started) return "waits for move " + std::to_string(p.task->move) + " (sequential)";
    }
    return {};
  }
};

}  // namespace

std::unique_ptr<DispatchPolicy> makeSequentialPolicy() { return std::make_unique<SequentialPolicy>(); }

}  // namespace trussmorph::agents
