// The critical-path policy (the default since #10): the unstarted moves of the earliest
// unfinished epochs (two, or more with many robots: epochsFor()) of the plan's dependency graph
// (agents/move_dependencies.hpp) are offered longest remaining chain first (in plan order with one
// or two robots working), the first unstarted move before them; each is admitted by the window
// policy's rule (independentAndSafe()), a refused one not holding back later ones, and given at
// once the robot that can start it earliest, never one that would have to wait for its way; while
// robots are to spare, a robot whose move would end on a ready move's way steps off it
// (Assignment::stepOff). Robots beyond those its own estimate finds helpful (a list schedule of
// the graph at minimum durations in which no two robots stay at one node at a time, estimate())
// stay in the depot (docs/simulator.md).
#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <queue>
#include <set>
#include <utility>

#include <boost/graph/topological_sort.hpp>
#include <boost/range/iterator_range.hpp>

#include "agents/dispatch_policy.hpp"
#include "agents/log.hpp"
#include "agents/move_dependencies.hpp"
#include "agents/robot_count.hpp"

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
    // tail: the longest chain from a vertex on, its own duration included.
    tail_.assign(n, 0.0);
    for (std::size_t v : reversed) {
      double after = 0;
      for (const auto e : boost::make_iterator_range(boost::out_edges(v, g))) after = std::max(after, tail_[boost::target(e, g)]);
      tail_[v] = duration(v) + after;
    }
    waiting_.assign(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
      for (const auto e : boost::make_iterator_range(boost::out_edges(v, g))) {
        if (g[e].kind != DependencyEdge::Kind::structural) ++waiting_[boost::target(e, g)];
      }
    }
    epochOf_.assign(deps_.moves, 0);
    for (std::size_t k = 0; k < deps_.epochStart.size(); ++k) {
      const std::size_t end = k + 1 < deps_.epochStart.size() ? deps_.epochStart[k + 1] : deps_.moves;
      for (std::size_t m = deps_.epochStart[k]; m < end; ++m) epochOf_[m] = k;
    }
    done_.assign(deps_.moves, 0);
    stays_.clear();
    for (const Task& t : setup.tasks) stays_.push_back(staysOf(t, setup));
    nodes_ = setup.index->nodeCount();
    Assignment a;
    a.byPriority = true;
    a.candidates = 4;
    a.waitless = true;
    a.evictForAll = true;
    a.innerWaits = true;
    a.takeFromWay = true;
    a.refusedYield = true;
    a.stepOff = true;
    const RobotCount used = robotsThatHelp(seconds, setup.robots);
    a.robotsUsed = used.robots;
    planOrder_ = a.robotsUsed <= kPlanOrderRobots;  // after the estimates, which rank by chains
    epochs_ = epochsFor(a.robotsUsed);
    agentsLog().debug("critical-path: {} moves in {} epochs, longest chain {} s; estimate {} s with {} of {} robots working",
                      deps_.moves, deps_.epochStart.size(), n > 0 ? *std::max_element(tail_.begin(), tail_.end()) : 0.0,
                      used.estimate, a.robotsUsed, setup.robots);
    return a;
  }

  std::size_t lookahead(std::size_t robots) const override { return robots; }

  std::vector<const Task*> offer(std::span<const Task> tasks, std::span<const char> started, std::size_t first,
                                 std::size_t) const override {
    std::vector<const Task*> moves;
    if (first >= tasks.size()) return moves;
    const std::size_t last = epochOf_[firstUnfinished_] + epochs_;
    for (std::size_t m = first; m < tasks.size() && epochOf_[m] < last; ++m) {
      if (!started[m]) moves.push_back(&tasks[m]);
    }
    return moves;
  }

  std::string admission(const Task& next, std::span<const Pending> pending,
                        planning::RemovalSeries& structure) const override {
    // Element and bar edges are exactly the dependent pairs (a later move in flight has none
    // to `next`: it would have waited for it), so this is independentAndSafe()'s first half.
    if (!predecessorsDone(next)) return "waits for an earlier move it depends on";
    return safeWithPending(next, pending, structure);
  }

  void prioritize(std::vector<const Task*>& moves) const override {
    std::stable_sort(moves.begin(), moves.end(), [&](const Task* x, const Task* y) { return key(x->move) < key(y->move); });
  }

  bool predecessorsDone(const Task& move) const override { return waiting_[move.move] == 0; }

  void finished(const Task& move) override {
    done_[move.move] = 1;
    for (const auto e : boost::make_iterator_range(boost::out_edges(move.move, deps_.graph))) {
      if (deps_.graph[e].kind != DependencyEdge::Kind::structural) --waiting_[boost::target(e, deps_.graph)];
    }
    while (firstUnfinished_ + 1 < done_.size() && done_[firstUnfinished_]) ++firstUnfinished_;
  }

 private:
  static constexpr std::size_t kEpochs = 2;         // unfinished epochs offered at least
  static constexpr std::size_t kMovesPerRobot = 16;  // and as many as hold this many moves per robot, on average
  static constexpr double kEnough = 0.05;     // robots beyond an estimate this close to the best do not help
  // With this many robots working or fewer, moves are given in plan order, not by chain: the chains
  // barely overlap, so the makespan is the walking and the plan's order keeps consecutive moves
  // near each other (one robot on the 10k box pair: 960,710 s by chain, 799,000 s in plan order;
  // docs/decisions.md).
  static constexpr std::size_t kPlanOrderRobots = 2;
  using Key = std::pair<double, std::size_t>;  // (-tail, move): longest remaining chain first, then plan order
  Key key(std::size_t m) const { return {planOrder_ ? 0.0 : -tail_[m], m}; }

  // How many unfinished epochs are offered with `robots` working: kEpochs, or as many as hold
  // kMovesPerRobot moves per robot at the plan's mean epoch size, so that the offer grows with the
  // robots instead of capping how many can work (a plan of many small epochs, such as the 10k box
  // pair's 3,530 moves in 134, would otherwise keep about 35 busy).
  std::size_t epochsFor(std::size_t robots) const {
    if (deps_.moves == 0) return kEpochs;
    return std::max(kEpochs, (kMovesPerRobot * robots * deps_.epochStart.size() + deps_.moves - 1) / deps_.moves);
  }

  // Where a move's robot stays longest, at minimum durations from the move's start: at its detach
  // (or retrieve) node from the start to the end of its first translate, at its attach (or store)
  // node from the start of its last translate to the end; with its body on a bar at the node
  // meanwhile, no other robot passes there.
  struct Stay {
    std::size_t node = 0;
    double from = 0;
    double to = 0;
  };
  static std::array<Stay, 2> staysOf(const Task& t, const DispatchSetup& setup) {
    const MinimumPhases p = minimumPhases(t, *setup.index, *setup.timing);
    return {Stay{setup.index->nodeId(t.path.front()), 0, p.take + p.firstTranslate},
            Stay{setup.index->nodeId(t.path.back()), p.seconds - p.put - p.lastTranslate, p.seconds}};
  }

  // The policy's own estimate of its makespan with `robots` robots, before the run: a list
  // schedule at minimum durations, without routes. A move is ready once its element and bar
  // predecessors have finished and it lies in the epochsFor(robots) earliest unfinished epochs (what
  // offer() and admission() ask, less the structure's safety); free robots take ready moves in
  // prioritize()'s order, but not one whose stays (stays_) would meet a running move's at a node:
  // two robot hinges are never at one node at a time.
  double estimate(const std::vector<double>& seconds, std::size_t robots) const {
    const DependencyGraph& g = deps_.graph;
    const std::size_t moves = deps_.moves;
    const std::size_t epochs = epochsFor(robots);
    std::vector<std::size_t> waiting(waiting_.begin(), waiting_.begin() + static_cast<std::ptrdiff_t>(moves));
    std::vector<char> done(moves, 0);
    std::set<Key> ready;
    using Event = std::pair<double, std::size_t>;  // (time, move); move == moves: a stay's end
    std::priority_queue<Event, std::vector<Event>, std::greater<>> events;
    std::size_t first = 0;   // the first unfinished move
    std::size_t window = 0;  // moves [0, window) lie in the offered epochs
    const auto widen = [&] {
      if (first == moves) return;
      for (; window < moves && epochOf_[window] < epochOf_[first] + epochs; ++window) {
        if (waiting[window] == 0) ready.insert(key(window));
      }
    };
    double now = 0;
    std::size_t free = robots;
    std::vector<std::vector<std::pair<double, double>>> busy(nodes_);  // per node: running moves' stays
    const auto clear = [&](const Stay& s) {
      std::vector<std::pair<double, double>>& at = busy[s.node];
      std::erase_if(at, [&](const auto& stay) { return stay.second <= now; });
      return std::none_of(at.begin(), at.end(),
                          [&](const auto& stay) { return stay.first < now + s.to && now + s.from < stay.second; });
    };
    widen();
    for (;;) {
      for (auto it = ready.begin(); free > 0 && it != ready.end();) {
        const std::size_t m = it->second;
        if (!std::all_of(stays_[m].begin(), stays_[m].end(), clear)) {
          ++it;
          continue;
        }
        for (const Stay& s : stays_[m]) {
          busy[s.node].emplace_back(now + s.from, now + s.to);
          events.emplace(now + s.to, moves);
        }
        it = ready.erase(it);
        --free;
        events.emplace(now + seconds[m], m);
      }
      if (events.empty()) return now;
      const auto [end, m] = events.top();
      events.pop();
      now = end;
      if (m == moves) continue;
      ++free;
      done[m] = 1;
      for (const auto e : boost::make_iterator_range(boost::out_edges(m, g))) {
        const std::size_t w = boost::target(e, g);
        if (g[e].kind != DependencyEdge::Kind::structural && --waiting[w] == 0 && w < window) ready.insert(key(w));
      }
      while (first < moves && done[first]) ++first;
      widen();
    }
  }

  // The robots that help, judged by estimate(): the fewest (at most `robots`) whose estimate is
  // within kEnough of the estimate with a robot for every move; and that estimate.
  RobotCount robotsThatHelp(const std::vector<double>& seconds, std::size_t robots) const {
    const std::size_t most = std::max<std::size_t>(1, std::min(robots, deps_.moves));
    const double unlimited = estimate(seconds, std::max<std::size_t>(1, deps_.moves));
    return fewestRobotsWithin(most, kEnough, unlimited, [&](std::size_t r) { return estimate(seconds, r); });
  }

  MoveDependencies deps_;
  std::vector<std::array<Stay, 2>> stays_;  // per move: staysOf()
  std::size_t nodes_ = 0;
  std::vector<double> tail_;
  std::vector<std::size_t> epochOf_;
  std::vector<std::size_t> waiting_;  // per vertex: unfinished moves before it by an element or bar edge
  std::vector<char> done_;            // per move: finished
  std::size_t firstUnfinished_ = 0;
  bool planOrder_ = false;            // robots take moves in plan order (kPlanOrderRobots)
  std::size_t epochs_ = kEpochs;      // unfinished epochs offered (epochsFor the robots used)
};

}  // namespace

std::unique_ptr<DispatchPolicy> makeCriticalPathPolicy() { return std::make_unique<CriticalPathPolicy>(); }

}  // namespace trussmorph::agents
