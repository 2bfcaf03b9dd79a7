// The bridge from the truss model to the structural model: bars as mechanics members.
//   std::vector<mechanics::Member> m = toMembers(structure.bars);
//   planning::Node n = toNode(analysis.worstNode);   mechanics::Point p = toPoint(node);
#pragma once

#include <span>
#include <vector>

#include "mechanics/model.hpp"
#include "planning/lattice.hpp"

namespace trussmorph::planning {

inline mechanics::Point toPoint(const Node& n) { return {n.x, n.y, n.z}; }
inline Node toNode(const mechanics::Point& p) { return {p.x, p.y, p.z}; }
inline mechanics::Member toMember(const Bar& bar) { return {toPoint(bar.a), toPoint(bar.b)}; }

std::vector<mechanics::Member> toMembers(std::span<const Bar> bars);

}  // namespace trussmorph::planning
