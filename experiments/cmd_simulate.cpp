#include <chrono>
#include <iostream>
#include <sstream>

#include "agents/dispatch_policies.hpp"
#include "agents/executor.hpp"
#include "agents/summary.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/parse_integer.hpp"
#include "core/text_io.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "planning/check_plan.hpp"
#include "planning/plan_io.hpp"
#include "planning/planner.hpp"
#include "planning/structure_ref.hpp"

namespace trussmorph::experiments {

namespace {

std::string synopsis() {
  return "simulate (PLAN | SOURCE TARGET) --robots K [--policy " + core::joinedNames(agents::dispatchPolicies(), "|") +
         "] [--timing FILE] [--set KEY=VALUE]... [--starts FILE] [--seed N] [--trace trace.csv] [--json] [--check] "
         "[--print-timing]";
}

template <typename T>
T integerOption(const po::variables_map& vm, const std::string& name) {
  return core::parseInteger<T>(vm[name].as<std::string>(), "--" + name);
}

planning::Plan planFrom(const std::vector<std::string>& inputs) {
  if (inputs.size() == 1) return planning::readCheckedPlan(inputs.front());
  if (inputs.size() != 2) throw UsageError("expected a plan file or SOURCE TARGET (usage: trussmorph " + synopsis() + ")");
  const planning::Structure source = structureArg(inputs[0], "source");
  const planning::Structure target = structureArg(inputs[1], "target");
  planning::PlanOutcome outcome = planning::plan(source, target);
  if (outcome.status != planning::PlanStatus::ok) {
    throw DataError(source.name + " -> " + target.name + ": no valid plan: " + outcome.reason);
  }
  return std::move(outcome.plan);
}

}  // namespace

int runSimulateCommand(const Args& args, std::ostream& out) {
  po::options_description options("simulate options");
  options.add_options()("input", po::value<std::vector<std::string>>(), ("a plan file, or SOURCE TARGET (positional), each " + planning::structureRefGrammar()).c_str())(
      "robots,k", po::value<std::string>()->default_value("1"), "number of hinge robots K (>= 1)")(
      "policy", po::value<std::string>()->default_value(std::string(agents::defaultDispatchPolicy().name)),
      ("dispatch policy: " + core::described(agents::dispatchPolicies())).c_str())(
      "print-timing", "print the effective timing parameters in INI syntax and exit")(
      "starts", po::value<std::string>(), "start positions: one line per robot, 'depot' or a ground bar (x,y,z)-(x,y,z)")(
      "seed", po::value<std::string>()->default_value("0"), "seed for the start spread and ties between robots")(
      "trace", po::value<std::string>(), "write the trace CSV here")(
      "json", "print the summary as one JSON object")(
      "check", "re-check the rules at every structural change")(
      "max-events", po::value<std::string>()->default_value("0"), "hard cap on simulated events (0: from the plan size)");
  addTimingOptions(options);
  po::positional_options_description positional;
  positional.add("input", 2);
  const auto vm = parseCommandLine(args, options, positional, synopsis(), out);
  if (!vm) return 0;

  agents::SimOptions sim;
  sim.timing = timingArgs(*vm);
  if (vm->count("print-timing")) {
    out << agents::timingToIni(sim.timing);
    return 0;
  }
  if (!vm->count("input")) throw UsageError("missing PLAN or SOURCE TARGET (usage: trussmorph " + synopsis() + ")");
  sim.robots = integerOption<int>(*vm, "robots");
  agents::checkRobotCount(sim.robots);
  const std::string policyName = (*vm)["policy"].as<std::string>();
  sim.policy = agents::findDispatchPolicy(policyName);
  if (!sim.policy) {
    throw UsageError("--policy: expected " + core::alternatives(agents::dispatchPolicies()) + ", got '" + policyName + "'");
  }
  sim.seed = integerOption<std::uint64_t>(*vm, "seed");
  sim.maxEvents = integerOption<std::uint64_t>(*vm, "max-events");
  sim.check = vm->count("check") > 0;
  const planning::Plan plan = planFrom((*vm)["input"].as<std::vector<std::string>>());
  if (vm->count("starts")) {
    const std::string path = (*vm)["starts"].as<std::string>();
    sim.starts = agents::readStartPositions(core::readTextFile(path, agents::kMaxStartFileBytes), path, plan.source, sim.robots);
  }

  const auto wallStart = std::chrono::steady_clock::now();
  const agents::SimResult result = agents::simulate(plan, sim);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  if (vm->count("trace")) core::writeFileAtomically((*vm)["trace"].as<std::string>(), agents::traceCsv(result.trace));

  const agents::SimSummary summary = agents::summarize(result, sim, plan.moves.size());
  if (vm->count("json")) {
    nlohmann::json doc = agents::toJson(summary);
    doc["wall_time_s"] = wall;
    out << doc.dump() << "\n";
  } else {
    agents::printSummary(summary, out);
    out << "wall time   " << wall << " s\n";
  }
  if (result.status != agents::SimStatus::completed) {
    std::cerr << "trussmorph simulate: " << agents::toString(result.status) << ": " << result.reason << "\n";
    return 1;
  }
  return 0;
}

}  // namespace trussmorph::experiments
