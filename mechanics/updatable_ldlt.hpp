// A sparse factorisation K = L D Lᵀ (taken over from Eigen's SimplicialLDLT with its natural
// ordering: the caller numbers the unknowns in elimination order) that is changed in place by
// symmetric rank-one updates K ± w wᵀ, solves with the changed K, and can be rolled back to its
// last commit; how StructureSolver follows a plan step by step without refactorising.
//   UpdatableLdlt f(factor.matrixL().nestedExpression(), factor.vectorD());
//   if (!f.rankOne(dofs, w, +1, diagonal, 1e-10)) f.commit();  Eigen::VectorXd u = f.solve(b);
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
  // `strictLower`: L without its unit diagonal, compressed, rows sorted in each column (as
  // SimplicialLDLT stores it); `d` the pivots.
  UpdatableLdlt(const SparseMatrix& strictLower, const Eigen::VectorXd& d);

  Eigen::Index size() const { return d_.size(); }

  // K += sign · w wᵀ, w non-zero only at the rows `rows` (with `values`), which must lie on one
  // path of the elimination tree (a clique of K's pattern, as one element's dofs are). Each pivot
  // it changes must stay above `tolerance` times `scale` (per row, say K's diagonal); at the first
  // that does not, it stops before writing that pivot and returns its column (the factor then
  // holds the columns before it updated).
  std::optional<Eigen::Index> rankOne(std::span<const int> rows, std::span<const double> values, double sign,
                                      std::span<const double> scale, double tolerance);

  // K⁻¹ b.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  // A vector x with K x = 0 when the pivot of column `column` is zero and the columns before it
  // are exact: x = L⁻ᵀ e_column (docs/mechanics.md, "Mechanisms").
  Eigen::VectorXd nullVector(Eigen::Index column) const;

  // Forget the changes since the last commit / undo them.
  void commit();
  void rollback();

 private:
  void save(int column);

  std::vector<int> start_;    // column j's entries are [start_[j], start_[j + 1])
  std::vector<int> row_;
  std::vector<double> value_;
  std::vector<int> parent_;   // elimination tree: the first row below the diagonal, -1 at a root
  Eigen::VectorXd d_;
  std::vector<double> work_;  // the w being propagated; zero between calls

  // undo log: the columns changed since the last commit, their pivots and entries before
  std::vector<char> saved_;
  std::vector<int> savedColumns_;
  std::vector<double> savedPivots_;
  std::vector<double> savedValues_;
};

}  // namespace trussmorph::mechanics
