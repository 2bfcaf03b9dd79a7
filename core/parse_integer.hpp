// Whole-text integer parsing for command-line options, spec fields and environment variables,
// with an error that names the item and echoes a short, escaped excerpt of the text.
//   const int k = parseInteger<int>(text, "--robots");                               // UsageError
//   const auto n = parseInteger<std::uint64_t, DataError>(text, "spec.json: 'random:cubes'");
#pragma once

#include <charconv>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "core/errors.hpp"
#include "core/excerpt.hpp"

namespace trussmorph::core {

template <typename T, typename Error = UsageError>
T parseInteger(std::string_view text, const std::string& what) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error == std::errc::result_out_of_range) throw Error(what + ": '" + excerpt(text) + "' is out of range");
  if (text.empty() || error != std::errc() || stop != end) {
    const std::string expected = std::is_signed_v<T> ? "an integer" : "a non-negative integer";
    throw Error(what + ": expected " + expected + ", got '" + excerpt(text) + "'");
  }
  return value;
}

}  // namespace trussmorph::core
