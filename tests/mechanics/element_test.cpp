// One element's end forces against its global stiffness: K u is what holds the bar's ends in place,
// and its axial force and end moments are that, seen along the bar.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <random>

#include "mechanics/element.hpp"

using namespace trussmorph::mechanics;

TEST_CASE("a frame member's axial force and end moments are its global stiffness times its displacements, seen along the bar", "[mechanics][element]") {
  const MechanicsParams params;
  const ElementModel elements(Model::frame, params);
  std::mt19937 random(14);
  std::uniform_real_distribution<double> displacement(-1e-3, 1e-3);
  const std::array<Eigen::Vector3d, 7> deltas{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
                                              Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, -1, 1), Eigen::Vector3d(1, 0, -1),
                                              Eigen::Vector3d(1, -1, 1)};
  for (const Eigen::Vector3d& delta : deltas) {
    const ElementMatrix k = elements.stiffness(delta);
    for (int trial = 0; trial < 20; ++trial) {
      ElementVector u(12);
      for (int i = 0; i < 12; ++i) u(i) = displacement(random);
      const ElementVector f = k * u;  // forces and moments on a's dofs, then b's
      const MemberEndForces forces = elements.endForces(elements.geometry(delta), u);
      const double scale = f.cwiseAbs().maxCoeff();
      // In tension the bar is held stretched by a pull on b away from a, along the bar.
      CHECK(forces.axialN == Approx(delta.normalized().dot(f.segment<3>(6))).margin(1e-9 * scale));
      const double moment = std::max(f.segment<3>(3).norm(), f.segment<3>(9).norm());
      CHECK(forces.momentNm == Approx(moment).margin(1e-9 * scale));
    }
  }
}
