// The runs of a sweep: the grid expanded in a fixed order into numbered runs, each with its own
// seed mixed from (base seed, run id) so that results do not depend on -j or sharding.
//   for (const SweepRun& r : expandRuns(spec)) ...   // r.id = 0, 1, ... in the documented order
//   std::uint64_t s = runSeed(spec.baseSeed, 17);     // splitmix64
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "experiments/sweep/spec.hpp"

namespace trussmorph::experiments {

struct SweepRun {
  std::size_t id = 0;
  std::size_t pair = 0;     // index into spec.pairs
  std::size_t timing = 0;   // index into spec.timings
  const agents::DispatchPolicyEntry* policy = &agents::defaultDispatchPolicy();
  int robots = 1;
  int replicate = 0;
  std::uint64_t seed = 0;
};

// Nested loops, outermost first: pairs, timings, policies, robots, replicates (all in spec order);
// run ids count up from 0 in that order.
std::vector<SweepRun> expandRuns(const SweepSpec& spec);

// splitmix64 finaliser of baseSeed + (runId + 1) * 0x9e3779b97f4a7c15 (docs/csv-columns.md).
std::uint64_t runSeed(std::uint64_t baseSeed, std::size_t runId);

}  // namespace trussmorph::experiments
