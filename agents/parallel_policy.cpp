// The parallel policy: a move may start, also ahead of earlier ones (within lookahead()), when it
// is independent of every earlier unfinished move (no shared element; nobody removes or fills a
// bar location another travels over, removes or fills) and the structure stays connected and
// grounded under every order of the detaches and attaches of all moves started or skipped so far
// (docs/simulator.md).
#include <algorithm>
#include <memory>

#include "agents/dispatch_policy.hpp"

namespace trussmorph::agents {

namespace {

class ParallelPolicy final : public DispatchPolicy {
 public:
  std::size_t lookahead(std::size_t robots) const override { return std::min<std::size_t>(4 * robots, 64); }

  std::string admission(const Task& next, std::span<const Pending> pending,
                        planning::RemovalSeries& structure) const override {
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
};

}  // namespace

std::unique_ptr<DispatchPolicy> makeParallelPolicy() { return std::make_unique<ParallelPolicy>(); }

}  // namespace trussmorph::agents
