#include "mechanics/updatable_ldlt.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include <Eigen/Dense>

namespace trussmorph::mechanics {

namespace {

// Terms one rankUpdate() takes: an element's stiffness has rank at most 6 (12 dofs less its six
// rigid-body motions).
constexpr std::size_t kMaxTerms = 12;

using Block = Eigen::Map<Eigen::MatrixXd>;
using ConstBlock = Eigen::Map<const Eigen::MatrixXd>;

}  // namespace

// The elimination tree and the row pattern of each column of L (Liu's algorithm and the row
// subtrees, as in Davis, "Direct Methods for Sparse Linear Systems", 4.1-4.3); a run of columns
// j, j+1, ... is one supernode while each is the parent of the one before and has one entry less.
UpdatableLdlt::UpdatableLdlt(const SparseMatrix& pattern) {
  if (!pattern.isCompressed() || pattern.rows() != pattern.cols()) {
    throw std::invalid_argument("UpdatableLdlt: the pattern must be square and compressed");
  }
  const auto n = static_cast<int>(pattern.cols());
  const int* outer = pattern.outerIndexPtr();
  const int* inner = pattern.innerIndexPtr();
  parent_.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> ancestor(static_cast<std::size_t>(n), -1);
  for (int k = 0; k < n; ++k) {
    for (int p = outer[k]; p < outer[k + 1]; ++p) {
      for (int i = inner[p], next = 0; i != -1 && i < k; i = next) {
        next = ancestor[static_cast<std::size_t>(i)];
        ancestor[static_cast<std::size_t>(i)] = k;
        if (next == -1) parent_[static_cast<std::size_t>(i)] = k;
      }
    }
  }
  // Row k of L holds the columns on the tree paths from each i < k of K's column k up to k.
  std::vector<int> mark(static_cast<std::size_t>(n), -1);
  auto eachInRow = [&](int k, auto&& visit) {
    mark[static_cast<std::size_t>(k)] = k;
    for (int p = outer[k]; p < outer[k + 1]; ++p) {
      for (int i = inner[p]; i < k && mark[static_cast<std::size_t>(i)] != k; i = parent_[static_cast<std::size_t>(i)]) {
        visit(i);
        mark[static_cast<std::size_t>(i)] = k;
      }
    }
  };
  std::vector<int> count(static_cast<std::size_t>(n), 0);
  for (int k = 0; k < n; ++k) eachInRow(k, [&](int j) { ++count[static_cast<std::size_t>(j)]; });
  supernodeOf_.assign(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const bool extends = j > 0 && parent_[uj - 1] == j && count[uj - 1] == count[uj] + 1;
    if (!extends) {
      first_.push_back(j);
      rowStart_.push_back(static_cast<int>(rows_.size()));
      rows_.push_back(j);
      rows_.resize(rows_.size() + static_cast<std::size_t>(count[uj]));
    }
    supernodeOf_[uj] = static_cast<int>(first_.size()) - 1;
    nonZeros_ += static_cast<std::size_t>(count[uj]);
  }
  first_.push_back(n);
  rowStart_.push_back(static_cast<int>(rows_.size()));
  // The pattern of each supernode's first column, in increasing row order.
  std::vector<int> fill(first_.size(), 0);
  std::fill(mark.begin(), mark.end(), -1);
  for (int k = 0; k < n; ++k) {
    eachInRow(k, [&](int j) {
      const auto s = static_cast<std::size_t>(supernodeOf_[static_cast<std::size_t>(j)]);
      if (first_[s] != j) return;
      rows_[static_cast<std::size_t>(rowStart_[s] + 1 + fill[s]++)] = k;
    });
  }
  valueStart_.assign(first_.size(), 0);
  std::size_t values = 0;
  for (std::size_t s = 0; s + 1 < first_.size(); ++s) {
    valueStart_[s] = values;
    values += static_cast<std::size_t>(height(static_cast<int>(s))) * static_cast<std::size_t>(width(static_cast<int>(s)));
  }
  valueStart_.back() = values;
  for (std::size_t s = 0; s + 1 < first_.size(); ++s) tallest_ = std::max(tallest_, height(static_cast<int>(s)));
  values_.assign(values, 0.0);
  d_ = Eigen::VectorXd::Zero(n);
  work_.assign(static_cast<std::size_t>(n) * (kMaxTerms + 1), 0.0);
  gathered_.assign(static_cast<std::size_t>(tallest_) * (kMaxTerms + 1), 0.0);
  saved_.assign(static_cast<std::size_t>(n), 0);
  forwardSaved_.assign(static_cast<std::size_t>(n), 0);
  onPath_.assign(static_cast<std::size_t>(n), 0);
  forward_ = Eigen::VectorXd::Zero(n);
}

UpdatableLdlt::Column UpdatableLdlt::column(int j) const {
  const auto s = static_cast<std::size_t>(supernodeOf_[static_cast<std::size_t>(j)]);
  const int t = j - first_[s];
  const int h = height(static_cast<int>(s));
  return {valueStart_[s] + static_cast<std::size_t>(t) * static_cast<std::size_t>(h) + static_cast<std::size_t>(t) + 1,
          static_cast<std::size_t>(rowStart_[s] + t + 1), h - t - 1};
}

// Left-looking by supernodes: each supernode gathers the updates of the supernodes below it that
// reach its columns (a dense product each), then factorises its own columns densely.
std::optional<Eigen::Index> UpdatableLdlt::factorize(const SparseMatrix& matrix, double shift, double tolerance) {
  tracking_ = false;
  commit();
  const auto n = static_cast<std::size_t>(size());
  const auto supernodes = first_.size() - 1;
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  const double* value = matrix.valuePtr();
  std::fill(values_.begin(), values_.end(), 0.0);
  std::vector<int> position(n, 0);
  std::vector<int> head(supernodes, -1);
  std::vector<int> next(supernodes, -1);
  std::vector<int> cursor(supernodes, 0);  // the first row not yet passed on to a later supernode
  std::vector<double> diagonal(n, 0.0);
  int widest = 0;
  for (std::size_t s = 0; s < supernodes; ++s) widest = std::max(widest, width(static_cast<int>(s)));
  const auto tallest = static_cast<std::size_t>(tallest_);
  std::vector<double> scaled(tallest * static_cast<std::size_t>(widest));
  std::vector<double> product(tallest * tallest);
  Eigen::VectorXd pivotRow(widest);
  for (std::size_t s = 0; s < supernodes; ++s) {
    const int c0 = first_[s];
    const int w = width(static_cast<int>(s));
    const int h = height(static_cast<int>(s));
    const int* rows = rows_.data() + rowStart_[s];
    for (int r = 0; r < h; ++r) position[static_cast<std::size_t>(rows[r])] = r;
    Block b(values_.data() + valueStart_[s], h, w);
    for (int t = 0; t < w; ++t) {
      const int j = c0 + t;
      for (int p = outer[j]; p < outer[j + 1]; ++p) {
        if (inner[p] < j) continue;
        b(position[static_cast<std::size_t>(inner[p])], t) += value[p];
        if (inner[p] == j) diagonal[static_cast<std::size_t>(j)] = value[p];
      }
      b(t, t) += shift;
    }
    for (int k = head[s]; k != -1;) {
      const auto uk = static_cast<std::size_t>(k);
      const int following = next[uk];
      const int kh = height(k);
      const int kw = width(k);
      const int* krows = rows_.data() + rowStart_[uk];
      const int p = cursor[uk];
      int q = p;
      while (q < kh && krows[q] < c0 + w) ++q;
      const int m = q - p;
      const auto below = ConstBlock(values_.data() + valueStart_[uk], kh, kw).bottomRows(kh - p);
      Block wd(scaled.data(), m, kw);
      wd.noalias() = below.topRows(m) * d_.segment(first_[uk], kw).asDiagonal();
      Block c(product.data(), kh - p, m);
      c.noalias() = below * wd.transpose();
      for (int col = 0; col < m; ++col) {
        const int target = krows[p + col] - c0;
        for (int a = col; a < kh - p; ++a) b(position[static_cast<std::size_t>(krows[p + a])], target) -= c(a, col);
      }
      cursor[uk] = q;
      if (q < kh) {
        const auto later = static_cast<std::size_t>(supernodeOf_[static_cast<std::size_t>(krows[q])]);
        next[uk] = head[later];
        head[later] = k;
      }
      k = following;
    }
    for (int t = 0; t < w; ++t) {
      const int j = c0 + t;
      const double pivot = b(t, t);
      if (!(pivot > tolerance * diagonal[static_cast<std::size_t>(j)])) return j;
      d_(j) = pivot;
      const int rest = h - t - 1;
      const int inside = w - t - 1;
      if (rest == 0) continue;
      auto l = b.col(t).tail(rest);
      pivotRow.head(inside) = l.head(inside);
      l /= pivot;
      if (inside > 0) b.block(t + 1, t + 1, rest, inside).noalias() -= l * pivotRow.head(inside).transpose();
    }
    cursor[s] = w;
    if (h > w) {
      const auto later = static_cast<std::size_t>(supernodeOf_[static_cast<std::size_t>(rows[w])]);
      next[s] = head[later];
      head[later] = static_cast<int>(s);
    }
  }
  return std::nullopt;
}

void UpdatableLdlt::save(int j) {
  const auto uj = static_cast<std::size_t>(j);
  if (saved_[uj]) return;
  saved_[uj] = 1;
  savedColumns_.push_back(j);
  savedPivots_.push_back(d_(j));
  const Column c = column(j);
  savedValues_.insert(savedValues_.end(), values_.begin() + static_cast<std::ptrdiff_t>(c.value),
                      values_.begin() + static_cast<std::ptrdiff_t>(c.value) + c.count);
}

// Method C1 of Gill, Golub, Murray and Saunders (1974), "Methods for modifying matrix
// factorizations", on the columns of the elimination-tree path from w's first non-zero (Davis and
// Hager, 1999): only those columns change.
std::optional<Eigen::Index> UpdatableLdlt::rankOne(std::span<const int> rows, std::span<const double> values,
                                                   double sign, std::span<const double> scale, double tolerance) {
  tracking_ = false;  // it does not follow the tracked right-hand side
  const Eigen::Index n = size();
  int start = static_cast<int>(n);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    work_[static_cast<std::size_t>(rows[k])] += values[k];
    start = std::min(start, rows[k]);
  }
  double alpha = sign;
  std::optional<Eigen::Index> failed;
  // Every entry w gets lies on the path to the root (a column's rows are all its ancestors), so
  // clearing each column's entry as the walk passes it leaves work_ zero, also when the walk stops
  // writing at a failed pivot.
  for (int j = start; j >= 0 && j < n; j = parent_[static_cast<std::size_t>(j)]) {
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
    const Column c = column(j);
    for (int q = 0; q < c.count; ++q) {
      double& lq = values_[c.value + static_cast<std::size_t>(q)];
      double& w = work_[static_cast<std::size_t>(rows_[c.row + static_cast<std::size_t>(q)])];
      w -= p * lq;
      lq += beta * w;
    }
  }
  return failed;
}

// rankOne() for each term in turn, interleaved column by column: term k at column j needs only the
// terms before it at column j and itself at the columns before j, so every value is computed
// from the same operands in the same order, reading each column once instead of once per term.
// The path runs through a supernode's columns one after the other (within a supernode each column
// is the parent of the one before), so the w's of its rows are gathered into one dense block, the
// columns are updated there in register chunks through all terms, and the rows below are scattered
// back for the supernodes above.
//
// While tracking, the block has one more column: the change the columns passed so far make to
// L⁻¹ b at each row below. Forward substitution gives (L⁻¹ b)_i = b_i - Σ_j L_ij (L⁻¹ b)_j, and every
// changed column j and every row i it reaches lie on the path, so row i's entry moves by
// -(L_ij' y_j' - L_ij y_j) summed over the path columns j before it.
bool UpdatableLdlt::rankUpdate(std::span<const int> rows, std::span<const double> terms, double sign,
                               std::span<const double> scale, double tolerance, std::span<const double> loadChange) {
  const Eigen::Index n = size();
  if (rows.empty() || terms.empty()) return true;
  const std::size_t r = terms.size() / rows.size();
  if (r * rows.size() != terms.size() || r > kMaxTerms) {
    throw std::invalid_argument("UpdatableLdlt::rankUpdate: terms must be whole vectors, at most 12");
  }
  const bool track = tracking_;
  const std::size_t stride = r + (track ? 1 : 0);  // per row of work_: the r w's, then the change to L⁻¹ b
  int start = static_cast<int>(n);
  for (std::size_t k = 0; k < r; ++k) {
    for (std::size_t i = 0; i < rows.size(); ++i) work_[static_cast<std::size_t>(rows[i]) * stride + k] += terms[k * rows.size() + i];
  }
  if (!loadChange.empty() && loadChange.size() != rows.size()) {
    throw std::invalid_argument("UpdatableLdlt::rankUpdate: one load change per row");
  }
  if (track) {
    // The change to L⁻¹ b starts as the change to b.
    for (std::size_t i = 0; i < loadChange.size(); ++i) work_[static_cast<std::size_t>(rows[i]) * stride + r] += loadChange[i];
  }
  for (const int row : rows) start = std::min(start, row);
  std::array<double, kMaxTerms> alpha;
  alpha.fill(sign);
  std::array<double, kMaxTerms> p{};
  std::array<double, kMaxTerms> beta{};
  std::array<std::size_t, kMaxTerms> active{};
  const auto cols = static_cast<Eigen::Index>(stride);
  int j = start;
  while (j >= 0 && j < n) {
    const auto s = static_cast<std::size_t>(supernodeOf_[static_cast<std::size_t>(j)]);
    const int t0 = j - first_[s];
    const int h = height(static_cast<int>(s));
    const int w = width(static_cast<int>(s));
    const int* srows = rows_.data() + rowStart_[s];
    const int m = h - t0;  // the rows from column j down
    Block gathered(gathered_.data(), m, cols);
    for (int q = 0; q < m; ++q) {
      double* wq = work_.data() + static_cast<std::size_t>(srows[t0 + q]) * stride;
      for (std::size_t k = 0; k < stride; ++k) gathered(q, static_cast<Eigen::Index>(k)) = wq[k];
      std::fill_n(wq, stride, 0.0);
    }
    Block block(values_.data() + valueStart_[s], h, w);
    for (int t = t0; t < w; ++t) {
      const int row = t - t0;  // column t's row in `gathered`
      const int below = h - t - 1;
      std::size_t live = 0;
      const int jt = first_[s] + t;
      double dj = d_(jt);
      for (std::size_t k = 0; k < r; ++k) {
        p[k] = gathered(row, static_cast<Eigen::Index>(k));
        if (p[k] == 0) continue;
        const double updated = dj + alpha[k] * p[k] * p[k];
        if (!(updated > tolerance * scale[static_cast<std::size_t>(jt)])) {
          // The rows still holding w's are this path's later columns: clear them and give up.
          for (int up = parent_[static_cast<std::size_t>(first_[s] + w - 1)]; up >= 0; up = parent_[static_cast<std::size_t>(up)]) {
            std::fill_n(work_.data() + static_cast<std::size_t>(up) * stride, stride, 0.0);
          }
          return false;
        }
        beta[k] = p[k] * alpha[k] / updated;
        alpha[k] *= dj / updated;
        dj = updated;
        active[live++] = k;
      }
      double* l = block.col(t).data() + t + 1;
      double* wrows = gathered.data() + row + 1;  // term k's rows below column t: wrows + k * m
      double* change = wrows + r * static_cast<std::size_t>(m);  // while tracking
      double yOld = 0;
      double yNew = 0;
      double moved = 0;
      if (track) {
        yOld = forward_(jt);
        moved = gathered(row, static_cast<Eigen::Index>(r));
        yNew = yOld + moved;
        if (moved != 0) {
          saveForward(jt);
          forward_(jt) = yNew;
        }
      }
      if (live == 0) {
        if (moved != 0) Eigen::Map<Eigen::ArrayXd>(change, below) -= moved * Eigen::Map<const Eigen::ArrayXd>(l, below);
        continue;
      }
      save(jt);
      d_(jt) = dj;
      // Each entry of the column takes the terms one after the other; a chunk of entries stays in
      // registers through all of them.
      constexpr int kChunk = 8;
      using Chunk = Eigen::Array<double, kChunk, 1>;
      int q = 0;
      for (; q + kChunk <= below; q += kChunk) {
        Chunk lane = Eigen::Map<const Chunk>(l + q);
        if (track) Eigen::Map<Chunk>(change + q) += yOld * lane;
        for (std::size_t a = 0; a < live; ++a) {
          const std::size_t k = active[a];
          Eigen::Map<Chunk> wk(wrows + k * static_cast<std::size_t>(m) + q);
          wk -= p[k] * lane;
          lane += beta[k] * wk;
        }
        if (track) Eigen::Map<Chunk>(change + q) -= yNew * lane;
        Eigen::Map<Chunk>(l + q) = lane;
      }
      for (; q < below; ++q) {
        if (track) change[q] += yOld * l[q];
        for (std::size_t a = 0; a < live; ++a) {
          const std::size_t k = active[a];
          double& wk = wrows[k * static_cast<std::size_t>(m) + static_cast<std::size_t>(q)];
          wk -= p[k] * l[q];
          l[q] += beta[k] * wk;
        }
        if (track) change[q] -= yNew * l[q];
      }
    }
    for (int q = w - t0; q < m; ++q) {
      double* wq = work_.data() + static_cast<std::size_t>(srows[t0 + q]) * stride;
      for (std::size_t k = 0; k < stride; ++k) wq[k] = gathered(q, static_cast<Eigen::Index>(k));
    }
    j = h > w ? srows[w] : -1;
  }
  return true;
}

void UpdatableLdlt::saveForward(int j) {
  const auto uj = static_cast<std::size_t>(j);
  if (forwardSaved_[uj]) return;
  forwardSaved_[uj] = 1;
  savedForward_.emplace_back(j, forward_(j));
}

void UpdatableLdlt::track(const Eigen::VectorXd& b) {
  commit();
  forward_ = b;
  forwardInPlace(forward_);
  tracking_ = true;
  trackingAtCommit_ = true;
}

// L⁻¹ (b + Δb) - L⁻¹ b = L⁻¹ Δb is non-zero only on the paths from Δb's rows: their union, in
// column order, by forward substitution on its columns alone (work_ holds the substitution).
void UpdatableLdlt::changeTracked(std::span<const int> rows, std::span<const double> deltas) {
  if (!tracking_) throw std::logic_error("UpdatableLdlt::changeTracked: no right-hand side is tracked");
  if (rows.size() != deltas.size()) throw std::invalid_argument("UpdatableLdlt::changeTracked: one delta per row");
  pathColumns_.clear();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    work_[static_cast<std::size_t>(rows[i])] += deltas[i];
    for (int j = rows[i]; j >= 0 && !onPath_[static_cast<std::size_t>(j)]; j = parent_[static_cast<std::size_t>(j)]) {
      onPath_[static_cast<std::size_t>(j)] = 1;
      pathColumns_.push_back(j);
    }
  }
  std::sort(pathColumns_.begin(), pathColumns_.end());
  for (const int j : pathColumns_) {
    const auto uj = static_cast<std::size_t>(j);
    onPath_[uj] = 0;
    const double a = work_[uj];
    work_[uj] = 0;
    if (a == 0) continue;
    saveForward(j);
    forward_(j) += a;
    const Column c = column(j);
    const double* l = values_.data() + c.value;
    const int* below = rows_.data() + c.row;
    for (int q = 0; q < c.count; ++q) work_[static_cast<std::size_t>(below[q])] -= a * l[q];
  }
}

Eigen::VectorXd UpdatableLdlt::solveTracked() const {
  if (!tracking_) throw std::logic_error("UpdatableLdlt::solveTracked: no right-hand side is tracked");
  Eigen::VectorXd y = forward_;
  backwardInPlace(y);
  return y;
}

Eigen::VectorXd UpdatableLdlt::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd y = b;
  forwardInPlace(y);
  backwardInPlace(y);
  return y;
}

void UpdatableLdlt::forwardInPlace(Eigen::VectorXd& y) const {
  const auto supernodes = first_.size() - 1;
  std::vector<double> buffer(static_cast<std::size_t>(tallest_));
  for (std::size_t s = 0; s < supernodes; ++s) {
    const int w = width(static_cast<int>(s));
    const int h = height(static_cast<int>(s));
    const ConstBlock block(values_.data() + valueStart_[s], h, w);
    auto x = y.segment(first_[s], w);
    block.topRows(w).triangularView<Eigen::UnitLower>().solveInPlace(x);
    if (h == w) continue;
    Eigen::Map<Eigen::VectorXd> t(buffer.data(), h - w);
    t.noalias() = block.bottomRows(h - w) * x;
    const int* rows = rows_.data() + rowStart_[s] + w;
    for (int a = 0; a < h - w; ++a) y(rows[a]) -= t(a);
  }
}

void UpdatableLdlt::backwardInPlace(Eigen::VectorXd& y) const {
  const auto supernodes = first_.size() - 1;
  std::vector<double> buffer(static_cast<std::size_t>(tallest_));
  y.array() /= d_.array();
  for (std::size_t s = supernodes; s-- > 0;) {
    const int w = width(static_cast<int>(s));
    const int h = height(static_cast<int>(s));
    const ConstBlock block(values_.data() + valueStart_[s], h, w);
    auto x = y.segment(first_[s], w);
    if (h > w) {
      Eigen::Map<Eigen::VectorXd> t(buffer.data(), h - w);
      const int* rows = rows_.data() + rowStart_[s] + w;
      for (int a = 0; a < h - w; ++a) t(a) = y(rows[a]);
      x.noalias() -= block.bottomRows(h - w).transpose() * t;
    }
    block.topRows(w).triangularView<Eigen::UnitLower>().transpose().solveInPlace(x);
  }
}

Eigen::VectorXd UpdatableLdlt::nullVector(Eigen::Index target) const {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(size());
  y(target) = 1;
  for (auto j = static_cast<int>(target); j-- > 0;) {
    const Column c = column(j);
    double s = 0;
    for (int q = 0; q < c.count; ++q) {
      s -= values_[c.value + static_cast<std::size_t>(q)] * y(rows_[c.row + static_cast<std::size_t>(q)]);
    }
    y(j) = s;
  }
  return y;
}

void UpdatableLdlt::commit() {
  for (const int c : savedColumns_) saved_[static_cast<std::size_t>(c)] = 0;
  savedColumns_.clear();
  savedPivots_.clear();
  savedValues_.clear();
  for (const auto& [c, value] : savedForward_) forwardSaved_[static_cast<std::size_t>(c)] = 0;
  savedForward_.clear();
  trackingAtCommit_ = tracking_;
}

void UpdatableLdlt::rollback() {
  std::size_t offset = 0;
  for (std::size_t k = 0; k < savedColumns_.size(); ++k) {
    const int j = savedColumns_[k];
    d_(j) = savedPivots_[k];
    const Column c = column(j);
    std::copy_n(savedValues_.begin() + static_cast<std::ptrdiff_t>(offset), c.count,
                values_.begin() + static_cast<std::ptrdiff_t>(c.value));
    offset += static_cast<std::size_t>(c.count);
  }
  for (const auto& [c, value] : savedForward_) forward_(c) = value;
  tracking_ = trackingAtCommit_;
  commit();
}

}  // namespace trussmorph::mechanics
