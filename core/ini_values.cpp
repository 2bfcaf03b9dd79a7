#include "core/ini_values.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include <boost/program_options.hpp>

#include "core/errors.hpp"
#include "core/excerpt.hpp"

namespace trussmorph::core {

namespace po = boost::program_options;

std::vector<IniValue> readIniValues(const std::string& text, const std::string& origin, std::span<const std::string> keys,
                                    std::string_view kind, const std::string& known) {
  po::options_description description;
  for (const std::string& key : keys) description.add_options()(key.c_str(), po::value<std::string>());
  std::istringstream in(text);
  po::parsed_options parsed(&description);
  try {
    parsed = po::parse_config_file(in, description, false);
  } catch (const po::unknown_option& e) {
    throw DataError(origin + ": unknown " + std::string(kind) + " key '" + excerpt(e.get_option_name()) + "' (known: " + known + ")");
  } catch (const po::invalid_config_file_syntax& e) {
    // Not e.what(): Boost substitutes the line for "%invalid_line%" until none is left, which
    // never ends when the line itself holds that placeholder.
    throw DataError(origin + ": expected 'key = value', a [section] or a # comment, got '" + excerpt(e.tokens()) + "'");
  } catch (const po::error& e) {
    throw DataError(origin + ": " + excerpt(e.what(), 4 * kExcerptLength));
  }
  std::vector<IniValue> values;
  for (const po::option& option : parsed.options) {
    if (option.value.size() != 1) throw DataError(origin + ": " + excerpt(option.string_key) + ": expected one value");
    values.push_back({option.string_key, option.value.front()});
  }
  return values;
}

double parseFiniteNumber(const std::string& key, const std::string& value, const std::string& origin) {
  double number = 0;
  const char* end = value.data() + value.size();
  const auto [stop, error] = std::from_chars(value.data(), end, number);
  if (error != std::errc() || stop != end) {
    throw DataError(origin + ": " + excerpt(key) + " = '" + excerpt(value) + "': not a number");
  }
  if (!std::isfinite(number)) throw DataError(origin + ": " + excerpt(key) + ": not a finite number");
  return number;
}

}  // namespace trussmorph::core
