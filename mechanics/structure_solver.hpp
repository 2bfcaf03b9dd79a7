// A reusable structural solver over a fixed set of possible members: the node numbering, the
// element matrices and the sparsity pattern (with its fill-reducing ordering and symbolic
// factorisation) are built once; each solve of a subset changes the last factorisation by
// rank-one updates for the members that came and went, or refactorises.
//   StructureSolver solver(allBars, params, Model::frame);
//   Analysis a = solver.solve(presentIndices, loads);    // indices into allBars
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "mechanics/analysis.hpp"
#include "mechanics/model.hpp"
#include "mechanics/parameters.hpp"

namespace trussmorph::mechanics {

// How solve() gets the factorisation of a new subset: `update` changes the last sound one by
// rank-one updates (afresh every few hundred solves, after a large change, or when the updated
// solve drifts from equilibrium); `refactor` factorises every subset afresh on the kept pattern.
enum class Factorisation { update, refactor };

class StructureSolver {
 public:
  // Throws DataError on invalid parameters (see validate()) or a member whose ends coincide.
  StructureSolver(std::span<const Member> universe, const MechanicsParams& params, Model model,
                  Factorisation factorisation = Factorisation::update);
  ~StructureSolver();
  StructureSolver(const StructureSolver&) = delete;
  StructureSolver& operator=(const StructureSolver&) = delete;

  // Analyses the members universe[i] for i in `present` (distinct) under their self-weight and
  // `loads`. Loads must sit at nodes of present members (DataError otherwise). Result members
  // are in the order of `present`.
  Analysis solve(std::span<const std::size_t> present, const LoadCase& loads);

  // How many times solve() factorised a matrix afresh (the first solve, refreshes, fallbacks).
  std::size_t factorisations() const;

  Model model() const;
  const MechanicsParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trussmorph::mechanics
