// The rule "it stands": a structure free of mechanisms whose every bar stays within its limits
// (utilisation ≤ 1) under its self-weight and the weight of the elements stored on it (#14). A
// LiveStructure given one asks it after its topological rules, so everything that asks the live
// structure (the move order under `plan --structural`) obeys it.
//   StructuralRule rule(universeBars, MechanicsParams{}, mechanics::Model::frame);
//   live.setStructuralRule(&rule);   // live.check() can now answer mechanism or overloaded
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "mechanics/choice.hpp"
#include "mechanics/structure_solver.hpp"
#include "planning/lattice.hpp"

namespace trussmorph::planning {

class StructuralRule {
 public:
  struct Verdict {
    enum class Kind { stands, mechanism, overloaded };
    Kind kind = Kind::stands;
    std::optional<Node> node;       // mechanism: the first node (in coordinate order) of its zero-energy mode
    std::size_t bar = 0;            // overloaded: the bar with the largest utilisation
    double utilisation = 0;         // the largest utilisation (0 on a mechanism)
  };
  // A stored element: where it rests and its type (its mass).
  struct Stored {
    Node node;
    BarType type = BarType::side;
  };

  // `bars` is the universe the ids of judge() index. Throws DataError on invalid parameters.
  StructuralRule(std::span<const Bar> bars, const mechanics::MechanicsChoice& choice);

  // The verdict on the bars `present` (distinct ids into the universe) carrying the `stored`
  // elements, which must rest on nodes of present bars.
  Verdict judge(std::span<const std::size_t> present, std::span<const Stored> stored);

  // How many analyses judge() has run (a repeated question is answered from the last one).
  std::size_t analyses() const { return analyses_; }

 private:
  std::vector<Bar> bars_;
  const mechanics::MechanicsParams params_;
  mechanics::StructureSolver solver_;
  std::vector<std::size_t> lastPresent_;
  std::vector<Stored> lastStored_;
  std::optional<Verdict> last_;
  std::size_t analyses_ = 0;
};

}  // namespace trussmorph::planning
