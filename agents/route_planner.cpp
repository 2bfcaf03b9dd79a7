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
  visits_.assign(vertices, Visit{});
}

void RoutePlanner::discover(std::size_t v, double distance, std::size_t predecessor) const {
  Visit& visit = visits_[v];
  visit.distance = distance;
  visit.predecessor = static_cast<std::uint32_t>(predecessor);
  visit.colour = grey;
  touched_.push_back(v);
}

void RoutePlanner::push(std::size_t v) const {
  heap_.push_back(HeapEntry{visits_[v].distance, static_cast<std::uint32_t>(v)});
  siftUp(heap_.size() - 1);
}

void RoutePlanner::decrease(std::size_t v, double distance, std::size_t predecessor) const {
  Visit& visit = visits_[v];
  visit.distance = distance;
  visit.predecessor = static_cast<std::uint32_t>(predecessor);
  heap_[visit.position].distance = distance;
  siftUp(visit.position);
}

std::size_t RoutePlanner::pop() const {
  const std::size_t top = heap_.front().vertex;
  visits_[top].position = kNotInHeap;
  heap_.front() = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) siftDown();
  return top;
}

// Moves heap_[position] up past every parent with a strictly larger distance.
void RoutePlanner::siftUp(std::size_t position) const {
  const HeapEntry moving = heap_[position];
  while (position > 0) {
    const std::size_t parent = (position - 1) / kArity;
    if (!(moving.distance < heap_[parent].distance)) break;
    heap_[position] = heap_[parent];
    visits_[heap_[position].vertex].position = static_cast<std::uint32_t>(position);
    position = parent;
  }
  heap_[position] = moving;
  visits_[moving.vertex].position = static_cast<std::uint32_t>(position);
}

// Moves the root down, each time swapping with its first smallest child while that child's
// distance is strictly smaller.
void RoutePlanner::siftDown() const {
  const std::size_t size = heap_.size();
  const HeapEntry moving = heap_.front();
  std::size_t position = 0;
  for (;;) {
    const std::size_t child = position * kArity + 1;
    if (child >= size) break;
    std::size_t smallest = child;
    for (std::size_t c = child + 1; c < std::min(child + kArity, size); ++c) {
      if (heap_[c].distance < heap_[smallest].distance) smallest = c;
    }
    if (!(heap_[smallest].distance < moving.distance)) break;
    heap_[position] = heap_[smallest];
    visits_[heap_[position].vertex].position = static_cast<std::uint32_t>(position);
    position = smallest;
  }
  heap_[position] = moving;
  visits_[moving.vertex].position = static_cast<std::uint32_t>(position);
}

std::optional<Route> RoutePlanner::finish(std::optional<std::size_t> v) const {
  std::optional<Route> route;
  if (v) {
    route.emplace();
    for (std::size_t at = *v;; at = visits_[at].predecessor) {
      route->push_back(stateOf(at));
      if (visits_[at].predecessor == at) break;
    }
    std::reverse(route->begin(), route->end());
  }
  for (std::size_t t : touched_) visits_[t] = Visit{};
  touched_.clear();
  heap_.clear();
  return route;
}

}  // namespace trussmorph::agents
