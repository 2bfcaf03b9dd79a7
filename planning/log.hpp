// The planning module's logger: spdlog, to stderr, named "planning".
//   planningLog().debug("placement {} evaluated", i);
#pragma once

#include <spdlog/logger.h>

namespace trussmorph::planning {

spdlog::logger& planningLog();

}  // namespace trussmorph::planning
