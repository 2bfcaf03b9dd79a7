#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <map>

#include "core/csv.hpp"
#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "experiments/paper_table.hpp"
#include "experiments/sweep_execute.hpp"
#include "experiments/sweep_journal.hpp"
#include "experiments/sweep_row.hpp"

namespace trussmorph::experiments {

namespace {

const std::vector<int> kRobots = {1, 2, 4, 8};

// The default sweep: all 15 built-in pairs x every policy x robots {1, 2, 4, 8}.
SweepSpec defaultSweep() {
  SweepSpec spec = parseSweepSpec({{"pairs", {"all-builtin"}}}, "demo", {});
  spec.policies.clear();
  for (const std::string& name : agents::policyNames()) spec.policies.push_back(*agents::policyFromString(name));
  spec.robots = kRobots;
  return spec;
}

// runs.csv read back: fields by column name.
class RunsTable {
 public:
  explicit RunsTable(const std::string& path)
      : rows_(readRunRows(core::readTextFile(path), path, runColumns(), false)) {
    for (std::size_t i = 0; i < runColumns().size(); ++i) index_[runColumns()[i]] = i;
  }
  const std::string& at(const core::CsvRecord& row, const std::string& column) const { return row.at(index_.at(column)); }
  // The first row of `pair` with `policy` and `robots`, or null.
  const core::CsvRecord* find(const std::string& pair, const std::string& policy, int robots) const {
    for (const auto& [id, row] : rows_) {
      if (at(row, "pair") == pair && at(row, "policy") == policy && at(row, "robots") == std::to_string(robots)) return &row;
    }
    return nullptr;
  }

 private:
  std::map<std::size_t, core::CsvRecord> rows_;
  std::map<std::string, std::size_t> index_;
};

void printTableOne(const SweepSpec& spec, const RunsTable& runs, const std::vector<PaperRow>& paper,
                   const std::string& paperPath, std::ostream& out) {
  out << "Table I: the paper (Yun et al., ICRA 2009) vs this build, reconstructed structures.\n"
      << "The paper's G1..G6 geometry is unpublished; the built-ins are reconstructions of the same classes,\n"
      << "so compare the shape of the results (moving counts of the same order, zero queue), not exact numbers.\n";
  if (paper.empty()) out << "(paper table not found at " << paperPath << ")\n";
  out << "\n" << std::left << std::setw(10) << "" << std::right << std::setw(24) << "paper" << "  |" << std::setw(40)
      << "this build, reconstructed structures\n";
  out << std::left << std::setw(10) << "pair" << std::right << std::setw(8) << "moving" << std::setw(8) << "cost"
      << std::setw(8) << "queue" << "  |" << std::setw(8) << "moving" << std::setw(8) << "cost" << std::setw(9)
      << "optimum" << std::setw(8) << "queue" << std::setw(12) << "plan" << std::setw(10) << "plan ms" << "\n";
  for (const SweepPair& pair : spec.pairs) {
    out << std::left << std::setw(10) << pair.name() << std::right;
    if (const PaperRow* row = findPaperRow(paper, pair.source, pair.target)) {
      out << std::setw(8) << row->moving << std::setw(8) << row->cost << std::setw(8) << row->queue;
    } else {
      out << std::setw(8) << "-" << std::setw(8) << "-" << std::setw(8) << "-";
    }
    out << "  |";
    const core::CsvRecord* row = runs.find(pair.name(), std::string(agents::toString(spec.policies.front())), kRobots.front());
    if (row == nullptr) {
      out << "  (no run)\n";
      continue;
    }
    const bool planned = !runs.at(*row, "cost_hops").empty();
    const std::string& wall = runs.at(*row, "plan_wall_s");
    out << std::setw(8) << runs.at(*row, "moving") << std::setw(8) << runs.at(*row, "cost_hops") << std::setw(9)
        << runs.at(*row, "matching_cost_hops") << std::setw(8) << runs.at(*row, "queued") << std::setw(12)
        << (planned ? "ok" : runs.at(*row, "status")) << std::setw(10) << std::fixed << std::setprecision(1)
        << (wall.empty() ? 0.0 : 1000 * std::strtod(wall.c_str(), nullptr)) << "\n";
  }
}

void printMakespans(const SweepSpec& spec, const RunsTable& runs, std::ostream& out) {
  out << "\nMakespan (s) by robots K";
  for (agents::DispatchPolicy policy : spec.policies) out << (policy == spec.policies.front() ? ": " : " | ") << agents::toString(policy);
  out << "\n" << std::left << std::setw(10) << "pair" << std::right;
  for (std::size_t p = 0; p < spec.policies.size(); ++p) {
    out << (p == 0 ? "" : "  |");
    for (int k : kRobots) out << std::setw(9) << ("K=" + std::to_string(k));
  }
  out << "\n";
  std::map<std::pair<std::size_t, int>, std::pair<double, int>> speedups;  // (policy, K) -> sum, count
  for (const SweepPair& pair : spec.pairs) {
    out << std::left << std::setw(10) << pair.name() << std::right;
    for (std::size_t p = 0; p < spec.policies.size(); ++p) {
      out << (p == 0 ? "" : "  |");
      const std::string policy(agents::toString(spec.policies[p]));
      const core::CsvRecord* single = runs.find(pair.name(), policy, 1);
      const std::string& base = single ? runs.at(*single, "makespan_s") : std::string();
      for (int k : kRobots) {
        const core::CsvRecord* row = runs.find(pair.name(), policy, k);
        const std::string makespan = row ? runs.at(*row, "makespan_s") : std::string();
        if (makespan.empty()) {
          out << std::setw(9) << (row ? runs.at(*row, "status") : "-");
          continue;
        }
        const double seconds = std::strtod(makespan.c_str(), nullptr);
        out << std::setw(9) << std::fixed << std::setprecision(0) << seconds;
        if (!base.empty() && seconds > 0) {
          auto& [sum, count] = speedups[{p, k}];
          sum += std::strtod(base.c_str(), nullptr) / seconds;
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

}  // namespace

int runDemoCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "demo [--out DIR] [-j N] [--paper TABLE1.csv] [--quiet]";
  po::options_description options("demo options");
  options.add_options()("out", po::value<std::string>()->default_value("results"),
                        "directory for runs.csv and runs.meta.json (replaced)")(
      "jobs,j", po::value<unsigned>()->default_value(defaultJobs()), "threads")(
      "paper", po::value<std::string>()->default_value(defaultPaperTablePath()), "the paper's Table I as CSV")(
      "quiet,q", "no progress on stderr");
  const auto vm = parseCommandLine(args, options, {}, synopsis, out);
  if (!vm) return 0;
  const std::vector<PaperRow> paper = readPaperTable((*vm)["paper"].as<std::string>());
  const SweepSpec spec = defaultSweep();
  SweepSettings settings;
  settings.csvPath = (*vm)["out"].as<std::string>() + "/runs.csv";
  settings.jobs = std::max(1u, (*vm)["jobs"].as<unsigned>());
  settings.overwrite = true;
  settings.progress = progressMode(vm->count("quiet") > 0);
  const auto start = std::chrono::steady_clock::now();
  const SweepReport report = runSweep(spec, settings);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const RunsTable runs(report.csvPath);
  printTableOne(spec, runs, paper, (*vm)["paper"].as<std::string>(), out);
  printMakespans(spec, runs, out);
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
