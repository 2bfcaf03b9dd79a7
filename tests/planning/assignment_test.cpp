#include <catch2/catch.hpp>

#include <random>
#include <set>

#include "brute_force_matcher.hpp"
#include "planning/assignment.hpp"

using namespace trussmorph::planning;

TEST_CASE("the assignment solver matches exhaustive search on random rectangular matrices") {
  std::mt19937_64 rng(12345);
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t rows = 1 + rng() % 7;
    const std::size_t cols = 1 + rng() % 7;
    const long range = trial % 3 == 0 ? 3 : 50;  // small ranges force many ties
    std::vector<long> flat(rows * cols);
    std::vector<std::vector<long>> matrix(rows, std::vector<long>(cols));
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < cols; ++c) flat[r * cols + c] = matrix[r][c] = static_cast<long>(rng() % range);
    }
    const Assignment a = solveAssignment(flat, rows, cols);
    INFO("trial " << trial << ": " << rows << "x" << cols);
    REQUIRE(a.cost == testing::subsetAssignment(matrix));
    REQUIRE(a.cost == testing::flowAssignment(matrix));
    REQUIRE(a.pairs.size() == std::min(rows, cols));
    std::set<std::size_t> usedRows, usedCols;
    long sum = 0;
    for (const auto& [r, c] : a.pairs) {
      REQUIRE(r < rows);
      REQUIRE(c < cols);
      usedRows.insert(r);
      usedCols.insert(c);
      sum += matrix[r][c];
    }
    REQUIRE(usedRows.size() == a.pairs.size());
    REQUIRE(usedCols.size() == a.pairs.size());
    REQUIRE(sum == a.cost);
  }
}

TEST_CASE("an empty side gives an empty assignment of cost zero") {
  const Assignment a = solveAssignment({}, 0, 4);
  REQUIRE(a.pairs.empty());
  REQUIRE(a.cost == 0);
}

TEST_CASE("the assignment solver avoids the greedy choice when it is not optimal") {
  // Greedy takes (0,0)=1 and is then forced into (1,1)=100; the optimum is 2 + 3.
  const std::vector<long> costs{1, 2, 3, 100};
  const Assignment a = solveAssignment(costs, 2, 2);
  REQUIRE(a.cost == 5);
  REQUIRE(a.pairs == std::vector<std::pair<std::size_t, std::size_t>>{{0, 1}, {1, 0}});
}

TEST_CASE("the assignment's potentials are dual feasible, tight on its pairs and sum to its cost, so they bound every sub-matrix") {
  std::mt19937_64 rng(77);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t rows = 1 + rng() % 6;
    const std::size_t cols = 1 + rng() % 6;
    const long range = trial % 3 == 0 ? 3 : 40;
    std::vector<long> flat(rows * cols);
    for (long& c : flat) c = static_cast<long>(rng() % range);
    const Assignment a = solveAssignment(flat, rows, cols);
    INFO("trial " << trial << ": " << rows << "x" << cols);
    REQUIRE(a.rowPotential.size() == rows);
    REQUIRE(a.colPotential.size() == cols);
    long sum = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      sum += a.rowPotential[r];
      for (std::size_t c = 0; c < cols; ++c) REQUIRE(a.rowPotential[r] + a.colPotential[c] <= flat[r * cols + c]);
    }
    for (std::size_t c = 0; c < cols; ++c) sum += a.colPotential[c];
    for (const auto& [r, c] : a.pairs) REQUIRE(a.rowPotential[r] + a.colPotential[c] == flat[r * cols + c]);
    const std::vector<long>& larger = rows <= cols ? a.colPotential : a.rowPotential;
    for (long p : larger) REQUIRE(p <= 0);
    REQUIRE(sum == a.cost);
    // The bound on the matrix without one row and one column, against the exhaustive optimum.
    if (rows < 2 || cols < 2) continue;
    const std::size_t dr = rng() % rows;
    const std::size_t dc = rng() % cols;
    std::vector<std::vector<long>> sub;
    for (std::size_t r = 0; r < rows; ++r) {
      if (r == dr) continue;
      sub.emplace_back();
      for (std::size_t c = 0; c < cols; ++c) {
        if (c != dc) sub.back().push_back(flat[r * cols + c]);
      }
    }
    CHECK(testing::subsetAssignment(sub) >= a.cost - a.rowPotential[dr] - a.colPotential[dc]);
  }
}
