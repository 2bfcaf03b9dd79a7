#include "experiments/viewer/replay_data.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "agents/check_trace.hpp"
#include "core/errors.hpp"
#include "experiments/viewer/base64.hpp"
#include "planning/check_plan.hpp"

namespace trussmorph::viewer {

namespace {

using planning::Bar;
using planning::Node;

// A growing little-endian byte array of one element type.
class Bytes {
 public:
  void u8(std::uint8_t v) { bytes_ += static_cast<char>(v); }
  void i32(std::int32_t v) { putLittle(static_cast<std::uint32_t>(v), 4); }
  void f64(double v) { putLittle(std::bit_cast<std::uint64_t>(v), 8); }
  std::string base64() const { return viewer::base64(bytes_); }

 private:
  void putLittle(std::uint64_t v, int size) {
    for (int k = 0; k < size; ++k) bytes_ += static_cast<char>((v >> (8 * k)) & 0xff);
  }
  std::string bytes_;
};

std::int32_t narrow(std::size_t index) { return static_cast<std::int32_t>(index); }

// Dense ids of the nodes and bar locations the page draws; bar location i < source.bars.size() is
// source bar i, where element i starts.
class Ids {
 public:
  std::int32_t node(const Node& n) {
    const auto [it, fresh] = nodes_.emplace(n, narrow(nodes_.size()));
    if (fresh) {
      nodeBytes_.i32(n.x);
      nodeBytes_.i32(n.y);
      nodeBytes_.i32(n.z);
    }
    return it->second;
  }
  std::int32_t bar(const Bar& b) {
    const auto found = bars_.find(b);
    if (found != bars_.end()) return found->second;
    const std::int32_t a = node(b.a);
    const std::int32_t z = node(b.b);
    barBytes_.i32(a);
    barBytes_.i32(z);
    return bars_.emplace(b, narrow(bars_.size())).first->second;
  }
  // A location: a bar's id, or -(node id + 1) for a node.
  std::int32_t location(const planning::Location& where) {
    if (const Bar* b = std::get_if<Bar>(&where)) return bar(*b);
    return -node(std::get<Node>(where)) - 1;
  }
  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t barCount() const { return bars_.size(); }
  const Bytes& nodeBytes() const { return nodeBytes_; }
  const Bytes& barBytes() const { return barBytes_; }

 private:
  std::unordered_map<Node, std::int32_t, planning::NodeHash> nodes_;
  std::unordered_map<Bar, std::int32_t, planning::BarHash> bars_;
  Bytes nodeBytes_;
  Bytes barBytes_;
};

nlohmann::json planJson(const planning::Plan& plan, Ids& ids) {
  for (const Bar& b : plan.source.bars) ids.bar(b);
  Bytes target;
  for (const Bar& b : plan.target.bars) target.i32(ids.bar(b));
  Bytes element, from, to, pathStart, path;
  std::size_t nodes = 0;
  for (const planning::Move& m : plan.moves) {
    element.i32(narrow(m.element));
    from.i32(ids.location(m.from));
    to.i32(ids.location(m.to));
    pathStart.i32(narrow(nodes));
    for (const Node& n : m.path) path.i32(ids.node(n));
    nodes += m.path.size();
  }
  pathStart.i32(narrow(nodes));
  const planning::PlanSummary& s = plan.summary;
  return {{"source", plan.source.name},
          {"target", plan.target.name},
          {"sourceBars", plan.source.bars.size()},
          {"targetBars", target.base64()},
          {"summary",
           {{"kept", s.kept}, {"moving", s.moving}, {"matching_cost", s.matchingCost}, {"cost", s.cost},
            {"queued", s.queued}, {"parked", s.parked}, {"leftover", s.leftover}, {"unbuilt", s.unbuilt}}},
          {"moves",
           {{"count", plan.moves.size()}, {"element", element.base64()}, {"from", from.base64()}, {"to", to.base64()},
            {"pathStart", pathStart.base64()}, {"path", path.base64()}}}};
}

nlohmann::json traceJson(const agents::Trace& trace, Ids& ids) {
  Bytes robot, action, start, end, element, a, b;
  std::size_t robots = 0;
  for (const agents::TraceRow& r : trace) {
    robots = std::max(robots, r.robot + 1);
    robot.i32(narrow(r.robot));
    action.u8(static_cast<std::uint8_t>(r.action));
    start.f64(r.start);
    end.f64(r.end);
    element.i32(r.element ? narrow(*r.element) : -1);
    // A bar's row names its bar location too, so every bar a robot is on has an id.
    if (const auto bar = agents::rowBar(r)) ids.bar(*bar);
    a.i32(r.a ? ids.node(*r.a) : -1);
    b.i32(r.b ? ids.node(*r.b) : -1);
  }
  return {{"rows", trace.size()},     {"robots", robots},
          {"robot", robot.base64()},  {"action", action.base64()}, {"start", start.base64()},
          {"end", end.base64()},      {"element", element.base64()}, {"a", a.base64()},
          {"b", b.base64()}};
}

nlohmann::json actionNames() {
  nlohmann::json names = nlohmann::json::array();
  for (int k = 0; k <= static_cast<int>(agents::Action::wait); ++k) {
    names.push_back(std::string(agents::toString(static_cast<agents::Action>(k))));
  }
  return names;
}

std::string count(std::size_t n) { return std::to_string(n); }

}  // namespace

void checkReplayInputs(const planning::Plan& plan, const agents::Trace* trace, const std::string& planOrigin,
                       const std::string& traceOrigin) {
  const planning::PlanCheck planCheck = planning::checkPlan(plan);
  if (!planCheck.ok) throw DataError(planOrigin + ": not a valid plan: " + planCheck.violation);
  const std::size_t locations = plan.source.bars.size() + plan.target.bars.size();
  if (locations > kMaxBarLocations) {
    throw DataError(planOrigin + ": " + count(locations) + " source and target bars, more than the viewer's limit of " +
                    count(kMaxBarLocations) + " (docs/viewer.md)");
  }
  if (trace == nullptr) return;
  if (trace->size() > kMaxTraceRows) {
    throw DataError(traceOrigin + ": " + count(trace->size()) + " rows, more than the viewer's limit of " +
                    count(kMaxTraceRows) + " (docs/viewer.md)");
  }
  // Before the checker, which sizes its tables by the largest robot id.
  for (std::size_t i = 0; i < trace->size(); ++i) {
    if ((*trace)[i].robot >= kMaxRobots) {
      throw DataError(traceOrigin + ":" + count(i + 2) + ": robot " + count((*trace)[i].robot) +
                      ": the viewer shows robots 0 to " + count(kMaxRobots - 1) + " (docs/viewer.md)");
    }
  }
  const agents::TraceCheck traceCheck = agents::checkTrace(*trace, plan, std::nullopt);
  if (!traceCheck.ok) {
    throw DataError(traceOrigin + ": does not execute the plan " + planOrigin + ": " + traceCheck.violation);
  }
}

std::string replayDataJson(const planning::Plan& plan, const agents::Trace* trace, const std::string& title) {
  Ids ids;
  nlohmann::json doc = {{"format", "trussmorph.replay"}, {"version", 1}, {"title", title}, {"actions", actionNames()}};
  doc["plan"] = planJson(plan, ids);
  doc["trace"] = trace ? traceJson(*trace, ids) : nlohmann::json();
  doc["nodes"] = {{"count", ids.nodeCount()}, {"xyz", ids.nodeBytes().base64()}};
  doc["bars"] = {{"count", ids.barCount()}, {"ends", ids.barBytes().base64()}};
  std::string text = doc.dump(-1, ' ', true);
  // Only strings can hold '<'; as \u003c no "</script>" or "<!--" can end the page's data element.
  std::string safe;
  safe.reserve(text.size());
  for (const char c : text) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  return safe;
}

}  // namespace trussmorph::viewer
