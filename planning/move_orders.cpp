#include "planning/move_orders.hpp"

#include <array>

namespace trussmorph::planning {

// A new order: its own file defining its factory, the declaration here and a line in the table.
std::unique_ptr<MoveOrder> makeDefaultOrder();  // default_order.cpp
std::unique_ptr<MoveOrder> makePaperOrder();    // paper_order.cpp
std::unique_ptr<MoveOrder> makeGreedyOrder();   // greedy_order.cpp

namespace {

constexpr std::array kMoveOrders{
    MoveOrderEntry{"default",
                   "the paper's steps while they move something and a greedy step where they are stuck, or (on "
                   "small pairs) the greedy order alone: whichever plan has the fewest hops plus queued moves",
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

std::span<const MoveOrderEntry> moveOrders() { return kMoveOrders; }

const MoveOrderEntry& defaultMoveOrder() { return kMoveOrders.front(); }

const MoveOrderEntry* findMoveOrder(std::string_view name) { return core::findEntry(moveOrders(), name); }

}  // namespace trussmorph::planning
