#include <iostream>

#include "core/errors.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "experiments/plan_report.hpp"
#include "planning/check_plan.hpp"
#include "planning/plan_io.hpp"
#include "planning/matchers.hpp"
#include "planning/planner.hpp"
#include "planning/structure_ref.hpp"

namespace trussmorph::experiments {

int runPlanCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "plan SOURCE TARGET [-o PLAN.json] [--matcher " + core::joinedNames(planning::matchers(), "|") + "]";
  po::options_description options("plan options");
  options.add_options()("source", po::value<std::string>(), ("source structure: " + planning::structureRefGrammar()).c_str())(
      "target", po::value<std::string>(), "target structure, the same forms")(
      "output,o", po::value<std::string>(), "write the plan file here")(
      "matcher", po::value<std::string>()->default_value(std::string(planning::defaultMatcher().name)),
      ("matcher: " + core::described(planning::matchers())).c_str());
  po::positional_options_description positional;
  positional.add("source", 1).add("target", 1);
  const auto vm = parseCommandLine(args, options, positional, synopsis, out);
  if (!vm) return 0;
  const std::string sourceName = requiredArg(*vm, "source", synopsis);
  const std::string targetName = requiredArg(*vm, "target", synopsis);
  const std::string matcherName = (*vm)["matcher"].as<std::string>();
  const planning::MatcherEntry* matcher = planning::findMatcher(matcherName);
  if (!matcher) throw UsageError("--matcher: expected " + core::alternatives(planning::matchers()) + ", got '" + matcherName + "'");
  const planning::Structure source = structureArg(sourceName, "source");
  const planning::Structure target = structureArg(targetName, "target");
  const planning::PlanOutcome outcome = planning::plan(source, target, planning::PlanOptions{matcher});
  if (outcome.status != planning::PlanStatus::ok) {
    std::cerr << "trussmorph plan: " << source.name << " -> " << target.name << ": " << outcome.reason << "\n";
    return 1;
  }
  printPlanSummary(out, outcome.plan, &outcome.stats);
  if (vm->count("output")) {
    const std::string path = (*vm)["output"].as<std::string>();
    planning::writePlan(outcome.plan, path);
    out << "wrote       " << path << "\n";
  }
  return 0;
}

int runCheckCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "check PLAN.json";
  po::options_description options("check options");
  options.add_options()("plan", po::value<std::string>(), "the plan file to replay");
  po::positional_options_description positional;
  positional.add("plan", 1);
  const auto vm = parseCommandLine(args, options, positional, synopsis, out);
  if (!vm) return 0;
  const std::string path = requiredArg(*vm, "plan", synopsis);
  const planning::Plan plan = planning::readPlan(path);
  const planning::PlanCheck check = planning::checkPlan(plan);
  if (!check.ok) {
    out << path << ": invalid: " << check.violation << "\n";
    return 1;
  }
  out << path << ": ok (" << plan.moves.size() << " moves replayed, every invariant holds)\n";
  printPlanSummary(out, plan, nullptr);
  return 0;
}

}  // namespace trussmorph::experiments
