#include "planning/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace trussmorph::planning {

spdlog::logger& planningLog() {
  static const std::shared_ptr<spdlog::logger> logger = [] {
    auto existing = spdlog::get("planning");
    return existing ? existing : spdlog::stderr_color_mt("planning");
  }();
  return *logger;
}

}  // namespace trussmorph::planning
