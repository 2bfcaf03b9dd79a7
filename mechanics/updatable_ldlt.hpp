// A sparse factorisation K = L D Lᵀ in the caller's order of unknowns (the caller numbers them in
// elimination order), stored by supernodes (runs of columns with one row pattern, kept as dense
// blocks) on a pattern fixed at construction: factorised, changed in place by symmetric rank-one
// updates K ± w wᵀ, solved, and rolled back to its last commit; how StructureSolver analyses a
// structure and follows a plan step by step without refactorising. It can also keep one right-hand
// side b half solved (L⁻¹ b), updated along with the factor, so a solve after a change is the
// backward half alone.
//   UpdatableLdlt f(pattern);  if (!f.factorize(k, 0, 1e-10)) u = f.solve(b);
//   if (f.rankUpdate(rows, terms, +1, diagonal, 1e-10)) f.commit(); else f.rollback();
//   f.track(b);  f.rankUpdate(...);  f.changeTracked(rows, deltas);  u = f.solveTracked();
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace trussmorph::mechanics {

class UpdatableLdlt {
 public:
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

  UpdatableLdlt() = default;
  // The symbolic factorisation of `pattern` (symmetric, compressed, both triangles and the whole
  // diagonal stored): every matrix given to factorize() must have this pattern on and below the
  // diagonal (it reads nothing above, which may be left out).
  explicit UpdatableLdlt(const SparseMatrix& pattern);

  Eigen::Index size() const { return static_cast<Eigen::Index>(parent_.size()); }
  // Entries of L below its unit diagonal.
  std::size_t nonZeros() const { return nonZeros_; }

  // Factorises `matrix` + shift·I afresh (forgetting every change). Returns the first column whose
  // pivot is not above tolerance · matrix(j, j), having stopped there, or nothing.
  std::optional<Eigen::Index> factorize(const SparseMatrix& matrix, double shift, double tolerance);

  // K += sign · w wᵀ, w non-zero only at the rows `rows` (with `values`), which must lie on one
  // path of the elimination tree (a clique of K's pattern, as one element's dofs are). Each pivot
  // it changes must stay above `tolerance` times `scale` (per row, say K's diagonal); at the first
  // that does not, it stops before writing that pivot and returns its column (the factor then
  // holds the columns before it updated).
  std::optional<Eigen::Index> rankOne(std::span<const int> rows, std::span<const double> values, double sign,
                                      std::span<const double> scale, double tolerance);
  // The rank-one updates of `terms` (one w after the other, each on `rows`) in one pass over the
  // path: the same arithmetic as rankOne() on each term in turn. Returns false when a pivot would
  // not stay above the tolerance; the factor is then half changed and must be rolled back (rankOne()
  // term by term finds the column).
  // While tracking, `loadChange` (empty, or one value per row) is added to the tracked b at `rows`
  // on the way.
  bool rankUpdate(std::span<const int> rows, std::span<const double> terms, double sign, std::span<const double> scale,
                  double tolerance, std::span<const double> loadChange = {});

  // K⁻¹ b.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  // The tracked right-hand side b: track() stores L⁻¹ b (a forward solve); rankUpdate() keeps it
  // L⁻¹ b for the changed L, walking only the path it changes (the entries of L⁻¹ b off the path
  // depend on no column it changes); changeTracked() adds to b at `rows`, walking their paths;
  // solveTracked() is K⁻¹ b from it by the backward half of solve(). factorize() and rankOne()
  // stop the tracking (tracking() is false) until the next track() or a rollback to a tracked state.
  void track(const Eigen::VectorXd& b);
  void changeTracked(std::span<const int> rows, std::span<const double> deltas);
  bool tracking() const { return tracking_; }
  Eigen::VectorXd solveTracked() const;
  // A vector x with K x = 0 when the pivot of column `column` is zero and the columns before it
  // are exact: x = L⁻ᵀ e_column (docs/mechanics.md, "Mechanisms").
  Eigen::VectorXd nullVector(Eigen::Index column) const;

  // Forget the changes since the last commit / undo them.
  void commit();
  void rollback();

 private:
  // Column j's entries below the diagonal: `count` values from values_[value], their rows from
  // rows_[row].
  struct Column {
    std::size_t value;
    std::size_t row;
    int count;
  };
  Column column(int j) const;
  void save(int column);
  void saveForward(int column);
  void forwardInPlace(Eigen::VectorXd& y) const;
  void backwardInPlace(Eigen::VectorXd& y) const;  // from L⁻¹ b to K⁻¹ b

  // Supernode s: columns [first_[s], first_[s + 1]); rows rows_[rowStart_[s] ...] (its own columns
  // first, then the rows below), values a dense column-major block of height(s) rows from
  // valueStart_[s] (above-diagonal part unused).
  std::vector<int> first_;
  std::vector<int> rowStart_;
  std::vector<std::size_t> valueStart_;
  std::vector<int> rows_;
  std::vector<double> values_;
  std::vector<int> supernodeOf_;  // per column
  std::vector<int> parent_;       // elimination tree: the first row below the diagonal, -1 at a root
  std::size_t nonZeros_ = 0;
  int tallest_ = 0;  // rows of the tallest supernode
  Eigen::VectorXd d_;
  std::vector<double> work_;  // the w's being propagated (row-major, one row per unknown) and, while
                              // tracking, the change to L⁻¹ b after them; zero between calls
  std::vector<double> gathered_;  // rankUpdate: one supernode's rows of work_ (column-major, tallest_ x columns)

  // undo log: the columns changed since the last commit, their pivots and entries before; the
  // tracked entries changed and their values before
  std::vector<char> saved_;
  std::vector<int> savedColumns_;
  std::vector<double> savedPivots_;
  std::vector<double> savedValues_;
  std::vector<char> forwardSaved_;
  std::vector<std::pair<int, double>> savedForward_;

  Eigen::VectorXd forward_;  // L⁻¹ b for the tracked b, while tracking_
  bool tracking_ = false;
  bool trackingAtCommit_ = false;
  std::vector<int> pathColumns_;  // changeTracked(): the columns of the union of the paths
  std::vector<char> onPath_;      // changeTracked(): marks them; zero between calls

  int height(int s) const { return rowStart_[static_cast<std::size_t>(s) + 1] - rowStart_[static_cast<std::size_t>(s)]; }
  int width(int s) const { return first_[static_cast<std::size_t>(s) + 1] - first_[static_cast<std::size_t>(s)]; }
};

}  // namespace trussmorph::mechanics
