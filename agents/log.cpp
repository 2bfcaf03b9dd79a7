#include "agents/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace trussmorph::agents {

spdlog::logger& agentsLog() {
  static const std::shared_ptr<spdlog::logger> logger = [] {
    auto existing = spdlog::get("agents");
    return existing ? existing : spdlog::stderr_color_mt("agents");
  }();
  return *logger;
}

}  // namespace trussmorph::agents
