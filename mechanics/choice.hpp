// Which structural analysis to run: the model and its parameters, as a command's options give them.
//   MechanicsChoice c{MechanicsParams{}, Model::pin};
//   Analysis a = analyse(members, loads, c.params, c.model);
#pragma once

#include "mechanics/model.hpp"
#include "mechanics/parameters.hpp"

namespace trussmorph::mechanics {

struct MechanicsChoice {
  MechanicsParams params;
  Model model = Model::frame;
};

}  // namespace trussmorph::mechanics
