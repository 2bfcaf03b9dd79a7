#include "core/errors.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "experiments/sweep/merge.hpp"

namespace trussmorph::experiments {

int runMergeCommand(const Args& args, std::ostream& out) {
  const std::string synopsis = "merge PART.csv... -o runs.csv";
  po::options_description options("merge options");
  options.add_options()("parts", po::value<std::vector<std::string>>(), "the shards' part files (positional)")(
      "output,o", po::value<std::string>(), "the merged runs CSV; runs.meta.json is written beside it");
  po::positional_options_description positional;
  positional.add("parts", -1);
  const auto vm = parseCommandLine(args, options, positional, synopsis, out);
  if (!vm) return 0;
  if (!vm->count("parts")) throw UsageError("missing PART.csv (usage: trussmorph " + synopsis + ")");
  const std::string output = requiredArg(*vm, "output", synopsis);
  const MergeReport report = mergeParts((*vm)["parts"].as<std::vector<std::string>>(), output);
  out << "wrote " << output << ": " << report.runs << " runs from " << report.parts << " parts\n";
  return 0;
}

}  // namespace trussmorph::experiments
