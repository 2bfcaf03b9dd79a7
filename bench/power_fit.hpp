// A power law t = c * n^k fitted to measurements by least squares on log t against log n.
//   PowerFit f = fitPower({{100, 0.01}, {1000, 0.9}});   // f.exponent ~ 1.95
//   double guess = f.at(10000);                           // extrapolated
#pragma once

#include <utility>
#include <vector>

namespace trussmorph::bench {

struct PowerFit {
  double coefficient = 0;
  double exponent = 0;
  double at(double n) const;
};

// Needs at least two points with distinct n, all positive; throws std::invalid_argument otherwise.
PowerFit fitPower(const std::vector<std::pair<double, double>>& points);

}  // namespace trussmorph::bench
