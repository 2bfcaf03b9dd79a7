#include "experiments/options.hpp"

#include <spdlog/cfg/env.h>
#include <spdlog/spdlog.h>

#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "planning/structure_ref.hpp"

namespace trussmorph::experiments {

planning::Structure structureArg(const std::string& ref, const std::string& what) {
  planning::StructureRef parsed;
  try {
    parsed = planning::parseStructureRef(ref, what);
  } catch (const DataError& e) {
    throw UsageError(e.what());
  }
  return planning::loadStructure(parsed);
}

std::optional<po::variables_map> parseCommandLine(const Args& args, po::options_description options,
                                                  const po::positional_options_description& positional,
                                                  const std::string& synopsis, std::ostream& out) {
  options.add_options()("help,h", "show this help")(
      "log-level", po::value<std::string>(),
      "stderr log level: trace, debug, info, warn, error, critical, off (default: warn, or SPDLOG_LEVEL)");
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
  po::notify(vm);
  if (vm.count("help")) {
    out << "usage: trussmorph " << synopsis << "\n\n" << options << "\n";
    return std::nullopt;
  }
  spdlog::set_level(spdlog::level::warn);
  spdlog::cfg::load_env_levels();
  if (vm.count("log-level")) {
    const std::string level = vm["log-level"].as<std::string>();
    const auto parsed = spdlog::level::from_str(level);
    if (parsed == spdlog::level::off && level != "off") {
      throw UsageError("--log-level: unknown level '" + level + "'");
    }
    spdlog::set_level(parsed);
  }
  return vm;
}

std::string requiredArg(const po::variables_map& vm, const std::string& name, const std::string& synopsis) {
  if (!vm.count(name)) throw UsageError("missing " + name + " (usage: trussmorph " + synopsis + ")");
  return vm[name].as<std::string>();
}

void addTimingOptions(po::options_description& options) {
  options.add_options()("timing", po::value<std::string>(), "timing parameters, INI syntax (see simulate --print-timing)")(
      "set", po::value<std::vector<std::string>>(), "override one timing parameter: KEY=VALUE (repeatable)");
}

agents::HingeTiming timingArgs(const po::variables_map& vm) {
  agents::HingeTiming timing;
  if (vm.count("timing")) {
    const std::string path = vm["timing"].as<std::string>();
    timing = agents::timingFromIni(core::readTextFile(path, agents::kMaxTimingFileBytes), path);
  }
  if (vm.count("set")) {
    for (const std::string& item : vm["set"].as<std::vector<std::string>>()) {
      const auto equals = item.find('=');
      if (equals == std::string::npos) throw UsageError("--set: expected KEY=VALUE, got '" + item + "'");
      agents::setTimingValue(timing, item.substr(0, equals), item.substr(equals + 1), "--set");
    }
  }
  return timing;
}

}  // namespace trussmorph::experiments
