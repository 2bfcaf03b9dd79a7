// How many robots a policy puts to work, from its estimate of the makespan by robot count. The
// estimate need not fall as robots are added (a list schedule has Graham's anomalies: one more
// robot can start a long move earlier and delay a chain), so every count is looked at, not
// bisected.
//   RobotCount c = fewestRobotsWithin(k, 0.05, unlimited, [&](std::size_t r) { return estimate(r); });
#pragma once

#include <cstddef>

namespace trussmorph::agents {

struct RobotCount {
  std::size_t robots = 1;
  double estimate = 0;
};

// The fewest r in [1, most] (most >= 1) with estimate(r) <= (1 + enough) * reference; when none
// is, the r with the least estimate (the fewest of equals), so no count chosen is beaten by a
// smaller one. Calls estimate once per count up to the one returned, or `most` times.
template <class Estimate>
RobotCount fewestRobotsWithin(std::size_t most, double enough, double reference, Estimate estimate) {
  RobotCount best{1, estimate(1)};
  if (best.estimate <= (1 + enough) * reference) return best;
  for (std::size_t r = 2; r <= most; ++r) {
    const double e = estimate(r);
    if (e <= (1 + enough) * reference) return {r, e};
    if (e < best.estimate) best = {r, e};
  }
  return best;
}

}  // namespace trussmorph::agents
