#include "mechanics/updatable_ldlt.hpp"

#include <algorithm>

namespace trussmorph::mechanics {

UpdatableLdlt::UpdatableLdlt(const SparseMatrix& strictLower, const Eigen::VectorXd& d) : d_(d) {
  const auto n = static_cast<std::size_t>(d.size());
  start_.assign(strictLower.outerIndexPtr(), strictLower.outerIndexPtr() + n + 1);
  row_.assign(strictLower.innerIndexPtr(), strictLower.innerIndexPtr() + start_[n]);
  value_.assign(strictLower.valuePtr(), strictLower.valuePtr() + start_[n]);
  parent_.assign(n, -1);
  for (std::size_t j = 0; j < n; ++j) {
    if (start_[j] < start_[j + 1]) parent_[j] = row_[static_cast<std::size_t>(start_[j])];
  }
  work_.assign(n, 0.0);
  saved_.assign(n, 0);
}

void UpdatableLdlt::save(int column) {
  const auto j = static_cast<std::size_t>(column);
  if (saved_[j]) return;
  saved_[j] = 1;
  savedColumns_.push_back(column);
  savedPivots_.push_back(d_(column));
  savedValues_.insert(savedValues_.end(), value_.begin() + start_[j], value_.begin() + start_[j + 1]);
}

// Method C1 of Gill, Golub, Murray and Saunders (1974), "Methods for modifying matrix
// factorizations", on the columns of the elimination-tree path from w's first non-zero (Davis and
// Hager, 1999): only those columns change.
std::optional<Eigen::Index> UpdatableLdlt::rankOne(std::span<const int> rows, std::span<const double> values,
                                                   double sign, std::span<const double> scale, double tolerance) {
  const Eigen::Index n = size();
  int column = static_cast<int>(n);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    work_[static_cast<std::size_t>(rows[k])] += values[k];
    column = std::min(column, rows[k]);
  }
  if (column == n) return std::nullopt;
  double alpha = sign;
  std::optional<Eigen::Index> failed;
  // Every entry w gets lies on the path to the root, so clearing each column's entry as the walk
  // passes it leaves work_ zero, also when the walk stops writing at a failed pivot.
  for (int j = column; j >= 0; j = parent_[static_cast<std::size_t>(j)]) {
    const auto uj = static_cast<std::size_t>(j);
    const double p = work_[uj];
    work_[uj] = 0;
    if (failed || p == 0) continue;
    const double dj = d_(j);
    const double updated = dj + alpha * p * p;
    if (!(updated > tolerance * scale[uj])) {
      failed = j;
      continue;
    }
    save(j);
    d_(j) = updated;
    const double beta = p * alpha / updated;
    alpha *= dj / updated;
    for (int q = start_[uj]; q < start_[uj + 1]; ++q) {
      const auto uq = static_cast<std::size_t>(q);
      double& w = work_[static_cast<std::size_t>(row_[uq])];
      w -= p * value_[uq];
      value_[uq] += beta * w;
    }
  }
  return failed;
}

Eigen::VectorXd UpdatableLdlt::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd y = b;
  const auto n = static_cast<std::size_t>(size());
  for (std::size_t j = 0; j < n; ++j) {
    const double yj = y(static_cast<Eigen::Index>(j));
    if (yj == 0) continue;
    for (int q = start_[j]; q < start_[j + 1]; ++q) y(row_[static_cast<std::size_t>(q)]) -= value_[static_cast<std::size_t>(q)] * yj;
  }
  y.array() /= d_.array();
  for (std::size_t j = n; j-- > 0;) {
    double s = y(static_cast<Eigen::Index>(j));
    for (int q = start_[j]; q < start_[j + 1]; ++q) s -= value_[static_cast<std::size_t>(q)] * y(row_[static_cast<std::size_t>(q)]);
    y(static_cast<Eigen::Index>(j)) = s;
  }
  return y;
}

Eigen::VectorXd UpdatableLdlt::nullVector(Eigen::Index column) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(size());
  y(column) = 1;
  for (auto j = static_cast<std::size_t>(column); j-- > 0;) {
    double s = 0;
    for (int q = start_[j]; q < start_[j + 1]; ++q) s -= value_[static_cast<std::size_t>(q)] * y(row_[static_cast<std::size_t>(q)]);
    y(static_cast<Eigen::Index>(j)) = s;
  }
  return y;
}

void UpdatableLdlt::commit() {
  for (const int c : savedColumns_) saved_[static_cast<std::size_t>(c)] = 0;
  savedColumns_.clear();
  savedPivots_.clear();
  savedValues_.clear();
}

void UpdatableLdlt::rollback() {
  std::size_t offset = 0;
  for (std::size_t k = 0; k < savedColumns_.size(); ++k) {
    const auto j = static_cast<std::size_t>(savedColumns_[k]);
    d_(savedColumns_[k]) = savedPivots_[k];
    const auto count = static_cast<std::size_t>(start_[j + 1] - start_[j]);
    std::copy_n(savedValues_.begin() + static_cast<std::ptrdiff_t>(offset), count, value_.begin() + start_[j]);
    offset += count;
  }
  commit();
}

}  // namespace trussmorph::mechanics
