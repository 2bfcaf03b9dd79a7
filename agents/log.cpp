#include "agents/log.hpp"

#include "planning/log.hpp"

namespace trussmorph::agents {

spdlog::logger& agentsLog() {
  static const std::shared_ptr<spdlog::logger> logger = planning::moduleLogger("agents");
  return *logger;
}

}  // namespace trussmorph::agents
