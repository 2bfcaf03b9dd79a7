#include "bench/power_fit.hpp"

#include <cmath>
#include <stdexcept>

namespace trussmorph::bench {

double PowerFit::at(double n) const { return coefficient * std::pow(n, exponent); }

PowerFit fitPower(const std::vector<std::pair<double, double>>& points) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& [n, t] : points) {
    if (n <= 0 || t <= 0) throw std::invalid_argument("fitPower: sizes and times must be positive");
    const double x = std::log(n);
    const double y = std::log(t);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double count = static_cast<double>(points.size());
  const double denominator = count * sxx - sx * sx;
  if (points.size() < 2 || denominator <= 1e-12) throw std::invalid_argument("fitPower: need two distinct sizes");
  const double exponent = (count * sxy - sx * sy) / denominator;
  return PowerFit{std::exp((sy - exponent * sx) / count), exponent};
}

}  // namespace trussmorph::bench
