// Hinge-robot timing: the named parameters, their defaults, INI load/print, and action durations
// derived from the parameters and the lattice geometry (angles and bar lengths, with Eigen).
//   HingeTiming t = timingFromIni(text, "robot.ini");  setTimingValue(t, "grip_s", "3", "--set");
//   double s = t.translateSeconds(bar);   double deg = angleAtNodeDeg(held, next, node);
//   double g = t.value("grip_s");          // any key of timingKeys(), by name
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "mechanics/parameters.hpp"
#include "planning/lattice.hpp"

namespace trussmorph::agents {

// The hinge opens from 35 to 180 degrees (paper, section II); every lattice angle lies inside.
inline constexpr double kMinHingeDeg = 35.0;
inline constexpr double kMaxHingeDeg = 180.0;

// Defaults and their reasoning: docs/timing.md (the paper gives no timings).
struct HingeTiming {
  double side_length_m = mechanics::kDefaultSideLengthM;  // a side bar; diagonals sqrt(2), body bars sqrt(3) times
  double hinge_rate_deg_s = 30.0;    // hinge swing speed of the linear actuators
  double rotate_rate_deg_s = 45.0;   // rotation of the robot about the gripped bar
  double translate_speed_m_s = 0.05; // wheeled grippers rolling along a bar
  double grip_s = 2.0;
  double release_s = 1.5;
  double detach_s = 10.0;            // unscrew an element (several turns) into the pod
  double attach_s = 12.0;            // align and screw an element in
  double store_s = 4.0;              // fasten a carried element to a free connector of a node
  double retrieve_s = 4.0;
  int capacity = 1;                  // elements a pod carries
  int node_capacity = 1;             // robot hinges at one node at a time (check-trace; the executor keeps 1)

  // A parameter by its key in timingKeys() (the capacity as a double); DataError on an unknown key.
  double value(std::string_view key) const;

  double barLengthM(const planning::Bar& bar) const;
  double rollSeconds(const planning::Bar& bar) const;  // wheels along the whole bar
  // The least a translate to the other end takes (a straight robot): the roll and the hand-over
  // to the trailing half on the way, a grip and a release (robot.hpp's translateSeconds).
  double translateSeconds(const planning::Bar& bar) const;
  double rotateSeconds(double degrees) const;
  double swingSeconds(double degrees) const;
  bool operator==(const HingeTiming&) const = default;
};

// One parameter's name and meaning, in print order.
struct TimingKey {
  std::string_view name;
  std::string_view unit;  // as in docs/timing.md and docs/csv-columns.md
  std::string_view meaning;
};
const std::vector<TimingKey>& timingKeys();

// Throws DataError naming `origin` and the key when a value is not a finite number, a rate,
// speed or length is not > 0, a duration is < 0, or a capacity is not an integer >= 1.
void validate(const HingeTiming& timing, const std::string& origin);

// Sets one parameter from text; throws DataError naming `origin` on an unknown key or a bad value.
void setTimingValue(HingeTiming& timing, const std::string& key, const std::string& value, const std::string& origin);

// Boost.Program_options INI syntax ("key = value" lines, '#' comments) over `base`;
// throws DataError naming `origin` on a syntax error, an unknown key or a bad value.
HingeTiming timingFromIni(const std::string& text, const std::string& origin, HingeTiming base = {});
// The largest timing file read (a complete one is under 2 KB).
inline constexpr std::uint64_t kMaxTimingFileBytes = std::uint64_t{1} << 20;  // 1 MiB

// The effective values in the same INI syntax, one commented line per key.
std::string timingToIni(const HingeTiming& timing);

// Geometry. The unit direction of `bar` leaving `from` (an endpoint of the bar).
Eigen::Vector3d rayFrom(const planning::Bar& bar, const planning::Node& from);
// The angle in degrees (0..180) between two bars meeting at `node`, seen from that node.
double angleAtNodeDeg(const planning::Bar& first, const planning::Bar& second, const planning::Node& node);
// The angle in degrees between two vectors; 0 when either is zero.
double angleDeg(const Eigen::Vector3d& u, const Eigen::Vector3d& v);

}  // namespace trussmorph::agents
