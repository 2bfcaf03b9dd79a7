// A reconfiguration plan: the source, the placed target and the ordered moves between them.
//   Plan p = plan(source, target, PlanOptions{}).plan;   // see planner.hpp
//   std::vector<Bar> end = finalBars(p);                  // the structure after all moves
#pragma once

#include <cstddef>
#include <variant>
#include <vector>

#include "planning/lattice.hpp"
#include "planning/placement.hpp"
#include "planning/structure.hpp"

namespace trussmorph::planning {

// Where an element is: in the structure at a bar location, or stored at a node.
using Location = std::variant<Bar, Node>;

// Detach (or retrieve) one element, carry it along `path`, attach it at a bar (or store it at a node).
// path[0] is an endpoint of `from` (or the node itself); path.back() an endpoint of `to` (or the node).
struct Move {
  std::size_t element = 0;  // index into Plan::source.bars
  BarType type = BarType::side;
  Location from;
  Location to;
  std::vector<Node> path;
  std::size_t hops() const { return path.empty() ? 0 : path.size() - 1; }
  bool operator==(const Move&) const = default;
};

struct PlanSummary {
  std::size_t kept = 0;          // source bars that are also target bars
  std::size_t moving = 0;        // distinct elements moved
  long matchingCost = 0;         // optimum of the assignment (Algorithm 1)
  long cost = 0;                 // hops actually travelled by the moves
  std::size_t queued = 0;        // temporary stores: moves to a node whose element a later move retrieves
  std::size_t leftover = 0;      // elements not at a target bar at the end (in place or parked)
  std::size_t unbuilt = 0;       // target bars left empty
  std::size_t parked = 0;        // leftovers that end stored at a node (stored, never retrieved)
  bool operator==(const PlanSummary&) const = default;
};

struct Plan {
  Structure source;  // element i starts at source.bars[i]
  Structure target;  // the target as placed, in source coordinates
  Placement placement;
  PlanSummary summary;
  std::vector<Move> moves;
  bool operator==(const Plan&) const = default;
};

// The bars present after applying every move, without checking anything (see check_plan.hpp).
std::vector<Bar> finalBars(const Plan& plan);

}  // namespace trussmorph::planning
