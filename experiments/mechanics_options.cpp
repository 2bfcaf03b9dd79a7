#include "experiments/mechanics_options.hpp"

#include "core/errors.hpp"
#include "core/text_io.hpp"

namespace trussmorph::experiments {

void addMechanicsOptions(po::options_description& options) {
  options.add_options()("model", po::value<std::string>()->default_value("frame"),
                        "frame (default: screwed hubs carry moments, 6 dof per node) or pin (axial bars, 3 dof)")(
      "mechanics", po::value<std::string>(), "structural parameters, INI syntax (see --print-mechanics)")(
      "set", po::value<std::vector<std::string>>(), "override one structural parameter: KEY=VALUE (repeatable)")(
      "print-mechanics", "print the effective structural parameters (derived ones too) in INI syntax and exit");
}

mechanics::MechanicsChoice mechanicsFrom(const po::variables_map& vm) {
  mechanics::MechanicsChoice choice;
  const std::string modelName = vm["model"].as<std::string>();
  const auto model = mechanics::modelFromString(modelName);
  if (!model) throw UsageError("--model: expected frame or pin, got '" + modelName + "'");
  choice.model = *model;
  if (vm.count("mechanics")) {
    const std::string path = vm["mechanics"].as<std::string>();
    choice.params = mechanics::mechanicsFromIni(core::readTextFile(path, mechanics::kMaxMechanicsFileBytes), path);
  }
  if (vm.count("set")) {
    for (const std::string& item : vm["set"].as<std::vector<std::string>>()) {
      const auto equals = item.find('=');
      if (equals == std::string::npos) throw UsageError("--set: expected KEY=VALUE, got '" + item + "'");
      mechanics::setMechanicsValue(choice.params, item.substr(0, equals), item.substr(equals + 1), "--set");
    }
  }
  return choice;
}

}  // namespace trussmorph::experiments
