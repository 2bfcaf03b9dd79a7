// The structure while a plan is carried out: which bars of a fixed universe are present, how many
// meet at each node and touch the ground, which nodes hold stored elements, and whether it is
// sound. The one place where the rules about a standing structure are written.
//   LiveStructure live(universeBars);  live.add(bar);  live.store(node);
//   if (Breach b = live.check()) ...;   Breach w = live.without(bars, touching, nodes);  // what breaks
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/properties.hpp>
#include <boost/property_map/property_map.hpp>

#include "planning/lattice.hpp"
#include "planning/plan.hpp"
#include "planning/structural_rule.hpp"

namespace trussmorph::planning {

// What is wrong with a structure; kind none when nothing is. `at` names the place: for apart the
// first bar (in id order) outside the component of the first present bar, for barOff the bar,
// for storedOff and nodeOff the node (withoutBar() names the bar itself for apart), for mechanism
// the first node (in coordinate order) that moves in the zero-energy mode, for overloaded the bar
// with the largest utilisation. An apart from
// a full pass (breach(), without(), check() when it cannot look at the change alone) also gives
// how many components there are and how many bars the largest has.
struct Breach {
  enum class Kind {
    none,
    empty,       // no bar is left
    apart,       // the bars are not connected through shared nodes
    ungrounded,  // no bar touches the ground
    barOff,      // a bar asked about (without()'s `touching`) shares no node with the bars left
    storedOff,   // a node holding stored elements is touched by no bar left
    nodeOff,     // a node asked about (without()'s `nodes`) is touched by no bar left
    mechanism,   // with a structural rule: the bars left have a zero-energy mode
    overloaded,  // with a structural rule: a bar left is over its limits (utilisation > 1)
  };
  Kind kind = Kind::none;
  std::size_t at = 0;
  std::size_t components = 0;
  std::size_t largest = 0;
  double utilisation = 0;  // overloaded: the utilisation of bar `at`
  explicit operator bool() const { return kind != Kind::none; }
};

// The rules. A structure is sound when it has a bar, its bars are connected, one of them touches
// the ground and every node holding stored elements is touched by one of them; a breach names the
// first rule broken in that order (the kinds' order above). Every question below answers in terms
// of these rules, each by the fastest way it has to the same answer, and tests check each way
// against a plain recompute (tests/planning/live_structure_test.cpp):
//   check()       after one change: the change alone when the structure was sound before it;
//   breach()      a full pass;
//   without()     the present bars minus some: a full pass;
//   RemovalSeries without() for questions that begin with the same lists, grown one move at a time;
//   withoutBar()  minus one bar, given the bridges of the present bars.
// Adding a rule: give it a Breach kind in the list above and a test in the rule functions of
// live_structure.cpp (`ruleBreach`, which each question reaches with the bars it is about); each
// question passes it the change or the bars taken away, so a rule that can judge a change locally
// may do so. The move order, the executor, checkPlan and checkTrace then all obey it, since they
// ask this type and nothing else. The one global rule, "it stands" (#14: no mechanism, every bar
// within its limits under self-weight and the stored elements), applies when a StructuralRule is
// attached (setStructuralRule); each question then ends, when the topological rules hold, with one
// analysis of the bars it is about (planning/structural_rule.hpp).
class LiveStructure {
 public:
  // Property map from a bar id to whether the bar is present (char, non-zero = present).
  using PresenceMap = boost::iterator_property_map<const char*, boost::typed_identity_property_map<std::size_t>, char,
                                                   const char&>;

  // The universe: bar i is bars[i] (distinct); node j is nodes[j], which must list every end of
  // a bar, or, when empty, the ends in order of first appearance (a then b of bar 0, bar 1, ...,
  // as TrussGraph numbers them). Nothing is present.
  explicit LiveStructure(std::span<const Bar> bars, std::span<const Node> nodes = {});
  // The universe of a plan as its replay sees it: the source bars (bar i holds element i), then
  // every move's destination bar not among them; the source bars present.
  static LiveStructure ofPlan(const Plan& plan);

  std::size_t barCount() const { return bars_.size(); }
  std::size_t nodeCount() const { return nodes_.size(); }
  const Bar& bar(std::size_t id) const { return bars_[id]; }
  const Node& node(std::size_t id) const { return nodes_[id]; }
  std::pair<std::size_t, std::size_t> ends(std::size_t bar) const { return ends_[bar]; }
  std::optional<std::size_t> findBar(const Bar& bar) const;
  std::optional<std::size_t> findNode(const Node& node) const;

  // Presence. add() of a present bar and remove() of an absent one change nothing.
  void add(std::size_t bar);
  void remove(std::size_t bar);
  bool present(std::size_t bar) const { return present_[bar] != 0; }
  PresenceMap presence() const { return PresenceMap(present_.data()); }
  std::span<const char> presentMask() const { return present_; }
  std::size_t count() const { return count_; }
  std::size_t groundCount() const { return grounded_; }
  std::size_t degree(std::size_t node) const { return degree_[node]; }
  bool touched(std::size_t node) const { return degree_[node] > 0; }
  // Present bars at `node` once `bar` (present, or any id) is gone.
  std::size_t degreeWithout(std::size_t node, std::size_t bar) const;
  std::vector<Bar> bars() const;  // the present bars, in id order

  // Stored elements: how many rest at each node, of which type; nodes holding some, sorted by
  // coordinates.
  void store(std::size_t node, BarType type);
  void unstore(std::size_t node, BarType type);  // one element of that type must be stored there
  std::size_t storedAt(std::size_t node) const { return stored_[node]; }
  std::span<const std::size_t> storedNodes() const { return storedNodes_; }

  // The breach after the changes so far. When the last call found none and exactly one add(),
  // remove(), store() or unstore() that changed something came since, only that change is looked
  // at: an added bar must meet the structure; the two ends of a removed one must stay joined
  // through present bars (one breadth-first search from both ends until the sides meet) unless
  // one end is left bare, which must hold no stored element; a node stored at must be touched.
  // Otherwise, and to describe a breach, the full pass.
  Breach check();
  // The full pass over the present bars.
  Breach breach() const;
  // The breach of the present bars minus `without` (repeats and absent bars allowed), where
  // also every bar in `touching` must share a node with the bars left and every node in `nodes`
  // be touched by one (after the stored nodes, before `nodes`).
  Breach without(std::span<const std::size_t> without, std::span<const std::size_t> touching = {},
                 std::span<const std::size_t> nodes = {}) const;
  // without({bar}) for a present bar of a sound structure, in O(1): `bridges` has a non-zero
  // entry for each present bar whose removal splits the present bars (TrussGraph::bridges).
  Breach withoutBar(std::size_t bar, std::span<const char> bridges) const;
  // The same without the bridges: the two ends of `bar` must stay joined through the other
  // present bars (one breadth-first search from both ends until the sides meet, as check() after
  // a remove, grown from the side with fewer nodes waiting, so a side cut off costs about its own
  // size), unless one is left bare.
  Breach withoutBar(std::size_t bar) const;
  // withoutBar(bar) when that search settles (the sides meet, or one is used up) within `reach`
  // discovered nodes, else nullopt: for callers with the bridges to fall back on.
  std::optional<Breach> withoutBarNear(std::size_t bar, std::size_t reach) const;
  static constexpr std::size_t unlimited = static_cast<std::size_t>(-1);

  // Where an element leaves from: a present bar, or a node it was stored at (with its type).
  struct Leaving {
    std::optional<std::size_t> bar;
    std::optional<std::size_t> storedAt;
    BarType type = BarType::side;
  };
  // The breach once an element has left (the structure without it must be sound: ask withoutBar
  // first) and arrived at bar `bar` (absent) / been stored at `node`: barOff when `bar` meets no
  // bar left, nodeOff when no bar left touches `node`, then the structural rule if attached.
  Breach withBar(std::size_t bar, const Leaving& leaving) const;
  Breach withStored(std::size_t node, BarType type, const Leaving& leaving) const;

  // The structural rule every question ends with; caller-owned, nullptr (the default) for none.
  // It must have been made over this structure's bars (same ids).
  void setStructuralRule(StructuralRule* rule);
  bool hasStructuralRule() const { return rule_ != nullptr; }

 private:
  friend class RemovalSeries;
  enum class Change { added, removed, stored, unstored };
  struct Edge {
    std::size_t bar = 0;
  };
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Edge>;

  void changed(Change kind, std::size_t id);
  bool changeAloneSound() const;
  // Whether present bars other than `excluded` (and, with `taken`, other than the bars whose
  // entry in it is non-zero) join node `from` to node `to`; nullopt when the search discovers
  // more than `reach` nodes before it knows.
  std::optional<bool> joined(std::size_t from, std::size_t to, std::size_t excluded = static_cast<std::size_t>(-1),
                             std::size_t reach = unlimited, const char* taken = nullptr) const;
  // withoutBar() once whether taking `bar` away splits the present bars is known.
  Breach withoutBarSplitting(std::size_t bar, bool splits) const;
  template <class Excluded, class DegreeLeft>
  Breach fullPass(Excluded excluded, std::span<const std::size_t> touching, std::span<const std::size_t> nodes,
                  DegreeLeft degreeLeft) const;
  template <class DegreeLeft>
  Breach ruleBreach(std::size_t remaining, std::size_t grounded, std::span<const std::size_t> touching,
                    std::span<const std::size_t> storedNodes, std::span<const std::size_t> nodes,
                    DegreeLeft degreeLeft) const;

  // The rule "it stands" on the present bars other than those `excluded` says, plus `extraBar`,
  // carrying the stored elements minus `unstored` plus `extraStored`; none without a rule.
  template <class Excluded>
  Breach standing(Excluded excluded, std::optional<std::size_t> extraBar = std::nullopt,
                  std::optional<std::pair<std::size_t, BarType>> unstored = std::nullopt,
                  std::optional<std::pair<std::size_t, BarType>> extraStored = std::nullopt) const;
  // standing() once an element has left (`leaving`), with `extraBar` added or `extraStored` stored.
  Breach standingAfter(const Leaving& leaving, std::optional<std::size_t> extraBar,
                       std::optional<std::pair<std::size_t, BarType>> extraStored) const;

  std::vector<Bar> bars_;
  std::vector<Node> nodes_;
  std::vector<std::pair<std::size_t, std::size_t>> ends_;
  std::vector<char> groundBar_;
  std::unordered_map<Bar, std::size_t, BarHash> barIds_;
  std::unordered_map<Node, std::size_t, NodeHash> nodeIds_;
  Graph graph_;  // each bar as an edge both ways

  std::vector<char> present_;
  std::vector<std::size_t> degree_;
  std::size_t count_ = 0;
  std::size_t grounded_ = 0;
  std::vector<std::size_t> stored_;
  std::vector<std::array<std::size_t, 3>> storedByType_;  // per node, by BarType - 1
  std::vector<std::size_t> storedNodes_;
  StructuralRule* rule_ = nullptr;

  std::size_t changes_ = 0;
  Change lastKind_ = Change::added;
  std::size_t lastId_ = 0;
  std::optional<std::size_t> soundAt_;  // changes_ when check() last found no breach

  // scratch, reset after each use
  mutable std::vector<boost::default_color_type> colour_;
  mutable std::vector<std::size_t> touchedNodes_;
  mutable std::vector<std::size_t> queue_;
  mutable std::vector<std::size_t> otherQueue_;
  mutable std::vector<char> side_;
  mutable std::vector<std::size_t> rank_;
  mutable std::vector<std::size_t> parent_;
  mutable std::vector<std::size_t> barsAtRoot_;
  mutable std::vector<char> removed_;
  mutable std::vector<std::size_t> degreeLeft_;
};

// What a breach found by a question about a change would be, worded: "the structure would fall
// apart (bar … cut off)", "node … would not be on the structure", "bar … would be over its limits
// (utilisation 1.3)", …; empty for none.
std::string describe(const LiveStructure& structure, const Breach& breach);

// LiveStructure::without for questions that all begin with the same lists, which grow between
// them: the lists of the moves kept so far (keep()), then one more move's (without()), as one
// dispatch attempt of the executor asks move after move, or the move order's epochs. It keeps the
// bars the kept lists take away, the bars left at each node and whether the bars left form one
// component, so a question costs its own removals (a removed bar with both ends still touched: one
// search from both ends, as check() after a remove) plus the rules over the lists; the full pass
// runs when the bars left may fall apart (to name the bar cut off), when the kept bars are not
// one component, and with a structural rule. The structure must not change meanwhile.
class RemovalSeries {
 public:
  explicit RemovalSeries(const LiveStructure& structure);

  const LiveStructure& structure() const { return structure_; }
  // Exactly structure.without(kept bars + without, kept touching + touching, kept nodes + nodes).
  Breach without(std::span<const std::size_t> without, std::span<const std::size_t> touching = {},
                 std::span<const std::size_t> nodes = {});
  // Appends to the kept lists.
  void keep(std::span<const std::size_t> without, std::span<const std::size_t> touching = {},
            std::span<const std::size_t> nodes = {});
  std::size_t kept() const { return keeps_; }  // keep() calls so far

 private:
  enum class Joined : char { unknown, yes, no };
  void ready();  // the per-bar and per-node counts, made at the first question or keep()
  // Takes the present bars of `without` not taken away yet, into `taken` (in that order); yes
  // when `joined` is (the bars left before were one component) and they stay one after each.
  Joined take(std::span<const std::size_t> without, std::vector<std::size_t>& taken, Joined joined);
  void putBack(std::span<const std::size_t> taken);
  Breach fullPass(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                  std::span<const std::size_t> nodes) const;

  const LiveStructure& structure_;
  std::vector<std::size_t> without_;   // the kept lists
  std::vector<std::size_t> touching_;
  std::vector<std::size_t> nodes_;
  std::vector<char> taken_;            // per bar: present and taken away by a list (empty until asked)
  std::vector<std::size_t> cut_;       // per node: bars taken away there
  std::size_t takenCount_ = 0;         // bars taken away by the kept lists
  std::size_t takenGround_ = 0;        // of them on the ground
  Joined joined_ = Joined::unknown;    // the bars left after the kept lists: one component (or none)?
  std::size_t keeps_ = 0;
  std::vector<std::size_t> scratch_;   // the bars a question takes away
  // the last question's `without` since the last keep(), and what take() found for it
  std::vector<std::size_t> askedWithout_;
  Joined askedJoined_ = Joined::unknown;
};

}  // namespace trussmorph::planning
