#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <random>
#include <set>
#include <utility>

#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/planner.hpp"
#include "random_structures.hpp"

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

TEST_CASE("the checker counts a store that is later retrieved as queued and one never retrieved as parked") {
  // handPlan's post goes to the new corner post by way of a stop at the node (0,0,0).
  Plan p = handPlan();
  const Move direct = p.moves[0];
  p.moves = {Move{2, BarType::side, direct.from, Node{0, 0, 0}, {Node{1, 0, 0}, Node{0, 0, 0}}},
             Move{2, BarType::side, Node{0, 0, 0}, direct.to, {Node{0, 0, 0}}}};
  p.summary = PlanSummary{2, 1, 1, 1, 1, 0, 0, 0};
  const PlanCheck retrieved = checkPlan(p);
  INFO(retrieved.violation);
  REQUIRE(retrieved.ok);
  p.summary.queued = 0;
  REQUIRE_THAT(checkPlan(p).violation, Catch::Contains("summary.queued is 0 but the moves give 1"));
  // An L of three ground bars whose end bar is not wanted: it is stored at (1,0,0) and stays there.
  Plan parked;
  parked.source = Structure{"L", {bar({0, 0, 0}, {1, 0, 0}), bar({1, 0, 0}, {1, 1, 0}), bar({1, 1, 0}, {2, 1, 0})}};
  parked.target = Structure{"two", {bar({0, 0, 0}, {1, 0, 0}), bar({1, 0, 0}, {1, 1, 0})}};
  parked.moves = {Move{2, BarType::side, bar({1, 1, 0}, {2, 1, 0}), Node{1, 0, 0}, {Node{1, 1, 0}, Node{1, 0, 0}}}};
  parked.summary = PlanSummary{2, 1, 0, 1, 0, 1, 0, 1};
  const PlanCheck kept = checkPlan(parked);
  INFO(kept.violation);
  REQUIRE(kept.ok);
  parked.summary.parked = 0;
  REQUIRE_THAT(checkPlan(parked).violation, Catch::Contains("summary.parked is 0 but the moves give 1"));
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
  p.summary = PlanSummary{2, 1, 0, 0, 0, 1, 0, 1};
  REQUIRE_FALSE(checkPlan(p).ok);
  p.moves = {Move{2, BarType::side, bar({2, 0, 0}, {3, 0, 0}), Node{2, 0, 0}, {Node{2, 0, 0}}},
             Move{1, BarType::side, bar({1, 0, 0}, {2, 0, 0}), Node{1, 0, 0}, {Node{1, 0, 0}}}};
  p.target.bars = {bar({0, 0, 0}, {1, 0, 0})};
  p.summary = PlanSummary{1, 2, 0, 0, 0, 2, 0, 2};
  const PlanCheck c = checkPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE(c.move == 1u);
  REQUIRE_THAT(c.violation, Catch::Contains("stored at (2,0,0) is no longer on the structure"));
}

TEST_CASE("the checker rejects a detach that cuts off a part far from the detached bar") {
  // Two cubes joined by one ground bar: its ends both keep bars, and the far cube floats off.
  const Node cubes[] = {{0, 0, 0}, {2, 0, 0}};
  Plan p;
  p.source = fromCubes("dumbbell", cubes);
  const Bar link = bar({1, 0, 0}, {2, 0, 0});
  p.source.bars.push_back(link);
  p.target = p.source;
  p.target.bars.back() = bar({1, 0, 1}, {2, 0, 1});
  const std::size_t element = p.source.bars.size() - 1;
  p.moves = {Move{element, BarType::side, link, p.target.bars.back(), {Node{1, 0, 0}, Node{1, 0, 1}}}};
  const PlanCheck c = replayPlan(p);
  REQUIRE_FALSE(c.ok);
  REQUIRE(c.move == 0u);
  REQUIRE_THAT(c.violation, Catch::Contains("falls apart after detaching element " + std::to_string(element)));
}

TEST_CASE("the checker follows a long cycle around a detached bar, and sees the next cut") {
  // A ring of eight ground bars: one may go (the rest is a path), a second splits it.
  std::vector<Node> ring;
  for (int x = 0; x <= 2; ++x) ring.push_back({x, 0, 0});
  for (int y = 1; y <= 2; ++y) ring.push_back({2, y, 0});
  for (int x = 1; x >= 0; --x) ring.push_back({x, 2, 0});
  ring.push_back({0, 1, 0});
  Plan p;
  p.source.name = "ring";
  for (std::size_t i = 0; i < ring.size(); ++i) p.source.bars.push_back(bar(ring[i], ring[(i + 1) % ring.size()]));
  p.target = p.source;
  p.moves = {Move{0, BarType::side, p.source.bars[0], Node{0, 0, 0}, {Node{0, 0, 0}}}};
  REQUIRE(replayPlan(p).move == std::nullopt);
  p.moves.push_back(Move{4, BarType::side, p.source.bars[4], Node{2, 2, 0}, {Node{2, 2, 0}}});
  const PlanCheck c = replayPlan(p);
  REQUIRE(c.move == 1u);
  REQUIRE_THAT(c.violation, Catch::Contains("falls apart after detaching element 4 (2 components"));
}

namespace {

// Structure rules the slow way, independent of the checker: analyse() the present bars after
// every detach and attach, and look at every stored node and every single-node path. Returns the
// first move that breaks one, and whether it broke the structure (else a node off the structure).
std::optional<std::pair<std::size_t, bool>> firstBrokenMove(const Plan& p) {
  std::set<Bar> present(p.source.bars.begin(), p.source.bars.end());
  std::multiset<Node> stored;
  auto touched = [&](const Node& n) {
    return std::any_of(present.begin(), present.end(), [&](const Bar& b) { return touches(b, n); });
  };
  auto whole = [&] {
    const std::vector<Bar> bars(present.begin(), present.end());
    return analyse(bars).connectedAndGrounded() && std::all_of(stored.begin(), stored.end(), touched);
  };
  for (std::size_t i = 0; i < p.moves.size(); ++i) {
    const Move& m = p.moves[i];
    if (const Bar* from = std::get_if<Bar>(&m.from)) {
      present.erase(*from);
      if (!whole()) return std::make_pair(i, true);
    } else {
      stored.erase(stored.find(std::get<Node>(m.from)));
    }
    if (m.path.size() == 1 && !touched(m.path.front())) return std::make_pair(i, false);
    if (const Bar* to = std::get_if<Bar>(&m.to)) {
      present.insert(*to);
      if (!whole()) return std::make_pair(i, true);
    } else {
      stored.insert(std::get<Node>(m.to));
      if (!touched(std::get<Node>(m.to))) return std::make_pair(i, false);
    }
  }
  return std::nullopt;
}

// Random moves on a small structure that obey every rule but the structural ones: each element is
// parked at an end of its bar, retrieved, or attached at a free target bar of its type through a
// shared node. The target is the source plus every bar touching it.
Plan randomMoves(std::mt19937_64& rng, const Structure& source, std::size_t count) {
  Plan p;
  p.source = source;
  std::set<Bar> target(source.bars.begin(), source.bars.end());
  for (const Bar& b : source.bars) {
    for (const Node& n : {b.a, b.b}) {
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dz = -1; dz <= 1; ++dz) {
            const auto near = makeBar(n, Node{n.x + dx, n.y + dy, n.z + dz});
            if (near && near->a.z >= 0 && near->b.z >= 0) target.insert(*near);
          }
        }
      }
    }
  }
  p.target = Structure{"around", {target.begin(), target.end()}};
  std::vector<Location> where(source.bars.begin(), source.bars.end());
  std::set<Bar> taken(source.bars.begin(), source.bars.end());
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t e = rng() % where.size();
    const BarType type = typeOf(source.bars[e]);
    std::vector<Node> ends;
    if (const Bar* b = std::get_if<Bar>(&where[e])) {
      ends = {b->a, b->b};
    } else {
      ends = {std::get<Node>(where[e])};
    }
    const Node via = ends[rng() % ends.size()];
    std::vector<Location> choices;
    if (std::holds_alternative<Bar>(where[e])) choices.emplace_back(via);
    for (const Bar& t : target) {
      if (!taken.count(t) && typeOf(t) == type && touches(t, via)) choices.emplace_back(t);
    }
    if (choices.empty()) continue;
    const Location to = choices[rng() % choices.size()];
    if (const Bar* b = std::get_if<Bar>(&where[e])) taken.erase(*b);
    if (const Bar* t = std::get_if<Bar>(&to)) taken.insert(*t);
    p.moves.push_back(Move{e, type, where[e], to, {via}});
    where[e] = to;
  }
  return p;
}

}  // namespace

TEST_CASE("the checker finds the first broken structure rule exactly where a full analysis does") {
  std::mt19937_64 rng(2024);
  std::size_t broken = 0;
  std::size_t offNode = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Structure source = trial % 2 == 0 ? testing::randomBarStructure(rng, testing::pick(rng, 3, 14), 2)
                                            : testing::randomDiagonalPolycube(rng, testing::pick(rng, 1, 5), 2);
    const Plan p = randomMoves(rng, source, static_cast<std::size_t>(testing::pick(rng, 1, 30)));
    const auto expected = firstBrokenMove(p);
    const PlanCheck c = replayPlan(p);
    INFO("trial " << trial << ": " << c.violation);
    if (!expected) {
      REQUIRE(c.move == std::nullopt);
      continue;
    }
    REQUIRE(c.move == expected->first);
    if (expected->second) {
      ++broken;
      const bool structural = c.violation.find("falls apart") != std::string::npos ||
                              c.violation.find("leaves the ground") != std::string::npos ||
                              c.violation.find("is empty") != std::string::npos ||
                              c.violation.find("is no longer on the structure") != std::string::npos;
      REQUIRE(structural);
    } else {
      ++offNode;
      REQUIRE_THAT(c.violation, Catch::Contains("is not on the structure"));
    }
  }
  REQUIRE(broken > 100);
  REQUIRE(offNode > 10);
}
