#include "agents/executor.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <stdexcept>

#include "agents/bar_index.hpp"
#include "agents/log.hpp"
#include "agents/robot.hpp"
#include "agents/route_planner.hpp"
#include "agents/structure_state.hpp"
#include "agents/task.hpp"
#include "engine/simulation.hpp"
#include "planning/check_plan.hpp"
#include "planning/errors.hpp"

namespace trussmorph::agents {

namespace {

using planning::Bar;
using planning::Node;

constexpr int kNobody = -1;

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
  std::vector<std::size_t> locks;      // bar ids this robot has locked
  std::vector<std::size_t> escape;     // locked bars of its way back to the depot
};

// A robot's way to a move: the approach (from its bar, or from the depot through `entry`),
// the route home afterwards, and every bar it must lock.
struct Assignment {
  std::size_t robot = 0;
  std::optional<RouteState> entry;
  Route approach;
  Route escape;
  std::vector<std::size_t> locks;
  double arrival = 0;  // seconds until it stands ready at the move's first node
};

bool contains(const std::vector<std::size_t>& v, std::size_t x) { return std::find(v.begin(), v.end(), x) != v.end(); }

void addUnique(std::vector<std::size_t>& v, std::size_t x) {
  if (!contains(v, x)) v.push_back(x);
}

class Executor {
 public:
  Executor(const planning::Plan& plan, const SimOptions& options, const StartPositions& starts)
      : plan_(plan),
        options_(options),
        timing_(options.timing),
        index_(plan),
        structure_(index_, plan.source.bars),
        routes_(index_, timing_),
        tasks_(tasksFromPlan(plan, index_)),
        owner_(index_.size(), kNobody) {
    robots_.resize(starts.size());
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      Robot& robot = robots_[r];
      robot.id = r;
      TraceRow row{r, Action::start, 0, 0, std::nullopt, std::nullopt, std::nullopt};
      if (starts[r]) {
        const std::size_t bar = index_.id(*starts[r]);
        robot.pose = Pose{*starts[r], startNode(*starts[r])};
        robot.grips = {bar};
        lock(robot, bar);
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
      if (std::string why = structure_.problem(); !why.empty()) {
        result.status = SimStatus::violation;
        result.reason = "at the end: " + why;
      } else if (structure_.bars() != planning::finalBars(plan_)) {
        result.status = SimStatus::violation;
        result.reason = "at the end: the structure differs from the plan's final structure";
      }
    }
    result.makespan = makespan_;
    result.events = sim_.eventsFired();
    result.movesDone = done_;
    result.finalBars = structure_.bars();
    std::stable_sort(trace_.begin(), trace_.end(), [](const TraceRow& x, const TraceRow& y) {
      return x.start != y.start ? x.start < y.start : x.robot < y.robot;
    });
    for (const TraceRow& row : trace_) result.endTime = std::max(result.endTime, row.end);
    result.trace = std::move(trace_);
    return result;
  }

 private:
  // ---- locks ----------------------------------------------------------------------------

  void lock(Robot& robot, std::size_t bar) {
    owner_[bar] = static_cast<int>(robot.id);
    addUnique(robot.locks, bar);
  }

  bool needs(const Robot& robot, std::size_t bar) const {
    if (contains(robot.grips, bar) || contains(robot.escape, bar)) return true;
    return std::any_of(robot.ops.begin(), robot.ops.end(), [&](const Op& op) { return op.bar == bar; });
  }

  void unlockUnneeded(Robot& robot) {
    auto& locks = robot.locks;
    const auto keep = std::stable_partition(locks.begin(), locks.end(), [&](std::size_t bar) {
      return needs(robot, bar);
    });
    for (auto it = keep; it != locks.end(); ++it) owner_[*it] = kNobody;
    if (keep != locks.end()) routesChanged_ = true;
    locks.erase(keep, locks.end());
  }

  bool idleOnStructure(int owner) const {
    return owner != kNobody && robots_[static_cast<std::size_t>(owner)].mode == Mode::idle &&
           robots_[static_cast<std::size_t>(owner)].pose.has_value();
  }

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
    pose = afterTranslate(pose);
    pushOp(ops, Action::translate, bar, from, element, timing_.translateSeconds(pose.bar), pose);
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

  // Climbing on from the depot, then the approach route; `pose` ends at the approach's end.
  std::vector<Op> approachOps(const Assignment& a, Pose& pose) const {
    std::vector<Op> ops;
    if (a.entry) {
      const Bar& bar = index_.bar(a.entry->bar);
      pose = Pose{bar, a.entry->end == 0 ? bar.a : bar.b};
      pushOp(ops, Action::grip, a.entry->bar, pose.node, std::nullopt, timing_.grip_s, pose);
    }
    follow(ops, pose, a.approach);
    return ops;
  }

  std::vector<Op> taskOps(const Task& t, Pose& pose) const {
    std::vector<Op> ops;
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
    return ops;
  }

  std::vector<Op> leaveOps(Pose pose, const Route& escape) const {
    std::vector<Op> ops;
    follow(ops, pose, escape);
    pushOp(ops, Action::release, index_.id(pose.bar), pose.node, std::nullopt, timing_.release_s, std::nullopt);
    return ops;
  }

  static double seconds(const std::vector<Op>& ops) {
    double total = 0;
    for (const Op& op : ops) total += op.seconds;
    return total;
  }

  // ---- assignment -----------------------------------------------------------------------

  std::size_t tieKey(std::size_t robot) const {
    return (robot + robots_.size() - options_.seed % robots_.size()) % robots_.size();
  }

  RouteState stateOf(const Pose& pose) const {
    const std::size_t bar = index_.id(pose.bar);
    return RouteState{bar, index_.endOf(bar, pose.node)};
  }

  // Where a robot stands to start task t: on the first path bar at the path's first node, or
  // (no hops) on any other bar at that node.
  bool isWorkState(const Task& t, const RouteState& s) const {
    const Node& first = t.path.front();
    const Bar& bar = index_.bar(s.bar);
    if ((s.end == 0 ? bar.a : bar.b) != first) return false;
    if (!t.pathBars.empty()) return s.bar == t.pathBars.front();
    return s.bar != t.fromBar;
  }

  // A plan for `robot` (nullopt: a robot from the depot) to do task t, or nullopt when some bar
  // it needs is locked. With `ignoreIdle`, bars of idle robots count as free.
  std::optional<Assignment> assignmentFor(const Task& t, std::optional<std::size_t> robot, bool ignoreIdle) const {
    const int me = robot ? static_cast<int>(*robot) : kNobody;
    auto free = [&](std::size_t bar) {
      const int o = owner_[bar];
      return o == kNobody || o == me || (ignoreIdle && idleOnStructure(o));
    };
    const std::function<bool(std::size_t)> usable = [&](std::size_t bar) {
      return structure_.present(bar) && bar != t.fromBar && free(bar);
    };
    if (t.fromBar && !free(*t.fromBar)) return std::nullopt;
    for (std::size_t bar : t.pathBars) {
      if (!usable(bar)) return std::nullopt;
    }
    std::vector<RouteState> sources;
    if (robot) {
      sources.push_back(stateOf(*robots_[*robot].pose));
    } else {
      for (std::size_t bar = 0; bar < index_.size(); ++bar) {
        if (!usable(bar) || !planning::touchesGround(index_.bar(bar))) continue;
        if (index_.bar(bar).a.z == 0) sources.push_back({bar, 0});
        if (index_.bar(bar).b.z == 0) sources.push_back({bar, 1});
      }
    }
    const std::function<bool(const RouteState&)> atWork = [&](const RouteState& s) { return isWorkState(t, s); };
    auto approach = routes_.shortest(sources, usable, atWork);
    if (!approach) return std::nullopt;
    const RouteState end = t.pathBars.empty()
                               ? approach->back()
                               : RouteState{t.pathBars.back(), index_.endOf(t.pathBars.back(), t.path.back())};
    const std::function<bool(const RouteState&)> exit = [&](const RouteState& s) {
      const Bar& bar = index_.bar(s.bar);
      return (s.end == 0 ? bar.a : bar.b).z == 0;
    };
    const RouteState from[] = {end};
    auto escape = routes_.shortest(from, usable, exit);
    if (!escape) return std::nullopt;
    Assignment a;
    a.robot = robot.value_or(0);
    if (!robot) a.entry = approach->front();
    a.approach = std::move(*approach);
    a.escape = std::move(*escape);
    for (const RouteState& s : a.approach) addUnique(a.locks, s.bar);
    if (t.fromBar) addUnique(a.locks, *t.fromBar);
    for (std::size_t bar : t.pathBars) addUnique(a.locks, bar);
    for (const RouteState& s : a.escape) addUnique(a.locks, s.bar);
    Pose pose = robot ? *robots_[*robot].pose : Pose{};
    a.arrival = seconds(approachOps(a, pose));
    return a;
  }

  std::optional<std::size_t> firstInDepot() const {
    std::optional<std::size_t> best;
    for (const Robot& r : robots_) {
      if (r.mode != Mode::idle || r.pose) continue;
      if (!best || tieKey(r.id) < tieKey(*best)) best = r.id;
    }
    return best;
  }

  std::optional<Assignment> bestAssignment(const Task& t) const {
    std::optional<Assignment> best;
    auto consider = [&](std::optional<Assignment> a) {
      if (!a) return;
      if (!best || a->arrival < best->arrival || (a->arrival == best->arrival && tieKey(a->robot) < tieKey(best->robot))) {
        best = std::move(a);
      }
    };
    for (const Robot& r : robots_) {
      if (r.mode == Mode::idle && r.pose) consider(assignmentFor(t, r.id, false));
    }
    if (const auto depot = firstInDepot()) {
      auto a = assignmentFor(t, std::nullopt, false);
      if (a) a->robot = *depot;
      consider(std::move(a));
    }
    return best;
  }

  // ---- dispatch -------------------------------------------------------------------------

  std::vector<std::size_t> storageNodes() const {
    std::vector<std::size_t> nodes;
    for (const auto& [node, count] : storage_) {
      if (count > 0) nodes.push_back(node);
    }
    return nodes;
  }

  void dispatch() {
    while (nextMove_ < tasks_.size()) {
      const Task& t = tasks_[nextMove_];
      if (admissionDirty_) {
        admissionProblem_ = admission(options_.policy, t, inFlight_, structure_, storageNodes());
        admissionDirty_ = false;
        routesChanged_ = true;
      }
      if (!admissionProblem_.empty()) {
        blocked_ = admissionProblem_;
        return;
      }
      if (!routesChanged_) return;
      routesChanged_ = false;
      auto a = bestAssignment(t);
      if (!a) {
        blocked_ = "cannot start: every way to it crosses bars locked by robots at work";
        evictFor(t);
        return;
      }
      begin(t, *a);
      ++nextMove_;
      admissionDirty_ = true;
    }
    for (Robot& r : robots_) {
      if (r.mode == Mode::idle && r.pose) leave(r);
    }
  }

  // Idle robots whose bars block every way to task t go home.
  void evictFor(const Task& t) {
    const auto a = assignmentFor(t, std::nullopt, true);
    if (!a) return;
    for (std::size_t bar : a->locks) {
      if (idleOnStructure(owner_[bar])) leave(robots_[static_cast<std::size_t>(owner_[bar])]);
    }
  }

  void endIdle(Robot& r) {
    if (sim_.now() > r.idleSince) {
      TraceRow row{r.id, Action::wait, r.idleSince, sim_.now(), std::nullopt, std::nullopt, std::nullopt};
      if (r.pose) {
        row.a = r.pose->node;
        row.b = otherEnd(r.pose->bar, r.pose->node);
      }
      trace_.push_back(row);
    }
  }

  void begin(const Task& t, const Assignment& a) {
    Robot& r = robots_[a.robot];
    endIdle(r);
    agentsLog().debug("t={} robot {} takes move {} (arrives in {} s)", sim_.now(), r.id, t.move, a.arrival);
    Pose pose = r.pose.value_or(Pose{});
    std::vector<Op> ops = approachOps(a, pose);
    std::vector<Op> work = taskOps(t, pose);
    ops.insert(ops.end(), work.begin(), work.end());
    r.ops.assign(ops.begin(), ops.end());
    r.escape.clear();
    for (const RouteState& s : a.escape) addUnique(r.escape, s.bar);
    for (std::size_t bar : a.locks) lock(r, bar);
    unlockUnneeded(r);
    r.mode = Mode::working;
    r.task = t.move;
    inFlight_.push_back(InFlight{&t, false});
    startNextOp(r);
  }

  void leave(Robot& r) {
    endIdle(r);
    Pose pose = *r.pose;
    Route escape;
    for (const RouteState& s : escapeRoute(r)) escape.push_back(s);
    const std::vector<Op> ops = leaveOps(pose, escape);
    r.ops.assign(ops.begin(), ops.end());
    r.escape.clear();
    r.mode = Mode::leaving;
    startNextOp(r);
  }

  // The route home over the robot's own locked bars (it always holds one).
  Route escapeRoute(const Robot& r) const {
    const std::function<bool(std::size_t)> mine = [&](std::size_t bar) {
      return structure_.present(bar) && owner_[bar] == static_cast<int>(r.id);
    };
    const std::function<bool(const RouteState&)> exit = [&](const RouteState& s) {
      const Bar& bar = index_.bar(s.bar);
      return (s.end == 0 ? bar.a : bar.b).z == 0;
    };
    const RouteState from[] = {stateOf(*r.pose)};
    auto route = routes_.shortest(from, mine, exit);
    if (!route) throw std::logic_error("robot " + std::to_string(r.id) + " holds no way back to the depot");
    return *route;
  }

  // ---- execution ------------------------------------------------------------------------

  void startNextOp(Robot& r) {
    if (r.ops.empty()) {
      finishItinerary(r);
      return;
    }
    r.opStart = sim_.now();
    const std::size_t id = r.id;
    sim_.schedule(r.ops.front().seconds, [this, id] { completeOp(robots_[id]); });
  }

  void finishItinerary(Robot& r) {
    r.mode = Mode::idle;
    r.idleSince = sim_.now();
    r.task.reset();
    routesChanged_ = true;
  }

  void fail(const std::string& why) {
    if (failure_.empty()) failure_ = "t=" + std::to_string(sim_.now()) + " s: " + why;
  }

  void completeOp(Robot& r) {
    const Op op = r.ops.front();
    r.ops.pop_front();
    TraceRow row{r.id, op.action, r.opStart, sim_.now(), op.element, op.node, std::nullopt};
    if (op.bar) row.b = otherEnd(index_.bar(*op.bar), op.node);
    trace_.push_back(row);
    apply(r, op);
    r.pose = op.after;
    unlockUnneeded(r);
    startNextOp(r);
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
        r.carrying = op.element;
        markDetached(r);
        structureChanged("robot " + std::to_string(r.id) + " detached element " + std::to_string(*op.element));
        break;
      case Action::retrieve:
        --storage_[index_.nodeId(op.node)];
        r.carrying = op.element;
        markDetached(r);
        break;
      case Action::attach:
        structure_.add(*op.bar);
        finishMove(r);
        structureChanged("robot " + std::to_string(r.id) + " attached element " + std::to_string(*op.element));
        break;
      case Action::store:
        ++storage_[index_.nodeId(op.node)];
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
    admissionDirty_ = true;
  }

  void finishMove(Robot& r) {
    r.carrying.reset();
    inFlight_.erase(std::remove_if(inFlight_.begin(), inFlight_.end(),
                                   [&](const InFlight& f) { return f.task->move == *r.task; }),
                    inFlight_.end());
    ++done_;
    makespan_ = sim_.now();
    admissionDirty_ = true;
  }

  // The self-check (rules 1, 3 and 4 of docs/simulator.md) after a detach or an attach.
  void structureChanged(const std::string& what) {
    routesChanged_ = true;
    if (!options_.check) return;
    if (std::string why = structure_.problem(); !why.empty()) return fail(what + ": " + why);
    for (const Robot& robot : robots_) {
      for (std::size_t bar : robot.grips) {
        if (!structure_.present(bar)) {
          return fail(what + ": robot " + std::to_string(robot.id) + " grips " + planning::toString(index_.bar(bar)) +
                      ", which is not present");
        }
        if (owner_[bar] != static_cast<int>(robot.id)) {
          return fail(what + ": robot " + std::to_string(robot.id) + " grips an unreserved bar");
        }
      }
      if (robot.pose && robot.grips.empty()) return fail(what + ": robot " + std::to_string(robot.id) + " grips nothing");
    }
    for (const auto& [node, count] : storage_) {
      if (count > 0 && !structure_.nodeTouched(node)) {
        return fail(what + ": elements stored at " + planning::toString(index_.node(node)) + " are off the structure");
      }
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
  const HingeTiming& timing_;
  BarIndex index_;
  StructureState structure_;
  RoutePlanner routes_;
  std::vector<Task> tasks_;
  std::vector<int> owner_;  // robot locking each bar, or kNobody
  std::vector<Robot> robots_;
  std::map<std::size_t, std::size_t> storage_;  // node id -> stored elements
  std::vector<InFlight> inFlight_;
  engine::Simulation sim_;
  Trace trace_;
  std::size_t nextMove_ = 0;
  std::size_t done_ = 0;
  double makespan_ = 0;
  std::uint64_t cap_ = 0;
  bool admissionDirty_ = true;
  bool routesChanged_ = true;
  std::string admissionProblem_;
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
  if (options.robots < 1) throw UsageError("--robots must be at least 1, got " + std::to_string(options.robots));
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
