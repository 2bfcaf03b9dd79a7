// The structural options shared by analyse, check --structural and plan --structural:
// --model, --mechanics FILE, --set KEY=VALUE, --print-mechanics.
//   addMechanicsOptions(options);   ...parse...   MechanicsChoice m = mechanicsFrom(vm);
//   if (vm.count("print-mechanics")) out << mechanics::mechanicsToIni(m.params);
#pragma once

#include "experiments/options.hpp"
#include "mechanics/model.hpp"
#include "mechanics/parameters.hpp"

namespace trussmorph::experiments {

void addMechanicsOptions(po::options_description& options);

struct MechanicsChoice {
  mechanics::MechanicsParams params;
  mechanics::Model model = mechanics::Model::frame;
};

// Reads the file (DataError naming it and the key on a bad value, MissingInputError when absent),
// then applies each --set in order; UsageError on an unknown --model.
MechanicsChoice mechanicsFrom(const po::variables_map& vm);

}  // namespace trussmorph::experiments
