#include "experiments/commands.hpp"
#include "planning/errors.hpp"
namespace trussmorph::experiments {
int runDemoCommand(const Args&, std::ostream&) { throw UsageError("in progress"); } }
