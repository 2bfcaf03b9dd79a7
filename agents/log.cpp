#include "agents/log.hpp"

#include "core/log.hpp"

namespace trussmorph::agents {

spdlog::logger& agentsLog() {
  static const std::shared_ptr<spdlog::logger> logger = core::moduleLogger("agents");
  return *logger;
}

}  // namespace trussmorph::agents
