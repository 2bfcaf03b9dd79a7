// The agents module's logger: spdlog, to stderr, named "agents".
//   agentsLog().debug("robot {} starts move {}", r, m);
#pragma once

#include <spdlog/logger.h>

namespace trussmorph::agents {

spdlog::logger& agentsLog();

}  // namespace trussmorph::agents
