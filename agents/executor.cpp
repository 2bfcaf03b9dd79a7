#include "agents/executor.hpp"

#include <algorithm>
#include <iterator>
#include <memory>
#include <span>

#include "agents/bar_index.hpp"
#include "agents/execution_observer.hpp"
#include "agents/fleet.hpp"
#include "agents/itinerary.hpp"
#include "agents/log.hpp"
#include "agents/reservations.hpp"
#include "agents/robot.hpp"
#include "agents/robot_assigner.hpp"
#include "agents/route_planner.hpp"
#include "agents/rule_monitor.hpp"
#include "agents/step_off.hpp"
#include "agents/task.hpp"
#include "agents/trace_recorder.hpp"
#include "core/errors.hpp"
#include "engine/simulation.hpp"
#include "planning/check_plan.hpp"

namespace trussmorph::agents {

namespace {

using planning::Node;

// How many admitted moves a priority dispatch tries that cannot start (no robot is
// free on a way to them, or theirs would wait) before it leaves the rest to the next dispatch.
constexpr std::size_t kMaxFailedStarts = 8;

struct InFlight {
  const Task* task = nullptr;
  bool detached = false;
};

// The dispatcher and the robots' clock: offers the policy's moves, starts them with the robots
// the assigner picks (itineraries from the builder, booked in the reservations), runs each
// robot's actions on the engine and tells the observers (trace recorder, rule monitor) as each
// ends.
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
        build_(index_, timing_, structure_),
        assign_(index_, timing_, routes_, build_, structure_, reservations_, robots_, assignment_, options.seed),
        stepOff_(index_.size() + index_.nodeCount()),
        recorder_(index_),
        monitor_(plan, index_, structure_, reservations_, robots_, options.check) {
    assignment_ = policy_->prepare(DispatchSetup{tasks_, &index_, &structure_, &timing_, starts.size()});
    robots_.resize(starts.size());
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      RobotState& robot = robots_[r];
      robot.id = r;
      robot.benched = r >= assignment_.robotsUsed;
      // The default spread is prefix-consistent: the robots used stand where as many robots
      // would, and the benched ones start in the depot. From a start file they climb down.
      const std::optional<planning::Bar> at = robot.benched && !options.starts ? std::nullopt : starts[r];
      robot.sentHome = robot.benched && at.has_value();
      Op start{Action::start, std::nullopt, Node{}, std::nullopt, 0, std::nullopt};
      if (at) {
        const std::size_t bar = index_.id(*at);
        robot.pose = Pose{*at, startNode(*at)};
        robot.grips = {bar};
        reservations_.add(bar, r, 0, kForever);
        reservations_.add(build_.nodeSlot(robot.pose->node), r, 0, kForever);
        start = Op{Action::start, bar, robot.pose->node, std::nullopt, 0, robot.pose};
      }
      for (ExecutionObserver* o : observers_) o->onActionEnded(robot, start, 0, 0);
    }
    std::size_t work = 0;
    for (const Task& t : tasks_) work += 8 + 4 * t.pathBars.size();
    cap_ = options.maxEvents ? options.maxEvents : 100000 + 64 * work + 1000 * robots_.size();
  }

  SimResult run() {
    sim_.schedule(0, [this] { dispatch(); });
    SimResult result;
    while (monitor_.failure().empty() && sim_.step()) {
      if (sim_.eventsFired() >= cap_ && !sim_.empty()) {
        result.status = SimStatus::livelock;
        result.reason = "hit the cap of " + std::to_string(cap_) + " events with " +
                        std::to_string(tasks_.size() - done_) + " move(s) unfinished; " + describeRobots();
        break;
      }
    }
    if (!monitor_.failure().empty()) {
      result.status = SimStatus::violation;
      result.reason = monitor_.failure();
    } else if (result.status != SimStatus::livelock && done_ < tasks_.size()) {
      result.status = SimStatus::deadlock;
      result.reason = "no robot can progress with " + std::to_string(tasks_.size() - done_) +
                      " move(s) unfinished: move " + std::to_string(nextMove_) + " " + blocked_ + "; " +
                      describeRobots();
    }
    if (result.status == SimStatus::completed) {
      if (std::string why = monitor_.atEnd(); !why.empty()) {
        result.status = SimStatus::violation;
        result.reason = std::move(why);
      }
    }
    const RobotAssigner::SearchCounts& searches = assign_.searchCounts();
    agentsLog().debug("assigner: {} fresh nearest-robot searches, {} stopped at what could win, {} not needed (robots walled in)",
                      searches.fresh, searches.cut, searches.walledIn);
    result.makespan = makespan_;
    result.events = sim_.eventsFired();
    result.movesDone = done_;
    result.finalBars = structure_.bars();
    result.bound = lowerBound(tasks_, index_, timing_, static_cast<int>(robots_.size()));
    result.trace = recorder_.finish();
    for (const TraceRow& row : result.trace) result.endTime = std::max(result.endTime, row.end);
    return result;
  }

 private:
  // ---- dispatch -------------------------------------------------------------------------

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
    if (assign_.robotAvailable()) startMoves();
    for (RobotState& r : robots_) r.claimed = false;
    if (nextMove_ < tasks_.size()) return;
    for (RobotState& r : robots_) {
      if (assign_.idle(r.id)) r.sentHome = true;
    }
    sendHome();
  }

  // The offer and the starts of one dispatch, skipped while no robot is available (with no idle
  // robot, claims ending with each dispatch, nothing can start and nobody can be sent home). The
  // offered moves are asked in turn, in plan order or, with Assignment::byPriority, in priority
  // order with the first unstarted move first; an admitted one gets its robot at once. An
  // admitted move is pending for the later ones, and so is the first unstarted move whatever its
  // answer (docs/simulator.md, no deadlock). A move whose best robot would have to wait claims
  // that robot until the next dispatch, so no lower one takes it meanwhile. By priority, the
  // dispatch ends once more than kMaxFailedStarts admitted moves could not start.
  void startMoves() {
    std::vector<Pending> pending;
    for (const InFlight& f : inFlight_) pending.push_back(Pending{f.task, true, f.detached});
    std::vector<const Task*> order = policy_->offer(tasks_, started_, nextMove_, robots_.size());
    if (assignment_.byPriority) {
      policy_->prioritize(order);
      const auto first = std::find_if(order.begin(), order.end(), [&](const Task* t) { return t->move == nextMove_; });
      if (first != order.end()) std::rotate(order.begin(), first, first + 1);
    }
    // The step-off's ways are the ready offered moves', set once a robot is to spare.
    std::vector<const Task*> ready;
    if (assignment_.stepOff) {
      std::copy_if(order.begin(), order.end(), std::back_inserter(ready), [&](const Task* t) { return policy_->predecessorsDone(*t); });
    }
    std::size_t readyLeft = ready.size();  // ready offered moves after the one asked
    bool waysSet = false;
    planning::RemovalSeries structure(structure_);
    std::size_t failed = 0;
    for (const Task* t : order) {
      if (!assign_.robotAvailable() || (assignment_.byPriority && failed > kMaxFailedStarts)) break;
      if (assignment_.stepOff && policy_->predecessorsDone(*t)) --readyLeft;
      std::string why = admit(*t, pending, structure);
      const bool admitted = why.empty();
      if (admitted) {
        const bool stepOff = assignment_.stepOff && readyLeft + 1 < robots_.size() && readyLeft + 1 < assign_.robotsAvailable();
        if (stepOff && !waysSet) {
          stepOff_.set(ready, build_);
          waysSet = true;
        }
        why = start(*t, stepOff);
        failed += why.empty() ? 0 : 1;
      }
      if (t->move == nextMove_ && !why.empty()) blocked_ = why;
      if (admitted || t->move == nextMove_ || !assignment_.refusedYield) {
        pending.push_back(Pending{t, why.empty(), false});
      }
    }
  }

  // Empty when the policy admits task t now (its element and path free, or held only by idle
  // robots it may take or send home); else why not. Idle robots in the way of a refused move go
  // home if it is the first unstarted one, or for every move with Assignment::evictForAll.
  std::string admit(const Task& t, std::span<const Pending> pending, planning::RemovalSeries& structure) {
    const bool open = assign_.taskOpen(t, assignment_.takeFromWay);
    if (!open && (t.move == nextMove_ || assignment_.evictForAll)) evictFor(t);
    return open ? policy_->admission(t, pending, structure) : "waits: its element or a bar of its path is held";
  }

  // Starts admitted task t with the robot that can be ready for it first, stepping off the ways
  // of stepOff_ at its end if `stepOff`; else why not (a waitless policy's move whose robot would
  // have to wait dispatches again when it could go).
  std::string start(const Task& t, bool stepOff) {
    auto it = assign_.itineraryFor(t, sim_.now(), stepOff ? &stepOff_ : nullptr);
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
    if (const auto route = assign_.approachIgnoringIdle(t)) {
      std::vector<std::size_t> slots = build_.taskSlots(t);
      for (const RouteState& s : *route) {
        slots.push_back(s.bar);
        slots.push_back(build_.nodeSlot(s));
      }
      evict(slots);
    }
  }

  // Idle robots holding one of the reservation slots (bars or nodes) go home.
  void evict(const std::vector<std::size_t>& slots) {
    bool more = false;
    for (std::size_t slot : slots) {
      const auto holder = reservations_.holderForever(slot, std::nullopt);
      if (!holder || !assign_.idle(*holder) || robots_[*holder].sentHome) continue;
      robots_[*holder].sentHome = more = true;
    }
    if (more) sendHome();
  }

  // Every robot sent home climbs down as soon as a way to the ground is free of open-ended
  // holds; one that has none sends home the idle robots in its way. The robot nearest the
  // ground always has a way free of idle robots, so this ends.
  void sendHome() {
    for (RobotState& r : robots_) {
      if (!assign_.idle(r.id) || !r.sentHome) continue;
      if (auto route = assign_.homeRoute(r, false)) {
        Itinerary it;
        it.robot = r.id;
        Pose pose = *r.pose;
        it.ops = build_.routeOps(*route, false, pose);
        build_.leaveOps(it.ops, pose);
        if (assign_.schedule(it, r.id, sim_.now())) {
          commit(r, std::move(it), Mode::leaving);
          continue;
        }
      }
      if (auto blocked = assign_.homeRoute(r, true)) {
        std::vector<std::size_t> slots;
        for (const RouteState& s : *blocked) {
          slots.push_back(s.bar);
          slots.push_back(build_.nodeSlot(s));
        }
        evict(slots);
      }
    }
  }

  void begin(const Task& t, Itinerary it) {
    RobotState& r = robots_[it.robot];
    agentsLog().debug("t={} robot {} takes move {} (ready at {} s)", sim_.now(), r.id, t.move, it.ready);
    r.task = t.move;
    assign_.started(t);
    inFlight_.push_back(InFlight{&t, false});
    started_[t.move] = 1;
    while (nextMove_ < tasks_.size() && started_[nextMove_]) ++nextMove_;
    commit(r, std::move(it), Mode::working);
  }

  // Books the itinerary's holds and starts it, waiting first until its start time.
  void commit(RobotState& r, Itinerary it, Mode mode) {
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

  // The robot's next op ends `seconds` from now; the wait before an itinerary reaches back to
  // when the robot went idle (commit() sets opStart), a wait inside it starts now.
  void scheduleFront(RobotState& r) {
    const std::size_t id = r.id;
    if (r.ops.front().action != Action::wait) r.opStart = sim_.now();
    sim_.schedule(r.ops.front().seconds, [this, id] { completeOp(robots_[id]); });
  }

  void finishItinerary(RobotState& r) {
    r.mode = Mode::idle;
    r.idleSince = sim_.now();
    r.task.reset();
    changed_ = true;
  }

  void completeOp(RobotState& r) {
    const Op op = r.ops.front();
    r.ops.pop_front();
    apply(r, op);
    for (ExecutionObserver* o : observers_) o->onActionEnded(r, op, r.opStart, sim_.now());
    r.pose = op.after;
    if (r.ops.empty()) {
      finishItinerary(r);
    } else {
      r.opStart = sim_.now();
      scheduleFront(r);
    }
    dispatch();
  }

  void apply(RobotState& r, const Op& op) {
    switch (op.action) {
      case Action::grip:
        r.grips.push_back(*op.bar);
        break;
      case Action::release:
        r.grips.erase(std::remove(r.grips.begin(), r.grips.end(), *op.bar), r.grips.end());
        break;
      case Action::detach:
        r.grips.erase(std::remove(r.grips.begin(), r.grips.end(), *op.bar), r.grips.end());
        structure_.remove(*op.bar);
        assign_.barChanged(*op.bar);
        reservations_.clear(*op.bar);
        r.carrying = op.element;
        markDetached(r);
        break;
      case Action::retrieve:
        structure_.unstore(index_.nodeId(op.node), planning::typeOf(plan_.source.bars[*op.element]));
        r.carrying = op.element;
        markDetached(r);
        break;
      case Action::attach:
        structure_.add(*op.bar);
        assign_.barChanged(*op.bar);
        finishMove(r);
        break;
      case Action::store:
        structure_.store(index_.nodeId(op.node), planning::typeOf(plan_.source.bars[*op.element]));
        finishMove(r);
        break;
      default:
        break;
    }
  }

  void markDetached(const RobotState& r) {
    for (InFlight& f : inFlight_) {
      if (f.task->move == *r.task) f.detached = true;
    }
    changed_ = true;
  }

  void finishMove(RobotState& r) {
    r.carrying.reset();
    inFlight_.erase(std::remove_if(inFlight_.begin(), inFlight_.end(),
                                   [&](const InFlight& f) { return f.task->move == *r.task; }),
                    inFlight_.end());
    ++done_;
    policy_->finished(tasks_[*r.task]);
    makespan_ = sim_.now();
    changed_ = true;
  }

  std::string describeRobots() const {
    std::string out;
    for (const RobotState& r : robots_) {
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
  std::vector<RobotState> robots_;
  std::vector<InFlight> inFlight_;
  std::vector<char> started_;
  ItineraryBuilder build_;
  RobotAssigner assign_;
  StepOffWays stepOff_;  // the ways robots step off this dispatch (Assignment::stepOff)
  TraceRecorder recorder_;
  RuleMonitor monitor_;
  const std::vector<ExecutionObserver*> observers_{&recorder_, &monitor_};
  engine::Simulation sim_;
  std::size_t nextMove_ = 0;
  std::size_t done_ = 0;
  double makespan_ = 0;
  std::uint64_t cap_ = 0;
  bool changed_ = true;
  double wakeAt_ = kForever;  // the earliest dispatch wakeAt() has scheduled
  std::string blocked_;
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
