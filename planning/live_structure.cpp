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

// The queue of a breadth-first search that a visitor can stop: once stopped it takes nothing in
// and reads as empty, so breadth_first_visit returns after the edge it is on.
class StoppableQueue {
 public:
  explicit StoppableQueue(std::vector<std::size_t>& buffer) : items_(buffer) { items_.clear(); }
  void push(std::size_t v) {
    if (!stopped_) items_.push_back(v);
  }
  std::size_t top() const { return items_[head_]; }
  void pop() { ++head_; }
  bool empty() const { return stopped_ || head_ == items_.size(); }
  void stop() { stopped_ = true; }

 private:
  std::vector<std::size_t>& items_;
  std::size_t head_ = 0;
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
  return lastKind_ != Change::removed || degree_[a] == 0 || degree_[b] == 0 || joined(a, b);
}

// Whether present bars join node `from` to node `to`: one breadth_first_visit from both, which
// grows the two sides in turn, level by level, and stops when an edge meets the other side; the
// colours it set are reset after, through the list of the nodes it discovered.
bool LiveStructure::joined(std::size_t from, std::size_t to, std::size_t excluded) const {
  struct PresentBar {
    const Graph* graph = nullptr;
    const char* present = nullptr;
    std::size_t excluded = 0;
    bool operator()(const Graph::edge_descriptor& e) const {
      const std::size_t bar = (*graph)[e].bar;
      return present[bar] != 0 && bar != excluded;
    }
  };
  using Present = boost::filtered_graph<Graph, PresentBar>;
  const Present graph(graph_, PresentBar{&graph_, present_.data(), excluded});
  struct Sides : boost::default_bfs_visitor {
    std::vector<char>* side = nullptr;  // per discovered node: 0 reached from `from`, 1 from `to`
    std::vector<std::size_t>* discovered = nullptr;
    StoppableQueue* queue = nullptr;
    bool* met = nullptr;
    void discover_vertex(std::size_t v, const Present&) const { discovered->push_back(v); }
    void tree_edge(const Graph::edge_descriptor& e, const Present& g) const {
      (*side)[boost::target(e, g)] = (*side)[boost::source(e, g)];
    }
    void non_tree_edge(const Graph::edge_descriptor& e, const Present& g) const {
      if ((*side)[boost::target(e, g)] == (*side)[boost::source(e, g)]) return;
      *met = true;
      queue->stop();
    }
  };
  StoppableQueue queue(queue_);
  bool met = false;
  touchedNodes_.clear();
  side_[from] = 0;
  side_[to] = 1;
  Sides visitor;
  visitor.side = &side_;
  visitor.discovered = &touchedNodes_;
  visitor.queue = &queue;
  visitor.met = &met;
  const auto colour = boost::make_iterator_property_map(colour_.begin(), boost::typed_identity_property_map<std::size_t>());
  const std::size_t sources[] = {from, to};
  boost::breadth_first_visit(graph, sources, sources + 2, queue, visitor, colour);
  for (std::size_t n : touchedNodes_) colour_[n] = boost::white_color;
  return met;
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

Breach LiveStructure::withoutBar(std::size_t bar) const {
  const auto [a, b] = ends_[bar];
  return withoutBarSplitting(bar, count_ > 1 && degree_[a] > 1 && degree_[b] > 1 && !joined(a, b, bar));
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

RemovalSeries::RemovalSeries(const LiveStructure& structure, std::vector<std::size_t> order)
    : structure_(structure), order_(std::move(order)) {}

void RemovalSeries::prepare() {
  prepared_ = true;
  const LiveStructure& s = structure_;
  const std::size_t n = order_.size();
  std::vector<char> removed(s.barCount(), 0);
  first_.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t bar = order_[k];
    if (!s.present(bar) || removed[bar]) continue;
    removed[bar] = 1;
    first_[k] = 1;
  }
  // Components over the nodes the bars left touch: a bar joins its two nodes.
  Sets sets = nodeSets(s.rank_, s.parent_);
  for (std::size_t node = 0; node < s.nodeCount(); ++node) sets.make_set(node);
  std::vector<char> active(s.nodeCount(), 0);
  std::size_t components = 0;
  std::size_t remaining = 0;
  std::size_t grounded = 0;
  auto addBack = [&](std::size_t bar) {
    const auto [a, b] = s.ends(bar);
    for (std::size_t node : {a, b}) {
      if (active[node]) continue;
      active[node] = 1;
      ++components;
    }
    const std::size_t ra = sets.find_set(a);
    const std::size_t rb = sets.find_set(b);
    if (ra != rb) {
      sets.link(ra, rb);
      --components;
    }
    ++remaining;
    grounded += static_cast<std::size_t>(s.groundBar_[bar]);
  };
  for (std::size_t bar = 0; bar < s.barCount(); ++bar) {
    if (s.present(bar) && !removed[bar]) addBack(bar);
  }
  connected_.assign(n + 1, 0);
  remaining_.assign(n + 1, 0);
  grounded_.assign(n + 1, 0);
  for (std::size_t count = n + 1; count-- > 0;) {
    if (count < n && first_[count]) addBack(order_[count]);
    connected_[count] = components <= 1;
    remaining_[count] = remaining;
    grounded_[count] = grounded;
  }
  cut_.assign(s.nodeCount(), 0);
  cursor_ = 0;
}

void RemovalSeries::moveCursor(std::size_t count) {
  for (; cursor_ < count; ++cursor_) {
    if (!first_[cursor_]) continue;
    ++cut_[structure_.ends(order_[cursor_]).first];
    ++cut_[structure_.ends(order_[cursor_]).second];
  }
  for (; cursor_ > count; --cursor_) {
    if (!first_[cursor_ - 1]) continue;
    --cut_[structure_.ends(order_[cursor_ - 1]).first];
    --cut_[structure_.ends(order_[cursor_ - 1]).second];
  }
}

Breach RemovalSeries::without(std::span<const std::size_t> without, std::span<const std::size_t> touching,
                              std::span<const std::size_t> nodes) {
  const std::size_t count = without.size();
  if (count > order_.size() || !std::equal(without.begin(), without.end(), order_.begin())) {
    return structure_.without(without, touching, nodes);
  }
  if (!prepared_) prepare();
  if (!connected_[count] || structure_.hasStructuralRule()) return structure_.without(without, touching, nodes);
  moveCursor(count);
  return structure_.ruleBreach(remaining_[count], grounded_[count], touching, structure_.storedNodes_, nodes,
                               [&](std::size_t node) { return structure_.degree_[node] - cut_[node]; });
}

}  // namespace trussmorph::planning
