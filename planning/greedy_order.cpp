// The greedy order (see move_orders.hpp) and its step engine (greedy_steps.hpp): the order of
// trussmorph before #11, kept for comparison and as the default order's fallback.
#include <algorithm>
#include <limits>
#include <optional>
#include <tuple>

#include "planning/greedy_steps.hpp"
#include "planning/log.hpp"
#include "planning/move_order.hpp"
#include "planning/order_steps.hpp"

namespace trussmorph::planning {

namespace {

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

class GreedyOrder final : public MoveOrder {
 public:
  OrderOutcome order(const Structure& source, const Matching& matching,
                     const std::optional<mechanics::MechanicsChoice>& structural) const override {
    OrderState state(source, withStableLeftovers(source, matching), structural);
    GreedySteps greedy(state);
    return runSteps(state, {.greedy = &greedy, .stepsPerElement = 4});
  }
};

}  // namespace

std::unique_ptr<MoveOrder> makeGreedyOrder() { return std::make_unique<GreedyOrder>(); }

GreedySteps::GreedySteps(OrderState& state)
    : state_(state),
      search_(state.graph()),
      unionSearch_(state.graph()),
      ownDistance_(state.elementCount()),
      targetDistances_(state.graph().barCount()) {}

bool GreedySteps::step(const std::vector<char>& bridge) { return moveDirect(bridge) || exchange(bridge) || buffer(bridge); }

std::size_t GreedySteps::narrow() const { return graph().barCount() > kWideLimit ? 1 : 0; }

// Hop distance in the full union graph from an element's current place (both ends of its bar, or
// its storage node) to the nearer end of a bar: the lower bound any path through present bars can
// reach. An element's distance to its own target is measured once per (place, target) and kept;
// others are read off the bar's distance field (the graph is undirected).
int GreedySteps::unionDistance(std::size_t e, std::size_t bar) {
  const OrderState::Place& p = state_.location(e);
  if (bar != state_.target(e)) {
    const std::vector<int>& d = targetDistances(bar);
    if (p.stored) return d[p.id];
    const auto [a, b] = graph().ends(p.id);
    return std::min(d[a], d[b]);
  }
  OwnDistance& own = ownDistance_[e];
  if (own.place != p.id || own.stored != p.stored || own.target != bar) {
    const auto [a, b] = graph().ends(bar);
    const std::size_t to[] = {a, b};
    const auto [c, d] = p.stored ? std::pair{p.id, p.id} : graph().ends(p.id);
    const std::size_t from[] = {c, d};
    unionSearch_.run(from, {}, to);
    const auto nearest = unionSearch_.nearest();
    own = OwnDistance{p.id, p.stored, bar, nearest ? unionSearch_.distance(*nearest) : TrussGraph::unreachable};
  }
  return own.hops;
}

// Union-graph hops from every node to the nearer end of a bar, computed once per bar.
const std::vector<int>& GreedySteps::targetDistances(std::size_t bar) {
  std::vector<int>& d = targetDistances_[bar];
  if (d.empty()) {
    const auto [a, b] = graph().ends(bar);
    const std::size_t from[] = {a, b};
    d = graph().distances(from);
  }
  return d;
}

// A shortest path for e to the nearest of `to` through present bars; nullopt when none is within maxHops.
std::optional<std::vector<std::size_t>> GreedySteps::pathTo(std::size_t e, std::span<const std::size_t> to, int maxHops) {
  state_.searchFrom(e, search_, to, maxHops);
  if (!search_.nearest()) return std::nullopt;
  return search_.pathTo(*search_.nearest());
}

// Dismantle from the top: stored elements first, then the highest source bars, then element order.
std::tuple<int, int, std::size_t> GreedySteps::fromPreference(std::size_t e) const {
  const OrderState::Place& p = state_.location(e);
  const int fromZ = p.stored ? graph().node(p.id).z : std::max(graph().bar(p.id).a.z, graph().bar(p.id).b.z);
  return {p.stored ? 0 : 1, -fromZ, e};
}

// Build from the bottom: lower target bars first, then the dismantling preference.
std::tuple<int, std::tuple<int, int, std::size_t>> GreedySteps::preference(std::size_t e, std::size_t toBar) const {
  const Bar& t = graph().bar(toBar);
  return {std::min(t.a.z, t.b.z), fromPreference(e)};
}

// Moves an element to its own target when both ends allow it and its path through present bars
// is as short as the matching's distance (no excess over the optimum).
bool GreedySteps::moveDirect(const std::vector<char>& bridge) {
  std::vector<std::size_t> ready;
  for (std::size_t e = 0; e < state_.elementCount(); ++e) {
    if (state_.done(e)) continue;
    if (!state_.canLeave(e, bridge) || !state_.canAttach(e, state_.target(e))) continue;
    ready.push_back(e);
  }
  for (std::size_t e : firstBy(ready, kDirectWidth[narrow()], [&](std::size_t e) { return preference(e, state_.target(e)); })) {
    const std::size_t t = state_.target(e);
    // A path through present bars is never shorter than the union-graph distance, so one within
    // that many hops has no excess.
    const int least = unionDistance(e, t);
    if (least == TrussGraph::unreachable) continue;
    const auto path = pathTo(e, state_.liveEnds(t, state_.leavingBar(e)), least);
    if (path) {
      state_.attach(e, t, *path);
      return true;
    }
  }
  return false;
}

// Elements that may change their destination: not at a target bar.
std::vector<std::size_t> GreedySteps::movable(const std::vector<char>& bridge) const {
  std::vector<std::size_t> result;
  for (std::size_t e = 0; e < state_.elementCount(); ++e) {
    if (!state_.atTarget(e) && state_.canLeave(e, bridge)) result.push_back(e);
  }
  return result;
}

// The paper's exchange, generalised: some detachable element e goes to a reachable open target u
// of its type — its own (with a detour) or another's, whose owner then takes e's old target (or
// becomes a leftover; or the old target stays unbuilt). Chosen by the least rise of
// (hops travelled now + union-graph distances still to travel) over the current assignment.
bool GreedySteps::exchange(const std::vector<char>& bridge) {
  const std::vector<std::size_t> open = state_.openTargets();
  const std::vector<std::size_t> elements =
      firstBy(movable(bridge), kExchangeWidth[narrow()], [&](std::size_t e) { return fromPreference(e); });
  std::optional<std::tuple<long, std::tuple<int, std::tuple<int, int, std::size_t>>, std::size_t, std::size_t>> best;
  for (std::size_t e : elements) {
    const std::size_t leaving = state_.leavingBar(e);
    state_.searchFrom(e, search_);
    for (std::size_t u : open) {
      if (typeOf(graph().bar(u)) != state_.typeOfElement(e)) continue;
      int hops = std::numeric_limits<int>::max();
      const auto [a, b] = graph().ends(u);
      for (std::size_t n : {a, b}) {
        const int d = search_.distance(n);
        if (d != TrussGraph::unreachable && state_.degreeWithout(n, leaving) > 0) hops = std::min(hops, d);
      }
      if (hops == std::numeric_limits<int>::max()) continue;
      const std::size_t other = state_.owner(u);
      const std::size_t own = state_.target(e);
      long rise = hops;
      if (own != OrderState::none) rise -= unionDistance(e, own);
      if (other != OrderState::none && other != e) {
        rise -= unionDistance(other, u);
        if (own != OrderState::none) rise += unionDistance(other, own);
      }
      const auto candidate = std::make_tuple(rise, preference(e, u), e, u);
      if ((!best || candidate < *best) && state_.canAttach(e, u)) best = candidate;
    }
  }
  if (!best) return false;
  const std::size_t e = std::get<2>(*best);
  const std::size_t u = std::get<3>(*best);
  const std::size_t other = state_.owner(u);
  if (other != e) {
    planningLog().debug("exchange: element {} takes {} from {}", e, toString(graph().bar(u)),
                        other == OrderState::none ? std::string("nobody") : std::to_string(other));
    state_.exchangeTargets(e, u);
    ++exchanges_;
  }
  state_.attach(e, u, *pathTo(e, state_.liveEnds(u, state_.leavingBar(e))));
  return true;
}

// Stores a detachable element at a node of the structure so that others become detachable: the
// paper's queue. Prefers an element whose removal unblocks a move, and nodes that stay touched;
// the next candidate when no node takes this one.
bool GreedySteps::buffer(const std::vector<char>& bridge) {
  std::vector<std::size_t> candidates;
  for (std::size_t e = 0; e < state_.elementCount(); ++e) {
    const OrderState::Place& p = state_.location(e);
    if (!p.stored && !state_.atTarget(e) && !state_.detachBlocker(p.id, bridge)) candidates.push_back(e);
  }
  if (candidates.empty()) return false;
  candidates = firstBy(candidates, candidates.size(),
                       [&](std::size_t e) { return std::make_tuple(state_.target(e) == OrderState::none, fromPreference(e)); });
  const auto unblocking = std::find_if(candidates.begin(), candidates.end(), [&](std::size_t e) { return unblocks(e); });
  if (unblocking != candidates.end()) std::rotate(candidates.begin(), unblocking, unblocking + 1);
  for (std::size_t chosen : candidates) {
    state_.searchFrom(chosen, search_);
    std::optional<std::tuple<int, int, int, std::size_t>> bestNode;
    for (std::size_t n = 0; n < graph().nodeCount(); ++n) {
      const int hops = search_.distance(n);
      if (hops == TrussGraph::unreachable || state_.degreeWithout(n, state_.location(chosen).id) == 0) continue;
      const int toGoal = state_.target(chosen) == OrderState::none ? 0 : targetDistances(state_.target(chosen))[n];
      const auto key = std::make_tuple(state_.permanent(n) ? 0 : 1, toGoal, hops, n);
      if ((!bestNode || key < *bestNode) && state_.canStore(chosen, n)) bestNode = key;
    }
    if (!bestNode) continue;
    const std::size_t node = std::get<3>(*bestNode);
    planningLog().debug("buffer: element {} stored at {}", chosen, toString(graph().node(node)));
    state_.store(chosen, node, search_.pathTo(node));
    return true;
  }
  return false;
}

// Whether detaching e would let some element of a needed type reach a reachable open target.
bool GreedySteps::unblocks(std::size_t e) {
  return state_.whileAway(state_.location(e).id, [&] {
    const std::vector<char> bridge = state_.bridges();
    const std::vector<std::size_t> open = state_.openTargets();
    for (std::size_t other = 0; other < state_.elementCount(); ++other) {
      if (other == e || state_.atTarget(other) || state_.location(other).stored || !state_.canLeave(other, bridge)) continue;
      for (std::size_t u : open) {
        if (typeOf(graph().bar(u)) == state_.typeOfElement(other) && state_.attachable(u, state_.leavingBar(other))) {
          return true;
        }
      }
    }
    return false;
  });
}

}  // namespace trussmorph::planning
