// The structural options shared by analyse, check --structural and plan --structural:
// --model, --mechanics FILE, --set KEY=VALUE, --print-mechanics.
//   addMechanicsOptions(options);   ...parse...   mechanics::MechanicsChoice m = mechanicsFrom(vm);
//   if (vm.count("print-mechanics")) out << mechanics::mechanicsToIni(m.params);
#pragma once

#include "experiments/options.hpp"
#include "mechanics/choice.hpp"

namespace trussmorph::experiments {

void addMechanicsOptions(po::options_description& options);

// Reads the file (DataError naming it and the key on a bad value, MissingInputError when absent),
// then applies each --set in order; UsageError on an unknown --model.
mechanics::MechanicsChoice mechanicsFrom(const po::variables_map& vm);

}  // namespace trussmorph::experiments
