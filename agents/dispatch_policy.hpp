// A dispatch policy: which plan moves may start while others are in flight (which robot takes a
// move is the executor's choice). Each policy is one file; dispatch_policies.hpp lists them.
//   std::unique_ptr<DispatchPolicy> policy = findDispatchPolicy("parallel")->make();
//   std::string why = policy->admission(move, pending, structure);   // "" = may start
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "planning/live_structure.hpp"
#include "agents/task.hpp"

namespace trussmorph::agents {

// A move that is not finished: in flight, or not started although a later one is considered.
struct Pending {
  const Task* task = nullptr;
  bool started = false;
  bool detached = false;  // its element has left its source location
};

class DispatchPolicy {
 public:
  virtual ~DispatchPolicy() = default;

  // How many not-yet-started moves, from the first one on, the executor offers (at least 1).
  virtual std::size_t lookahead(std::size_t robots) const = 0;

  // Empty when `move` may start now; otherwise why not, naming the move it waits for.
  // `pending` holds every move in flight and every unstarted move before `move`; `structure` the
  // present bars and stored elements, prepared for pendingDetaches() of the attempt.
  virtual std::string admission(const Task& move, std::span<const Pending> pending,
                                planning::RemovalSeries& structure) const = 0;
};

// The bars whose removal admission() may ask about for the moves of one dispatch attempt, in the
// order it asks: the source bars of `pending` moves whose element is still there, then those of
// the `offered` moves (each is asked about with the ones before it pending).
std::vector<std::size_t> pendingDetaches(std::span<const Pending> pending, std::span<const Task* const> offered);

}  // namespace trussmorph::agents
