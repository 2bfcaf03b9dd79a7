// Element stiffness in global coordinates: 3D Euler-Bernoulli beam (frame) and axial bar (pin).
//   ElementMatrix k = elementStiffness(Model::frame, delta, params);   // 12x12 (frame) or 6x6 (pin)
//   MemberEnd e = memberEndForces(Model::frame, delta, params, displacements);   // axial, moments
#pragma once

#include <Eigen/Core>

#include "mechanics/model.hpp"
#include "mechanics/parameters.hpp"

namespace trussmorph::mechanics {

using ElementMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
using ElementVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 12, 1>;

int dofsPerNode(Model model);

// `delta` is b - a in lattice units. Dofs: a's then b's; per node x, y, z translations and, in
// the frame model, rotations about x, y, z.
ElementMatrix elementStiffness(Model model, const Eigen::Vector3d& delta, const MechanicsParams& params);

struct MemberEndForces {
  double axialN = 0;    // tension positive
  double momentNm = 0;  // larger of the two end moment resultants (frame)
};
// From the element's global end displacements (a's dofs then b's).
MemberEndForces memberEndForces(Model model, const Eigen::Vector3d& delta, const MechanicsParams& params,
                                const ElementVector& displacements);

// The largest of stress / yield, compression / Euler load and (frame) moment / hub limit.
double utilisation(Model model, const MemberEndForces& forces, double lengthM, const MechanicsParams& params);

}  // namespace trussmorph::mechanics
