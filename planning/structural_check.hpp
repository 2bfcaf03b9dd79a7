// The structural check of a plan: analyses the truss after every detach and attach (self-weight,
// stored elements, and the robots' weights where the caller knows them) with one reused solver.
//   StructuralReport r = checkStructural(plan, planChanges(plan), params, mechanics::Model::frame);
//   if (r.mechanisms || r.overLimit) std::cerr << "step " << r.steps[*r.worstStep].step;
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "mechanics/analysis.hpp"
#include "mechanics/model.hpp"
#include "mechanics/parameters.hpp"
#include "planning/plan.hpp"

namespace trussmorph::planning {

enum class ChangeKind { detach, attach, store, retrieve };
std::string_view toString(ChangeKind kind);

// One change of the structure or of what rests on it, in execution order. `robots` are the
// loads of the robots at that moment (empty when unknown): their masses and what they carry.
struct StructuralChange {
  std::size_t move = 0;
  ChangeKind kind = ChangeKind::detach;
  std::size_t element = 0;
  Location at;
  mechanics::LoadCase robots;
};

// The plan's own order: per move its detach (or retrieve) then its attach (or store), no robots.
std::vector<StructuralChange> planChanges(const Plan& plan);

// The state after one detach or attach (step 0: the source before any move).
struct StructuralStep {
  std::size_t step = 0;
  std::optional<std::size_t> move;       // none for step 0
  std::optional<ChangeKind> event;       // detach or attach; none for step 0
  std::size_t bars = 0;
  bool mechanism = false;
  std::vector<Node> modeNodes;           // when mechanism
  double maxUtilisation = 0;
  std::optional<Bar> worstBar;
  double maxDeflectionM = 0;
};

struct StructuralReport {
  std::vector<StructuralStep> steps;
  std::optional<std::size_t> worstStep;  // index into steps: the first mechanism, else the first of the largest utilisation (to 1e-9)
  std::optional<std::size_t> firstUnsound;  // the first step with a mechanism or a utilisation > 1
  std::size_t mechanisms = 0;            // steps with a mechanism
  std::size_t overLimit = 0;             // steps with max utilisation > 1
  double maxUtilisation = 0;             // over the steps without a mechanism
};

// How each step is solved: `update` keeps one solver over every bar the plan occupies (node
// numbering, element matrices, dof order and symbolic factorisation built once) and changes its
// factorisation by rank-one updates from step to step; `refactor` keeps the solver but
// factorises every step afresh; `scratch` builds everything again per step. The bench and the
// tests compare the three.
enum class SolveReuse { update, refactor, scratch };

// Throws DataError when a change does not fit the replayed state (use checkPlan first).
// The steps are cut into runs of about `runSteps` consecutive steps, each solved by its own solver
// over the bars present at some step of the run, from a fresh factorisation at its first step;
// `threads` runs are solved at once. The report depends on the runs, not on the threads: the same
// byte for byte whatever the thread count, and up to round-off (and which mode of a mechanism is
// named) for another run length.
StructuralReport checkStructural(const Plan& plan, std::span<const StructuralChange> changes,
                                 const mechanics::MechanicsParams& params, mechanics::Model model,
                                 SolveReuse reuse = SolveReuse::update, unsigned threads = 1,
                                 std::size_t runSteps = 500);

}  // namespace trussmorph::planning
