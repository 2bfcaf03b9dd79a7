#include "mechanics/structure_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include "core/errors.hpp"
#include "mechanics/element.hpp"
#include "mechanics/updatable_ldlt.hpp"

namespace trussmorph::mechanics {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
// The dofs are numbered in a minimum-degree order of the nodes (AMD on the node graph: the
// dofs of a node are eliminated together), so the factorisation (UpdatableLdlt) keeps their order
// and needs no permutation.

// A pivot of the LDL^T factorisation this small against its row's diagonal means a zero-energy
// mode: docs/mechanics.md ("Mechanisms") says why 1e-10 separates the two cases on the lattice.
constexpr double kPivotTolerance = 1e-10;
// Equilibrium the solve must meet, relative to the load; anything worse is a bug, not data.
constexpr double kEquilibriumTolerance = 1e-6;
// Values this close (relative) count as equal when the worst member, node or step is named.
constexpr double kTie = 1e-9;
// An updated factorisation is used only while its solve stays this close to equilibrium, for at
// most kRefreshAfter steps and kMaxRankOnes rank-one changes from the factorised state; then the
// matrix is factorised afresh (docs/mechanics.md, "Speed").
constexpr double kUpdateResidual = 1e-10;
constexpr std::size_t kRefreshAfter = 1000;
constexpr std::size_t kMaxRankOnes = 600;

std::string toString(const Point& p) {
  return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + "," + std::to_string(p.z) + ")";
}

Eigen::Vector3d delta(const Member& m) { return Eigen::Vector3d(m.b.x - m.a.x, m.b.y - m.a.y, m.b.z - m.a.z); }

}  // namespace

struct StructureSolver::Impl {
  MechanicsParams params;
  Model model;
  ElementModel elements{Model::frame, MechanicsParams{}};
  Factorisation factorisation = Factorisation::update;
  int perNode;
  std::vector<Member> members;
  std::vector<Point> nodes;               // sorted
  std::vector<int> firstDof;              // per node: its first free dof, -1 on the ground
  std::vector<std::array<std::size_t, 2>> ends;  // per member: node indices of a and b
  std::vector<std::array<int, 12>> memberDofs;   // per member: elementDof of each of its 2·perNode dofs
  std::vector<ElementMatrix> stiffness;   // per member, global coordinates
  std::vector<ElementModel::Geometry> geometry;  // per member
  std::vector<std::vector<int>> slots;    // per member: value index of each (row, col) entry, -1 if fixed
  std::vector<int> diagonalSlot;          // per free dof
  SparseMatrix matrix;  // the stiffness: its lower triangle, on the pattern of every member present
  double parkStiffness = 1;
  Eigen::Index dofs = 0;

  // A member's stiffness on its free dofs as a sum of rank-one terms w wᵀ (computed when first
  // needed): `rows` its free dofs, `terms` the w's one after the other.
  struct RankOnes {
    std::vector<int> rows;
    std::vector<double> terms;
  };
  std::vector<std::optional<RankOnes>> rankOnes;
  // The factorised state: `ldlt` factors `matrix` with exactly the members `based` and the nodes
  // `basedUse` (valid only when `haveBase`), `sinceRefresh` steps after its factorisation.
  UpdatableLdlt ldlt;
  bool haveBase = false;
  std::vector<char> based;
  std::vector<int> basedUse;
  std::size_t sinceRefresh = 0;
  std::size_t factorisations = 0;
  Eigen::VectorXd trackedLoad;  // the load the factor's tracked right-hand side is (after a commit)

  std::size_t nodeIndex(const Point& p) const {
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), p);
    return it != nodes.end() && *it == p ? static_cast<std::size_t>(it - nodes.begin()) : nodes.size();
  }

  int dofOf(std::size_t node, int local) const { return firstDof[node] < 0 ? -1 : firstDof[node] + local; }

  int elementDof(std::size_t member, int k) const { return memberDofs[member][static_cast<std::size_t>(k)]; }

  int slotOf(int row, int col) const {
    const int* inner = matrix.innerIndexPtr();
    const int begin = matrix.outerIndexPtr()[col];
    const int end = matrix.outerIndexPtr()[col + 1];
    const int* found = std::lower_bound(inner + begin, inner + end, row);
    return static_cast<int>(found - inner);
  }

  void build(std::span<const Member> universe) {
    validate(params, "mechanics parameters");
    members.assign(universe.begin(), universe.end());
    for (const Member& m : members) {
      if (m.a == m.b) throw DataError("member " + toString(m.a) + "-" + toString(m.b) + ": its ends coincide");
      nodes.push_back(m.a);
      nodes.push_back(m.b);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    firstDof.assign(nodes.size(), -1);
    std::vector<int> freeIndex(nodes.size(), -1);
    std::vector<std::size_t> free;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].z == 0) continue;
      freeIndex[i] = static_cast<int>(free.size());
      free.push_back(i);
    }
    std::vector<Eigen::Triplet<double, int>> adjacency;
    for (std::size_t i = 0; i < free.size(); ++i) adjacency.emplace_back(static_cast<int>(i), static_cast<int>(i), 1.0);
    for (const Member& m : members) {
      const int a = freeIndex[nodeIndex(m.a)];
      const int b = freeIndex[nodeIndex(m.b)];
      if (a >= 0 && b >= 0) {
        adjacency.emplace_back(a, b, 1.0);
        adjacency.emplace_back(b, a, 1.0);
      }
    }
    SparseMatrix graph(static_cast<Eigen::Index>(free.size()), static_cast<Eigen::Index>(free.size()));
    graph.setFromTriplets(adjacency.begin(), adjacency.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> eliminated;
    Eigen::AMDOrdering<int>()(graph, eliminated);  // eliminated.indices()(k): the k-th node eliminated
    int next = 0;
    for (Eigen::Index k = 0; k < eliminated.size(); ++k) {
      firstDof[free[static_cast<std::size_t>(eliminated.indices()(k))]] = next;
      next += perNode;
    }
    dofs = next;
    const int size = 2 * perNode;
    std::vector<Eigen::Triplet<double, int>> pattern;
    pattern.reserve(members.size() * static_cast<std::size_t>(size * size) + static_cast<std::size_t>(dofs));
    for (int d = 0; d < dofs; ++d) pattern.emplace_back(d, d, 1.0);
    ends.resize(members.size());
    memberDofs.resize(members.size());
    stiffness.resize(members.size());
    geometry.resize(members.size());
    for (std::size_t e = 0; e < members.size(); ++e) {
      ends[e] = {nodeIndex(members[e].a), nodeIndex(members[e].b)};
      for (int k = 0; k < size; ++k) memberDofs[e][static_cast<std::size_t>(k)] = dofOf(ends[e][static_cast<std::size_t>(k / perNode)], k % perNode);
      stiffness[e] = elements.stiffness(delta(members[e]));
      geometry[e] = elements.geometry(delta(members[e]));
      for (int r = 0; r < size; ++r) {
        for (int c = 0; c < size; ++c) {
          const int row = elementDof(e, r);
          const int col = elementDof(e, c);
          if (row >= 0 && col >= 0) pattern.emplace_back(row, col, 1.0);
        }
      }
    }
    SparseMatrix full(dofs, dofs);
    full.setFromTriplets(pattern.begin(), pattern.end());
    full.makeCompressed();
    // Only the lower triangle is kept: the factorisation reads no more, and the residual's product
    // (selfadjointView) reads half the entries.
    matrix = full.triangularView<Eigen::Lower>();
    matrix.makeCompressed();
    rankOnes.resize(members.size());
    slots.resize(members.size());
    for (std::size_t e = 0; e < members.size(); ++e) {
      slots[e].assign(static_cast<std::size_t>(size * size), -1);
      for (int r = 0; r < size; ++r) {
        for (int c = 0; c < size; ++c) {
          const int row = elementDof(e, r);
          const int col = elementDof(e, c);
          if (row >= col && col >= 0) slots[e][static_cast<std::size_t>(r * size + c)] = slotOf(row, col);
        }
      }
    }
    diagonalSlot.resize(static_cast<std::size_t>(dofs));
    for (int d = 0; d < dofs; ++d) diagonalSlot[static_cast<std::size_t>(d)] = slotOf(d, d);
    // Absent nodes get this stiffness on their own dofs: decoupled and unloaded, they stay put.
    parkStiffness = params.youngs_modulus_pa * params.areaM2() / params.side_length_m;
    if (dofs > 0) ldlt = UpdatableLdlt(full);
  }

  struct Loads {
    Eigen::VectorXd free;                                   // per free dof
    Eigen::Vector3d total = Eigen::Vector3d::Zero();        // resultant of every load
    Eigen::Vector3d onGround = Eigen::Vector3d::Zero();     // resultant of the loads on ground nodes
  };

  Loads loadVector(std::span<const std::size_t> present, const LoadCase& loads, const std::vector<int>& use) const {
    Loads out;
    out.free = Eigen::VectorXd::Zero(dofs);
    auto add = [&](std::size_t node, const Eigen::Vector3d& force) {
      out.total += force;
      if (firstDof[node] < 0) {
        out.onGround += force;
      } else {
        out.free.segment<3>(firstDof[node]) += force;
      }
    };
    const double g = params.gravity_m_s2;
    for (const std::size_t e : present) {
      const Eigen::Vector3d half(0, 0, -0.5 * params.barMassKg(members[e].squaredLength()) * g);
      add(ends[e][0], half);
      add(ends[e][1], half);
    }
    auto nodeFor = [&](const Point& p, const char* what) {
      const std::size_t node = nodeIndex(p);
      if (node == nodes.size() || use[node] == 0) {
        throw DataError(std::string(what) + " at " + toString(p) + ": not a node of the structure");
      }
      return node;
    };
    for (const PointMass& m : loads.masses) {
      if (!std::isfinite(m.kg) || m.kg < 0) throw DataError("mass at " + toString(m.at) + ": not a mass >= 0 kg");
      add(nodeFor(m.at, "mass"), Eigen::Vector3d(0, 0, -m.kg * g));
    }
    for (const PointForce& p : loads.forces) {
      if (!p.newtons.allFinite()) throw DataError("load at " + toString(p.at) + ": not a finite force");
      add(nodeFor(p.at, "load"), p.newtons);
    }
    return out;
  }

  void assemble(std::span<const std::size_t> present, const std::vector<int>& use) {
    double* values = matrix.valuePtr();
    std::fill(values, values + matrix.nonZeros(), 0.0);
    const int size = 2 * perNode;
    for (const std::size_t e : present) {
      const ElementMatrix& k = stiffness[e];
      const std::vector<int>& slot = slots[e];
      for (int r = 0; r < size; ++r) {
        for (int c = 0; c < size; ++c) {
          const int s = slot[static_cast<std::size_t>(r * size + c)];
          if (s >= 0) values[s] += k(r, c);
        }
      }
    }
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (use[n] != 0 || firstDof[n] < 0) continue;
      for (int l = 0; l < perNode; ++l) values[diagonalSlot[static_cast<std::size_t>(firstDof[n] + l)]] = parkStiffness;
    }
  }

  // A zero-energy mode by inverse iteration on K + sigma I (sigma far below every non-zero
  // eigenvalue, so the iteration converges to the null space in a few steps).
  std::vector<Point> modeNodes(const std::vector<int>& use) {
    const double* values = matrix.valuePtr();
    double scale = 0;
    for (Eigen::Index j = 0; j < dofs; ++j) scale = std::max(scale, values[diagonalSlot[static_cast<std::size_t>(j)]]);
    if (ldlt.factorize(matrix, 1e-9 * scale, 0)) throw std::logic_error("shifted stiffness not positive definite");
    Eigen::VectorXd x(dofs);
    for (Eigen::Index j = 0; j < dofs; ++j) x(j) = 1.0 + 0.5 * std::sin(0.7 * static_cast<double>(j) + 1.0);
    for (int iteration = 0; iteration < 6; ++iteration) {
      x = ldlt.solve(x);
      x /= x.cwiseAbs().maxCoeff();
    }
    std::vector<Point> out;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (use[n] == 0 || firstDof[n] < 0) continue;
      if (x.segment(firstDof[n], perNode).cwiseAbs().maxCoeff() > 1e-3) out.push_back(nodes[n]);
    }
    return out;
  }

  const RankOnes& rankOnesOf(std::size_t e) {
    std::optional<RankOnes>& cached = rankOnes[e];
    if (cached) return *cached;
    RankOnes r;
    std::vector<int> local;
    for (int k = 0; k < 2 * perNode; ++k) {
      if (elementDof(e, k) < 0) continue;
      local.push_back(k);
      r.rows.push_back(elementDof(e, k));
    }
    const auto m = static_cast<Eigen::Index>(local.size());
    if (m == 0) {
      cached = std::move(r);
      return *cached;
    }
    Eigen::MatrixXd sub(m, m);
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = 0; j < m; ++j) sub(i, j) = stiffness[e](local[static_cast<std::size_t>(i)], local[static_cast<std::size_t>(j)]);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(sub);
    const double largest = eigen.eigenvalues().cwiseAbs().maxCoeff();
    for (Eigen::Index k = 0; k < m; ++k) {
      const double lambda = eigen.eigenvalues()(k);
      if (lambda <= 1e-12 * largest) continue;
      const Eigen::VectorXd w = std::sqrt(lambda) * eigen.eigenvectors().col(k);
      r.terms.insert(r.terms.end(), w.data(), w.data() + m);
    }
    cached = std::move(r);
    return *cached;
  }

  void addToMatrix(std::size_t e, double sign) {
    double* values = matrix.valuePtr();
    const int size = 2 * perNode;
    for (int r = 0; r < size; ++r) {
      for (int c = 0; c < size; ++c) {
        const int slot = slots[e][static_cast<std::size_t>(r * size + c)];
        if (slot >= 0) values[slot] += sign * stiffness[e](r, c);
      }
    }
  }

  void parkInMatrix(std::size_t node, double sign) {
    for (int l = 0; l < perNode; ++l) {
      matrix.valuePtr()[diagonalSlot[static_cast<std::size_t>(firstDof[node] + l)]] += sign * parkStiffness;
    }
  }

  // The changes from the factorised state to `present` / `use`, additions first (so that no
  // intermediate matrix is singular unless the final one is).
  struct Change {
    bool member = true;   // a member's stiffness, else a node's park stiffness
    std::size_t id = 0;
    double sign = 1;
  };
  std::vector<Change> changesFromBase(std::span<const std::size_t> present, const std::vector<int>& use) const {
    std::vector<char> now(members.size(), 0);
    for (const std::size_t e : present) now[e] = 1;
    std::vector<Change> out;
    for (std::size_t e = 0; e < members.size(); ++e) {
      if (now[e] && !based[e]) out.push_back({true, e, 1});
    }
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (firstDof[n] >= 0 && use[n] == 0 && basedUse[n] != 0) out.push_back({false, n, 1});
    }
    for (std::size_t e = 0; e < members.size(); ++e) {
      if (!now[e] && based[e]) out.push_back({true, e, -1});
    }
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (firstDof[n] >= 0 && use[n] != 0 && basedUse[n] == 0) out.push_back({false, n, -1});
    }
    return out;
  }

  std::size_t rankOneCount(const std::vector<Change>& changes) {
    std::size_t count = 0;
    for (const Change& c : changes) {
      count += c.member ? rankOnesOf(c.id).terms.size() / std::max<std::size_t>(1, rankOnesOf(c.id).rows.size())
                        : static_cast<std::size_t>(perNode);
    }
    return count;
  }

  std::vector<Point> modeNodesOf(const Eigen::VectorXd& x, const std::vector<int>& use) const {
    const double largest = x.cwiseAbs().maxCoeff();
    std::vector<Point> out;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (use[n] == 0 || firstDof[n] < 0) continue;
      if (x.segment(firstDof[n], perNode).cwiseAbs().maxCoeff() > 1e-3 * largest) out.push_back(nodes[n]);
    }
    return out;
  }

  // The entries of `pending` at `rows`, taken out of it (zeroed there).
  static std::span<const double> take(Eigen::VectorXd& pending, std::span<const int> rows, std::vector<double>& into) {
    into.clear();
    for (const int row : rows) {
      into.push_back(pending(row));
      pending(row) = 0;
    }
    return into;
  }

  // Applies `changes` to the factorisation by rank-one updates, stopping at the first pivot that
  // does not stay above the tolerance; returns its column. `together`: each member's terms in one
  // pass (rankUpdate), which on a failure says only that there is one (the column is size()); it
  // also carries the tracked load's change `pending` at each change's rows, taking it out.
  std::optional<Eigen::Index> applyChanges(const std::vector<Change>& changes, std::span<const double> diagonal,
                                           bool together, Eigen::VectorXd& pending) {
    std::vector<double> carried;
    for (const Change& c : changes) {
      std::optional<Eigen::Index> zeroPivot;
      if (c.member) {
        const RankOnes& r = rankOnesOf(c.id);
        if (together) {
          if (!ldlt.rankUpdate(r.rows, r.terms, c.sign, diagonal, kPivotTolerance, take(pending, r.rows, carried))) {
            return ldlt.size();
          }
          continue;
        }
        for (std::size_t t = 0; t < r.terms.size() && !zeroPivot; t += r.rows.size()) {
          zeroPivot = ldlt.rankOne(r.rows, std::span(r.terms).subspan(t, r.rows.size()), c.sign, diagonal, kPivotTolerance);
        }
      } else if (together) {
        // The node's dofs each get sqrt(park) e_l: one term per dof.
        std::array<int, 6> rows{};
        std::array<double, 36> terms{};
        for (int l = 0; l < perNode; ++l) {
          rows[static_cast<std::size_t>(l)] = firstDof[c.id] + l;
          terms[static_cast<std::size_t>(l * perNode + l)] = std::sqrt(parkStiffness);
        }
        const auto n = static_cast<std::size_t>(perNode);
        if (!ldlt.rankUpdate(std::span(rows).first(n), std::span(terms).first(n * n), c.sign, diagonal, kPivotTolerance,
                             take(pending, std::span(rows).first(n), carried))) {
          return ldlt.size();
        }
      } else {
        const double w = std::sqrt(parkStiffness);
        for (int l = 0; l < perNode && !zeroPivot; ++l) {
          const int row = firstDof[c.id] + l;
          zeroPivot = ldlt.rankOne(std::span(&row, 1), std::span(&w, 1), c.sign, diagonal, kPivotTolerance);
        }
      }
      if (zeroPivot) return zeroPivot;
    }
    return std::nullopt;
  }

  // K⁻¹ f on the updated factor: the factor tracks the last committed load and the rank updates
  // carried its change at their rows, so only the rest of the change, `pending`, is carried now;
  // without tracking (a term by term walk ran), a full solve.
  Eigen::VectorXd solveUpdated(const Eigen::VectorXd& f, const Eigen::VectorXd& pending) {
    if (!ldlt.tracking()) return ldlt.solve(f);
    std::vector<int> rows;
    std::vector<double> deltas;
    for (Eigen::Index i = 0; i < pending.size(); ++i) {
      if (pending(i) == 0) continue;
      rows.push_back(static_cast<int>(i));
      deltas.push_back(pending(i));
    }
    ldlt.changeTracked(rows, deltas);
    return ldlt.solveTracked();
  }

  // Follows the factorised state to `present` by rank-one changes. Returns false when the result
  // cannot be trusted (its residual), leaving the factorised state as it was; otherwise fills `out`
  // (with the mode when the new state is a mechanism, after which the factorised state is again
  // the one before) and `u`.
  bool updateTo(const std::vector<int>& use, const std::vector<Change>& changes,
                const Eigen::VectorXd& f, Analysis& out, Eigen::VectorXd& u) {
    // A pivot is judged against its row's diagonal before or after the change, the larger: an
    // updated pivot of a dof that lost all its stiffness is round-off of the old diagonal, where a
    // fresh factorisation finds an exact zero.
    std::vector<double> diagonal(static_cast<std::size_t>(dofs));
    for (std::size_t d = 0; d < diagonal.size(); ++d) diagonal[d] = matrix.valuePtr()[diagonalSlot[d]];
    for (const Change& c : changes) {
      if (c.member) {
        addToMatrix(c.id, c.sign);
      } else {
        parkInMatrix(c.id, c.sign);
      }
    }
    for (std::size_t d = 0; d < diagonal.size(); ++d) diagonal[d] = std::max(diagonal[d], matrix.valuePtr()[diagonalSlot[d]]);
    Eigen::VectorXd pending = f - trackedLoad;
    std::optional<Eigen::Index> zeroPivot = applyChanges(changes, diagonal, true, pending);
    if (zeroPivot) {
      ldlt.rollback();
      zeroPivot = applyChanges(changes, diagonal, false, pending);
    }
    bool trusted = true;
    if (zeroPivot) {
      out.mechanism = true;
      out.modeNodes = modeNodesOf(ldlt.nullVector(*zeroPivot), use);
    } else {
      u = solveUpdated(f, pending);
      const double load = f.norm();
      out.residual = load > 0 ? (matrix.selfadjointView<Eigen::Lower>() * u - f).norm() / load : 0.0;
      trusted = out.residual <= kUpdateResidual;
    }
    if (!trusted || zeroPivot) {
      ldlt.rollback();
      for (const Change& c : changes) {
        if (c.member) {
          addToMatrix(c.id, -c.sign);
        } else {
          parkInMatrix(c.id, -c.sign);
        }
      }
      return trusted;
    }
    ldlt.commit();
    trackedLoad = f;
    for (const Change& c : changes) {
      if (c.member) based[c.id] = c.sign > 0 ? 1 : 0;
    }
    basedUse = use;
    ++sinceRefresh;
    return true;
  }

  // Factorises the matrix of `present` afresh; it becomes the factorised state unless it is a
  // mechanism.
  void refresh(std::span<const std::size_t> present, const std::vector<int>& use, const Eigen::VectorXd& f,
               Analysis& out, Eigen::VectorXd& u) {
    haveBase = false;
    assemble(present, use);
    ++factorisations;
    if (ldlt.factorize(matrix, 0, kPivotTolerance)) {
      out.mechanism = true;
      out.modeNodes = modeNodes(use);
      return;
    }
    ldlt.track(f);
    trackedLoad = f;
    u = ldlt.solveTracked();
    const double load = f.norm();
    out.residual = load > 0 ? (matrix.selfadjointView<Eigen::Lower>() * u - f).norm() / load : 0.0;
    if (factorisation == Factorisation::update) {
      based.assign(members.size(), 0);
      for (const std::size_t e : present) based[e] = 1;
      basedUse = use;
      sinceRefresh = 0;
      haveBase = true;
    }
  }

  Analysis solve(std::span<const std::size_t> present, const LoadCase& loads) {
    std::vector<int> use(nodes.size(), 0);
    for (const std::size_t e : present) {
      if (e >= members.size()) throw std::out_of_range("StructureSolver::solve: member index out of range");
      ++use[ends[e][0]];
      ++use[ends[e][1]];
    }
    Analysis out;
    std::vector<std::size_t> used;  // the index of each of out.nodes
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (use[n] == 0) continue;
      out.nodes.push_back(nodes[n]);
      used.push_back(n);
    }
    const Loads l = loadVector(present, loads, use);
    const Eigen::VectorXd& f = l.free;
    out.totalLoadN = l.total;
    Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs);
    if (dofs > 0) {
      bool done = false;
      if (haveBase && sinceRefresh < kRefreshAfter) {
        const std::vector<Change> changes = changesFromBase(present, use);
        if (rankOneCount(changes) <= kMaxRankOnes) {
          Analysis tried = out;
          done = updateTo(use, changes, f, tried, u);
          if (done) out = std::move(tried);
        }
      }
      if (!done) refresh(present, use, f, out, u);
      if (out.mechanism) return out;
    }
    results(present, used, u, l.onGround, out);
    return out;
  }

  void results(std::span<const std::size_t> present, std::span<const std::size_t> used, const Eigen::VectorXd& u,
               const Eigen::Vector3d& groundLoads, Analysis& out) const {
    const int size = 2 * perNode;
    Eigen::Vector3d groundEnds = Eigen::Vector3d::Zero();  // forces the elements take from the ground
    out.members.reserve(present.size());
    for (std::size_t i = 0; i < present.size(); ++i) {
      const std::size_t e = present[i];
      ElementVector ue = ElementVector::Zero(size);
      for (int k = 0; k < size; ++k) {
        const int d = elementDof(e, k);
        if (d >= 0) ue(k) = u(d);
      }
      const MemberEndForces forces = elements.endForces(geometry[e], ue);
      out.members.push_back({forces.axialN, forces.momentNm, elements.utilisation(forces, geometry[e].lengthM)});
      out.maxUtilisation = std::max(out.maxUtilisation, out.members.back().utilisation);
      for (int side = 0; side < 2; ++side) {
        if (firstDof[ends[e][static_cast<std::size_t>(side)]] >= 0) continue;
        groundEnds += stiffness[e].middleRows<3>(side * perNode) * ue;
      }
    }
    // Reaction = what the ground pushes on the structure: the element end forces at the ground
    // minus the loads applied straight onto ground nodes.
    out.displacements.reserve(out.nodes.size());
    for (const std::size_t n : used) {
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      if (firstDof[n] >= 0) t = u.segment<3>(firstDof[n]);
      out.displacements.push_back(t);
      out.maxDeflectionM = std::max(out.maxDeflectionM, t.norm());
    }
    // The worst member and node: the first within kTie of the largest value, so that round-off
    // (an updated factorisation against a fresh one) does not pick another of several equals.
    for (std::size_t i = 0; i < out.members.size() && !out.worstMember; ++i) {
      if (out.members[i].utilisation >= out.maxUtilisation * (1 - kTie)) out.worstMember = i;
    }
    for (std::size_t i = 0; i < out.nodes.size() && !out.maxDeflectionNode; ++i) {
      if (out.displacements[i].norm() >= out.maxDeflectionM * (1 - kTie)) out.maxDeflectionNode = out.nodes[i];
    }
    out.reactionN = groundEnds - groundLoads;
    const double scale = std::max(out.totalLoadN.norm(), 1e-12);
    if ((out.reactionN + out.totalLoadN).norm() > kEquilibriumTolerance * scale + 1e-9 ||
        out.residual > kEquilibriumTolerance) {
      throw std::logic_error("structural solve out of equilibrium: residual " + std::to_string(out.residual));
    }
  }
};

StructureSolver::StructureSolver(std::span<const Member> universe, const MechanicsParams& params, Model model,
                                 Factorisation factorisation)
    : impl_(std::make_unique<Impl>()) {
  impl_->params = params;
  impl_->model = model;
  impl_->factorisation = factorisation;
  impl_->elements = ElementModel(model, params);
  impl_->perNode = dofsPerNode(model);
  impl_->build(universe);
}

StructureSolver::~StructureSolver() = default;

Analysis StructureSolver::solve(std::span<const std::size_t> present, const LoadCase& loads) {
  return impl_->solve(present, loads);
}

std::size_t StructureSolver::factorisations() const { return impl_->factorisations; }
Model StructureSolver::model() const { return impl_->model; }
const MechanicsParams& StructureSolver::params() const { return impl_->params; }

}  // namespace trussmorph::mechanics
