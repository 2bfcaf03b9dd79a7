#include <algorithm>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "experiments/commands.hpp"
#include "experiments/options.hpp"
#include "experiments/parse_integer.hpp"
#include "planning/generate.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::experiments {

namespace {

using planning::Structure;

const std::string kSynopsis =
    "generate (box WxDxH | tower H | random --cubes N [--seed S]) [-o FILE]";

Structure generateBoxFrom(const std::string& size) {
  const std::size_t first = size.find('x');
  const std::size_t second = first == std::string::npos ? first : size.find('x', first + 1);
  if (second == std::string::npos || size.find('x', second + 1) != std::string::npos) {
    throw UsageError("box size: expected WxDxH, e.g. 3x2x2, got '" + size + "'");
  }
  const auto side = [&](std::size_t from, std::size_t to) {
    return parseInteger<int>(size.substr(from, to - from), "box size '" + size + "'");
  };
  return planning::generateBox(side(0, first), side(first + 1, second), side(second + 1, size.size()));
}

Structure generateFrom(const po::variables_map& vm) {
  const std::string kind = requiredArg(vm, "kind", kSynopsis);
  const bool random = kind == "random";
  if (random && vm.count("size")) throw UsageError("random takes --cubes N, not a size");
  if (!random && (vm.count("cubes") || !vm["seed"].defaulted())) throw UsageError("--cubes and --seed apply to random only");
  if (kind == "box") return generateBoxFrom(requiredArg(vm, "size", kSynopsis));
  if (kind == "tower") return planning::generateTower(parseInteger<int>(requiredArg(vm, "size", kSynopsis), "tower height"));
  if (random) {
    if (!vm.count("cubes")) throw UsageError("random needs --cubes N (usage: trussmorph " + kSynopsis + ")");
    const int cubes = parseInteger<int>(vm["cubes"].as<std::string>(), "--cubes");
    const std::uint64_t seed = parseInteger<std::uint64_t>(vm["seed"].as<std::string>(), "--seed");
    return planning::generateRandomPolycube(cubes, seed);
  }
  throw UsageError("unknown structure kind '" + kind + "' (expected box, tower or random)");
}

std::size_t countOfType(const Structure& s, planning::BarType type) {
  return static_cast<std::size_t>(
      std::count_if(s.bars.begin(), s.bars.end(), [&](const planning::Bar& b) { return typeOf(b) == type; }));
}

}  // namespace

int runGenerateCommand(const Args& args, std::ostream& out) {
  po::options_description options("generate options");
  options.add_options()("kind", po::value<std::string>(), "box, tower or random (positional)")(
      "size", po::value<std::string>(), "WxDxH for box, H for tower (positional)")(
      "cubes", po::value<std::string>(), "random: the number of cubes")(
      "seed", po::value<std::string>()->default_value("1"), "random: the seed")(
      "output,o", po::value<std::string>()->default_value("-"), "the structure file to write, - for stdout");
  po::positional_options_description positional;
  positional.add("kind", 1).add("size", 1);
  const auto vm = parseCommandLine(args, options, positional, kSynopsis, out);
  if (!vm) return 0;

  const Structure structure = generateFrom(*vm);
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
