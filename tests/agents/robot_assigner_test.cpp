#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <optional>
#include <random>
#include <vector>

#include "agents/bar_index.hpp"
#include "agents/fleet.hpp"
#include "agents/itinerary.hpp"
#include "agents/reservations.hpp"
#include "agents/robot_assigner.hpp"
#include "agents/route_planner.hpp"
#include "agents/step_off.hpp"
#include "agents/task.hpp"
#include "sim_fixtures.hpp"

using namespace trussmorph::agents;
using trussmorph::planning::Bar;

namespace {

bool samePose(const std::optional<Pose>& a, const std::optional<Pose>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->bar == b->bar && a->node == b->node && a->hingeDeg == b->hingeDeg && a->free == b->free);
}

// Exactly the same itinerary, to the bit.
bool same(const std::optional<Itinerary>& a, const std::optional<Itinerary>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  if (a->robot != b->robot || a->t0 != b->t0 || a->ready != b->ready || a->end != b->end ||
      a->ops.size() != b->ops.size() || a->holds.size() != b->holds.size() || a->heldUntil != b->heldUntil) {
    return false;
  }
  for (std::size_t k = 0; k < a->ops.size(); ++k) {
    const Op& x = a->ops[k];
    const Op& y = b->ops[k];
    if (x.action != y.action || x.bar != y.bar || x.node != y.node || x.element != y.element || x.seconds != y.seconds ||
        !samePose(x.after, y.after)) {
      return false;
    }
  }
  for (std::size_t k = 0; k < a->holds.size(); ++k) {
    const Occupancy& x = a->holds[k];
    const Occupancy& y = b->holds[k];
    if (x.bar != y.bar || x.from != y.from || x.to != y.to) return false;
  }
  return true;
}

// A run's state as the executor keeps it, changed at random between questions: robots idle on
// bars (holding their bar and node for good), going to work and coming back elsewhere, claimed,
// bars taken away and put back, open-ended and timed holds of working robots, time passing.
struct World {
  const trussmorph::planning::Plan& plan = testing::builtinPlan("G1", "G2");
  BarIndex index{plan};
  trussmorph::planning::LiveStructure structure = liveStructure(index, plan);
  HingeTiming timing;
  RoutePlanner routes;
  std::vector<Task> tasks = tasksFromPlan(plan, index);
  Reservations reservations{index.size() + index.nodeCount()};
  ItineraryBuilder build{index, timing, structure};
  std::vector<RobotState> robots;
  Assignment assignment;
  std::mt19937 rng{7};
  double now = 0;

  explicit World(const HingeTiming& t = {}) : timing(t), routes(index, timing) {
    assignment.candidates = 4;
    assignment.innerWaits = true;
    assignment.takeFromWay = true;
    robots.resize(6);
    for (std::size_t r = 0; r < robots.size(); ++r) {
      robots[r].id = r;
      REQUIRE(place(r));
    }
  }

  RobotAssigner assigner(bool prune = true) const {
    return RobotAssigner(index, timing, routes, build, structure, reservations, robots, assignment, 0, prune);
  }

  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); }
  bool freeSlot(std::size_t slot) const { return !reservations.holderForever(slot, std::nullopt); }

  // Robot r stands idle on a present bar whose bar and node nobody holds for good.
  bool place(std::size_t r) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const std::size_t b = pick(index.size());
      const Bar& bar = index.bar(b);
      if (!structure.present(b) || !freeSlot(b) || !freeSlot(build.nodeSlot(bar.a))) continue;
      robots[r].pose = Pose{bar, bar.a};
      robots[r].mode = Mode::idle;
      reservations.add(b, r, now, kForever);
      reservations.add(build.nodeSlot(bar.a), r, now, kForever);
      return true;
    }
    return false;
  }

  // One random change; the assigner `kept` is told of bars as the executor tells it. At most a
  // few bars are away and a few slots held for good by working robots at a time, so most moves
  // keep a way to a robot.
  void change(RobotAssigner& kept) {
    RobotState& r = robots[pick(robots.size())];
    switch (pick(8)) {
      case 0:  // an idle robot goes to work (keeping its holds) or a working one comes back where it was
        r.mode = r.mode == Mode::idle ? Mode::working : Mode::idle;
        break;
      case 1:  // an idle robot moves elsewhere
        if (r.mode != Mode::idle) break;
        reservations.close(index.id(r.pose->bar), r.id, now);
        reservations.close(build.nodeSlot(r.pose->node), r.id, now);
        REQUIRE(place(r.id));
        break;
      case 2:  // claims are rarer than their ends
        r.claimed = !r.claimed && pick(3) == 0;
        break;
      case 3:  // a bar nobody holds goes, or one that went comes back
        if (away.size() < 3) {
          const std::size_t b = pick(index.size());
          if (!structure.present(b) || !freeSlot(b)) break;
          structure.remove(b);
          kept.barChanged(b);
          reservations.clear(b);
          away.push_back(b);
        } else {
          const std::size_t k = pick(away.size());
          structure.add(away[k]);
          kept.barChanged(away[k]);
          away.erase(away.begin() + static_cast<std::ptrdiff_t>(k));
        }
        break;
      case 4:  // a working robot holds a free slot for good, or one such hold ends
        if (held.size() < 3) {
          const std::size_t slot = pick(index.size() + index.nodeCount());
          if (r.mode != Mode::working || !freeSlot(slot)) break;
          reservations.add(slot, r.id, now, kForever);
          held.emplace_back(slot, r.id);
        } else {
          const std::size_t k = pick(held.size());
          reservations.close(held[k].first, held[k].second, now + 5);
          held.erase(held.begin() + static_cast<std::ptrdiff_t>(k));
        }
        break;
      default: {  // time passes; a robot books a bar for a while
        now += static_cast<double>(pick(20));
        reservations.add(pick(index.size()), r.id, now, now + static_cast<double>(20 + pick(100)));
        break;
      }
    }
  }

  std::vector<std::size_t> away;                          // bars taken away
  std::vector<std::pair<std::size_t, std::size_t>> held;  // (slot, robot) held for good by working robots
};

}  // namespace

TEST_CASE("the assigner's kept and pruned searches answer as fresh full ones after every change to robots, bars and holds",
          "[assigner]") {
  // With a quick hinge a step costs little more than its grip and release, so a search for a
  // further candidate stops soon after the best one's ready time: the pruning is often at work.
  HingeTiming quickHinge;
  quickHinge.hinge_rate_deg_s = 3000;
  const HingeTiming timing = GENERATE_COPY(HingeTiming{}, quickHinge);
  INFO("hinge rate " << timing.hinge_rate_deg_s << " deg/s");
  World w(timing);
  RobotAssigner kept = w.assigner();
  std::vector<std::optional<Itinerary>> last(w.tasks.size());
  std::vector<double> lastNow(w.tasks.size(), 0);
  std::size_t changed = 0;    // answers that differ from the move's answer before
  std::size_t startable = 0;  // of those, a move whose robot would wait that can now set off at once
  for (int step = 0; step < 400; ++step) {
    w.change(kept);
    const RobotAssigner fresh = w.assigner();
    const RobotAssigner full = w.assigner(false);
    for (const Task& t : w.tasks) {
      const std::optional<Itinerary> got = kept.itineraryFor(t, w.now);
      REQUIRE(same(got, fresh.itineraryFor(t, w.now)));
      REQUIRE(same(got, full.itineraryFor(t, w.now)));
      std::optional<Itinerary>& before = last[t.move];
      if (!same(before, got)) {
        ++changed;
        if (before && got && before->t0 > lastNow[t.move] + Reservations::kMargin &&
            got->t0 <= w.now + Reservations::kMargin) {
          ++startable;
        }
      }
      before = got;
      lastNow[t.move] = w.now;
    }
  }
  // The changes reach the answers often, so a kept answer served stale would be caught; and the
  // pruning stops searches short, so one stopped too soon would be.
  CHECK(changed > 400);
  CHECK(startable > 0);
  if (timing.hinge_rate_deg_s == quickHinge.hinge_rate_deg_s) CHECK(kept.searchCounts().cut > 0);
}

TEST_CASE("a search for a move whose only robot is walled in by held nodes is not needed, and finds it once a way opens",
          "[assigner]") {
  // Robot 0 idle, robot 1 at work, the others benched in the depot.
  World w;
  for (RobotState& r : w.robots) {
    if (r.id == 1) r.mode = Mode::working;
    if (r.id < 2) continue;
    w.reservations.close(w.index.id(r.pose->bar), r.id, 0);
    w.reservations.close(w.build.nodeSlot(r.pose->node), r.id, 0);
    r.pose.reset();
    r.benched = true;
  }
  // Robot 0 stands at node a of its bar; robot 1 holds for good the bar's other end and the far
  // end of every other bar at a, so no way leads out.
  const Bar& own = w.robots[0].pose->bar;
  const trussmorph::planning::Node a = w.robots[0].pose->node;
  std::vector<std::size_t> walls{w.build.nodeSlot(own.b)};
  for (std::size_t b : w.index.barsAt(w.index.nodeId(a))) {
    const Bar& bar = w.index.bar(b);
    if (!(bar == own)) walls.push_back(w.build.nodeSlot(bar.a == a ? bar.b : bar.a));
  }
  std::erase_if(walls, [&](std::size_t slot) { return w.reservations.holderForever(slot, std::nullopt).has_value(); });
  for (std::size_t slot : walls) w.reservations.add(slot, 1, 0, kForever);
  // A full search kept from before the walls come down must be asked again after.
  const RobotAssigner kept = w.assigner(false);
  for (const Task& t : w.tasks) CHECK_FALSE(kept.itineraryFor(t, 0).has_value());
  std::size_t asked = 0;
  for (const Task& t : w.tasks) {
    if (t.path.front() == a || t.path.front() == own.b) continue;
    const RobotAssigner pruned = w.assigner();
    const RobotAssigner full = w.assigner(false);
    const std::optional<Itinerary> got = pruned.itineraryFor(t, 0);
    REQUIRE(same(got, full.itineraryFor(t, 0)));
    if (pruned.searchCounts().fresh == 0) continue;  // the move's own way is held
    ++asked;
    CHECK_FALSE(got.has_value());
    CHECK(pruned.searchCounts().walledIn == pruned.searchCounts().fresh);
  }
  REQUIRE(asked > 0);
  // The walls come down: robot 1's own places aside, moves find robot 0 again, in both.
  for (std::size_t slot : walls) w.reservations.close(slot, 1, 0);
  std::size_t found = 0;
  for (const Task& t : w.tasks) {
    const std::optional<Itinerary> got = w.assigner().itineraryFor(t, 0);
    REQUIRE(same(got, w.assigner(false).itineraryFor(t, 0)));
    REQUIRE(same(got, kept.itineraryFor(t, 0)));
    if (got) ++found;
  }
  CHECK(found > 0);
}

TEST_CASE("a robot climbs on from the depot by the seed's turn among the robots used, as if the benched were not there",
          "[assigner]") {
  // Six robots in the depot, three used: for every seed the one that climbs on is the one a run
  // of three robots with that seed sends (seed mod 3), never a benched one.
  for (std::size_t robots : {3u, 6u}) {
    World w;
    for (RobotState& r : w.robots) {
      w.reservations.close(w.index.id(r.pose->bar), r.id, 0);
      w.reservations.close(w.build.nodeSlot(r.pose->node), r.id, 0);
      r.pose.reset();
      r.benched = r.id >= 3;
    }
    w.robots.resize(robots);
    w.assignment.robotsUsed = 3;
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
      INFO(robots << " robots, seed " << seed);
      const RobotAssigner assign(w.index, w.timing, w.routes, w.build, w.structure, w.reservations, w.robots,
                                 w.assignment, seed);
      const std::optional<Itinerary> it = assign.itineraryFor(w.tasks.front(), 0);
      REQUIRE(it.has_value());
      CHECK(it->robot == seed % 3);
    }
  }
}

TEST_CASE("a robot whose move would end on another move's way steps off it, and stays on its own way or off theirs",
          "[assigner][step_off]") {
  // Six robots idle on G1 -> G2's source. For every move and every other move u: with u's way to
  // step off (alone, or with the move's own), the itinerary is the move's and then motions only,
  // to a state off u's way, exactly when it would end on that way; else it is the plain one.
  World w;
  const RobotAssigner assign = w.assigner();
  const auto slotsOf = [&](const Task& u) {
    std::vector<std::size_t> slots(u.pathBars.begin(), u.pathBars.end());
    if (u.fromBar) slots.push_back(*u.fromBar);
    for (const trussmorph::planning::Node& n : u.path) slots.push_back(w.index.size() + w.index.nodeId(n));
    return slots;
  };
  const auto endOf = [&](const Itinerary& it) {
    const Pose& p = *it.ops.back().after;
    return std::array<std::size_t, 2>{w.index.id(p.bar), w.index.size() + w.index.nodeId(p.node)};
  };
  StepOffWays ways(w.index.size() + w.index.nodeCount());
  std::size_t steppedOff = 0;
  std::size_t stayed = 0;
  for (const Task& t : w.tasks) {
    const std::optional<Itinerary> plain = assign.itineraryFor(t, w.now);
    if (!plain) continue;
    const std::array<const Task*, 1> own{&t};
    ways.set(own, w.build);
    REQUIRE(same(assign.itineraryFor(t, w.now, &ways), plain));
    for (const Task& u : w.tasks) {
      if (&u == &t) continue;
      INFO("move " << t.move << ", way of move " << u.move);
      const std::vector<std::size_t> theirs = slotsOf(u);
      const auto onTheirs = [&](std::size_t slot) { return std::find(theirs.begin(), theirs.end(), slot) != theirs.end(); };
      const std::array<const Task*, 1> alone{&u};
      ways.set(alone, w.build);
      const std::optional<Itinerary> it = assign.itineraryFor(t, w.now, &ways);
      const std::array<const Task*, 2> both{&t, &u};
      ways.set(both, w.build);
      REQUIRE(same(assign.itineraryFor(t, w.now, &ways), it));
      const std::array<std::size_t, 2> end = endOf(*plain);
      if (!onTheirs(end[0]) && !onTheirs(end[1])) {
        REQUIRE(same(it, plain));
        ++stayed;
        continue;
      }
      REQUIRE(it.has_value());
      if (it->robot != plain->robot || it->ops.size() == plain->ops.size()) continue;  // another robot; no way off
      ++steppedOff;
      REQUIRE(it->ops.size() > plain->ops.size());
      for (std::size_t k = 0; k < plain->ops.size(); ++k) {
        CHECK(it->ops[k].action == plain->ops[k].action);
        CHECK(it->ops[k].bar == plain->ops[k].bar);
        CHECK(it->ops[k].node == plain->ops[k].node);
      }
      for (std::size_t k = plain->ops.size(); k < it->ops.size(); ++k) {
        const Action a = it->ops[k].action;
        CHECK((a == Action::step || a == Action::rotate || a == Action::translate || a == Action::grip ||
               a == Action::release));
      }
      const std::array<std::size_t, 2> off = endOf(*it);
      CHECK_FALSE(onTheirs(off[0]));
      CHECK_FALSE(onTheirs(off[1]));
    }
  }
  CHECK(steppedOff > 10);
  CHECK(stayed > 10);
}
