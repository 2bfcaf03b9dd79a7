#include <optional>

#include "agents/trace.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "experiments/viewer/replay_data.hpp"
#include "experiments/viewer/replay_page.hpp"
#include "planning/plan_io.hpp"

namespace trussmorph::experiments {

int runViewCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "view PLAN [--trace TRACE.csv] -o replay.html [--title TEXT]";
  po::options_description options("view options");
  options.add_options()("plan", po::value<std::string>(), "the plan file (trussmorph plan -o)")(
      "trace", po::value<std::string>(), "a trace of the plan (trussmorph simulate --trace): trace mode")(
      "output,o", po::value<std::string>(), "the HTML file to write (atomically)")(
      "title", po::value<std::string>(), "the page's title (default: SOURCE -> TARGET, and K robots)");
  po::positional_options_description positional;
  positional.add("plan", 1);
  const auto vm = parseCommandLine(args, options, positional, synopsis, out);
  if (!vm) return 0;
  const std::string planPath = requiredArg(*vm, "plan", synopsis);
  if (!vm->count("output")) throw UsageError("missing -o replay.html (usage: trussmorph " + synopsis + ")");
  const std::string outputPath = (*vm)["output"].as<std::string>();

  const planning::Plan plan = planning::readPlan(planPath);
  std::optional<agents::Trace> trace;
  std::string tracePath;
  if (vm->count("trace")) {
    tracePath = (*vm)["trace"].as<std::string>();
    trace = agents::readTraceFile(tracePath);
  }
  const agents::Trace* traceOrNull = trace ? &*trace : nullptr;
  viewer::checkReplayInputs(plan, traceOrNull, planPath, tracePath);

  std::string title = plan.source.name + " -> " + plan.target.name;
  if (vm->count("title")) title = (*vm)["title"].as<std::string>();
  const std::string html = viewer::replayPage(viewer::replayDataJson(plan, traceOrNull, title), title);
  core::writeFileAtomically(outputPath, html);
  out << outputPath << "\n";
  return 0;
}

}  // namespace trussmorph::experiments
