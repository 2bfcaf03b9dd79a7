// The structural rule inside LiveStructure and the move order that obeys it (plan --structural).
// Every verdict is checked against a fresh mechanics::analyse of the bars a question is about, and
// every structural plan against checkStructural from scratch (a new analysis per step).
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "mechanics/analysis.hpp"
#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/live_structure.hpp"
#include "planning/move_orders.hpp"
#include "planning/planner.hpp"
#include "planning/structural_check.hpp"
#include "planning/structural_members.hpp"
#include "planning/structural_rule.hpp"

using namespace trussmorph::planning;
namespace mech = trussmorph::mechanics;

namespace {

struct Stored {
  Node node;
  BarType type;
};

// The verdict of a fresh analysis: none, mechanism or overloaded, as the rule defines it.
Breach::Kind freshVerdict(const std::vector<Bar>& bars, const std::vector<Stored>& stored, const mech::MechanicsChoice& c) {
  mech::LoadCase loads;
  for (const Stored& s : stored) loads.masses.push_back({toPoint(s.node), c.params.barMassKg(static_cast<int>(s.type))});
  const mech::Analysis a = mech::analyse(toMembers(bars), loads, c.params, c.model);
  if (a.mechanism) return Breach::Kind::mechanism;
  return a.maxUtilisation > 1 ? Breach::Kind::overloaded : Breach::Kind::none;
}

Breach::Kind structuralKind(const Breach& b) {
  return b.kind == Breach::Kind::mechanism || b.kind == Breach::Kind::overloaded ? b.kind : Breach::Kind::none;
}

mech::MechanicsChoice tightFrame() {
  mech::MechanicsChoice c;
  c.params.hub_moment_limit_nm = 0.05;  // low enough that some states of a small box are over it
  return c;
}

}  // namespace

TEST_CASE("with a structural rule a live structure's questions agree with a fresh analysis of their bars", "[structural]") {
  const Structure box = builtinStructure("G1").value();
  for (const mech::Model model : {mech::Model::pin, mech::Model::frame}) {
    mech::MechanicsChoice choice = tightFrame();
    choice.model = model;
    INFO(mech::toString(model));
    LiveStructure live(box.bars);
    for (std::size_t i = 0; i < box.bars.size(); ++i) live.add(i);
    StructuralRule rule(box.bars, choice);
    live.setStructuralRule(&rule);
    std::mt19937_64 rng(model == mech::Model::pin ? 3 : 4);
    std::vector<Stored> stored;
    std::size_t seen[3] = {0, 0, 0};  // none, mechanism, overloaded among the fresh verdicts
    for (int step = 0; step < 40; ++step) {
      const std::vector<Bar> now = live.bars();
      // withoutBar, withBar and withStored about a random present bar, absent bar and node.
      std::vector<std::size_t> present;
      std::vector<std::size_t> absent;
      for (std::size_t i = 0; i < box.bars.size(); ++i) (live.present(i) ? present : absent).push_back(i);
      const std::size_t bar = present[rng() % present.size()];
      std::vector<Bar> left;  // the bars without `bar`
      for (std::size_t i : present) {
        if (i != bar) left.push_back(box.bars[i]);
      }
      const Breach without = live.without(std::vector<std::size_t>{bar});
      const bool topological = without && structuralKind(without) == Breach::Kind::none;
      if (!topological) {
        const Breach::Kind fresh = freshVerdict(left, stored, choice);
        CHECK(structuralKind(without) == fresh);
        ++seen[fresh == Breach::Kind::none ? 0 : fresh == Breach::Kind::mechanism ? 1 : 2];
      }
      if (!absent.empty() && !without) {
        LiveStructure::Leaving leaving;
        leaving.bar = bar;
        leaving.type = typeOf(box.bars[bar]);
        const std::size_t to = absent[rng() % absent.size()];
        if (const Breach with = live.withBar(to, leaving); with.kind != Breach::Kind::barOff) {
          std::vector<Bar> after = left;
          after.push_back(box.bars[to]);
          CHECK(structuralKind(with) == freshVerdict(after, stored, choice));
        }
        const Node node = box.bars[present[rng() % present.size()]].a;
        if (const Breach storing = live.withStored(*live.findNode(node), BarType::diagonal, leaving);
            storing.kind != Breach::Kind::nodeOff) {
          std::vector<Stored> more = stored;
          more.push_back({node, BarType::diagonal});
          CHECK(structuralKind(storing) == freshVerdict(left, more, choice));
        }
      }
      // Walk on: remove a bar when the structure stays connected and grounded, else add one back;
      // now and then store an element at a node.
      if (step % 7 == 3) {
        const Node node = now[rng() % now.size()].b;
        live.store(*live.findNode(node), BarType::side);
        stored.push_back({node, BarType::side});
      } else if (!absent.empty() && (present.size() < box.bars.size() / 2 || rng() % 3 == 0)) {
        live.add(absent[rng() % absent.size()]);
      } else {
        live.remove(bar);
        const Breach b = live.check();
        if (b && structuralKind(b) == Breach::Kind::none) {
          live.add(bar);
          continue;
        }
      }
      if (const Breach b = live.check(); !b || structuralKind(b) != Breach::Kind::none) {
        CHECK(structuralKind(b) == freshVerdict(live.bars(), stored, choice));
      }
    }
    // The walk reached stands and at least one kind of breach, so both answers were compared.
    CHECK(seen[0] > 0);
    CHECK(seen[1] + seen[2] > 0);
  }
}

TEST_CASE("a dangling bar is a mechanism for the pin rule and stands for the frame rule", "[structural]") {
  // Two free nodes, each held by three bars of independent directions to the ground, then a bar
  // from one of them upwards.
  const std::vector<Bar> bars = {*makeBar({0, 0, 0}, {0, 0, 1}), *makeBar({1, 0, 0}, {0, 0, 1}), *makeBar({0, 1, 0}, {0, 0, 1}),
                                 *makeBar({1, 0, 0}, {1, 0, 1}), *makeBar({0, 0, 0}, {1, 0, 1}), *makeBar({1, 1, 0}, {1, 0, 1}),
                                 *makeBar({1, 0, 1}, {1, 0, 2})};
  for (const mech::Model model : {mech::Model::pin, mech::Model::frame}) {
    mech::MechanicsChoice choice;
    choice.model = model;
    LiveStructure live(bars);
    for (std::size_t i = 0; i < 6; ++i) live.add(i);
    StructuralRule rule(bars, choice);
    live.setStructuralRule(&rule);
    REQUIRE_FALSE(live.check());
    const Breach dangling = live.withBar(6, LiveStructure::Leaving{});
    if (model == mech::Model::pin) {
      CHECK(dangling.kind == Breach::Kind::mechanism);
      CHECK(live.node(dangling.at) == Node{1, 0, 2});
      CHECK(describe(live, dangling).find("mechanism (node (1,0,2)") != std::string::npos);
    } else {
      CHECK_FALSE(dangling);
    }
  }
}

TEST_CASE("every move order of G4 -> G6 under the structural rule keeps every state within the limits where a plain order overloads a bar",
          "[structural][order]") {
  const Structure source = builtinStructure("G4").value();
  const Structure target = builtinStructure("G6").value();
  const mech::MechanicsChoice frame;
  std::size_t overloadedPlain = 0;
  std::size_t planned = 0;
  for (const MoveOrderEntry& order : moveOrders()) {
    INFO(order.name);
    const PlanOutcome plain = plan(source, target, PlanOptions{&defaultMatcher(), &order, std::nullopt});
    if (plain.status == PlanStatus::ok) {
      overloadedPlain += checkStructural(plain.plan, planChanges(plain.plan), frame.params, frame.model, SolveReuse::scratch).overLimit > 0;
    }
    const PlanOutcome sound = plan(source, target, PlanOptions{&defaultMatcher(), &order, frame});
    if (sound.status != PlanStatus::ok) {
      CHECK(plain.status != PlanStatus::ok);  // on this pair only an order that refuses it plainly refuses under the rule
      continue;
    }
    ++planned;
    CHECK(checkPlan(sound.plan).ok);
    if (plain.status == PlanStatus::ok) CHECK(sound.plan.summary.matchingCost == plain.plan.summary.matchingCost);
    const StructuralReport after = checkStructural(sound.plan, planChanges(sound.plan), frame.params, frame.model, SolveReuse::scratch);
    CHECK(after.mechanisms == 0);
    CHECK(after.overLimit == 0);
    CHECK_FALSE(after.firstUnsound);
    CHECK(after.maxUtilisation <= 1);
  }
  CHECK(overloadedPlain > 0);  // the greedy order's plain plan has steps over the hub limit
  CHECK(planned >= 2);
}

TEST_CASE("random plans under a structural rule stand at every step or are refused naming the blocking element",
          "[structural][order]") {
  std::mt19937_64 rng(11);
  const char* pairs[][2] = {{"G1", "G3"}, {"G2", "G4"}, {"G3", "G5"}, {"G1", "G6"}, {"G4", "G5"}};
  std::size_t planned = 0;
  std::size_t refused = 0;
  for (const auto& pair : pairs) {
    for (const mech::Model model : {mech::Model::frame, mech::Model::pin}) {
      mech::MechanicsChoice choice;
      choice.model = model;
      choice.params.hub_moment_limit_nm = 0.5 + static_cast<double>(rng() % 100) / 10.0;
      INFO(pair[0] << " -> " << pair[1] << ", " << mech::toString(model) << ", hub limit " << choice.params.hub_moment_limit_nm);
      const PlanOutcome out = plan(builtinStructure(pair[0]).value(), builtinStructure(pair[1]).value(),
                                   PlanOptions{&defaultMatcher(), &defaultMoveOrder(), choice});
      if (out.status != PlanStatus::ok) {
        ++refused;
        CHECK(out.reason.find("first blocking element") != std::string::npos);
        continue;
      }
      ++planned;
      CHECK(checkPlan(out.plan).ok);
      const StructuralReport r = checkStructural(out.plan, planChanges(out.plan), choice.params, choice.model, SolveReuse::scratch);
      CHECK_FALSE(r.firstUnsound);
    }
  }
  CHECK(planned > 0);
  CHECK(refused > 0);
}

TEST_CASE("a cantilever over the hub limit is never attached: the structural order refuses naming the element and the bar",
          "[structural][order]") {
  // A column with an element lying on the ground beside it; the target puts the element on top of
  // the column as a cantilever, whose hub moment (0.25 kg x g x 0.15 m = 0.37 N m) is over a limit
  // of 0.2 N m, while the column alone, or with the element stored on its top, carries no moment.
  const Structure source{"column", {*makeBar({0, 0, 0}, {0, 0, 1}), *makeBar({0, 0, 0}, {1, 0, 0})}};
  const Structure target{"cantilever", {*makeBar({0, 0, 0}, {0, 0, 1}), *makeBar({0, 0, 1}, {1, 0, 1})}};
  mech::MechanicsChoice choice;
  choice.params.hub_moment_limit_nm = 0.2;
  const PlanOutcome plain = plan(source, target, PlanOptions{});
  REQUIRE(plain.status == PlanStatus::ok);
  CHECK(checkStructural(plain.plan, planChanges(plain.plan), choice.params, choice.model, SolveReuse::scratch).overLimit > 0);

  const PlanOutcome refused = plan(source, target, PlanOptions{&defaultMatcher(), &defaultMoveOrder(), choice});
  REQUIRE(refused.status == PlanStatus::infeasible);
  CHECK(refused.reason.find("first blocking element 1 (side)") != std::string::npos);
  CHECK(refused.reason.find("would be over its limits") != std::string::npos);
}
