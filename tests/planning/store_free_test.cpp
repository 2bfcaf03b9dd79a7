#include <catch2/catch.hpp>

#include <algorithm>
#include <deque>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/move_orders.hpp"
#include "planning/order_state.hpp"
#include "planning/planner.hpp"
#include "planning/store_free_search.hpp"
#include "planning/store_retiming.hpp"
#include "random_structures.hpp"

using namespace trussmorph::planning;

namespace {

constexpr long kNoPlan = std::numeric_limits<long>::max();

// The store-free single-move plans of a matching, searched exhaustively with nothing from the
// order's code: the elements on a bar that is not a target may each move once, straight to a
// target bar of their type without an element, along a shortest path over the bars present
// once they have left; the structure must stay non-empty, connected and grounded (analyse) after
// each detach and the target must touch it; per type, as many move as the fewer of elements and
// targets. The least total of hops, kNoPlan when there is no such plan.
class Exhaustive {
 public:
  Exhaustive(const Structure& source, const Matching& matching) {
    const std::set<Bar> targets(matching.placed.bars.begin(), matching.placed.bars.end());
    const std::set<Bar> sources(source.bars.begin(), source.bars.end());
    for (const Bar& b : source.bars) (targets.count(b) ? fixed_ : movers_).push_back(b);
    for (const Bar& t : matching.placed.bars) {
      if (!sources.count(t)) open_.push_back(t);
    }
    std::map<BarType, std::pair<std::size_t, std::size_t>> counts;
    for (const Bar& b : movers_) ++counts[typeOf(b)].first;
    for (const Bar& t : open_) ++counts[typeOf(t)].second;
    for (const auto& [type, c] : counts) moves_ += std::min(c.first, c.second);
  }

  long cheapest() { return finish(0, 0, 0); }

 private:
  long finish(unsigned moved, unsigned built, std::size_t done) {
    if (done == moves_) return 0;
    const auto key = std::pair{moved, built};
    if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
    long best = kNoPlan;
    for (std::size_t e = 0; e < movers_.size(); ++e) {
      if (moved >> e & 1u) continue;
      std::vector<Bar> rest = fixed_;
      for (std::size_t i = 0; i < movers_.size(); ++i) {
        if (i != e && !(moved >> i & 1u)) rest.push_back(movers_[i]);
      }
      for (std::size_t t = 0; t < open_.size(); ++t) {
        if (built >> t & 1u) rest.push_back(open_[t]);
      }
      if (!analyse(rest).connectedAndGrounded()) continue;
      for (std::size_t t = 0; t < open_.size(); ++t) {
        if ((built >> t & 1u) || typeOf(open_[t]) != typeOf(movers_[e])) continue;
        const long hops = distance(rest, movers_[e], open_[t]);
        if (hops == kNoPlan) continue;
        const long after = finish(moved | 1u << e, built | 1u << t, done + 1);
        if (after != kNoPlan) best = std::min(best, hops + after);
      }
    }
    memo_[key] = best;
    return best;
  }

  // Hops over `bars` from an end of `from` that a bar of them touches to such an end of `to`.
  static long distance(const std::vector<Bar>& bars, const Bar& from, const Bar& to) {
    const auto touched = [&](const Node& n) {
      return std::any_of(bars.begin(), bars.end(), [&](const Bar& b) { return b.a == n || b.b == n; });
    };
    std::map<Node, long> hops;
    std::deque<Node> queue;
    for (const Node& n : {from.a, from.b}) {
      if (touched(n) && hops.emplace(n, 0).second) queue.push_back(n);
    }
    while (!queue.empty()) {
      const Node n = queue.front();
      queue.pop_front();
      for (const Bar& b : bars) {
        const Node* other = b.a == n ? &b.b : b.b == n ? &b.a : nullptr;
        if (other && hops.emplace(*other, hops[n] + 1).second) queue.push_back(*other);
      }
    }
    long best = kNoPlan;
    for (const Node& n : {to.a, to.b}) {
      if (touched(n) && hops.count(n)) best = std::min(best, hops[n]);
    }
    return best;
  }

  std::vector<Bar> fixed_;   // source bars that are target bars: never move
  std::vector<Bar> movers_;
  std::vector<Bar> open_;
  std::size_t moves_ = 0;
  std::map<std::pair<unsigned, unsigned>, long> memo_;
};

long hops(const OrderOutcome& o) {
  long total = 0;
  for (const Move& m : o.moves) total += static_cast<long>(m.hops());
  return total;
}

// The outcome's moves replayed by the plan verifier: it must stand, store nothing and travel
// what the moves say.
void requireStoreFreePlan(const Structure& source, const Matching& matching, const OrderOutcome& o) {
  Plan p;
  p.source = source;
  p.target = matching.placed;
  p.moves = o.moves;
  p.summary.matchingCost = matching.cost;
  const PlanCheck replay = replayPlan(p);
  INFO(replay.violation);
  REQUIRE(replay.ok);
  CHECK(replay.observed.queued == 0);
  CHECK(replay.observed.parked == 0);
  CHECK(replay.observed.cost == hops(o));
  for (const Move& m : o.moves) {
    CHECK(std::holds_alternative<Bar>(m.from));
    CHECK(std::holds_alternative<Bar>(m.to));
  }
}

// The matcher's optimum (a lower bound on the hops of any plan, as checkPlan holds a plan to),
// and the matching an order carries out (leftovers re-chosen to rest on the target).
struct Matched {
  Matching optimal;
  Matching stable;
};

Matched stableMatching(const Structure& source, const Structure& target) {
  const std::optional<Matching> m = match(source, target, defaultMatcher());
  REQUIRE(m);
  return {*m, withStableLeftovers(source, *m)};
}

}  // namespace

TEST_CASE("the store-free search finds the least hops of an independent exhaustive search on tiny random pairs") {
  std::mt19937_64 rng(2024);
  int compared = 0;
  int planned = 0;
  int narrowProven = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Structure source = testing::randomBarStructure(rng, 3 + static_cast<int>(rng() % 5), 2);
    const Structure target = testing::randomBarStructure(rng, 3 + static_cast<int>(rng() % 5), 2);
    const std::optional<Matching> raw = match(source, target, defaultMatcher());
    if (!raw) continue;
    const Matching matching = withStableLeftovers(source, *raw);
    INFO("trial " << trial);
    Exhaustive exhaustive(source, matching);
    const long expected = exhaustive.cheapest();
    // Wide enough that no state is ever dropped: the beam is then an exact search.
    const StoreFreeResult wide = searchStoreFree(source, matching, std::nullopt, {.widths = {1u << 20}, .restarts = 0});
    ++compared;
    if (expected == kNoPlan) {
      CHECK_FALSE(wide.outcome.ok);
      continue;
    }
    ++planned;
    INFO(wide.outcome.reason);
    REQUIRE(wide.outcome.ok);
    CHECK(wide.proven);
    CHECK(hops(wide.outcome) == expected);
    CHECK(wide.lowerBound <= expected);
    requireStoreFreePlan(source, matching, wide.outcome);
    // Told to look only within a number of hops: nothing below the optimum (where something
    // must move), the optimum at it.
    if (expected > 0) {
      const StoreFreeResult below =
          searchStoreFree(source, matching, std::nullopt, {.widths = {1u << 20}, .restarts = 0, .atMost = expected - 1});
      CHECK_FALSE(below.outcome.ok);
      CHECK_THAT(below.outcome.reason, Catch::Contains("of at most " + std::to_string(expected - 1) + " hops"));
    }
    const StoreFreeResult at =
        searchStoreFree(source, matching, std::nullopt, {.widths = {1u << 20}, .restarts = 0, .atMost = expected});
    REQUIRE(at.outcome.ok);
    CHECK(hops(at.outcome) == expected);
    // The default limits: never below the optimum, at it whenever they claim a proof.
    const StoreFreeResult narrow = searchStoreFree(source, matching, std::nullopt);
    if (!narrow.outcome.ok) continue;
    requireStoreFreePlan(source, matching, narrow.outcome);
    CHECK(hops(narrow.outcome) >= expected);
    if (narrow.proven) {
      CHECK(hops(narrow.outcome) == expected);
      ++narrowProven;
    }
  }
  CHECK(compared >= 120);
  CHECK(planned >= 60);
  CHECK(narrowProven >= 30);
}

TEST_CASE("on G1 -> G6 the store-free search's plan checks, stores nothing and travels at least the matching optimum and its own bound") {
  const Structure source = *builtinStructure("G1");
  const Structure target = *builtinStructure("G6");
  const auto [optimal, matching] = stableMatching(source, target);
  const StoreFreeResult r = searchStoreFree(source, matching, std::nullopt);
  INFO(r.outcome.reason);
  REQUIRE(r.outcome.ok);
  requireStoreFreePlan(source, matching, r.outcome);
  CHECK(hops(r.outcome) >= optimal.cost);
  CHECK(hops(r.outcome) >= r.lowerBound);
  CHECK(r.lowerBound >= optimal.cost);
  CHECK(r.expansions <= StoreFreeLimits{}.budget);
  // A budget of nothing finds nothing and says so.
  const StoreFreeResult none = searchStoreFree(source, matching, std::nullopt, {.budget = 0});
  CHECK_FALSE(none.outcome.ok);
  CHECK_THAT(none.outcome.reason, Catch::StartsWith("store-free search: no store-free order found"));
}

TEST_CASE("re-timing takes the paper order's temporary stores out of G2 -> G4 with no more hops plus queued moves") {
  const Structure source = *builtinStructure("G2");
  const Structure target = *builtinStructure("G4");
  const Matching matching = stableMatching(source, target).stable;
  const OrderOutcome paper = findMoveOrder("paper")->make()->order(source, matching, std::nullopt);
  REQUIRE(paper.ok);
  REQUIRE(queuedMoves(paper) > 0);
  const OrderOutcome retimed = retimeStores(source, matching, std::nullopt, paper);
  REQUIRE(retimed.ok);
  CHECK(queuedMoves(retimed) == 0);
  CHECK(hopsPlusQueued(retimed) <= hopsPlusQueued(paper));
  requireStoreFreePlan(source, matching, retimed);
}

TEST_CASE("the default order plans every built-in pair without a temporary store and never worse than the paper order") {
  const auto names = builtinNames();
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b) {
      INFO(names[a] << " -> " << names[b]);
      const Structure source = *builtinStructure(names[a]);
      const Structure target = *builtinStructure(names[b]);
      const PlanOutcome chosen = plan(source, target, PlanOptions{});
      REQUIRE(chosen.status == PlanStatus::ok);
      const PlanCheck check = checkPlan(chosen.plan);
      INFO(check.violation);
      REQUIRE(check.ok);
      CHECK(chosen.plan.summary.queued == 0);
      CHECK(chosen.plan.summary.cost >= chosen.plan.summary.matchingCost);
      const PlanOutcome paper = plan(source, target, PlanOptions{&defaultMatcher(), findMoveOrder("paper"), std::nullopt});
      if (paper.status != PlanStatus::ok) continue;
      CHECK(chosen.plan.summary.cost <= paper.plan.summary.cost + static_cast<long>(paper.plan.summary.queued));
    }
  }
}
