// Doubles as the shortest text that reads back to the same value (std::to_chars, C locale).
//   shortestDouble(0.1) == "0.1";  shortestDouble(1e300) == "1e+300";  shortestDouble(NAN) == "nan"
#pragma once

#include <string>

namespace trussmorph::core {

std::string shortestDouble(double value);

}  // namespace trussmorph::core
