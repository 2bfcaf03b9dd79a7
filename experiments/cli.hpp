// The `trussmorph` command line: dispatches to a subcommand and maps errors to sysexits codes.
//   int code = runCli({"plan", "G1", "G2"}, std::cout, std::cerr);
//   // 0 ok, 1 expected failure (infeasible...), 64 usage, 65 bad data, 66 missing input, 70 internal
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace trussmorph::experiments {

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace trussmorph::experiments
