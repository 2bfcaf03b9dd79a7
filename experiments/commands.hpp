// The trussmorph subcommands; each takes its own arguments (after the command name) and stdout.
//   int status = runPlanCommand({"G1", "G2", "-o", "plan.json"}, std::cout);
//   Errors are thrown (trussmorph::Error) and turned into exit codes by runCli.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace trussmorph::experiments {

using Args = std::vector<std::string>;

int runPlanCommand(const Args& args, std::ostream& out);
int runCheckCommand(const Args& args, std::ostream& out);
int runAnalyseCommand(const Args& args, std::ostream& out);
int runGenerateCommand(const Args& args, std::ostream& out);
int runDemoCommand(const Args& args, std::ostream& out);
int runSweepCommand(const Args& args, std::ostream& out);
int runMergeCommand(const Args& args, std::ostream& out);
int runSimulateCommand(const Args& args, std::ostream& out);
int runCheckTraceCommand(const Args& args, std::ostream& out);
int runViewCommand(const Args& args, std::ostream& out);  // experiments/viewer/cmd_view.cpp

}  // namespace trussmorph::experiments
