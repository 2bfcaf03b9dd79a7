#include "planning/move_orders.hpp"

#include <array>
#include <variant>

namespace trussmorph::planning {

// A new order: its own file defining its factory, the declaration here and a line in the table.
std::unique_ptr<MoveOrder> makeDefaultOrder();  // default_order.cpp
std::unique_ptr<MoveOrder> makePaperOrder();    // paper_order.cpp
std::unique_ptr<MoveOrder> makeGreedyOrder();   // greedy_order.cpp

namespace {

constexpr std::array kMoveOrders{
    MoveOrderEntry{"default",
                   "the paper's steps while they move something and a greedy step where they are stuck, or (on "
                   "small pairs) that plan with its stores re-timed, a store-free search or the greedy order alone: "
                   "within the first plan's hops plus queued moves, the one with the fewest stores, then the cheapest",
                   makeDefaultOrder},
    MoveOrderEntry{"paper",
                   "Algorithm 2 as written: advance an element on no other path, else exchange and splice "
                   "paths with a same-type element, else advance the deepest predecessor or queue it",
                   makePaperOrder},
    MoveOrderEntry{"greedy",
                   "trussmorph's order before #11: a direct move without excess, else the cheapest target "
                   "exchange, else a temporary store",
                   makeGreedyOrder},
};

}  // namespace

long queuedMoves(const OrderOutcome& o) {
  long total = 0;
  for (const Move& m : o.moves) total += std::holds_alternative<Node>(m.from) ? 1 : 0;
  return total;
}

long hopsPlusQueued(const OrderOutcome& o) {
  long total = queuedMoves(o);
  for (const Move& m : o.moves) total += static_cast<long>(m.hops());
  return total;
}

std::span<const MoveOrderEntry> moveOrders() { return kMoveOrders; }

const MoveOrderEntry& defaultMoveOrder() { return kMoveOrders.front(); }

const MoveOrderEntry* findMoveOrder(std::string_view name) { return core::findEntry(moveOrders(), name); }

}  // namespace trussmorph::planning
