// The supernodal LDLᵀ factorisation against dense Eigen solves on random sparse matrices built
// like stiffness matrices (elements coupling the dofs of two nodes), its rank updates against a
// fresh factorisation, its rollback, and its zero pivots against the dense null space.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "mechanics/updatable_ldlt.hpp"

using trussmorph::mechanics::UpdatableLdlt;
using SparseMatrix = UpdatableLdlt::SparseMatrix;

namespace {

// Nodes of `per` dofs; each element joins two nodes with the stiffness B Bᵀ (B: 2·per × rank).
struct Element {
  std::vector<int> rows;
  std::vector<double> terms;  // B's columns, one after the other
};

struct System {
  int n = 0;
  std::vector<Element> elements;
  double ground = 0;  // added to every diagonal entry

  Eigen::MatrixXd dense(const std::vector<char>& present) const {
    Eigen::MatrixXd k = ground * Eigen::MatrixXd::Identity(n, n);
    for (std::size_t e = 0; e < elements.size(); ++e) {
      if (!present[e]) continue;
      const Element& el = elements[e];
      const std::size_t m = el.rows.size();
      for (std::size_t t = 0; t < el.terms.size(); t += m) {
        for (std::size_t i = 0; i < m; ++i) {
          for (std::size_t j = 0; j < m; ++j) k(el.rows[i], el.rows[j]) += el.terms[t + i] * el.terms[t + j];
        }
      }
    }
    return k;
  }

  // Every element's entries stored (explicit zeros for absent ones): the one pattern of all states.
  SparseMatrix sparse(const std::vector<char>& present) const {
    const Eigen::MatrixXd k = dense(present);
    std::vector<Eigen::Triplet<double, int>> t;
    for (int i = 0; i < n; ++i) t.emplace_back(i, i, 0.0);
    for (const Element& el : elements) {
      for (const int r : el.rows) {
        for (const int c : el.rows) t.emplace_back(r, c, 0.0);
      }
    }
    SparseMatrix s(n, n);
    s.setFromTriplets(t.begin(), t.end());
    for (int c = 0; c < n; ++c) {
      for (SparseMatrix::InnerIterator it(s, c); it; ++it) it.valueRef() = k(it.row(), c);
    }
    s.makeCompressed();
    return s;
  }
};

System randomSystem(std::mt19937_64& rng, int nodes, int per, int elements, double ground) {
  System s;
  s.n = nodes * per;
  s.ground = ground;
  std::uniform_int_distribution<int> node(0, nodes - 1);
  std::normal_distribution<double> normal(0, 1);
  for (int e = 0; e < elements; ++e) {
    const int a = node(rng);
    int b = node(rng);
    while (b == a) b = node(rng);
    Element el;
    for (const int x : {a, b}) {
      for (int l = 0; l < per; ++l) el.rows.push_back(x * per + l);
    }
    const int rank = 1 + static_cast<int>(rng() % static_cast<unsigned>(2 * per));
    for (int t = 0; t < rank * 2 * per; ++t) el.terms.push_back(normal(rng));
    s.elements.push_back(std::move(el));
  }
  return s;
}

std::vector<double> diagonalOf(const SparseMatrix& k) {
  std::vector<double> d(static_cast<std::size_t>(k.rows()));
  for (Eigen::Index i = 0; i < k.rows(); ++i) d[static_cast<std::size_t>(i)] = k.coeff(i, i);
  return d;
}

double relativeError(const Eigen::VectorXd& x, const Eigen::VectorXd& reference) {
  return (x - reference).norm() / reference.norm();
}

}  // namespace

TEST_CASE("the supernodal factorisation solves random sparse systems as a dense LDLT does") {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const int per = 1 + trial % 3;
    const System s = randomSystem(rng, 5 + trial, per, 8 + 3 * trial, 0.5);
    const std::vector<char> all(s.elements.size(), 1);
    const SparseMatrix k = s.sparse(all);
    UpdatableLdlt f(k);
    REQUIRE_FALSE(f.factorize(k, 0, 1e-12));
    const Eigen::VectorXd b = Eigen::VectorXd::Random(s.n);
    const Eigen::VectorXd reference = s.dense(all).ldlt().solve(b);
    CHECK(relativeError(f.solve(b), reference) < 1e-10);
    // The shift factorises K + shift·I.
    REQUIRE_FALSE(f.factorize(k, 2.0, 1e-12));
    const Eigen::MatrixXd shifted = s.dense(all) + 2.0 * Eigen::MatrixXd::Identity(s.n, s.n);
    CHECK(relativeError(f.solve(b), shifted.ldlt().solve(b)) < 1e-10);
  }
}

TEST_CASE("rank updates give what a fresh factorisation of the changed matrix gives and roll back exactly") {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const System s = randomSystem(rng, 12 + trial, 1 + trial % 3, 30 + 2 * trial, 1.0);
    std::vector<char> present(s.elements.size(), 1);
    SparseMatrix k = s.sparse(present);
    UpdatableLdlt f(k);
    REQUIRE_FALSE(f.factorize(k, 0, 1e-12));
    const Eigen::VectorXd b = Eigen::VectorXd::Random(s.n);
    const Eigen::VectorXd before = f.solve(b);
    // Take a third of the elements away and put one back, term by term and in one pass.
    UpdatableLdlt termByTerm = f;
    std::vector<double> scale = diagonalOf(k);
    std::vector<std::size_t> changed;
    for (std::size_t e = 0; e < s.elements.size(); e += 3) changed.push_back(e);
    for (const std::size_t e : changed) {
      const Element& el = s.elements[e];
      REQUIRE(f.rankUpdate(el.rows, el.terms, -1, scale, 1e-12));
      for (std::size_t t = 0; t < el.terms.size(); t += el.rows.size()) {
        REQUIRE_FALSE(termByTerm.rankOne(el.rows, std::span(el.terms).subspan(t, el.rows.size()), -1, scale, 1e-12));
      }
      present[e] = 0;
    }
    const Eigen::VectorXd updated = f.solve(b);
    // The same arithmetic, so the same numbers.
    CHECK(updated == termByTerm.solve(b));
    const SparseMatrix changedMatrix = s.sparse(present);
    UpdatableLdlt fresh(changedMatrix);
    REQUIRE_FALSE(fresh.factorize(changedMatrix, 0, 1e-12));
    CHECK(relativeError(updated, fresh.solve(b)) < 1e-9);
    CHECK(relativeError(updated, s.dense(present).ldlt().solve(b)) < 1e-9);
    f.rollback();
    CHECK(f.solve(b) == before);
  }
}

TEST_CASE("a singular matrix stops the factorisation at a zero pivot whose null vector the matrix annihilates") {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    // No ground stiffness and rank-deficient elements: the nodes an element leaves alone move freely.
    System s = randomSystem(rng, 6 + trial, 2, 4 + trial, 0.0);
    const std::vector<char> all(s.elements.size(), 1);
    const SparseMatrix k = s.sparse(all);
    const Eigen::MatrixXd dense = s.dense(all);
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(dense);
    UpdatableLdlt f(k);
    const auto zero = f.factorize(k, 0, 1e-10);
    REQUIRE(zero.has_value() == (lu.rank() < s.n));
    if (!zero) continue;
    // The columns before the zero pivot are exact: x = L^-T e_zero solves the leading block.
    const Eigen::VectorXd x = f.nullVector(*zero);
    const Eigen::Index lead = *zero + 1;
    CHECK((dense.topLeftCorner(lead, lead) * x.head(lead)).norm() <= 1e-8 * dense.norm() * x.norm());
  }
}

TEST_CASE("a downdate to a singular matrix is refused and the term by term walk names the zero pivot") {
  // Two 1-dof nodes on one spring to the ground each and one spring between them: taking both
  // ground springs away leaves a free translation.
  const std::vector<int> pair = {0, 1};
  const std::vector<int> first = {0};
  const std::vector<int> second = {1};
  std::vector<Eigen::Triplet<double, int>> t = {{0, 0, 2.0}, {1, 1, 2.0}, {0, 1, -1.0}, {1, 0, -1.0}};
  SparseMatrix k(2, 2);
  k.setFromTriplets(t.begin(), t.end());
  k.makeCompressed();
  UpdatableLdlt f(k);
  REQUIRE_FALSE(f.factorize(k, 0, 1e-10));
  const std::vector<double> scale = {2.0, 2.0};
  const std::vector<double> one = {1.0};
  REQUIRE_FALSE(f.rankOne(first, one, -1, scale, 1e-10));
  f.commit();
  const std::vector<double> groundSpring = {0.0, 1.0};
  CHECK_FALSE(f.rankUpdate(pair, groundSpring, -1, scale, 1e-10));
  f.rollback();
  const auto zero = f.rankOne(second, one, -1, scale, 1e-10);
  REQUIRE(zero.has_value());
  CHECK(*zero == 1);
  const Eigen::VectorXd x = f.nullVector(*zero);
  CHECK(x(0) == Approx(1.0));
  CHECK(x(1) == Approx(1.0));
}

TEST_CASE("a tracked right-hand side follows rank updates and its own changes, and rolls back with the factor") {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    const System s = randomSystem(rng, 12 + trial, 1 + trial % 3, 30 + 2 * trial, 1.0);
    std::vector<char> present(s.elements.size(), 1);
    const SparseMatrix k = s.sparse(present);
    UpdatableLdlt f(k);
    REQUIRE_FALSE(f.factorize(k, 0, 1e-12));
    REQUIRE_FALSE(f.tracking());
    Eigen::VectorXd b = Eigen::VectorXd::Random(s.n);
    f.track(b);
    REQUIRE(f.tracking());
    CHECK(f.solveTracked() == f.solve(b));
    const std::vector<double> scale = diagonalOf(k);
    std::uniform_int_distribution<int> row(0, s.n - 1);
    // Take every third element away, each time also changing the load at two rows (the first
    // commit comes half way, so the second half is rolled back).
    Eigen::VectorXd committedSolution;
    Eigen::VectorXd committedLoad;
    for (std::size_t e = 0; e < s.elements.size(); e += 3) {
      const Element& el = s.elements[e];
      REQUIRE(f.rankUpdate(el.rows, el.terms, -1, scale, 1e-12));
      present[e] = 0;
      const std::vector<int> rows{row(rng), row(rng)};
      const std::vector<double> deltas{0.5, -0.25};
      f.changeTracked(rows, deltas);
      for (std::size_t i = 0; i < rows.size(); ++i) b(rows[i]) += deltas[i];
      const Eigen::VectorXd x = f.solveTracked();
      CHECK(relativeError(x, s.dense(present).ldlt().solve(b)) < 1e-9);
      CHECK(relativeError(x, f.solve(b)) < 1e-12);
      if (e >= s.elements.size() / 2 && committedSolution.size() == 0) {
        f.commit();
        committedSolution = x;
        committedLoad = b;
      }
    }
    REQUIRE(committedSolution.size() > 0);
    f.rollback();
    REQUIRE(f.tracking());
    CHECK(f.solveTracked() == committedSolution);
    // rankOne does not follow the tracked side: tracking stops until a rollback to a tracked state.
    const Element& el = s.elements[1];
    f.rankOne(el.rows, std::span(el.terms).first(el.rows.size()), 1, scale, 1e-12);
    CHECK_FALSE(f.tracking());
    CHECK_THROWS_AS(f.solveTracked(), std::logic_error);
    f.rollback();
    REQUIRE(f.tracking());
    CHECK(f.solveTracked() == committedSolution);
    REQUIRE_FALSE(f.factorize(k, 0, 1e-12));
    CHECK_FALSE(f.tracking());
  }
}
