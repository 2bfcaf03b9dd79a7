// Where the K robots start: on distinct ground-touching bars of the source, or in the depot
// beside the structure. Default spread over the footprint, or read from a start file.
//   StartPositions s = defaultStartPositions(plan.source, 4, seed);   // s[i]: bar, or nullopt = depot
//   StartPositions f = readStartPositions(text, "starts.txt", plan.source, 4);
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "planning/lattice.hpp"
#include "planning/structure.hpp"

namespace trussmorph::agents {

using StartPositions = std::vector<std::optional<planning::Bar>>;

// The most robots a simulation takes (docs/formats.md).
inline constexpr int kMaxRobots = 10000;
// Throws UsageError unless 1 <= robots <= kMaxRobots.
void checkRobotCount(int robots);

// Robots stand with their hinge at the bar's first ground end (bar.a when it is on the ground).
planning::Node startNode(const planning::Bar& bar);

// Farthest-point spread over the ground-touching bars (midpoint distance, ties by bar order),
// first pick chosen by `seed`, skipping bars whose start node is taken (one robot hinge per
// node); robots beyond the number of such bars start in the depot.
// Throws UsageError as checkRobotCount.
StartPositions defaultStartPositions(const planning::Structure& source, int robots, std::uint64_t seed);

// One line per robot: "depot" or a bar "(x,y,z)-(x,y,z)" ('#' starts a comment, blank lines
// are skipped). Throws DataError naming `origin` and the line when the count differs from
// `robots`, a bar is malformed, not in the source, not touching the ground, or taken twice (or
// its start node is).
// The largest start file read (kMaxRobots lines of about 20 bytes each fit many times over).
inline constexpr std::uint64_t kMaxStartFileBytes = std::uint64_t{16} << 20;  // 16 MiB
StartPositions readStartPositions(const std::string& text, const std::string& origin,
                                  const planning::Structure& source, int robots);

// The start file text of `starts`: one line per robot, "depot" or the bar.
std::string startPositionsText(const StartPositions& starts);

// Throws DataError when a start is not a ground-touching source bar or two robots share one bar
// or one start node.
void validateStartPositions(const StartPositions& starts, const planning::Structure& source,
                            const std::string& origin);

}  // namespace trussmorph::agents
