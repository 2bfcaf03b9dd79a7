#include "agents/executor.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <memory>
#include <span>

#include "agents/bar_index.hpp"
#include "agents/log.hpp"
#include "agents/reservations.hpp"
#include "agents/robot.hpp"
#include "agents/route_planner.hpp"
#include "agents/task.hpp"
#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "planning/check_plan.hpp"

namespace trussmorph::agents {

namespace {

using planning::Bar;

// How many admitted moves in a row a priority dispatch tries that cannot start (no robot is
// free on a way to them, or theirs would wait) before it leaves the rest to the next dispatch.
constexpr std::size_t kMaxFailedStarts = 8;
using planning::Node;


// One primitive action queued for a robot, with the pose it leaves the robot in.
struct Op {
  Action action = Action::wait;
  std::optional<std::size_t> bar;      // the bar it concerns (index id)
  Node node;                           // the hinge node (trace column a), or the store/retrieve node
  std::optional<std::size_t> element;
  double seconds = 0;
  std::optional<Pose> after;           // nullopt: the robot is in the depot afterwards
};

enum class Mode { idle, working, leaving };

struct Robot {
  std::size_t id = 0;
  std::optional<Pose> pose;            // nullopt: in the depot
  std::vector<std::size_t> grips;      // bar ids its halves hold
  std::deque<Op> ops;
  double opStart = 0;
  Mode mode = Mode::idle;
  double idleSince = 0;
  std::optional<std::size_t> task;     // index into tasks while working
  std::optional<std::size_t> carrying;
  bool sentHome = false;               // idle, asked to climb down to the depot
  bool benched = false;                // not used by the policy: stays in (or goes to) the depot
  bool claimed = false;                // the best robot of a move that waits for its way (this dispatch)
};

// A timed itinerary for one robot: its actions from a start time t0 on, and the bars and nodes
// (reservation slots) it holds.
struct Itinerary {
  std::size_t robot = 0;
  std::vector<Op> ops;
  std::vector<Occupancy> holds;        // relative to t0, without the bar and node it stands on now
  std::vector<std::pair<std::size_t, double>> heldUntil;  // relative end of those holds, if they end
  double t0 = 0;
  double ready = 0;                    // absolute time it stands ready to start the move
};

struct InFlight {
  const Task* task = nullptr;
  bool detached = false;
};

class Executor {
 public:
  Executor(const planning::Plan& plan, const SimOptions& options, const StartPositions& starts)
      : plan_(plan),
        options_(options),
        policy_(options.policy->make()),
        timing_(options.timing),
        index_(plan),
        structure_(liveStructure(index_, plan)),
        routes_(index_, timing_),
        tasks_(tasksFromPlan(plan, index_)),
        reservations_(index_.size() + index_.nodeCount()),
        started_(tasks_.size(), 0),
        idleOn_(index_.size()),
        idleAt_(index_.nodeCount()) {
    assignment_ = policy_->prepare(DispatchSetup{tasks_, &index_, &structure_, &timing_, starts.size()});
    robots_.resize(starts.size());
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      Robot& robot = robots_[r];
      robot.id = r;
      robot.benched = r >= assignment_.robotsUsed;
      robot.sentHome = robot.benched && starts[r].has_value();
      TraceRow row{r, Action::start, 0, 0, std::nullopt, std::nullopt, std::nullopt};
      if (starts[r]) {
        const std::size_t bar = index_.id(*starts[r]);
        robot.pose = Pose{*starts[r], startNode(*starts[r])};
        robot.grips = {bar};
        reservations_.add(bar, r, 0, kForever);
        reservations_.add(nodeSlot(robot.pose->node), r, 0, kForever);
        row.a = robot.pose->node;
        row.b = otherEnd(*starts[r], robot.pose->node);
      }
      trace_.push_back(row);
    }
    std::size_t work = 0;
    for (const Task& t : tasks_) work += 8 + 4 * t.pathBars.size();
    cap_ = options.maxEvents ? options.maxEvents : 100000 + 64 * work + 1000 * robots_.size();
  }

  SimResult run() {
    sim_.schedule(0, [this] { dispatch(); });
    SimResult result;
    while (failure_.empty() && sim_.step()) {
      if (sim_.eventsFired() >= cap_ && !sim_.empty()) {
        result.status = SimStatus::livelock;
        result.reason = "hit the cap of " + std::to_string(cap_) + " events with " +
                        std::to_string(tasks_.size() - done_) + " move(s) unfinished; " + describeRobots();
        break;
      }
    }
    if (!failure_.empty()) {
      result.status = SimStatus::violation;
      result.reason = failure_;
    } else if (result.status != SimStatus::livelock && done_ < tasks_.size()) {
      result.status = SimStatus::deadlock;
      result.reason = "no robot can progress with " + std::to_string(tasks_.size() - done_) +
                      " move(s) unfinished: move " + std::to_string(nextMove_) + " " + blocked_ + "; " +
                      describeRobots();
    }
    if (result.status == SimStatus::completed && options_.check) {
      if (const planning::Breach b = structure_.check()) {
        result.status = SimStatus::violation;
        result.reason = "at the end: " + describe(structure_, b);
      } else if (structure_.bars() != planning::finalBars(plan_)) {
        result.status = SimStatus::violation;
        result.reason = "at the end: the structure differs from the plan's final structure";
      }
    }
    result.makespan = makespan_;
    result.events = sim_.eventsFired();
    result.movesDone = done_;
    result.finalBars = structure_.bars();
    result.bound = lowerBound(tasks_, index_, timing_, static_cast<int>(robots_.size()));
    std::stable_sort(trace_.begin(), trace_.end(), [](const TraceRow& x, const TraceRow& y) {
      return x.start != y.start ? x.start < y.start : x.robot < y.robot;
    });
    for (const TraceRow& row : trace_) result.endTime = std::max(result.endTime, row.end);
    result.trace = std::move(trace_);
    return result;
  }

 private:
  // ---- op generation --------------------------------------------------------------------

  void pushOp(std::vector<Op>& ops, Action action, std::optional<std::size_t> bar, const Node& node,
              std::optional<std::size_t> element, double seconds, std::optional<Pose> after) const {
    ops.push_back(Op{action, bar, node, element, seconds, std::move(after)});
  }

  // rotate (when needed) and swing the free half towards `next`; the pose is updated.
  void aim(std::vector<Op>& ops, Pose& pose, std::size_t next, std::optional<std::size_t> element) const {
    const Bar& bar = index_.bar(next);
    const StepMotion m = stepMotion(pose, bar);
    if (m.rotateDeg > 1e-9) {
      pose = afterRotate(pose, bar);
      pushOp(ops, Action::rotate, index_.id(pose.bar), pose.node, element, timing_.rotateSeconds(m.rotateDeg), pose);
    }
    pose = afterSwing(pose, bar);
    pushOp(ops, Action::step, next, pose.node, element, timing_.swingSeconds(m.swingDeg), pose);
  }

  void stepOnto(std::vector<Op>& ops, Pose& pose, std::size_t next, std::optional<std::size_t> element) const {
    const std::size_t held = index_.id(pose.bar);
    const Pose before = pose;
    aim(ops, pose, next, element);
    pushOp(ops, Action::grip, next, pose.node, element, timing_.grip_s, pose);
    pose = afterStep(before, index_.bar(next));
    pushOp(ops, Action::release, held, pose.node, element, timing_.release_s, pose);
  }

  void translate(std::vector<Op>& ops, Pose& pose, std::optional<std::size_t> element) const {
    const std::size_t bar = index_.id(pose.bar);
    const Node from = pose.node;
    const double seconds = translateSeconds(pose, timing_);
    pose = afterTranslate(pose);
    pushOp(ops, Action::translate, bar, from, element, seconds, pose);
  }

  void follow(std::vector<Op>& ops, Pose& pose, const Route& route) const {
    for (std::size_t k = 1; k < route.size(); ++k) {
      if (route[k].bar == route[k - 1].bar) {
        translate(ops, pose, std::nullopt);
      } else {
        stepOnto(ops, pose, route[k].bar, std::nullopt);
      }
    }
  }

  // Climbing on from the depot when `entering`, then the route; `pose` ends at the route's end.
  std::vector<Op> routeOps(const Route& route, bool entering, Pose& pose) const {
    std::vector<Op> ops;
    if (entering) {
      const Bar& bar = index_.bar(route.front().bar);
      pose = Pose{bar, route.front().end == 0 ? bar.a : bar.b};
      pushOp(ops, Action::grip, route.front().bar, pose.node, std::nullopt, timing_.grip_s, pose);
    }
    follow(ops, pose, route);
    return ops;
  }

  void taskOps(std::vector<Op>& ops, const Task& t, Pose& pose) const {
    const std::optional<std::size_t> element = t.element;
    if (t.fromBar) {
      aim(ops, pose, *t.fromBar, std::nullopt);
      pushOp(ops, Action::grip, *t.fromBar, pose.node, std::nullopt, timing_.grip_s, pose);
      pushOp(ops, Action::detach, *t.fromBar, pose.node, element, timing_.detach_s, pose);
    } else {
      pushOp(ops, Action::retrieve, std::nullopt, pose.node, element, timing_.retrieve_s, pose);
    }
    for (std::size_t i = 0; i < t.pathBars.size(); ++i) {
      translate(ops, pose, element);
      if (i + 1 < t.pathBars.size()) stepOnto(ops, pose, t.pathBars[i + 1], element);
    }
    if (t.toBar) {
      aim(ops, pose, *t.toBar, element);
      pushOp(ops, Action::attach, *t.toBar, pose.node, element, timing_.attach_s, pose);
    } else {
      pushOp(ops, Action::store, std::nullopt, pose.node, element, timing_.store_s, pose);
    }
  }

  static double seconds(const std::vector<Op>& ops) {
    double total = 0;
    for (const Op& op : ops) total += op.seconds;
    return total;
  }

  // ---- timing ---------------------------------------------------------------------------

  // The reservation slot of a node: slots [0, bars) are the bars, then one per node.
  std::size_t nodeSlot(const Node& node) const { return index_.size() + index_.nodeId(node); }
  std::size_t nodeSlotOf(const RouteState& s) const { return index_.size() + index_.endNode(s.bar, s.end); }

  // The bars and nodes the ops hold and when, relative to their start. A bar: from the start of
  // the step onto it while present (or the climb onto it) to the end of its release; a detached
  // bar and the bar the robot ends on are held for good. A node: from the start of the first op
  // with the hinge at it (a translate holds both ends) to the end of the translate away from it
  // or of the release that leaves the structure; the node the robot ends on is held for good.
  // `held` are the bar and node the robot stands on at the start.
  void timeHolds(Itinerary& it, std::span<const std::size_t> held) const {
    std::vector<std::pair<std::size_t, double>> open;
    for (std::size_t slot : held) open.emplace_back(slot, -kForever);
    double t = 0;
    auto isOpen = [&](std::size_t slot) {
      return std::any_of(open.begin(), open.end(), [&](const auto& o) { return o.first == slot; });
    };
    auto start = [&](std::size_t slot, double from) {
      if (!isOpen(slot)) open.emplace_back(slot, from);
    };
    auto close = [&](std::size_t slot, double end) {
      const auto found = std::find_if(open.begin(), open.end(), [&](const auto& o) { return o.first == slot; });
      if (found == open.end()) return;
      if (found->second == -kForever) {
        it.heldUntil.emplace_back(slot, end);
      } else {
        it.holds.push_back(Occupancy{slot, found->second, end});
      }
      open.erase(found);
    };
    for (const Op& op : it.ops) {
      const double end = t + op.seconds;
      const bool opens = (op.action == Action::step && structure_.present(*op.bar)) ||
                         (op.action == Action::grip && !isOpen(*op.bar));
      if (opens) open.emplace_back(*op.bar, t);
      start(nodeSlot(op.node), t);
      if (op.action == Action::translate) {
        start(nodeSlot(otherEnd(index_.bar(*op.bar), op.node)), t);
        close(nodeSlot(op.node), end);
      }
      if (op.action == Action::release) close(*op.bar, end);
      if (op.action == Action::release && !op.after) close(nodeSlot(op.node), end);
      if (op.action == Action::detach) close(*op.bar, kForever);
      t = end;
    }
    for (const auto& [slot, from] : open) {
      if (from != -kForever) it.holds.push_back(Occupancy{slot, from, kForever});
    }
  }

  // Times the itinerary (ops already in it) for `robot` (nullopt: from the depot); false when
  // an open-ended hold is in the way.
  bool schedule(Itinerary& it, std::optional<std::size_t> robot) const {
    std::vector<std::size_t> held;
    if (robot && robots_[*robot].pose) held = {index_.id(robots_[*robot].pose->bar), nodeSlot(robots_[*robot].pose->node)};
    timeHolds(it, held);
    const auto t0 = reservations_.earliestStart(it.holds, robot, sim_.now());
    if (!t0) return false;
    it.t0 = *t0;
    return true;
  }

  // ---- assignment -----------------------------------------------------------------------

  std::size_t tieKey(std::size_t robot) const {
    return (robot + robots_.size() - options_.seed % robots_.size()) % robots_.size();
  }

  RouteState stateOf(const Pose& pose) const {
    const std::size_t bar = index_.id(pose.bar);
    return RouteState{bar, index_.endOf(bar, pose.node)};
  }

  bool idle(std::size_t robot) const {
    return robots_[robot].mode == Mode::idle && robots_[robot].pose.has_value();
  }

  // A bar a robot may plan to hold: present and not held for good by someone else (with
  // `ignoreIdle`, idle robots do not count: they can be sent home).
  bool open(std::size_t bar, std::optional<std::size_t> robot, bool ignoreIdle) const {
    if (!structure_.present(bar)) return false;
    const auto holder = reservations_.holderForever(bar, robot);
    return !holder || (ignoreIdle && idle(*holder));
  }

  // A node a robot's hinge may plan to pass: not held for good by someone else (with
  // `ignoreIdle`, idle robots do not count).
  bool nodeOpen(std::size_t slot, std::optional<std::size_t> robot, bool ignoreIdle) const {
    const auto holder = reservations_.holderForever(slot, robot);
    return !holder || (ignoreIdle && idle(*holder));
  }

  // A state a robot may plan to stand in: its bar and its node open.
  bool stateOpen(const RouteState& s, std::optional<std::size_t> robot, bool ignoreIdle) const {
    return open(s.bar, robot, ignoreIdle) && nodeOpen(nodeSlotOf(s), robot, ignoreIdle);
  }

  bool isEntry(const RouteState& s) const {
    const Bar& bar = index_.bar(s.bar);
    return (s.end == 0 ? bar.a : bar.b).z == 0;
  }

  // The states where a robot stands ready to start task t.
  std::vector<RouteState> workStates(const Task& t) const {
    if (!t.pathBars.empty()) return {RouteState{t.pathBars.front(), index_.endOf(t.pathBars.front(), t.path.front())}};
    std::vector<RouteState> states;
    for (std::size_t bar : index_.barsAt(index_.nodeId(t.path.front()))) {
      if (bar != t.fromBar) states.push_back(RouteState{bar, index_.endOf(bar, t.path.front())});
    }
    return states;
  }

  // Whether the element's bar and the path's bars and nodes are free for a robot to take task t.
  bool taskOpen(const Task& t, bool ignoreIdle) const {
    if (t.fromBar && !open(*t.fromBar, std::nullopt, ignoreIdle)) return false;
    const bool nodes = std::all_of(t.path.begin(), t.path.end(),
                                   [&](const Node& n) { return nodeOpen(nodeSlot(n), std::nullopt, ignoreIdle); });
    return nodes && std::all_of(t.pathBars.begin(), t.pathBars.end(), [&](std::size_t bar) {
             return bar != t.fromBar && open(bar, std::nullopt, ignoreIdle);
           });
  }

  // A robot the policy may give a move: idle and not benched.
  bool usable(const Robot& r) const { return idle(r.id) && !r.benched && !r.claimed; }

  // The way from the nearest available robot (an idle one not in `excluded`, or one climbing on
  // from the depot when `depot`) to task t, found by one search outwards from where the task
  // starts; the route ends there.
  std::optional<std::pair<std::optional<std::size_t>, Route>> nearestApproach(const Task& t,
                                                                              std::span<const std::size_t> excluded,
                                                                              bool depot) const {
    if (!taskOpen(t, false)) return std::nullopt;
    const auto candidate = [&](const Robot& r) {
      return usable(r) && std::find(excluded.begin(), excluded.end(), r.id) == excluded.end();
    };
    for (const Robot& r : robots_) {
      if (!candidate(r)) continue;
      idleOn_[index_.id(r.pose->bar)] = r.id;
      idleAt_[index_.nodeId(r.pose->node)] = r.id;
    }
    const auto idleAt = [&](const RouteState& s) { return idleAt_[index_.endNode(s.bar, s.end)]; };
    // An idle robot's bar and the node its hinge is at are goals, never a way through: at its
    // node it steps onto the route's bar, elsewhere on its bar it translates first.
    const auto usable = [&](const RouteState& s) {
      if (s.bar == t.fromBar) return false;
      if (idleAt(s)) return true;
      return idleOn_[s.bar] ? nodeOpen(nodeSlotOf(s), std::nullopt, false) : stateOpen(s, std::nullopt, false);
    };
    const auto goal = [&](const RouteState& s) { return idleAt(s) || idleOn_[s.bar] || (depot && isEntry(s)); };
    const auto extra = [&](const RouteState& s) {
      if (idleAt(s) || !idleOn_[s.bar]) return 0.0;
      return timing_.translateSeconds(index_.bar(s.bar));
    };
    std::optional<std::pair<std::optional<std::size_t>, Route>> approach;
    if (auto found = routes_.shortest(workStates(t), usable, goal, extra)) {
      std::reverse(found->begin(), found->end());
      const std::optional<std::size_t> robot = idleAt(found->front()) ? idleAt(found->front()) : idleOn_[found->front().bar];
      if (robot) {
        const RouteState at = stateOf(*robots_[*robot].pose);
        if (at != found->front()) found->insert(found->begin(), at);
      }
      approach.emplace(robot, std::move(*found));
    }
    for (const Robot& r : robots_) {
      if (!candidate(r)) continue;
      idleOn_[index_.id(r.pose->bar)].reset();
      idleAt_[index_.nodeId(r.pose->node)].reset();
    }
    return approach;
  }

  // The way from the depot to task t counting idle robots as gone: who would have to leave.
  std::optional<Route> approachIgnoringIdle(const Task& t) const {
    if (!taskOpen(t, true)) return std::nullopt;
    const auto usable = [&](const RouteState& s) { return s.bar != t.fromBar && stateOpen(s, std::nullopt, true); };
    const auto entry = [&](const RouteState& s) { return isEntry(s); };
    return routes_.shortest(workStates(t), usable, entry);
  }

  std::optional<std::size_t> firstInDepot() const {
    std::optional<std::size_t> best;
    for (const Robot& r : robots_) {
      if (r.mode != Mode::idle || r.pose || r.benched || r.claimed) continue;
      if (!best || tieKey(r.id) < tieKey(*best)) best = r.id;
    }
    return best;
  }

  // The itinerary for task t of the robot, among the policy's number of candidates nearest by
  // route estimate, that stands ready to start it earliest (ties: the nearer); the candidates
  // after one that can set off at once are not tried.
  std::optional<Itinerary> itineraryFor(const Task& t) const {
    std::optional<Itinerary> best;
    std::vector<std::size_t> tried;
    bool depot = firstInDepot().has_value();
    const auto left = [&] {
      return depot || std::any_of(robots_.begin(), robots_.end(), [&](const Robot& r) {
               return usable(r) && std::find(tried.begin(), tried.end(), r.id) == tried.end();
             });
    };
    for (std::size_t c = 0; c < assignment_.candidates && left(); ++c) {
      const auto approach = nearestApproach(t, tried, depot);
      if (!approach) break;
      const auto& [robot, route] = *approach;
      if (robot) {
        tried.push_back(*robot);
      } else {
        depot = false;
      }
      Itinerary it;
      it.robot = robot ? *robot : *firstInDepot();
      Pose pose = robot ? *robots_[*robot].pose : Pose{};
      it.ops = routeOps(route, !robot, pose);
      const double arrival = seconds(it.ops);
      taskOps(it.ops, t, pose);
      if (!schedule(it, robot)) {
        if (assignment_.candidates == 1) break;
        continue;
      }
      it.ready = it.t0 + arrival;
      const bool now = it.t0 <= sim_.now() + Reservations::kMargin;
      if (!best || it.ready < best->ready) best = std::move(it);
      if (now) break;  // farther robots, by the estimate, would not be ready sooner
    }
    return best;
  }

  // ---- dispatch -------------------------------------------------------------------------

  bool robotAvailable() const {
    return std::any_of(robots_.begin(), robots_.end(),
                       [](const Robot& r) { return r.mode == Mode::idle && !r.benched && !r.claimed; });
  }

  // Dispatch again at time t (a move whose robot could set off only then, for a waitless policy).
  void wakeAt(double t) {
    if (t >= wakeAt_) return;
    wakeAt_ = t;
    sim_.scheduleAt(t, [this] {
      if (sim_.now() >= wakeAt_) wakeAt_ = kForever;
      changed_ = true;
      dispatch();
    });
  }

  // Offers the policy's moves (by default the first unstarted ones in plan order) and starts
  // each it admits and a robot can be scheduled for; runs after every change that can unblock
  // one (a robot idle, a bar gone or added).
  void dispatch() {
    if (!changed_) return;
    changed_ = false;
    sendHome();
    std::vector<Pending> pending;
    for (const InFlight& f : inFlight_) pending.push_back(Pending{f.task, true, f.detached});
    const std::vector<const Task*> offer = policy_->offer(tasks_, started_, nextMove_, robots_.size());
    planning::RemovalSeries structure(structure_, pendingDetaches(pending, offer));
    std::vector<const Task*> admitted;
    for (const Task* move : offer) {
      if (!assignment_.byPriority && !robotAvailable()) break;
      const Task& t = *move;
      const std::size_t m = t.move;
      const bool evicts = m == nextMove_ || assignment_.evictForAll;
      const bool open = taskOpen(t, false);
      std::string why = open ? policy_->admission(t, pending, structure)
                             : "waits: its element or a bar of its path is held";
      if (!open && evicts) evictFor(t);
      if (why.empty() && assignment_.byPriority) {
        admitted.push_back(&t);
      } else if (why.empty()) {
        why = start(t);
        if (why.empty()) {
          pending.push_back(Pending{&t, true, false});
          continue;
        }
      }
      if (m == nextMove_ && !why.empty()) blocked_ = why;
      pending.push_back(Pending{&t, false, false});
    }
    policy_->prioritize(admitted);
    // Robots go to the admitted moves in priority order; a move whose best robot would have to
    // wait claims that robot until the next dispatch, so no lower one takes it meanwhile.
    std::size_t failed = 0;
    for (const Task* t : admitted) {
      if (!robotAvailable() || failed > kMaxFailedStarts) break;
      const std::string why = start(*t);
      if (t->move == nextMove_ && !why.empty()) blocked_ = why;
      failed += why.empty() ? 0 : 1;
    }
    for (Robot& r : robots_) r.claimed = false;
    if (nextMove_ < tasks_.size()) return;
    for (Robot& r : robots_) {
      if (idle(r.id)) r.sentHome = true;
    }
    sendHome();
  }

  // Starts admitted task t with the robot that can be ready for it first; else why not (a
  // waitless policy's move whose robot would have to wait dispatches again when it could go).
  std::string start(const Task& t) {
    auto it = itineraryFor(t);
    if (!it) {
      if (t.move == nextMove_ || assignment_.evictForAll) evictFor(t);
      return "cannot start: idle robots or elements about to move stand on every way to it";
    }
    if (assignment_.waitless && it->t0 > sim_.now() + Reservations::kMargin) {
      wakeAt(it->t0);
      robots_[it->robot].claimed = true;
      return "waits for its robot's way to clear";
    }
    begin(t, std::move(*it));
    return {};
  }

  // Idle robots on some way to task t (on its bars or nodes) go home.
  void evictFor(const Task& t) {
    if (const auto route = approachIgnoringIdle(t)) {
      std::vector<std::size_t> slots = t.pathBars;
      if (t.fromBar) slots.push_back(*t.fromBar);
      for (const Node& n : t.path) slots.push_back(nodeSlot(n));
      for (const RouteState& s : *route) {
        slots.push_back(s.bar);
        slots.push_back(nodeSlotOf(s));
      }
      evict(slots);
    }
  }

  // Idle robots holding one of the reservation slots (bars or nodes) go home.
  void evict(const std::vector<std::size_t>& slots) {
    bool more = false;
    for (std::size_t slot : slots) {
      const auto holder = reservations_.holderForever(slot, std::nullopt);
      if (!holder || !idle(*holder) || robots_[*holder].sentHome) continue;
      robots_[*holder].sentHome = more = true;
    }
    if (more) sendHome();
  }

  // Every robot sent home climbs down as soon as a way to the ground is free of open-ended
  // holds; one that has none sends home the idle robots in its way. The robot nearest the
  // ground always has a way free of idle robots, so this ends.
  void sendHome() {
    for (Robot& r : robots_) {
      if (!idle(r.id) || !r.sentHome) continue;
      if (auto route = homeRoute(r, false)) {
        Itinerary it;
        it.robot = r.id;
        Pose pose = *r.pose;
        it.ops = routeOps(*route, false, pose);
        pushOp(it.ops, Action::release, index_.id(pose.bar), pose.node, std::nullopt, timing_.release_s, std::nullopt);
        if (schedule(it, r.id)) {
          commit(r, std::move(it), Mode::leaving);
          continue;
        }
      }
      if (auto blocked = homeRoute(r, true)) {
        std::vector<std::size_t> slots;
        for (const RouteState& s : *blocked) {
          slots.push_back(s.bar);
          slots.push_back(nodeSlotOf(s));
        }
        evict(slots);
      }
    }
  }

  std::optional<Route> homeRoute(const Robot& r, bool ignoreIdle) const {
    const auto usable = [&](const RouteState& s) { return stateOpen(s, r.id, ignoreIdle); };
    const auto exit = [&](const RouteState& s) { return isEntry(s); };
    const RouteState from[] = {stateOf(*r.pose)};
    return routes_.shortest(from, usable, exit);
  }

  void begin(const Task& t, Itinerary it) {
    Robot& r = robots_[it.robot];
    agentsLog().debug("t={} robot {} takes move {} (ready at {} s)", sim_.now(), r.id, t.move, it.ready);
    r.task = t.move;
    inFlight_.push_back(InFlight{&t, false});
    started_[t.move] = 1;
    while (nextMove_ < tasks_.size() && started_[nextMove_]) ++nextMove_;
    commit(r, std::move(it), Mode::working);
  }

  // Books the itinerary's holds and starts it, waiting first until its start time.
  void commit(Robot& r, Itinerary it, Mode mode) {
    const double now = sim_.now();
    for (const auto& [slot, until] : it.heldUntil) reservations_.close(slot, r.id, it.t0 + until);
    for (const Occupancy& o : it.holds) {
      reservations_.prune(o.bar, now);
      reservations_.add(o.bar, r.id, it.t0 + o.from, o.to == kForever ? kForever : it.t0 + o.to);
    }
    r.ops.clear();
    if (it.t0 > now || now > r.idleSince) {
      const std::optional<std::size_t> bar = r.pose ? std::optional<std::size_t>(index_.id(r.pose->bar)) : std::nullopt;
      r.ops.push_back(Op{Action::wait, bar, r.pose ? r.pose->node : Node{}, std::nullopt, it.t0 - now, r.pose});
    }
    r.ops.insert(r.ops.end(), it.ops.begin(), it.ops.end());
    r.mode = mode;
    r.sentHome = false;
    r.opStart = r.idleSince;
    scheduleFront(r);
  }

  // ---- execution ------------------------------------------------------------------------

  // The robot's next op ends `seconds` from now; a wait row reaches back to when it went idle.
  void scheduleFront(Robot& r) {
    const std::size_t id = r.id;
    if (r.ops.front().action != Action::wait) r.opStart = sim_.now();
    sim_.schedule(r.ops.front().seconds, [this, id] { completeOp(robots_[id]); });
  }

  void finishItinerary(Robot& r) {
    r.mode = Mode::idle;
    r.idleSince = sim_.now();
    r.task.reset();
    changed_ = true;
  }

  void fail(const std::string& why) {
    if (failure_.empty()) failure_ = "t=" + std::to_string(sim_.now()) + " s: " + why;
  }

  void completeOp(Robot& r) {
    const Op op = r.ops.front();
    r.ops.pop_front();
    TraceRow row{r.id, op.action, r.opStart, sim_.now(), op.element, op.node, std::nullopt};
    if (op.bar) row.b = otherEnd(index_.bar(*op.bar), op.node);
    if (op.action == Action::wait && !op.bar) row.a.reset();
    if (row.end > row.start || op.action != Action::wait) trace_.push_back(row);
    apply(r, op);
    r.pose = op.after;
    if (r.ops.empty()) {
      finishItinerary(r);
    } else {
      scheduleFront(r);
    }
    dispatch();
  }

  void apply(Robot& r, const Op& op) {
    switch (op.action) {
      case Action::grip:
        r.grips.push_back(*op.bar);
        break;
      case Action::release:
        r.grips.erase(std::remove(r.grips.begin(), r.grips.end(), *op.bar), r.grips.end());
        if (r.grips.empty() && (!planning::touchesGround(index_.bar(*op.bar)) || op.node.z != 0)) {
          fail("robot " + std::to_string(r.id) + " let go of the structure away from the ground");
        }
        break;
      case Action::detach:
        r.grips.erase(std::remove(r.grips.begin(), r.grips.end(), *op.bar), r.grips.end());
        structure_.remove(*op.bar);
        reservations_.clear(*op.bar);
        r.carrying = op.element;
        markDetached(r);
        structureChanged("robot " + std::to_string(r.id) + " detached element " + std::to_string(*op.element));
        break;
      case Action::retrieve:
        structure_.unstore(index_.nodeId(op.node), planning::typeOf(plan_.source.bars[*op.element]));
        r.carrying = op.element;
        markDetached(r);
        break;
      case Action::attach:
        structure_.add(*op.bar);
        finishMove(r);
        structureChanged("robot " + std::to_string(r.id) + " attached element " + std::to_string(*op.element));
        break;
      case Action::store:
        structure_.store(index_.nodeId(op.node), planning::typeOf(plan_.source.bars[*op.element]));
        finishMove(r);
        break;
      default:
        break;
    }
  }

  void markDetached(const Robot& r) {
    for (InFlight& f : inFlight_) {
      if (f.task->move == *r.task) f.detached = true;
    }
    changed_ = true;
  }

  void finishMove(Robot& r) {
    r.carrying.reset();
    inFlight_.erase(std::remove_if(inFlight_.begin(), inFlight_.end(),
                                   [&](const InFlight& f) { return f.task->move == *r.task; }),
                    inFlight_.end());
    ++done_;
    policy_->finished(tasks_[*r.task]);
    makespan_ = sim_.now();
    changed_ = true;
  }

  // The self-check (rules 1, 3 and 4 of docs/simulator.md) after a detach or an attach.
  void structureChanged(const std::string& what) {
    changed_ = true;
    if (!options_.check) return;
    if (const planning::Breach b = structure_.check()) {
      if (b.kind == planning::Breach::Kind::storedOff) {
        return fail(what + ": elements stored at " + planning::toString(index_.node(b.at)) + " are off the structure");
      }
      return fail(what + ": " + describe(structure_, b));
    }
    for (const Robot& robot : robots_) {
      for (std::size_t bar : robot.grips) {
        if (!structure_.present(bar)) {
          return fail(what + ": robot " + std::to_string(robot.id) + " grips " + planning::toString(index_.bar(bar)) +
                      ", which is not present");
        }
        if (!reservations_.heldBy(bar, robot.id, sim_.now())) {
          return fail(what + ": robot " + std::to_string(robot.id) + " grips " + planning::toString(index_.bar(bar)) +
                      " without holding it");
        }
      }
      if (robot.pose && robot.grips.empty()) return fail(what + ": robot " + std::to_string(robot.id) + " grips nothing");
    }
  }

  std::string describeRobots() const {
    std::string out;
    for (const Robot& r : robots_) {
      if (!out.empty()) out += ", ";
      out += "robot " + std::to_string(r.id);
      if (!r.pose) {
        out += " waits in the depot";
      } else if (r.mode == Mode::idle) {
        out += " waits on " + planning::toString(r.pose->bar);
      } else {
        out += " is busy on " + planning::toString(r.pose->bar);
      }
    }
    return out;
  }

  const planning::Plan& plan_;
  const SimOptions& options_;
  const std::unique_ptr<DispatchPolicy> policy_;
  Assignment assignment_;
  const HingeTiming& timing_;
  BarIndex index_;
  planning::LiveStructure structure_;  // over index_'s bar and node ids
  RoutePlanner routes_;
  std::vector<Task> tasks_;
  Reservations reservations_;
  std::vector<Robot> robots_;
  std::vector<InFlight> inFlight_;
  std::vector<char> started_;
  // scratch for nearestApproach: the idle robot on each bar and at each node, empty between calls
  mutable std::vector<std::optional<std::size_t>> idleOn_;
  mutable std::vector<std::optional<std::size_t>> idleAt_;  // the idle robot whose hinge is at each node
  engine::Simulation sim_;
  Trace trace_;
  std::size_t nextMove_ = 0;
  std::size_t done_ = 0;
  double makespan_ = 0;
  std::uint64_t cap_ = 0;
  bool changed_ = true;
  double wakeAt_ = kForever;  // the earliest dispatch wakeAt() has scheduled
  std::string blocked_;
  std::string failure_;
};

}  // namespace

std::string_view toString(SimStatus status) {
  switch (status) {
    case SimStatus::completed: return "completed";
    case SimStatus::deadlock: return "deadlock";
    case SimStatus::livelock: return "livelock";
    case SimStatus::violation: return "violation";
  }
  return "unknown";
}

SimResult simulate(const planning::Plan& plan, const SimOptions& options) {
  checkRobotCount(options.robots);
  validate(options.timing, "timing");
  const planning::PlanCheck check = planning::checkPlan(plan);
  if (!check.ok) throw DataError("the plan does not check: " + check.violation);
  StartPositions starts = options.starts ? *options.starts
                                         : defaultStartPositions(plan.source, options.robots, options.seed);
  if (starts.size() != static_cast<std::size_t>(options.robots)) {
    throw DataError("start positions name " + std::to_string(starts.size()) + " robot(s), expected " +
                    std::to_string(options.robots));
  }
  validateStartPositions(starts, plan.source, "start positions");
  Executor executor(plan, options, starts);
  return executor.run();
}

}  // namespace trussmorph::agents
