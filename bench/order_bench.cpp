#include "bench/order_bench.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "bench/pairs.hpp"
#include "planning/check_plan.hpp"
#include "planning/move_orders.hpp"
#include "planning/planner.hpp"
#include "tests/planning/random_structures.hpp"

namespace trussmorph::bench {

namespace {

// Polycubes of 1..8 cubes with random face diagonals (seeded), source and target of different
// bar counts.
std::vector<BenchPair> randomPairs(std::size_t count) {
  std::mt19937_64 rng(2009);
  std::vector<BenchPair> pairs;
  while (pairs.size() < count) {
    planning::Structure s = planning::testing::randomDiagonalPolycube(rng, 1 + static_cast<int>(rng() % 8), 3);
    planning::Structure t = planning::testing::randomDiagonalPolycube(rng, 1 + static_cast<int>(rng() % 8), 3);
    if (s.bars.size() == t.bars.size()) continue;
    pairs.push_back({"random", 0, std::move(s), std::move(t)});
  }
  return pairs;
}

struct Outcome {
  bool ok = false;
  long cost = 0;
  long matching = 0;
  std::size_t queued = 0;
  std::size_t parked = 0;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1)))];
}

}  // namespace

PartResult benchOrders(const BenchConfig& config) {
  PartResult result{Table("orders: plan cost over the matching optimum, and queued moves",
                          {"pairs", "order", "planned", "refused", "total cost / matching", "median", "p90", "max",
                           "pairs queued", "queued", "parked", "worse than paper"}),
                    {}};
  const std::vector<std::pair<std::string, std::vector<BenchPair>>> sets = {
      {"built-in", builtinPairs()}, {"random", randomPairs(config.quick ? 20 : 240)}};
  for (const auto& [setName, pairs] : sets) {
    std::vector<std::vector<Outcome>> byOrder;
    for (const planning::MoveOrderEntry& order : planning::moveOrders()) {
      std::vector<Outcome> outcomes;
      for (const BenchPair& p : pairs) {
        const planning::PlanOutcome out =
            planning::plan(p.source, p.target, planning::PlanOptions{&planning::defaultMatcher(), &order, std::nullopt});
        Outcome o;
        if (out.status == planning::PlanStatus::ok) {
          if (const planning::PlanCheck c = planning::checkPlan(out.plan); !c.ok) {
            result.failures.push_back(std::string(order.name) + " order: a plan does not check: " + c.violation);
          }
          const planning::PlanSummary& s = out.plan.summary;
          o = {true, s.cost, s.matchingCost, s.queued, s.parked};
        }
        outcomes.push_back(o);
      }
      byOrder.push_back(std::move(outcomes));
    }
    const std::size_t paper = static_cast<std::size_t>(planning::findMoveOrder("paper") - planning::moveOrders().data());
    for (std::size_t k = 0; k < byOrder.size(); ++k) {
      const std::vector<Outcome>& outcomes = byOrder[k];
      std::size_t planned = 0, queuedPairs = 0, queued = 0, parked = 0, worse = 0;
      long cost = 0, matching = 0;
      std::vector<double> ratios;
      for (std::size_t i = 0; i < outcomes.size(); ++i) {
        const Outcome& o = outcomes[i];
        const Outcome& p = byOrder[paper][i];
        if (p.ok && (!o.ok || o.cost + static_cast<long>(o.queued) > p.cost + static_cast<long>(p.queued))) ++worse;
        if (!o.ok) continue;
        ++planned;
        cost += o.cost;
        matching += o.matching;
        queued += o.queued;
        parked += o.parked;
        queuedPairs += o.queued > 0;
        if (o.matching > 0) ratios.push_back(static_cast<double>(o.cost) / static_cast<double>(o.matching));
      }
      const std::string name(planning::moveOrders()[k].name);
      if (name == planning::defaultMoveOrder().name && worse > 0) {
        result.failures.push_back("the default order is worse than the paper order on " + std::to_string(worse) + " " + setName + " pairs");
      }
      result.table.add({Cell::of(setName), Cell::of(name), Cell::integer(static_cast<long long>(planned)),
                        Cell::integer(static_cast<long long>(outcomes.size() - planned)),
                        Cell::number(matching > 0 ? static_cast<double>(cost) / static_cast<double>(matching) : 0, 3),
                        Cell::number(quantile(ratios, 0.5), 3), Cell::number(quantile(ratios, 0.9), 3),
                        Cell::number(ratios.empty() ? 0 : *std::max_element(ratios.begin(), ratios.end()), 3),
                        Cell::integer(static_cast<long long>(queuedPairs)), Cell::integer(static_cast<long long>(queued)),
                        Cell::integer(static_cast<long long>(parked)), Cell::integer(static_cast<long long>(worse))});
    }
  }
  result.table.note("ratios over the pairs planned with matching_cost > 0; queued = temporary stores retrieved later");
  return result;
}

}  // namespace trussmorph::bench
