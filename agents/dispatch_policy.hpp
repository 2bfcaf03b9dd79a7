// Dispatch policies: which plan moves may start while others are in flight. Which robot takes
// a move is the executor's choice.
//   auto policy = policyFromString("parallel");                 // nullopt for unknown names
//   std::string why = admission(*policy, move, earlier, structure);  // "" = may start
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "planning/live_structure.hpp"
#include "agents/task.hpp"

namespace trussmorph::agents {

// sequential: one move in flight at a time, in plan order (the baseline).
// parallel: a move may start, also ahead of earlier ones (within lookahead()), when it is
//   independent of every earlier unfinished move (no shared element; nobody removes or fills
//   a bar location another travels over, removes or fills) and the structure stays connected
//   and grounded under every order of the detaches and attaches of all moves started or
//   skipped so far (docs/simulator.md).
enum class DispatchPolicy { sequential, parallel };
std::optional<DispatchPolicy> policyFromString(std::string_view name);
std::string_view toString(DispatchPolicy policy);
std::vector<std::string> policyNames();

// A move that is not finished: in flight, or not started although a later one is considered.
struct Pending {
  const Task* task = nullptr;
  bool started = false;
  bool detached = false;  // its element has left its source location
};

// How many not-yet-started moves, from the first one on, the executor offers.
std::size_t lookahead(DispatchPolicy policy, std::size_t robots);

// The bars whose removal admission() asks about for the moves of one dispatch attempt, in the
// order it asks: the source bars of `pending` moves whose element is still there, then those of
// the `offered` moves (each is asked about with the ones before it pending).
std::vector<std::size_t> pendingDetaches(std::span<const Pending> pending, std::span<const Task* const> offered);

// Empty when `move` may start now; otherwise why not, naming the move it waits for.
// `pending` holds every move in flight and every unstarted move before `move`; `structure` the
// present bars and stored elements, prepared for pendingDetaches() of the attempt.
std::string admission(DispatchPolicy policy, const Task& move, std::span<const Pending> pending,
                      planning::RemovalSeries& structure);

// A breach of the structure in the executor's words ("the structure would fall apart (bar … cut
// off)", "node … would not be on the structure", …).
std::string describe(const planning::LiveStructure& structure, const planning::Breach& breach);

}  // namespace trussmorph::agents
