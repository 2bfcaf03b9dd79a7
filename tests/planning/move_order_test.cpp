#include <catch2/catch.hpp>

#include <random>
#include <string>

#include "brute_force_matcher.hpp"
#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/generate.hpp"
#include "planning/move_orders.hpp"
#include "planning/order_state.hpp"
#include "planning/planner.hpp"
#include "planning/structure_io.hpp"
#include "random_structures.hpp"
#include "tests/registry_checks.hpp"
#include "theorem2.hpp"

using namespace trussmorph::planning;

namespace {

const std::string kOrders = std::string(TRUSSMORPH_TEST_DATA) + "/orders/";

const MoveOrderEntry& paperOrder() { return *findMoveOrder("paper"); }

// The matching an order carries out, and the order's outcome on it.
struct Ordered {
  Matching matching;
  OrderOutcome outcome;
};

Ordered orderPair(const Structure& source, const Structure& target, const MoveOrderEntry& order) {
  const std::optional<Matching> m = match(source, target, defaultMatcher());
  REQUIRE(m);
  Ordered o{withStableLeftovers(source, *m), {}};
  o.outcome = order.make()->order(source, o.matching, std::nullopt);
  return o;
}

// A plan of the pair by `order` that checkPlan accepts.
Plan checkedPlan(const Structure& source, const Structure& target, const MoveOrderEntry& order) {
  const PlanOutcome out = plan(source, target, PlanOptions{&defaultMatcher(), &order, std::nullopt});
  INFO(out.reason);
  REQUIRE(out.status == PlanStatus::ok);
  const PlanCheck check = checkPlan(out.plan);
  INFO(check.violation);
  REQUIRE(check.ok);
  return out.plan;
}

long hopsPlusQueued(const PlanSummary& s) { return s.cost + static_cast<long>(s.queued); }

}  // namespace

TEST_CASE("the move-order registry is well formed and plan uses its first entry unless told") {
  trussmorph::testing::requireWellFormedRegistry(moveOrders(), [](std::string_view n) { return findMoveOrder(n); });
  CHECK(PlanOptions{}.order == &defaultMoveOrder());
  CHECK(&defaultMoveOrder() == &moveOrders().front());
  CHECK(defaultMoveOrder().name == "default");
}

TEST_CASE("the paper order exchanges targets with a same-type element whose path runs over the picked one and splices the paths") {
  // Figures 6-7 of the paper on a line of ground bars n0..n5: elements A = n0-n1 and B = n1-n2,
  // kept K = n2-n3, targets T1 = n3-n4 and T2 = n4-n5. The matching A->T2, B->T1 is optimal (4
  // hops, as is A->T1, B->T2); A's path n1-n2-n3-n4 runs over B. Only T1 touches the structure,
  // so B is picked; it lies on A's path and has A's type: they exchange targets, B's path becomes
  // the rest of A's (n2-n3-n4) and A's runs up to B, over it and on along B's (n1-n2-n3). A, on no
  // other path now, moves first; then B, whose target T2 now touches T1.
  // A bypass n1-(1,1,0)-(2,1,0)-n2 (kept, 3 hops) lets B leave without cutting A off and is no
  // shortcut for any path.
  const Node n[] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}, {1, 1, 0}, {2, 1, 0}};
  const auto bar = [&](int a, int b) { return *makeBar(n[a], n[b]); };
  const Structure source{"line", {bar(0, 1), bar(1, 2), bar(2, 3), bar(1, 6), bar(6, 7), bar(7, 2)}};
  const Structure target{"line-moved", {bar(2, 3), bar(3, 4), bar(4, 5), bar(1, 6), bar(6, 7), bar(7, 2)}};
  Matching matching;
  matching.placed = target;
  matching.kept = {2, 3, 4, 5};
  matching.pairs = {{0, 2}, {1, 1}};
  matching.cost = 4;
  const OrderOutcome o = paperOrder().make()->order(source, matching, std::nullopt);
  INFO(o.reason);
  REQUIRE(o.ok);
  CHECK(o.exchanges == 1);
  REQUIRE(o.moves.size() == 2);
  CHECK(o.moves[0].element == 0);
  CHECK(o.moves[0].to == Location{bar(3, 4)});
  CHECK(o.moves[0].path == std::vector<Node>{n[1], n[2], n[3]});
  CHECK(o.moves[1].element == 1);
  CHECK(o.moves[1].to == Location{bar(4, 5)});
  CHECK(o.moves[1].path == std::vector<Node>{n[2], n[3], n[4]});
  Plan p;
  p.source = source;
  p.target = target;
  p.moves = o.moves;
  p.summary.matchingCost = matching.cost;
  const PlanCheck replay = replayPlan(p);
  INFO(replay.violation);
  REQUIRE(replay.ok);
  CHECK(replay.observed.cost == matching.cost);
  CHECK(replay.observed.queued == 0);
}

TEST_CASE("the paper order queues an element on its way and retrieves it later at the matching's cost") {
  // Found by a search over small random pairs (docs/decisions.md, #11): the deepest predecessor of
  // the picked element cannot reach its target yet, so it waits at the farthest node its path
  // reaches and goes on once the target touches the structure.
  const Structure source = loadStructure(kOrders + "queue-source.json");
  const Structure target = loadStructure(kOrders + "queue-target.json");
  const Plan p = checkedPlan(source, target, paperOrder());
  CHECK(p.summary.queued == 1);
  CHECK(p.summary.parked == 0);
  CHECK(p.summary.cost == p.summary.matchingCost);
  std::size_t stores = 0;
  std::size_t retrieves = 0;
  for (const Move& m : p.moves) {
    stores += std::holds_alternative<Node>(m.to);
    retrieves += std::holds_alternative<Node>(m.from);
  }
  CHECK(stores == 1);
  CHECK(retrieves == 1);
  const Plan d = checkedPlan(source, target, defaultMoveOrder());
  CHECK(hopsPlusQueued(d.summary) <= hopsPlusQueued(p.summary));
}

TEST_CASE("Theorem 2 fails: in an optimal matching every moving element can lie on another's every shortest path") {
  // Every shortest path of each moving element in G1 u G2 runs over another moving element's bar
  // (checked here with a breadth-first search per element and bar, not by the order), the
  // matching is optimal (the brute force agrees) and its two elements differ in type, so no
  // exchange can break the cycle: the paper order refuses, naming it.
  const Structure source = loadStructure(kOrders + "theorem2-source.json");
  const Structure target = loadStructure(kOrders + "theorem2-target.json");
  const std::optional<Matching> m = match(source, target, defaultMatcher());
  REQUIRE(m);
  const auto reference = trussmorph::planning::testing::bruteForceMatch(source, target, 12);
  REQUIRE(reference);
  CHECK(m->cost == reference->cost);
  const Matching stable = withStableLeftovers(source, *m);
  const std::vector<char> forced = trussmorph::planning::testing::forcedOnAnotherPath(source, stable);
  REQUIRE(forced.size() >= 2);
  for (char f : forced) CHECK(f);
  const PlanOutcome out = plan(source, target, PlanOptions{&defaultMatcher(), &paperOrder(), std::nullopt});
  REQUIRE(out.status == PlanStatus::infeasible);
  CHECK_THAT(out.reason, Catch::Contains("paper order") && Catch::Contains("cycle"));
}

TEST_CASE("the paper order plans the built-in pairs it does not refuse within the cost of its matching and names why it refuses") {
  const auto names = builtinNames();
  int planned = 0;
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b) {
      INFO(names[a] << " -> " << names[b]);
      const Structure source = *builtinStructure(names[a]);
      const Structure target = *builtinStructure(names[b]);
      const PlanOutcome out = plan(source, target, PlanOptions{&defaultMatcher(), &paperOrder(), std::nullopt});
      if (out.status != PlanStatus::ok) {
        CHECK_THAT(out.reason, Catch::StartsWith("paper order: no element can advance"));
        continue;
      }
      ++planned;
      const PlanCheck check = checkPlan(out.plan);
      INFO(check.violation);
      REQUIRE(check.ok);
      // Exchanges and splices never lengthen the paths, a queue splits one: the moves travel at
      // most the paths of the matching the order carries out.
      CHECK(out.plan.summary.cost <= orderPair(source, target, paperOrder()).matching.cost);
    }
  }
  CHECK(planned >= 8);
}

TEST_CASE("on 320 random pairs the default order plans whatever the paper order plans and never with more hops plus queued moves") {
  std::mt19937_64 rng(11);
  int compared = 0;
  int larger = 0;
  int smaller = 0;
  for (int trial = 0; trial < 320; ++trial) {
    const bool bars = trial % 2 == 0;
    const Structure source = bars ? trussmorph::planning::testing::randomBarStructure(rng, 3 + static_cast<int>(rng() % 9), 2)
                                  : generateRandomPolycube(1 + static_cast<int>(rng() % 3), rng());
    const Structure target = bars ? trussmorph::planning::testing::randomBarStructure(rng, 3 + static_cast<int>(rng() % 9), 2)
                                  : trussmorph::planning::testing::randomDiagonalPolycube(rng, 1 + static_cast<int>(rng() % 3), 2);
    INFO("trial " << trial);
    larger += source.bars.size() > target.bars.size();
    smaller += source.bars.size() < target.bars.size();
    const PlanOutcome paper = plan(source, target, PlanOptions{&defaultMatcher(), &paperOrder(), std::nullopt});
    const PlanOutcome chosen = plan(source, target, PlanOptions{});
    if (chosen.status == PlanStatus::ok) REQUIRE(checkPlan(chosen.plan).ok);
    if (paper.status != PlanStatus::ok) continue;
    REQUIRE(checkPlan(paper.plan).ok);
    REQUIRE(chosen.status == PlanStatus::ok);
    CHECK(hopsPlusQueued(chosen.plan.summary) <= hopsPlusQueued(paper.plan.summary));
    ++compared;
  }
  CHECK(compared >= 200);
  CHECK(larger >= 40);
  CHECK(smaller >= 40);
}
