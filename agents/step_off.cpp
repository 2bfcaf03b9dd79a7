#include "agents/step_off.hpp"

#include <algorithm>

namespace trussmorph::agents {

void StepOffWays::set(std::span<const Task* const> moves, const ItineraryBuilder& build) {
  for (std::size_t slot : touched_) count_[slot] = 0;
  touched_.clear();
  moves_.assign(moves.begin(), moves.end());
  for (const Task* t : moves_) {
    for (std::size_t slot : build.taskSlots(*t)) {
      if (count_[slot]++ == 0) touched_.push_back(slot);
    }
  }
}

std::vector<std::size_t> StepOffWays::own(const Task& t, const ItineraryBuilder& build) const {
  if (std::find(moves_.begin(), moves_.end(), &t) == moves_.end()) return {};
  return build.taskSlots(t);
}

bool StepOffWays::onOtherWay(std::size_t slot, std::span<const std::size_t> own) const {
  return count_[slot] > static_cast<std::size_t>(std::count(own.begin(), own.end(), slot));
}

}  // namespace trussmorph::agents
