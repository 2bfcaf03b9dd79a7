// The dependency graph of a plan's moves: the partial order an execution must respect so that
// every move finds the structure as the plan does and the structure stays sound (docs/simulator.md,
// "The dependency graph of moves"), as a Boost.Graph CSR graph; its critical path.
//   MoveDependencies deps = moveDependencies(tasks, liveStructure(index, plan));
//   CriticalPath cp = criticalPath(deps, minimumSeconds(tasks, index, timing), EdgeKinds::all);
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include <boost/graph/compressed_sparse_row_graph.hpp>

#include "agents/bar_index.hpp"
#include "agents/hinge_timing.hpp"
#include "agents/task.hpp"
#include "planning/live_structure.hpp"

namespace trussmorph::agents {

// Why one vertex comes before another. element: two moves of one element, in plan order. bar: a
// bar location one move removes or fills that the other removes, fills or travels over (task.hpp's
// dependency()). structural: an epoch's move before the join after the epoch, that join before
// the next epoch's moves.
struct DependencyEdge {
  enum class Kind { element, bar, structural };
  Kind kind = Kind::element;
};
using DependencyGraph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, DependencyEdge>;

// Vertices [0, moves) are the moves (plan order); vertex moves + k joins epoch k to epoch k + 1.
// Epochs are consecutive runs of the plan order: epoch k holds the moves [epochStart[k],
// epochStart[k + 1]) (the last one up to `moves`).
struct MoveDependencies {
  std::size_t moves = 0;
  std::vector<std::size_t> epochStart;
  DependencyGraph graph;
};

// All three rules. `source`: the plan's structure at its start over `tasks`' bar and node ids
// (liveStructure()).
MoveDependencies moveDependencies(std::span<const Task> tasks, const planning::LiveStructure& source);
// The element and bar edges only, as one epoch; `barCount` bounds the tasks' bar ids.
MoveDependencies orderDependencies(std::span<const Task> tasks, std::size_t barCount);

// Which edges a critical path follows: the element and bar edges, or all of them.
enum class EdgeKinds { order, all };

struct CriticalPath {
  double seconds = 0;              // the longest chain's total duration
  std::vector<std::size_t> moves;  // that chain's moves, in order
};
// `seconds[m]` is move m's duration; joins take none.
CriticalPath criticalPath(const MoveDependencies& deps, std::span<const double> seconds, EdgeKinds kinds);

// Each move's shortest possible duration from the start of its robot's grip on the element (or
// its retrieve) to the end of its attach or store, whatever the pose: grip + detach (or
// retrieve), each path bar's translate, grip + release at every change of path bar, attach (or
// store). Rotations and swings, which can take no time, are not counted.
std::vector<double> minimumSeconds(std::span<const Task> tasks, const BarIndex& index, const HingeTiming& timing);

// That shortest duration and its parts: the grip + detach (or retrieve), the path's first and
// last translate, and the attach (or store).
struct MinimumPhases {
  double seconds = 0;
  double take = 0;
  double firstTranslate = 0;
  double lastTranslate = 0;
  double put = 0;
};
MinimumPhases minimumPhases(const Task& t, const BarIndex& index, const HingeTiming& timing);

}  // namespace trussmorph::agents
