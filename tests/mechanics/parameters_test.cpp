#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "mechanics/parameters.hpp"
#include "core/errors.hpp"

using namespace trussmorph;
using namespace trussmorph::mechanics;

TEST_CASE("the derived section follows the tube's diameter and wall", "[mechanics][parameters]") {
  const MechanicsParams p;
  const double d = 0.025;
  const double i = 0.021;
  CHECK(p.areaM2() == Approx(std::numbers::pi / 4 * (d * d - i * i)));
  CHECK(p.secondMomentM4() == Approx(std::numbers::pi / 64 * (std::pow(d, 4) - std::pow(i, 4))));
  CHECK(p.barMassKg(2) == Approx(std::sqrt(2.0) * p.bar_mass_kg));
}

TEST_CASE("the printed parameters are a valid mechanics file that reads back to the same values", "[mechanics][parameters]") {
  MechanicsParams p;
  setMechanicsValue(p, "wall_m", "0.003", "--set");
  setMechanicsValue(p, "robot_mass_kg", "2.25", "--set");
  const std::string ini = mechanicsToIni(p);
  CHECK(ini.find("area_m2 = ") != std::string::npos);
  CHECK(ini.find("second_moment_m4 = ") != std::string::npos);
  const MechanicsParams back = mechanicsFromIni(ini, "printed.ini");
  CHECK(mechanicsToIni(back) == ini);
  CHECK(back.wall_m == 0.003);
  CHECK(back.robot_mass_kg == 2.25);
}

TEST_CASE("bad mechanics values are refused with the origin, the key and the reason", "[mechanics][parameters]") {
  MechanicsParams p;
  CHECK_THROWS_WITH(setMechanicsValue(p, "colour", "red", "--set"), Catch::Contains("--set: unknown mechanics key 'colour'"));
  CHECK_THROWS_WITH(setMechanicsValue(p, "wall_m", "thick", "--set"), Catch::Contains("wall_m = 'thick': not a number"));
  CHECK_THROWS_WITH(setMechanicsValue(p, "bar_mass_kg", "-1", "--set"), Catch::Contains("bar_mass_kg = -1: must be greater than 0"));
  CHECK_THROWS_WITH(setMechanicsValue(p, "wall_m", "0.02", "--set"), Catch::Contains("wall_m = 0.02: must be less than half"));
  CHECK_THROWS_WITH(setMechanicsValue(p, "area_m2", "1", "--set"), Catch::Contains("area_m2 = 1: derived"));
  CHECK_THROWS_AS(setMechanicsValue(p, "yield_stress_pa", "inf", "--set"), DataError);
  CHECK(p.wall_m == MechanicsParams{}.wall_m);  // nothing changed by the refused values
  CHECK_THROWS_WITH(mechanicsFromIni("wall_m = 0.002\nfoo = 1\n", "m.ini"), Catch::Contains("m.ini: unknown mechanics key 'foo'"));
  CHECK_THROWS_WITH(mechanicsFromIni("wall_m = 0.013\n", "m.ini"), Catch::Contains("m.ini: wall_m"));
  CHECK_THROWS_WITH(mechanicsFromIni("[section\n", "m.ini"), Catch::Contains("m.ini: "));
  // The wall is judged against the final diameter, whatever the order of the lines.
  CHECK(mechanicsFromIni("wall_m = 0.02\nouter_diameter_m = 0.05\n", "m.ini").wall_m == 0.02);
}
