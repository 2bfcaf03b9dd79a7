#include "planning/lattice.hpp"

#include <cstdint>
#include <cstdlib>

namespace trussmorph::planning {

std::string_view toString(BarType type) {
  switch (type) {
    case BarType::side: return "side";
    case BarType::diagonal: return "diagonal";
    case BarType::body: return "body";
  }
  return "unknown";
}

std::optional<BarType> barTypeFromString(std::string_view name) {
  if (name == "side") return BarType::side;
  if (name == "diagonal") return BarType::diagonal;
  if (name == "body") return BarType::body;
  return std::nullopt;
}

std::optional<Bar> makeBar(Node p, Node q) {
  const long dx = static_cast<long>(p.x) - q.x;
  const long dy = static_cast<long>(p.y) - q.y;
  const long dz = static_cast<long>(p.z) - q.z;
  if (std::labs(dx) > 1 || std::labs(dy) > 1 || std::labs(dz) > 1) return std::nullopt;
  if (p == q) return std::nullopt;
  if (q < p) return Bar{q, p};
  return Bar{p, q};
}

BarType typeOf(const Bar& bar) {
  const int d = std::abs(bar.a.x - bar.b.x) + std::abs(bar.a.y - bar.b.y) + std::abs(bar.a.z - bar.b.z);
  return static_cast<BarType>(d);  // each difference is 0 or 1, so the sum is the squared length
}

bool touches(const Bar& bar, const Node& node) { return bar.a == node || bar.b == node; }

bool touchesGround(const Bar& bar) { return bar.a.z == 0 || bar.b.z == 0; }

std::optional<Node> sharedNode(const Bar& first, const Bar& second) {
  if (touches(second, first.a)) return first.a;
  if (touches(second, first.b)) return first.b;
  return std::nullopt;
}

std::string toString(const Node& node) {
  std::string text(1, '(');
  text.append(std::to_string(node.x)).append(1, ',').append(std::to_string(node.y)).append(1, ',');
  text.append(std::to_string(node.z)).append(1, ')');
  return text;
}

std::string toString(const Bar& bar) { return toString(bar.a) + "-" + toString(bar.b); }

std::size_t NodeHash::operator()(const Node& n) const noexcept {
  std::uint64_t h = static_cast<std::uint32_t>(n.x);
  h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(n.y);
  h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(n.z);
  h ^= h >> 29;
  return static_cast<std::size_t>(h * 0xBF58476D1CE4E5B9ULL);
}

std::size_t BarHash::operator()(const Bar& bar) const noexcept {
  const NodeHash nh;
  return nh(bar.a) * 31 + nh(bar.b);
}

}  // namespace trussmorph::planning
