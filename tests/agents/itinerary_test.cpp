#include <catch2/catch.hpp>

#include <algorithm>
#include <optional>
#include <vector>

#include "agents/bar_index.hpp"
#include "agents/fleet.hpp"
#include "agents/itinerary.hpp"
#include "agents/reservations.hpp"
#include "agents/robot_assigner.hpp"
#include "agents/route_planner.hpp"
#include "agents/task.hpp"
#include "sim_fixtures.hpp"

using namespace trussmorph::agents;
using trussmorph::agents::testing::bar;
using trussmorph::planning::Bar;
using trussmorph::planning::Node;

namespace {

// A robot on the unit cube, straight on the ground bar (0,0,0)-(0,0,1)'s neighbour, that steps
// onto the vertical bar at (0,0,0), translates up it and steps onto the top bar at (0,0,1).
struct Climb {
  const trussmorph::planning::Plan plan = testing::handPlan(testing::unitCube(), {});
  BarIndex index{plan};
  trussmorph::planning::LiveStructure structure = liveStructure(index, plan);
  HingeTiming timing;
  ItineraryBuilder build{index, timing, structure};
  const Bar ground = bar({0, 0, 0}, {1, 0, 0});
  const Bar up = bar({0, 0, 0}, {0, 0, 1});
  const Bar top = bar({0, 0, 1}, {1, 0, 1});
  Pose start{ground, Node{0, 0, 0}};
  std::vector<std::size_t> held{index.id(ground), build.nodeSlot(Node{0, 0, 0})};

  std::vector<Op> ops() const {
    Pose pose = start;
    const Route route{{index.id(ground), index.endOf(index.id(ground), Node{0, 0, 0})},
                      {index.id(up), index.endOf(index.id(up), Node{0, 0, 0})},
                      {index.id(up), index.endOf(index.id(up), Node{0, 0, 1})},
                      {index.id(top), index.endOf(index.id(top), Node{0, 0, 1})}};
    return build.routeOps(route, false, pose);
  }
};

// The start of op k and its end, summed from the ops' own durations.
double startOf(const std::vector<Op>& ops, std::size_t k) {
  double t = 0;
  for (std::size_t i = 0; i < k; ++i) t += ops[i].seconds;
  return t;
}

std::size_t translateAt(const std::vector<Op>& ops) {
  const auto it = std::find_if(ops.begin(), ops.end(), [](const Op& op) { return op.action == Action::translate; });
  REQUIRE(it != ops.end());
  return static_cast<std::size_t>(it - ops.begin());
}

}  // namespace

TEST_CASE("a translating hinge holds neither node: the one it leaves until the translate begins, the one it reaches "
          "from its end",
          "[itinerary]") {
  const Climb c;
  Itinerary it;
  it.ops = c.ops();
  c.build.timeHolds(it, c.held);
  const std::size_t k = translateAt(it.ops);
  const double begins = startOf(it.ops, k);
  const double ends = begins + it.ops[k].seconds;
  REQUIRE(it.ops[k].seconds > 0);

  const std::size_t below = c.build.nodeSlot(Node{0, 0, 0});
  const std::size_t above = c.build.nodeSlot(Node{0, 0, 1});
  const auto until = std::find_if(it.heldUntil.begin(), it.heldUntil.end(), [&](const auto& h) { return h.first == below; });
  REQUIRE(until != it.heldUntil.end());
  CHECK(until->second == begins);
  std::vector<Occupancy> reached;
  std::copy_if(it.holds.begin(), it.holds.end(), std::back_inserter(reached), [&](const Occupancy& o) { return o.bar == above; });
  REQUIRE(reached.size() == 1);
  CHECK(reached.front().from == ends);
  CHECK(reached.front().to == kForever);
  // The bar it rolls along is held the whole way, from the step onto it to the release after it.
  const auto along = std::find_if(it.holds.begin(), it.holds.end(), [&](const Occupancy& o) { return o.bar == c.index.id(c.up); });
  REQUIRE(along != it.holds.end());
  CHECK(along->from < begins);
  CHECK(along->to > ends);
}

TEST_CASE("a robot that waits for the node it translates to keeps its own node through the wait, and sets off so "
          "as to arrive once the other robot has left",
          "[itinerary]") {
  const Climb c;
  Reservations table(c.index.size() + c.index.nodeCount());
  std::vector<RobotState> robots(2);
  for (std::size_t r = 0; r < robots.size(); ++r) robots[r].id = r;
  robots[0].pose = c.start;
  robots[0].mode = Mode::idle;
  for (std::size_t slot : c.held) table.add(slot, 0, 0, kForever);
  // Robot 1's hinge is at (0,0,1) until t = 100.
  const std::size_t above = c.build.nodeSlot(Node{0, 0, 1});
  table.add(above, 1, 0, 100);
  Assignment assignment;
  assignment.innerWaits = true;
  const RoutePlanner routes(c.index, c.timing);
  const RobotAssigner assign(c.index, c.timing, routes, c.build, c.structure, table, robots, assignment, 0);
  Itinerary it;
  it.robot = 0;
  it.ops = c.ops();
  REQUIRE(assign.schedule(it, std::size_t{0}, 0));

  // The translate ends when robot 1 has gone, and no earlier: it begins that long before.
  const std::size_t k = translateAt(it.ops);
  const double begins = it.t0 + startOf(it.ops, k);
  const double ends = begins + it.ops[k].seconds;
  CHECK(ends == Approx(100 + Reservations::kMargin).margin(1e-9));
  CHECK(begins < 100);
  // Robot 0 keeps (0,0,0) until the translate begins, so through any wait before it.
  const std::size_t below = c.build.nodeSlot(Node{0, 0, 0});
  const auto until = std::find_if(it.heldUntil.begin(), it.heldUntil.end(), [&](const auto& h) { return h.first == below; });
  REQUIRE(until != it.heldUntil.end());
  CHECK(it.t0 + until->second == Approx(begins).margin(1e-9));
}
