#include "planning/store_retiming.hpp"

#include <algorithm>
#include <variant>
#include <vector>

#include "planning/order_state.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

namespace {

// How far (in steps) and how often the final pass shifts steps.
constexpr std::size_t kShift = 6;
constexpr std::size_t kPasses = 2;

// One move of a plan without its path: which element goes where.
struct Step {
  std::size_t element = 0;
  Location to;
};

// The steps carried out through a fresh OrderState, each along a shortest path over the present
// bars, an arrival at a target bar taking that target (exchanging with its owner); nullopt when
// a step cannot be made as it stands.
std::optional<OrderOutcome> replay(const Structure& source, const Matching& matching,
                                   const std::optional<mechanics::MechanicsChoice>& structural,
                                   const std::vector<Step>& steps) {
  OrderState state(source, matching, structural);
  TrussSearch search(state.graph());
  OrderOutcome out;
  for (const Step& s : steps) {
    const std::size_t e = s.element;
    if (!state.location(e).stored && state.detachBlocker(state.location(e).id)) return std::nullopt;
    if (const Bar* bar = std::get_if<Bar>(&s.to)) {
      const std::optional<std::size_t> id = state.live().findBar(*bar);
      if (!id || state.occupant(*id) != OrderState::none) return std::nullopt;
      if (state.target(e) != *id) {
        state.exchangeTargets(e, *id);
        ++out.exchanges;
      }
      if (!state.canAttach(e, *id)) return std::nullopt;
      state.searchFrom(e, search, state.liveEnds(*id, state.leavingBar(e)));
      if (!search.nearest()) return std::nullopt;
      state.attach(e, *id, search.pathTo(*search.nearest()));
    } else {
      const std::optional<std::size_t> node = state.graph().nodeId(std::get<Node>(s.to));
      if (!node || !state.canStore(e, *node)) return std::nullopt;
      const std::size_t to[] = {*node};
      state.searchFrom(e, search, to);
      if (!search.nearest()) return std::nullopt;
      state.store(e, *node, search.pathTo(*node));
    }
  }
  if (!state.finished()) return std::nullopt;
  out.moves = state.takeMoves();
  return out;
}

}  // namespace

OrderOutcome retimeStores(const Structure& source, const Matching& matching,
                          const std::optional<mechanics::MechanicsChoice>& structural, const OrderOutcome& plan) {
  std::vector<Step> steps;
  for (const Move& m : plan.moves) steps.push_back({m.element, m.to});
  OrderOutcome best = plan;
  const long bound = hopsPlusQueued(plan);
  // A store is a step to a node that a later step j of the same element leaves. Without it, the
  // element stays on its bar and its step j goes straight from there: at j, or earlier (right
  // after any step since the store), whichever replays with the fewest hops plus queued moves
  // (then the earliest).
  for (std::size_t i = 0; i < steps.size();) {
    std::size_t j = i + 1;
    while (j < steps.size() && steps[j].element != steps[i].element) ++j;
    if (!std::holds_alternative<Node>(steps[i].to) || j == steps.size()) {
      ++i;
      continue;
    }
    std::optional<std::pair<OrderOutcome, std::vector<Step>>> chosen;
    for (std::size_t k = i; k < j; ++k) {
      std::vector<Step> fewer = steps;
      const Step last = fewer[j];
      fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(j));
      fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(i));
      fewer.insert(fewer.begin() + static_cast<std::ptrdiff_t>(k), last);
      std::optional<OrderOutcome> out = replay(source, matching, structural, fewer);
      if (!out || hopsPlusQueued(*out) > bound) continue;
      if (!chosen || hopsPlusQueued(*out) < hopsPlusQueued(chosen->first)) chosen.emplace(std::move(*out), std::move(fewer));
    }
    if (!chosen) {
      ++i;
      continue;
    }
    best = std::move(chosen->first);
    steps = std::move(chosen->second);
  }
  // Then each step in turn is tried up to kShift places earlier or later, kept where the plan
  // replays with fewer hops plus queued moves than before; kPasses passes at most, none under a
  // structural rule (each replay's questions end with analyses: seconds on a built-in pair).
  for (std::size_t pass = 0; pass < (structural ? 0 : kPasses); ++pass) {
    bool improved = false;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const std::size_t first = i > kShift ? i - kShift : 0;
      const std::size_t last = std::min(steps.size() - 1, i + kShift);
      for (std::size_t k = first; k <= last; ++k) {
        if (k == i) continue;
        std::vector<Step> shifted = steps;
        const Step moved = shifted[i];
        shifted.erase(shifted.begin() + static_cast<std::ptrdiff_t>(i));
        shifted.insert(shifted.begin() + static_cast<std::ptrdiff_t>(k), moved);
        std::optional<OrderOutcome> out = replay(source, matching, structural, shifted);
        if (!out || hopsPlusQueued(*out) >= hopsPlusQueued(best) || queuedMoves(*out) > queuedMoves(best)) continue;
        best = std::move(*out);
        steps = std::move(shifted);
        improved = true;
        break;
      }
    }
    if (!improved) break;
  }
  return best;
}

}  // namespace trussmorph::planning
