#include "experiments/commands.hpp"
#include "planning/errors.hpp"
namespace trussmorph::experiments {
int runGenerateCommand(const Args&, std::ostream&) { throw UsageError("in progress"); } }
