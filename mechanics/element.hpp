// One model's elements: stiffness in global coordinates (3D Euler-Bernoulli beam for frame, axial
// bar for pin), end forces and utilisation, with the tube's section computed once.
//   const ElementModel elements(Model::frame, params);
//   ElementMatrix k = elements.stiffness(delta);   // 12x12 (frame) or 6x6 (pin)
//   MemberEndForces f = elements.endForces(elements.geometry(delta), displacements);
#pragma once

#include <Eigen/Core>

#include "mechanics/model.hpp"
#include "mechanics/parameters.hpp"

namespace trussmorph::mechanics {

using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
using ElementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1>;

int dofsPerNode(Model model);

struct MemberEndForces {
  double axialN = 0;    // tension positive
  double momentNm = 0;  // larger of the two end moment resultants (frame)
};

class ElementModel {
 public:
  ElementModel(Model model, const MechanicsParams& params);

  // `delta` is b - a in lattice units. Dofs: a's then b's; per node x, y, z translations and, in
  // the frame model, rotations about x, y, z.
  ElementMatrix stiffness(const Eigen::Vector3d& delta) const;
  // The beam's stiffness coefficients at one length: axial EA/L, torsion GJ/L and the bending
  // terms 12EI/L³, 6EI/L², 4EI/L, 2EI/L.
  struct FrameCoefficients {
    double axial, torsion, k12, k6, k4, k2;
  };
  // What the end forces need of a member's shape, worked out once per member: its local axes
  // (rows: along the bar, then two perpendiculars), its length in metres and its coefficients.
  struct Geometry {
    Eigen::Matrix3d axes;
    double lengthM = 0;
    FrameCoefficients coefficients{};
  };
  Geometry geometry(const Eigen::Vector3d& delta) const;
  // From the element's global end displacements (a's dofs then b's).
  MemberEndForces endForces(const Geometry& geometry, const ElementVector& displacements) const;
  // The largest of stress / yield, compression / Euler load and (frame) moment / hub limit.
  double utilisation(const MemberEndForces& forces, double lengthM) const;

 private:
  FrameCoefficients frameCoefficients(double length) const;
  Eigen::Matrix<double, 12, 12> localFrameStiffness(double length) const;

  Model model_;
  MechanicsParams params_;
  double area_;
  double inertia_;
  double polar_;
};

}  // namespace trussmorph::mechanics
