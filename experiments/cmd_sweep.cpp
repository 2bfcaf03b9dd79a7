#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "agents/dispatch_policies.hpp"
#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "core/parse_integer.hpp"
#include "experiments/sweep/execute.hpp"
#include "experiments/sweep/grid.hpp"
#include "experiments/sweep/spec.hpp"

namespace trussmorph::experiments {

namespace {

using nlohmann::json;

std::string synopsis() {
  return "sweep [SWEEP.json] [--pair SRC->TGT|all-builtin|random:cubes=N,count=C,seed=S]... [--robots 1,2,4] "
         "[--policies " + core::joinedNames(agents::dispatchPolicies(), ",") +
         "] [--timing FILE]... [--set KEY=VALUE]... [--replicates N] [--base-seed S] "
         "[-o runs.csv] [-j N] [--resume|--overwrite] [--shard I/N] [--traces DIR] [--list] [--quiet]";
}

std::uint64_t unsignedFlag(const std::string& text, const std::string& flag) {
  return core::parseInteger<std::uint64_t>(text, "--" + flag);
}

std::vector<std::string> commaList(const std::string& text) {
  std::vector<std::string> items;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

// The sweep file's JSON with the flags laid over it (a flag replaces that key; --set adds to
// every timing variant).
json specDocument(const po::variables_map& vm) {
  json doc = json::object();
  if (vm.count("spec")) {
    const std::string path = vm["spec"].as<std::string>();
    doc = core::parseJsonText(core::readTextFile(path), path);
    if (!doc.is_object()) throw DataError(path + ": expected a JSON object with at least \"pairs\"");
  }
  const auto strings = [&](const std::string& flag) { return vm[flag].as<std::vector<std::string>>(); };
  if (vm.count("pair")) doc["pairs"] = strings("pair");
  if (vm.count("robots")) {
    doc["robots"] = json::array();
    for (const std::string& k : commaList(vm["robots"].as<std::string>())) doc["robots"].push_back(unsignedFlag(k, "robots"));
  }
  if (vm.count("policies")) doc["policies"] = commaList(vm["policies"].as<std::string>());
  if (vm.count("timing")) {
    doc["timings"] = json::array();
    for (const std::string& file : strings("timing")) doc["timings"].push_back({{"name", file}, {"file", file}});
  }
  if (vm.count("set")) {
    if (!doc.contains("timings")) doc["timings"] = json::array({{{"name", "default"}}});
    for (const std::string& item : strings("set")) {
      const std::size_t equals = item.find('=');
      if (equals == std::string::npos) throw UsageError("--set: expected KEY=VALUE, got '" + item + "'");
      for (json& variant : doc["timings"]) {
        if (variant.is_object()) variant["set"][item.substr(0, equals)] = item.substr(equals + 1);
      }
    }
  }
  for (const char* flag : {"replicates", "base-seed", "max-events"}) {
    if (!vm.count(flag)) continue;
    std::string key = flag;
    std::replace(key.begin(), key.end(), '-', '_');
    doc[key] = unsignedFlag(vm[flag].as<std::string>(), flag);
  }
  if (vm.count("matcher")) doc["matcher"] = vm["matcher"].as<std::string>();
  if (vm.count("no-check")) doc["check"] = false;
  return doc;
}

SweepSpec specFrom(const po::variables_map& vm) {
  if (!vm.count("spec") && !vm.count("pair")) {
    throw UsageError("give a sweep file or --pair (usage: trussmorph " + synopsis() + ")");
  }
  const std::string origin = vm.count("spec") ? vm["spec"].as<std::string>() : "command line";
  const std::filesystem::path baseDir =
      vm.count("spec") ? std::filesystem::path(origin).parent_path() : std::filesystem::path();
  return parseSweepSpec(specDocument(vm), origin, baseDir);
}

Shard shardFrom(const po::variables_map& vm) {
  if (vm.count("shard")) return parseShard(vm["shard"].as<std::string>());
  return shardFromSlurm([](const char* name) -> const char* { return std::getenv(name); }).value_or(Shard{});
}

void listRuns(const SweepSpec& spec, const Shard& shard, std::ostream& out) {
  out << "run_id\tpair\ttiming\tpolicy\trobots\treplicate\tseed\n";
  for (const SweepRun& run : expandRuns(spec)) {
    if (!shard.contains(run.id)) continue;
    out << run.id << "\t" << spec.pairs[run.pair].name() << "\t" << spec.timings[run.timing].name << "\t"
        << run.policy->name << "\t" << run.robots << "\t" << run.replicate << "\t" << run.seed << "\n";
  }
}

}  // namespace

int runSweepCommand(const Args& args, std::ostream& out) {
  po::options_description options("sweep options");
  options.add_options()("spec", po::value<std::string>(), "sweep file (JSON, docs/csv-columns.md); flags override its keys")(
      "pair", po::value<std::vector<std::string>>(), "a pair SRC->TGT, all-builtin, or random:cubes=N,count=C,seed=S (repeatable)")(
      "robots", po::value<std::string>(), "robot counts, comma-separated (default 1)")(
      "policies", po::value<std::string>(),
      ("dispatch policies, comma-separated: " + core::described(agents::dispatchPolicies()) + " (default " +
       std::string(agents::defaultDispatchPolicy().name) + ")").c_str())(
      "timing", po::value<std::vector<std::string>>(), "a timing file (INI), one variant each (repeatable)")(
      "set", po::value<std::vector<std::string>>(), "timing override KEY=VALUE for every variant (repeatable)")(
      "replicates", po::value<std::string>(), "runs per configuration, each with its own seed (default 1)")(
      "base-seed", po::value<std::string>(), "base seed; run seeds are mixed from it and the run id (default 1)")(
      "matcher", po::value<std::string>(),
      ("matcher: " + core::described(planning::matchers()) + " (default " + std::string(planning::defaultMatcher().name) +
       ")").c_str())(
      "no-check", "skip the simulator's self-check at every structural change")(
      "max-events", po::value<std::string>(), "simulator event cap (default 0: from the plan size)")(
      "output,o", po::value<std::string>()->default_value("runs.csv"), "the runs CSV; runs.meta.json is written beside it")(
      "jobs,j", po::value<std::string>(), "threads (default: all cores)")(
      "resume", "keep the rows already written by the same spec and run the rest")(
      "overwrite", "discard earlier output of this sweep instead of refusing")(
      "shard", po::value<std::string>(), "run only run ids with id % N == I (default: Slurm array variables)")(
      "traces", po::value<std::string>(), "write each run's trace CSV into this directory")(
      "list", "print the runs (tab-separated) without executing them")(
      "quiet,q", "no progress on stderr")(
      "progress-interval", po::value<std::string>()->default_value("10"),
      "seconds between progress log lines when stderr is not a terminal");
  po::positional_options_description positional;
  positional.add("spec", 1);
  const auto vm = parseCommandLine(args, options, positional, synopsis(), out);
  if (!vm) return 0;
  if (vm->count("resume") && vm->count("overwrite")) throw UsageError("--resume and --overwrite exclude each other");
  const SweepSpec spec = specFrom(*vm);
  const Shard shard = shardFrom(*vm);
  if (vm->count("list")) {
    listRuns(spec, shard, out);
    return 0;
  }
  SweepSettings settings;
  settings.csvPath = (*vm)["output"].as<std::string>();
  settings.jobs = vm->count("jobs") ? static_cast<unsigned>(unsignedFlag((*vm)["jobs"].as<std::string>(), "jobs")) : defaultJobs();
  if (settings.jobs < 1) throw UsageError("--jobs must be at least 1");
  settings.shard = shard;
  settings.resume = vm->count("resume") > 0;
  settings.overwrite = vm->count("overwrite") > 0;
  if (vm->count("traces")) settings.tracesDir = (*vm)["traces"].as<std::string>();
  settings.progress = progressMode(vm->count("quiet") > 0);
  settings.progressInterval = static_cast<double>(unsignedFlag((*vm)["progress-interval"].as<std::string>(), "progress-interval"));
  const SweepReport report = runSweep(spec, settings);
  out << "wrote " << report.csvPath << ": " << report.runs << " runs";
  if (report.resumed > 0) out << " (" << report.resumed << " resumed)";
  std::string sep = ": ";
  for (const auto& [status, count] : report.statusCounts) {
    out << sep << count << " " << status;
    sep = ", ";
  }
  out << "\n";
  return 0;
}

}  // namespace trussmorph::experiments
