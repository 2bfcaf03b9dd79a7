#include "planning/structural_check.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <map>
#include <memory>
#include <thread>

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

namespace {

// What rests on the lattice between two changes: the bars present (per universe index) and the
// stored elements (element -> node).
struct State {
  std::vector<char> present;
  std::map<std::size_t, Node> stored;
};

// Applies one change to `state`, refusing one that does not fit it; true when the change is a
// detach or an attach (a step to analyse).
bool apply(const Plan& plan, const std::vector<Bar>& universe, const StructuralChange& c, State& state) {
  if (c.element >= plan.source.bars.size()) throw DataError("change names element " + std::to_string(c.element) + ", which does not exist");
  switch (c.kind) {
    case ChangeKind::detach:
    case ChangeKind::attach: {
      const Bar* bar = std::get_if<Bar>(&c.at);
      if (!bar) throw DataError("a " + std::string(toString(c.kind)) + " names a node, not a bar");
      char& here = state.present[indexOf(universe, *bar)];
      const bool attach = c.kind == ChangeKind::attach;
      if (static_cast<bool>(here) == attach) {
        throw DataError("move " + std::to_string(c.move) + ": " + std::string(toString(c.kind)) + " at " + toString(*bar) +
                        (attach ? ", which is occupied" : ", which is empty"));
      }
      here = attach ? 1 : 0;
      return true;
    }
    case ChangeKind::store: {
      const Node* node = std::get_if<Node>(&c.at);
      if (!node) throw DataError("move " + std::to_string(c.move) + ": a store names a bar, not a node");
      state.stored[c.element] = *node;
      return false;
    }
    case ChangeKind::retrieve:
      state.stored.erase(c.element);
      return false;
  }
  return false;
}

// A run of consecutive steps, solved on its own: it starts from `start`, the state analysed at
// its first step, which follows change `firstChange` (none for step 0); `bars` are the universe
// indices of the bars present at any of its steps (its solver's members), in increasing order.
struct Run {
  std::size_t firstStep = 0;
  std::size_t steps = 0;
  std::optional<std::size_t> firstChange;
  State start;
  std::vector<std::size_t> bars;
};

}  // namespace

StructuralReport checkStructural(const Plan& plan, std::span<const StructuralChange> changes,
                                 const mechanics::MechanicsParams& params, mechanics::Model model, SolveReuse reuse,
                                 unsigned threads, std::size_t runSteps) {
  const std::vector<Bar> universe = barUniverse(plan);
  const std::vector<mechanics::Member> members = toMembers(universe);

  // Every change is checked against the replayed state first, so that a bad one is reported the
  // same way whatever the runs.
  State initial{std::vector<char>(universe.size(), 0), {}};
  for (const Bar& b : plan.source.bars) initial.present[indexOf(universe, b)] = 1;
  std::size_t stepCount = 1;
  {
    State replayed = initial;
    for (const StructuralChange& c : changes) stepCount += apply(plan, universe, c, replayed) ? 1 : 0;
  }
  const std::size_t perRun = std::max<std::size_t>(runSteps, 1);
  const std::size_t runCount = std::clamp<std::size_t>((stepCount + perRun - 1) / perRun, 1, stepCount);
  std::vector<Run> runs(runCount);
  {
    State replayed = initial;
    std::size_t step = 0;
    std::size_t next = 0;  // the run whose first step comes next
    std::vector<char> used;  // the bars present at some step of the run under way
    auto begin = [&](std::optional<std::size_t> change) {
      while (next < runCount && step == next * stepCount / runCount) {
        Run& r = runs[next];
        r.firstStep = step;
        r.steps = (next + 1) * stepCount / runCount - step;
        r.firstChange = change;
        r.start = replayed;
        used = replayed.present;
        ++next;
      }
    };
    auto end = [&] {
      Run& r = runs[next - 1];
      for (std::size_t i = 0; i < used.size(); ++i) {
        if (used[i]) r.bars.push_back(i);
      }
    };
    begin(std::nullopt);
    for (std::size_t i = 0; i < changes.size(); ++i) {
      if (!apply(plan, universe, changes[i], replayed)) continue;
      ++step;
      if (next < runCount && step == next * stepCount / runCount) end();
      begin(i);
      if (changes[i].kind == ChangeKind::attach) used[indexOf(universe, std::get<Bar>(changes[i].at))] = 1;
    }
    end();
  }

  std::vector<StructuralStep> steps(stepCount);
  auto solveRun = [&](Run& run) {
    std::vector<mechanics::Member> runMembers;
    runMembers.reserve(run.bars.size());
    for (const std::size_t i : run.bars) runMembers.push_back(members[i]);
    std::unique_ptr<mechanics::StructureSolver> shared;
    if (reuse != SolveReuse::scratch) {
      shared = std::make_unique<mechanics::StructureSolver>(
          runMembers, params, model,
          reuse == SolveReuse::update ? mechanics::Factorisation::update : mechanics::Factorisation::refactor);
    }
    State& state = run.start;
    auto analyseNow = [&](std::size_t step, const StructuralChange* change) {
      std::vector<std::size_t> indices;  // into run.bars
      for (std::size_t k = 0; k < run.bars.size(); ++k) {
        if (state.present[run.bars[k]]) indices.push_back(k);
      }
      mechanics::LoadCase loads = change ? change->robots : mechanics::LoadCase{};
      for (const auto& [element, node] : state.stored) {
        loads.masses.push_back({toPoint(node), params.barMassKg(static_cast<int>(typeOf(plan.source.bars[element])))});
      }
      mechanics::Analysis a;
      if (shared) {
        a = shared->solve(indices, loads);
      } else {
        std::vector<mechanics::Member> now;
        for (const std::size_t k : indices) now.push_back(runMembers[k]);
        a = mechanics::analyse(now, loads, params, model);
      }
      StructuralStep& s = steps[step];
      s.step = step;
      if (change) {
        s.move = change->move;
        s.event = change->kind;
      }
      s.bars = indices.size();
      s.mechanism = a.mechanism;
      for (const mechanics::Point& p : a.modeNodes) s.modeNodes.push_back(toNode(p));
      s.maxUtilisation = a.maxUtilisation;
      if (a.worstMember) s.worstBar = universe[run.bars[indices[*a.worstMember]]];
      s.maxDeflectionM = a.maxDeflectionM;
    };
    std::size_t step = run.firstStep;
    analyseNow(step, run.firstChange ? &changes[*run.firstChange] : nullptr);
    for (std::size_t i = run.firstChange ? *run.firstChange + 1 : 0; i < changes.size() && step + 1 < run.firstStep + run.steps; ++i) {
      if (apply(plan, universe, changes[i], state)) analyseNow(++step, &changes[i]);
    }
  };
  // The runs are independent: `threads` workers take them in turn, and the steps are the same
  // whichever worker solves which run.
  std::vector<std::exception_ptr> failures(runCount);
  std::atomic<std::size_t> nextRun{0};
  auto worker = [&] {
    for (std::size_t r = nextRun++; r < runCount; r = nextRun++) {
      try {
        solveRun(runs[r]);
      } catch (...) {
        failures[r] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < std::min<std::size_t>(std::max(threads, 1u), runCount); ++t) helpers.emplace_back(worker);
  worker();
  for (std::thread& t : helpers) t.join();
  for (const std::exception_ptr& e : failures) {
    if (e) std::rethrow_exception(e);
  }

  StructuralReport report;
  report.steps = std::move(steps);
  for (const StructuralStep& s : report.steps) {
    if (s.mechanism) ++report.mechanisms;
    if (!s.mechanism && s.maxUtilisation > 1) ++report.overLimit;
    if (!s.mechanism) report.maxUtilisation = std::max(report.maxUtilisation, s.maxUtilisation);
    if (!report.firstUnsound && (s.mechanism || s.maxUtilisation > 1)) report.firstUnsound = s.step;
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
