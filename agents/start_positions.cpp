#include "agents/start_positions.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "core/errors.hpp"
#include "core/excerpt.hpp"

namespace trussmorph::agents {

namespace {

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

// Reads "(x,y,z)-(x,y,z)", blanks allowed around every token.
class BarText {
 public:
  explicit BarText(const std::string& text) : at_(text.data()), end_(text.data() + text.size()) {}

  std::optional<planning::Bar> parse() {
    const auto a = node();
    if (!a || !expect('-')) return std::nullopt;
    const auto b = node();
    skipBlanks();
    if (!b || at_ != end_) return std::nullopt;
    return planning::makeBar(*a, *b);
  }

 private:
  void skipBlanks() {
    while (at_ != end_ && (*at_ == ' ' || *at_ == '\t')) ++at_;
  }
  bool expect(char c) {
    skipBlanks();
    if (at_ == end_ || *at_ != c) return false;
    ++at_;
    return true;
  }
  std::optional<int> integer() {
    skipBlanks();
    int value = 0;
    const auto [next, ec] = std::from_chars(at_, end_, value);
    if (ec != std::errc() || std::abs(value) > planning::kCoordinateLimit) return std::nullopt;
    at_ = next;
    return value;
  }
  std::optional<planning::Node> node() {
    if (!expect('(')) return std::nullopt;
    const auto x = integer();
    if (!x || !expect(',')) return std::nullopt;
    const auto y = integer();
    if (!y || !expect(',')) return std::nullopt;
    const auto z = integer();
    if (!z || !expect(')')) return std::nullopt;
    return planning::Node{*x, *y, *z};
  }

  const char* at_;
  const char* end_;
};

std::optional<planning::Bar> parseBar(const std::string& text) { return BarText(text).parse(); }

}  // namespace

void checkRobotCount(int robots) {
  if (robots < 1) throw UsageError("--robots must be at least 1, got " + std::to_string(robots));
  if (robots > kMaxRobots) {
    throw UsageError("--robots must be at most " + std::to_string(kMaxRobots) + ", got " + std::to_string(robots));
  }
}

planning::Node startNode(const planning::Bar& bar) { return bar.a.z == 0 ? bar.a : bar.b; }

StartPositions defaultStartPositions(const planning::Structure& source, int robots, std::uint64_t seed) {
  checkRobotCount(robots);
  std::vector<planning::Bar> ground;
  for (const planning::Bar& b : planning::sortedBars(source.bars)) {
    if (planning::touchesGround(b)) ground.push_back(b);
  }
  StartPositions starts(static_cast<std::size_t>(robots));
  if (ground.empty()) return starts;
  // nearest[i]: squared distance to the closest pick so far, -1 once picked
  std::vector<long> nearest(ground.size(), std::numeric_limits<long>::max());
  // Bars whose start node is taken are out (-1 too): one robot hinge per node.
  std::set<planning::Node> taken;
  std::size_t pick = static_cast<std::size_t>(seed % ground.size());
  for (std::size_t r = 0; r < starts.size(); ++r) {
    starts[r] = ground[pick];
    taken.insert(startNode(ground[pick]));
    for (std::size_t i = 0; i < ground.size(); ++i) {
      if (nearest[i] < 0) continue;
      nearest[i] = taken.count(startNode(ground[i])) ? -1 : std::min(nearest[i], squaredMidpointDistance(ground[i], ground[pick]));
    }
    const auto next = std::max_element(nearest.begin(), nearest.end());
    if (*next < 0) break;
    pick = static_cast<std::size_t>(next - nearest.begin());
  }
  return starts;
}

std::string startPositionsText(const StartPositions& starts) {
  std::string text;
  for (const auto& start : starts) text += (start ? planning::toString(*start) : std::string("depot")) + "\n";
  return text;
}

void validateStartPositions(const StartPositions& starts, const planning::Structure& source, const std::string& origin) {
  const std::set<planning::Bar> bars(source.bars.begin(), source.bars.end());
  std::map<planning::Bar, std::size_t> taken;
  std::map<planning::Node, std::size_t> hinges;
  for (std::size_t r = 0; r < starts.size(); ++r) {
    if (!starts[r]) continue;
    const planning::Bar& b = *starts[r];
    const std::string who = origin + ": robot " + std::to_string(r) + ": bar " + planning::toString(b);
    if (!bars.count(b)) throw DataError(who + " is not in the source structure");
    if (!planning::touchesGround(b)) throw DataError(who + " does not touch the ground (robots climb on only there)");
    const auto [it, fresh] = taken.emplace(b, r);
    if (!fresh) throw DataError(who + " is already taken by robot " + std::to_string(it->second));
    const auto [at, free] = hinges.emplace(startNode(b), r);
    if (!free) {
      throw DataError(who + ": its hinge would be at " + planning::toString(startNode(b)) + " with robot " +
                      std::to_string(at->second) + "'s (one robot hinge per node)");
    }
  }
}

StartPositions readStartPositions(const std::string& text, const std::string& origin,
                                  const planning::Structure& source, int robots) {
  checkRobotCount(robots);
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
