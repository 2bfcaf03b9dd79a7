#include "planning/plan.hpp"

#include <unordered_set>

namespace trussmorph::planning {

std::vector<Bar> finalBars(const Plan& plan) {
  std::unordered_set<Bar, BarHash> bars(plan.source.bars.begin(), plan.source.bars.end());
  for (const Move& m : plan.moves) {
    if (const Bar* from = std::get_if<Bar>(&m.from)) bars.erase(*from);
    if (const Bar* to = std::get_if<Bar>(&m.to)) bars.insert(*to);
  }
  return sortedBars(std::vector<Bar>(bars.begin(), bars.end()));
}

}  // namespace trussmorph::planning
