#include <chrono>
#include <iomanip>
#include <map>
#include <optional>
#include <span>
#include <string_view>

#include "core/errors.hpp"
#include "core/parse_integer.hpp"
#include "core/text_io.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "experiments/paper_table.hpp"
#include "experiments/sweep/execute.hpp"
#include "experiments/sweep/journal.hpp"
#include "planning/matchers.hpp"
#include "planning/move_orders.hpp"
#include "planning/planner.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::experiments {

namespace {

const std::vector<int> kRobots = {1, 2, 4, 8};

// The default sweep: all 15 built-in pairs x every policy x robots {1, 2, 4, 8}.
SweepSpec defaultSweep() {
  SweepSpec spec = parseSweepSpec({{"pairs", {"all-builtin"}}}, "demo", {});
  spec.policies.clear();
  for (const agents::DispatchPolicyEntry& policy : agents::dispatchPolicies()) spec.policies.push_back(&policy);
  spec.robots = kRobots;
  return spec;
}

// runs.csv read back.
class RunsTable {
 public:
  explicit RunsTable(const std::string& path) : rows_(readRunRecords(core::readTextFile(path, kMaxRunsFileBytes), path, false)) {}
  // The first row of `pair` with `policy` and `robots`, or null.
  const RunRecord* find(const std::string& pair, const std::string& policy, int robots) const {
    for (const auto& [id, row] : rows_) {
      if (row.pair == pair && row.policy == policy && row.robots == robots) return &row;
    }
    return nullptr;
  }

 private:
  std::map<std::size_t, RunRecord> rows_;
};

template <typename T>
std::string shown(const std::optional<T>& value) {
  return value ? std::to_string(*value) : std::string();
}

// One order's columns of Table I: moving, cost, queue, parked, or why it refused.
void printOrderColumns(const planning::PlanOutcome& outcome, std::ostream& out) {
  if (outcome.status != planning::PlanStatus::ok) {
    out << std::setw(30) << "refused";
    return;
  }
  const planning::PlanSummary& s = outcome.plan.summary;
  out << std::setw(8) << s.moving << std::setw(8) << s.cost << std::setw(7) << s.queued << std::setw(7) << s.parked;
}

// The paper's columns, the matching optimum, then each move order's plan of the pair (planned
// here, with the default matcher; the default order's is the one runs.csv's simulations ran).
void printTableOne(const SweepSpec& spec, const RunsTable& runs, const std::vector<PaperRow>& paper,
                   const std::string& paperNote, std::ostream& out) {
  out << "Table I: the paper (Yun et al., ICRA 2009) vs this build, reconstructed structures.\n"
      << "The paper's G1..G6 geometry is unpublished; the built-ins are reconstructions of the same classes,\n"
      << "so compare the shape of the results (moving counts of the same order, zero queue), not exact numbers.\n"
      << "queue = temporary stores retrieved later; parked = leftovers left at a node at the end.\n";
  if (!paperNote.empty()) out << "(" << paperNote << ")\n";
  const std::span<const planning::MoveOrderEntry> orders = planning::moveOrders();
  out << "\n" << std::left << std::setw(10) << "" << std::right << std::setw(24) << "paper" << "  |" << std::setw(9)
      << "optimum";
  for (const planning::MoveOrderEntry& order : orders) out << "  |" << std::setw(30) << (std::string(order.name) + " order");
  out << "  |" << std::setw(10) << "plan ms" << "\n";
  out << std::left << std::setw(10) << "pair" << std::right << std::setw(8) << "moving" << std::setw(8) << "cost"
      << std::setw(8) << "queue" << "  |" << std::setw(9) << "cost";
  for (std::size_t k = 0; k < orders.size(); ++k) {
    out << "  |" << std::setw(8) << "moving" << std::setw(8) << "cost" << std::setw(7) << "queue" << std::setw(7) << "parked";
  }
  out << "  |" << std::setw(10) << "default" << "\n";
  for (const SweepPair& pair : spec.pairs) {
    out << std::left << std::setw(10) << pair.name() << std::right;
    if (const PaperRow* row = findPaperRow(paper, pair.source, pair.target)) {
      out << std::setw(8) << row->moving << std::setw(8) << row->cost << std::setw(8) << row->queue;
    } else {
      out << std::setw(8) << "-" << std::setw(8) << "-" << std::setw(8) << "-";
    }
    const planning::Structure source = planning::loadStructure(pair.source);
    const planning::Structure target = planning::loadStructure(pair.target);
    std::vector<planning::PlanOutcome> outcomes;
    for (const planning::MoveOrderEntry& order : orders) {
      outcomes.push_back(planning::plan(source, target, planning::PlanOptions{&planning::defaultMatcher(), &order, std::nullopt}));
    }
    const std::optional<planning::Matching> optimum = planning::match(source, target, planning::defaultMatcher());
    out << "  |" << std::setw(9) << (optimum ? std::to_string(optimum->cost) : std::string("-"));
    for (const planning::PlanOutcome& outcome : outcomes) {
      out << "  |";
      printOrderColumns(outcome, out);
    }
    const RunRecord* row = runs.find(pair.name(), std::string(spec.policies.front()->name), kRobots.front());
    out << "  |" << std::setw(10);
    if (row == nullptr) {
      out << "(no run)\n";
    } else {
      out << std::fixed << std::setprecision(1) << 1000 * row->planWallS.value_or(0.0) << "\n";
    }
  }
}

// "<title> by robots K: policy | policy" and the column heads of a table by policy and K.
void printByRobotsHead(const SweepSpec& spec, std::string_view title, std::ostream& out) {
  out << "\n" << title << " by robots K";
  for (const agents::DispatchPolicyEntry* policy : spec.policies) out << (policy == spec.policies.front() ? ": " : " | ") << policy->name;
  out << "\n" << std::left << std::setw(10) << "pair" << std::right;
  for (std::size_t p = 0; p < spec.policies.size(); ++p) {
    out << (p == 0 ? "" : "  |");
    for (int k : kRobots) out << std::setw(9) << ("K=" + std::to_string(k));
  }
  out << "\n";
}

void printMakespans(const SweepSpec& spec, const RunsTable& runs, std::ostream& out) {
  printByRobotsHead(spec, "Makespan (s)", out);
  std::map<std::pair<std::size_t, int>, std::pair<double, int>> speedups;  // (policy, K) -> sum, count
  for (const SweepPair& pair : spec.pairs) {
    out << std::left << std::setw(10) << pair.name() << std::right;
    for (std::size_t p = 0; p < spec.policies.size(); ++p) {
      out << (p == 0 ? "" : "  |");
      const std::string policy(spec.policies[p]->name);
      const RunRecord* single = runs.find(pair.name(), policy, 1);
      const bool hasBase = single && single->makespanS;
      const double base = hasBase ? *single->makespanS : 0.0;
      for (int k : kRobots) {
        const RunRecord* row = runs.find(pair.name(), policy, k);
        if (!row || !row->makespanS) {
          out << std::setw(9) << (row ? toString(row->status) : std::string_view("-"));
          continue;
        }
        const double seconds = *row->makespanS;
        out << std::setw(9) << std::fixed << std::setprecision(0) << seconds;
        if (hasBase && seconds > 0) {
          auto& [sum, count] = speedups[{p, k}];
          sum += base / seconds;
          ++count;
        }
      }
    }
    out << "\n";
  }
  out << std::left << std::setw(10) << "speedup" << std::right << std::setprecision(2);
  for (std::size_t p = 0; p < spec.policies.size(); ++p) {
    out << (p == 0 ? "" : "  |");
    for (int k : kRobots) {
      const auto it = speedups.find({p, k});
      if (it == speedups.end()) {
        out << std::setw(9) << "-";
      } else {
        out << std::setw(8) << it->second.first / it->second.second << "x";
      }
    }
  }
  out << "   (mean T(1)/T(K) over the pairs)\n";
}

// Lower bound / makespan of each run (docs/simulator.md, "Lower bound"), and the mean per column.
void printEfficiencies(const SweepSpec& spec, const RunsTable& runs, std::ostream& out) {
  printByRobotsHead(spec, "Efficiency (lower bound / makespan)", out);
  std::map<std::pair<std::size_t, int>, std::pair<double, int>> means;  // (policy, K) -> sum, count
  out << std::fixed << std::setprecision(2);
  for (const SweepPair& pair : spec.pairs) {
    out << std::left << std::setw(10) << pair.name() << std::right;
    for (std::size_t p = 0; p < spec.policies.size(); ++p) {
      out << (p == 0 ? "" : "  |");
      for (int k : kRobots) {
        const RunRecord* row = runs.find(pair.name(), std::string(spec.policies[p]->name), k);
        if (!row || !row->efficiency) {
          out << std::setw(9) << (row ? toString(row->status) : std::string_view("-"));
          continue;
        }
        out << std::setw(9) << *row->efficiency;
        auto& [sum, count] = means[{p, k}];
        sum += *row->efficiency;
        ++count;
      }
    }
    out << "\n";
  }
  out << std::left << std::setw(10) << "mean" << std::right;
  for (std::size_t p = 0; p < spec.policies.size(); ++p) {
    out << (p == 0 ? "" : "  |");
    for (int k : kRobots) {
      const auto it = means.find({p, k});
      if (it == means.end()) {
        out << std::setw(9) << "-";
      } else {
        out << std::setw(9) << it->second.first / it->second.second;
      }
    }
  }
  out << "\n";
}

}  // namespace

int runDemoCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "demo [--out DIR] [-j N] [--paper TABLE1.csv] [--quiet]";
  po::options_description options("demo options");
  options.add_options()("out", po::value<std::string>()->default_value("results"),
                        "directory for runs.csv and runs.meta.json (replaced)")(
      "jobs,j", po::value<std::string>(), "threads (default: all cores)")(
      "paper", po::value<std::string>(),
      "the paper's Table I as CSV (default: ../shared/reference/table1.csv from the working directory, or "
      "shared/reference/table1.csv beside a directory above the executable)")(
      "quiet,q", "no progress on stderr");
  const auto vm = parseCommandLine(args, options, {}, synopsis, out);
  if (!vm) return 0;
  std::vector<PaperRow> paper;
  std::string paperNote;
  if (vm->count("paper")) {
    paper = readPaperTable((*vm)["paper"].as<std::string>());
  } else {
    std::vector<std::string> tried;
    if (const auto found = findPaperTable(tried)) {
      paper = readPaperTable(*found);
    } else {
      paperNote = "the paper's Table I was not found (looked at " + tried.front() + " and " +
                  std::to_string(tried.size() - 1) + " places above the executable); pass --paper FILE";
    }
  }
  const SweepSpec spec = defaultSweep();
  SweepSettings settings;
  settings.csvPath = (*vm)["out"].as<std::string>() + "/runs.csv";
  settings.jobs = vm->count("jobs") ? core::parseInteger<unsigned>((*vm)["jobs"].as<std::string>(), "--jobs") : defaultJobs();
  if (settings.jobs < 1) throw UsageError("--jobs must be at least 1");
  settings.overwrite = true;
  settings.progress = progressMode(vm->count("quiet") > 0);
  const auto start = std::chrono::steady_clock::now();
  const SweepReport report = runSweep(spec, settings);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RunsTable runs(report.csvPath);
  printTableOne(spec, runs, paper, paperNote, out);
  printMakespans(spec, runs, out);
  printEfficiencies(spec, runs, out);
  std::size_t failed = 0;
  out << "\nwrote " << report.csvPath << ": " << report.runs << " runs in " << std::fixed << std::setprecision(1)
      << seconds << " s on " << settings.jobs << " threads";
  for (const auto& [status, count] : report.statusCounts) {
    out << ", " << count << " " << status;
    if (status != "ok") failed += count;
  }
  out << "\n";
  return failed == 0 ? 0 : 1;
}

}  // namespace trussmorph::experiments
