// Module loggers: spdlog, to stderr, one per module ("planning", "agents", ...).
//   spdlog::logger& log = *moduleLogger("agents");   // created on first use, then shared
//   log.debug("robot {} starts move {}", r, m);
#pragma once

#include <memory>
#include <string>

#include <spdlog/logger.h>

namespace trussmorph::core {

// The registered logger of that name, or a new stderr logger registered under it.
std::shared_ptr<spdlog::logger> moduleLogger(const std::string& name);

}  // namespace trussmorph::core
