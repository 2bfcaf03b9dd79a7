#include "agents/route_planner.hpp"

#include <algorithm>

#include "agents/robot.hpp"

namespace trussmorph::agents {

namespace {

struct Edge {
  std::size_t u = 0;
  std::size_t v = 0;
  double seconds = 0;
};

constexpr std::size_t kArity = 4;
constexpr std::size_t kNotInHeap = static_cast<std::size_t>(-1);

}  // namespace

RoutePlanner::RoutePlanner(const BarIndex& index, const HingeTiming& timing) {
  std::vector<Edge> edges;
  for (std::size_t b = 0; b < index.size(); ++b) edges.push_back(Edge{2 * b, 2 * b + 1, timing.translateSeconds(index.bar(b))});
  for (std::size_t n = 0; n < index.nodeCount(); ++n) {
    const planning::Node& node = index.node(n);
    const std::vector<std::size_t>& bars = index.barsAt(n);
    for (std::size_t i = 0; i < bars.size(); ++i) {
      for (std::size_t j = i + 1; j < bars.size(); ++j) {
        const planning::Bar& first = index.bar(bars[i]);
        const planning::Bar& second = index.bar(bars[j]);
        if (!hingeReaches(first, second, node)) continue;
        const double weight = timing.grip_s + timing.release_s +
                              timing.swingSeconds(kMaxHingeDeg - angleAtNodeDeg(first, second, node));
        edges.push_back(Edge{vertexOf({bars[i], index.endOf(bars[i], node)}),
                             vertexOf({bars[j], index.endOf(bars[j], node)}), weight});
      }
    }
  }
  // Each vertex's arcs in the order its edges were made, as an adjacency list would keep them.
  const std::size_t vertices = 2 * index.size();
  first_.assign(vertices + 1, 0);
  for (const Edge& e : edges) {
    ++first_[e.u + 1];
    ++first_[e.v + 1];
  }
  for (std::size_t v = 0; v < vertices; ++v) first_[v + 1] += first_[v];
  arcs_.resize(first_.back());
  std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
  for (const Edge& e : edges) {
    arcs_[next[e.u]++] = Arc{static_cast<std::uint32_t>(e.v), e.seconds};
    arcs_[next[e.v]++] = Arc{static_cast<std::uint32_t>(e.u), e.seconds};
  }
  distance_.assign(vertices, std::numeric_limits<double>::infinity());
  predecessor_.assign(vertices, 0);
  colour_.assign(vertices, white);
  position_.assign(vertices, kNotInHeap);
}

void RoutePlanner::discover(std::size_t v, double distance, std::size_t predecessor) const {
  distance_[v] = distance;
  predecessor_[v] = predecessor;
  colour_[v] = grey;
  touched_.push_back(v);
}

void RoutePlanner::push(std::size_t v) const {
  position_[v] = heap_.size();
  heap_.push_back(v);
  siftUp(heap_.size() - 1);
}

std::size_t RoutePlanner::pop() const {
  const std::size_t top = heap_.front();
  position_[top] = kNotInHeap;
  if (heap_.size() == 1) {
    heap_.pop_back();
    return top;
  }
  heap_.front() = heap_.back();
  position_[heap_.front()] = 0;
  heap_.pop_back();
  siftDown();
  return top;
}

// Moves heap_[position] up past every parent with a strictly larger distance.
void RoutePlanner::siftUp(std::size_t position) const {
  const std::size_t moving = heap_[position];
  const double key = distance_[moving];
  while (position > 0) {
    const std::size_t parent = (position - 1) / kArity;
    if (!(key < distance_[heap_[parent]])) break;
    heap_[position] = heap_[parent];
    position_[heap_[position]] = position;
    position = parent;
  }
  heap_[position] = moving;
  position_[moving] = position;
}

// Moves the root down, each time swapping with its first smallest child while that child's
// distance is strictly smaller.
void RoutePlanner::siftDown() const {
  const std::size_t size = heap_.size();
  const std::size_t moving = heap_.front();
  const double key = distance_[moving];
  std::size_t position = 0;
  for (;;) {
    const std::size_t child = position * kArity + 1;
    if (child >= size) break;
    std::size_t smallest = child;
    for (std::size_t c = child + 1; c < std::min(child + kArity, size); ++c) {
      if (distance_[heap_[c]] < distance_[heap_[smallest]]) smallest = c;
    }
    if (!(distance_[heap_[smallest]] < key)) break;
    heap_[position] = heap_[smallest];
    position_[heap_[position]] = position;
    position = smallest;
  }
  heap_[position] = moving;
  position_[moving] = position;
}

std::optional<Route> RoutePlanner::finish(std::optional<std::size_t> v) const {
  std::optional<Route> route;
  if (v) {
    route.emplace();
    for (std::size_t at = *v;; at = predecessor_[at]) {
      route->push_back(stateOf(at));
      if (predecessor_[at] == at) break;
    }
    std::reverse(route->begin(), route->end());
  }
  for (std::size_t t : touched_) {
    distance_[t] = std::numeric_limits<double>::infinity();
    colour_[t] = white;
    position_[t] = kNotInHeap;
  }
  touched_.clear();
  heap_.clear();
  return route;
}

}  // namespace trussmorph::agents
