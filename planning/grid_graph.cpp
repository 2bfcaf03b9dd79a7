#include "planning/grid_graph.hpp"

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/visitors.hpp>

namespace trussmorph::planning {

namespace {

// The BFS buffer: a FIFO on one vector (each cell is pushed at most once).
class CellQueue {
 public:
  explicit CellQueue(std::size_t capacity) { cells_.reserve(capacity); }
  void push(std::size_t c) { cells_.push_back(c); }
  std::size_t top() const { return cells_[head_]; }
  void pop() { ++head_; }
  bool empty() const { return head_ == cells_.size(); }

 private:
  std::vector<std::size_t> cells_;
  std::size_t head_ = 0;
};

// A colour map read off the distances: a cell is white until it has one. The search only asks
// white or not (the visitors below ignore gray and black targets), so puts are not needed.
struct ReachedColour {
  const int* dist;
};

}  // namespace

}  // namespace trussmorph::planning

namespace boost {
template <>
struct property_traits<trussmorph::planning::ReachedColour> {
  using key_type = std::size_t;
  using value_type = default_color_type;
  using reference = default_color_type;
  using category = read_write_property_map_tag;
};
}  // namespace boost

namespace trussmorph::planning {

namespace {
boost::default_color_type get(const ReachedColour& m, std::size_t c) {
  return m.dist[c] == GridGraph::unreachable ? boost::white_color : boost::black_color;
}
void put(const ReachedColour&, std::size_t, boost::default_color_type) {}
}  // namespace

GridGraph::GridGraph(const LatticeBox& box, std::span<const Bar> bars) : GridGraph(box) {
  for (const Bar& b : bars) add(b);
}

GridGraph GridGraph::filled(const LatticeBox& box) {
  GridGraph g(box);
  const Node lo = box.lo();
  const Node hi = box.hi();
  auto inside = [&](const Node& n) {
    return n.x >= lo.x && n.x <= hi.x && n.y >= lo.y && n.y <= hi.y && n.z >= lo.z && n.z <= hi.z;
  };
  for (int z = lo.z; z <= hi.z; ++z) {
    for (int y = lo.y; y <= hi.y; ++y) {
      for (int x = lo.x; x <= hi.x; ++x) {
        const Node n{x, y, z};
        for (std::size_t d = 0; d < kDirections; ++d) {
          const Node& o = kDirectionOffsets[d];
          if (inside(Node{x + o.x, y + o.y, z + o.z})) g.add(box.cell(n), d);
        }
      }
    }
  }
  return g;
}

void GridGraph::add(std::size_t cell, std::size_t direction) {
  mask_[cell] |= 1U << direction;
  mask_[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(cell) + box_.offset(direction))] |=
      1U << (kDirections + direction);
}

std::vector<int> GridGraph::distances(std::span<const std::size_t> from) const {
  std::vector<int> dist(mask_.size(), unreachable);
  for (std::size_t c : from) dist[c] = 0;
  CellQueue queue(mask_.size());
  boost::breadth_first_visit(*this, from.begin(), from.end(), queue,
                             boost::make_bfs_visitor(boost::record_distances(dist.data(), boost::on_tree_edge())),
                             ReachedColour{dist.data()});
  return dist;
}

}  // namespace trussmorph::planning
