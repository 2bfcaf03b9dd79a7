// The numbers a simulation run is judged by, computed from its result: makespan, per-action
// counts and seconds, loaded and empty steps, waiting, per-robot utilisation, the lower bound and
// the efficiency against it; as text or JSON.
//   SimSummary s = summarize(result, options);
//   printSummary(s, std::cout);   std::cout << toJson(s).dump();
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/executor.hpp"

namespace trussmorph::agents {

struct ActionStats {
  std::size_t count = 0;
  double seconds = 0;
};

struct SimSummary {
  std::string status;
  std::string reason;
  std::string policy;
  int robots = 0;
  std::uint64_t seed = 0;
  double makespan = 0;
  double endTime = 0;
  LowerBound bound;        // of the makespan (lower_bound.hpp)
  std::optional<double> efficiency;  // bound.seconds / makespan (1 without moves); completed runs only
  std::size_t moves = 0;
  std::size_t movesDone = 0;
  std::array<ActionStats, 11> actions{};  // indexed by Action
  std::size_t loadedSteps = 0;            // step rows while carrying an element
  std::size_t emptySteps = 0;
  std::size_t loadedHops = 0;             // translates while carrying: element hops along paths
  double waitSeconds = 0;
  std::vector<double> utilisation;        // per robot: seconds of non-wait actions / endTime
  std::size_t robotsCarrying = 0;         // robots that carried an element (a detach or retrieve row)
  std::uint64_t events = 0;
};

SimSummary summarize(const SimResult& result, const SimOptions& options, std::size_t moves);
nlohmann::json toJson(const SimSummary& summary);
void printSummary(const SimSummary& summary, std::ostream& out);

}  // namespace trussmorph::agents
