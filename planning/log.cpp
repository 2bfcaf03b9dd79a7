#include "planning/log.hpp"

#include <mutex>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace trussmorph::planning {

std::shared_ptr<spdlog::logger> moduleLogger(const std::string& name) {
  static std::mutex creation;
  const std::lock_guard<std::mutex> lock(creation);
  auto existing = spdlog::get(name);
  return existing ? existing : spdlog::stderr_color_mt(name);
}

spdlog::logger& planningLog() {
  static const std::shared_ptr<spdlog::logger> logger = moduleLogger("planning");
  return *logger;
}

}  // namespace trussmorph::planning
