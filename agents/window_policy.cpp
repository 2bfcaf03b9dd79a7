// The window policy (`parallel` before #10): of the first min(4K, 64) unstarted moves, tried in
// plan order, a move may start when it is independent of every earlier unfinished move (no shared
// element; nobody removes or fills a bar location another travels over, removes or fills) and the
// structure stays connected and grounded under every order of the detaches and attaches of all
// moves started or skipped so far (independentAndSafe(); docs/simulator.md).
#include <algorithm>
#include <memory>

#include "agents/dispatch_policy.hpp"

namespace trussmorph::agents {

namespace {

class WindowPolicy final : public DispatchPolicy {
 public:
  std::size_t lookahead(std::size_t robots) const override { return std::min<std::size_t>(4 * robots, 64); }

  std::string admission(const Task& next, std::span<const Pending> pending,
                        planning::RemovalSeries& structure) const override {
    return independentAndSafe(next, pending, structure);
  }
};

}  // namespace

std::unique_ptr<DispatchPolicy> makeWindowPolicy() { return std::make_unique<WindowPolicy>(); }

}  // namespace trussmorph::agents
