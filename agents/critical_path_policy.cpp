// The critical-path policy (the default since #10): the unstarted moves of the two earliest
// unfinished epochs of the plan's dependency graph (agents/move_dependencies.hpp) are offered in
// plan order and admitted by the window policy's rule (independentAndSafe()); the admitted ones get
// robots longest remaining chain first, each the robot that can start it earliest, never one that
// would have to wait for its way. Robots beyond the most moves the dependency graph runs at once
// (each as early as it allows, at its minimum duration) stay in the depot (docs/simulator.md).
#include <algorithm>
#include <memory>
#include <utility>

#include <boost/graph/topological_sort.hpp>
#include <boost/range/iterator_range.hpp>

#include "agents/dispatch_policy.hpp"
#include "agents/log.hpp"
#include "agents/move_dependencies.hpp"

namespace trussmorph::agents {

namespace {

class CriticalPathPolicy final : public DispatchPolicy {
 public:
  Assignment prepare(const DispatchSetup& setup) override {
    deps_ = moveDependencies(setup.tasks, *setup.source);
    const std::vector<double> seconds = minimumSeconds(setup.tasks, *setup.index, *setup.timing);
    const DependencyGraph& g = deps_.graph;
    const std::size_t n = boost::num_vertices(g);
    const auto duration = [&](std::size_t v) { return v < deps_.moves ? seconds[v] : 0.0; };
    std::vector<std::size_t> reversed;
    reversed.reserve(n);
    boost::topological_sort(g, std::back_inserter(reversed));
    // tail: the longest chain from a vertex on, its own duration included; begin: the earliest
    // start with unlimited robots at minimum durations.
    tail_.assign(n, 0.0);
    for (std::size_t v : reversed) {
      double after = 0;
      for (const auto e : boost::make_iterator_range(boost::out_edges(v, g))) after = std::max(after, tail_[boost::target(e, g)]);
      tail_[v] = duration(v) + after;
    }
    std::vector<double> begin(n, 0.0);
    waiting_.assign(n, 0);
    for (auto v = reversed.rbegin(); v != reversed.rend(); ++v) {
      for (const auto e : boost::make_iterator_range(boost::out_edges(*v, g))) {
        const std::size_t w = boost::target(e, g);
        begin[w] = std::max(begin[w], begin[*v] + duration(*v));
        if (g[e].kind != DependencyEdge::Kind::structural) ++waiting_[w];
      }
    }
    epochOf_.assign(deps_.moves, 0);
    for (std::size_t k = 0; k < deps_.epochStart.size(); ++k) {
      for (std::size_t m = deps_.epochStart[k]; m < deps_.moves; ++m) epochOf_[m] = k;
    }
    done_.assign(deps_.moves, 0);
    Assignment a;
    a.byPriority = true;
    a.candidates = 4;
    a.waitless = true;
    a.evictForAll = true;
    const std::size_t peak = peakConcurrency(begin, seconds);
    a.robotsUsed = std::min(setup.robots, std::max<std::size_t>(1, peak));
    agentsLog().debug("critical-path: {} moves in {} epochs, longest chain {} s, at most {} at once: {} of {} robots work",
                      deps_.moves, deps_.epochStart.size(), n > 0 ? *std::max_element(tail_.begin(), tail_.end()) : 0.0,
                      peak, a.robotsUsed, setup.robots);
    return a;
  }

  std::size_t lookahead(std::size_t robots) const override { return robots; }

  std::vector<const Task*> offer(std::span<const Task> tasks, std::span<const char> started, std::size_t first,
                                 std::size_t) const override {
    std::vector<const Task*> moves;
    if (first >= tasks.size()) return moves;
    const std::size_t last = epochOf_[firstUnfinished_] + kEpochs;
    for (std::size_t m = first; m < tasks.size() && epochOf_[m] < last; ++m) {
      if (!started[m]) moves.push_back(&tasks[m]);
    }
    return moves;
  }

  std::string admission(const Task& next, std::span<const Pending> pending,
                        planning::RemovalSeries& structure) const override {
    // Element and bar edges are exactly the dependent pairs (a later move in flight has none
    // to `next`: it would have waited for it), so this is independentAndSafe()'s first half.
    if (waiting_[next.move] > 0) return "waits for an earlier move it depends on";
    return safeWithPending(next, pending, structure);
  }

  void prioritize(std::vector<const Task*>& moves) const override {
    std::stable_sort(moves.begin(), moves.end(), [&](const Task* x, const Task* y) { return key(x->move) < key(y->move); });
  }

  void finished(const Task& move) override {
    done_[move.move] = 1;
    for (const auto e : boost::make_iterator_range(boost::out_edges(move.move, deps_.graph))) {
      if (deps_.graph[e].kind != DependencyEdge::Kind::structural) --waiting_[boost::target(e, deps_.graph)];
    }
    while (firstUnfinished_ + 1 < done_.size() && done_[firstUnfinished_]) ++firstUnfinished_;
  }

 private:
  static constexpr std::size_t kEpochs = 2;  // how many unfinished epochs are offered
  using Key = std::pair<double, std::size_t>;  // (-tail, move): longest remaining chain first, then plan order
  Key key(std::size_t m) const { return {-tail_[m], m}; }

  // The most moves in flight at once when each starts as early as the graph (epochs included)
  // allows and takes its minimum duration: the robots the policy uses.
  std::size_t peakConcurrency(const std::vector<double>& begin, const std::vector<double>& seconds) const {
    std::vector<std::pair<double, int>> changes;  // (time, +1 start / -1 end), ends first at one time
    for (std::size_t m = 0; m < deps_.moves; ++m) {
      changes.emplace_back(begin[m], 1);
      changes.emplace_back(begin[m] + seconds[m], -1);
    }
    std::sort(changes.begin(), changes.end());
    std::size_t peak = 0;
    long now = 0;
    for (const auto& [t, delta] : changes) {
      now += delta;
      peak = std::max(peak, static_cast<std::size_t>(std::max(now, 0L)));
    }
    return peak;
  }

  MoveDependencies deps_;
  std::vector<double> tail_;
  std::vector<std::size_t> epochOf_;
  std::vector<std::size_t> waiting_;  // per vertex: unfinished moves before it by an element or bar edge
  std::vector<char> done_;            // per move: finished
  std::size_t firstUnfinished_ = 0;
};

}  // namespace

std::unique_ptr<DispatchPolicy> makeCriticalPathPolicy() { return std::make_unique<CriticalPathPolicy>(); }

}  // namespace trussmorph::agents
