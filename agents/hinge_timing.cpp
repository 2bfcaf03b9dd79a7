#include "agents/hinge_timing.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include <boost/program_options.hpp>

#include "core/errors.hpp"
#include "core/number_format.hpp"

namespace trussmorph::agents {

namespace {

namespace po = boost::program_options;

enum class Kind { positive, duration, capacity };

struct KeyInfo {
  TimingKey key;
  Kind kind;
  double HingeTiming::*real = nullptr;  // null for the capacity
};

const std::vector<KeyInfo>& keyInfos() {
  static const std::vector<KeyInfo> infos{
      {{"side_length_m", "length of a side bar in metres (diagonals sqrt(2), body bars sqrt(3) times)"},
       Kind::positive, &HingeTiming::side_length_m},
      {{"hinge_rate_deg_s", "hinge swing rate, degrees per second"}, Kind::positive, &HingeTiming::hinge_rate_deg_s},
      {{"rotate_rate_deg_s", "rotation about the gripped bar, degrees per second"}, Kind::positive,
       &HingeTiming::rotate_rate_deg_s},
      {{"translate_speed_m_s", "travel along the gripped bar, metres per second"}, Kind::positive,
       &HingeTiming::translate_speed_m_s},
      {{"grip_s", "close a gripper on a bar, seconds"}, Kind::duration, &HingeTiming::grip_s},
      {{"release_s", "open a gripper, seconds"}, Kind::duration, &HingeTiming::release_s},
      {{"detach_s", "unscrew an element into the pod, seconds"}, Kind::duration, &HingeTiming::detach_s},
      {{"attach_s", "screw an element from the pod into its location, seconds"}, Kind::duration,
       &HingeTiming::attach_s},
      {{"store_s", "leave a carried element at a node connector, seconds"}, Kind::duration, &HingeTiming::store_s},
      {{"retrieve_s", "take an element from a node connector, seconds"}, Kind::duration, &HingeTiming::retrieve_s},
      {{"capacity", "elements the pod carries (integer >= 1)"}, Kind::capacity, nullptr},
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
  switch (info.kind) {
    case Kind::positive:
      if (value <= 0) throw DataError(where + " = " + std::to_string(value) + ": must be greater than 0");
      break;
    case Kind::duration:
      if (value < 0) throw DataError(where + " = " + std::to_string(value) + ": a duration cannot be negative");
      break;
    case Kind::capacity:
      if (value < 1 || value != std::floor(value) || value > 1e6) {
        throw DataError(where + " = " + std::to_string(value) + ": must be a whole number of elements, at least 1");
      }
      break;
  }
}

}  // namespace

double HingeTiming::barLengthM(const planning::Bar& bar) const {
  return side_length_m * std::sqrt(static_cast<double>(static_cast<int>(planning::typeOf(bar))));
}

double HingeTiming::translateSeconds(const planning::Bar& bar) const { return barLengthM(bar) / translate_speed_m_s; }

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
  for (const KeyInfo& info : keyInfos()) {
    checkValue(info, info.real ? timing.*info.real : static_cast<double>(timing.capacity), origin);
  }
}

void setTimingValue(HingeTiming& timing, const std::string& key, const std::string& value, const std::string& origin) {
  const KeyInfo* info = findKey(key);
  if (!info) throw DataError(origin + ": unknown timing key '" + key + "' (known: " + knownKeys() + ")");
  double number = 0;
  const char* end = value.data() + value.size();
  const auto [stop, error] = std::from_chars(value.data(), end, number);
  if (error != std::errc() || stop != end) {
    throw DataError(origin + ": " + key + " = '" + value + "': not a number");
  }
  checkValue(*info, number, origin);
  if (info->real) {
    timing.*(info->real) = number;
  } else {
    timing.capacity = static_cast<int>(number);
  }
}

HingeTiming timingFromIni(const std::string& text, const std::string& origin, HingeTiming base) {
  po::options_description description;
  for (const KeyInfo& info : keyInfos()) {
    description.add_options()(std::string(info.key.name).c_str(), po::value<std::string>());
  }
  std::istringstream in(text);
  po::parsed_options parsed(&description);
  try {
    parsed = po::parse_config_file(in, description, false);
  } catch (const po::unknown_option& e) {
    throw DataError(origin + ": unknown timing key '" + e.get_option_name() + "' (known: " + knownKeys() + ")");
  } catch (const po::error& e) {
    throw DataError(origin + ": " + e.what());
  }
  for (const po::option& option : parsed.options) {
    if (option.value.size() != 1) throw DataError(origin + ": " + option.string_key + ": expected one value");
    setTimingValue(base, option.string_key, option.value.front(), origin);
  }
  return base;
}

std::string timingToIni(const HingeTiming& timing) {
  std::ostringstream out;
  out << "# trussmorph hinge-robot timing (Boost.Program_options INI syntax); see docs/timing.md\n";
  for (const KeyInfo& info : keyInfos()) {
    const double value = info.real ? timing.*info.real : static_cast<double>(timing.capacity);
    out << "# " << info.key.meaning << "\n" << info.key.name << " = " << core::shortestDouble(value) << "\n";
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
