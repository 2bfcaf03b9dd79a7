#include "planning/json_lattice.hpp"

#include <cstdint>
#include <limits>

#include "core/errors.hpp"
#include "core/excerpt.hpp"

namespace trussmorph::planning {

nlohmann::json toJson(const Node& node) { return nlohmann::json::array({node.x, node.y, node.z}); }

nlohmann::json toJson(const Bar& bar) { return nlohmann::json::array({toJson(bar.a), toJson(bar.b)}); }

long long integerFromJson(const nlohmann::json& value, long long lo, long long hi, const std::string& where) {
  const std::string range = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (!value.is_number_integer()) throw DataError(where + ": expected " + range + ", got " + core::excerpt(value));
  const bool tooLarge = value.is_number_unsigned() &&
                        value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max());
  const long long v = tooLarge ? 0 : value.get<long long>();
  if (tooLarge || v < lo || v > hi) throw DataError(where + ": " + core::excerpt(value) + " is out of range: expected " + range);
  return v;
}

Node nodeFromJson(const nlohmann::json& value, const std::string& where, int limit) {
  if (!value.is_array() || value.size() != 3) {
    throw DataError(where + ": a node must be an array of 3 integers, got " + core::excerpt(value));
  }
  int coordinates[3] = {0, 0, 0};
  for (std::size_t i = 0; i < 3; ++i) {
    coordinates[i] = static_cast<int>(integerFromJson(value[i], -limit, limit, where + ": coordinate " + std::to_string(i)));
  }
  return Node{coordinates[0], coordinates[1], coordinates[2]};
}

Bar barFromJson(const nlohmann::json& value, const std::string& where, int limit) {
  if (!value.is_array() || value.size() != 2) {
    throw DataError(where + ": a bar must be an array of 2 nodes, got " + core::excerpt(value));
  }
  const Node p = nodeFromJson(value[0], where, limit);
  const Node q = nodeFromJson(value[1], where, limit);
  if (p == q) throw DataError(where + " " + core::excerpt(value) + ": not a lattice bar: both ends are the same node");
  const auto bar = makeBar(p, q);
  if (!bar) {
    throw DataError(where + " " + core::excerpt(value) + ": not a lattice bar: ends differ by more than 1 in a coordinate");
  }
  return *bar;
}

}  // namespace trussmorph::planning
