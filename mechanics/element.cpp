#include "mechanics/element.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace trussmorph::mechanics {

namespace {

// Rows: the local x (along the bar), y and z axes. The tube is round, so any perpendicular pair
// serves; y is taken perpendicular to the global axis the bar is least aligned with.
Eigen::Matrix3d localAxes(const Eigen::Vector3d& delta) {
  const Eigen::Vector3d x = delta.normalized();
  Eigen::Index least = 0;
  x.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d helper = Eigen::Vector3d::Unit(least);
  const Eigen::Vector3d y = x.cross(helper).normalized();
  const Eigen::Vector3d z = x.cross(y);
  Eigen::Matrix3d rows;
  rows.row(0) = x;
  rows.row(1) = y;
  rows.row(2) = z;
  return rows;
}

}  // namespace

ElementModel::ElementModel(Model model, const MechanicsParams& params)
    : model_(model),
      params_(params),
      area_(params.areaM2()),
      inertia_(params.secondMomentM4()),
      polar_(params.polarMomentM4()) {}

ElementModel::FrameCoefficients ElementModel::frameCoefficients(double length) const {
  const double e = params_.youngs_modulus_pa;
  const double ei = e * inertia_;
  return {e * area_ / length, params_.shear_modulus_pa * polar_ / length, 12 * ei / (length * length * length),
          6 * ei / (length * length), 4 * ei / length, 2 * ei / length};
}

Eigen::Matrix<double, 12, 12> ElementModel::localFrameStiffness(double length) const {
  const auto [axial, torsion, k12, k6, k4, k2] = frameCoefficients(length);
  Eigen::Matrix<double, 12, 12> k = Eigen::Matrix<double, 12, 12>::Zero();
  // axial (0, 6) and torsion (3, 9)
  k(0, 0) = k(6, 6) = axial;
  k(0, 6) = k(6, 0) = -axial;
  k(3, 3) = k(9, 9) = torsion;
  k(3, 9) = k(9, 3) = -torsion;
  // bending in the x-y plane: v (1, 7) with rotation about z (5, 11)
  k(1, 1) = k(7, 7) = k12;
  k(1, 7) = k(7, 1) = -k12;
  k(1, 5) = k(5, 1) = k(1, 11) = k(11, 1) = k6;
  k(7, 5) = k(5, 7) = k(7, 11) = k(11, 7) = -k6;
  k(5, 5) = k(11, 11) = k4;
  k(5, 11) = k(11, 5) = k2;
  // bending in the x-z plane: w (2, 8) with rotation about y (4, 10); the signs flip with the
  // right-hand rule (a positive rotation about y lowers w).
  k(2, 2) = k(8, 8) = k12;
  k(2, 8) = k(8, 2) = -k12;
  k(2, 4) = k(4, 2) = k(2, 10) = k(10, 2) = -k6;
  k(8, 4) = k(4, 8) = k(8, 10) = k(10, 8) = k6;
  k(4, 4) = k(10, 10) = k4;
  k(4, 10) = k(10, 4) = k2;
  return k;
}

namespace {

Eigen::Matrix<double, 12, 12> frameTransform(const Eigen::Vector3d& delta) {
  const Eigen::Matrix3d r = localAxes(delta);
  Eigen::Matrix<double, 12, 12> t = Eigen::Matrix<double, 12, 12>::Zero();
  for (int block = 0; block < 4; ++block) t.block<3, 3>(3 * block, 3 * block) = r;
  return t;
}

}  // namespace

int dofsPerNode(Model model) { return model == Model::frame ? 6 : 3; }

ElementMatrix ElementModel::stiffness(const Eigen::Vector3d& delta) const {
  const double length = params_.side_length_m * delta.norm();
  if (model_ == Model::pin) {
    const Eigen::Vector3d n = delta.normalized();
    const Eigen::Matrix3d block = params_.youngs_modulus_pa * area_ / length * (n * n.transpose());
    ElementMatrix k(6, 6);
    k << block, -block, -block, block;
    return k;
  }
  const Eigen::Matrix<double, 12, 12> t = frameTransform(delta);
  return t.transpose() * localFrameStiffness(length) * t;
}

ElementModel::Geometry ElementModel::geometry(const Eigen::Vector3d& delta) const {
  const double length = params_.side_length_m * delta.norm();
  return {localAxes(delta), length, frameCoefficients(length)};
}

MemberEndForces ElementModel::endForces(const Geometry& geometry, const ElementVector& displacements) const {
  MemberEndForces out;
  if (model_ == Model::pin) {
    const Eigen::Vector3d stretch = displacements.segment<3>(3) - displacements.segment<3>(0);
    out.axialN = geometry.coefficients.axial * geometry.axes.row(0).dot(stretch);
    return out;
  }
  const Eigen::Matrix3d& r = geometry.axes;
  Eigen::Matrix<double, 12, 1> u;
  for (int block = 0; block < 4; ++block) u.segment<3>(3 * block) = r * displacements.segment<3>(3 * block);
  // Rows 0 and 3-5, 9-11 of localFrameStiffness(length) * u: the axial force and the end moments.
  const auto [axial, torsion, k12, k6, k4, k2] = geometry.coefficients;
  const double twist = torsion * (u(3) - u(9));
  const double sway = k6 * (u(8) - u(2));  // the bending about y shared by both ends
  const double lean = k6 * (u(1) - u(7));  // and about z
  const Eigen::Vector3d atA(twist, sway + k4 * u(4) + k2 * u(10), lean + k4 * u(5) + k2 * u(11));
  const Eigen::Vector3d atB(-twist, sway + k2 * u(4) + k4 * u(10), lean + k2 * u(5) + k4 * u(11));
  out.axialN = -axial * (u(0) - u(6));
  out.momentNm = std::max(atA.norm(), atB.norm());
  return out;
}

double ElementModel::utilisation(const MemberEndForces& forces, double lengthM) const {
  const double bendingStress = forces.momentNm * (params_.outer_diameter_m / 2) / inertia_;
  const double stress = std::abs(forces.axialN) / area_ + (model_ == Model::frame ? bendingStress : 0.0);
  double u = stress / params_.yield_stress_pa;
  if (forces.axialN < 0) {
    const double effective = params_.buckling_length_factor * lengthM;
    const double euler = std::numbers::pi * std::numbers::pi * params_.youngs_modulus_pa * inertia_ / (effective * effective);
    u = std::max(u, -forces.axialN / euler);
  }
  if (model_ == Model::frame) u = std::max(u, forces.momentNm / params_.hub_moment_limit_nm);
  return u;
}

}  // namespace trussmorph::mechanics
