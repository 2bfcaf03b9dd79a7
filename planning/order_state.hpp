// The world a move order works on while it chooses moves: where every element is (a bar or stored
// at a node), which element owns which target bar, the present bars as a LiveStructure (the only
// judge of soundness, with plan --structural's rule attached) and the moves chosen so far. Shared
// by every order in move_orders.hpp: they ask every detach (detachBlocker), attach (canAttach) and
// store (canStore) here, and attach()/store() refuse a state the live structure rejects.
//   OrderState s(source, withStableLeftovers(source, matching), structural);
//   if (!s.detachBlocker(bar, s.bridges()) && s.canAttach(e, target)) s.attach(e, target, path);
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "planning/live_structure.hpp"
#include "planning/matcher.hpp"
#include "planning/plan.hpp"
#include "planning/structural_rule.hpp"
#include "planning/structure.hpp"
#include "planning/truss_graph.hpp"

namespace trussmorph::planning {

// The matching an order should carry out when leftovers stay in place: per type, as many
// leftovers as the matching has, chosen first among the elements touching a target node (the
// matching's own leftovers first, then those farthest from their targets), the rest re-assigned
// optimally (reassign). The matching itself when its leftovers already rest on the target.
Matching withStableLeftovers(const Structure& source, const Matching& matching);

class OrderState {
 public:
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  struct Place {
    std::size_t id = none;  // bar id, or node id when stored
    bool stored = false;
  };

  // Bars are the union of the source bars (ids 0..m-1, element i starts at bar i) and the placed
  // target bars not among them (ids m..); the source bars are present. With `structural`, the
  // live structure obeys the structural rule (every state stands) besides the topological ones.
  OrderState(const Structure& source, const Matching& matching,
             const std::optional<mechanics::MechanicsChoice>& structural = std::nullopt);
  OrderState(const OrderState&) = delete;
  OrderState& operator=(const OrderState&) = delete;

  const TrussGraph& graph() const { return graph_; }
  const LiveStructure& live() const { return live_; }
  std::size_t elementCount() const { return location_.size(); }
  BarType typeOfElement(std::size_t e) const { return typeOf(source_.bars[e]); }
  const Place& location(std::size_t e) const { return location_[e]; }
  std::size_t target(std::size_t e) const { return target_[e]; }    // none for leftovers
  std::size_t owner(std::size_t bar) const { return owner_[bar]; }   // none when unowned
  std::size_t occupant(std::size_t bar) const { return occupant_[bar]; }
  bool isTarget(std::size_t bar) const { return isTarget_[bar] != 0; }
  bool permanent(std::size_t node) const { return permanent_[node] != 0; }  // touched by a bar that never leaves
  bool atTarget(std::size_t e) const { return !location_[e].stored && isTarget_[location_[e].id]; }
  bool done(std::size_t e) const { return target_[e] == none || (!location_[e].stored && location_[e].id == target_[e]); }
  bool finished() const { return remaining_ == 0; }
  // Target bars with no element on them.
  std::vector<std::size_t> openTargets() const;
  // Gives element e target bar u; u's owner (if any) takes e's old target.
  void exchangeTargets(std::size_t e, std::size_t u);

  // The bridges of the present bars, for the questions below (valid until the next move).
  std::vector<char> bridges() const { return graph_.bridges(live_.presentMask()); }
  // Why a bar cannot be detached right now (LiveStructure's answer, worded), or nullopt: given
  // the bridges, or without them — the first question about a state by LiveStructure's own
  // search from the bar's ends, the rest with the state's bridges, computed once (a bridge costs
  // that search a whole component).
  std::optional<std::string> detachBlocker(std::size_t bar, const std::vector<char>& bridge) const;
  std::optional<std::string> detachBlocker(std::size_t bar) const;
  bool canLeave(std::size_t e, const std::vector<char>& bridge) const {
    return location_[e].stored || !detachBlocker(location_[e].id, bridge);
  }
  // The bar e leaves when it moves, none when it is stored.
  std::size_t leavingBar(std::size_t e) const { return location_[e].stored ? none : location_[e].id; }
  // Present bars at a node once `leaving` (a bar id, or none) is gone.
  std::size_t degreeWithout(std::size_t node, std::size_t leaving) const {
    return leaving == none ? live_.degree(node) : live_.degreeWithout(node, leaving);
  }
  // The ends of `bar` the structure touches once `leaving` is gone: where an attach may arrive.
  std::vector<std::size_t> liveEnds(std::size_t bar, std::size_t leaving) const;
  // Whether `bar` touches the structure once `leaving` is gone (topology only: for heuristics).
  bool attachable(std::size_t bar, std::size_t leaving) const { return !liveEnds(bar, leaving).empty(); }
  // The live structure's verdict on the state once e has left its place and arrived at `bar`
  // (absent) / been stored at `node`: barOff, nodeOff, or the structural rule's breach.
  Breach attachBreach(std::size_t e, std::size_t bar) const { return live_.withBar(bar, leavingOf(e)); }
  Breach storeBreach(std::size_t e, std::size_t node) const {
    return live_.withStored(node, typeOfElement(e), leavingOf(e));
  }
  bool canAttach(std::size_t e, std::size_t bar) const { return !attachBreach(e, bar); }
  bool canStore(std::size_t e, std::size_t node) const { return !storeBreach(e, node); }
  // A breach found by a question about a change, worded (planning::describe).
  std::string describeBreach(const Breach& b) const { return describe(live_, b); }
  // Where e's path starts: the ends of its bar that keep a bar once it leaves, or its storage node.
  std::vector<std::size_t> startNodes(std::size_t e) const;

  // f(), asked while `bar` (present) is taken away from the structure; it is put back after.
  template <class F>
  auto whileAway(std::size_t bar, F f) {
    live_.remove(bar);
    bridgesVersion_ = none;
    auto result = f();
    live_.add(bar);
    bridgesVersion_ = none;
    return result;
  }

  // Runs a search from e's start nodes through the present bars other than e's own (see
  // TrussSearch::run for `to` and `maxHops`); the result stays in `search`.
  void searchFrom(std::size_t e, TrussSearch& search, std::span<const std::size_t> to = {},
                  int maxHops = TrussSearch::unlimited);

  // The moves. `path` is a list of node ids from e's place to an end of `bar` (or to `node`). The
  // caller has asked detachBlocker; throws std::logic_error when the arrival breaks the structure.
  void attach(std::size_t e, std::size_t bar, const std::vector<std::size_t>& path);
  void store(std::size_t e, std::size_t node, const std::vector<std::size_t>& path);
  std::size_t moveCount() const { return moves_.size(); }
  // Append-only logs for incremental readers (paper_steps.hpp): every bar whose presence a move
  // changed, and every element whose place or target changed, in order.
  std::span<const std::size_t> presenceChanges() const { return presenceChanges_; }
  std::span<const std::size_t> elementChanges() const { return elementChanges_; }
  std::vector<Move> takeMoves() { return std::move(moves_); }

  // "no valid order: ..." naming the first element that must move and cannot leave its bar (or,
  // with a structural rule, whose attach would not stand), or that no open target touches the
  // structure; with a structural rule also how many moves and check --structural steps stood.
  std::string blockedReason(const std::vector<char>& bridge) const;

 private:
  OrderState(const Structure& source, const Matching& matching, const std::vector<Bar>& bars,
             const std::optional<mechanics::MechanicsChoice>& structural);
  LiveStructure::Leaving leavingOf(std::size_t e) const;
  std::optional<std::string> describeDetach(const Breach& b) const;
  void addBar(std::size_t bar);
  void removeBar(std::size_t bar);
  void recordMove(std::size_t e, const std::vector<std::size_t>& path, Location to);
  void leave(std::size_t e);
  void markPermanent(std::size_t bar);

  const Structure& source_;
  TrussGraph graph_;
  LiveStructure live_;                 // the present bars and stored elements, over graph_'s bars
  std::vector<std::size_t> occupant_;  // element at each bar
  std::vector<std::size_t> owner_;     // element assigned to each target bar
  std::vector<char> isTarget_;
  std::vector<char> permanent_;
  std::vector<Place> location_;
  std::vector<std::size_t> target_;    // destination bar of each element, none for leftovers
  std::vector<Move> moves_;
  std::size_t remaining_ = 0;          // elements not done
  std::unique_ptr<StructuralRule> rule_;  // plan --structural: the rule live_ obeys
  std::vector<std::size_t> presenceChanges_;
  std::vector<std::size_t> elementChanges_;
  // detachBlocker(bar)'s bridges of the state after presenceChanges_.size() changes, once asked
  // for; how many questions it answered by search in that state.
  mutable std::size_t bridgesVersion_ = none;
  mutable std::vector<char> bridges_;
  mutable std::size_t searched_ = 0;
};

}  // namespace trussmorph::planning
