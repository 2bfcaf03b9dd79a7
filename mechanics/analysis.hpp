// One structural analysis: member forces, utilisation, deflection, or the mechanism found.
//   Analysis r = analyse(members, loads, MechanicsParams{}, Model::frame);
//   if (r.mechanism) report(r.modeNodes); else use(r.maxUtilisation, r.worstMember);
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "mechanics/model.hpp"
#include "mechanics/parameters.hpp"

namespace trussmorph::mechanics {

struct MemberResult {
  double axialN = 0;       // tension positive
  double momentNm = 0;     // frame: the larger end moment (bending and torsion resultant); pin: 0
  double utilisation = 0;  // the largest of: stress / yield, compression / Euler load, moment / hub limit
};

struct Analysis {
  bool mechanism = false;        // singular stiffness: the structure has a zero-energy mode
  std::vector<Point> modeNodes;  // when mechanism: the nodes that move in one such mode, sorted
  std::vector<MemberResult> members;  // per input member, in input order (empty on a mechanism)
  double maxUtilisation = 0;
  std::optional<std::size_t> worstMember;  // the first member within 1e-9 (relative) of maxUtilisation
  double maxDeflectionM = 0;
  std::optional<Point> maxDeflectionNode;
  Eigen::Vector3d totalLoadN = Eigen::Vector3d::Zero();  // resultant of every load (self-weight included)
  Eigen::Vector3d reactionN = Eigen::Vector3d::Zero();   // resultant of the ground reactions
  double residual = 0;          // |K u - f| / |f| of the solve
  std::vector<Eigen::Vector3d> displacements;  // per node of nodes(), translations in metres
  std::vector<Point> nodes;     // the structure's nodes, sorted
};

// Members must be distinct lattice bars (checked by the caller's structure validation); the
// analysis checks equilibrium itself and throws std::logic_error if the solve drifts.
Analysis analyse(std::span<const Member> members, const LoadCase& loads, const MechanicsParams& params, Model model);

}  // namespace trussmorph::mechanics
