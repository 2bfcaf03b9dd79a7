#include "agents/check_trace.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <tuple>

#include "agents/hinge_timing.hpp"
#include "agents/robot.hpp"
#include "core/number_format.hpp"
#include "planning/live_structure.hpp"
#include "planning/structure.hpp"

namespace trussmorph::agents {

namespace {

using planning::Bar;
using planning::Location;
using planning::Node;

// Thrown inside the replay to stop at the first broken rule.
struct Broken {
  std::string why;
};

[[noreturn]] void broken(const std::string& why) { throw Broken{why}; }

std::string describe(const Location& where) {
  if (const Bar* b = std::get_if<Bar>(&where)) return "bar " + planning::toString(*b);
  return "node " + planning::toString(std::get<Node>(where));
}

std::string describePath(const std::vector<Node>& path) {
  std::string out;
  for (const Node& n : path) {
    if (!out.empty()) out += ' ';
    out += planning::toString(n);
  }
  return out;
}

struct RobotState {
  bool onStructure = false;
  Node node;
  std::set<Bar> grips;
  std::optional<Bar> swungOnto;         // the bar its last step swung onto
  std::optional<std::size_t> carrying;
  std::optional<std::size_t> move;      // the plan move of the carried element
  std::vector<Node> travelled;          // nodes the carried element passed
};

// A robot's pose as its rows leave it, for timing them: the robot model of robot.hpp applied to
// the actions of the rows (docs/timing.md).
struct PoseState {
  std::optional<Pose> pose;              // nullopt: in the depot
  std::optional<Bar> aimed;              // the bar its free half swung onto
  bool gripsAimed = false;               // and grips it (the next release is of the old bar)
  std::optional<std::size_t> rotateRow;  // a rotate row, timed at the step it prepares
};

class Replay {
 public:
  Replay(const Trace& trace, const planning::Plan& plan, const std::optional<HingeTiming>& timing)
      : trace_(trace), plan_(plan), timing_(timing), live_(planning::LiveStructure::ofPlan(plan)) {
    for (std::size_t e = 0; e < plan.source.bars.size(); ++e) occupant_[plan.source.bars[e]] = e;
    movesOf_.resize(plan.source.bars.size());
    for (std::size_t m = 0; m < plan.moves.size(); ++m) {
      if (plan.moves[m].element < movesOf_.size()) movesOf_[plan.moves[m].element].push_back(m);
    }
  }

  TraceCheck run() {
    TraceCheck result;
    try {
      sequences();
      result.robots = robots_.size();
      for (const auto& [time, phase, row] : points()) {
        current_ = row;
        if (phase != 0) begin(trace_[row]);
        if (phase != 2) end(trace_[row]);
      }
      current_.reset();
      finish();
      if (timing_) durations(*timing_);
    } catch (const Broken& b) {
      result.ok = false;
      result.row = current_;
      result.violation = current_ ? "line " + std::to_string(*current_ + 2) + " (robot " +
                                        std::to_string(trace_[*current_].robot) + " " +
                                        std::string(toString(trace_[*current_].action)) + "): " + b.why
                                  : b.why;
    }
    result.loadedHops = loadedHops_;
    result.makespan = makespan_;
    return result;
  }

 private:
  // Per robot: the first row is `start` at time 0, rows do not overlap, bars and elements are
  // given where the action needs them.
  void sequences() {
    std::size_t count = 0;
    for (std::size_t i = 0; i < trace_.size(); ++i) {
      current_ = i;
      // Every robot has a start row, so ids run below the number of rows.
      if (trace_[i].robot >= trace_.size()) {
        broken("robot id " + std::to_string(trace_[i].robot) + " with only " + std::to_string(trace_.size()) +
               " rows: robot ids are 0..K-1, each with its own rows");
      }
      count = std::max(count, trace_[i].robot + 1);
    }
    robots_.resize(count);
    std::vector<std::optional<std::size_t>> last(count);
    for (std::size_t i = 0; i < trace_.size(); ++i) {
      current_ = i;
      const TraceRow& r = trace_[i];
      const bool first = !last[r.robot];
      if (first != (r.action == Action::start)) broken(first ? "the robot's first row is not start" : "a second start");
      if (first && (r.start != 0 || r.end != 0)) broken("start must be at time 0");
      if (!first && r.start < trace_[*last[r.robot]].end) {
        broken("starts before the robot's previous action ended (line " + std::to_string(*last[r.robot] + 2) + ")");
      }
      last[r.robot] = i;
      const bool needsBar = r.action == Action::rotate || r.action == Action::step || r.action == Action::grip ||
                            r.action == Action::release || r.action == Action::translate ||
                            r.action == Action::detach || r.action == Action::attach;
      const bool needsNode = r.action == Action::store || r.action == Action::retrieve;
      if (needsBar && !rowBar(r)) broken("names no bar");
      if (needsNode && (!r.a || r.b)) broken("must name one node (a) and no b");
      const bool handles = r.action == Action::detach || r.action == Action::attach || r.action == Action::store ||
                           r.action == Action::retrieve;
      if (handles && !r.element) broken("names no element");
    }
    for (std::size_t robot = 0; robot < count; ++robot) {
      if (!last[robot]) {
        current_.reset();
        broken("robot " + std::to_string(robot) + " has no rows");
      }
    }
    current_.reset();
  }

  // Every row's begin and end, in time order; at one instant first the ends of actions that
  // took time, then zero-length actions (phase 1: begin and end), then begins (phase 2).
  std::vector<std::tuple<double, int, std::size_t>> points() const {
    std::vector<std::tuple<double, int, std::size_t>> p;
    for (std::size_t i = 0; i < trace_.size(); ++i) {
      const TraceRow& r = trace_[i];
      if (r.end > r.start) {
        p.emplace_back(r.start, 2, i);
        p.emplace_back(r.end, 0, i);
      } else {
        p.emplace_back(r.start, 1, i);
      }
    }
    std::sort(p.begin(), p.end());
    return p;
  }

  RobotState& robot(const TraceRow& r) { return robots_[r.robot]; }

  void reserve(const Bar& bar, std::size_t robot) {
    const auto [it, fresh] = reservedBy_.emplace(bar, robot);
    if (!fresh && it->second != robot) {
      broken("bar " + planning::toString(bar) + " is already held or reserved by robot " + std::to_string(it->second));
    }
  }

  void unreserve(const Bar& bar, std::size_t robot) {
    const auto it = reservedBy_.find(bar);
    if (it != reservedBy_.end() && it->second == robot) reservedBy_.erase(it);
  }

  void onStructureAtA(const RobotState& s, const TraceRow& r) const {
    if (!s.onStructure) broken("the robot is in the depot");
    if (*r.a != s.node) {
      broken("the robot's hinge is at " + planning::toString(s.node) + ", the row says " + planning::toString(*r.a));
    }
  }

  // The one bar the robot holds, which must be present and touch `node`.
  Bar soleGrip(const RobotState& s, const std::string& what) const {
    if (s.grips.size() != 1) broken(what + " needs exactly one gripped bar, the robot holds " + std::to_string(s.grips.size()));
    return *s.grips.begin();
  }

  void holdsNeighbour(const RobotState& s, const Bar& bar, const std::string& what) const {
    for (const Bar& g : s.grips) {
      if (g != bar && present(g) && planning::touches(g, s.node)) return;
    }
    broken(what + " " + planning::toString(bar) + " while gripping no present bar at " + planning::toString(s.node));
  }

  void begin(const TraceRow& r) {
    RobotState& s = robot(r);
    const auto bar = rowBar(r);
    switch (r.action) {
      case Action::start:
        if (!bar) return;
        if (!present(*bar)) broken("starts on " + planning::toString(*bar) + ", which is not in the structure");
        if (r.a->z != 0) broken("starts on " + planning::toString(*bar) + " away from the ground");
        reserve(*bar, r.robot);
        s = RobotState{true, *r.a, {*bar}, std::nullopt, std::nullopt, std::nullopt, {}};
        arrive(s.node, r.robot);
        return;
      case Action::rotate:
        onStructureAtA(s, r);
        if (!s.grips.count(*bar)) broken("rotates about " + planning::toString(*bar) + ", which it does not grip");
        return;
      case Action::step: {
        onStructureAtA(s, r);
        const Bar held = soleGrip(s, "a step");
        if (held == *bar || !planning::touches(*bar, s.node)) broken("steps onto a bar that does not meet its bar at its hinge");
        if (!hingeReaches(held, *bar, s.node)) broken("the hinge cannot reach that angle");
        if (!present(*bar) && !s.carrying) broken("steps onto " + planning::toString(*bar) + ", which is not present");
        reserve(*bar, r.robot);
        s.swungOnto = *bar;
        return;
      }
      case Action::grip:
        if (!present(*bar)) broken("grips " + planning::toString(*bar) + ", which is not present");
        if (!s.onStructure) {
          if (r.a->z != 0) broken("climbs on away from the ground");
          s.onStructure = true;
          s.node = *r.a;
          arrive(s.node, r.robot);
        } else {
          onStructureAtA(s, r);
          if (s.swungOnto != *bar) broken("grips " + planning::toString(*bar) + " without a step onto it");
        }
        reserve(*bar, r.robot);
        s.grips.insert(*bar);
        return;
      case Action::release:
        onStructureAtA(s, r);
        if (!s.grips.count(*bar)) broken("releases " + planning::toString(*bar) + ", which it does not grip");
        return;
      case Action::translate:
        onStructureAtA(s, r);
        if (soleGrip(s, "a translate") != *bar) broken("translates along a bar it does not grip");
        leave(s.node, r.robot);
        return;
      case Action::detach:
        onStructureAtA(s, r);
        if (!planning::touches(*bar, s.node)) broken("detaches " + planning::toString(*bar) + " away from its hinge");
        holdsNeighbour(s, *bar, "detaches");
        return;
      case Action::attach:
        onStructureAtA(s, r);
        if (!planning::touches(*bar, s.node)) broken("attaches " + planning::toString(*bar) + " away from its hinge");
        holdsNeighbour(s, *bar, "attaches");
        if (s.carrying != r.element) broken("attaches element " + std::to_string(*r.element) + ", which it does not carry");
        return;
      case Action::store:
      case Action::retrieve:
        onStructureAtA(s, r);
        if (s.grips.empty()) broken("grips nothing");
        return;
      case Action::wait:
        if (bar) {
          onStructureAtA(s, r);
          if (!s.grips.count(*bar)) broken("waits on a bar it does not grip");
        } else if (s.onStructure) {
          broken("waits in the depot while on the structure");
        }
        return;
    }
  }

  // Every row's duration from the timing model and the robot's pose, each robot's rows in order
  // (the replay above has checked what they grip and where).
  void durations(const HingeTiming& timing) {
    std::vector<PoseState> poses(robots_.size());
    for (std::size_t i = 0; i < trace_.size(); ++i) {
      current_ = i;
      const TraceRow& r = trace_[i];
      PoseState& p = poses[r.robot];
      const auto bar = rowBar(r);
      switch (r.action) {
        case Action::start:
          if (bar) p.pose = Pose{*bar, *r.a};
          break;
        case Action::wait:
          break;
        case Action::rotate:
          if (p.rotateRow) broken("a second rotation before a step");
          p.rotateRow = i;
          break;
        case Action::step: {
          if (!p.pose) broken("the robot is in the depot");
          const StepMotion m = stepMotion(*p.pose, *bar);
          const double rotation = timing.rotateSeconds(m.rotateDeg);
          if (p.rotateRow) {
            current_ = p.rotateRow;
            lasts(trace_[*p.rotateRow], rotation, "a rotation of " + core::shortestDouble(m.rotateDeg) + " degrees");
            current_ = i;
          } else if (rotation > tolerance(r)) {
            broken("steps without the rotation of " + core::shortestDouble(m.rotateDeg) + " degrees it needs first");
          }
          lasts(r, timing.swingSeconds(m.swingDeg), "a swing of " + core::shortestDouble(m.swingDeg) + " degrees");
          p.pose = afterSwing(*p.pose, *bar);
          p.aimed = *bar;
          p.rotateRow.reset();
          break;
        }
        case Action::grip:
          lasts(r, timing.grip_s, "grip_s");
          if (!p.pose) {
            p.pose = Pose{*bar, *r.a};
          } else {
            p.gripsAimed = true;
          }
          break;
        case Action::release:
          lasts(r, timing.release_s, "release_s");
          if (!p.gripsAimed) {
            p.pose.reset();  // its last bar: it leaves
          } else if (p.pose && *bar == p.pose->bar) {
            p.pose = afterStep(*p.pose, *p.aimed);
          }
          p.aimed.reset();
          p.gripsAimed = false;
          break;
        case Action::translate:
          if (!p.pose) broken("the robot is in the depot");
          lasts(r, translateSeconds(*p.pose, timing), "a translate along the bar from a hinge of " +
                                                      core::shortestDouble(p.pose->hingeDeg) + " degrees");
          p.pose = afterTranslate(*p.pose);
          break;
        case Action::detach:
          lasts(r, timing.detach_s, "detach_s");
          p.aimed.reset();
          p.gripsAimed = false;
          break;
        case Action::attach:
          lasts(r, timing.attach_s, "attach_s");
          p.aimed.reset();
          break;
        case Action::store:
          lasts(r, timing.store_s, "store_s");
          break;
        case Action::retrieve:
          lasts(r, timing.retrieve_s, "retrieve_s");
          break;
      }
      if (p.rotateRow && r.action != Action::rotate) {
        current_ = p.rotateRow;
        broken("a rotation not followed by a step");
      }
    }
    current_.reset();
  }

  static double tolerance(const TraceRow& r) { return 1e-6 + 1e-9 * std::abs(r.end); }

  void lasts(const TraceRow& r, double seconds, const std::string& what) const {
    if (std::abs((r.end - r.start) - seconds) > tolerance(r)) {
      broken("lasts " + core::shortestDouble(r.end - r.start) + " s, the timing model gives " +
             core::shortestDouble(seconds) + " s for " + what);
    }
  }

  const planning::Move& nextMove(std::size_t element, const Location& from) {
    if (element >= movesOf_.size()) broken("element " + std::to_string(element) + " does not exist");
    if (movesOf_[element].empty()) broken("element " + std::to_string(element) + " has no move left in the plan");
    const planning::Move& m = plan_.moves[movesOf_[element].front()];
    if (m.from != from) {
      broken("the plan moves element " + std::to_string(element) + " from " + describe(m.from) + ", not from " +
             describe(from));
    }
    return m;
  }

  void pickUp(RobotState& s, const TraceRow& r, const Location& from) {
    if (s.carrying) broken("the pod already holds element " + std::to_string(*s.carrying));
    nextMove(*r.element, from);
    s.carrying = r.element;
    s.move = movesOf_[*r.element].front();
    s.travelled = {s.node};
  }

  void putDown(RobotState& s, const TraceRow& r, const Location& to) {
    if (s.carrying != r.element) broken("element " + std::to_string(*r.element) + " is not in the robot's pod");
    const planning::Move& m = plan_.moves[*s.move];
    if (m.to != to) broken("the plan moves element " + std::to_string(*r.element) + " to " + describe(m.to) + ", not to " + describe(to));
    if (s.travelled != m.path) {
      broken("element " + std::to_string(*r.element) + " travelled " + describePath(s.travelled) + ", the plan's path is " +
             describePath(m.path));
    }
    movesOf_[*r.element].pop_front();
    s.carrying.reset();
    s.move.reset();
    makespan_ = std::max(makespan_, r.end);
  }

  void end(const TraceRow& r) {
    RobotState& s = robot(r);
    const auto bar = rowBar(r);
    switch (r.action) {
      case Action::release:
        s.grips.erase(*bar);
        unreserve(*bar, r.robot);
        if (s.grips.empty()) {
          if (!planning::touchesGround(*bar) || s.node.z != 0) broken("lets go of the structure away from the ground");
          s.onStructure = false;
          leave(s.node, r.robot);
        }
        return;
      case Action::translate:
        s.node = *r.b;
        arrive(s.node, r.robot);
        if (s.carrying) {
          ++loadedHops_;
          s.travelled.push_back(s.node);
        }
        return;
      case Action::detach: {
        if (!present(*bar)) broken("detaches " + planning::toString(*bar) + ", which is not present");
        const auto owner = reservedBy_.find(*bar);
        if (owner != reservedBy_.end() && owner->second != r.robot) {
          broken("detaches " + planning::toString(*bar) + " while robot " + std::to_string(owner->second) + " holds it");
        }
        if (occupant_[*bar] != *r.element) {
          broken("element " + std::to_string(*r.element) + " is not at " + planning::toString(*bar) + " (element " +
                 std::to_string(occupant_[*bar]) + " is)");
        }
        holdsNeighbour(s, *bar, "detaches");
        pickUp(s, r, *bar);
        live_.remove(*live_.findBar(*bar));
        occupant_.erase(*bar);
        s.grips.erase(*bar);
        unreserve(*bar, r.robot);
        structureHolds("after detaching element " + std::to_string(*r.element));
        return;
      }
      case Action::attach: {
        if (present(*bar)) broken("attaches at " + planning::toString(*bar) + ", which is occupied");
        const auto owner = reservedBy_.find(*bar);
        if (owner != reservedBy_.end() && owner->second != r.robot) {
          broken("attaches at " + planning::toString(*bar) + " reserved by robot " + std::to_string(owner->second));
        }
        holdsNeighbour(s, *bar, "attaches");
        putDown(s, r, *bar);
        live_.add(*live_.findBar(*bar));
        occupant_[*bar] = *r.element;
        unreserve(*bar, r.robot);
        structureHolds("after attaching element " + std::to_string(*r.element));
        return;
      }
      case Action::store:
        putDown(s, r, *r.a);
        stored_[*r.a].insert(*r.element);
        if (const auto node = live_.findNode(*r.a); node && live_.touched(*node)) {
          live_.store(*node, planning::typeOf(plan_.source.bars[*r.element]));
          structureHolds("after storing element " + std::to_string(*r.element));
        } else {
          broken("stores at " + planning::toString(*r.a) + ", which no present bar touches");
        }
        return;
      case Action::retrieve: {
        auto it = stored_.find(*r.a);
        if (it == stored_.end() || !it->second.count(*r.element)) {
          broken("element " + std::to_string(*r.element) + " is not stored at " + planning::toString(*r.a));
        }
        pickUp(s, r, *r.a);
        it->second.erase(*r.element);
        if (it->second.empty()) stored_.erase(it);
        live_.unstore(*live_.findNode(*r.a), planning::typeOf(plan_.source.bars[*r.element]));
        structureHolds("after retrieving element " + std::to_string(*r.element));
        return;
      }
      default:
        return;
    }
  }

  // Robot bodies: a robot's hinge is at its node from its start, climb or the end of a translate
  // onto it until a translate away begins or it leaves; at most node_capacity at a time.
  void arrive(const Node& node, std::size_t robot) {
    if (!timing_) return;
    std::vector<std::size_t>& at = hinges_[node];
    if (at.size() >= static_cast<std::size_t>(timing_->node_capacity)) {
      broken("its hinge arrives at " + planning::toString(node) + " where robot " + std::to_string(at.front()) +
             "'s already is (node_capacity " + std::to_string(timing_->node_capacity) + ")");
    }
    at.push_back(robot);
  }

  void leave(const Node& node, std::size_t robot) {
    if (!timing_) return;
    std::vector<std::size_t>& at = hinges_[node];
    at.erase(std::remove(at.begin(), at.end(), robot), at.end());
  }

  bool present(const Bar& bar) const {
    const auto id = live_.findBar(bar);
    return id && live_.present(*id);
  }

  // After a change of the structure: its rules (LiveStructure::check, which looks at the change
  // alone when it can), and every gripped bar present.
  void structureHolds(const std::string& when) {
    if (const planning::Breach b = live_.check()) {
      using Kind = planning::Breach::Kind;
      if (b.kind == Kind::storedOff) {
        broken("elements stored at " + planning::toString(live_.node(b.at)) + " are off the structure " + when);
      }
      broken("the structure is " + std::string(b.kind == Kind::apart ? "disconnected" : "not grounded") + " " + when +
             " (" + std::to_string(b.kind == Kind::apart ? b.components : live_.count() > 0 ? 1 : 0) + " components)");
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      for (const Bar& g : robots_[i].grips) {
        if (!present(g)) broken("robot " + std::to_string(i) + " grips " + planning::toString(g) + ", gone " + when);
      }
    }
  }

  void finish() const {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (robots_[i].carrying) broken("robot " + std::to_string(i) + " ends with element " + std::to_string(*robots_[i].carrying) + " in its pod");
    }
    for (std::size_t e = 0; e < movesOf_.size(); ++e) {
      if (!movesOf_[e].empty()) broken("move " + std::to_string(movesOf_[e].front()) + " (element " + std::to_string(e) + ") never happened");
    }
    if (planning::sortedBars(live_.bars()) != planning::finalBars(plan_)) broken("the final structure differs from the plan's");
  }

  const Trace& trace_;
  const planning::Plan& plan_;
  const std::optional<HingeTiming>& timing_;
  std::vector<RobotState> robots_;
  planning::LiveStructure live_;         // the plan's bars; present ones, stored elements
  std::map<Bar, std::size_t> occupant_;
  std::map<Bar, std::size_t> reservedBy_;
  std::map<Node, std::vector<std::size_t>> hinges_;  // the robots whose hinge is at each node
  std::map<Node, std::set<std::size_t>> stored_;
  std::vector<std::deque<std::size_t>> movesOf_;
  std::optional<std::size_t> current_;
  std::size_t loadedHops_ = 0;
  double makespan_ = 0;
};

}  // namespace

TraceCheck checkTrace(const Trace& trace, const planning::Plan& plan, const std::optional<HingeTiming>& timing) {
  return Replay(trace, plan, timing).run();
}

}  // namespace trussmorph::agents
