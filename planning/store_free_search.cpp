#include "planning/store_free_search.hpp"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>

#include "planning/assignment.hpp"
#include "planning/live_structure.hpp"
#include "planning/log.hpp"
#include "planning/order_state.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

namespace {

constexpr std::size_t kNone = OrderState::none;
// The union-graph distance of an element to a target it can never reach (another type, or no
// path at all): more than any plan travels, so the bound of a state that needs it is hopeless.
constexpr long kFar = 1'000'000'000;

// Bits 0..P-1: the pending elements that have moved; bits P..P+Q-1: the open targets built.
using Key = std::vector<std::uint64_t>;

struct KeyHash {
  std::size_t operator()(const Key& k) const {
    std::size_t h = 0;
    for (std::uint64_t w : k) h = h * 1'000'003u ^ std::hash<std::uint64_t>{}(w);
    return h;
  }
};

bool bit(const Key& k, std::size_t i) { return ((k[i / 64] >> (i % 64)) & 1u) != 0; }
void setBit(Key& k, std::size_t i) { k[i / 64] |= std::uint64_t{1} << (i % 64); }

// A state of the beam, reached with `hops` by the move (element, target) from `parent` (indices
// into the search's arena, the pending list and the open list), with the optimal assignment of
// the elements left to the targets left: `bound` and its potentials.
struct State {
  Key key;
  long hops = 0;
  long bound = 0;
  long penalty = 0;  // the urgency of the elements left (Search::urgency_)
  std::vector<long> elementPotential;  // per pending element (moved ones unused)
  std::vector<long> targetPotential;   // per open target (built ones unused)
  std::size_t parent = kNone;
  std::size_t element = kNone;
  std::size_t target = kNone;
};

// A move out of an expanded state, before it is asked whether it stands: `least` is a lower
// bound on the hops of any plan through it (hops so far, plus the parent's bound less what the
// potentials say this pair can save).
struct Child {
  long rank = 0;        // least plus the urgency of the elements left after it
  long least = 0;
  int targetLow = 0;    // the lower end of the target: build from the bottom
  int sourceHigh = 0;   // minus the higher end of the element's bar: dismantle from the top
  long hops = 0;
  std::size_t parent = 0;
  std::size_t element = 0;
  std::size_t target = 0;
  auto order() const { return std::tie(rank, least, targetLow, sourceHigh, hops, parent, element, target); }
};

class Search {
 public:
  Search(const OrderState& state, const std::optional<mechanics::MechanicsChoice>& structural)
      : state_(state), bars_(barsOf(state.graph())), live_(bars_), search_(state.graph()) {
    for (std::size_t bar = 0; bar < bars_.size(); ++bar) {
      if (state.live().present(bar)) live_.add(bar);
    }
    if (structural) {
      rule_ = std::make_unique<StructuralRule>(bars_, *structural);
      live_.setStructuralRule(rule_.get());
    }
    for (std::size_t e = 0; e < state.elementCount(); ++e) {
      if (!state.atTarget(e) && !state.location(e).stored) pending_.push_back(e);
    }
    open_ = state.openTargets();
    for (BarType type : {BarType::side, BarType::diagonal, BarType::body}) {
      const auto elements = std::count_if(pending_.begin(), pending_.end(), [&](std::size_t e) { return state.typeOfElement(e) == type; });
      const auto targets = std::count_if(open_.begin(), open_.end(), [&](std::size_t t) { return typeOf(state.graph().bar(t)) == type; });
      moveCount_ += static_cast<std::size_t>(std::min(elements, targets));
    }
    const TrussGraph& g = state.graph();
    distance_.assign(pending_.size() * open_.size(), kFar);
    for (std::size_t q = 0; q < open_.size(); ++q) {
      const auto [a, b] = g.ends(open_[q]);
      const std::size_t ends[] = {a, b};
      const std::vector<int> d = g.distances(ends);
      for (std::size_t p = 0; p < pending_.size(); ++p) {
        if (typeOf(g.bar(open_[q])) != state.typeOfElement(pending_[p])) continue;
        const auto [c, e] = g.ends(barOf(p));
        for (std::size_t n : {c, e}) {
          if (d[n] != TrussGraph::unreachable) distance_[p * open_.size() + q] = std::min<long>(distance_[p * open_.size() + q], d[n]);
        }
      }
    }
  }

  StoreFreeResult run(const StoreFreeLimits& limits) {
    StoreFreeResult result;
    State root;
    root.key.assign((pending_.size() + open_.size() + 63) / 64, 0);
    bound(root);
    result.lowerBound = root.bound;
    best_ = limits.atMost + 1;
    bool exhaustive = false;
    urgency_.assign(pending_.size(), 0);
    for (std::size_t width : limits.widths) {
      Beam beam;
      for (std::size_t attempt = 0; attempt <= limits.restarts; ++attempt) {
        beam = runBeam(root, std::max<std::size_t>(width, 1), limits.budget);
        if (!beam.died || beam.aborted || !beam.dropped) break;
      }
      if (beam.aborted) break;
      if (!beam.dropped) {
        exhaustive = true;
        break;
      }
      if (best_ == root.bound) break;
    }
    result.expansions = expansions_;
    planningLog().debug("store-free search: {} pending, {} open, bound {}, best {}, {} expansions{}", pending_.size(),
                        open_.size(), root.bound, bestMoves_.empty() ? -1 : best_, expansions_,
                        exhaustive ? ", exhaustive" : "");
    if (bestMoves_.empty() && moveCount_ > 0) {
      const std::string within =
          limits.atMost < std::numeric_limits<long>::max() - 1 ? " of at most " + std::to_string(limits.atMost) + " hops" : "";
      result.outcome = refusal("no store-free order" + within + " found (" + std::to_string(expansions_) + " expansions)");
      return result;
    }
    result.proven = exhaustive || best_ == root.bound || moveCount_ == 0;
    result.outcome.ok = true;
    return result;
  }

  // The moves found, as (element, target bar), in order.
  std::vector<std::pair<std::size_t, std::size_t>> moves() const {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (const auto& [p, q] : bestMoves_) out.emplace_back(pending_[p], open_[q]);
    return out;
  }

 private:
  struct Beam {
    bool dropped = false;  // a state that might have led to a cheaper plan was left out
    bool aborted = false;  // the budget ran out
    bool died = false;     // every state of a layer was a dead end
  };

  static std::vector<Bar> barsOf(const TrussGraph& g) {
    std::vector<Bar> bars;
    for (std::size_t i = 0; i < g.barCount(); ++i) bars.push_back(g.bar(i));
    return bars;
  }

  std::size_t barOf(std::size_t p) const { return state_.location(pending_[p]).id; }
  std::size_t targetBit(std::size_t q) const { return pending_.size() + q; }

  static OrderOutcome refusal(std::string why) {
    OrderOutcome o;
    o.ok = false;
    o.reason = "store-free search: " + std::move(why);
    return o;
  }

  // The optimal assignment of the elements left to the targets left, type by type (as many pairs
  // as the smaller side has).
  void bound(State& s) const {
    s.bound = 0;
    s.elementPotential.assign(pending_.size(), 0);
    s.targetPotential.assign(open_.size(), 0);
    for (BarType type : {BarType::side, BarType::diagonal, BarType::body}) {
      std::vector<std::size_t> rows, cols;
      for (std::size_t p = 0; p < pending_.size(); ++p) {
        if (!bit(s.key, p) && state_.typeOfElement(pending_[p]) == type) rows.push_back(p);
      }
      for (std::size_t q = 0; q < open_.size(); ++q) {
        if (!bit(s.key, targetBit(q)) && typeOf(state_.graph().bar(open_[q])) == type) cols.push_back(q);
      }
      if (rows.empty() || cols.empty()) continue;
      std::vector<long> costs;
      costs.reserve(rows.size() * cols.size());
      for (std::size_t p : rows) {
        for (std::size_t q : cols) costs.push_back(distance_[p * open_.size() + q]);
      }
      const Assignment a = solveAssignment(costs, rows.size(), cols.size());
      s.bound += a.cost;
      for (std::size_t i = 0; i < rows.size(); ++i) s.elementPotential[rows[i]] = a.rowPotential[i];
      for (std::size_t j = 0; j < cols.size(); ++j) s.targetPotential[cols[j]] = a.colPotential[j];
    }
  }

  // The live structure as in state `key`.
  void show(const Key& key) {
    for (std::size_t p = 0; p < pending_.size(); ++p) {
      if (bit(key, p)) live_.remove(barOf(p)); else live_.add(barOf(p));
    }
    for (std::size_t q = 0; q < open_.size(); ++q) {
      if (bit(key, targetBit(q))) live_.add(open_[q]); else live_.remove(open_[q]);
    }
  }

  // Every move out of arena_[index] whose element may leave its bar and whose target touches
  // the structure once it has; false when the budget ran out first.
  bool expand(std::size_t index, std::size_t budget, std::vector<Child>& children) {
    const State& s = arena_[index];
    show(s.key);
    const TrussGraph& g = state_.graph();
    for (std::size_t p = 0; p < pending_.size(); ++p) {
      if (bit(s.key, p)) continue;
      const std::size_t bar = barOf(p);
      if (live_.withoutBar(bar)) continue;
      if (++expansions_ > budget) return false;
      std::vector<std::size_t> starts;
      const auto [a, b] = g.ends(bar);
      for (std::size_t n : {a, b}) {
        if (live_.degreeWithout(n, bar) > 0) starts.push_back(n);
      }
      live_.remove(bar);
      search_.run(starts, live_.presentMask());
      for (std::size_t q = 0; q < open_.size(); ++q) {
        if (bit(s.key, targetBit(q)) || distance_[p * open_.size() + q] >= kFar) continue;
        const auto [c, d] = g.ends(open_[q]);
        int hops = std::numeric_limits<int>::max();
        for (std::size_t n : {c, d}) {
          if (live_.degree(n) > 0 && search_.distance(n) != TrussGraph::unreachable) hops = std::min(hops, search_.distance(n));
        }
        if (hops == std::numeric_limits<int>::max()) continue;
        const long least = s.hops + hops + s.bound - s.elementPotential[p] - s.targetPotential[q];
        const Bar& from = g.bar(bar);
        const Bar& to = g.bar(open_[q]);
        children.push_back({least + s.penalty - urgency_[p], least, std::min(to.a.z, to.b.z), -std::max(from.a.z, from.b.z),
                            s.hops + hops, index, p, q});
      }
      live_.add(bar);
    }
    return true;
  }

  // Whether the child's arrival stands (its element may leave: asked in expand).
  bool stands(const Child& c) {
    show(arena_[c.parent].key);
    LiveStructure::Leaving leaving;
    leaving.bar = barOf(c.element);
    leaving.type = state_.typeOfElement(pending_[c.element]);
    return !live_.withBar(open_[c.target], leaving);
  }

  // One beam of `width` from the root; keeps the cheapest complete plan in best_/bestMoves_.
  Beam runBeam(const State& root, std::size_t width, std::size_t budget) {
    Beam beam;
    arena_.assign(1, root);
    arena_[0].penalty = 0;
    for (long u : urgency_) arena_[0].penalty += u;
    std::vector<std::size_t> layer{0};
    for (std::size_t depth = 0; depth < moveCount_ && !layer.empty(); ++depth) {
      std::vector<Child> children;
      for (std::size_t index : layer) {
        if (!expand(index, budget, children)) {
          beam.aborted = true;
          return beam;
        }
      }
      std::sort(children.begin(), children.end(), [](const Child& x, const Child& y) { return x.order() < y.order(); });
      // Each state once, reached with its fewest hops; at most 2 * width states are bounded, the
      // width cheapest (hops + bound) kept.
      std::vector<State> next;
      std::unordered_map<Key, std::size_t, KeyHash> seen;
      for (const Child& c : children) {
        if (c.least >= best_) continue;
        Key key = arena_[c.parent].key;
        setBit(key, c.element);
        setBit(key, targetBit(c.target));
        const auto it = seen.find(key);
        if (it != seen.end() && next[it->second].hops <= c.hops) continue;
        if (it == seen.end() && next.size() >= 2 * width) {
          beam.dropped = true;
          continue;
        }
        if (!stands(c)) continue;
        State* s = nullptr;
        if (it != seen.end()) {
          s = &next[it->second];
        } else {
          State fresh;
          fresh.key = std::move(key);
          bound(fresh);
          seen.emplace(fresh.key, next.size());
          next.push_back(std::move(fresh));
          s = &next.back();
        }
        s->hops = c.hops;
        s->penalty = arena_[c.parent].penalty - urgency_[c.element];
        s->parent = c.parent;
        s->element = c.element;
        s->target = c.target;
      }
      std::vector<std::size_t> order(next.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::erase_if(order, [&](std::size_t i) { return next[i].hops + next[i].bound >= best_; });
      std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
        return next[x].hops + next[x].bound + next[x].penalty < next[y].hops + next[y].bound + next[y].penalty;
      });
      if (order.size() > width) {
        beam.dropped = true;
        order.resize(width);
      }
      if (next.empty()) {
        // A dead end: every element left is stuck. They become more urgent for the next beam.
        beam.died = true;
        for (std::size_t index : layer) {
          for (std::size_t p = 0; p < pending_.size(); ++p) urgency_[p] += bit(arena_[index].key, p) ? 0 : 1;
        }
      }
      layer.clear();
      for (std::size_t i : order) {
        layer.push_back(arena_.size());
        arena_.push_back(std::move(next[i]));
      }
    }
    if (moveCount_ == 0) return beam;
    for (std::size_t index : layer) {
      if (arena_[index].hops >= best_) continue;
      best_ = arena_[index].hops;
      bestMoves_.clear();
      for (std::size_t i = index; arena_[i].parent != kNone; i = arena_[i].parent) {
        bestMoves_.emplace_back(arena_[i].element, arena_[i].target);
      }
      std::reverse(bestMoves_.begin(), bestMoves_.end());
    }
    return beam;
  }

  const OrderState& state_;
  std::vector<Bar> bars_;
  LiveStructure live_;  // the state being looked at, over the state's bars
  std::unique_ptr<StructuralRule> rule_;
  TrussSearch search_;
  std::vector<std::size_t> pending_;  // elements that may move: on a bar that is not a target
  std::vector<std::size_t> open_;     // target bars without an element
  std::size_t moveCount_ = 0;         // moves of a plan: per type, the fewer of elements and targets
  std::vector<long> distance_;        // union-graph hops, pending x open, kFar across types
  std::vector<State> arena_;
  std::vector<long> urgency_;  // per pending element: how often it was left stuck in a dead end
  std::size_t expansions_ = 0;
  long best_ = std::numeric_limits<long>::max();
  std::vector<std::pair<std::size_t, std::size_t>> bestMoves_;  // (pending, open) indices
};

}  // namespace

StoreFreeResult searchStoreFree(const Structure& source, const Matching& matching,
                                const std::optional<mechanics::MechanicsChoice>& structural,
                                const StoreFreeLimits& limits) {
  OrderState state(source, matching, structural);
  Search search(state, structural);
  StoreFreeResult result = search.run(limits);
  if (!result.outcome.ok) return result;
  // The plan through the order's state: every element already on a target bar takes it, then
  // each move exchanges targets where needed and goes along a shortest path over present bars.
  std::size_t exchanges = 0;
  for (std::size_t e = 0; e < state.elementCount(); ++e) {
    if (state.atTarget(e) && state.target(e) != state.location(e).id) {
      state.exchangeTargets(e, state.location(e).id);
      ++exchanges;
    }
  }
  TrussSearch paths(state.graph());
  for (const auto& [e, t] : search.moves()) {
    if (const auto why = state.detachBlocker(state.location(e).id)) {
      throw std::logic_error("store-free search: element " + std::to_string(e) + " cannot leave: " + *why);
    }
    if (state.target(e) != t) {
      state.exchangeTargets(e, t);
      ++exchanges;
    }
    state.searchFrom(e, paths, state.liveEnds(t, state.leavingBar(e)));
    if (!paths.nearest()) throw std::logic_error("store-free search: element " + std::to_string(e) + " has no path");
    state.attach(e, t, paths.pathTo(*paths.nearest()));
  }
  if (!state.finished()) throw std::logic_error("store-free search: elements left to move after the plan");
  result.outcome.moves = state.takeMoves();
  result.outcome.exchanges = exchanges;
  return result;
}

}  // namespace trussmorph::planning
