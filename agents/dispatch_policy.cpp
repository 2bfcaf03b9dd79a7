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

}  // namespace trussmorph::agents
