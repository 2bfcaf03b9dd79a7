// The spread of repeated measurements: median, minimum and maximum.
//   Spread s = spreadOf({0.12, 0.10, 0.11});   // s.median == 0.11, s.min == 0.10
//   std::string cell = formatSpread(s, 3);      // "0.110 [0.100, 0.120]"
#pragma once

#include <string>
#include <vector>

namespace trussmorph::bench {

struct Spread {
  double median = 0;
  double min = 0;
  double max = 0;
};

// Median of an even count is the mean of the middle two. Throws std::invalid_argument when empty.
Spread spreadOf(std::vector<double> samples);
// Spread scaled by a factor (units) or inverted into rates (count / seconds, min and max swap).
Spread scaled(const Spread& s, double factor);
Spread ratesOf(const Spread& seconds, double count);
std::string formatSpread(const Spread& s, int precision);

}  // namespace trussmorph::bench
