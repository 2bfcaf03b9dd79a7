#include "agents/start_positions.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "planning/errors.hpp"

namespace trussmorph::agents {

namespace {

void requireRobots(int robots) {
  if (robots < 1) throw UsageError("--robots must be at least 1, got " + std::to_string(robots));
}

long squaredMidpointDistance(const planning::Bar& p, const planning::Bar& q) {
  // doubled midpoints keep the arithmetic in integers
  const long dx = (p.a.x + p.b.x) - (q.a.x + q.b.x);
  const long dy = (p.a.y + p.b.y) - (q.a.y + q.b.y);
  const long dz = (p.a.z + p.b.z) - (q.a.z + q.b.z);
  return dx * dx + dy * dy + dz * dz;
}

std::string trimmed(const std::string& line) {
  const std::string noComment = line.substr(0, line.find('#'));
  const auto first = noComment.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = noComment.find_last_not_of(" \t\r");
  return noComment.substr(first, last - first + 1);
}

std::optional<planning::Bar> parseBar(const std::string& text) {
  static const std::regex pattern(R"(\(\s*(-?\d+)\s*,\s*(-?\d+)\s*,\s*(-?\d+)\s*\)\s*-\s*\(\s*(-?\d+)\s*,\s*(-?\d+)\s*,\s*(-?\d+)\s*\))");
  std::smatch m;
  if (!std::regex_match(text, m, pattern)) return std::nullopt;
  int v[6];
  for (int i = 0; i < 6; ++i) {
    const std::string s = m[i + 1].str();
    if (std::from_chars(s.data(), s.data() + s.size(), v[i]).ec != std::errc()) return std::nullopt;
  }
  return planning::makeBar({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
}

}  // namespace

planning::Node startNode(const planning::Bar& bar) { return bar.a.z == 0 ? bar.a : bar.b; }

StartPositions defaultStartPositions(const planning::Structure& source, int robots, std::uint64_t seed) {
  requireRobots(robots);
  std::vector<planning::Bar> ground;
  for (const planning::Bar& b : planning::sortedBars(source.bars)) {
    if (planning::touchesGround(b)) ground.push_back(b);
  }
  StartPositions starts(static_cast<std::size_t>(robots));
  if (ground.empty()) return starts;
  // nearest[i]: squared distance to the closest pick so far, -1 once picked
  std::vector<long> nearest(ground.size(), std::numeric_limits<long>::max());
  std::size_t pick = static_cast<std::size_t>(seed % ground.size());
  for (std::size_t r = 0; r < starts.size() && r < ground.size(); ++r) {
    starts[r] = ground[pick];
    nearest[pick] = -1;
    for (std::size_t i = 0; i < ground.size(); ++i) {
      if (nearest[i] >= 0) nearest[i] = std::min(nearest[i], squaredMidpointDistance(ground[i], ground[pick]));
    }
    pick = static_cast<std::size_t>(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
  }
  return starts;
}

void validateStartPositions(const StartPositions& starts, const planning::Structure& source, const std::string& origin) {
  const std::set<planning::Bar> bars(source.bars.begin(), source.bars.end());
  std::map<planning::Bar, std::size_t> taken;
  for (std::size_t r = 0; r < starts.size(); ++r) {
    if (!starts[r]) continue;
    const planning::Bar& b = *starts[r];
    const std::string who = origin + ": robot " + std::to_string(r) + ": bar " + planning::toString(b);
    if (!bars.count(b)) throw DataError(who + " is not in the source structure");
    if (!planning::touchesGround(b)) throw DataError(who + " does not touch the ground (robots climb on only there)");
    const auto [it, fresh] = taken.emplace(b, r);
    if (!fresh) throw DataError(who + " is already taken by robot " + std::to_string(it->second));
  }
}

StartPositions readStartPositions(const std::string& text, const std::string& origin,
                                  const planning::Structure& source, int robots) {
  requireRobots(robots);
  StartPositions starts;
  std::istringstream in(text);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::string entry = trimmed(line);
    if (entry.empty()) continue;
    if (entry == "depot") {
      starts.push_back(std::nullopt);
      continue;
    }
    const auto bar = parseBar(entry);
    if (!bar) {
      throw DataError(origin + ":" + std::to_string(number) + ": expected 'depot' or a bar like (0,0,0)-(1,0,0), got '" +
                      entry + "'");
    }
    starts.push_back(bar);
  }
  if (starts.size() != static_cast<std::size_t>(robots)) {
    throw DataError(origin + ": names " + std::to_string(starts.size()) + " start(s) for " + std::to_string(robots) +
                    " robot(s); give one line per robot");
  }
  validateStartPositions(starts, source, origin);
  return starts;
}

}  // namespace trussmorph::agents
