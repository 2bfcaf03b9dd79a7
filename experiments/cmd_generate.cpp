#include <algorithm>
#include <string>

#include "core/errors.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::experiments {

namespace {

using planning::Structure;

const std::string kGenerateSynopsis =
    "generate (box WxDxH | tower H | random --cubes N [--seed S] | box:WxDxH | tower:H | random:cubes=N,seed=S) "
    "[-o FILE]";

// The generator reference the arguments spell: "box 3x2x2" is box:3x2x2, "tower 4" is tower:4,
// "random --cubes 40 --seed 7" is random:cubes=40,seed=7; a generator reference stands for itself.
std::string generatorRef(const po::variables_map& vm) {
  const std::string kind = requiredArg(vm, "kind", kGenerateSynopsis);
  const bool random = kind == "random";
  if (random && vm.count("size")) throw UsageError("random takes --cubes N, not a size");
  if (!random && (vm.count("cubes") || !vm["seed"].defaulted())) throw UsageError("--cubes and --seed apply to random only");
  if (kind == "box" || kind == "tower") return kind + ":" + requiredArg(vm, "size", kGenerateSynopsis);
  if (random) {
    if (!vm.count("cubes")) throw UsageError("random needs --cubes N (usage: trussmorph " + kGenerateSynopsis + ")");
    return "random:cubes=" + vm["cubes"].as<std::string>() + ",seed=" + vm["seed"].as<std::string>();
  }
  if (vm.count("size")) throw UsageError("a generator reference '" + kind + "' takes no size");
  const bool generator = kind.starts_with("box:") || kind.starts_with("tower:") || kind.starts_with("random:");
  if (!generator) throw UsageError("unknown structure kind '" + kind + "' (expected box, tower, random or a generator reference)");
  return kind;
}

std::size_t countOfType(const Structure& s, planning::BarType type) {
  return static_cast<std::size_t>(
      std::count_if(s.bars.begin(), s.bars.end(), [&](const planning::Bar& b) { return typeOf(b) == type; }));
}

}  // namespace

int runGenerateCommand(const Args& args, std::ostream& out) {
  po::options_description options("generate options");
  options.add_options()("kind", po::value<std::string>(), "box, tower or random, or a generator reference such as box:3x2x2 (positional)")(
      "size", po::value<std::string>(), "WxDxH for box, H for tower (positional)")(
      "cubes", po::value<std::string>(), "random: the number of cubes")(
      "seed", po::value<std::string>()->default_value("1"), "random: the seed")(
      "output,o", po::value<std::string>()->default_value("-"), "the structure file to write, - for stdout");
  po::positional_options_description positional;
  positional.add("kind", 1).add("size", 1);
  const auto vm = parseCommandLine(args, options, positional, kGenerateSynopsis, out);
  if (!vm) return 0;

  const Structure structure = structureArg(generatorRef(*vm), "generate");
  const std::string output = (*vm)["output"].as<std::string>();
  if (output == "-") {
    out << planning::structureText(structure);
    return 0;
  }
  planning::writeStructure(structure, output);
  out << structure.name << ": " << structure.bars.size() << " bars (" << countOfType(structure, planning::BarType::side)
      << " sides, " << countOfType(structure, planning::BarType::diagonal) << " diagonals) written to " << output
      << "\n";
  return 0;
}

}  // namespace trussmorph::experiments
