#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/number_format.hpp"

using trussmorph::core::shortestDouble;

namespace {

// The shortest "%.Ng" text that reads back to v: an independent bound on the length.
std::string shortestPrintf(double v) {
  char text[64];
  for (int digits = 1;; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v) return text;
  }
}

}  // namespace

TEST_CASE("doubles are written in the shortest C-locale form that reads back exactly") {
  for (double v : {0.1, 1.0 / 3.0, 6553.269233854056, 1e-300, 12345678901234567.0, -2.5, 5e-324, 100.0, 0.000125}) {
    INFO(v);
    const std::string text = shortestDouble(v);
    CHECK(text.find(',') == std::string::npos);
    CHECK(std::strtod(text.c_str(), nullptr) == v);
    CHECK(text.size() <= shortestPrintf(v).size());
  }
  CHECK(shortestDouble(12.5) == "12.5");
  CHECK(shortestDouble(3.0) == "3");
  CHECK(shortestDouble(1e300) == "1e+300");
}

TEST_CASE("NaN and infinities are written as nan, inf and -inf") {
  CHECK(shortestDouble(std::numeric_limits<double>::quiet_NaN()) == "nan");
  CHECK(shortestDouble(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(shortestDouble(-std::numeric_limits<double>::infinity()) == "-inf");
}
