#include "planning/plan.hpp"

#include <algorithm>

namespace trussmorph::planning {

std::vector<Bar> finalBars(const Plan& plan) {
  std::vector<Bar> bars = plan.source.bars;
  for (const Move& m : plan.moves) {
    if (const Bar* from = std::get_if<Bar>(&m.from)) {
      bars.erase(std::remove(bars.begin(), bars.end(), *from), bars.end());
    }
    if (const Bar* to = std::get_if<Bar>(&m.to)) bars.push_back(*to);
  }
  return sortedBars(bars);
}

}  // namespace trussmorph::planning
