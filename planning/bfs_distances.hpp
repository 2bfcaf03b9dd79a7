// Hop distances from a set of sources over any Boost.Graph IncidenceGraph whose vertices are
// 0..n-1: boost::breadth_first_visit with record_distances, used by GridGraph and TrussGraph.
//   std::vector<int> hops = bfsDistances(graph, num_vertices, sources);   // -1 where unreachable
#pragma once

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/visitors.hpp>
#include <boost/property_map/property_map.hpp>
#include <cstddef>
#include <span>
#include <vector>

namespace trussmorph::planning {

namespace bfs_detail {

// The BFS buffer: a FIFO on one vector (each vertex is pushed at most once per source).
class VertexQueue {
 public:
  explicit VertexQueue(std::size_t capacity) { vertices_.reserve(capacity); }
  void push(std::size_t v) { vertices_.push_back(v); }
  std::size_t top() const { return vertices_[head_]; }
  void pop() { ++head_; }
  bool empty() const { return head_ == vertices_.size(); }

 private:
  std::vector<std::size_t> vertices_;
  std::size_t head_ = 0;
};

// A colour map read off the distances: a vertex is white until it has one. record_distances
// ignores gray and black targets, so the search only asks white or not and puts are not needed.
struct ReachedColour {
  using key_type = std::size_t;
  using value_type = boost::default_color_type;
  using reference = boost::default_color_type;
  using category = boost::read_write_property_map_tag;
  const int* dist;
  friend boost::default_color_type get(const ReachedColour& m, std::size_t v) {
    return m.dist[v] < 0 ? boost::white_color : boost::black_color;
  }
  friend void put(const ReachedColour&, std::size_t, boost::default_color_type) {}
};

}  // namespace bfs_detail

template <class Graph>
std::vector<int> bfsDistances(const Graph& g, std::size_t vertices, std::span<const std::size_t> from) {
  std::vector<int> dist(vertices, -1);
  for (std::size_t s : from) dist[s] = 0;
  bfs_detail::VertexQueue queue(vertices + from.size());
  boost::breadth_first_visit(g, from.begin(), from.end(), queue,
                             boost::make_bfs_visitor(boost::record_distances(dist.data(), boost::on_tree_edge())),
                             bfs_detail::ReachedColour{dist.data()});
  return dist;
}

}  // namespace trussmorph::planning
