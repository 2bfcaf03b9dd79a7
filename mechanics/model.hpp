// The plain input of a structural analysis: lattice points, members between them, loads, the model.
//   std::vector<Member> bars{{{0,0,0}, {0,0,1}}};   LoadCase loads{.masses = {{{0,0,1}, 1.5}}};
//   auto model = modelFromString("pin");            // nullopt for anything but frame or pin
#pragma once

#include <compare>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace trussmorph::mechanics {

// A lattice point (integer coordinates in side lengths); z = 0 is the ground, fixed in every dof.
struct Point {
  int x = 0;
  int y = 0;
  int z = 0;
  auto operator<=>(const Point&) const = default;
};

// A bar between two lattice points (any order); its length is side_length_m * |b - a|.
struct Member {
  Point a;
  Point b;
  int squaredLength() const;
};

// frame: screwed hubs carry moments (3D Euler-Bernoulli beams, 6 dof per node);
// pin: the classical space truss (axial members only, 3 dof per node).
enum class Model { frame, pin };
std::optional<Model> modelFromString(std::string_view name);
std::string_view toString(Model model);

struct PointMass {
  Point at;
  double kg = 0;
};
struct PointForce {
  Point at;
  Eigen::Vector3d newtons = Eigen::Vector3d::Zero();
};

// Loads on top of the bars' self-weight: masses (robots, carried elements) and point forces.
struct LoadCase {
  std::vector<PointMass> masses;
  std::vector<PointForce> forces;
};

}  // namespace trussmorph::mechanics
