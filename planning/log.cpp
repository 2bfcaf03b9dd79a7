#include "planning/log.hpp"

#include "core/log.hpp"

namespace trussmorph::planning {

spdlog::logger& planningLog() {
  static const std::shared_ptr<spdlog::logger> logger = core::moduleLogger("planning");
  return *logger;
}

}  // namespace trussmorph::planning
