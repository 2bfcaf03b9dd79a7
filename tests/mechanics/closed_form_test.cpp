// Closed forms worked out by hand, independent of the code under test.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "mechanics/analysis.hpp"
#include "planning/generate.hpp"
#include "planning/structural_members.hpp"

using namespace trussmorph::mechanics;

TEST_CASE("a vertical cantilever under a tip load deflects P L^3 / 3 E I with root moment P L (frame)", "[mechanics][closed-form]") {
  const MechanicsParams p;
  for (const int n : {1, 4}) {
    std::vector<Member> column;
    for (int z = 0; z < n; ++z) column.push_back({{0, 0, z}, {0, 0, z + 1}});
    const double force = 10.0;
    const LoadCase loads{.masses = {}, .forces = {{{0, 0, n}, Eigen::Vector3d(force, 0, 0)}}};
    const Analysis a = analyse(column, loads, p, Model::frame);
    REQUIRE_FALSE(a.mechanism);
    const double height = n * p.side_length_m;
    const double tip = force * std::pow(height, 3) / (3 * p.youngs_modulus_pa * p.secondMomentM4());
    REQUIRE(a.nodes.back() == Point{0, 0, n});
    CHECK(a.displacements.back().x() == Approx(tip).epsilon(1e-9));
    CHECK(a.displacements.back().y() == Approx(0).margin(1e-12));
    CHECK(a.members.front().momentNm == Approx(force * height).epsilon(1e-9));
    // Self-weight runs down the column: the root bar carries the weight of the bars above its
    // root node (all n bars, less half of its own, which goes straight into the ground).
    const double weight = p.bar_mass_kg * p.gravity_m_s2;
    CHECK(a.members.front().axialN == Approx(-(n - 0.5) * weight).epsilon(1e-9));
    CHECK(a.maxDeflectionNode == Point{0, 0, n});
  }
}

TEST_CASE("a pin tripod's member forces follow from the method of joints", "[mechanics][closed-form]") {
  // Apex (1,1,1) on three ground nodes; unit vectors from the ground towards the apex:
  // e1 = (0,0,1), e2 = (1,0,1)/sqrt2, e3 = (0,1,1)/sqrt2. Equilibrium of the apex with tension
  // positive: N1 e1 + N2 e2 + N3 e3 = F, so N2 = sqrt2 Fx, N3 = sqrt2 Fy, N1 = Fz - Fx - Fy.
  const MechanicsParams p;
  const std::vector<Member> tripod{{{1, 1, 0}, {1, 1, 1}}, {{0, 1, 0}, {1, 1, 1}}, {{1, 0, 0}, {1, 1, 1}}};
  const Eigen::Vector3d applied(30, -20, -50);
  const LoadCase loads{.masses = {{{1, 1, 1}, 2.0}}, .forces = {{{1, 1, 1}, applied}}};
  const Analysis a = analyse(tripod, loads, p, Model::pin);
  REQUIRE_FALSE(a.mechanism);
  const double g = p.gravity_m_s2;
  const double halfBars = 0.5 * (p.bar_mass_kg + 2 * std::sqrt(2.0) * p.bar_mass_kg) * g;
  const Eigen::Vector3d f = applied + Eigen::Vector3d(0, 0, -2.0 * g - halfBars);
  CHECK(a.members[0].axialN == Approx(f.z() - f.x() - f.y()).epsilon(1e-9));
  CHECK(a.members[1].axialN == Approx(std::sqrt(2.0) * f.x()).epsilon(1e-9));
  CHECK(a.members[2].axialN == Approx(std::sqrt(2.0) * f.y()).epsilon(1e-9));
  CHECK(a.members[0].momentNm == 0);
  // utilisation of the compressed vertical: Euler load pi^2 E I / L^2 governs over the yield.
  const double euler = M_PI * M_PI * p.youngs_modulus_pa * p.secondMomentM4() / (p.side_length_m * p.side_length_m);
  const double n1 = f.z() - f.x() - f.y();
  CHECK(a.members[0].utilisation == Approx(std::max(-n1 / euler, -n1 / p.areaM2() / p.yield_stress_pa)).epsilon(1e-9));
}

TEST_CASE("a tower's base reactions add up to its total weight, in both models", "[mechanics][closed-form]") {
  const MechanicsParams p;
  const auto tower = trussmorph::planning::generateTower(6);
  const auto members = trussmorph::planning::toMembers(tower.bars);
  double weight = 0;
  for (const auto& bar : tower.bars) {
    const bool side = (bar.a.x == bar.b.x) + (bar.a.y == bar.b.y) + (bar.a.z == bar.b.z) == 2;
    weight += (side ? 1.0 : std::sqrt(2.0)) * p.bar_mass_kg * p.gravity_m_s2;
  }
  for (const Model model : {Model::frame, Model::pin}) {
    const Analysis a = analyse(members, {}, p, model);
    REQUIRE_FALSE(a.mechanism);
    CHECK(a.totalLoadN.z() == Approx(-weight).epsilon(1e-12));
    CHECK(a.reactionN.z() == Approx(weight).epsilon(1e-9));
    CHECK(a.reactionN.head<2>().norm() == Approx(0).margin(1e-9 * weight));
  }
}

TEST_CASE("a single dangling bar is a mechanism in pin and a cantilever in frame", "[mechanics][mechanism]") {
  const std::vector<Member> post{{{0, 0, 0}, {0, 0, 1}}};
  const Analysis pin = analyse(post, {}, MechanicsParams{}, Model::pin);
  CHECK(pin.mechanism);
  CHECK(pin.modeNodes == std::vector<Point>{{0, 0, 1}});
  CHECK(pin.members.empty());
  const Analysis frame = analyse(post, {}, MechanicsParams{}, Model::frame);
  CHECK_FALSE(frame.mechanism);
  REQUIRE(frame.members.size() == 1);
  CHECK(frame.members[0].axialN == Approx(-0.5 * MechanicsParams{}.bar_mass_kg * MechanicsParams{}.gravity_m_s2));
}
