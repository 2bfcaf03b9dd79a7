#include <iostream>
#include <optional>

#include "agents/structural_loads.hpp"
#include "agents/trace.hpp"
#include "core/atomic_file.hpp"
#include "core/csv.hpp"
#include "core/errors.hpp"
#include "experiments/commands.hpp"
#include "experiments/mechanics_options.hpp"
#include "experiments/options.hpp"
#include "experiments/plan_report.hpp"
#include "planning/check_plan.hpp"
#include "planning/plan_io.hpp"
#include "planning/matchers.hpp"
#include "planning/move_orders.hpp"
#include "planning/planner.hpp"
#include "planning/structural_check.hpp"
#include "planning/structure_ref.hpp"

namespace trussmorph::experiments {

namespace {

std::string stepsCsv(const planning::StructuralReport& r) {
  std::string out = "step,move,event,bars,mechanism,max_utilisation,worst_bar,max_deflection_m\n";
  for (const planning::StructuralStep& s : r.steps) {
    out += core::csvRecord({std::to_string(s.step), s.move ? std::to_string(*s.move) : "",
                      s.event ? std::string(planning::toString(*s.event)) : "start", std::to_string(s.bars),
                      s.mechanism ? "1" : "0", s.mechanism ? "" : core::csvDouble(s.maxUtilisation),
                      s.worstBar && !s.mechanism ? planning::toString(*s.worstBar) : "",
                      s.mechanism ? "" : core::csvDouble(s.maxDeflectionM)});
  }
  return out;
}

std::string describeStep(const planning::StructuralStep& s) {
  std::string text = "step " + std::to_string(s.step);
  if (s.move) text += " (move " + std::to_string(*s.move) + ", " + std::string(planning::toString(*s.event)) + ")";
  if (s.mechanism) {
    text += ": mechanism, a zero-energy mode moves";
    for (std::size_t i = 0; i < s.modeNodes.size() && i < 8; ++i) {
      text += ' ';
      text += planning::toString(s.modeNodes[i]);
    }
    if (s.modeNodes.size() > 8) text += " ... (" + std::to_string(s.modeNodes.size()) + " nodes)";
    return text;
  }
  text += ": utilisation " + core::csvDouble(s.maxUtilisation);
  if (s.worstBar) text += " at bar " + planning::toString(*s.worstBar);
  return text;
}

// Threads of a structural check (check --structural, and plan --structural's own check) unless
// --threads says otherwise: the machines we run on have at least two cores.
constexpr unsigned kCheckThreads = 2;

// check --structural: the analysis after every detach and attach, steps.csv, the worst step.
int checkStructurally(const planning::Plan& plan, const po::variables_map& vm, const std::string& path, std::ostream& out) {
  const mechanics::MechanicsChoice choice = mechanicsFrom(vm);
  std::vector<planning::StructuralChange> changes;
  if (vm.count("trace")) {
    const std::string tracePath = vm["trace"].as<std::string>();
    changes = agents::traceChanges(plan, agents::readTraceFile(tracePath), choice.params);
  } else {
    changes = planning::planChanges(plan);
  }
  const unsigned threads = vm["threads"].as<unsigned>();
  if (threads == 0 || threads > 256) throw UsageError("--threads: expected 1 to 256, got " + std::to_string(threads));
  const planning::StructuralReport r =
      planning::checkStructural(plan, changes, choice.params, choice.model, planning::SolveReuse::update, threads);
  const std::string stepsPath = vm["steps"].as<std::string>();
  core::writeFileAtomically(stepsPath, stepsCsv(r));
  out << path << ": structural check, model " << mechanics::toString(choice.model)
      << (vm.count("trace") ? ", robots from the trace" : ", self-weight and stored elements") << "\n";
  out << "steps       " << r.steps.size() << " (the source and after each detach and attach), written to " << stepsPath << "\n";
  out << "mechanisms  " << r.mechanisms << " steps\n";
  out << "over limit  " << r.overLimit << " steps (utilisation > 1)\n";
  out << "max util.   " << core::csvDouble(r.maxUtilisation) << "\n";
  if (r.worstStep) out << "worst       " << describeStep(r.steps[*r.worstStep]) << "\n";
  return r.mechanisms == 0 && r.overLimit == 0 ? 0 : 1;
}

}  // namespace

int runPlanCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "plan SOURCE TARGET [-o PLAN.json] [--matcher " + core::joinedNames(planning::matchers(), "|") +
                               "] [--order " + core::joinedNames(planning::moveOrders(), "|") + "] [--structural [--model frame|pin] [--mechanics FILE] [--set KEY=VALUE]...]";
  po::options_description options("plan options");
  options.add_options()("source", po::value<std::string>(), ("source structure: " + planning::structureRefGrammar()).c_str())(
      "target", po::value<std::string>(), "target structure, the same forms")(
      "output,o", po::value<std::string>(), "write the plan file here")(
      "matcher", po::value<std::string>()->default_value(std::string(planning::defaultMatcher().name)),
      ("matcher: " + core::described(planning::matchers())).c_str())(
      "order", po::value<std::string>()->default_value(std::string(planning::defaultMoveOrder().name)),
      ("move order: " + core::described(planning::moveOrders())).c_str())(
            "structural", "order the moves so that every intermediate state is free of mechanisms and within the limits, "
                    "or refuse naming the first element that cannot move (docs/mechanics.md)");
  addMechanicsOptions(options);
  po::positional_options_description positional;
  positional.add("source", 1).add("target", 1);
  const auto vm = parseCommandLine(args, options, positional, synopsis, out);
  if (!vm) return 0;
  if (vm->count("print-mechanics")) {
    out << mechanics::mechanicsToIni(mechanicsFrom(*vm).params);
    return 0;
  }
  const std::optional<mechanics::MechanicsChoice> structural =
      vm->count("structural") ? std::optional<mechanics::MechanicsChoice>(mechanicsFrom(*vm)) : std::nullopt;
  const std::string sourceName = requiredArg(*vm, "source", synopsis);
  const std::string targetName = requiredArg(*vm, "target", synopsis);
  const std::string matcherName = (*vm)["matcher"].as<std::string>();
  const planning::MatcherEntry* matcher = planning::findMatcher(matcherName);
  if (!matcher) throw UsageError("--matcher: expected " + core::alternatives(planning::matchers()) + ", got '" + matcherName + "'");
  const std::string orderName = (*vm)["order"].as<std::string>();
  const planning::MoveOrderEntry* order = planning::findMoveOrder(orderName);
  if (!order) throw UsageError("--order: expected " + core::alternatives(planning::moveOrders()) + ", got '" + orderName + "'");
  const planning::Structure source = structureArg(sourceName, "source");
  const planning::Structure target = structureArg(targetName, "target");
  const planning::PlanOutcome outcome = planning::plan(source, target, planning::PlanOptions{matcher, order, structural});
  if (outcome.status != planning::PlanStatus::ok) {
    std::cerr << "trussmorph plan: " << source.name << " -> " << target.name << ": " << outcome.reason << "\n";
    return 1;
  }
  if (structural) {
    const auto changes = planning::planChanges(outcome.plan);
    const planning::StructuralReport r =
        planning::checkStructural(outcome.plan, changes, structural->params, structural->model,
                                  planning::SolveReuse::update, kCheckThreads);
    if (r.firstUnsound) {
      throw std::logic_error("the structural order left an unsound state, which check --structural finds at " +
                             describeStep(r.steps[*r.firstUnsound]));
    }
  }
  printPlanSummary(out, outcome.plan, &outcome.stats);
  if (structural) {
    out << "structural  every intermediate state sound (" << mechanics::toString(structural->model) << " model)\n";
  }
  if (vm->count("output")) {
    const std::string path = (*vm)["output"].as<std::string>();
    planning::writePlan(outcome.plan, path);
    out << "wrote       " << path << "\n";
  }
  return 0;
}

int runCheckCommand(const Args& args, std::ostream& out) {
  const std::string synopsis =
      "check PLAN.json [--structural [--trace TRACE] [--steps steps.csv] [--threads N] [--model frame|pin] "
      "[--mechanics FILE] [--set KEY=VALUE]...]";
  po::options_description options("check options");
  options.add_options()("plan", po::value<std::string>(), "the plan file to replay")(
      "structural", "also analyse the structure after every detach and attach (docs/mechanics.md)")(
      "trace", po::value<std::string>(), "with --structural: the robots' positions and loads from this simulation trace")(
      "steps", po::value<std::string>()->default_value("steps.csv"), "with --structural: write the per-step CSV here")(
      "threads", po::value<unsigned>()->default_value(kCheckThreads),
      "with --structural: solve this many runs of about 500 consecutive steps at once (the output is the same "
      "byte for byte whatever the count)");
  addMechanicsOptions(options);
  po::positional_options_description positional;
  positional.add("plan", 1);
  const auto vm = parseCommandLine(args, options, positional, synopsis, out);
  if (!vm) return 0;
  if (vm->count("print-mechanics")) {
    out << mechanics::mechanicsToIni(mechanicsFrom(*vm).params);
    return 0;
  }
  const std::string path = requiredArg(*vm, "plan", synopsis);
  if (!vm->count("structural") && vm->count("trace")) throw UsageError("--trace needs --structural");
  const planning::Plan plan = planning::readPlan(path);
  const planning::PlanCheck check = planning::checkPlan(plan);
  if (!check.ok) {
    out << path << ": invalid: " << check.violation << "\n";
    return 1;
  }
  out << path << ": ok (" << plan.moves.size() << " moves replayed, every invariant holds)\n";
  printPlanSummary(out, plan, nullptr);
  if (vm->count("structural")) return checkStructurally(plan, *vm, path, out);
  return 0;
}

}  // namespace trussmorph::experiments
