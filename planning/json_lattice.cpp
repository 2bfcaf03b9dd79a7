#include "planning/json_lattice.hpp"

#include <limits>

#include "core/errors.hpp"

namespace trussmorph::planning {

nlohmann::json toJson(const Node& node) { return nlohmann::json::array({node.x, node.y, node.z}); }

nlohmann::json toJson(const Bar& bar) { return nlohmann::json::array({toJson(bar.a), toJson(bar.b)}); }

Node nodeFromJson(const nlohmann::json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 3) {
    throw DataError(where + ": a node must be an array of 3 integers, got " + value.dump());
  }
  int coordinates[3] = {0, 0, 0};
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json& c = value[i];
    if (!c.is_number_integer()) throw DataError(where + ": coordinate " + c.dump() + " is not an integer in " + value.dump());
    const auto v = c.get<long long>();
    if (v < std::numeric_limits<int>::min() / 2 || v > std::numeric_limits<int>::max() / 2) {
      throw DataError(where + ": coordinate " + c.dump() + " is out of range in " + value.dump());
    }
    coordinates[i] = static_cast<int>(v);
  }
  return Node{coordinates[0], coordinates[1], coordinates[2]};
}

Bar barFromJson(const nlohmann::json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 2) {
    throw DataError(where + ": a bar must be an array of 2 nodes, got " + value.dump());
  }
  const Node p = nodeFromJson(value[0], where);
  const Node q = nodeFromJson(value[1], where);
  if (p == q) throw DataError(where + " " + value.dump() + ": not a lattice bar: both ends are the same node");
  const auto bar = makeBar(p, q);
  if (!bar) {
    throw DataError(where + " " + value.dump() + ": not a lattice bar: ends differ by more than 1 in a coordinate");
  }
  return *bar;
}

}  // namespace trussmorph::planning
