// The paper's order (see move_orders.hpp) and its step engine (paper_steps.hpp): Algorithm 2 of
// Yun et al. as written, over the path set P of the matching. Choices where the paper is silent
// are in docs/decisions.md (#11).
#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

#include "planning/log.hpp"
#include "planning/move_order.hpp"
#include "planning/paper_steps.hpp"

namespace trussmorph::planning {

namespace {

constexpr std::size_t kNone = OrderState::none;

class PaperOrder final : public MoveOrder {
 public:
  OrderOutcome order(const Structure& source, const Matching& matching,
                     const std::optional<mechanics::MechanicsChoice>& structural) const override {
    OrderState state(source, withStableLeftovers(source, matching), structural);
    PaperSteps paper(state);
    OrderOutcome out;
    const std::size_t limit = 4 * state.elementCount() + 16;
    for (std::size_t step = 0; step < limit && !state.finished(); ++step) {
      if (const auto failure = paper.advanceOne()) {
        out.ok = false;
        out.reason = *failure;
        return out;
      }
    }
    if (!state.finished()) {
      out.ok = false;
      out.reason = "paper order: no progress after " + std::to_string(limit) + " steps (exchanges without a move)";
      return out;
    }
    out.moves = state.takeMoves();
    out.exchanges = paper.exchanges();
    return out;
  }
};

}  // namespace

std::unique_ptr<MoveOrder> makePaperOrder() { return std::make_unique<PaperOrder>(); }

PaperSteps::PaperSteps(OrderState& state)
    : state_(state),
      unionSearch_(state.graph()),
      path_(state.elementCount()),
      users_(state.graph().barCount()),
      pathTarget_(state.elementCount(), kNone),
      nodeTargets_(state.graph().nodeCount()),
      key_(state.elementCount()),
      touched_(state.elementCount(), 0),
      staleMark_(state.elementCount(), 0),
      barsSeen_(state.presenceChanges().size()),
      elementsSeen_(state.elementChanges().size()) {
  for (std::size_t bar = 0; bar < graph().barCount(); ++bar) {
    if (!state_.isTarget(bar)) continue;
    const auto [a, b] = graph().ends(bar);
    nodeTargets_[a].push_back(bar);
    nodeTargets_[b].push_back(bar);
  }
  replan();
  for (std::size_t e = 0; e < state_.elementCount(); ++e) touch(e);
}

void PaperSteps::replan() {
  for (std::size_t e = 0; e < state_.elementCount(); ++e) planPath(e);
}

void PaperSteps::replanStale() {
  sync();
  std::vector<std::size_t> list;
  list.swap(staleList_);
  std::sort(list.begin(), list.end());
  for (std::size_t e : list) {
    staleMark_[e] = 0;
    if (stale(e)) planPath(e);
  }
}

void PaperSteps::touch(std::size_t e) {
  if (touched_[e]) return;
  touched_[e] = 1;
  touchedList_.push_back(e);
}

// Reads OrderState's logs since the last sync: the elements whose path uses a bar that came or
// went, the owners of the targets at its ends, and those whose place or target changed, are
// refreshed together with those whose path was set here.
void PaperSteps::sync() {
  const auto bars = state_.presenceChanges();
  for (; barsSeen_ < bars.size(); ++barsSeen_) {
    const std::size_t bar = bars[barsSeen_];
    for (std::size_t e : users_[bar]) touch(e);
    const auto [a, b] = graph().ends(bar);
    for (std::size_t n : {a, b}) {
      for (std::size_t t : nodeTargets_[n]) {
        if (state_.owner(t) != kNone) touch(state_.owner(t));
      }
    }
  }
  const auto elements = state_.elementChanges();
  for (; elementsSeen_ < elements.size(); ++elementsSeen_) touch(elements[elementsSeen_]);
  for (std::size_t e : touchedList_) {
    touched_[e] = 0;
    refresh(e);
    if (!staleMark_[e]) {
      staleMark_[e] = 1;
      staleList_.push_back(e);
    }
  }
  touchedList_.clear();
}

void PaperSteps::refresh(std::size_t e) {
  if (key_[e]) {
    ready_.erase(*key_[e]);
    key_[e].reset();
  }
  if (state_.done(e) || path_[e].empty() || !mayAdvance(e)) return;
  key_[e] = pickKey(e);
  ready_.insert(*key_[e]);
}

bool PaperSteps::stale(std::size_t e) const {
  if (state_.done(e)) return !path_[e].empty();
  if (pathTarget_[e] != state_.target(e) || path_[e].empty()) return true;
  const OrderState::Place& p = state_.location(e);
  const std::size_t start = path_[e].front();
  if (p.stored && start != p.id) return true;
  if (!p.stored && start != graph().ends(p.id).first && start != graph().ends(p.id).second) return true;
  const std::vector<std::size_t>& nodes = path_[e];
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    const std::size_t bar = barBetween(nodes[k], nodes[k + 1]);
    if (!state_.live().present(bar) && !(state_.isTarget(bar) && state_.occupant(bar) == kNone)) return true;
  }
  return false;
}

// Line 3: p_e = a shortest path in G1 u G2 from e's place to its target (none when e is done).
void PaperSteps::planPath(std::size_t e) {
  clearPath(e);
  pathTarget_[e] = state_.target(e);
  if (state_.done(e)) return;
  const auto [a, b] = graph().ends(state_.target(e));
  const std::size_t to[] = {a, b};
  const OrderState::Place& p = state_.location(e);
  const auto [c, d] = p.stored ? std::pair{p.id, p.id} : graph().ends(p.id);
  const std::size_t from[] = {c, d};
  unionSearch_.run(from, {}, to);
  if (!unionSearch_.nearest()) throw std::logic_error("paper order: a matched target is unreachable in G1 u G2");
  setPath(e, unionSearch_.pathTo(*unionSearch_.nearest()));
}

// The bar joining two nodes of the union graph.
std::size_t PaperSteps::barBetween(std::size_t u, std::size_t v) const {
  for (const TrussArc& arc : graph().arcs(u)) {
    if (arc.to == v) return arc.bar;
  }
  return kNone;
}

void PaperSteps::setPath(std::size_t e, std::vector<std::size_t> nodes) {
  clearPath(e);
  touch(e);
  pathTarget_[e] = state_.target(e);
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) users_[barBetween(nodes[k], nodes[k + 1])].push_back(e);
  path_[e] = std::move(nodes);
}

void PaperSteps::clearPath(std::size_t e) {
  touch(e);
  const std::vector<std::size_t>& nodes = path_[e];
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) std::erase(users_[barBetween(nodes[k], nodes[k + 1])], e);
  path_[e].clear();
}

// The elements j != e, not done, whose paths use e's bar ("s_e in p_j"), by element index.
std::vector<std::size_t> PaperSteps::pathsThrough(std::size_t e) const {
  if (state_.location(e).stored) return {};
  std::vector<std::size_t> js;
  for (std::size_t j : users_[state_.location(e).id]) {
    if (j != e) js.push_back(j);
  }
  std::sort(js.begin(), js.end());
  return js;
}

// Whether every bar of e's path is present (and not e's own).
bool PaperSteps::pathPresent(std::size_t e) const {
  const std::vector<std::size_t>& nodes = path_[e];
  for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
    const std::size_t bar = barBetween(nodes[k], nodes[k + 1]);
    if (!state_.live().present(bar) || bar == state_.leavingBar(e)) return false;
  }
  return true;
}

// The part of line 7's condition that only changes with the bars of e's path and at its
// target's ends: its target then touches the structure and its path runs over present bars.
bool PaperSteps::mayAdvance(std::size_t e) const {
  const std::size_t leaving = state_.leavingBar(e);
  if (!state_.attachable(state_.target(e), leaving) || !pathPresent(e)) return false;
  const std::vector<std::size_t>& nodes = path_[e];
  return !(state_.degreeWithout(nodes.front(), leaving) == 0 && nodes.size() == 1);
}

// Line 7's condition, with the soundness the paper takes for granted: e may leave its place,
// its target then touches the structure, its path runs over present bars, and the structure
// stands once it is there (the structural rule, when attached). Empty when e qualifies, else
// why not.
std::string PaperSteps::unready(std::size_t e) const {
  if (!state_.location(e).stored) {
    if (const auto blocker = state_.detachBlocker(state_.location(e).id)) return *blocker;
  }
  const std::size_t leaving = state_.leavingBar(e);
  const std::size_t t = state_.target(e);
  if (!state_.attachable(t, leaving)) return "its target " + toString(graph().bar(t)) + " does not touch the structure";
  if (!pathPresent(e)) return "its path crosses a bar that is not there yet";
  const std::vector<std::size_t>& nodes = path_[e];
  if (state_.degreeWithout(nodes.front(), leaving) == 0 && nodes.size() == 1) return "its path starts at a bare node";
  if (const Breach b = state_.attachBreach(e, t)) return "attached at its target " + toString(graph().bar(t)) + ", " + state_.describeBreach(b);
  return {};
}

// Build from the bottom: the lowest target first, queued elements before others, then by index.
PaperSteps::Key PaperSteps::pickKey(std::size_t e) const {
  const Bar& t = graph().bar(state_.target(e));
  return {std::min(t.a.z, t.b.z), state_.location(e).stored ? 0 : 1, e};
}

std::string PaperSteps::describe(std::size_t e) const {
  const OrderState::Place& p = state_.location(e);
  return "element " + std::to_string(e) + " at " + (p.stored ? toString(graph().node(p.id)) : toString(graph().bar(p.id))) +
         " (" + std::string(toString(state_.typeOfElement(e))) + ")";
}

// One pass of the outer loop (lines 7-32); nullopt when something moved, else why nothing can.
// The candidates are tried in pickKey order; a select that failed may have exchanged targets, so
// the candidates are brought up to date before the next one is taken.
std::optional<std::string> PaperSteps::advanceOne() {
  sync();
  std::string lastFailure;
  std::optional<Key> after;
  for (;;) {
    const auto it = after ? ready_.upper_bound(*after) : ready_.begin();
    if (it == ready_.end()) break;
    after = *it;
    const std::size_t i = std::get<2>(*it);
    if (!unready(i).empty()) continue;
    const auto failure = select(i);
    if (!failure) return std::nullopt;
    if (lastFailure.empty()) lastFailure = *failure;
    sync();
  }
  if (!lastFailure.empty()) return "paper order: no element can advance; " + lastFailure;
  std::optional<std::pair<std::size_t, std::string>> firstRefusal;
  for (std::size_t e = 0; e < state_.elementCount() && !firstRefusal; ++e) {
    if (state_.done(e)) continue;
    if (std::string why = unready(e); !why.empty()) firstRefusal.emplace(e, std::move(why));
  }
  return "paper order: no element can advance: no element's target touches the structure through present bars" +
         (firstRefusal ? "; first blocking " + describe(firstRefusal->first) + ": " + firstRefusal->second : std::string());
}

// Lines 9-32 for a picked element i; nullopt when something moved.
std::optional<std::string> PaperSteps::select(std::size_t i) {
  for (std::size_t round = 0; round <= state_.elementCount(); ++round) {
    const std::vector<std::size_t> on = pathsThrough(i);
    if (on.empty() || state_.location(i).stored) {  // line 10
      if (const std::string why = unready(i); !why.empty()) return describe(i) + " cannot advance: " + why;
      moveAlong(i);
      return std::nullopt;
    }
    const auto same = std::find_if(on.begin(), on.end(),
                                   [&](std::size_t j) { return state_.typeOfElement(j) == state_.typeOfElement(i); });
    if (same != on.end()) {  // lines 18-22
      exchangeAndSplice(i, *same);
      i = *same;
      continue;
    }
    return advancePredecessor(on.front());  // lines 24-29
  }
  return "a cycle of exchanges through " + describe(i);
}

// Lines 19-21: i and j swap targets; i continues along j's path from i's bar, j goes along its
// own path up to i's bar, over it and then along i's path.
void PaperSteps::exchangeAndSplice(std::size_t i, std::size_t j) {
  const std::vector<std::size_t> pi = path_[i];
  const std::vector<std::size_t> pj = path_[j];
  const std::size_t bar = state_.location(i).id;
  std::size_t k = 0;  // pj[k] - pj[k + 1] is i's bar
  while (barBetween(pj[k], pj[k + 1]) != bar) ++k;
  planningLog().debug("paper order: element {} exchanges targets with {}", i, j);
  std::vector<std::size_t> newJ(pj.begin(), pj.begin() + static_cast<std::ptrdiff_t>(k + 1));
  if (pi.front() != pj[k]) newJ.push_back(pi.front());
  newJ.insert(newJ.end(), pi.begin() + 1, pi.end());
  std::vector<std::size_t> newI(pj.begin() + static_cast<std::ptrdiff_t>(k + 1), pj.end());
  state_.exchangeTargets(i, state_.target(j));
  ++exchanges_;
  setPath(i, std::move(newI));
  setPath(j, std::move(newJ));
}

// Line 11-13: i goes along its path to its target; its path is deleted.
void PaperSteps::moveAlong(std::size_t i) {
  const std::vector<std::size_t> nodes = path_[i];
  clearPath(i);
  state_.attach(i, state_.target(i), nodes);
}

// Lines 24-29: the deepest predecessor k of j (following "k's path runs over the previous
// one's bar" until an element on no other path) advances along its path: to its target when it
// can, else to the farthest node its path reaches over present bars, where it is queued.
std::optional<std::string> PaperSteps::advancePredecessor(std::size_t j) {
  std::vector<char> seen(state_.elementCount(), 0);
  std::size_t k = j;
  for (;;) {
    seen[k] = 1;
    const std::vector<std::size_t> before = pathsThrough(k);
    if (before.empty()) break;
    const auto next = std::find_if(before.begin(), before.end(), [&](std::size_t x) { return !seen[x]; });
    if (next == before.end()) return "the paths form a cycle through " + describe(k) + " and " + describe(before.front());
    k = *next;
  }
  if (unready(k).empty()) {
    moveAlong(k);
    return std::nullopt;
  }
  if (!state_.location(k).stored) {
    if (const auto blocker = state_.detachBlocker(state_.location(k).id)) {
      return "the deepest predecessor " + describe(k) + " cannot leave: " + *blocker;
    }
  }
  // The farthest node along k's path over present bars where k may wait: it keeps a bar once k
  // has left (and the structure stands with k stored there).
  const std::size_t leaving = state_.leavingBar(k);
  const std::vector<std::size_t>& nodes = path_[k];
  std::size_t reach = 0;
  while (reach + 1 < nodes.size()) {
    const std::size_t bar = barBetween(nodes[reach], nodes[reach + 1]);
    if (!state_.live().present(bar) || bar == leaving) break;
    ++reach;
  }
  while (!state_.canStore(k, nodes[reach])) {
    if (reach == 0) return "the deepest predecessor " + describe(k) + " has no node to wait at";
    --reach;
  }
  if (state_.location(k).stored && reach == 0) return "the queued " + describe(k) + " cannot advance: " + unready(k);
  std::vector<std::size_t> travelled(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(reach + 1));
  std::vector<std::size_t> rest(nodes.begin() + static_cast<std::ptrdiff_t>(reach), nodes.end());
  planningLog().debug("paper order: element {} queued at {}", k, toString(graph().node(nodes[reach])));
  clearPath(k);
  state_.store(k, nodes[reach], travelled);
  setPath(k, std::move(rest));
  return std::nullopt;
}

}  // namespace trussmorph::planning
