#include "agents/check_trace.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "planning/check_plan.hpp"

namespace trussmorph::experiments {

int runCheckTraceCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "check-trace TRACE.csv PLAN.json [--timing FILE] [--set KEY=VALUE]...";
  po::options_description options("check-trace options");
  options.add_options()("trace", po::value<std::string>(), "the trace CSV written by simulate --trace")(
      "plan", po::value<std::string>(), "the plan file the trace executes");
  addTimingOptions(options);
  po::positional_options_description positional;
  positional.add("trace", 1).add("plan", 1);
  const auto vm = parseCommandLine(args, options, positional, synopsis, out);
  if (!vm) return 0;
  const std::string tracePath = requiredArg(*vm, "trace", synopsis);
  const std::string planPath = requiredArg(*vm, "plan", synopsis);
  const agents::HingeTiming timing = timingArgs(*vm);
  agents::validate(timing, "timing");
  const planning::Plan plan = planning::readCheckedPlan(planPath);
  const agents::Trace trace = agents::readTraceFile(tracePath);
  const agents::TraceCheck check = agents::checkTrace(trace, plan, timing);
  if (!check.ok) {
    out << tracePath << ": violation: " << check.violation << "\n";
    return 1;
  }
  out << tracePath << ": ok (" << trace.size() << " rows, " << check.robots << " robot(s), " << check.loadedHops
      << " loaded element hops, makespan " << check.makespan << " s)\n";
  return 0;
}

}  // namespace trussmorph::experiments
