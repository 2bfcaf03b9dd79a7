// Exact minimum-cost rectangular assignment (shortest augmenting paths with potentials, O(k²·n)),
// with the optimal dual potentials (a lower bound on the assignments of any sub-matrix).
//   Assignment a = solveAssignment(costs, rows, cols);   // costs row-major, rows*cols entries
//   for (auto [r, c] : a.pairs) ...                      // min(rows, cols) pairs, a.cost their sum
#pragma once

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace trussmorph::planning {

struct Assignment {
  long cost = 0;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (row, column), sorted by row
  // Dual potentials: rowPotential[r] + colPotential[c] <= cost(r, c) for every entry, with equality
  // on the pairs; the larger side's (columns when rows <= cols) are <= 0 and 0 where unpaired, so
  // the sum of all potentials is `cost`. Hence the assignment of the matrix without row r and
  // column c costs at least cost - rowPotential[r] - colPotential[c].
  std::vector<long> rowPotential;
  std::vector<long> colPotential;
};

// Every row (when rows <= cols) or every column (otherwise) gets a distinct partner, minimising the
// total cost. Costs must be non-negative and small enough that sums fit in a long.
Assignment solveAssignment(std::span<const long> costs, std::size_t rows, std::size_t cols);

}  // namespace trussmorph::planning
