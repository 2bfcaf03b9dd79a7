#include "core/log.hpp"

#include <mutex>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

namespace trussmorph::core {

std::shared_ptr<spdlog::logger> moduleLogger(const std::string& name) {
  static std::mutex creation;
  const std::lock_guard<std::mutex> lock(creation);
  auto existing = spdlog::get(name);
  return existing ? existing : spdlog::stderr_color_mt(name);
}

}  // namespace trussmorph::core
