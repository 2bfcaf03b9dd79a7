// Lattice geometry: integer nodes, bars between neighbouring nodes, and bar types.
//   auto bar = trussmorph::planning::makeBar({0,0,0}, {1,0,1});   // optional<Bar>, diagonal
//   if (bar && typeOf(*bar) == BarType::diagonal) { ... }
#pragma once

#include <compare>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace trussmorph::planning {

// The coordinate range (docs/formats.md). Structure files keep every coordinate within
// +-kStructureCoordinateLimit; plan, trace and start files, which hold the target placed over the
// source, within +-kCoordinateLimit (the placed target lies within the source's box widened by the
// target's size). Arithmetic on coordinates in range, boxes and shifts included, cannot overflow int.
inline constexpr int kStructureCoordinateLimit = 1 << 24;
inline constexpr int kCoordinateLimit = 1 << 26;

// A truss node: an integer point; z >= 0 in a valid structure, the ground is z = 0.
struct Node {
  int x = 0;
  int y = 0;
  int z = 0;
  auto operator<=>(const Node&) const = default;
};

// Bar types are the squared length of the bar.
enum class BarType : int { side = 1, diagonal = 2, body = 3 };

std::string_view toString(BarType type);
std::optional<BarType> barTypeFromString(std::string_view name);

// A bar location between two distinct nodes whose coordinates differ by at most 1 each.
// Always stored with a < b, so equal locations compare equal.
struct Bar {
  Node a;
  Node b;
  auto operator<=>(const Bar&) const = default;
};

// The bar joining p and q, or nullopt when p and q are not lattice neighbours.
std::optional<Bar> makeBar(Node p, Node q);
BarType typeOf(const Bar& bar);
bool touches(const Bar& bar, const Node& node);
bool touchesGround(const Bar& bar);
// The node shared by two bars, if any (the first of a's endpoints that b touches).
std::optional<Node> sharedNode(const Bar& first, const Bar& second);

std::string toString(const Node& node);  // "(x,y,z)"
std::string toString(const Bar& bar);    // "(x,y,z)-(x,y,z)"

struct NodeHash {
  std::size_t operator()(const Node& n) const noexcept;
};
struct BarHash {
  std::size_t operator()(const Bar& bar) const noexcept;
};

}  // namespace trussmorph::planning
