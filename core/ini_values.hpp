// Reading a parameter file of named numbers (the timing model, the mechanics): Boost.Program_options
// INI syntax (`key = value`, `# comment`, `[section]`), a fixed set of keys, every value a number.
//   for (const IniValue& v : readIniValues(text, "robot.ini", {"grip_s", "detach_s"}, "timing", known))
//     set(v.key, parseFiniteNumber(v.key, v.value, "robot.ini"));
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace trussmorph::core {

struct IniValue {
  std::string key;
  std::string value;
};

// The key = value lines of `text` in file order. DataError naming `origin` on a syntax error (the
// line, as an excerpt), a key not among `keys` ("unknown <kind> key '…' (known: <known>)") or a
// key without exactly one value.
std::vector<IniValue> readIniValues(const std::string& text, const std::string& origin, std::span<const std::string> keys,
                                    std::string_view kind, const std::string& known);

// The number a whole value spells (std::from_chars); DataError "<origin>: <key> = '<value>': not a
// number" (an excerpt of both) otherwise, or "<origin>: <key>: not a finite number".
double parseFiniteNumber(const std::string& key, const std::string& value, const std::string& origin);

}  // namespace trussmorph::core
