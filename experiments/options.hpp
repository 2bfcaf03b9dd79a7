// Shared option handling for subcommands: --help, --log-level, positional arguments.
//   po::options_description opts("plan options"); opts.add_options()("output,o", ...);
//   auto vm = parseCommandLine(args, opts, positional, "plan SOURCE TARGET", out);  // nullopt: help shown
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include <boost/program_options.hpp>

#include "agents/hinge_timing.hpp"
#include "experiments/commands.hpp"
#include "planning/structure.hpp"

namespace trussmorph::experiments {

namespace po = boost::program_options;

// Adds --help and --log-level, parses, applies the log level (SPDLOG_LEVEL is read first, the
// option wins). Returns nullopt after printing help to `out`. Throws UsageError on bad usage.
std::optional<po::variables_map> parseCommandLine(const Args& args, po::options_description options,
                                                  const po::positional_options_description& positional,
                                                  const std::string& synopsis, std::ostream& out);

// The structure a command-line reference names (planning/structure_ref.hpp); a malformed
// reference is a UsageError naming `what`, an unreadable or malformed file as loadStructure.
planning::Structure structureArg(const std::string& ref, const std::string& what);

// The value of a required positional argument, or UsageError naming it.
std::string requiredArg(const po::variables_map& vm, const std::string& name, const std::string& synopsis);

// --timing FILE and --set KEY=VALUE (repeatable), and the timing they give over the defaults:
// DataError on a bad file or value, UsageError on a --set without '='.
void addTimingOptions(po::options_description& options);
agents::HingeTiming timingArgs(const po::variables_map& vm);

}  // namespace trussmorph::experiments
