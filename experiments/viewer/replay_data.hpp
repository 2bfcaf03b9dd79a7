// The data of a replay page: a plan and, optionally, a simulation trace of it, checked to belong
// together and encoded compactly (one JSON object whose arrays are little-endian typed arrays in
// base64; the page's decoder is replay.js, the layout is in docs/viewer.md).
//   checkReplayInputs(plan, &trace, "plan.json", "trace.csv");   // DataError unless they match
//   std::string json = replayDataJson(plan, &trace, "G1 -> G3");
#pragma once

#include <cstddef>
#include <string>

#include "agents/trace.hpp"
#include "planning/plan.hpp"

namespace trussmorph::viewer {

// What one page holds at most (docs/viewer.md): the 10k-bar box pair with K = 64 has ~195,000
// rows and a 9.9 MB page; 600,000 rows keep a page under 30 MB (44 bytes a row).
inline constexpr std::size_t kMaxTraceRows = 600'000;
inline constexpr std::size_t kMaxBarLocations = 100'000;
inline constexpr std::size_t kMaxRobots = 1'024;

// Throws DataError naming the file when the plan fails checkPlan, when the trace (if any) does not
// execute the plan (checkTrace: same elements, moves, paths and structure), or when either is
// beyond the limits above.
void checkReplayInputs(const planning::Plan& plan, const agents::Trace* trace, const std::string& planOrigin,
                       const std::string& traceOrigin);

// The page's data for inputs that passed checkReplayInputs; `trace` may be null (plan mode).
// Safe to embed in a <script> element: no '<' appears in it.
std::string replayDataJson(const planning::Plan& plan, const agents::Trace* trace, const std::string& title);

}  // namespace trussmorph::viewer
