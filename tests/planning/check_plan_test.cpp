#include <catch2/catch.hpp>

#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/planner.hpp"

using namespace trussmorph::planning;

namespace {

Plan goodPlan(const char* from = "G2", const char* to = "G6") {
  const PlanOutcome out = plan(*builtinStructure(from), *builtinStructure(to));
  REQUIRE(out.status == PlanStatus::ok);
  REQUIRE(checkPlan(out.plan).ok);
  REQUIRE(out.plan.moves.size() > 3);
  return out.plan;
}

Bar bar(Node a, Node b) { return *makeBar(a, b); }

// A tiny hand-made world: an L of two ground bars and a post standing on the corner.
Plan handPlan() {
  Plan p;
  p.source = Structure{"L", {bar({0, 0, 0}, {1, 0, 0}), bar({1, 0, 0}, {1, 1, 0}), bar({1, 0, 0}, {1, 0, 1})}};
  p.target = Structure{"L2", {bar({0, 0, 0}, {1, 0, 0}), bar({1, 0, 0}, {1, 1, 0}), bar({0, 0, 0}, {0, 0, 1})}};
  Move m;
  m.element = 2;
  m.type = BarType::side;
  m.from = bar({1, 0, 0}, {1, 0, 1});
  m.to = bar({0, 0, 0}, {0, 0, 1});
  m.path = {Node{1, 0, 0}, Node{0, 0, 0}};
  p.moves = {m};
  p.summary = PlanSummary{2, 1, 1, 1, 0, 0, 0};
  return p;
}

}  // namespace

TEST_CASE("the checker accepts a correct hand-made plan") {
  const PlanCheck c = checkPlan(handPlan());
  INFO(c.violation);
  REQUIRE(c.ok);
}

TEST_CASE("the checker rejects a path through a bar that is not present") {
  Plan p = goodPlan();
  Move& m = p.moves[2];
  m.path.insert(m.path.begin() + 1, Node{40, 40, 0});
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE(c.move == 2u);
  REQUIRE_THAT(c.violation, Catch::Contains("no bar is present"));
}

TEST_CASE("the checker rejects a path that travels over the carried element itself") {
  Plan p = handPlan();
  p.moves[0].path = {Node{1, 0, 1}, Node{1, 0, 0}, Node{0, 0, 0}};
  p.summary.cost = 2;
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE_THAT(c.violation, Catch::Contains("no bar is present"));
}

TEST_CASE("a plan never detaches a bridge bar") {
  Plan p = handPlan();
  // Move the middle ground bar instead: the bar (0,0,0)-(1,0,0) would float away.
  p.source.bars = {bar({0, 0, 0}, {1, 0, 0}), bar({1, 0, 0}, {2, 0, 0}), bar({2, 0, 0}, {3, 0, 0})};
  p.target.bars = {bar({0, 0, 0}, {1, 0, 0}), bar({1, 0, 0}, {2, 0, 0}), bar({2, 0, 0}, {2, 1, 0})};
  p.moves[0] = Move{1, BarType::side, bar({1, 0, 0}, {2, 0, 0}), bar({2, 0, 0}, {2, 1, 0}), {Node{2, 0, 0}}};
  p.summary = PlanSummary{2, 1, 1, 1, 0, 0, 0};
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE_THAT(c.violation, Catch::Contains("falls apart after detaching element 1"));
}

TEST_CASE("the checker rejects a plan whose target is not grounded") {
  Plan p;
  p.source = Structure{"post", {bar({0, 0, 0}, {0, 0, 1}), bar({0, 0, 1}, {1, 0, 1})}};
  p.target = Structure{"hang", {bar({0, 0, 1}, {1, 0, 1}), bar({1, 0, 1}, {1, 0, 2})}};
  p.summary = PlanSummary{1, 0, 0, 0, 0, 1, 1};
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE_THAT(c.violation, Catch::Contains("the target is not a connected, grounded structure"));
}

TEST_CASE("the checker rejects a detach that lifts the structure off the ground") {
  Plan p;
  p.source = Structure{"post", {bar({0, 0, 0}, {0, 0, 1}), bar({0, 0, 1}, {1, 0, 1})}};
  p.target = Structure{"arch", {bar({0, 0, 1}, {1, 0, 1}), bar({1, 0, 1}, {1, 0, 0})}};
  p.moves = {Move{0, BarType::side, bar({0, 0, 0}, {0, 0, 1}), bar({1, 0, 0}, {1, 0, 1}),
                  {Node{0, 0, 1}, Node{1, 0, 1}}}};
  p.summary = PlanSummary{1, 1, 1, 1, 0, 0, 0};
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE(c.move == 0u);
  REQUIRE_THAT(c.violation, Catch::Contains("leaves the ground after detaching element 0"));
}

TEST_CASE("the checker rejects a dropped move") {
  Plan p = goodPlan();
  p.moves.erase(p.moves.begin());
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
}

TEST_CASE("the checker rejects a move of an element that is somewhere else") {
  Plan p = goodPlan();
  p.moves[1].element = p.moves[0].element;
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE(c.move.has_value());
}

TEST_CASE("the checker rejects an attach at a bar that is not in the target") {
  Plan p = handPlan();
  p.moves[0].to = bar({0, 0, 0}, {0, 1, 0});
  p.moves[0].path = {Node{1, 0, 0}, Node{0, 0, 0}};
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE_THAT(c.violation, Catch::Contains("is not a target bar"));
}

TEST_CASE("the checker rejects an element attached at a location of another type") {
  Plan p = handPlan();
  p.target.bars[2] = bar({0, 0, 0}, {0, 1, 1});
  p.moves[0].to = bar({0, 0, 0}, {0, 1, 1});
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE_THAT(c.violation, Catch::Contains("is not a side location"));
}

TEST_CASE("the checker rejects a summary that misreports the cost or the counts") {
  const Plan good = goodPlan();
  Plan cost = good;
  cost.summary.cost += 1;
  REQUIRE_THAT(checkPlan(cost).violation, Catch::Contains("summary.cost"));
  Plan moving = good;
  moving.summary.moving -= 1;
  REQUIRE_THAT(checkPlan(moving).violation, Catch::Contains("summary.moving"));
  Plan optimum = good;
  optimum.summary.matchingCost = good.summary.cost + 1;
  REQUIRE_THAT(checkPlan(optimum).violation, Catch::Contains("below matching_cost"));
}

TEST_CASE("the checker rejects a plan that ends with a target left empty while an element idles") {
  Plan p = handPlan();
  p.moves.clear();
  p.summary = PlanSummary{2, 0, 0, 0, 0, 1, 1};
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE_THAT(c.violation, Catch::Contains("target bar(s) stay empty"));
}

TEST_CASE("the checker rejects an element stored on a node that later leaves the structure") {
  Plan p;
  p.source = Structure{"three", {bar({0, 0, 0}, {1, 0, 0}), bar({1, 0, 0}, {2, 0, 0}), bar({2, 0, 0}, {3, 0, 0})}};
  p.target = Structure{"two", {bar({0, 0, 0}, {1, 0, 0}), bar({1, 0, 0}, {2, 0, 0})}};
  p.moves = {Move{1, BarType::side, bar({1, 0, 0}, {2, 0, 0}), Node{1, 0, 0}, {Node{1, 0, 0}}}};
  // Storing is fine only if the rest stays connected: it does not, the checker must say so first.
  p.summary = PlanSummary{2, 1, 0, 0, 1, 1, 0};
  REQUIRE_FALSE(checkPlan(p).ok);
  p.moves = {Move{2, BarType::side, bar({2, 0, 0}, {3, 0, 0}), Node{2, 0, 0}, {Node{2, 0, 0}}},
             Move{1, BarType::side, bar({1, 0, 0}, {2, 0, 0}), Node{1, 0, 0}, {Node{1, 0, 0}}}};
  p.target.bars = {bar({0, 0, 0}, {1, 0, 0})};
  p.summary = PlanSummary{1, 2, 0, 0, 2, 2, 0};
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE(c.move == 1u);
  REQUIRE_THAT(c.violation, Catch::Contains("stored at (2,0,0) is no longer on the structure"));
}
