#include "mechanics/analysis.hpp"

#include <numeric>

#include "mechanics/structure_solver.hpp"

namespace trussmorph::mechanics {

Analysis analyse(std::span<const Member> members, const LoadCase& loads, const MechanicsParams& params, Model model) {
  StructureSolver solver(members, params, model);
  std::vector<std::size_t> all(members.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  return solver.solve(all, loads);
}

}  // namespace trussmorph::mechanics
