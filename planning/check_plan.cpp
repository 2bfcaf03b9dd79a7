#include "planning/check_plan.hpp"

#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "core/errors.hpp"
#include "planning/live_structure.hpp"
#include "planning/plan_io.hpp"

namespace trussmorph::planning {

namespace {

std::string describe(const Location& where) {
  if (const Bar* b = std::get_if<Bar>(&where)) return "bar " + toString(*b);
  return "node " + toString(std::get<Node>(where));
}

// The replayed world: which element is at which bar, which are stored where; the structure and its
// rules are a LiveStructure's, asked after every detach, attach, store and retrieve.
class World {
 public:
  explicit World(const Plan& plan) : plan_(plan), live_(LiveStructure::ofPlan(plan)), occupant_(live_.barCount(), kNone) {
    for (std::size_t i = 0; i < plan.source.bars.size(); ++i) {
      occupant_[i] = i;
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
      const std::size_t bar = *live_.findBar(*from);
      occupant_[bar] = kNone;
      live_.remove(bar);
      if (const Breach b = live_.check()) return structureBroken(b, "after detaching element " + std::to_string(m.element));
    } else {
      const Node& node = std::get<Node>(m.from);
      if (m.path.front() != node) return "the path does not start at the storage node " + toString(node);
      live_.unstore(*live_.findNode(node), type);
      if (const Breach b = live_.check()) return structureBroken(b, "after retrieving element " + std::to_string(m.element));
    }
    if (auto bad = checkPath(m.path); !bad.empty()) return bad;
    if (const Bar* to = std::get_if<Bar>(&m.to)) {
      if (!touches(*to, m.path.back())) return "the path does not end at an end of " + toString(*to);
      if (!targets_.count(*to)) return "destination " + toString(*to) + " is not a target bar";
      if (typeOf(*to) != type) return "destination " + toString(*to) + " is not a " + std::string(toString(type)) + " location";
      const std::size_t bar = *live_.findBar(*to);
      if (occupant_[bar] != kNone) {
        return "destination " + toString(*to) + " already holds element " + std::to_string(occupant_[bar]);
      }
      occupant_[bar] = m.element;
      live_.add(bar);
      if (const Breach b = live_.check()) return structureBroken(b, "after attaching element " + std::to_string(m.element));
    } else {
      const Node& node = std::get<Node>(m.to);
      if (m.path.back() != node) return "the path does not end at the storage node " + toString(node);
      const auto id = live_.findNode(node);
      if (!id) return "storage node " + toString(node) + " is not on the structure";
      live_.store(*id, type);
      if (const Breach b = live_.check()) {
        if (b.kind == Breach::Kind::storedOff && b.at == *id) return "storage node " + toString(node) + " is not on the structure";
        return structureBroken(b, "after storing element " + std::to_string(m.element));
      }
    }
    where_[m.element] = m.to;
    return {};
  }

  // End-state rules and the observed summary.
  std::string finish(PlanSummary& observed) const {
    if (const Breach b = live_.breach()) return structureBroken(b, "at the end");
    std::map<BarType, std::size_t> emptyTargets;
    for (const Bar& t : plan_.target.bars) {
      const auto bar = live_.findBar(t);
      if (!bar || occupant_[*bar] == kNone) ++emptyTargets[typeOf(t)];
    }
    for (std::size_t e = 0; e < where_.size(); ++e) {
      const Bar* at = std::get_if<Bar>(&where_[e]);
      const bool onTarget = at && targets_.count(*at);
      if (onTarget) continue;
      ++observed.leftover;
      observed.parked += std::holds_alternative<Node>(where_[e]) ? 1 : 0;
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
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  std::string checkPath(const std::vector<Node>& path) const {
    if (path.size() == 1) {
      const auto node = live_.findNode(path.front());
      if (!node || !live_.touched(*node)) return "the path's only node " + toString(path.front()) + " is not on the structure";
    }
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      const auto bar = makeBar(path[i], path[i + 1]);
      const auto id = bar ? live_.findBar(*bar) : std::nullopt;
      if (!id || !live_.present(*id)) {
        return "the path steps from " + toString(path[i]) + " to " + toString(path[i + 1]) + " where no bar is present";
      }
    }
    return {};
  }

  // The breach a LiveStructure found, worded.
  std::string structureBroken(const Breach& b, const std::string& when) const {
    switch (b.kind) {
      case Breach::Kind::empty:
        return "the structure is empty " + when;
      case Breach::Kind::apart:
        return "the structure falls apart " + when + " (" + std::to_string(b.components) + " components, largest " +
               std::to_string(b.largest) + " of " + std::to_string(live_.count()) + " bars)";
      case Breach::Kind::ungrounded:
        return "the structure leaves the ground " + when;
      case Breach::Kind::storedOff:
        return "element " + std::to_string(firstStoredAt(live_.node(b.at))) + " stored at " + toString(live_.node(b.at)) +
               " is no longer on the structure " + when;
      default:
        return "the structure is broken " + when;
    }
  }

  std::size_t firstStoredAt(const Node& node) const {
    for (std::size_t e = 0; e < where_.size(); ++e) {
      const Node* stored = std::get_if<Node>(&where_[e]);
      if (stored && *stored == node) return e;
    }
    return kNone;
  }

  const Plan& plan_;
  LiveStructure live_;
  std::vector<std::size_t> occupant_;  // element at each bar of live_, kNone when empty
  std::vector<Location> where_;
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
    result.observed.queued += std::holds_alternative<Node>(m.from) ? 1 : 0;  // each retrieve ends one temporary store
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
  if (s.parked != o.parked) return mismatch("parked", static_cast<long>(s.parked), static_cast<long>(o.parked));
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
