#include "agents/hinge_timing.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/ini_values.hpp"
#include "core/number_format.hpp"

namespace trussmorph::agents {

namespace {

enum class Kind { positive, duration, capacity };

// The sane range of a value (docs/formats.md): wide enough for any robot, narrow enough that an
// action's duration and a makespan of millions of actions stay finite and well above rounding.
struct Range {
  double least;
  double most;
};
constexpr Range kDurationRange{0, 1e6};
constexpr Range kRateRange{1e-3, 1e6};  // degrees per second

struct KeyInfo {
  TimingKey key;
  Kind kind;
  Range range;
  double HingeTiming::*real = nullptr;  // null for the whole-number keys, which have
  int HingeTiming::*whole = nullptr;
};

const std::vector<KeyInfo>& keyInfos() {
  static const std::vector<KeyInfo> infos{
      {{"side_length_m", "m", "length of a side bar in metres (diagonals sqrt(2), body bars sqrt(3) times)"},
       Kind::positive, {1e-3, 1e3}, &HingeTiming::side_length_m},
      {{"hinge_rate_deg_s", "°/s", "hinge swing rate, degrees per second"}, Kind::positive, kRateRange, &HingeTiming::hinge_rate_deg_s},
      {{"rotate_rate_deg_s", "°/s", "rotation about the gripped bar, degrees per second"}, Kind::positive, kRateRange,
       &HingeTiming::rotate_rate_deg_s},
      {{"translate_speed_m_s", "m/s", "travel along the gripped bar, metres per second"}, Kind::positive, {1e-6, 1e3},
       &HingeTiming::translate_speed_m_s},
      {{"grip_s", "s", "close a gripper on a bar, seconds"}, Kind::duration, kDurationRange, &HingeTiming::grip_s},
      {{"release_s", "s", "open a gripper, seconds"}, Kind::duration, kDurationRange, &HingeTiming::release_s},
      {{"detach_s", "s", "unscrew an element into the pod, seconds"}, Kind::duration, kDurationRange, &HingeTiming::detach_s},
      {{"attach_s", "s", "screw an element from the pod into its location, seconds"}, Kind::duration, kDurationRange,
       &HingeTiming::attach_s},
      {{"store_s", "s", "leave a carried element at a node connector, seconds"}, Kind::duration, kDurationRange, &HingeTiming::store_s},
      {{"retrieve_s", "s", "take an element from a node connector, seconds"}, Kind::duration, kDurationRange, &HingeTiming::retrieve_s},
      {{"capacity", "elements", "elements the pod carries (integer >= 1)"}, Kind::capacity, {1, 1e6}, nullptr,
       &HingeTiming::capacity},
      {{"node_capacity", "robots", "robot hinges a node holds at one time (integer >= 1)"}, Kind::capacity, {1, 1e6},
       nullptr, &HingeTiming::node_capacity},
  };
  return infos;
}

const KeyInfo* findKey(std::string_view name) {
  for (const KeyInfo& info : keyInfos()) {
    if (info.key.name == name) return &info;
  }
  return nullptr;
}

std::string knownKeys() {
  std::string names;
  for (const KeyInfo& info : keyInfos()) {
    if (!names.empty()) names += ", ";
    names += info.key.name;
  }
  return names;
}

void checkValue(const KeyInfo& info, double value, const std::string& origin) {
  const std::string where = origin + ": " + std::string(info.key.name);
  if (!std::isfinite(value)) throw DataError(where + ": not a finite number");
  const Range range = info.range;
  const std::string shown = where + " = " + core::shortestDouble(value);
  const std::string allowed = " (allowed: " + core::shortestDouble(range.least) + " to " + core::shortestDouble(range.most) + ")";
  switch (info.kind) {
    case Kind::positive:
      if (value <= 0) throw DataError(shown + ": must be greater than 0" + allowed);
      break;
    case Kind::duration:
      if (value < 0) throw DataError(shown + ": a duration cannot be negative" + allowed);
      break;
    case Kind::capacity:
      if (value != std::floor(value) || value < 1) {
        throw DataError(shown + ": must be a whole number of " + std::string(info.key.unit) + ", at least 1" + allowed);
      }
      break;
  }
  if (value < range.least || value > range.most) throw DataError(shown + ": out of range" + allowed);
}

}  // namespace

double HingeTiming::barLengthM(const planning::Bar& bar) const {
  return side_length_m * std::sqrt(static_cast<double>(static_cast<int>(planning::typeOf(bar))));
}

double HingeTiming::value(std::string_view key) const {
  const KeyInfo* info = findKey(key);
  if (!info) throw DataError("unknown timing key '" + std::string(key) + "' (known: " + knownKeys() + ")");
  return info->real ? this->*(info->real) : static_cast<double>(this->*(info->whole));
}

double HingeTiming::rollSeconds(const planning::Bar& bar) const { return barLengthM(bar) / translate_speed_m_s; }

double HingeTiming::translateSeconds(const planning::Bar& bar) const { return rollSeconds(bar) + grip_s + release_s; }

double HingeTiming::rotateSeconds(double degrees) const { return degrees / rotate_rate_deg_s; }

double HingeTiming::swingSeconds(double degrees) const { return degrees / hinge_rate_deg_s; }

const std::vector<TimingKey>& timingKeys() {
  static const std::vector<TimingKey> keys = [] {
    std::vector<TimingKey> out;
    for (const KeyInfo& info : keyInfos()) out.push_back(info.key);
    return out;
  }();
  return keys;
}

void validate(const HingeTiming& timing, const std::string& origin) {
  for (const KeyInfo& info : keyInfos()) checkValue(info, timing.value(info.key.name), origin);
}

void setTimingValue(HingeTiming& timing, const std::string& key, const std::string& value, const std::string& origin) {
  const KeyInfo* info = findKey(key);
  if (!info) throw DataError(origin + ": unknown timing key '" + core::excerpt(key) + "' (known: " + knownKeys() + ")");
  const double number = core::parseFiniteNumber(key, value, origin);
  checkValue(*info, number, origin);
  if (info->real) {
    timing.*(info->real) = number;
  } else {
    timing.*(info->whole) = static_cast<int>(number);
  }
}

HingeTiming timingFromIni(const std::string& text, const std::string& origin, HingeTiming base) {
  std::vector<std::string> names;
  for (const KeyInfo& info : keyInfos()) names.emplace_back(info.key.name);
  for (const core::IniValue& v : core::readIniValues(text, origin, names, "timing", knownKeys())) {
    setTimingValue(base, v.key, v.value, origin);
  }
  return base;
}

std::string timingToIni(const HingeTiming& timing) {
  std::ostringstream out;
  out << "# trussmorph hinge-robot timing (Boost.Program_options INI syntax); see docs/timing.md\n";
  for (const KeyInfo& info : keyInfos()) {
    out << "# " << info.key.meaning << "\n" << info.key.name << " = " << core::shortestDouble(timing.value(info.key.name))
        << "\n";
  }
  return out.str();
}

Eigen::Vector3d rayFrom(const planning::Bar& bar, const planning::Node& from) {
  const planning::Node& to = bar.a == from ? bar.b : bar.a;
  return Eigen::Vector3d(to.x - from.x, to.y - from.y, to.z - from.z).normalized();
}

double angleDeg(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  const double nu = u.norm();
  const double nv = v.norm();
  if (nu == 0 || nv == 0) return 0;
  const double cosine = std::clamp(u.dot(v) / (nu * nv), -1.0, 1.0);
  return std::acos(cosine) * 180.0 / std::numbers::pi;
}

double angleAtNodeDeg(const planning::Bar& first, const planning::Bar& second, const planning::Node& node) {
  return angleDeg(rayFrom(first, node), rayFrom(second, node));
}

}  // namespace trussmorph::agents
