#include "core/number_format.hpp"

#include <charconv>

namespace trussmorph::core {

std::string shortestDouble(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace trussmorph::core
