// Structural parameters of the truss (section, material, masses, limits): defaults, INI load/print.
//   MechanicsParams p = mechanicsFromIni(text, "steel.ini");  setMechanicsValue(p, "wall_m", "0.003", "--set");
//   double a = p.areaM2();   std::string ini = mechanicsToIni(p);   // a valid mechanics file
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace trussmorph::mechanics {

// The length of a side bar, the one source of truth for the timing model's and this model's
// `side_length_m` default (diagonals are sqrt(2), body bars sqrt(3) times as long).
inline constexpr double kDefaultSideLengthM = 0.30;

// Defaults and where each number comes from: docs/mechanics.md.
struct MechanicsParams {
  double side_length_m = kDefaultSideLengthM;
  double youngs_modulus_pa = 68.9e9;     // aluminium 6061-T6
  double shear_modulus_pa = 26.0e9;      // aluminium 6061-T6
  double outer_diameter_m = 0.025;       // round tube
  double wall_m = 0.002;
  double bar_mass_kg = 0.25;             // a side bar with its two screw ends; diagonals in proportion to length
  double robot_mass_kg = 1.5;            // one hinge robot
  double gravity_m_s2 = 9.80665;
  double yield_stress_pa = 276e6;        // aluminium 6061-T6
  double buckling_length_factor = 1.0;   // effective length K of Euler buckling (1: pinned ends)
  double hub_moment_limit_nm = 20.0;     // bending + torsion a screwed hub connection carries (frame)

  double areaM2() const;           // tube cross-section
  double secondMomentM4() const;   // I of the tube about a diameter
  double polarMomentM4() const;    // J = 2 I
  double barLengthM(int squaredLatticeLength) const;
  double barMassKg(int squaredLatticeLength) const;
  bool operator==(const MechanicsParams&) const = default;
};

struct MechanicsKey {
  std::string_view name;
  std::string_view meaning;
};
// Settable keys, in print order (the derived area_m2 and second_moment_m4 are printed, not set).
const std::vector<MechanicsKey>& mechanicsKeys();

// Throws DataError naming `origin` and the key when a value is not finite, a length, modulus,
// stress, mass or limit is not > 0, or the wall is not thinner than the radius.
void validate(const MechanicsParams& params, const std::string& origin);

// Sets one parameter from text; DataError naming `origin` on an unknown key or a bad value.
// `area_m2` and `second_moment_m4` are accepted only when they equal the derived value (so a
// printed file reads back) and refused otherwise.
void setMechanicsValue(MechanicsParams& params, const std::string& key, const std::string& value,
                       const std::string& origin);

// Boost.Program_options INI syntax over `base`; DataError naming `origin` on a syntax error, an
// unknown key, a bad value or an inconsistent combination (see validate()).
MechanicsParams mechanicsFromIni(const std::string& text, const std::string& origin, MechanicsParams base = {});
// The largest mechanics file read (a complete one is under 2 KB).
inline constexpr std::uint64_t kMaxMechanicsFileBytes = std::uint64_t{1} << 20;  // 1 MiB

// Every effective value, derived ones included, one commented `key = value` line each.
std::string mechanicsToIni(const MechanicsParams& params);

}  // namespace trussmorph::mechanics
