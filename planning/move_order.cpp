#include "planning/move_order.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "planning/live_structure.hpp"
#include "planning/log.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

namespace {

constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
// How many ready elements (in preference order) a direct step tries for a path without excess, and
// how many detachable elements an exchange step weighs against each other. Each try is one BFS, so
// large structures (more than kWideLimit bars in source and target) get the narrow widths.
constexpr std::size_t kWideLimit = 2000;
constexpr std::size_t kDirectWidth[2] = {std::numeric_limits<std::size_t>::max(), 32};
constexpr std::size_t kExchangeWidth[2] = {64, 16};

// The first `limit` of `items` in the order of their keys, each computed once. The keys end with
// the item itself, so they are distinct and the order is total.
template <class KeyOf>
std::vector<std::size_t> firstBy(const std::vector<std::size_t>& items, std::size_t limit, KeyOf keyOf) {
  std::vector<std::pair<decltype(keyOf(std::size_t{})), std::size_t>> keyed;
  keyed.reserve(items.size());
  for (std::size_t item : items) keyed.emplace_back(keyOf(item), item);
  const auto end = keyed.begin() + static_cast<std::ptrdiff_t>(std::min(limit, keyed.size()));
  std::partial_sort(keyed.begin(), end, keyed.end());
  std::vector<std::size_t> first;
  first.reserve(static_cast<std::size_t>(end - keyed.begin()));
  for (auto it = keyed.begin(); it != end; ++it) first.push_back(it->second);
  return first;
}

// The state of the reconfiguration while moves are chosen. Bars are the union of the source bars
// (ids 0..m-1, element i starts at bar i) and the open target bars (ids m..).
class Orderer {
 public:
  Orderer(const Structure& source, const Matching& matching, const std::optional<mechanics::MechanicsChoice>& structural)
      : Orderer(source, matching, unionBars(source, matching), structural) {}

  Orderer(const Structure& source, const Matching& matching, const std::vector<Bar>& bars,
          const std::optional<mechanics::MechanicsChoice>& structural)
      : source_(source), graph_(bars), live_(bars) {
    const std::size_t m = source.bars.size();
    occupant_.assign(bars.size(), kNone);
    owner_.assign(bars.size(), kNone);
    isTarget_.assign(bars.size(), 0);
    permanent_.assign(graph_.nodeCount(), 0);
    location_.assign(m, Place{});
    target_.assign(m, kNone);
    ownDistance_.assign(m, OwnDistance{});
    targetDistances_.resize(bars.size());
    for (std::size_t i = 0; i < m; ++i) {
      location_[i] = Place{i, false};
      occupant_[i] = i;
      live_.add(i);
    }
    std::unordered_map<Bar, std::size_t, BarHash> placedIndex;
    for (std::size_t j = 0; j < matching.placed.bars.size(); ++j) placedIndex.emplace(matching.placed.bars[j], j);
    std::vector<std::size_t> placedToUnion(matching.placed.bars.size(), kNone);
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
    if (structural) {
      rule_ = std::make_unique<StructuralRule>(bars, *structural);
      live_.setStructuralRule(rule_.get());
    }
  }

  OrderOutcome run() {
    OrderOutcome out;
    const std::size_t limit = 4 * source_.bars.size() + 16;
    for (std::size_t iteration = 0; iteration < limit; ++iteration) {
      if (finished()) {
        out.moves = std::move(moves_);
        return out;
      }
      const std::vector<char> bridge = graph_.bridges(live_.presentMask());
      if (moveDirect(bridge)) continue;
      if (exchange(bridge)) continue;
      if (buffer(bridge)) continue;
      out.ok = false;
      out.reason = blockedReason(bridge);
      return out;
    }
    out.ok = false;
    out.reason = "internal limit on ordering steps reached";
    return out;
  }

 private:
  struct Place {
    std::size_t id = kNone;  // bar id, or node id when stored
    bool stored = false;
  };

  // An element's union-graph distance to its target, for the place and target it was measured at.
  struct OwnDistance {
    std::size_t place = kNone;
    bool stored = false;
    std::size_t target = kNone;
    int hops = TrussGraph::unreachable;
  };

  // Source bars first (bar i holds element i), then the placed target bars not in the source.
  static std::vector<Bar> unionBars(const Structure& source, const Matching& matching) {
    std::unordered_set<Bar, BarHash> sourceBars(source.bars.begin(), source.bars.end());
    std::vector<Bar> bars = source.bars;
    for (const Bar& b : matching.placed.bars) {
      if (!sourceBars.count(b)) bars.push_back(b);
    }
    return bars;
  }

  void markPermanent(std::size_t bar) {
    const auto [a, b] = graph_.ends(bar);
    permanent_[a] = permanent_[b] = 1;
  }

  std::size_t narrow() const { return graph_.barCount() > kWideLimit ? 1 : 0; }

  BarType typeOfElement(std::size_t e) const { return typeOf(source_.bars[e]); }

  bool atTarget(std::size_t e) const { return !location_[e].stored && isTarget_[location_[e].id]; }

  bool finished() const {
    for (std::size_t e = 0; e < target_.size(); ++e) {
      if (target_[e] != kNone && (location_[e].stored || location_[e].id != target_[e])) return false;
    }
    return true;
  }

  // Why a bar cannot be detached right now, or nullopt when it can.
  std::optional<std::string> detachBlocker(std::size_t bar, const std::vector<char>& bridge) const {
    const Breach b = live_.withoutBar(bar, bridge);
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

  LiveStructure::Leaving leavingOf(std::size_t e) const {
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

  // Whether the structure stands once e has left its place and arrived at bar `to` (under the
  // structural rule when there is one; otherwise whether `to` meets the bars left).
  bool standsWith(std::size_t e, std::size_t to) const { return !live_.withBar(to, leavingOf(e)); }

  bool canLeave(std::size_t e, const std::vector<char>& bridge) const {
    return location_[e].stored || !detachBlocker(location_[e].id, bridge);
  }

  // Degree of a node once `leaving` (a bar id, or kNone) is gone.
  std::size_t degreeWithout(std::size_t node, std::size_t leaving) const {
    return leaving == kNone ? live_.degree(node) : live_.degreeWithout(node, leaving);
  }

  std::size_t leavingBar(std::size_t e) const { return location_[e].stored ? kNone : location_[e].id; }

  std::vector<std::size_t> liveEnds(std::size_t bar, std::size_t leaving) const {
    std::vector<std::size_t> ends;
    const auto [a, b] = graph_.ends(bar);
    for (std::size_t n : {a, b}) {
      if (degreeWithout(n, leaving) > 0) ends.push_back(n);
    }
    return ends;
  }

  bool attachable(std::size_t bar, std::size_t leaving) const { return !liveEnds(bar, leaving).empty(); }

  std::vector<std::size_t> startNodes(std::size_t e) const {
    if (location_[e].stored) return {location_[e].id};
    return liveEnds(location_[e].id, location_[e].id);
  }

  // Hop distance in the full union graph from an element's current place (both ends of its bar, or
  // its storage node) to the nearer end of a bar: the lower bound any path through present bars can
  // reach. An element's distance to its own target is measured once per (place, target) and kept;
  // others are read off the bar's distance field (the graph is undirected).
  int unionDistance(std::size_t e, std::size_t bar) {
    const Place& p = location_[e];
    if (bar != target_[e]) {
      const std::vector<int>& d = targetDistances(bar);
      if (p.stored) return d[p.id];
      const auto [a, b] = graph_.ends(p.id);
      return std::min(d[a], d[b]);
    }
    OwnDistance& own = ownDistance_[e];
    if (own.place != p.id || own.stored != p.stored || own.target != bar) {
      const auto [a, b] = graph_.ends(bar);
      const std::size_t to[] = {a, b};
      const auto [c, d] = p.stored ? std::pair{p.id, p.id} : graph_.ends(p.id);
      const std::size_t from[] = {c, d};
      unionSearch_.run(from, {}, to);
      const auto nearest = unionSearch_.nearest();
      own = OwnDistance{p.id, p.stored, bar, nearest ? unionSearch_.distance(*nearest) : TrussGraph::unreachable};
    }
    return own.hops;
  }

  // Union-graph hops from every node to the nearer end of a bar, computed once per bar.
  const std::vector<int>& targetDistances(std::size_t bar) {
    std::vector<int>& d = targetDistances_[bar];
    if (d.empty()) {
      const auto [a, b] = graph_.ends(bar);
      const std::size_t from[] = {a, b};
      d = graph_.distances(from);
    }
    return d;
  }

  // Runs search_ from e's start nodes through the present bars other than e's own (see
  // TrussSearch::run for `to` and `maxHops`).
  void searchFrom(std::size_t e, std::span<const std::size_t> to = {}, int maxHops = TrussSearch::unlimited) {
    const std::size_t leaving = leavingBar(e);
    if (leaving == kNone) {
      search_.run(startNodes(e), live_.presentMask(), to, maxHops);
      return;
    }
    live_.remove(leaving);
    search_.run(startNodes(e), live_.presentMask(), to, maxHops);
    live_.add(leaving);
  }

  // A shortest path for e to the nearest of `to`, as searchFrom finds it; nullopt when none is
  // within maxHops.
  std::optional<std::vector<std::size_t>> pathTo(std::size_t e, std::span<const std::size_t> to,
                                                 int maxHops = TrussSearch::unlimited) {
    searchFrom(e, to, maxHops);
    if (!search_.nearest()) return std::nullopt;
    return search_.pathTo(*search_.nearest());
  }

  // Dismantle from the top: stored elements first, then the highest source bars, then element order.
  std::tuple<int, int, std::size_t> fromPreference(std::size_t e) const {
    const Place& p = location_[e];
    const int fromZ = p.stored ? graph_.node(p.id).z : std::max(graph_.bar(p.id).a.z, graph_.bar(p.id).b.z);
    return {p.stored ? 0 : 1, -fromZ, e};
  }

  // Build from the bottom: lower target bars first, then the dismantling preference.
  std::tuple<int, std::tuple<int, int, std::size_t>> preference(std::size_t e, std::size_t toBar) const {
    const Bar& t = graph_.bar(toBar);
    return {std::min(t.a.z, t.b.z), fromPreference(e)};
  }

  void recordMove(std::size_t e, const std::vector<std::size_t>& path, Location to) {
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

  void leave(std::size_t e) {
    Place& p = location_[e];
    if (p.stored) {
      live_.unstore(p.id, typeOfElement(e));
    } else {
      occupant_[p.id] = kNone;
      live_.remove(p.id);
    }
  }

  void attach(std::size_t e, std::size_t bar, const std::vector<std::size_t>& path) {
    recordMove(e, path, graph_.bar(bar));
    leave(e);
    location_[e] = Place{bar, false};
    occupant_[bar] = e;
    live_.add(bar);
    markPermanent(bar);
  }

  void store(std::size_t e, std::size_t node, const std::vector<std::size_t>& path) {
    recordMove(e, path, graph_.node(node));
    leave(e);
    location_[e] = Place{node, true};
    live_.store(node, typeOfElement(e));
  }

  // Moves an element to its own target when both ends allow it and its path through present bars
  // is as short as the matching's distance (no excess over the optimum).
  bool moveDirect(const std::vector<char>& bridge) {
    std::vector<std::size_t> ready;
    for (std::size_t e = 0; e < target_.size(); ++e) {
      const std::size_t t = target_[e];
      if (t == kNone || (!location_[e].stored && location_[e].id == t)) continue;
      if (!canLeave(e, bridge) || !standsWith(e, t)) continue;
      ready.push_back(e);
    }
    for (std::size_t e : firstBy(ready, kDirectWidth[narrow()], [&](std::size_t e) { return preference(e, target_[e]); })) {
      const std::size_t t = target_[e];
      // A path through present bars is never shorter than the union-graph distance, so one within
      // that many hops has no excess.
      const int least = unionDistance(e, t);
      if (least == TrussGraph::unreachable) continue;
      const auto path = pathTo(e, liveEnds(t, leavingBar(e)), least);
      if (path) {
        attach(e, t, *path);
        return true;
      }
    }
    return false;
  }

  // Elements that may change their destination: not at a target bar.
  std::vector<std::size_t> movable(const std::vector<char>& bridge) const {
    std::vector<std::size_t> result;
    for (std::size_t e = 0; e < location_.size(); ++e) {
      if (!atTarget(e) && canLeave(e, bridge)) result.push_back(e);
    }
    return result;
  }

  std::vector<std::size_t> openTargets() const {
    std::vector<std::size_t> result;
    for (std::size_t bar = 0; bar < isTarget_.size(); ++bar) {
      if (isTarget_[bar] && occupant_[bar] == kNone) result.push_back(bar);
    }
    return result;
  }

  // The paper's exchange, generalised: some detachable element e goes to a reachable open target u
  // of its type — its own (with a detour) or another's, whose owner then takes e's old target (or
  // becomes a leftover; or the old target stays unbuilt). Chosen by the least rise of
  // (hops travelled now + union-graph distances still to travel) over the current assignment.
  bool exchange(const std::vector<char>& bridge) {
    const std::vector<std::size_t> open = openTargets();
    const std::vector<std::size_t> elements =
        firstBy(movable(bridge), kExchangeWidth[narrow()], [&](std::size_t e) { return fromPreference(e); });
    std::optional<std::tuple<long, std::tuple<int, std::tuple<int, int, std::size_t>>, std::size_t, std::size_t>> best;
    for (std::size_t e : elements) {
      const std::size_t leaving = leavingBar(e);
      searchFrom(e);
      for (std::size_t u : open) {
        if (typeOf(graph_.bar(u)) != typeOfElement(e)) continue;
        int hops = std::numeric_limits<int>::max();
        const auto [a, b] = graph_.ends(u);
        for (std::size_t n : {a, b}) {
          const int d = search_.distance(n);
          if (d != TrussGraph::unreachable && degreeWithout(n, leaving) > 0) hops = std::min(hops, d);
        }
        if (hops == std::numeric_limits<int>::max()) continue;
        const std::size_t other = owner_[u];
        long rise = hops;
        if (target_[e] != kNone) rise -= unionDistance(e, target_[e]);
        if (other != kNone && other != e) {
          rise -= unionDistance(other, u);
          if (target_[e] != kNone) rise += unionDistance(other, target_[e]);
        }
        const auto candidate = std::make_tuple(rise, preference(e, u), e, u);
        if ((!best || candidate < *best) && standsWith(e, u)) best = candidate;
      }
    }
    if (!best) return false;
    const std::size_t e = std::get<2>(*best);
    const std::size_t u = std::get<3>(*best);
    const std::size_t other = owner_[u];
    const std::size_t old = target_[e];
    if (other != e) {
      planningLog().debug("exchange: element {} takes {} from {}", e, toString(graph_.bar(u)),
                          other == kNone ? std::string("nobody") : std::to_string(other));
      if (old != kNone) owner_[old] = other;
      if (other != kNone) target_[other] = old;
      owner_[u] = e;
      target_[e] = u;
    }
    attach(e, u, *pathTo(e, liveEnds(u, leavingBar(e))));
    return true;
  }

  // Parks a detachable element at a node of the structure so that others become detachable: the
  // paper's queue. Prefers an element whose removal unblocks a move, and nodes that stay touched.
  bool buffer(const std::vector<char>& bridge) {
    std::vector<std::size_t> candidates;
    for (std::size_t e = 0; e < location_.size(); ++e) {
      if (!location_[e].stored && !atTarget(e) && !detachBlocker(location_[e].id, bridge)) candidates.push_back(e);
    }
    if (candidates.empty()) return false;
    candidates = firstBy(candidates, candidates.size(),
                         [&](std::size_t e) { return std::make_tuple(target_[e] == kNone, fromPreference(e)); });
    const auto unblocking = std::find_if(candidates.begin(), candidates.end(), [&](std::size_t e) { return unblocks(e); });
    if (unblocking != candidates.end()) std::rotate(candidates.begin(), unblocking, unblocking + 1);
    for (std::size_t chosen : candidates) {
      const std::size_t leaving = location_[chosen].id;
      searchFrom(chosen);
      std::optional<std::tuple<int, int, int, std::size_t>> bestNode;
      for (std::size_t n = 0; n < graph_.nodeCount(); ++n) {
        const int hops = search_.distance(n);
        if (hops == TrussGraph::unreachable || degreeWithout(n, leaving) == 0) continue;
        const int toGoal = target_[chosen] == kNone ? 0 : targetDistances(target_[chosen])[n];
        const auto key = std::make_tuple(permanent_[n] ? 0 : 1, toGoal, hops, n);
        if ((!bestNode || key < *bestNode) && !live_.withStored(n, typeOfElement(chosen), leavingOf(chosen))) bestNode = key;
      }
      if (!bestNode) continue;
      const std::size_t node = std::get<3>(*bestNode);
      planningLog().debug("buffer: element {} stored at {}", chosen, toString(graph_.node(node)));
      store(chosen, node, search_.pathTo(node));
      return true;
    }
    return false;
  }

  // Whether detaching e would let some element of a needed type reach a reachable open target.
  bool unblocks(std::size_t e) {
    const std::size_t bar = location_[e].id;
    live_.remove(bar);
    const std::vector<char> bridge = graph_.bridges(live_.presentMask());
    bool found = false;
    const std::vector<std::size_t> open = openTargets();
    for (std::size_t other = 0; other < location_.size() && !found; ++other) {
      if (other == e || atTarget(other) || location_[other].stored || !canLeave(other, bridge)) continue;
      for (std::size_t u : open) {
        if (typeOf(graph_.bar(u)) == typeOfElement(other) && attachable(u, leavingBar(other))) {
          found = true;
          break;
        }
      }
    }
    live_.add(bar);
    return found;
  }

  std::string blockedReason(const std::vector<char>& bridge) const {
    std::size_t remaining = 0;
    for (std::size_t e = 0; e < target_.size(); ++e) remaining += target_[e] != kNone && !atTarget(e);
    std::string reason = "no valid order: " + std::to_string(remaining) + " element(s) cannot reach their targets";
    if (live_.hasStructuralRule()) {
      std::size_t steps = 0;  // detaches and attaches so far, as check --structural numbers its steps
      for (const Move& m : moves_) steps += std::holds_alternative<Bar>(m.from) + std::holds_alternative<Bar>(m.to);
      reason += " standing after " + std::to_string(moves_.size()) + " move(s) (step " + std::to_string(steps) +
                " of check --structural is the last)";
    }
    for (std::size_t e = 0; e < location_.size(); ++e) {
      if (target_[e] == kNone || atTarget(e) || location_[e].stored) continue;
      const auto blocker = detachBlocker(location_[e].id, bridge);
      if (blocker) {
        return reason + "; first blocking element " + std::to_string(e) + " at " + toString(graph_.bar(location_[e].id)) +
               " (" + std::string(toString(typeOfElement(e))) + "): " + *blocker;
      }
    }
    if (live_.hasStructuralRule()) {
      for (std::size_t e = 0; e < location_.size(); ++e) {
        if (target_[e] == kNone || atTarget(e)) continue;
        const Breach b = live_.withBar(target_[e], leavingOf(e));
        if (b.kind == Breach::Kind::mechanism || b.kind == Breach::Kind::overloaded) {
          return reason + "; first blocking element " + std::to_string(e) + " (" + std::string(toString(typeOfElement(e))) +
                 "): attached at " + toString(graph_.bar(target_[e])) + ", " + describe(live_, b);
        }
      }
    }
    return reason + "; no open target touches the structure";
  }

  const Structure& source_;
  TrussGraph graph_;
  TrussSearch search_{graph_};       // through present bars
  TrussSearch unionSearch_{graph_};  // through all bars
  LiveStructure live_;                // the present bars and stored elements, over graph_'s bars
  std::vector<std::size_t> occupant_;  // element at each bar
  std::vector<std::size_t> owner_;     // element assigned to each target bar
  std::vector<char> isTarget_;
  std::vector<char> permanent_;        // node touched by a bar that never leaves
  std::vector<Place> location_;
  std::vector<std::size_t> target_;    // destination bar of each element, kNone for leftovers
  std::vector<OwnDistance> ownDistance_;       // per element, see unionDistance
  std::vector<std::vector<int>> targetDistances_;  // per bar, empty until asked for
  std::vector<Move> moves_;
  std::unique_ptr<StructuralRule> rule_;  // plan --structural: the rule live_ obeys
};

// Leftovers stay in place, so they should rest on the final structure: per type, as many leftovers
// as the matching has, chosen first among the elements touching a target node (the matching's own
// leftovers first, then those farthest from their targets); the rest re-assigned optimally.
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

}  // namespace

OrderOutcome orderMoves(const Structure& source, const Matching& matching, const std::optional<mechanics::MechanicsChoice>& structural) {
  return Orderer(source, withStableLeftovers(source, matching), structural).run();
}

}  // namespace trussmorph::planning
