#include "planning/planner.hpp"

#include <stdexcept>

#include "planning/check_plan.hpp"
#include "planning/log.hpp"

namespace trussmorph::planning {

namespace {

std::string originOf(const Structure& s, const char* role) { return s.name.empty() ? std::string(role) : s.name; }

}  // namespace

PlanOutcome plan(const Structure& source, const Structure& target, const PlanOptions& options) {
  validate(source, originOf(source, "source"));
  validate(target, originOf(target, "target"));
  PlanOutcome out;
  out.plan.source = source;
  const std::optional<Matching> matching = match(source, target, *options.matcher);
  if (!matching) {
    out.status = PlanStatus::infeasible;
    out.reason = "no placement of " + originOf(target, "target") + " shares a node with " + originOf(source, "source") +
                 " while elements must move";
    out.plan.target = target;
    return out;
  }
  out.stats = matching->stats;
  out.plan.target = matching->placed;
  out.plan.placement = matching->placement;
  OrderOutcome order = options.order->make()->order(source, *matching, options.structural);
  if (!order.ok) {
    out.status = PlanStatus::infeasible;
    out.reason = order.reason;
    return out;
  }
  out.plan.moves = std::move(order.moves);
  out.plan.summary.matchingCost = matching->cost;
  const PlanCheck replay = replayPlan(out.plan);
  if (!replay.ok) throw std::logic_error("the move order broke an invariant: " + replay.violation);
  out.plan.summary = replay.observed;
  planningLog().debug("planned {} -> {}: {} moves, cost {} (matching {})", originOf(source, "source"),
                     originOf(target, "target"), out.plan.moves.size(), out.plan.summary.cost,
                     out.plan.summary.matchingCost);
  return out;
}

}  // namespace trussmorph::planning
