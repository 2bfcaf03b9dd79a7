#include "mechanics/parameters.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/ini_values.hpp"
#include "core/number_format.hpp"

namespace trussmorph::mechanics {

namespace {

struct KeyInfo {
  MechanicsKey key;
  double MechanicsParams::*value;
};

const std::vector<KeyInfo>& keyInfos() {
  static const std::vector<KeyInfo> infos{
      {{"side_length_m", "length of a side bar in metres (diagonals sqrt(2), body bars sqrt(3) times); same key as the timing model"},
       &MechanicsParams::side_length_m},
      {{"youngs_modulus_pa", "Young's modulus E of the bar material, Pa"}, &MechanicsParams::youngs_modulus_pa},
      {{"shear_modulus_pa", "shear modulus G of the bar material, Pa"}, &MechanicsParams::shear_modulus_pa},
      {{"outer_diameter_m", "outer diameter of the round tube, m"}, &MechanicsParams::outer_diameter_m},
      {{"wall_m", "wall thickness of the tube, m (less than the outer radius)"}, &MechanicsParams::wall_m},
      {{"bar_mass_kg", "mass of a side bar with its connector ends, kg (other bars in proportion to length)"},
       &MechanicsParams::bar_mass_kg},
      {{"robot_mass_kg", "mass of one hinge robot, kg"}, &MechanicsParams::robot_mass_kg},
      {{"gravity_m_s2", "gravitational acceleration, m/s^2 (acts along -z)"}, &MechanicsParams::gravity_m_s2},
      {{"yield_stress_pa", "yield stress of the bar material, Pa"}, &MechanicsParams::yield_stress_pa},
      {{"buckling_length_factor", "effective-length factor K of Euler buckling, P_cr = pi^2 E I / (K L)^2"},
       &MechanicsParams::buckling_length_factor},
      {{"hub_moment_limit_nm", "moment (bending and torsion) a screwed hub connection carries, N m (frame model)"},
       &MechanicsParams::hub_moment_limit_nm},
  };
  return infos;
}

enum class Derived { area, secondMoment };

std::optional<Derived> derivedKey(std::string_view name) {
  if (name == "area_m2") return Derived::area;
  if (name == "second_moment_m4") return Derived::secondMoment;
  return std::nullopt;
}

double derivedValue(const MechanicsParams& params, Derived which) {
  return which == Derived::area ? params.areaM2() : params.secondMomentM4();
}

const KeyInfo* findKey(std::string_view name) {
  for (const KeyInfo& info : keyInfos()) {
    if (info.key.name == name) return &info;
  }
  return nullptr;
}

std::string knownKeys() {
  std::string names;
  for (const KeyInfo& info : keyInfos()) names += std::string(info.key.name) + ", ";
  return names + "area_m2, second_moment_m4 (derived)";
}

void checkDerived(const MechanicsParams& params, Derived which, const std::string& key, double given,
                  const std::string& origin) {
  const double expected = derivedValue(params, which);
  if (std::abs(given - expected) > 1e-9 * std::abs(expected)) {
    throw DataError(origin + ": " + key + " = " + core::shortestDouble(given) +
                    ": derived from outer_diameter_m and wall_m, which give " + core::shortestDouble(expected) +
                    " (set those instead)");
  }
}

}  // namespace

double MechanicsParams::areaM2() const {
  const double inner = outer_diameter_m - 2 * wall_m;
  return std::numbers::pi / 4 * (outer_diameter_m * outer_diameter_m - inner * inner);
}

double MechanicsParams::secondMomentM4() const {
  const double inner = outer_diameter_m - 2 * wall_m;
  return std::numbers::pi / 64 * (std::pow(outer_diameter_m, 4) - std::pow(inner, 4));
}

double MechanicsParams::polarMomentM4() const { return 2 * secondMomentM4(); }

double MechanicsParams::barLengthM(int squaredLatticeLength) const {
  return side_length_m * std::sqrt(static_cast<double>(squaredLatticeLength));
}

double MechanicsParams::barMassKg(int squaredLatticeLength) const {
  return bar_mass_kg * std::sqrt(static_cast<double>(squaredLatticeLength));
}

const std::vector<MechanicsKey>& mechanicsKeys() {
  static const std::vector<MechanicsKey> keys = [] {
    std::vector<MechanicsKey> out;
    for (const KeyInfo& info : keyInfos()) out.push_back(info.key);
    return out;
  }();
  return keys;
}

void validate(const MechanicsParams& params, const std::string& origin) {
  for (const KeyInfo& info : keyInfos()) {
    const double value = params.*info.value;
    const std::string where = origin + ": " + std::string(info.key.name);
    if (!std::isfinite(value)) throw DataError(where + ": not a finite number");
    if (value <= 0) throw DataError(where + " = " + core::shortestDouble(value) + ": must be greater than 0");
  }
  if (2 * params.wall_m >= params.outer_diameter_m) {
    throw DataError(origin + ": wall_m = " + core::shortestDouble(params.wall_m) +
                    ": must be less than half of outer_diameter_m = " + core::shortestDouble(params.outer_diameter_m));
  }
}

void setMechanicsValue(MechanicsParams& params, const std::string& key, const std::string& value,
                       const std::string& origin) {
  if (const auto derived = derivedKey(key)) {
    checkDerived(params, *derived, key, core::parseFiniteNumber(key, value, origin), origin);
    return;
  }
  const KeyInfo* info = findKey(key);
  if (!info) throw DataError(origin + ": unknown mechanics key '" + core::excerpt(key) + "' (known: " + knownKeys() + ")");
  const double number = core::parseFiniteNumber(key, value, origin);
  if (number <= 0) throw DataError(origin + ": " + key + " = " + core::shortestDouble(number) + ": must be greater than 0");
  MechanicsParams changed = params;
  changed.*(info->value) = number;
  validate(changed, origin);
  params = changed;
}

MechanicsParams mechanicsFromIni(const std::string& text, const std::string& origin, MechanicsParams base) {
  std::vector<std::string> names;
  for (const KeyInfo& info : keyInfos()) names.emplace_back(info.key.name);
  names.emplace_back("area_m2");
  names.emplace_back("second_moment_m4");
  const std::vector<core::IniValue> values = core::readIniValues(text, origin, names, "mechanics", knownKeys());
  // Settable keys first, whatever the order in the file; the wall is checked against the
  // diameter once both are read; derived values last, against the final section.
  for (const core::IniValue& v : values) {
    if (!derivedKey(v.key)) base.*(findKey(v.key)->value) = core::parseFiniteNumber(v.key, v.value, origin);
  }
  validate(base, origin);
  for (const core::IniValue& v : values) {
    if (const auto derived = derivedKey(v.key)) checkDerived(base, *derived, v.key, core::parseFiniteNumber(v.key, v.value, origin), origin);
  }
  return base;
}

std::string mechanicsToIni(const MechanicsParams& params) {
  std::ostringstream out;
  out << "# trussmorph structural parameters (Boost.Program_options INI syntax); see docs/mechanics.md\n";
  for (const KeyInfo& info : keyInfos()) {
    out << "# " << info.key.meaning << "\n" << info.key.name << " = " << core::shortestDouble(params.*info.value) << "\n";
  }
  out << "# derived: tube cross-section area, m^2 (read back only if it matches)\narea_m2 = "
      << core::shortestDouble(params.areaM2()) << "\n";
  out << "# derived: second moment of area about a diameter, m^4 (read back only if it matches)\nsecond_moment_m4 = "
      << core::shortestDouble(params.secondMomentM4()) << "\n";
  return out.str();
}

}  // namespace trussmorph::mechanics
