#include "planning/structural_rule.hpp"

#include <algorithm>

#include "planning/structural_members.hpp"

namespace trussmorph::planning {

namespace {

bool sameStored(std::span<const StructuralRule::Stored> a, std::span<const StructuralRule::Stored> b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.node == y.node && x.type == y.type;
  });
}

}  // namespace

StructuralRule::StructuralRule(std::span<const Bar> bars, const mechanics::MechanicsChoice& choice)
    : bars_(bars.begin(), bars.end()),
      params_(choice.params),
      solver_(toMembers(bars_), choice.params, choice.model) {}

StructuralRule::Verdict StructuralRule::judge(std::span<const std::size_t> present, std::span<const Stored> stored) {
  if (last_ && std::equal(present.begin(), present.end(), lastPresent_.begin(), lastPresent_.end()) &&
      sameStored(stored, lastStored_)) {
    return *last_;
  }
  mechanics::LoadCase loads;
  for (const Stored& s : stored) loads.masses.push_back({toPoint(s.node), params_.barMassKg(static_cast<int>(s.type))});
  const mechanics::Analysis a = solver_.solve(present, loads);
  ++analyses_;
  Verdict v;
  if (a.mechanism) {
    v.kind = Verdict::Kind::mechanism;
    if (!a.modeNodes.empty()) v.node = toNode(a.modeNodes.front());
  } else {
    v.utilisation = a.maxUtilisation;
    if (a.worstMember) v.bar = present[*a.worstMember];
    if (a.maxUtilisation > 1) v.kind = Verdict::Kind::overloaded;
  }
  lastPresent_.assign(present.begin(), present.end());
  lastStored_.assign(stored.begin(), stored.end());
  last_ = v;
  return v;
}

}  // namespace trussmorph::planning
