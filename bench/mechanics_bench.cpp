#include "bench/mechanics_bench.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "bench/repeat.hpp"
#include "mechanics/analysis.hpp"
#include "planning/generate.hpp"
#include "planning/planner.hpp"
#include "planning/structural_check.hpp"
#include "planning/structural_members.hpp"

namespace trussmorph::bench {

namespace {

using mechanics::Model;

std::vector<double> summaryOf(const planning::StructuralReport& r) {
  return {static_cast<double>(r.steps.size()), static_cast<double>(r.mechanisms), r.maxUtilisation};
}

}  // namespace

PartResult benchMechanics(const BenchConfig& config) {
  PartResult result{Table("mechanics: one analysis, and the structural check of a box plan (update vs refactor vs scratch)",
                          {"case", "model", "solve", "steps", "runs", "wall_s", "cpu_ms_per_step"}),
                    {}};
  const mechanics::MechanicsParams params;
  const Budget budget{config.repetitions, 600, 120};

  const planning::Structure big = config.quick ? planning::generateBox(4, 2, 1) : planning::generateBox(24, 16, 4);
  const auto members = planning::toMembers(big.bars);
  for (const Model model : {Model::frame, Model::pin}) {
    const Repeated r = repeatInChildren(
        [&] { return std::vector<double>{mechanics::analyse(members, {}, params, model).maxUtilisation}; }, budget);
    const std::string name = "analyse " + big.name + " (" + std::to_string(big.bars.size()) + " bars)";
    if (!r.ok()) {
      result.failures.push_back(name + ": " + r.why());
      continue;
    }
    result.table.add({Cell::of(name), Cell::of(std::string(mechanics::toString(model))), Cell::of("scratch"),
                      Cell::integer(1), Cell::integer(r.runs), Cell::spread(r.wall, 3), Cell::spread(scaled(r.cpu, 1e3), 1)});
  }

  // The whole plan of the small box pairs, each way of solving side by side on the same changes;
  // at 10k the three on the first 10 changes (refactor and scratch take seconds a step there), and
  // the whole plan updated, on one thread and on two (check --structural's default), once each.
  struct PlanCase {
    planning::Structure source;
    planning::Structure target;
    std::size_t changes;  // 0: all
    std::vector<planning::SolveReuse> ways;
    unsigned threads = 1;
  };
  using planning::SolveReuse;
  const std::vector<SolveReuse> all3 = {SolveReuse::update, SolveReuse::refactor, SolveReuse::scratch};
  std::vector<PlanCase> cases;
  cases.push_back({planning::generateBox(4, 2, 1), planning::generateBox(2, 2, 2), 0, all3});
  if (!config.quick) {
    cases.push_back({planning::generateBox(8, 8, 2), planning::generateBox(8, 4, 4), 0, all3});
    cases.push_back({planning::generateBox(24, 16, 4), planning::generateBox(16, 16, 6), 10, all3});
    cases.push_back({planning::generateBox(24, 16, 4), planning::generateBox(16, 16, 6), 0, {SolveReuse::update}, 1});
    cases.push_back({planning::generateBox(24, 16, 4), planning::generateBox(16, 16, 6), 0, {SolveReuse::update}, 2});
  }
  for (const PlanCase& c : cases) {
    const planning::PlanOutcome outcome = planning::plan(c.source, c.target);
    if (outcome.status != planning::PlanStatus::ok) {
      result.failures.push_back("mechanics: no plan for " + c.source.name + " -> " + c.target.name);
      continue;
    }
    std::vector<planning::StructuralChange> changes = planning::planChanges(outcome.plan);
    const std::size_t all = changes.size();
    if (c.changes != 0 && c.changes < changes.size()) changes.resize(c.changes);
    const std::string name = "check " + c.source.name + " -> " + c.target.name +
                             (changes.size() < all ? " (first " + std::to_string(changes.size()) + " of " +
                                                         std::to_string(all) + " changes)"
                                                   : "");
    // The whole 10k plan (minutes a run) under the default model only.
    const bool whole = c.changes == 0 && all > 5000;
    for (const Model model : {Model::frame, Model::pin}) {
      if (whole && model != Model::frame) continue;
      std::vector<double> first;
      for (const SolveReuse reuse : c.ways) {
        const Repeated r = repeatInChildren(
            [&] { return summaryOf(planning::checkStructural(outcome.plan, changes, params, model, reuse, c.threads)); },
            whole ? Budget{1, 1800, 1} : budget);
        const std::string how = std::string(reuse == SolveReuse::update ? "update" : reuse == SolveReuse::refactor ? "refactor" : "scratch") +
                                (c.threads > 1 ? ", " + std::to_string(c.threads) + " threads" : "");
        if (!r.ok()) {
          result.failures.push_back(name + " " + how + ": " + r.why());
          continue;
        }
        if (first.empty()) {
          first = r.values;
        } else if (first[0] != r.values[0] || first[1] != r.values[1] ||
                   std::abs(first[2] - r.values[2]) > 1e-9 * std::max(1.0, first[2])) {
          result.failures.push_back(name + ": " + how + " disagrees with update");
        }
        const double steps = r.values[0];
        result.table.add({Cell::of(name), Cell::of(std::string(mechanics::toString(model))), Cell::of(how),
                          Cell::integer(static_cast<long long>(steps)), Cell::integer(r.runs), Cell::spread(r.wall, 3),
                          Cell::spread(scaled(r.cpu, 1e3 / steps), 2)});
      }
    }
  }
  result.table.note("targets: one analysis of ~10,000 bars < 1 s; the check of the whole 10k box plan "
                    "(~6,500 changes) < 60 s");
  return result;
}

}  // namespace trussmorph::bench
