// A reusable structural solver over a fixed set of possible members: the node numbering, the
// element matrices and the sparsity pattern (with its fill-reducing ordering and symbolic
// factorisation) are built once, so each solve of a subset only assembles and refactorises.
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

class StructureSolver {
 public:
  // Throws DataError on invalid parameters (see validate()) or a member whose ends coincide.
  StructureSolver(std::span<const Member> universe, const MechanicsParams& params, Model model);
  ~StructureSolver();
  StructureSolver(const StructureSolver&) = delete;
  StructureSolver& operator=(const StructureSolver&) = delete;

  // Analyses the members universe[i] for i in `present` (distinct) under their self-weight and
  // `loads`. Loads must sit at nodes of present members (DataError otherwise). Result members
  // are in the order of `present`.
  Analysis solve(std::span<const std::size_t> present, const LoadCase& loads);

  Model model() const;
  const MechanicsParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace trussmorph::mechanics
