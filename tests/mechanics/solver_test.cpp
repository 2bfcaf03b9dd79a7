// The sparse solver against an independent dense assembly and FullPivLU solve on random
// structures; equilibrium on every solve; mechanisms against the dense rank.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "core/errors.hpp"
#include "mechanics/analysis.hpp"
#include "mechanics/element.hpp"
#include "mechanics/structure_solver.hpp"
#include "planning/builtin.hpp"
#include "planning/generate.hpp"
#include "planning/planner.hpp"
#include "planning/structural_check.hpp"
#include "planning/structural_members.hpp"
#include "planning/structure.hpp"

using namespace trussmorph::mechanics;
namespace planning = trussmorph::planning;

namespace {

// Dense reference: its own dof numbering (nodes in order of first appearance), its own loads.
struct Dense {
  std::map<Point, int> dof;  // first dof of each free node
  Eigen::MatrixXd k;
  Eigen::VectorXd f;
  Eigen::Vector3d weight = Eigen::Vector3d::Zero();
};

Dense denseSystem(const std::vector<Member>& members, const LoadCase& loads, const MechanicsParams& p, Model model) {
  const int per = model == Model::frame ? 6 : 3;
  Dense d;
  int next = 0;
  for (const Member& m : members) {
    for (const Point& q : {m.a, m.b}) {
      if (q.z != 0 && !d.dof.count(q)) {
        d.dof[q] = next;
        next += per;
      }
    }
  }
  d.k = Eigen::MatrixXd::Zero(next, next);
  d.f = Eigen::VectorXd::Zero(next);
  auto force = [&](const Point& q, const Eigen::Vector3d& v) {
    d.weight += v;
    if (q.z != 0) d.f.segment<3>(d.dof.at(q)) += v;
  };
  for (const Member& m : members) {
    const Eigen::Vector3d delta(m.b.x - m.a.x, m.b.y - m.a.y, m.b.z - m.a.z);
    const ElementMatrix ke = ElementModel(model, p).stiffness(delta);
    const Point ends[2] = {m.a, m.b};
    for (int r = 0; r < 2 * per; ++r) {
      for (int c = 0; c < 2 * per; ++c) {
        const Point& pr = ends[r / per];
        const Point& pc = ends[c / per];
        if (pr.z == 0 || pc.z == 0) continue;
        d.k(d.dof.at(pr) + r % per, d.dof.at(pc) + c % per) += ke(r, c);
      }
    }
    const double half = 0.5 * p.bar_mass_kg * delta.norm() * p.gravity_m_s2;
    force(m.a, Eigen::Vector3d(0, 0, -half));
    force(m.b, Eigen::Vector3d(0, 0, -half));
  }
  for (const PointMass& m : loads.masses) force(m.at, Eigen::Vector3d(0, 0, -m.kg * p.gravity_m_s2));
  for (const PointForce& q : loads.forces) force(q.at, q.newtons);
  return d;
}

// A random connected, grounded structure: a random polycube with some bars taken away.
std::vector<Member> randomStructure(std::mt19937_64& rng, double keep) {
  const int cubes = 1 + static_cast<int>(rng() % 4);
  const auto full = planning::generateRandomPolycube(cubes, rng());
  std::vector<planning::Bar> bars = full.bars;
  std::uniform_real_distribution<double> unit(0, 1);
  for (std::size_t i = bars.size(); i-- > 0;) {
    if (unit(rng) < keep) continue;
    std::vector<planning::Bar> without = bars;
    without.erase(without.begin() + static_cast<std::ptrdiff_t>(i));
    if (planning::analyse(without).connectedAndGrounded()) bars = without;
  }
  return planning::toMembers(bars);
}

LoadCase randomLoads(std::mt19937_64& rng, const std::vector<Member>& members) {
  std::uniform_real_distribution<double> newtons(-50, 50);
  LoadCase loads;
  for (int i = 0; i < 3; ++i) {
    const Member& m = members[rng() % members.size()];
    loads.forces.push_back({rng() % 2 ? m.a : m.b, Eigen::Vector3d(newtons(rng), newtons(rng), newtons(rng))});
    loads.masses.push_back({rng() % 2 ? m.a : m.b, 1.5});
  }
  return loads;
}

}  // namespace

TEST_CASE("the sparse solve agrees with a dense FullPivLU solve and is in equilibrium on random structures", "[mechanics][solver]") {
  const MechanicsParams p;
  std::mt19937_64 rng(14);
  int solved = 0;
  int mechanisms = 0;
  for (const Model model : {Model::frame, Model::pin}) {
    for (int trial = 0; trial < 40; ++trial) {
      const std::vector<Member> members = randomStructure(rng, model == Model::frame ? 0.6 : 0.9);
      const LoadCase loads = randomLoads(rng, members);
      const Analysis a = analyse(members, loads, p, model);
      const Dense d = denseSystem(members, loads, p, model);
      Eigen::FullPivLU<Eigen::MatrixXd> lu(d.k);
      lu.setThreshold(1e-10);
      INFO(toString(model) << " trial " << trial << " bars " << members.size());
      REQUIRE(a.mechanism == (lu.rank() < d.k.rows()));
      CHECK(a.totalLoadN.isApprox(d.weight, 1e-12));
      if (a.mechanism) {
        // Every reported node moves in some zero-energy mode of the dense matrix.
        const Eigen::MatrixXd kernel = lu.kernel();
        for (const Point& q : a.modeNodes) {
          const int per = model == Model::frame ? 6 : 3;
          CHECK(kernel.middleRows(d.dof.at(q), per).norm() > 1e-6 * kernel.norm());
        }
        CHECK_FALSE(a.modeNodes.empty());
        ++mechanisms;
        continue;
      }
      ++solved;
      const Eigen::VectorXd u = lu.solve(d.f);
      CHECK((d.k * u - d.f).norm() <= 1e-9 * d.f.norm());
      CHECK(a.residual <= 1e-9);
      for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        if (a.nodes[i].z == 0) continue;
        const Eigen::Vector3d dense = u.segment<3>(d.dof.at(a.nodes[i]));
        CHECK((a.displacements[i] - dense).norm() <= 1e-7 * std::max(dense.norm(), u.norm()));
      }
      CHECK((a.reactionN + a.totalLoadN).norm() <= 1e-8 * a.totalLoadN.norm());
      // Member axial forces from the dense displacements, through the element's own matrix.
      for (std::size_t e = 0; e < members.size(); ++e) {
        const Member& m = members[e];
        const Eigen::Vector3d delta(m.b.x - m.a.x, m.b.y - m.a.y, m.b.z - m.a.z);
        const Eigen::Vector3d ua = m.a.z == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(u.segment<3>(d.dof.at(m.a)));
        const Eigen::Vector3d ub = m.b.z == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(u.segment<3>(d.dof.at(m.b)));
        const double axial = p.youngs_modulus_pa * p.areaM2() / (p.side_length_m * delta.norm()) *
                             delta.normalized().dot(ub - ua);
        CHECK(a.members[e].axialN == Approx(axial).margin(1e-6 * (1 + std::abs(axial))));
      }
    }
  }
  CHECK(solved > 40);     // most random structures are stable; the comparison ran on them
  CHECK(mechanisms > 5);  // and the mechanism verdict was tested on both sides
}

TEST_CASE("the six built-ins are free of mechanisms in both models", "[mechanics][mechanism]") {
  for (const std::string& name : planning::builtinNames()) {
    const auto members = planning::toMembers(planning::builtinStructure(name)->bars);
    for (const Model model : {Model::frame, Model::pin}) {
      INFO(name << " " << toString(model));
      const Analysis a = analyse(members, {}, MechanicsParams{}, model);
      CHECK_FALSE(a.mechanism);
      CHECK(a.maxUtilisation > 0);
      CHECK(a.maxUtilisation < 1);
    }
  }
}

// One random walk over subsets of G4 (1 to 3 members come or go per step, a missing one back
// half the time once more than three are missing; loads at random present nodes): every solve of the updating solver against a fresh analysis of the same subset,
// and a mechanism's mode against the dense kernel. The walk must use the updates: a solver that
// refactorised every step would pass the comparisons, so the factorisation count is checked too.
TEST_CASE("a solver updated from step to step gives what a fresh analysis gives, mechanisms included", "[mechanics][solver]") {
  const MechanicsParams p;
  const auto members = planning::toMembers(planning::builtinStructure("G4")->bars);
  for (const Model model : {Model::frame, Model::pin}) {
    for (const Factorisation how : {Factorisation::update, Factorisation::refactor}) {
      StructureSolver solver(members, p, model, how);
      std::mt19937_64 rng(model == Model::frame ? 3 : 4);
      std::vector<char> present(members.size(), 1);
      const int steps = 150;
      int mechanisms = 0;
      for (int step = 0; step < steps; ++step) {
        const std::size_t toggles = step == 0 ? 0 : 1 + rng() % 3;
        for (std::size_t t = 0; t < toggles; ++t) {
          std::vector<std::size_t> missing;
          for (std::size_t i = 0; i < members.size(); ++i) {
            if (!present[i]) missing.push_back(i);
          }
          if (missing.size() > 3 && rng() % 2 == 0) {
            present[missing[rng() % missing.size()]] = 1;
          } else {
            present[rng() % members.size()] ^= 1;
          }
        }
        std::vector<std::size_t> indices;
        std::vector<Member> subset;
        for (std::size_t i = 0; i < members.size(); ++i) {
          if (!present[i]) continue;
          indices.push_back(i);
          subset.push_back(members[i]);
        }
        if (subset.empty()) continue;
        const LoadCase loads = randomLoads(rng, subset);
        const Analysis a = solver.solve(indices, loads);
        const Analysis b = analyse(subset, loads, p, model);
        INFO(toString(model) << " step " << step << " bars " << subset.size());
        REQUIRE(a.mechanism == b.mechanism);
        if (a.mechanism) {
          ++mechanisms;
          const Dense d = denseSystem(subset, loads, p, model);
          Eigen::FullPivLU<Eigen::MatrixXd> lu(d.k);
          lu.setThreshold(1e-10);
          REQUIRE(lu.rank() < d.k.rows());
          const Eigen::MatrixXd kernel = lu.kernel();
          const int per = model == Model::frame ? 6 : 3;
          for (const Point& q : a.modeNodes) CHECK(kernel.middleRows(d.dof.at(q), per).norm() > 1e-6 * kernel.norm());
          CHECK_FALSE(a.modeNodes.empty());
          continue;
        }
        REQUIRE(a.members.size() == b.members.size());
        for (std::size_t i = 0; i < a.members.size(); ++i) {
          CHECK(a.members[i].axialN == Approx(b.members[i].axialN).margin(1e-7 * (1 + std::abs(b.members[i].axialN))));
          CHECK(a.members[i].momentNm == Approx(b.members[i].momentNm).margin(1e-7 * (1 + b.members[i].momentNm)));
        }
        CHECK(a.maxUtilisation == Approx(b.maxUtilisation).epsilon(1e-7));
        CHECK(a.maxDeflectionM == Approx(b.maxDeflectionM).epsilon(1e-7));
        CHECK(a.residual <= 1e-9);
      }
      if (model == Model::pin) CHECK(mechanisms > steps / 4);  // the mechanism path ran, both ways
      if (model == Model::pin) CHECK(mechanisms < steps);
      if (how == Factorisation::update) {
        CHECK(solver.factorisations() < static_cast<std::size_t>(steps / 4));
      } else {
        CHECK(solver.factorisations() >= static_cast<std::size_t>(steps - mechanisms));
      }
    }
  }
}

TEST_CASE("loads away from the structure's nodes are refused", "[mechanics][input]") {
  const std::vector<Member> post{{{0, 0, 0}, {0, 0, 1}}};
  const LoadCase loads{.masses = {}, .forces = {{{0, 0, 2}, Eigen::Vector3d(1, 0, 0)}}};
  CHECK_THROWS_WITH(analyse(post, loads, MechanicsParams{}, Model::frame), Catch::Contains("(0,0,2): not a node"));
}

namespace {

planning::Plan g2ToG6() {
  const planning::PlanOutcome outcome =
      planning::plan(*planning::builtinStructure("G2"), *planning::builtinStructure("G6"));
  REQUIRE(outcome.status == planning::PlanStatus::ok);
  return outcome.plan;
}

// Two structural checks of one plan agree: the counts, the steps named, and every step's verdict,
// with its utilisation and deflection to round-off.
void checkSameSteps(const planning::StructuralReport& r, const planning::StructuralReport& expected) {
  REQUIRE(r.steps.size() == expected.steps.size());
  CHECK(r.mechanisms == expected.mechanisms);
  CHECK(r.overLimit == expected.overLimit);
  CHECK(r.firstUnsound == expected.firstUnsound);
  CHECK(r.worstStep == expected.worstStep);
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    INFO("step " << i);
    REQUIRE(r.steps[i].mechanism == expected.steps[i].mechanism);
    CHECK(r.steps[i].maxUtilisation == Approx(expected.steps[i].maxUtilisation).epsilon(1e-8));
    CHECK(r.steps[i].maxDeflectionM == Approx(expected.steps[i].maxDeflectionM).epsilon(1e-8));
  }
}

}  // namespace

TEST_CASE("a plan's structural check gives the same steps updated, refactorised and from scratch", "[mechanics][solver]") {
  const planning::Plan plan = g2ToG6();
  const auto changes = planning::planChanges(plan);
  for (const Model model : {Model::frame, Model::pin}) {
    const auto updated = planning::checkStructural(plan, changes, MechanicsParams{}, model, planning::SolveReuse::update);
    for (const planning::SolveReuse other : {planning::SolveReuse::refactor, planning::SolveReuse::scratch}) {
      INFO(toString(model));
      checkSameSteps(planning::checkStructural(plan, changes, MechanicsParams{}, model, other), updated);
    }
  }
}

TEST_CASE("a structural check cut into runs on threads gives the steps of one run", "[mechanics][solver]") {
  const planning::Plan plan = g2ToG6();
  const auto changes = planning::planChanges(plan);
  for (const Model model : {Model::frame, Model::pin}) {
    const auto one = planning::checkStructural(plan, changes, MechanicsParams{}, model, planning::SolveReuse::update);
    // The runs, not the threads, decide the numbers: runs of 5 steps on one thread and on three.
    const auto alone = planning::checkStructural(plan, changes, MechanicsParams{}, model, planning::SolveReuse::update, 1, 5);
    const auto shared = planning::checkStructural(plan, changes, MechanicsParams{}, model, planning::SolveReuse::update, 3, 5);
    REQUIRE(alone.steps.size() == shared.steps.size());
    for (std::size_t i = 0; i < alone.steps.size(); ++i) {
      CHECK(alone.steps[i].maxUtilisation == shared.steps[i].maxUtilisation);
      CHECK(alone.steps[i].maxDeflectionM == shared.steps[i].maxDeflectionM);
      CHECK(alone.steps[i].worstBar == shared.steps[i].worstBar);
    }
    for (const unsigned threads : {2u, 3u, 7u}) {
      INFO(toString(model) << ", " << threads << " threads");
      const auto cut =
          planning::checkStructural(plan, changes, MechanicsParams{}, model, planning::SolveReuse::update, threads, 5);
      checkSameSteps(cut, one);
      for (std::size_t i = 0; i < cut.steps.size(); ++i) {
        INFO("step " << i);
        CHECK(cut.steps[i].step == i);
        CHECK(cut.steps[i].move == one.steps[i].move);
        CHECK(cut.steps[i].event == one.steps[i].event);
        CHECK(cut.steps[i].bars == one.steps[i].bars);
        // A run that starts afresh may find another mode of the same mechanism.
        CHECK(cut.steps[i].modeNodes.empty() == one.steps[i].modeNodes.empty());
      }
    }
  }
  // A change that does not fit is refused alike, wherever it falls.
  auto broken = changes;
  broken[broken.size() / 2 + 1].kind = broken[broken.size() / 2 + 1].kind == planning::ChangeKind::attach
                                           ? planning::ChangeKind::detach
                                           : planning::ChangeKind::attach;
  std::string alone;
  try {
    planning::checkStructural(plan, broken, MechanicsParams{}, Model::pin);
  } catch (const trussmorph::DataError& e) {
    alone = e.what();
  }
  REQUIRE_FALSE(alone.empty());
  CHECK_THROWS_WITH(planning::checkStructural(plan, broken, MechanicsParams{}, Model::pin,
                                              planning::SolveReuse::update, 3, 5),
                    alone);
}
