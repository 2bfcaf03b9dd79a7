#include "planning/assignment.hpp"

#include <algorithm>
#include <limits>

namespace trussmorph::planning {

namespace {

// Hungarian method in its shortest-augmenting-path form for k <= n: every one of the k rows gets a
// column. cost(r, c) reads the (possibly transposed) matrix.
template <typename CostFn>
std::vector<std::size_t> assignRows(std::size_t k, std::size_t n, CostFn cost) {
  const long inf = std::numeric_limits<long>::max() / 4;
  std::vector<long> u(k + 1, 0);
  std::vector<long> v(n + 1, 0);
  std::vector<std::size_t> rowOfCol(n + 1, 0);  // 1-based rows, 0 = free; column 0 is the virtual start
  std::vector<std::size_t> way(n + 1, 0);
  std::vector<long> minv(n + 1);
  std::vector<char> used(n + 1);
  for (std::size_t row = 1; row <= k; ++row) {
    rowOfCol[0] = row;
    std::size_t col0 = 0;
    std::fill(minv.begin(), minv.end(), inf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[col0] = 1;
      const std::size_t r0 = rowOfCol[col0];
      long delta = inf;
      std::size_t col1 = 0;
      for (std::size_t c = 1; c <= n; ++c) {
        if (used[c]) continue;
        const long reduced = cost(r0 - 1, c - 1) - u[r0] - v[c];
        if (reduced < minv[c]) {
          minv[c] = reduced;
          way[c] = col0;
        }
        if (minv[c] < delta) {
          delta = minv[c];
          col1 = c;
        }
      }
      for (std::size_t c = 0; c <= n; ++c) {
        if (used[c]) {
          u[rowOfCol[c]] += delta;
          v[c] -= delta;
        } else {
          minv[c] -= delta;
        }
      }
      col0 = col1;
    } while (rowOfCol[col0] != 0);
    do {
      const std::size_t col1 = way[col0];
      rowOfCol[col0] = rowOfCol[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  std::vector<std::size_t> colOfRow(k, 0);
  for (std::size_t c = 1; c <= n; ++c) {
    if (rowOfCol[c] != 0) colOfRow[rowOfCol[c] - 1] = c - 1;
  }
  return colOfRow;
}

}  // namespace

Assignment solveAssignment(std::span<const long> costs, std::size_t rows, std::size_t cols) {
  Assignment result;
  if (rows == 0 || cols == 0) return result;
  if (rows <= cols) {
    const auto colOfRow = assignRows(rows, cols, [&](std::size_t r, std::size_t c) { return costs[r * cols + c]; });
    for (std::size_t r = 0; r < rows; ++r) result.pairs.emplace_back(r, colOfRow[r]);
  } else {
    const auto rowOfCol = assignRows(cols, rows, [&](std::size_t c, std::size_t r) { return costs[r * cols + c]; });
    for (std::size_t c = 0; c < cols; ++c) result.pairs.emplace_back(rowOfCol[c], c);
    std::sort(result.pairs.begin(), result.pairs.end());
  }
  for (const auto& [r, c] : result.pairs) result.cost += costs[r * cols + c];
  return result;
}

}  // namespace trussmorph::planning
