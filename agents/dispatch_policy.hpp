// Dispatch policies: when the next plan move may start while others are in flight.
// Moves start in plan order under both; which robot takes a move is the executor's choice.
//   auto policy = policyFromString("parallel");                 // nullopt for unknown names
//   std::string why = admission(*policy, next, inFlight, structure, storage);  // "" = may start
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "agents/structure_state.hpp"
#include "agents/task.hpp"

namespace trussmorph::agents {

// sequential: one move in flight at a time (the baseline).
// parallel: the next move starts as soon as it is independent of every move in flight (no
//   shared element, nobody removes or fills a bar another travels over, removes or fills) and
//   the structure stays connected and grounded under every order of the pending detaches and
//   attaches (docs/simulator.md).
enum class DispatchPolicy { sequential, parallel };
std::optional<DispatchPolicy> policyFromString(std::string_view name);
std::string_view toString(DispatchPolicy policy);
std::vector<std::string> policyNames();

struct InFlight {
  const Task* task = nullptr;
  bool detached = false;  // its element has left its source location
};

// Empty when `next` may start now; otherwise why not, naming the move it waits for.
// `storage` holds the node ids where elements are stored now.
std::string admission(DispatchPolicy policy, const Task& next, std::span<const InFlight> inFlight,
                      const StructureState& structure, std::span<const std::size_t> storage);

}  // namespace trussmorph::agents
