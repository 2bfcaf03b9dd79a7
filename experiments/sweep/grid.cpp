#include "experiments/sweep/grid.hpp"

namespace trussmorph::experiments {

std::vector<SweepRun> expandRuns(const SweepSpec& spec) {
  std::vector<SweepRun> runs;
  for (std::size_t pair = 0; pair < spec.pairs.size(); ++pair) {
    for (std::size_t timing = 0; timing < spec.timings.size(); ++timing) {
      for (const agents::DispatchPolicyEntry* policy : spec.policies) {
        for (int robots : spec.robots) {
          for (int replicate = 0; replicate < spec.replicates; ++replicate) {
            const std::size_t id = runs.size();
            runs.push_back({id, pair, timing, policy, robots, replicate, runSeed(spec.baseSeed, id)});
          }
        }
      }
    }
  }
  return runs;
}

std::uint64_t runSeed(std::uint64_t baseSeed, std::size_t runId) {
  std::uint64_t z = baseSeed + (static_cast<std::uint64_t>(runId) + 1) * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace trussmorph::experiments
