#include "bench/spread.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace trussmorph::bench {

Spread spreadOf(std::vector<double> samples) {
  if (samples.empty()) throw std::invalid_argument("spreadOf: no samples");
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  const double median = n % 2 == 1 ? samples[n / 2] : (samples[n / 2 - 1] + samples[n / 2]) / 2;
  return Spread{median, samples.front(), samples.back()};
}

Spread scaled(const Spread& s, double factor) { return Spread{s.median * factor, s.min * factor, s.max * factor}; }

Spread ratesOf(const Spread& seconds, double count) {
  return Spread{count / seconds.median, count / seconds.max, count / seconds.min};
}

std::string formatSpread(const Spread& s, int precision) {
  char text[96];
  std::snprintf(text, sizeof text, "%.*f [%.*f, %.*f]", precision, s.median, precision, s.min, precision, s.max);
  return text;
}

}  // namespace trussmorph::bench
