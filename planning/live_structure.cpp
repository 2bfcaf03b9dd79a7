#include "planning/live_structure.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_set>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/pending/disjoint_sets.hpp>

#include "core/number_format.hpp"

namespace trussmorph::planning {

namespace {

using NodeMap = boost::iterator_property_map<std::size_t*, boost::typed_identity_property_map<std::size_t>>;
using Sets = boost::disjoint_sets<NodeMap, NodeMap>;

Sets nodeSets(std::vector<std::size_t>& rank, std::vector<std::size_t>& parent) {
  return Sets(NodeMap(rank.data()), NodeMap(parent.data()));
}

// The queue of joined()'s breadth-first search from two nodes: a FIFO per side (`side` says
// which side a node was reached from), the side with fewer nodes waiting served first, so that a
// side cut off from the other is used up after about as many visits as it has nodes. It reads as
// empty once a side has no node left to visit (all of that side is found: the two are not joined)
// or once a visitor stopped it; stopped, it takes nothing in.
class SidedQueue {
 public:
  SidedQueue(std::vector<std::size_t>& first, std::vector<std::size_t>& second, const std::vector<char>& side)
      : items_{&first, &second}, side_(side) {
    first.clear();
    second.clear();
  }
  void push(std::size_t v) {
    if (!stopped_) items_[side_[v]]->push_back(v);
  }
  std::size_t top() const { return (*items_[next()])[head_[next()]]; }
  void pop() { ++head_[next()]; }
  bool empty() const { return stopped_ || waiting(0) == 0 || waiting(1) == 0; }
  void stop() { stopped_ = true; }

 private:
  std::size_t waiting(std::size_t s) const { return items_[s]->size() - head_[s]; }
  std::size_t next() const { return waiting(1) < waiting(0) ? 1 : 0; }

  std::array<std::vector<std::size_t>*, 2> items_;
  const std::vector<char>& side_;
  std::array<std::size_t, 2> head_{0, 0};
  bool stopped_ = false;
};

}  // namespace

LiveStructure::LiveStructure(std::span<const Bar> bars, std::span<const Node> nodes)
    : bars_(bars.begin(), bars.end()), nodes_(nodes.begin(), nodes.end()) {
  nodeIds_.reserve(2 * bars_.size());
  for (std::size_t n = 0; n < nodes_.size(); ++n) nodeIds_.emplace(nodes_[n], n);
  const bool given = !nodes_.empty();
  auto id = [&](const Node& n) {
    if (given) {
      const auto it = nodeIds_.find(n);
      if (it == nodeIds_.end()) throw std::invalid_argument("LiveStructure: node " + toString(n) + " is not listed");
      return it->second;
    }
    const auto [it, fresh] = nodeIds_.try_emplace(n, nodes_.size());
    if (fresh) nodes_.push_back(n);
    return it->second;
  };
  barIds_.reserve(bars_.size());
  ends_.reserve(bars_.size());
  groundBar_.reserve(bars_.size());
  std::vector<std::pair<std::size_t, std::size_t>> arcs;
  std::vector<Edge> arcBars;
  arcs.reserve(2 * bars_.size());
  arcBars.reserve(2 * bars_.size());
  for (std::size_t i = 0; i < bars_.size(); ++i) {
    if (!barIds_.emplace(bars_[i], i).second) {
      throw std::invalid_argument("LiveStructure: bar " + toString(bars_[i]) + " is listed twice");
    }
    const std::size_t a = id(bars_[i].a);
    const std::size_t b = id(bars_[i].b);
    ends_.emplace_back(a, b);
    groundBar_.push_back(touchesGround(bars_[i]) ? 1 : 0);
    arcs.emplace_back(a, b);
    arcs.emplace_back(b, a);
    arcBars.push_back(Edge{i});
    arcBars.push_back(Edge{i});
  }
  graph_ = Graph(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(), arcBars.begin(), nodes_.size());
  present_.assign(bars_.size(), 0);
  degree_.assign(nodes_.size(), 0);
  stored_.assign(nodes_.size(), 0);
  storedByType_.assign(nodes_.size(), {0, 0, 0});
  colour_.assign(nodes_.size(), boost::white_color);
  side_.assign(nodes_.size(), 0);
  rank_.assign(nodes_.size(), 0);
  parent_.assign(nodes_.size(), 0);
  barsAtRoot_.assign(nodes_.size(), 0);
  removed_.assign(bars_.size(), 0);
}

LiveStructure LiveStructure::ofPlan(const Plan& plan) {
  std::vector<Bar> bars = plan.source.bars;
  std::unordered_set<Bar, BarHash> seen(bars.begin(), bars.end());
  for (const Move& m : plan.moves) {
    if (const Bar* to = std::get_if<Bar>(&m.to); to && seen.insert(*to).second) bars.push_back(*to);
  }
  LiveStructure live(bars);
  for (std::size_t i = 0; i < plan.source.bars.size(); ++i) live.add(i);
  return live;
}

std::optional<std::size_t> LiveStructure::findBar(const Bar& bar) const {
  const auto it = barIds_.find(bar);
  if (it == barIds_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> LiveStructure::findNode(const Node& node) const {
  const auto it = nodeIds_.find(node);
  if (it == nodeIds_.end()) return std::nullopt;
  return it->second;
}

void LiveStructure::add(std::size_t bar) {
  if (present_[bar]) return;
  present_[bar] = 1;
  ++count_;
  grounded_ += static_cast<std::size_t>(groundBar_[bar]);
  ++degree_[ends_[bar].first];
  ++degree_[ends_[bar].second];
  changed(Change::added, bar);
}

void LiveStructure::remove(std::size_t bar) {
  if (!present_[bar]) return;
  present_[bar] = 0;
  --count_;
  grounded_ -= static_cast<std::size_t>(groundBar_[bar]);
  --degree_[ends_[bar].first];
  --degree_[ends_[bar].second];
  changed(Change::removed, bar);
}

std::size_t LiveStructure::degreeWithout(std::size_t node, std::size_t bar) const {
  const auto [a, b] = ends_[bar];
  return degree_[node] - (present_[bar] && (node == a || node == b) ? 1 : 0);
}

std::vector<Bar> LiveStructure::bars() const {
  std::vector<Bar> out;
  out.reserve(count_);
  for (std::size_t id = 0; id < bars_.size(); ++id) {
    if (present_[id]) out.push_back(bars_[id]);
  }
  return out;
}

void LiveStructure::store(std::size_t node, BarType type) {
  ++storedByType_[node][static_cast<std::size_t>(type) - 1];
  if (stored_[node]++ == 0) {
    const auto at = std::lower_bound(storedNodes_.begin(), storedNodes_.end(), node,
                                     [&](std::size_t x, std::size_t y) { return nodes_[x] < nodes_[y]; });
    storedNodes_.insert(at, node);
  }
  changed(Change::stored, node);
}

void LiveStructure::unstore(std::size_t node, BarType type) {
  --storedByType_[node][static_cast<std::size_t>(type) - 1];
  if (--stored_[node] == 0) storedNodes_.erase(std::find(storedNodes_.begin(), storedNodes_.end(), node));
  changed(Change::unstored, node);
}

std::string describe(const LiveStructure& structure, const Breach& breach) {
  using Kind = Breach::Kind;
  switch (breach.kind) {
    case Kind::none:
      return {};
    case Kind::empty:
      return "no bar would remain";
    case Kind::apart:
      return "the structure would fall apart (bar " + toString(structure.bar(breach.at)) + " cut off)";
    case Kind::ungrounded:
      return "the structure would leave the ground";
    case Kind::barOff:
      return "bar " + toString(structure.bar(breach.at)) + " would not touch the remaining structure";
    case Kind::storedOff:
    case Kind::nodeOff:
      return "node " + toString(structure.node(breach.at)) + " would not be on the structure";
    case Kind::mechanism:
      return "the structure would be a mechanism (node " + toString(structure.node(breach.at)) + " moves freely)";
    case Kind::overloaded:
      return "bar " + toString(structure.bar(breach.at)) + " would be over its limits (utilisation " +
             core::shortestDouble(breach.utilisation) + ")";
  }
  return {};
}

void LiveStructure::changed(Change kind, std::size_t id) {
  ++changes_;
  lastKind_ = kind;
  lastId_ = id;
}

// The rules after connectivity, for the bars left by a question: `remaining` of them,
// `grounded` on the ground, degreeLeft(node) of them at each node. `touching` and `nodes` are
// without()'s; `storedNodes` the nodes whose stored elements may have lost their bars (all
// stored nodes, or the ends of the one bar a question takes away). A new rule goes here.
template <class DegreeLeft>
Breach LiveStructure::ruleBreach(std::size_t remaining, std::size_t grounded, std::span<const std::size_t> touching,
                                 std::span<const std::size_t> storedNodes, std::span<const std::size_t> nodes,
                                 DegreeLeft degreeLeft) const {
  if (remaining == 0) return {Breach::Kind::empty};
  if (grounded == 0) return {Breach::Kind::ungrounded};
  for (std::size_t bar : touching) {
    if (degreeLeft(ends_[bar].first) == 0 && degreeLeft(ends_[bar].second) == 0) return {Breach::Kind::barOff, bar};
  }
  for (std::size_t node : storedNodes) {
    if (stored_[node] > 0 && degreeLeft(node) == 0) return {Breach::Kind::storedOff, node};
  }
  for (std::size_t node : nodes) {
    if (degreeLeft(node) == 0) return {Breach::Kind::nodeOff, node};
  }
  return {};
}

Breach LiveStructure::check() {
  if (soundAt_ && *soundAt_ == changes_) return {};
  Breach b;
  if (!soundAt_ || *soundAt_ + 1 != changes_ || !changeAloneSound()) {
    b = fullPass([](std::size_t) { return false; }, {}, {}, [&](std::size_t n) { return degree_[n]; });
  }
  if (!b) b = standing([](std::size_t) { return false; });
  if (!b) soundAt_ = changes_;
  return b;
}

// Whether the structure, sound before the last change, is sound after it.
bool LiveStructure::changeAloneSound() const {
  const bool barChange = lastKind_ == Change::added || lastKind_ == Change::removed;
  const auto [a, b] = barChange ? ends_[lastId_] : std::pair{lastId_, lastId_};
  const std::size_t ends[] = {a, b};
  std::span<const std::size_t> bared;  // nodes that may have lost their last bar
  if (lastKind_ == Change::added && degree_[a] < 2 && degree_[b] < 2) return false;
  if (lastKind_ == Change::removed || lastKind_ == Change::stored) bared = std::span(ends, barChange ? 2 : 1);
  if (ruleBreach(count_, grounded_, {}, bared, {}, [&](std::size_t n) { return degree_[n]; })) return false;
  // A removed bar with a bare end took nothing else with it.
  return lastKind_ != Change::removed || degree_[a] == 0 || degree_[b] == 0 || *joined(a, b);
}

// Whether present bars other than `excluded` join node `from` to node `to`: one
// breadth_first_visit from both, which grows the side with fewer nodes waiting (SidedQueue) and
// stops when an edge meets the other side (joined) or a side is used up (not joined); nullopt
// when it discovers more than `reach` nodes first. The colours it set are reset after, through
// the list of the nodes it discovered.
std::optional<bool> LiveStructure::joined(std::size_t from, std::size_t to, std::size_t excluded, std::size_t reach,
                                          const char* taken) const {
  struct PresentBar {
    const Graph* graph = nullptr;
    const char* present = nullptr;
    std::size_t excluded = 0;
    const char* taken = nullptr;
    bool operator()(const Graph::edge_descriptor& e) const {
      const std::size_t bar = (*graph)[e].bar;
      return present[bar] != 0 && bar != excluded && (taken == nullptr || taken[bar] == 0);
    }
  };
  using Present = boost::filtered_graph<Graph, PresentBar>;
  const Present graph(graph_, PresentBar{&graph_, present_.data(), excluded, taken});
  struct Sides : boost::default_bfs_visitor {
    std::vector<char>* side = nullptr;  // per discovered node: 0 reached from `from`, 1 from `to`
    std::vector<std::size_t>* discovered = nullptr;
    SidedQueue* queue = nullptr;
    bool* met = nullptr;
    bool* beyondReach = nullptr;
    std::size_t reach = 0;
    void discover_vertex(std::size_t v, const Present&) const {
      discovered->push_back(v);
      if (discovered->size() <= reach) return;
      *beyondReach = true;
      queue->stop();
    }
    void tree_edge(const Graph::edge_descriptor& e, const Present& g) const {
      (*side)[boost::target(e, g)] = (*side)[boost::source(e, g)];
    }
    void non_tree_edge(const Graph::edge_descriptor& e, const Present& g) const {
      if ((*side)[boost::target(e, g)] == (*side)[boost::source(e, g)]) return;
      *met = true;
      queue->stop();
    }
  };
  side_[from] = 0;
  side_[to] = 1;
  SidedQueue queue(queue_, otherQueue_, side_);
  bool met = false;
  bool beyondReach = false;
  touchedNodes_.clear();
  Sides visitor;
  visitor.side = &side_;
  visitor.discovered = &touchedNodes_;
  visitor.queue = &queue;
  visitor.met = &met;
  visitor.beyondReach = &beyondReach;
  visitor.reach = std::max<std::size_t>(reach, 2);
  const auto colour = boost::make_iterator_property_map(colour_.begin(), boost::typed_identity_property_map<std::size_t>());
  const std::size_t sources[] = {from, to};
  boost::breadth_first_visit(graph, sources, sources + 2, queue, visitor, colour);
  for (std::size_t n : touchedNodes_) colour_[n] = boost::white_color;
  if (met) return true;
  if (beyondReach) return std::nullopt;
  return false;  // a side was used up
}

Breach LiveStructure::breach() const {
  const auto none = [](std::size_t) { return false; };
  if (const Breach b = fullPass(none, {}, {}, [&](std::size_t n) { return degree_[n]; })) return b;
  return standing(none);
}

// Joins the nodes of the present bars not `excluded` (boost::disjoint_sets over the nodes) and
// judges them: apart with the first bar cut off from the first one's component, else the rules.
template <class Excluded, class DegreeLeft>
Breach LiveStructure::fullPass(Excluded excluded, std::span<const std::size_t> touching,
                               std::span<const std::size_t> nodes, DegreeLeft degreeLeft) const {
  Sets sets = nodeSets(rank_, parent_);
  for (std::size_t n = 0; n < nodes_.size(); ++n) sets.make_set(n);
  std::size_t remaining = 0;
  std::size_t grounded = 0;
  for (std::size_t id = 0; id < bars_.size(); ++id) {
    if (!present_[id] || excluded(id)) continue;
    ++remaining;
    grounded += static_cast<std::size_t>(groundBar_[id]);
    sets.union_set(ends_[id].first, ends_[id].second);
  }
  Breach apart{Breach::Kind::apart};
  std::optional<std::size_t> firstRoot;
  for (std::size_t id = 0; id < bars_.size(); ++id) {
    if (!present_[id] || excluded(id)) continue;
    const std::size_t root = sets.find_set(ends_[id].first);
    if (!firstRoot) firstRoot = root;
    if (root != *firstRoot && apart.components < 2) apart.at = id;
    if (barsAtRoot_[root]++ == 0) ++apart.components;
    apart.largest = std::max(apart.largest, barsAtRoot_[root]);
  }
  for (std::size_t id = 0; id < bars_.size(); ++id) {
    if (present_[id] && !excluded(id)) barsAtRoot_[sets.find_set(ends_[id].first)] = 0;
  }
  if (apart.components > 1) return apart;
  return ruleBreach(remaining, grounded, touching, storedNodes_, nodes, degreeLeft);
}

Breach LiveStructure::without(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                              std::span<const std::size_t> nodes) const {
  degreeLeft_ = degree_;
  for (std::size_t bar : without) {
    if (!present_[bar] || removed_[bar]) continue;
    removed_[bar] = 1;
    --degreeLeft_[ends_[bar].first];
    --degreeLeft_[ends_[bar].second];
  }
  const auto excluded = [&](std::size_t bar) { return removed_[bar] != 0; };
  Breach b = fullPass(excluded, touching, nodes, [&](std::size_t n) { return degreeLeft_[n]; });
  if (!b) b = standing(excluded);
  for (std::size_t bar : without) removed_[bar] = 0;
  return b;
}

Breach LiveStructure::withoutBar(std::size_t bar, std::span<const char> bridges) const {
  return withoutBarSplitting(bar, bridges[bar] != 0);
}

Breach LiveStructure::withoutBar(std::size_t bar) const { return *withoutBarNear(bar, unlimited); }

std::optional<Breach> LiveStructure::withoutBarNear(std::size_t bar, std::size_t reach) const {
  const auto [a, b] = ends_[bar];
  if (count_ < 2 || degree_[a] < 2 || degree_[b] < 2) return withoutBarSplitting(bar, false);
  const std::optional<bool> join = joined(a, b, bar, reach);
  if (!join) return std::nullopt;
  return withoutBarSplitting(bar, !*join);
}

Breach LiveStructure::withoutBarSplitting(std::size_t bar, bool splits) const {
  const auto [a, b] = ends_[bar];
  if (count_ > 1 && splits && degree_[a] > 1 && degree_[b] > 1) return {Breach::Kind::apart, bar};
  const std::size_t ends[] = {a, b};
  const Breach rules = ruleBreach(count_ - 1, grounded_ - static_cast<std::size_t>(groundBar_[bar]), {}, ends, {},
                                  [&](std::size_t n) { return degreeWithout(n, bar); });
  if (rules) return rules;
  return standing([bar](std::size_t id) { return id == bar; });
}

Breach LiveStructure::withBar(std::size_t bar, const Leaving& leaving) const {
  const auto [a, b] = ends_[bar];
  const auto left = [&](std::size_t n) { return leaving.bar ? degreeWithout(n, *leaving.bar) : degree_[n]; };
  if (left(a) == 0 && left(b) == 0) return {Breach::Kind::barOff, bar};
  return standingAfter(leaving, bar, std::nullopt);
}

Breach LiveStructure::withStored(std::size_t node, BarType type, const Leaving& leaving) const {
  if ((leaving.bar ? degreeWithout(node, *leaving.bar) : degree_[node]) == 0) return {Breach::Kind::nodeOff, node};
  return standingAfter(leaving, std::nullopt, std::pair{node, type});
}

Breach LiveStructure::standingAfter(const Leaving& leaving, std::optional<std::size_t> extraBar,
                                    std::optional<std::pair<std::size_t, BarType>> extraStored) const {
  const std::optional<std::size_t> gone = leaving.bar;
  std::optional<std::pair<std::size_t, BarType>> unstored;
  if (leaving.storedAt) unstored = std::pair{*leaving.storedAt, leaving.type};
  return standing([gone](std::size_t id) { return gone && id == *gone; }, extraBar, unstored, extraStored);
}

void LiveStructure::setStructuralRule(StructuralRule* rule) {
  rule_ = rule;
  soundAt_.reset();
}

template <class Excluded>
Breach LiveStructure::standing(Excluded excluded, std::optional<std::size_t> extraBar,
                               std::optional<std::pair<std::size_t, BarType>> unstored,
                               std::optional<std::pair<std::size_t, BarType>> extraStored) const {
  if (!rule_) return {};
  std::vector<std::size_t> bars;
  bars.reserve(count_ + 1);
  for (std::size_t id = 0; id < bars_.size(); ++id) {
    if ((present_[id] && !excluded(id)) || (extraBar && id == *extraBar)) bars.push_back(id);
  }
  std::vector<StructuralRule::Stored> stored;
  for (std::size_t node : storedNodes_) {
    for (const BarType type : {BarType::side, BarType::diagonal, BarType::body}) {
      std::size_t count = storedByType_[node][static_cast<std::size_t>(type) - 1];
      if (unstored && unstored->first == node && unstored->second == type) --count;
      for (std::size_t k = 0; k < count; ++k) stored.push_back({nodes_[node], type});
    }
  }
  if (extraStored) stored.push_back({nodes_[extraStored->first], extraStored->second});
  const StructuralRule::Verdict v = rule_->judge(bars, stored);
  switch (v.kind) {
    case StructuralRule::Verdict::Kind::stands:
      return {};
    case StructuralRule::Verdict::Kind::mechanism: {
      Breach b{Breach::Kind::mechanism};
      if (v.node) b.at = *findNode(*v.node);
      return b;
    }
    case StructuralRule::Verdict::Kind::overloaded: {
      Breach b{Breach::Kind::overloaded, v.bar};
      b.utilisation = v.utilisation;
      return b;
    }
  }
  return {};
}

RemovalSeries::RemovalSeries(const LiveStructure& structure) : structure_(structure) {}

void RemovalSeries::ready() {
  if (!taken_.empty()) return;
  taken_.assign(structure_.barCount(), 0);
  cut_.assign(structure_.nodeCount(), 0);
}

RemovalSeries::Joined RemovalSeries::take(std::span<const std::size_t> without, std::vector<std::size_t>& taken,
                                          Joined joined) {
  const LiveStructure& s = structure_;
  for (std::size_t bar : without) {
    if (!s.present(bar) || taken_[bar]) continue;
    taken_[bar] = 1;
    taken.push_back(bar);
    const auto [a, b] = s.ends(bar);
    ++cut_[a];
    ++cut_[b];
    if (joined != Joined::yes) continue;
    // Taken from one component, a bar leaves one unless its ends, both still touched, are apart.
    if (s.degree_[a] > cut_[a] && s.degree_[b] > cut_[b] && !*s.joined(a, b, LiveStructure::unlimited, LiveStructure::unlimited, taken_.data())) {
      joined = Joined::no;
    }
  }
  return joined == Joined::yes ? Joined::yes : Joined::unknown;
}

void RemovalSeries::putBack(std::span<const std::size_t> taken) {
  for (std::size_t bar : taken) {
    taken_[bar] = 0;
    --cut_[structure_.ends(bar).first];
    --cut_[structure_.ends(bar).second];
  }
}

// structure.without() of the kept lists followed by these.
Breach RemovalSeries::fullPass(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                               std::span<const std::size_t> nodes) const {
  const auto joinedLists = [](const std::vector<std::size_t>& kept, std::span<const std::size_t> more) {
    std::vector<std::size_t> all(kept);
    all.insert(all.end(), more.begin(), more.end());
    return all;
  };
  return structure_.without(joinedLists(without_, without), joinedLists(touching_, touching), joinedLists(nodes_, nodes));
}

Breach RemovalSeries::without(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                              std::span<const std::size_t> nodes) {
  const LiveStructure& s = structure_;
  if (s.hasStructuralRule()) return fullPass(without, touching, nodes);
  ready();
  if (joined_ == Joined::unknown) {
    joined_ = s.without(without_).kind == Breach::Kind::apart ? Joined::no : Joined::yes;
  }
  scratch_.clear();
  askedWithout_.assign(without.begin(), without.end());
  askedJoined_ = take(without, scratch_, joined_);
  if (askedJoined_ != Joined::yes) {
    putBack(scratch_);
    const Breach b = fullPass(without, touching, nodes);
    askedJoined_ = b.kind == Breach::Kind::apart ? Joined::no : Joined::yes;  // apart is the first rule
    return b;
  }
  std::size_t grounded = s.grounded_ - takenGround_;
  for (std::size_t bar : scratch_) grounded -= static_cast<std::size_t>(s.groundBar_[bar]);
  const std::size_t keptTouching = touching_.size();
  const std::size_t keptNodes = nodes_.size();
  touching_.insert(touching_.end(), touching.begin(), touching.end());
  nodes_.insert(nodes_.end(), nodes.begin(), nodes.end());
  const Breach b = s.ruleBreach(s.count_ - takenCount_ - scratch_.size(), grounded, touching_, s.storedNodes_, nodes_,
                                [&](std::size_t node) { return s.degree_[node] - cut_[node]; });
  touching_.resize(keptTouching);
  nodes_.resize(keptNodes);
  putBack(scratch_);
  return b;
}

void RemovalSeries::keep(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                         std::span<const std::size_t> nodes) {
  const LiveStructure& s = structure_;
  ++keeps_;
  without_.insert(without_.end(), without.begin(), without.end());
  touching_.insert(touching_.end(), touching.begin(), touching.end());
  nodes_.insert(nodes_.end(), nodes.begin(), nodes.end());
  ready();
  const bool asked = askedJoined_ != Joined::unknown &&
                     std::equal(without.begin(), without.end(), askedWithout_.begin(), askedWithout_.end());
  scratch_.clear();
  const Joined joined = take(without, scratch_, asked ? Joined::unknown : joined_);
  joined_ = asked ? askedJoined_ : joined;
  for (std::size_t bar : scratch_) {
    ++takenCount_;
    takenGround_ += static_cast<std::size_t>(s.groundBar_[bar]);
  }
  askedWithout_.clear();
  askedJoined_ = Joined::unknown;
}

}  // namespace trussmorph::planning
