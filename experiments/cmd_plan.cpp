#include "experiments/commands.hpp"
#include "planning/errors.hpp"
namespace trussmorph::experiments {
int runPlanCommand(const Args&, std::ostream&) { throw UsageError("plan: in progress"); }
int runCheckCommand(const Args&, std::ostream&) { throw UsageError("check: in progress"); }
}
