#include "planning/structural_check.hpp"

#include <algorithm>
#include <map>
#include <memory>

#include "core/errors.hpp"
#include "mechanics/structure_solver.hpp"
#include "planning/structural_members.hpp"

namespace trussmorph::planning {

namespace {

// Every bar location the plan occupies at some point, sorted; the solver's universe.
std::vector<Bar> barUniverse(const Plan& plan) {
  std::vector<Bar> bars = plan.source.bars;
  for (const Move& m : plan.moves) {
    if (const Bar* to = std::get_if<Bar>(&m.to)) bars.push_back(*to);
  }
  std::sort(bars.begin(), bars.end());
  bars.erase(std::unique(bars.begin(), bars.end()), bars.end());
  return bars;
}

std::size_t indexOf(const std::vector<Bar>& sorted, const Bar& bar) {
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), bar);
  if (it == sorted.end() || *it != bar) throw DataError("bar " + toString(bar) + " is not a bar of the plan");
  return static_cast<std::size_t>(it - sorted.begin());
}

}  // namespace

std::string_view toString(ChangeKind kind) {
  switch (kind) {
    case ChangeKind::detach: return "detach";
    case ChangeKind::attach: return "attach";
    case ChangeKind::store: return "store";
    case ChangeKind::retrieve: return "retrieve";
  }
  return "?";
}

std::vector<StructuralChange> planChanges(const Plan& plan) {
  std::vector<StructuralChange> out;
  out.reserve(2 * plan.moves.size());
  for (std::size_t i = 0; i < plan.moves.size(); ++i) {
    const Move& m = plan.moves[i];
    const bool fromBar = std::holds_alternative<Bar>(m.from);
    const bool toBar = std::holds_alternative<Bar>(m.to);
    out.push_back({i, fromBar ? ChangeKind::detach : ChangeKind::retrieve, m.element, m.from, {}});
    out.push_back({i, toBar ? ChangeKind::attach : ChangeKind::store, m.element, m.to, {}});
  }
  return out;
}

StructuralReport checkStructural(const Plan& plan, std::span<const StructuralChange> changes,
                                 const mechanics::MechanicsParams& params, mechanics::Model model, SolveReuse reuse) {
  const std::vector<Bar> universe = barUniverse(plan);
  const std::vector<mechanics::Member> members = toMembers(universe);
  std::unique_ptr<mechanics::StructureSolver> shared;
  if (reuse != SolveReuse::scratch) {
    shared = std::make_unique<mechanics::StructureSolver>(
        members, params, model,
        reuse == SolveReuse::update ? mechanics::Factorisation::update : mechanics::Factorisation::refactor);
  }

  std::vector<char> present(universe.size(), 0);
  for (const Bar& b : plan.source.bars) present[indexOf(universe, b)] = 1;
  std::map<std::size_t, Node> stored;  // element -> node

  StructuralReport report;
  auto analyseNow = [&](std::optional<std::size_t> move, std::optional<ChangeKind> event, const mechanics::LoadCase& robots) {
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < universe.size(); ++i) {
      if (present[i]) indices.push_back(i);
    }
    mechanics::LoadCase loads = robots;
    for (const auto& [element, node] : stored) {
      loads.masses.push_back({toPoint(node), params.barMassKg(static_cast<int>(typeOf(plan.source.bars[element])))});
    }
    mechanics::Analysis a;
    if (shared) {
      a = shared->solve(indices, loads);
    } else {
      std::vector<mechanics::Member> now;
      for (const std::size_t i : indices) now.push_back(members[i]);
      a = mechanics::analyse(now, loads, params, model);
    }
    StructuralStep s;
    s.step = report.steps.size();
    s.move = move;
    s.event = event;
    s.bars = indices.size();
    s.mechanism = a.mechanism;
    for (const mechanics::Point& p : a.modeNodes) s.modeNodes.push_back(toNode(p));
    s.maxUtilisation = a.maxUtilisation;
    if (a.worstMember) s.worstBar = universe[indices[*a.worstMember]];
    s.maxDeflectionM = a.maxDeflectionM;
    if (s.mechanism) ++report.mechanisms;
    if (!s.mechanism && s.maxUtilisation > 1) ++report.overLimit;
    if (!s.mechanism) report.maxUtilisation = std::max(report.maxUtilisation, s.maxUtilisation);
    if (!report.firstUnsound && (s.mechanism || s.maxUtilisation > 1)) report.firstUnsound = s.step;
    report.steps.push_back(std::move(s));
  };

  analyseNow(std::nullopt, std::nullopt, {});
  for (const StructuralChange& c : changes) {
    if (c.element >= plan.source.bars.size()) throw DataError("change names element " + std::to_string(c.element) + ", which does not exist");
    switch (c.kind) {
      case ChangeKind::detach:
      case ChangeKind::attach: {
        const Bar* bar = std::get_if<Bar>(&c.at);
        if (!bar) throw DataError("a " + std::string(toString(c.kind)) + " names a node, not a bar");
        char& here = present[indexOf(universe, *bar)];
        const bool attach = c.kind == ChangeKind::attach;
        if (static_cast<bool>(here) == attach) {
          throw DataError("move " + std::to_string(c.move) + ": " + std::string(toString(c.kind)) + " at " + toString(*bar) +
                          (attach ? ", which is occupied" : ", which is empty"));
        }
        here = attach ? 1 : 0;
        analyseNow(c.move, c.kind, c.robots);
        break;
      }
      case ChangeKind::store: {
        const Node* node = std::get_if<Node>(&c.at);
        if (!node) throw DataError("move " + std::to_string(c.move) + ": a store names a bar, not a node");
        stored[c.element] = *node;
        break;
      }
      case ChangeKind::retrieve:
        stored.erase(c.element);
        break;
    }
  }
  // The worst step: the first mechanism, else the first within 1e-9 (relative) of the largest
  // utilisation, so that round-off between ways of solving does not pick another of equal steps.
  for (const StructuralStep& s : report.steps) {
    if (s.mechanism) {
      report.worstStep = s.step;
      break;
    }
  }
  for (std::size_t i = 0; i < report.steps.size() && !report.worstStep; ++i) {
    if (report.steps[i].maxUtilisation >= report.maxUtilisation * (1 - 1e-9)) report.worstStep = i;
  }
  return report;
}

}  // namespace trussmorph::planning
