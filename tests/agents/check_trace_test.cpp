#include <catch2/catch.hpp>

#include <algorithm>

#include "agents/start_positions.hpp"
#include "sim_fixtures.hpp"

using namespace trussmorph;
using namespace trussmorph::agents;
using namespace trussmorph::agents::testing;

namespace {

// A good multi-robot trace to corrupt.
const Trace& goodTrace() {
  static const Trace trace = [] {
    const CheckedRun run = simulateChecked(builtinPlan("G1", "G3"), 4, "window");
    requireGoodRun(run, builtinPlan("G1", "G3"));
    return run.result.trace;
  }();
  return trace;
}

std::size_t firstRow(const Trace& t, Action action, std::size_t from = 0) {
  for (std::size_t i = from; i < t.size(); ++i) {
    if (t[i].action == action) return i;
  }
  FAIL("no " << toString(action) << " row");
  return 0;
}

TraceCheck check(const Trace& t) { return checkTrace(t, builtinPlan("G1", "G3"), HingeTiming{}); }

}  // namespace

TEST_CASE("the checker accepts the executor's trace", "[check_trace]") {
  const TraceCheck c = check(goodTrace());
  INFO(c.violation);
  CHECK(c.ok);
  CHECK(c.robots == 4);
  CHECK(static_cast<long>(c.loadedHops) == builtinPlan("G1", "G3").summary.cost);
}

TEST_CASE("the checker rejects corrupted traces", "[check_trace]") {
  SECTION("a dropped translate") {
    Trace t = goodTrace();
    t.erase(t.begin() + static_cast<long>(firstRow(t, Action::translate)));
    CHECK_FALSE(check(t).ok);
  }
  SECTION("a dropped attach: the move never happens") {
    Trace t = goodTrace();
    const auto last = std::find_if(t.rbegin(), t.rend(), [](const TraceRow& r) { return r.action == Action::attach; });
    t.erase(std::next(last).base());
    const TraceCheck c = check(t);
    CHECK_FALSE(c.ok);
  }
  SECTION("swapped times: a robot acts before its previous action ended") {
    Trace t = goodTrace();
    const std::size_t i = firstRow(t, Action::translate);
    std::size_t j = i + 1;
    while (t[j].robot != t[i].robot) ++j;
    std::swap(t[i].start, t[j].start);
    std::swap(t[i].end, t[j].end);
    const TraceCheck c = check(t);
    CHECK_FALSE(c.ok);
    CHECK_THAT(c.violation, Catch::Contains("before the robot's previous action ended"));
  }
  SECTION("a grip of a bar that is not present") {
    Trace t = goodTrace();
    const std::size_t i = firstRow(t, Action::grip);
    t[i].a = planning::Node{50, 50, 0};
    t[i].b = planning::Node{51, 50, 0};
    const TraceCheck c = check(t);
    CHECK_FALSE(c.ok);
    CHECK_THAT(c.violation, Catch::Contains("not present"));
    REQUIRE(c.row);
    CHECK(*c.row == i);
  }
  SECTION("a detach of the wrong element") {
    Trace t = goodTrace();
    const std::size_t i = firstRow(t, Action::detach);
    t[i].element = *t[i].element + 1;
    CHECK_FALSE(check(t).ok);
  }
  SECTION("two robots on one bar") {
    Trace t = goodTrace();
    const std::size_t first = firstRow(t, Action::start);
    std::size_t second = firstRow(t, Action::start, first + 1);
    while (!t[second].a) second = firstRow(t, Action::start, second + 1);
    REQUIRE(t[first].a);
    t[second].a = t[first].a;
    t[second].b = t[first].b;
    const TraceCheck c = check(t);
    CHECK_FALSE(c.ok);
    CHECK_THAT(c.violation, Catch::Contains("already held or reserved by robot"));
  }
  SECTION("a missing start row") {
    Trace t = goodTrace();
    t.erase(t.begin());
    CHECK_THAT(check(t).violation, Catch::Contains("first row is not start"));
  }
  SECTION("an element carried off the plan's path") {
    Trace t = goodTrace();
    const std::size_t i = firstRow(t, Action::translate);
    for (std::size_t k = i; k < t.size(); ++k) {
      if (t[k].robot == t[i].robot && t[k].action == Action::translate && t[k].element) {
        t.erase(t.begin() + static_cast<long>(k));
        break;
      }
    }
    CHECK_FALSE(check(t).ok);
  }
  SECTION("a structure in two parts: the plan's source has a bar out of reach") {
    planning::Plan plan = builtinPlan("G1", "G3");
    plan.source.bars.push_back(bar({50, 50, 0}, {51, 50, 0}));
    const TraceCheck c = checkTrace(goodTrace(), plan, HingeTiming{});
    CHECK_FALSE(c.ok);
    CHECK_THAT(c.violation, Catch::Contains("the structure is disconnected after detaching element"));
    CHECK_THAT(c.violation, Catch::Contains("(2 components)"));
    REQUIRE(c.row);
    CHECK(*c.row == firstRow(goodTrace(), Action::detach));
  }
  SECTION("the detach moved before its step: the robot holds no neighbour") {
    Trace t = goodTrace();
    const std::size_t d = firstRow(t, Action::detach);
    TraceRow row = t[d];
    row.a = planning::Node{0, 0, 0};
    t[d] = row;
    CHECK_FALSE(check(t).ok);
  }
}

TEST_CASE("the checker rejects rows faster or slower than the timing model and the pose allow", "[check_trace]") {
  SECTION("a detach of 1 s instead of detach_s") {
    Trace t = goodTrace();
    const std::size_t d = firstRow(t, Action::detach);
    t[d].end = t[d].start + 1;
    const TraceCheck c = check(t);
    CHECK_FALSE(c.ok);
    CHECK_THAT(c.violation, Catch::Contains("lasts 1 s, the timing model gives 10 s for detach_s"));
    REQUIRE(c.row);
    CHECK(*c.row == d);
  }
  SECTION("a translate faster than the bar's length allows") {
    Trace t = goodTrace();
    const std::size_t i = firstRow(t, Action::translate);
    t[i].end = t[i].start + 0.5 * (t[i].end - t[i].start);
    CHECK_THAT(check(t).violation, Catch::Contains("for a translate along the bar"));
  }
  SECTION("a robot's last release made 1 s longer") {
    Trace t = goodTrace();
    std::size_t last = 0;
    for (std::size_t i = 0; i < t.size(); ++i) last = t[i].robot == 0 ? i : last;
    REQUIRE(t[last].action == Action::release);
    t[last].end += 1;
    CHECK_THAT(check(t).violation, Catch::Contains("the timing model gives 1.5 s for release_s"));
  }
  SECTION("a swing shortened") {
    Trace t = goodTrace();
    std::size_t i = firstRow(t, Action::step);
    while (t[i].end - t[i].start < 1) i = firstRow(t, Action::step, i + 1);
    t[i].end -= 0.5;
    CHECK_THAT(check(t).violation, Catch::Contains("for a swing of"));
  }
  SECTION("a step without the rotation it needs") {
    Trace t = goodTrace();
    const std::size_t i = firstRow(t, Action::rotate);
    t.erase(t.begin() + static_cast<long>(i));
    CHECK_THAT(check(t).violation, Catch::Contains("steps without the rotation of"));
  }
  SECTION("a translate timed as a bare roll, without straightening and the hand-over") {
    Trace t = goodTrace();
    std::size_t i = firstRow(t, Action::translate);
    const HingeTiming timing;
    const auto rolled = [&](const TraceRow& r) { return timing.rollSeconds(*planning::makeBar(*r.a, *r.b)); };
    t[i].end = t[i].start + rolled(t[i]);
    CHECK_THAT(check(t).violation, Catch::Contains("for a translate along the bar from a hinge of"));
  }
  SECTION("the rotation after a straight stretch dropped: the hinge axis was kept") {
    Trace t = goodTrace();
    // A rotate right after the robot's translate, which left it straight.
    std::optional<std::size_t> found;
    std::vector<Action> last(check(t).robots, Action::start);
    for (std::size_t i = 0; i < t.size() && !found; ++i) {
      if (t[i].action == Action::rotate && last[t[i].robot] == Action::translate) found = i;
      last[t[i].robot] = t[i].action;
    }
    REQUIRE(found);
    t.erase(t.begin() + static_cast<long>(*found));
    CHECK_THAT(check(t).violation, Catch::Contains("steps without the rotation of"));
  }
  SECTION("a trace checked against another timing model") {
    HingeTiming slower;
    slower.detach_s = 7;
    const TraceCheck c = checkTrace(goodTrace(), builtinPlan("G1", "G3"), slower);
    CHECK_THAT(c.violation, Catch::Contains("the timing model gives 7 s for detach_s"));
  }
  SECTION("without a timing model durations are not checked") {
    Trace t = goodTrace();
    const std::size_t d = firstRow(t, Action::detach);
    t[d].end = t[d].start + 1;
    CHECK(checkTrace(t, builtinPlan("G1", "G3"), std::nullopt).ok);
  }
}

TEST_CASE("the checker rejects two robot hinges at one node beyond node_capacity", "[check_trace]") {
  const planning::Plan& plan = builtinPlan("G1", "G3");
  Trace t = goodTrace();
  // Robot 1 starts on another ground bar at robot 0's start node: two hinges there at t = 0.
  const TraceRow& first = t[firstRow(t, Action::start)];
  REQUIRE(first.robot == 0);
  REQUIRE(first.a);
  std::optional<Bar> other;
  for (const Bar& b : plan.source.bars) {
    if (b != bar(*first.a, *first.b) && startNode(b) == *first.a) other = b;
  }
  REQUIRE(other);
  const std::size_t second = firstRow(t, Action::start, firstRow(t, Action::start) + 1);
  REQUIRE(t[second].robot == 1);
  t[second].a = *first.a;
  t[second].b = otherEnd(*other, *first.a);
  const TraceCheck c = check(t);
  CHECK_FALSE(c.ok);
  CHECK_THAT(c.violation, Catch::Contains("its hinge arrives at " + planning::toString(*first.a) +
                                          " where robot 0's already is (node_capacity 1)"));
  REQUIRE(c.row);
  CHECK(*c.row == second);
  // Without a timing model the node rule is not checked: the replay then fails elsewhere (robot
  // 1's later rows are not at that node), not at the start.
  const TraceCheck unchecked = checkTrace(t, plan, std::nullopt);
  CHECK_FALSE(unchecked.ok);
  CHECK(unchecked.row != c.row);
}

TEST_CASE("the checker rejects a detach that cuts off part of a structure that was whole", "[check_trace]") {
  // A cube with a pendant side: first a top side moves one hop, then the pendant turns up about
  // its inner end. The trace is good for that plan.
  planning::Structure source = unitCube();
  source.bars.push_back(bar({1, 1, 1}, {2, 1, 1}));
  const planning::Plan plan =
      handPlan(source, {oneHopMove(source),
                        move(source, bar({1, 1, 1}, {2, 1, 1}), bar({1, 1, 1}, {1, 1, 2}), {{1, 1, 1}})});
  const CheckedRun run = simulateChecked(plan, 1, "sequential");
  requireGoodRun(run, plan);
  // Checked against a source with one more bar hanging off the pendant's outer end, the structure
  // is whole through the first move and in two parts after the pendant's detach: the second
  // structural change, so the check that looks at the change alone must see it.
  planning::Plan longer = plan;
  longer.source.bars.push_back(bar({2, 1, 1}, {3, 1, 1}));
  const TraceCheck c = checkTrace(run.result.trace, longer, HingeTiming{});
  CHECK_FALSE(c.ok);
  CHECK_THAT(c.violation, Catch::Contains("the structure is disconnected after detaching element " +
                                          std::to_string(elementAt(source, bar({1, 1, 1}, {2, 1, 1})))));
  REQUIRE(c.row);
  const auto detaches = std::count_if(run.result.trace.begin(), run.result.trace.begin() + static_cast<long>(*c.row) + 1,
                                      [](const TraceRow& r) { return r.action == Action::detach; });
  CHECK(detaches == 2);
}
