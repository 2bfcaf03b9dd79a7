// The robots of one run as the executor keeps them: where each stands, what it grips, the
// actions it has queued and what it is doing; the assigner and the rule monitor read them.
//   std::vector<RobotState> robots(k);   if (robots[r].mode == Mode::idle && robots[r].pose) ...
#pragma once

#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "agents/itinerary.hpp"
#include "agents/robot.hpp"

namespace trussmorph::agents {

enum class Mode { idle, working, leaving };

struct RobotState {
  std::size_t id = 0;
  std::optional<Pose> pose;            // nullopt: in the depot
  std::vector<std::size_t> grips;      // bar ids its halves hold
  std::deque<Op> ops;
  double opStart = 0;
  Mode mode = Mode::idle;
  double idleSince = 0;
  std::optional<std::size_t> task;     // index into the tasks while working
  std::optional<std::size_t> carrying;
  bool sentHome = false;               // idle, asked to climb down to the depot
  bool benched = false;                // not used by the policy: stays in (or goes to) the depot
  bool claimed = false;                // the best robot of a move that waits for its way (this dispatch)
};

}  // namespace trussmorph::agents
