#include <chrono>
#include <iomanip>

#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "experiments/paper_table.hpp"
#include "planning/builtin.hpp"
#include "planning/check_plan.hpp"
#include "planning/planner.hpp"

namespace trussmorph::experiments {

int runDemoCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "demo [--paper TABLE1.csv]";
  po::options_description options("demo options");
  options.add_options()("paper", po::value<std::string>()->default_value(defaultPaperTablePath()),
                        "the paper's Table I as CSV");
  const auto vm = parseCommandLine(args, options, {}, synopsis, out);
  if (!vm) return 0;
  const std::vector<PaperRow> paper = readPaperTable((*vm)["paper"].as<std::string>());
  out << "Table I: the paper (Yun et al., ICRA 2009) vs this build on reconstructed structures.\n"
      << "The paper's G1..G6 geometry is unpublished; the built-ins are reconstructions of the same classes,\n"
      << "so compare the shape of the results (moving counts of the same order, zero queue), not exact numbers.\n";
  if (paper.empty()) out << "(paper table not found at " << (*vm)["paper"].as<std::string>() << ")\n";
  out << "\n" << std::left << std::setw(10) << "pair" << std::right << std::setw(8) << "paper" << std::setw(8) << "paper"
      << std::setw(8) << "paper" << "  |" << std::setw(8) << "build" << std::setw(8) << "build" << std::setw(9)
      << "build" << std::setw(8) << "build" << std::setw(7) << "check" << std::setw(10) << "plan\n";
  out << std::left << std::setw(10) << "" << std::right << std::setw(8) << "moving" << std::setw(8) << "cost"
      << std::setw(8) << "queue" << "  |" << std::setw(8) << "moving" << std::setw(8) << "cost" << std::setw(9)
      << "optimum" << std::setw(8) << "queue" << std::setw(7) << "" << std::setw(10) << "ms\n";
  const std::vector<std::string> names = planning::builtinNames();
  int failures = 0;
  double totalMs = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i + 1; j < names.size(); ++j) {
      const auto start = std::chrono::steady_clock::now();
      const planning::PlanOutcome outcome =
          planning::plan(*planning::builtinStructure(names[i]), *planning::builtinStructure(names[j]));
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      totalMs += ms;
      out << std::left << std::setw(10) << (names[i] + "->" + names[j]) << std::right;
      if (const PaperRow* row = findPaperRow(paper, names[i], names[j])) {
        out << std::setw(8) << row->moving << std::setw(8) << row->cost << std::setw(8) << row->queue;
      } else {
        out << std::setw(8) << "-" << std::setw(8) << "-" << std::setw(8) << "-";
      }
      out << "  |";
      if (outcome.status != planning::PlanStatus::ok) {
        ++failures;
        out << "  no valid order: " << outcome.reason << "\n";
        continue;
      }
      const planning::PlanCheck check = planning::checkPlan(outcome.plan);
      failures += check.ok ? 0 : 1;
      const planning::PlanSummary& s = outcome.plan.summary;
      out << std::setw(8) << s.moving << std::setw(8) << s.cost << std::setw(9) << s.matchingCost << std::setw(8)
          << s.queued << std::setw(7) << (check.ok ? "ok" : "FAIL") << std::setw(9) << std::fixed
          << std::setprecision(1) << ms << "\n";
    }
  }
  out << "\nplanned 15 pairs in " << std::fixed << std::setprecision(1) << totalMs << " ms; " << failures
      << " failure(s)\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace trussmorph::experiments
