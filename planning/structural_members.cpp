#include "planning/structural_members.hpp"

namespace trussmorph::planning {

std::vector<mechanics::Member> toMembers(std::span<const Bar> bars) {
  std::vector<mechanics::Member> out;
  out.reserve(bars.size());
  for (const Bar& bar : bars) out.push_back(toMember(bar));
  return out;
}

}  // namespace trussmorph::planning
