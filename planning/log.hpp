// Module loggers: spdlog, to stderr, one per module ("planning", "agents", ...).
//   planningLog().debug("placement {} evaluated", i);
//   spdlog::logger& log = moduleLogger("agents");   // created on first use, then shared
#pragma once

#include <string>

#include <spdlog/logger.h>

namespace trussmorph::planning {

// The registered logger of that name, or a new stderr logger registered under it.
std::shared_ptr<spdlog::logger> moduleLogger(const std::string& name);
spdlog::logger& planningLog();

}  // namespace trussmorph::planning
