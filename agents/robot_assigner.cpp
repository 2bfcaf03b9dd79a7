#include "agents/robot_assigner.hpp"

#include <algorithm>
#include <bit>
#include <iterator>
#include <span>

namespace trussmorph::agents {

using planning::Bar;

RobotAssigner::RobotAssigner(const BarIndex& index, const HingeTiming& timing, const RoutePlanner& routes,
                             const ItineraryBuilder& build, const planning::LiveStructure& structure,
                             const Reservations& reservations, const std::vector<RobotState>& robots,
                             const Assignment& assignment, std::uint64_t seed, bool prune)
    : index_(index),
      timing_(timing),
      routes_(routes),
      build_(build),
      structure_(structure),
      reservations_(reservations),
      robots_(robots),
      assignment_(assignment),
      seed_(seed),
      soonest_((timing.grip_s + timing.release_s) /
               (timing.grip_s + timing.release_s + timing.swingSeconds(kMaxHingeDeg - kMinHingeDeg + 1e-9))),
      prune_(prune),
      idleOn_(index.size()),
      idleAt_(index.nodeCount()),
      changedAt_(index.size() + index.nodeCount(), 0) {}

// Ties between the robots used (ids below Assignment::robotsUsed; benched ones never compete)
// rotate with the seed, so a run with robots benched ties as a run with only the used ones.
std::size_t RobotAssigner::tieKey(std::size_t robot) const {
  const std::size_t used = std::clamp<std::size_t>(assignment_.robotsUsed, 1, robots_.size());
  return (robot + used - seed_ % used) % used;
}

RouteState RobotAssigner::stateOf(const Pose& pose) const {
  const std::size_t bar = index_.id(pose.bar);
  return RouteState{bar, index_.endOf(bar, pose.node)};
}

bool RobotAssigner::idle(std::size_t robot) const {
  return robots_[robot].mode == Mode::idle && robots_[robot].pose.has_value();
}

// A bar a robot may plan to hold: present and not held for good by someone else (with
// `ignoreIdle`, idle robots do not count: they can be sent home).
bool RobotAssigner::open(std::size_t bar, std::optional<std::size_t> robot, bool ignoreIdle) const {
  if (!structure_.present(bar)) return false;
  const auto holder = reservations_.holderForever(bar, robot);
  return !holder || (ignoreIdle && idle(*holder));
}

// A node a robot's hinge may plan to pass: not held for good by someone else (with
// `ignoreIdle`, idle robots do not count).
bool RobotAssigner::nodeOpen(std::size_t slot, std::optional<std::size_t> robot, bool ignoreIdle) const {
  const auto holder = reservations_.holderForever(slot, robot);
  return !holder || (ignoreIdle && idle(*holder));
}

// A state a robot may plan to stand in: its bar and its node open.
bool RobotAssigner::stateOpen(const RouteState& s, std::optional<std::size_t> robot, bool ignoreIdle) const {
  return open(s.bar, robot, ignoreIdle) && nodeOpen(build_.nodeSlot(s), robot, ignoreIdle);
}

bool RobotAssigner::isEntry(const RouteState& s) const {
  const Bar& bar = index_.bar(s.bar);
  return (s.end == 0 ? bar.a : bar.b).z == 0;
}

// The states where a robot stands ready to start task t.
std::vector<RouteState> RobotAssigner::workStates(const Task& t) const {
  if (!t.pathBars.empty()) return {RouteState{t.pathBars.front(), index_.endOf(t.pathBars.front(), t.path.front())}};
  std::vector<RouteState> states;
  for (std::size_t bar : index_.barsAt(index_.nodeId(t.path.front()))) {
    if (bar != t.fromBar) states.push_back(RouteState{bar, index_.endOf(bar, t.path.front())});
  }
  return states;
}

template <class MayHold>
bool RobotAssigner::clearFor(const Task& t, MayHold mayHold) const {
  const auto free = [&](std::size_t slot) {
    const auto holder = reservations_.holderForever(slot, std::nullopt);
    return !holder || mayHold(robots_[*holder]);
  };
  if (t.fromBar && !(structure_.present(*t.fromBar) && free(*t.fromBar))) return false;
  const std::vector<std::size_t>& nodes = pathSlots(t);
  return std::all_of(nodes.begin(), nodes.end(), free) &&
         std::all_of(t.pathBars.begin(), t.pathBars.end(), [&](std::size_t bar) {
           return bar != t.fromBar && structure_.present(bar) && free(bar);
         });
}

// The reservation slots of task t's path nodes, looked up once per move.
const std::vector<std::size_t>& RobotAssigner::pathSlots(const Task& t) const {
  if (pathSlots_.size() <= t.move) pathSlots_.resize(t.move + 1);
  std::vector<std::size_t>& slots = pathSlots_[t.move];
  if (slots.size() != t.path.size()) {
    slots.clear();
    for (const Node& n : t.path) slots.push_back(build_.nodeSlot(n));
  }
  return slots;
}

// Whether task t's element bar and its path's bars and nodes are free but for idle robots the
// policy could give t (one of them may take it from where it stands, even from the element's bar).
bool RobotAssigner::pathOpenFor(const Task& t, const std::function<bool(const RobotState&)>& candidate) const {
  return clearFor(t, candidate);
}

bool RobotAssigner::taskOpen(const Task& t, bool ignoreIdle) const {
  return clearFor(t, [&](const RobotState& r) { return ignoreIdle && idle(r.id); });
}

// A robot the policy may give a move: idle and not benched.
bool RobotAssigner::usable(const RobotState& r) const { return idle(r.id) && !r.benched && !r.claimed; }

void RobotAssigner::stand(std::span<const std::size_t> excluded) const {
  for (std::size_t r : usable_) {
    if (std::find(excluded.begin(), excluded.end(), r) != excluded.end()) continue;
    idleOn_[seen_[r].barId] = r;
    idleAt_[seen_[r].nodeId] = r;
  }
}

void RobotAssigner::forget() const {
  for (std::size_t r : usable_) {
    idleOn_[seen_[r].barId].reset();
    idleAt_[seen_[r].nodeId].reset();
  }
}

// An idle robot's bar and the node its hinge is at are goals, never a way through: at its node it
// steps onto the route's bar, elsewhere on its bar it translates first.
bool RobotAssigner::usableState(const Task& t, const RouteState& s) const {
  if (s.bar == t.fromBar) return false;
  if (idleAt_[index_.endNode(s.bar, s.end)]) return structure_.present(s.bar);
  return idleOn_[s.bar] ? nodeOpen(build_.nodeSlot(s), std::nullopt, false) : stateOpen(s, std::nullopt, false);
}

RobotAssigner::Standing RobotAssigner::standingAt(const RouteState& s) const {
  return Standing{2 * s.bar + static_cast<std::size_t>(s.end), idleAt_[index_.endNode(s.bar, s.end)], idleOn_[s.bar]};
}

namespace {

void setBit(std::vector<std::uint64_t>& bits, std::size_t i) { bits[i / 64] |= std::uint64_t{1} << (i % 64); }
bool bitAt(std::span<const std::uint64_t> bits, std::size_t i) { return (bits[i / 64] >> (i % 64) & 1) != 0; }

}  // namespace

// The way from the nearest available robot (a usable one not in `excluded`, or one climbing on
// from the depot when `depot`) to task t, found by one search outwards from where the task
// starts; the route ends there. What the search reads that can change is recorded in `memo`:
// the slots of every state it asks about, and per state its answers (the search reads nothing
// else that can change: docs/decisions.md).
std::pair<RobotAssigner::Approach, bool> RobotAssigner::nearestApproach(const Task& t,
                                                                        std::span<const std::size_t> excluded,
                                                                        bool depot, Memo& memo, double limit) const {
  ++counts_.fresh;
  stand(excluded);
  if (prune_ && !depot && enclosed(t, excluded)) {
    ++counts_.walledIn;
    forget();
    return {std::nullopt, false};
  }
  const auto idleAt = [&](const RouteState& s) { return idleAt_[index_.endNode(s.bar, s.end)]; };
  const auto usable = [&](const RouteState& s) {
    setBit(memo.slots, s.bar);
    setBit(memo.slots, build_.nodeSlot(s));
    const bool open = usableState(t, s);
    const Standing here = standingAt(s);
    setBit(memo.asked, here.vertex);
    if (open) setBit(memo.usable, here.vertex);
    if (here.at || here.on) memo.standing.push_back(here);
    return open;
  };
  const auto goal = [&](const RouteState& s) { return idleAt(s) || idleOn_[s.bar] || (depot && isEntry(s)); };
  const auto extra = [&](const RouteState& s) {
    if (idleAt(s) || !idleOn_[s.bar]) return 0.0;
    return timing_.translateSeconds(index_.bar(s.bar));
  };
  Approach approach;
  RoutePlanner::Found search = routes_.within(workStates(t), usable, goal, extra, limit);
  if (auto& found = search.route) {
    std::reverse(found->begin(), found->end());
    const std::optional<std::size_t> robot = idleAt(found->front()) ? idleAt(found->front()) : idleOn_[found->front().bar];
    if (robot) {
      const Seen& at = seen_[*robot];
      const RouteState from{at.barId, index_.endOf(at.barId, at.node)};
      if (from != found->front()) found->insert(found->begin(), from);
    }
    approach.emplace(robot, std::move(*found));
  }
  forget();
  if (search.cut) ++counts_.cut;
  return {std::move(approach), !search.cut};
}

// With few robots to find, a search outwards from the task may pass the whole structure and find
// none, all of them walled in by held bars and nodes. So each is searched from first, over the
// same states, for at most kWalledIn seconds: if every such search ends without reaching the
// task's work states, the search from the task could reach none of them (its states and their
// neighbours are the same both ways).
bool RobotAssigner::enclosed(const Task& t, std::span<const std::size_t> excluded) const {
  std::vector<std::size_t> robots;
  for (std::size_t r : usable_) {
    if (std::find(excluded.begin(), excluded.end(), r) != excluded.end()) continue;
    if (robots.size() == kFewRobots) return false;
    robots.push_back(r);
  }
  const std::vector<RouteState> work = workStates(t);
  const auto usable = [&](const RouteState& s) { return usableState(t, s); };
  const auto isWork = [&](const RouteState& s) { return std::find(work.begin(), work.end(), s) != work.end(); };
  const auto none = [](const RouteState&) { return 0.0; };
  for (std::size_t r : robots) {
    const Seen& at = seen_[r];
    std::vector<RouteState> from{{at.barId, 0}, {at.barId, 1}};
    for (std::size_t bar : index_.barsAt(at.nodeId)) {
      if (bar != at.barId) from.push_back(RouteState{bar, index_.endOf(bar, at.node)});
    }
    const RoutePlanner::Found found = routes_.within(from, usable, isWork, none, kWalledIn);
    if (found.route || found.cut) return false;
  }
  return true;
}

void RobotAssigner::look() const {
  seen_.resize(robots_.size());
  usable_.clear();
  claimed_.clear();
  for (const RobotState& r : robots_) {
    Seen& s = seen_[r.id];
    const bool on = idle(r.id) && !r.benched;
    if (on != s.on || (on && (r.pose->bar != s.bar || r.pose->node != s.node))) {
      if (s.on) {
        changed(s.barId);
        changed(index_.size() + s.nodeId);
      }
      s.on = on;
      if (on) {
        s.bar = r.pose->bar;
        s.node = r.pose->node;
        s.barId = index_.id(s.bar);
        s.nodeId = index_.nodeId(s.node);
        changed(s.barId);
        changed(index_.size() + s.nodeId);
      }
    }
    if (on) (r.claimed ? claimed_ : usable_).push_back(r.id);
  }
}

// The claimed robots whose bar or node is marked in `slots`.
std::vector<std::size_t> RobotAssigner::claimedOn(std::span<const std::uint64_t> slots) const {
  std::vector<std::size_t> on;
  for (std::size_t r : claimed_) {
    if (bitAt(slots, seen_[r].barId) || bitAt(slots, index_.size() + seen_[r].nodeId)) on.push_back(r);
  }
  return on;
}

// Whether the search kept in `memo` would find the same now: it asks the same questions in the
// same order as long as the answers are the same, and each answer is a function of its state's
// slots (which bars are present, who holds them for good, which usable robots stand there). So
// only the states it asked about on slots changed since (or where a robot's claim has) are asked
// again.
bool RobotAssigner::holds(Memo& memo, const Task& t) const {
  const std::uint64_t reservationChanges = reservations_.changes();
  changedSlots_.clear();
  if (memo.changes != changes_ || memo.reservationChanges != reservationChanges) {
    for (std::size_t w = 0; w < memo.slots.size(); ++w) {
      for (std::uint64_t bits = memo.slots[w]; bits != 0; bits &= bits - 1) {
        const std::size_t slot = 64 * w + static_cast<std::size_t>(std::countr_zero(bits));
        if (changedAt_[slot] > memo.changes || reservations_.foreverChangedAt(slot) > memo.reservationChanges) {
          changedSlots_.push_back(slot);
        }
      }
    }
  }
  std::vector<std::size_t> claimed = claimedOn(memo.slots);
  if (claimed != memo.claimed) {
    std::vector<std::size_t> differ;
    std::set_symmetric_difference(claimed.begin(), claimed.end(), memo.claimed.begin(), memo.claimed.end(),
                                  std::back_inserter(differ));
    for (std::size_t r : differ) {
      changedSlots_.push_back(seen_[r].barId);
      changedSlots_.push_back(index_.size() + seen_[r].nodeId);
    }
  }
  if (!changedSlots_.empty() && !sameAnswers(memo, t, changedSlots_)) return false;
  memo.changes = changes_;
  memo.reservationChanges = reservationChanges;
  memo.claimed = std::move(claimed);
  return true;
}

bool RobotAssigner::sameAnswers(const Memo& memo, const Task& t, std::span<const std::size_t> slots) const {
  stand(memo.excluded);
  // A search that found no robot finds none again while no state it asked about opens and no
  // robot comes to one it could pass: every state next to one it passed was asked about.
  const bool none = !memo.approach;
  const auto same = [&](const RouteState& s) {
    const Standing now = standingAt(s);
    if (!bitAt(memo.asked, now.vertex)) return true;
    const bool open = usableState(t, s);
    if (none) return !open || (bitAt(memo.usable, now.vertex) && !now.at && !now.on);
    if (open != bitAt(memo.usable, now.vertex)) return false;
    const auto then = std::find_if(memo.standing.begin(), memo.standing.end(),
                                   [&](const Standing& x) { return x.vertex == now.vertex; });
    return then == memo.standing.end() ? !now.at && !now.on : *then == now;
  };
  bool all = true;
  for (std::size_t k = 0; k < slots.size() && all; ++k) {
    if (slots[k] < index_.size()) {
      all = same(RouteState{slots[k], 0}) && same(RouteState{slots[k], 1});
      continue;
    }
    const std::size_t node = slots[k] - index_.size();
    for (std::size_t bar : index_.barsAt(node)) {
      if (!same(RouteState{bar, index_.endOf(bar, index_.node(node))})) all = false;
    }
  }
  forget();
  return all;
}

RobotAssigner::Approach RobotAssigner::approachFor(const Task& t, std::size_t c, std::span<const std::size_t> excluded,
                                                   bool depot, double limit) const {
  const auto candidate = [&](const RobotState& r) {
    return usable(r) && std::find(excluded.begin(), excluded.end(), r.id) == excluded.end();
  };
  if (assignment_.takeFromWay ? !pathOpenFor(t, candidate) : !taskOpen(t, false)) return std::nullopt;
  if (memos_.size() <= t.move) memos_.resize(t.move + 1);
  std::vector<Memo>& kept = memos_[t.move];
  if (kept.size() <= c) kept.resize(c + 1);
  Memo& memo = kept[c];
  const bool sameKey = memo.kept && memo.depot == depot &&
                       std::equal(excluded.begin(), excluded.end(), memo.excluded.begin(), memo.excluded.end());
  if (sameKey && holds(memo, t)) return memo.approach;
  memo.slots.assign((changedAt_.size() + 63) / 64, 0);
  memo.asked.assign((2 * index_.size() + 63) / 64, 0);
  memo.usable.assign(memo.asked.size(), 0);
  memo.standing.clear();
  auto [approach, keep] = nearestApproach(t, excluded, depot, memo, limit);
  memo.kept = keep;
  if (!keep) return std::nullopt;
  memo.approach = std::move(approach);
  memo.excluded.assign(excluded.begin(), excluded.end());
  memo.depot = depot;
  memo.claimed = claimedOn(memo.slots);
  memo.changes = changes_;
  memo.reservationChanges = reservations_.changes();
  return memo.approach;
}

void RobotAssigner::barChanged(std::size_t bar) { changed(bar); }

void RobotAssigner::started(const Task& t) {
  if (t.move < memos_.size()) std::vector<Memo>().swap(memos_[t.move]);
}

std::optional<Route> RobotAssigner::approachIgnoringIdle(const Task& t) const {
  if (!taskOpen(t, true)) return std::nullopt;
  const auto usable = [&](const RouteState& s) { return s.bar != t.fromBar && stateOpen(s, std::nullopt, true); };
  const auto entry = [&](const RouteState& s) { return isEntry(s); };
  return routes_.shortest(workStates(t), usable, entry);
}

std::optional<std::size_t> RobotAssigner::firstInDepot() const {
  std::optional<std::size_t> best;
  for (const RobotState& r : robots_) {
    if (r.mode != Mode::idle || r.pose || r.benched || r.claimed) continue;
    if (!best || tieKey(r.id) < tieKey(*best)) best = r.id;
  }
  return best;
}

std::optional<Itinerary> RobotAssigner::itineraryFor(const Task& t, double now, const StepOffWays* stepOff) const {
  look();
  std::optional<Itinerary> best;
  std::vector<std::size_t> tried;
  bool depot = firstInDepot().has_value();
  const auto left = [&] {
    return depot || std::any_of(usable_.begin(), usable_.end(), [&](std::size_t r) {
             return std::find(tried.begin(), tried.end(), r) == tried.end();
           });
  };
  for (std::size_t c = 0; c < assignment_.candidates && left(); ++c) {
    // A robot d seconds away by route estimate is ready at best at now + d * soonest_, so one
    // (best->ready - now) / soonest_ away or more cannot beat the best.
    const double limit =
        prune_ && best && soonest_ > 0 ? (best->ready - now) / soonest_ + Reservations::kMargin : kForever;
    const auto approach = approachFor(t, c, tried, depot, limit);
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
    it.ops = build_.routeOps(route, !robot, pose);
    const std::size_t approachOps = it.ops.size();
    const double arrival = ItineraryBuilder::seconds(it.ops);
    build_.taskOps(it.ops, t, pose);
    if (stepOff) stepOffOps(it, t, *stepOff, pose);
    if (!schedule(it, robot, now, approachOps)) {
      if (assignment_.candidates == 1) break;
      continue;
    }
    const bool atOnce = it.ready <= now + arrival + Reservations::kMargin;
    if (!best || it.ready < best->ready) best = std::move(it);
    if (atOnce) break;  // farther robots, by the estimate, would not be ready sooner
  }
  return best;
}

bool RobotAssigner::schedule(Itinerary& it, std::optional<std::size_t> robot, double now, std::size_t readyOp) const {
  std::vector<std::size_t> held;
  if (robot && robots_[*robot].pose) held = {index_.id(robots_[*robot].pose->bar), build_.nodeSlot(robots_[*robot].pose->node)};
  std::optional<Itinerary> waiting;
  if (assignment_.innerWaits) waiting = withInnerWaits(it, held, robot, now, readyOp);
  build_.timeHolds(it, held);
  const auto t0 = reservations_.earliestStart(it.holds, robot, now);
  if (t0) {
    it.t0 = *t0;
    it.ready = it.t0 + ItineraryBuilder::seconds(std::span<const Op>(it.ops).first(readyOp));
  }
  if (waiting && (!t0 || waiting->end + Reservations::kMargin < it.t0 + ItineraryBuilder::seconds(it.ops))) {
    it = std::move(*waiting);
    return true;
  }
  return t0.has_value();
}

namespace {

// Whether a robot may wait before op k: standing on one bar, before a motion (a rotate, a step
// without its rotate, a translate), a retrieve, or the release by which it climbs down.
bool waitPoint(std::span<const Op> ops, std::size_t k) {
  const Op& op = ops[k];
  switch (op.action) {
    case Action::rotate:
    case Action::translate:
    case Action::retrieve: return true;
    case Action::step: return ops[k - 1].action != Action::rotate;
    case Action::release: return !op.after;
    default: return false;
  }
}

}  // namespace

// Times it op by op: from each wait point on, the actions up to the next one start at the
// earliest time their holds fit while the robot keeps what it holds, waiting where it stands.
std::optional<Itinerary> RobotAssigner::withInnerWaits(const Itinerary& it, std::span<const std::size_t> held,
                                                       std::optional<std::size_t> robot, double now,
                                                       std::size_t readyOp) const {
  const std::span<const Op> ops(it.ops);
  const std::vector<HoldSpan> spans = build_.holdSpans(ops, held);
  std::vector<std::size_t> points{0};
  for (std::size_t k = 1; k < ops.size(); ++k) {
    if (waitPoint(ops, k)) points.push_back(k);
  }
  std::vector<double> begin(ops.size() + 1, 0);  // absolute start of each op
  std::vector<double> waits(points.size(), 0);
  std::vector<double> rel(ops.size() + 1, 0);    // start of each op after its segment's start
  std::vector<Occupancy> fresh;
  std::vector<Occupancy> carried;
  double t = now;
  for (std::size_t j = 0; j < points.size(); ++j) {
    const std::size_t p = points[j];
    const std::size_t q = j + 1 < points.size() ? points[j + 1] : ops.size();
    rel[p] = 0;
    for (std::size_t k = p; k < q; ++k) rel[k + 1] = rel[k] + ops[k].seconds;
    fresh.clear();
    carried.clear();
    // The segment runs from position startOf(p) to endOf(q - 1); a hold that closes at startOf(p)
    // (a translate's node) is kept through the wait before op p.
    for (const HoldSpan& h : spans) {
      if (h.open == HoldSpan::kHeld || h.open > HoldSpan::endOf(q - 1) ||
          (h.close != HoldSpan::kNever && h.close < HoldSpan::startOf(p))) {
        continue;
      }
      const bool closes = h.close != HoldSpan::kNever && h.close <= HoldSpan::endOf(q - 1);
      const double to = closes ? rel[(h.close + 1) / 2] : (q == ops.size() ? kForever : rel[q]);
      if (h.open >= HoldSpan::startOf(p)) {
        fresh.push_back(Occupancy{h.slot, rel[(h.open + 1) / 2], to});
      } else {
        const std::size_t op = h.open / 2;
        carried.push_back(Occupancy{h.slot, begin[op] + (h.open % 2 == 1 ? ops[op].seconds : 0.0), to});
      }
    }
    const auto s = reservations_.earliestStart(fresh, robot, t, carried);
    if (!s) return std::nullopt;
    waits[j] = *s - t;
    for (std::size_t k = p; k < q; ++k) begin[k] = *s + rel[k];
    t = *s + rel[q];
  }
  begin[ops.size()] = t;
  Itinerary out;
  out.robot = it.robot;
  out.t0 = now + waits[0];
  out.ready = begin[readyOp];
  out.end = t;
  bool carrying = false;
  for (std::size_t k = 0, j = 1; k < ops.size(); ++k) {
    const double wait = j < points.size() && points[j] == k ? waits[j++] : 0.0;
    if (wait > 0) {
      const Op& before = ops[k - 1];
      out.ops.push_back(Op{Action::wait, index_.id(before.after->bar), before.after->node,
                           carrying ? before.element : std::nullopt, wait, before.after});
    }
    out.ops.push_back(ops[k]);
    if (ops[k].action == Action::detach || ops[k].action == Action::retrieve) carrying = true;
    if (ops[k].action == Action::attach || ops[k].action == Action::store) carrying = false;
  }
  build_.timeHolds(out, held);
  return out;
}

namespace {
bool available(const RobotState& r) { return r.mode == Mode::idle && !r.benched && !r.claimed; }
}  // namespace

bool RobotAssigner::robotAvailable() const { return std::any_of(robots_.begin(), robots_.end(), available); }

std::size_t RobotAssigner::robotsAvailable() const {
  return static_cast<std::size_t>(std::count_if(robots_.begin(), robots_.end(), available));
}

void RobotAssigner::stepOffOps(Itinerary& it, const Task& t, const StepOffWays& ways, Pose& pose) const {
  const std::vector<std::size_t> own = ways.own(t, build_);
  const auto inTheWay = [&](const RouteState& s) {
    return ways.onOtherWay(s.bar, own) || ways.onOtherWay(build_.nodeSlot(s), own);
  };
  const RouteState end = stateOf(pose);
  if (!inTheWay(end)) return;
  const auto usable = [&](const RouteState& s) { return s.bar != t.fromBar && stateOpen(s, it.robot, false); };
  const auto off = [&](const RouteState& s) { return s != end && !inTheWay(s); };
  const RouteState from[] = {end};
  if (const auto route = routes_.shortest(from, usable, off)) {
    const std::vector<Op> more = build_.routeOps(*route, false, pose);
    it.ops.insert(it.ops.end(), more.begin(), more.end());
  }
}

std::optional<Route> RobotAssigner::homeRoute(const RobotState& r, bool ignoreIdle) const {
  const auto usable = [&](const RouteState& s) { return stateOpen(s, r.id, ignoreIdle); };
  const auto exit = [&](const RouteState& s) { return isEntry(s); };
  const RouteState from[] = {stateOf(*r.pose)};
  return routes_.shortest(from, usable, exit);
}

}  // namespace trussmorph::agents
