#include "planning/assignment.hpp"

#include <algorithm>
#include <limits>

namespace trussmorph::planning {

namespace {

struct RowAssignment {
  std::vector<std::size_t> colOfRow;
  std::vector<long> u;  // per row
  std::vector<long> v;  // per column: only ever lowered, and only once matched, so <= 0 and 0 where free
};

// Hungarian method in its shortest-augmenting-path form for k <= n: every one of the k rows gets a
// column. cost(r, c) reads the (possibly transposed) matrix.
template <typename CostFn>
RowAssignment assignRows(std::size_t k, std::size_t n, CostFn cost) {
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
  RowAssignment result{std::vector<std::size_t>(k, 0), std::vector<long>(u.begin() + 1, u.end()),
                       std::vector<long>(v.begin() + 1, v.end())};
  for (std::size_t c = 1; c <= n; ++c) {
    if (rowOfCol[c] != 0) result.colOfRow[rowOfCol[c] - 1] = c - 1;
  }
  return result;
}

}  // namespace

Assignment solveAssignment(std::span<const long> costs, std::size_t rows, std::size_t cols) {
  Assignment result;
  if (rows == 0 || cols == 0) {
    result.rowPotential.assign(rows, 0);
    result.colPotential.assign(cols, 0);
    return result;
  }
  if (rows <= cols) {
    RowAssignment a = assignRows(rows, cols, [&](std::size_t r, std::size_t c) { return costs[r * cols + c]; });
    for (std::size_t r = 0; r < rows; ++r) result.pairs.emplace_back(r, a.colOfRow[r]);
    result.rowPotential = std::move(a.u);
    result.colPotential = std::move(a.v);
  } else {
    RowAssignment a = assignRows(cols, rows, [&](std::size_t c, std::size_t r) { return costs[r * cols + c]; });
    for (std::size_t c = 0; c < cols; ++c) result.pairs.emplace_back(a.colOfRow[c], c);
    std::sort(result.pairs.begin(), result.pairs.end());
    result.rowPotential = std::move(a.v);
    result.colPotential = std::move(a.u);
  }
  for (const auto& [r, c] : result.pairs) result.cost += costs[r * cols + c];
  return result;
}

}  // namespace trussmorph::planning
