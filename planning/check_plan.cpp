#include "planning/check_plan.hpp"

#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "planning/bar_search.hpp"
#include "planning/errors.hpp"
#include "planning/plan_io.hpp"

namespace trussmorph::planning {

namespace {

std::string describe(const Location& where) {
  if (const Bar* b = std::get_if<Bar>(&where)) return "bar " + toString(*b);
  return "node " + toString(std::get<Node>(where));
}

// The replayed world: which element is at which bar, which are stored where. The structure is
// whole (connected, grounded, stored elements on it) before every move, so each detach and attach
// is checked locally: degrees, a ground count, and a search between the detached bar's ends.
class World {
 public:
  explicit World(const Plan& plan) : plan_(plan) {
    for (std::size_t i = 0; i < plan.source.bars.size(); ++i) {
      addBar(plan.source.bars[i], i);
      where_.push_back(plan.source.bars[i]);
    }
    targets_.insert(plan.target.bars.begin(), plan.target.bars.end());
  }

  // Empty string when fine, else the violated rule.
  std::string apply(const Move& m) {
    if (m.element >= where_.size()) return "element " + std::to_string(m.element) + " does not exist";
    const BarType type = typeOf(plan_.source.bars[m.element]);
    if (m.type != type) {
      return "element " + std::to_string(m.element) + " is a " + std::string(toString(type)) + ", the move says " +
             std::string(toString(m.type));
    }
    if (where_[m.element] != m.from) {
      return "element " + std::to_string(m.element) + " is at " + describe(where_[m.element]) + ", not at " +
             describe(m.from);
    }
    if (m.path.empty()) return "the path is empty";
    if (const Bar* from = std::get_if<Bar>(&m.from)) {
      if (!touches(*from, m.path.front())) return "the path does not start at an end of " + toString(*from);
      removeBar(*from);
      if (!stillWhole(*from)) return structureBroken("after detaching element " + std::to_string(m.element));
    } else {
      const Node& node = std::get<Node>(m.from);
      if (m.path.front() != node) return "the path does not start at the storage node " + toString(node);
      removeStored(node, m.element);
    }
    if (auto bad = checkPath(m.path); !bad.empty()) return bad;
    if (const Bar* to = std::get_if<Bar>(&m.to)) {
      if (!touches(*to, m.path.back())) return "the path does not end at an end of " + toString(*to);
      if (!targets_.count(*to)) return "destination " + toString(*to) + " is not a target bar";
      if (typeOf(*to) != type) return "destination " + toString(*to) + " is not a " + std::string(toString(type)) + " location";
      if (occupant_.count(*to)) return "destination " + toString(*to) + " already holds element " + std::to_string(occupant_[*to]);
      addBar(*to, m.element);
      // The structure was whole, and a bar that touches it keeps it so.
      if (degree_[to->a] == 1 && degree_[to->b] == 1) {
        return structureBroken("after attaching element " + std::to_string(m.element));
      }
    } else {
      const Node& node = std::get<Node>(m.to);
      if (m.path.back() != node) return "the path does not end at the storage node " + toString(node);
      stored_[node].insert(m.element);
      if (!nodeTouched(node)) return "storage node " + toString(node) + " is not on the structure";
    }
    where_[m.element] = m.to;
    return {};
  }

  // End-state rules and the observed summary.
  std::string finish(PlanSummary& observed) const {
    if (auto broken = structureBroken("at the end"); !broken.empty()) return broken;
    std::map<BarType, std::size_t> emptyTargets;
    for (const Bar& t : plan_.target.bars) {
      if (!occupant_.count(t)) ++emptyTargets[typeOf(t)];
    }
    for (std::size_t e = 0; e < where_.size(); ++e) {
      const Bar* at = std::get_if<Bar>(&where_[e]);
      const bool onTarget = at && targets_.count(*at);
      if (onTarget) continue;
      ++observed.leftover;
      const BarType type = typeOf(plan_.source.bars[e]);
      if (emptyTargets[type] > 0) {
        return "element " + std::to_string(e) + " (" + std::string(toString(type)) + ") ends at " + describe(where_[e]) +
               " while " + std::to_string(emptyTargets[type]) + " " + std::string(toString(type)) +
               " target bar(s) stay empty";
      }
    }
    for (const auto& [type, count] : emptyTargets) observed.unbuilt += count;
    return {};
  }

 private:
  std::string checkPath(const std::vector<Node>& path) const {
    if (path.size() == 1 && !nodeTouched(path.front())) {
      return "the path's only node " + toString(path.front()) + " is not on the structure";
    }
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const auto bar = makeBar(path[i], path[i + 1]);
      if (!bar || !occupant_.count(*bar)) {
        return "the path steps from " + toString(path[i]) + " to " + toString(path[i + 1]) + " where no bar is present";
      }
    }
    return {};
  }

  bool nodeTouched(const Node& n) const { return degree_.count(n) != 0; }

  void addBar(const Bar& bar, std::size_t element) {
    occupant_.emplace(bar, element);
    ++degree_[bar.a];
    ++degree_[bar.b];
    groundBars_ += touchesGround(bar) ? 1 : 0;
  }

  void removeBar(const Bar& bar) {
    occupant_.erase(bar);
    for (const Node& n : {bar.a, bar.b}) {
      const auto it = degree_.find(n);
      if (--it->second == 0) degree_.erase(it);
    }
    groundBars_ -= touchesGround(bar) ? 1 : 0;
  }

  // Whether the structure, whole before `gone` was detached, still is: not empty, connected,
  // grounded, and no stored element lost its node. Exactly when structureBroken finds nothing.
  bool stillWhole(const Bar& gone) const {
    if (occupant_.empty() || groundBars_ == 0) return false;
    for (const Node& n : {gone.a, gone.b}) {
      if (!nodeTouched(n) && stored_.count(n)) return false;
    }
    // A bar with a loose end took nothing else with it; otherwise its ends must still be linked.
    return !nodeTouched(gone.a) || !nodeTouched(gone.b) || joinedByBars(gone.a, gone.b, [&](const Bar& b) { return occupant_.count(b) > 0; });
  }

  void removeStored(const Node& node, std::size_t element) {
    auto it = stored_.find(node);
    it->second.erase(element);
    if (it->second.empty()) stored_.erase(it);
  }

  // The full check, over every present bar: the rules broken after a detach or attach, worded.
  // apply() runs it only once the cheap tests above found a break (and finish() once at the end).
  std::string structureBroken(const std::string& when) const {
    std::vector<Bar> bars;
    bars.reserve(occupant_.size());
    std::unordered_set<Node, NodeHash> nodes;
    for (const auto& [bar, element] : occupant_) {
      bars.push_back(bar);
      nodes.insert(bar.a);
      nodes.insert(bar.b);
    }
    const Connectivity c = analyse(bars);
    if (c.bars == 0) return "the structure is empty " + when;
    if (c.components != 1) {
      return "the structure falls apart " + when + " (" + std::to_string(c.components) + " components, largest " +
             std::to_string(c.largestComponent) + " of " + std::to_string(c.bars) + " bars)";
    }
    if (!c.grounded) return "the structure leaves the ground " + when;
    for (const auto& [node, elements] : stored_) {
      if (!nodes.count(node)) {
        return "element " + std::to_string(*elements.begin()) + " stored at " + toString(node) +
               " is no longer on the structure " + when;
      }
    }
    return {};
  }

  const Plan& plan_;
  std::unordered_map<Bar, std::size_t, BarHash> occupant_;
  std::vector<Location> where_;
  std::unordered_map<Node, int, NodeHash> degree_;  // present bars at each touched node
  long groundBars_ = 0;                             // present bars touching the ground
  std::map<Node, std::set<std::size_t>> stored_;
  std::unordered_set<Bar, BarHash> targets_;
};

PlanCheck fail(std::string violation, std::optional<std::size_t> move = std::nullopt) {
  PlanCheck c;
  c.ok = false;
  c.move = move;
  c.violation = move ? "move " + std::to_string(*move) + ": " + violation : std::move(violation);
  return c;
}

std::string structureProblem(const Structure& s, const std::string& what) {
  std::unordered_set<Bar, BarHash> seen;
  for (const Bar& b : s.bars) {
    if (b.a.z < 0 || b.b.z < 0) return what + " bar " + toString(b) + " is below the ground";
    if (!seen.insert(b).second) return what + " bar " + toString(b) + " appears twice";
  }
  const Connectivity c = analyse(s.bars);
  if (!c.connectedAndGrounded()) return what + " is not a connected, grounded structure";
  return {};
}

}  // namespace

PlanCheck replayPlan(const Plan& plan) {
  if (auto bad = structureProblem(plan.source, "the source"); !bad.empty()) return fail(bad);
  if (auto bad = structureProblem(plan.target, "the target"); !bad.empty()) return fail(bad);
  World world(plan);
  PlanCheck result;
  result.observed.matchingCost = plan.summary.matchingCost;
  const std::unordered_set<Bar, BarHash> sourceBars(plan.source.bars.begin(), plan.source.bars.end());
  for (const Bar& t : plan.target.bars) result.observed.kept += sourceBars.count(t);
  std::set<std::size_t> moved;
  for (std::size_t i = 0; i < plan.moves.size(); ++i) {
    const Move& m = plan.moves[i];
    if (auto bad = world.apply(m); !bad.empty()) return fail(bad, i);
    moved.insert(m.element);
    result.observed.cost += static_cast<long>(m.hops());
    result.observed.queued += std::holds_alternative<Node>(m.to) ? 1 : 0;
  }
  result.observed.moving = moved.size();
  if (auto bad = world.finish(result.observed); !bad.empty()) return fail(bad);
  return result;
}

PlanCheck checkPlan(const Plan& plan) {
  PlanCheck result = replayPlan(plan);
  if (!result.ok) return result;
  const PlanSummary& s = plan.summary;
  const PlanSummary& o = result.observed;
  auto mismatch = [&](const std::string& field, long claimed, long seen) {
    return fail("summary." + field + " is " + std::to_string(claimed) + " but the moves give " + std::to_string(seen));
  };
  if (s.kept != o.kept) return mismatch("kept", static_cast<long>(s.kept), static_cast<long>(o.kept));
  if (s.moving != o.moving) return mismatch("moving", static_cast<long>(s.moving), static_cast<long>(o.moving));
  if (s.cost != o.cost) return mismatch("cost", s.cost, o.cost);
  if (s.queued != o.queued) return mismatch("queued", static_cast<long>(s.queued), static_cast<long>(o.queued));
  if (s.leftover != o.leftover) return mismatch("leftover", static_cast<long>(s.leftover), static_cast<long>(o.leftover));
  if (s.unbuilt != o.unbuilt) return mismatch("unbuilt", static_cast<long>(s.unbuilt), static_cast<long>(o.unbuilt));
  if (s.matchingCost < 0 || s.cost < s.matchingCost) {
    return fail("summary.cost " + std::to_string(s.cost) + " is below matching_cost " + std::to_string(s.matchingCost));
  }
  return result;
}

Plan readCheckedPlan(const std::string& path) {
  Plan plan = readPlan(path);
  const PlanCheck check = checkPlan(plan);
  if (!check.ok) throw DataError(path + ": the plan does not check: " + check.violation);
  return plan;
}

}  // namespace trussmorph::planning
