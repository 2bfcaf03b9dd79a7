#include "planning/order_state.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <variant>

namespace trussmorph::planning {

namespace {

// Source bars first (bar i holds element i), then the placed target bars not in the source.
std::vector<Bar> unionBars(const Structure& source, const Matching& matching) {
  std::unordered_set<Bar, BarHash> sourceBars(source.bars.begin(), source.bars.end());
  std::vector<Bar> bars = source.bars;
  for (const Bar& b : matching.placed.bars) {
    if (!sourceBars.count(b)) bars.push_back(b);
  }
  return bars;
}

}  // namespace

OrderState::OrderState(const Structure& source, const Matching& matching,
                       const std::optional<mechanics::MechanicsChoice>& structural)
    : OrderState(source, matching, unionBars(source, matching), structural) {}

OrderState::OrderState(const Structure& source, const Matching& matching, const std::vector<Bar>& bars,
                       const std::optional<mechanics::MechanicsChoice>& structural)
    : source_(source), graph_(bars), live_(bars) {
  const std::size_t m = source.bars.size();
  occupant_.assign(bars.size(), none);
  owner_.assign(bars.size(), none);
  isTarget_.assign(bars.size(), 0);
  permanent_.assign(graph_.nodeCount(), 0);
  location_.assign(m, Place{});
  target_.assign(m, none);
  for (std::size_t i = 0; i < m; ++i) {
    location_[i] = Place{i, false};
    occupant_[i] = i;
    live_.add(i);
  }
  std::unordered_map<Bar, std::size_t, BarHash> placedIndex;
  for (std::size_t j = 0; j < matching.placed.bars.size(); ++j) placedIndex.emplace(matching.placed.bars[j], j);
  std::vector<std::size_t> placedToUnion(matching.placed.bars.size(), none);
  for (std::size_t bar = 0; bar < bars.size(); ++bar) {
    const auto it = placedIndex.find(graph_.bar(bar));
    if (it == placedIndex.end()) continue;
    isTarget_[bar] = 1;
    placedToUnion[it->second] = bar;
    if (bar < m) markPermanent(bar);
  }
  for (const auto& [element, placed] : matching.pairs) {
    target_[element] = placedToUnion[placed];
    owner_[placedToUnion[placed]] = element;
  }
  for (std::size_t e = 0; e < m; ++e) remaining_ += done(e) ? 0 : 1;
  if (structural) {
    rule_ = std::make_unique<StructuralRule>(bars, *structural);
    live_.setStructuralRule(rule_.get());
  }
}

void OrderState::markPermanent(std::size_t bar) {
  const auto [a, b] = graph_.ends(bar);
  permanent_[a] = permanent_[b] = 1;
}

std::vector<std::size_t> OrderState::openTargets() const {
  std::vector<std::size_t> result;
  for (std::size_t bar = 0; bar < isTarget_.size(); ++bar) {
    if (isTarget_[bar] && occupant_[bar] == none) result.push_back(bar);
  }
  return result;
}

void OrderState::exchangeTargets(std::size_t e, std::size_t u) {
  const std::size_t other = owner_[u];
  if (other == e) return;
  elementChanges_.push_back(e);
  if (other != none) elementChanges_.push_back(other);
  const std::size_t old = target_[e];
  remaining_ -= (done(e) ? 0 : 1) + (other != none && !done(other) ? 1 : 0);
  if (old != none) owner_[old] = other;
  if (other != none) target_[other] = old;
  owner_[u] = e;
  target_[e] = u;
  remaining_ += (done(e) ? 0 : 1) + (other != none && !done(other) ? 1 : 0);
}

std::optional<std::string> OrderState::detachBlocker(std::size_t bar, const std::vector<char>& bridge) const {
  return describeDetach(live_.withoutBar(bar, bridge));
}

std::optional<std::string> OrderState::detachBlocker(std::size_t bar) const {
  constexpr std::size_t kSearched = 1;  // questions per state answered by search before the bridges
  if (bridgesVersion_ != presenceChanges_.size()) {
    bridgesVersion_ = presenceChanges_.size();
    bridges_.clear();
    searched_ = 0;
  }
  if (bridges_.empty() && searched_ < kSearched) {
    ++searched_;
    return describeDetach(live_.withoutBar(bar));
  }
  if (bridges_.empty()) bridges_ = bridges();
  return describeDetach(live_.withoutBar(bar, bridges_));
}

std::optional<std::string> OrderState::describeDetach(const Breach& b) const {
  switch (b.kind) {
    case Breach::Kind::none:
      return std::nullopt;
    case Breach::Kind::empty:
      return "it is the last bar";
    case Breach::Kind::apart:
      return "removing it would disconnect the structure";
    case Breach::Kind::ungrounded:
      return "it is the last bar on the ground";
    case Breach::Kind::storedOff:
      return "stored elements rest on its node " + toString(graph_.node(b.at));
    default:
      return describe(live_, b);
  }
}

LiveStructure::Leaving OrderState::leavingOf(std::size_t e) const {
  const Place& p = location_[e];
  LiveStructure::Leaving l;
  if (p.stored) {
    l.storedAt = p.id;
  } else {
    l.bar = p.id;
  }
  l.type = typeOfElement(e);
  return l;
}

std::vector<std::size_t> OrderState::liveEnds(std::size_t bar, std::size_t leaving) const {
  std::vector<std::size_t> ends;
  const auto [a, b] = graph_.ends(bar);
  for (std::size_t n : {a, b}) {
    if (degreeWithout(n, leaving) > 0) ends.push_back(n);
  }
  return ends;
}

std::vector<std::size_t> OrderState::startNodes(std::size_t e) const {
  if (location_[e].stored) return {location_[e].id};
  return liveEnds(location_[e].id, location_[e].id);
}

void OrderState::searchFrom(std::size_t e, TrussSearch& search, std::span<const std::size_t> to, int maxHops) {
  const std::size_t leaving = leavingBar(e);
  if (leaving == none) {
    search.run(startNodes(e), live_.presentMask(), to, maxHops);
    return;
  }
  live_.remove(leaving);
  search.run(startNodes(e), live_.presentMask(), to, maxHops);
  live_.add(leaving);
}

void OrderState::recordMove(std::size_t e, const std::vector<std::size_t>& path, Location to) {
  Move m;
  m.element = e;
  m.type = typeOfElement(e);
  const Place& p = location_[e];
  if (p.stored) {
    m.from = graph_.node(p.id);
  } else {
    m.from = graph_.bar(p.id);
  }
  m.to = std::move(to);
  for (std::size_t n : path) m.path.push_back(graph_.node(n));
  moves_.push_back(std::move(m));
}

void OrderState::addBar(std::size_t bar) {
  live_.add(bar);
  presenceChanges_.push_back(bar);
}

void OrderState::removeBar(std::size_t bar) {
  live_.remove(bar);
  presenceChanges_.push_back(bar);
}

void OrderState::leave(std::size_t e) {
  elementChanges_.push_back(e);
  Place& p = location_[e];
  if (p.stored) {
    live_.unstore(p.id, typeOfElement(e));
  } else {
    occupant_[p.id] = none;
    removeBar(p.id);
  }
}

void OrderState::attach(std::size_t e, std::size_t bar, const std::vector<std::size_t>& path) {
  if (const Breach b = attachBreach(e, bar)) {
    throw std::logic_error("move order: element " + std::to_string(e) + " attached at " + toString(graph_.bar(bar)) +
                           " although " + describe(live_, b));
  }
  recordMove(e, path, graph_.bar(bar));
  const bool wasDone = done(e);
  leave(e);
  location_[e] = Place{bar, false};
  occupant_[bar] = e;
  addBar(bar);
  markPermanent(bar);
  remaining_ += (done(e) ? 0 : 1) - (wasDone ? 0 : 1);
}

void OrderState::store(std::size_t e, std::size_t node, const std::vector<std::size_t>& path) {
  if (const Breach b = storeBreach(e, node)) {
    throw std::logic_error("move order: element " + std::to_string(e) + " stored at " + toString(graph_.node(node)) +
                           " although " + describe(live_, b));
  }
  recordMove(e, path, graph_.node(node));
  const bool wasDone = done(e);
  leave(e);
  location_[e] = Place{node, true};
  live_.store(node, typeOfElement(e));
  remaining_ += (done(e) ? 0 : 1) - (wasDone ? 0 : 1);
}

std::string OrderState::blockedReason(const std::vector<char>& bridge) const {
  std::string reason = "no valid order: " + std::to_string(remaining_) + " element(s) cannot reach their targets";
  if (live_.hasStructuralRule()) {
    std::size_t steps = 0;  // detaches and attaches so far, as check --structural numbers its steps
    for (const Move& m : moves_) steps += std::holds_alternative<Bar>(m.from) + std::holds_alternative<Bar>(m.to);
    reason += " standing after " + std::to_string(moves_.size()) + " move(s) (step " + std::to_string(steps) +
              " of check --structural is the last)";
  }
  for (std::size_t e = 0; e < location_.size(); ++e) {
    if (target_[e] == none || atTarget(e) || location_[e].stored) continue;
    const auto blocker = detachBlocker(location_[e].id, bridge);
    if (blocker) {
      return reason + "; first blocking element " + std::to_string(e) + " at " + toString(graph_.bar(location_[e].id)) +
             " (" + std::string(toString(typeOfElement(e))) + "): " + *blocker;
    }
  }
  if (live_.hasStructuralRule()) {
    for (std::size_t e = 0; e < location_.size(); ++e) {
      if (target_[e] == none || atTarget(e)) continue;
      const Breach b = attachBreach(e, target_[e]);
      if (b.kind == Breach::Kind::mechanism || b.kind == Breach::Kind::overloaded) {
        return reason + "; first blocking element " + std::to_string(e) + " (" + std::string(toString(typeOfElement(e))) +
               "): attached at " + toString(graph_.bar(target_[e])) + ", " + describe(live_, b);
      }
    }
  }
  return reason + "; no open target touches the structure";
}

Matching withStableLeftovers(const Structure& source, const Matching& matching) {
  if (matching.leftovers.empty()) return matching;
  std::unordered_set<Node, NodeHash> targetNodes;
  for (const Bar& b : matching.placed.bars) targetNodes.insert({b.a, b.b});
  auto resting = [&](std::size_t e) { return targetNodes.count(source.bars[e].a) || targetNodes.count(source.bars[e].b); };
  if (std::all_of(matching.leftovers.begin(), matching.leftovers.end(), resting)) return matching;
  std::map<std::size_t, std::size_t> targetOf(matching.pairs.begin(), matching.pairs.end());
  auto far = [&](std::size_t e) {
    const auto it = targetOf.find(e);
    if (it == targetOf.end()) return std::numeric_limits<int>::max();
    const Bar& s = source.bars[e];
    const Bar& t = matching.placed.bars[it->second];
    return std::max({std::abs(s.a.z - t.a.z), std::abs(s.a.x - t.a.x), std::abs(s.a.y - t.a.y)});
  };
  std::vector<std::size_t> chosen;
  for (BarType type : {BarType::side, BarType::diagonal, BarType::body}) {
    std::vector<std::size_t> current;
    for (std::size_t e : matching.leftovers) {
      if (typeOf(source.bars[e]) == type) current.push_back(e);
    }
    if (current.empty()) continue;
    std::vector<std::size_t> pool = current;
    for (const auto& [e, t] : matching.pairs) {
      if (typeOf(source.bars[e]) == type) pool.push_back(e);
    }
    std::stable_sort(pool.begin(), pool.end(), [&](std::size_t a, std::size_t b) {
      return std::make_tuple(!resting(a), -far(a), a) < std::make_tuple(!resting(b), -far(b), b);
    });
    chosen.insert(chosen.end(), pool.begin(), pool.begin() + static_cast<std::ptrdiff_t>(current.size()));
  }
  return reassign(source, matching, chosen);
}

}  // namespace trussmorph::planning
