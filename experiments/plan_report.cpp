#include "experiments/plan_report.hpp"

namespace trussmorph::experiments {

void printPlanSummary(std::ostream& out, const planning::Plan& plan, const planning::MatchStats* stats) {
  const planning::PlanSummary& s = plan.summary;
  out << "plan        " << plan.source.name << " -> " << plan.target.name << "\n";
  out << "bars        source " << plan.source.bars.size() << ", target " << plan.target.bars.size() << "\n";
  out << "placement   rotation " << plan.placement.rotationDeg << " deg, translation (" << plan.placement.dx << ", "
      << plan.placement.dy << ", 0)\n";
  if (stats) {
    out << "matcher     " << stats->placements << " placements: " << stats->evaluated << " evaluated, "
        << stats->pruned << " pruned by the lower bound, " << stats->infeasible << " infeasible\n";
  }
  out << "elements    kept " << s.kept << ", moving " << s.moving << ", leftover " << s.leftover << ", unbuilt "
      << s.unbuilt << "\n";
  out << "cost        " << s.cost << " hops in " << plan.moves.size() << " moves (matching optimum "
      << s.matchingCost << "), queued " << s.queued << " (stored, later retrieved), parked " << s.parked << " (left at a node)\n";
}

}  // namespace trussmorph::experiments
