#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <span>
#include <string>
#include <utility>

#include "agents/bar_index.hpp"
#include "agents/dispatch_policies.hpp"
#include "agents/dispatch_policy.hpp"
#include "agents/robot_count.hpp"
#include "agents/start_positions.hpp"
#include "agents/task.hpp"
#include "planning/generate.hpp"
#include "planning/planner.hpp"
#include "sim_fixtures.hpp"

using namespace trussmorph;
using namespace trussmorph::agents;
using namespace trussmorph::agents::testing;

namespace {

// Each move's interval in a trace: from the grip before its detach (or its retrieve) to the end
// of its attach (or store); the k-th pick-up of an element is its k-th move in plan order.
struct Interval {
  double start = 0;
  double end = 0;
  std::size_t robot = 0;
};
std::vector<Interval> moveIntervals(const Trace& trace, const planning::Plan& plan) {
  std::map<std::size_t, std::vector<std::size_t>> byElement;
  for (std::size_t m = plan.moves.size(); m-- > 0;) byElement[plan.moves[m].element].push_back(m);
  std::vector<Interval> out(plan.moves.size());
  std::map<std::size_t, double> lastStart;   // robot -> start of its previous row
  std::map<std::size_t, std::size_t> carrying;  // robot -> move
  for (const TraceRow& r : trace) {
    if (r.action == Action::detach || r.action == Action::retrieve) {
      std::vector<std::size_t>& left = byElement[*r.element];
      REQUIRE(!left.empty());
      const std::size_t m = left.back();
      left.pop_back();
      carrying[r.robot] = m;
      out[m].start = r.action == Action::detach ? lastStart[r.robot] : r.start;
      out[m].robot = r.robot;
    }
    if (r.action == Action::attach || r.action == Action::store) out[carrying.at(r.robot)].end = r.end;
    lastStart[r.robot] = r.start;
  }
  return out;
}

// Plain recompute of the order the policy must respect: i before j (i < j in plan order) when
// they depend on each other (dependency(): same element, or a bar location one removes or fills
// that the other removes, fills or travels over). The structure's soundness, the other half of
// admission, is what checkTrace replays.
std::vector<std::pair<std::size_t, std::size_t>> plainOrder(const planning::Plan& plan) {
  const BarIndex index(plan);
  const std::vector<Task> tasks = tasksFromPlan(plan, index);
  std::vector<std::pair<std::size_t, std::size_t>> before;
  for (std::size_t j = 0; j < tasks.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if (dependency(tasks[i], tasks[j])) before.emplace_back(i, j);
    }
  }
  return before;
}

void requireRespectsOrder(const CheckedRun& run, const planning::Plan& plan) {
  const std::vector<Interval> intervals = moveIntervals(run.result.trace, plan);
  for (const auto& [i, j] : plainOrder(plan)) {
    INFO("move " << i << " ends at " << intervals[i].end << " s, move " << j << " starts at " << intervals[j].start);
    REQUIRE(intervals[j].start >= intervals[i].end - 1e-9);
  }
}

// critical-path with Assignment::stepOff switched off, for comparison.
class WithoutStepOff final : public DispatchPolicy {
 public:
  Assignment prepare(const DispatchSetup& setup) override {
    Assignment a = inner_->prepare(setup);
    a.stepOff = false;
    return a;
  }
  std::size_t lookahead(std::size_t robots) const override { return inner_->lookahead(robots); }
  std::vector<const Task*> offer(std::span<const Task> tasks, std::span<const char> started, std::size_t first,
                                 std::size_t robots) const override {
    return inner_->offer(tasks, started, first, robots);
  }
  std::string admission(const Task& move, std::span<const Pending> pending,
                        planning::RemovalSeries& structure) const override {
    return inner_->admission(move, pending, structure);
  }
  void prioritize(std::vector<const Task*>& moves) const override { inner_->prioritize(moves); }
  void finished(const Task& move) override { inner_->finished(move); }
  bool predecessorsDone(const Task& move) const override { return inner_->predecessorsDone(move); }

 private:
  std::unique_ptr<DispatchPolicy> inner_ = findDispatchPolicy("critical-path")->make();
};

std::unique_ptr<DispatchPolicy> makeWithoutStepOff() { return std::make_unique<WithoutStepOff>(); }
const DispatchPolicyEntry withoutStepOff{"critical-path-without-step-off", "for comparison", makeWithoutStepOff};

}  // namespace

TEST_CASE("critical-path: on random pairs and robot counts every move starts after the earlier moves it depends on, above the lower bound",
          "[critical_path][property]") {
  std::mt19937_64 rng(31);
  int runs = 0;
  for (int attempt = 0; runs < 20 && attempt < 200; ++attempt) {
    const auto [source, target] = randomPair(rng, attempt);
    const planning::PlanOutcome out = planning::plan(source, target);
    if (out.status != planning::PlanStatus::ok || out.plan.moves.size() < 2) continue;
    const int k = std::uniform_int_distribution<int>(1, 24)(rng);
    INFO("attempt " << attempt << " K=" << k);
    const CheckedRun run = simulateChecked(out.plan, k, "critical-path", rng());
    requireGoodRun(run, out.plan);
    requireRespectsOrder(run, out.plan);
    CHECK(run.result.makespan >= run.result.bound.seconds - 1e-9);
    ++runs;
  }
  CHECK(runs == 20);
}

TEST_CASE("critical-path with one robot takes the moves in plan order, with more by chain", "[critical_path][builtin]") {
  // The order moves start in, by the grip before each detach.
  const auto startOrder = [](const planning::Plan& plan, const CheckedRun& run) {
    const std::vector<Interval> intervals = moveIntervals(run.result.trace, plan);
    std::vector<std::size_t> order(plan.moves.size());
    for (std::size_t m = 0; m < order.size(); ++m) order[m] = m;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return intervals[a].start < intervals[b].start; });
    return order;
  };
  for (const auto& [s, t] : std::vector<std::pair<std::string, std::string>>{{"G1", "G4"}, {"G2", "G6"}, {"G4", "G5"}}) {
    const planning::Plan& plan = builtinPlan(s, t);
    INFO(s << "->" << t);
    const CheckedRun one = simulateChecked(plan, 1, "critical-path");
    requireGoodRun(one, plan);
    const std::vector<std::size_t> order = startOrder(plan, one);
    CHECK(std::is_sorted(order.begin(), order.end()));
    CHECK(static_cast<long>(one.check.loadedHops) == plan.summary.cost);
    const CheckedRun four = simulateChecked(plan, 4, "critical-path");
    requireGoodRun(four, plan);
    const std::vector<std::size_t> byChain = startOrder(plan, four);
    CHECK_FALSE(std::is_sorted(byChain.begin(), byChain.end()));
  }
}

TEST_CASE("critical-path keeps a robot that cannot help in the depot", "[critical_path]") {
  // One move: the graph can never run two at once, so of four robots only one works. With the
  // default spread the other three start in the depot and never act; from a start file that
  // puts them on the structure they climb down at once.
  const planning::Structure cube = unitCube();
  const planning::Plan plan = handPlan(cube, {oneHopMove(cube)});
  const CheckedRun run = simulateChecked(plan, 4, "critical-path");
  requireGoodRun(run, plan);
  for (std::size_t robot = 1; robot < 4; ++robot) {
    INFO("robot " << robot);
    std::vector<TraceRow> rows;
    for (const TraceRow& r : run.result.trace) {
      if (r.robot == robot) rows.push_back(r);
    }
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].action == Action::start);
    CHECK_FALSE(rows[0].a.has_value());
  }
  SimOptions options;
  options.robots = 4;
  options.starts = defaultStartPositions(plan.source, 4, 0);
  REQUIRE(std::count_if(options.starts->begin(), options.starts->end(), [](const auto& s) { return s.has_value(); }) == 4);
  const SimResult placed = simulate(plan, options);
  REQUIRE(placed.status == SimStatus::completed);
  REQUIRE(checkTrace(placed.trace, plan, options.timing).ok);
  std::set<std::size_t> working;
  std::map<std::size_t, double> leftAt;
  for (const TraceRow& r : placed.trace) {
    if (r.action == Action::detach) working.insert(r.robot);
    if (r.action == Action::release) leftAt[r.robot] = r.end;
  }
  CHECK(working == std::set<std::size_t>{0});
  for (std::size_t robot = 1; robot < 4; ++robot) {
    INFO("robot " << robot);
    REQUIRE(leftAt.count(robot) == 1);
    CHECK(leftAt[robot] <= HingeTiming{}.release_s + 1e-9);
  }
}

TEST_CASE("critical-path counts no robot for a move whose hinge node another move needs at the same time",
          "[critical_path]") {
  // Two independent moves on a unit cube, both with a hinge at (1,0,1): the top side carried
  // there and attached, and the top diagonal from there detached and attached again there. The
  // plan's graph lets them run together, but two robot hinges cannot be at one node, so the
  // estimate puts one robot to work and the second stays in the depot.
  const planning::Structure cube = unitCube();
  const planning::Move diagonal =
      move(cube, bar({0, 1, 1}, {1, 0, 1}), bar({1, 0, 1}, {2, 0, 0}), {{1, 0, 1}});
  const planning::Plan plan = handPlan(cube, {oneHopMove(cube), diagonal});
  const CheckedRun run = simulateChecked(plan, 2, "critical-path");
  requireGoodRun(run, plan);
  for (const TraceRow& r : run.result.trace) {
    if (r.robot == 1) CHECK(r.action == Action::start);
  }
}

TEST_CASE("critical-path puts to work only the robots its estimate finds helpful, and the others change nothing",
          "[critical_path]") {
  // G1 -> G6: 18 moves, of which the estimate finds about half worth a robot. With one robot
  // more, 16 and 32 robots the same ones work, and exactly as that many robots alone do (their
  // rows, the makespan), whatever the seed: the benched robots start in the depot and never
  // touch anything (when they started on the structure and climbed down, K = 16 differed).
  const planning::Plan& plan = builtinPlan("G1", "G6");
  const auto rowsOf = [](const Trace& trace, std::size_t robots) {
    Trace rows;
    for (const TraceRow& r : trace) {
      if (r.robot < robots) rows.push_back(r);
    }
    return rows;
  };
  for (std::uint64_t seed : {0u, 3u}) {
    INFO("seed " << seed);
    const CheckedRun thirtyTwo = simulateChecked(plan, 32, "critical-path", seed);
    requireGoodRun(thirtyTwo, plan);
    std::set<std::size_t> used;  // the robots that carry an element; the others only start
    for (const TraceRow& r : thirtyTwo.result.trace) {
      if (r.action == Action::detach || r.action == Action::retrieve) used.insert(r.robot);
    }
    for (const TraceRow& r : thirtyTwo.result.trace) {
      if (!used.count(r.robot)) CHECK(r.action == Action::start);
    }
    REQUIRE(used.size() > 1);
    REQUIRE(used.size() < 16);
    CHECK(*used.rbegin() == used.size() - 1);  // robots 0 .. used - 1
    const int alone = static_cast<int>(used.size());
    const CheckedRun few = simulateChecked(plan, alone, "critical-path", seed);
    requireGoodRun(few, plan);
    for (int k : {alone + 1, 16}) {
      INFO("K = " << k);
      const CheckedRun more = simulateChecked(plan, k, "critical-path", seed);
      requireGoodRun(more, plan);
      CHECK(more.result.makespan == few.result.makespan);
      CHECK(rowsOf(more.result.trace, used.size()) == few.result.trace);
    }
    CHECK(thirtyTwo.result.makespan == few.result.makespan);
    CHECK(rowsOf(thirtyTwo.result.trace, used.size()) == few.result.trace);
  }
}

TEST_CASE("the checker rejects a critical-path trace with a shortened detach or two hinges at one node",
          "[critical_path][check_trace]") {
  const planning::Plan& plan = builtinPlan("G1", "G4");
  const CheckedRun run = simulateChecked(plan, 8, "critical-path");
  requireGoodRun(run, plan);
  SECTION("a detach of 1 s") {
    Trace t = run.result.trace;
    const auto d = std::find_if(t.begin(), t.end(), [](const TraceRow& r) { return r.action == Action::detach; });
    REQUIRE(d != t.end());
    d->end = d->start + 1;
    CHECK_THAT(checkTrace(t, plan, HingeTiming{}).violation, Catch::Contains("lasts 1 s"));
  }
  SECTION("a second robot starting with its hinge where the first robot's is") {
    Trace t = run.result.trace;
    const auto first = std::find_if(t.begin(), t.end(), [](const TraceRow& r) { return r.action == Action::start && r.a; });
    const auto second = std::find_if(first + 1, t.end(), [](const TraceRow& r) { return r.action == Action::start && r.a; });
    REQUIRE(second != t.end());
    // Robot `second` starts with its hinge at robot `first`'s node, on a bar there.
    std::optional<Bar> other;
    for (const Bar& b : plan.source.bars) {
      if (b != bar(*first->a, *first->b) && planning::touchesGround(b) && startNode(b) == *first->a) other = b;
    }
    REQUIRE(other);
    second->a = *first->a;
    second->b = otherEnd(*other, *first->a);
    CHECK_THAT(checkTrace(t, plan, HingeTiming{}).violation, Catch::Contains("node_capacity 1"));
  }
}

TEST_CASE("the robot count is the fewest within the tolerance even where the estimate is not monotone", "[critical_path]") {
  // Estimates by robot count 1..8, 100 s with a robot per move; 105 s is within 5 %. A list
  // schedule can be slower with more robots, so a bisection would look at 4 (200 s), 6 and 7
  // and answer 8.
  const std::vector<double> anomaly{400, 300, 104, 200, 150, 110, 106, 100};
  std::vector<std::size_t> asked;
  const auto from = [&](const std::vector<double>& e) {
    return [&asked, values = &e](std::size_t r) {
      asked.push_back(r);
      return values->at(r - 1);
    };
  };
  const RobotCount c = fewestRobotsWithin(8, 0.05, 100, from(anomaly));
  CHECK(c.robots == 3);
  CHECK(c.estimate == 104);
  CHECK(asked == std::vector<std::size_t>{1, 2, 3});  // stops at the first good count
  // None within 5 % among the counts allowed: the best of them, not the largest.
  const std::vector<double> none{300, 150, 200};
  const RobotCount best = fewestRobotsWithin(3, 0.05, 100, from(none));
  CHECK(best.robots == 2);
  CHECK(best.estimate == 150);
  const std::vector<double> ties{300, 150, 150};
  CHECK(fewestRobotsWithin(3, 0.05, 100, from(ties)).robots == 2);
  CHECK(fewestRobotsWithin(1, 0.05, 100, from(none)).robots == 1);
}

namespace {

// Whether two trace rows' intervals overlap by more than the reservations' margin.
bool overlap(const TraceRow& x, const TraceRow& y) { return x.start < y.end - 1e-6 && y.start < x.end - 1e-6; }

bool sameBar(const TraceRow& x, const TraceRow& y) {
  return x.a && x.b && y.a && y.b && ((*x.a == *y.a && *x.b == *y.b) || (*x.a == *y.b && *x.b == *y.a));
}

// The waits inside itineraries: a wait on a bar that follows an action other than the end of a
// move (attach, store) or the start, i.e. one the robot makes on its way.
std::vector<TraceRow> innerWaits(const Trace& trace) {
  std::map<std::size_t, Action> last;
  std::vector<TraceRow> waits;
  for (const TraceRow& r : trace) {
    const auto before = last.find(r.robot);
    const bool afterMove = before == last.end() || before->second == Action::attach ||
                           before->second == Action::store || before->second == Action::start;
    if (r.action == Action::wait && r.a && !afterMove) waits.push_back(r);
    last[r.robot] = r.action;
  }
  return waits;
}

std::vector<std::pair<std::string, std::string>> builtinPairs() {
  const std::vector<std::string> names = planning::builtinNames();
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) pairs.emplace_back(names[i], names[j]);
  }
  return pairs;
}

}  // namespace

TEST_CASE("critical-path robots wait on their way, and no other robot's hinge is at the waiting robot's node or on its bar meanwhile",
          "[critical_path][builtin]") {
  std::size_t waits = 0;
  for (const auto& [s, t] : builtinPairs()) {
    const planning::Plan& plan = builtinPlan(s, t);
    for (int k : {4, 8}) {
      const CheckedRun run = simulateChecked(plan, k, "critical-path");
      INFO(s << " -> " << t << " K=" << k);
      requireGoodRun(run, plan);
      for (const TraceRow& w : innerWaits(run.result.trace)) {
        ++waits;
        for (const TraceRow& r : run.result.trace) {
          if (r.robot == w.robot || !overlap(r, w)) continue;
          INFO("robot " << w.robot << " waits at " << planning::toString(*w.a) << " from " << w.start << " to " << w.end
                        << " s; robot " << r.robot << " " << toString(r.action) << " from " << r.start << " s");
          // A translating hinge is at neither end: it leaves its node as the translate begins
          // and reaches the other as it ends.
          const bool translate = r.action == Action::translate;
          CHECK(!(!translate && r.a == w.a));
          CHECK(!(translate && r.a == w.a && r.start > w.start));
          CHECK(!(translate && r.b == w.a && r.end < w.end));
          CHECK(!sameBar(r, w));
        }
      }
    }
  }
  CHECK(waits > 0);
}

TEST_CASE("critical-path: a lone robot standing on a move's way takes the move instead of climbing down", "[critical_path][builtin]") {
  for (const auto& [s, t] : builtinPairs()) {
    const planning::Plan& plan = builtinPlan(s, t);
    const CheckedRun run = simulateChecked(plan, 1, "critical-path");
    INFO(s << " -> " << t);
    requireGoodRun(run, plan);
    // climbs from the depot, counted from the grips: a grip with nothing gripped is a climb
    std::size_t grips = 0;
    std::size_t climbs = 0;
    for (const TraceRow& r : run.result.trace) {
      if (r.action == Action::start && r.a) grips = 1;
      if (r.action == Action::grip && grips++ == 0) ++climbs;
      if (r.action == Action::release || r.action == Action::detach) --grips;
    }
    CHECK(climbs <= 2);
  }
}

TEST_CASE("critical-path puts more robots to work as they grow on a 1k-bar pair, its offer not capped at two epochs",
          "[critical_path][large]") {
  // A random 1k-bar pair (423 moves in 22 epochs). Were only the two earliest unfinished epochs
  // offered, the estimate would find the same 15 robots enough at K = 16, 32 and 64; the offer
  // grows with the robots (epochsFor), so with 64 it puts far more to work.
  const planning::PlanOutcome out =
      planning::plan(planning::generateRandomPolycube(100, 1), planning::generateRandomPolycube(100, 2));
  REQUIRE(out.status == planning::PlanStatus::ok);
  const auto working = [](const Trace& trace) {
    std::set<std::size_t> robots;
    for (const TraceRow& r : trace) {
      if (r.action == Action::detach || r.action == Action::retrieve) robots.insert(r.robot);
    }
    return robots.size();
  };
  const CheckedRun sixteen = simulateChecked(out.plan, 16, "critical-path");
  const CheckedRun sixtyFour = simulateChecked(out.plan, 64, "critical-path");
  requireGoodRun(sixteen, out.plan);
  requireGoodRun(sixtyFour, out.plan);
  CHECK(working(sixteen.result.trace) <= 16);
  CHECK(working(sixtyFour.result.trace) > 32);
  CHECK(sixtyFour.result.makespan >= sixtyFour.result.bound.seconds);
}

TEST_CASE("critical-path robots step off the ways of ready moves only while robots are to spare", "[critical_path][step_off]") {
  // One robot is never to spare: every built-in pair runs exactly as without the step-off. With
  // sixteen on G2 -> G3 robots step off, and the run still completes, checks and keeps the order.
  const std::vector<std::string> names = planning::builtinNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      INFO(names[i] << " -> " << names[j]);
      const planning::Plan& plan = builtinPlan(names[i], names[j]);
      const CheckedRun with = simulateChecked(plan, 1, "critical-path");
      requireGoodRun(with, plan);
      SimOptions options;
      options.policy = &withoutStepOff;
      CHECK(with.result.trace == simulate(plan, options).trace);
    }
  }
  const planning::Plan& plan = builtinPlan("G2", "G3");
  const CheckedRun with = simulateChecked(plan, 16, "critical-path");
  requireGoodRun(with, plan);
  requireRespectsOrder(with, plan);
  SimOptions options;
  options.robots = 16;
  options.policy = &withoutStepOff;
  const SimResult without = simulate(plan, options);
  REQUIRE(without.status == SimStatus::completed);
  CHECK_FALSE(with.result.trace == without.trace);
}
