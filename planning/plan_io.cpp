#include "planning/plan_io.hpp"

#include <limits>
#include <set>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/text_io.hpp"
#include "planning/json_lattice.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::planning {

namespace {

using nlohmann::json;

json toJson(const Location& where) {
  if (const Bar* b = std::get_if<Bar>(&where)) return json{{"bar", toJson(*b)}};
  return json{{"node", toJson(std::get<Node>(where))}};
}

const json& member(const json& object, const char* key, const std::string& where) {
  if (!object.is_object()) throw DataError(where + ": expected an object, got " + core::excerpt(object));
  const auto it = object.find(key);
  if (it == object.end()) throw DataError(where + ": missing \"" + key + "\"");
  return *it;
}

constexpr long long kMaxInteger = std::numeric_limits<long long>::max();

std::size_t count(const json& object, const char* key, const std::string& where) {
  return static_cast<std::size_t>(integerFromJson(member(object, key, where), 0, kMaxInteger, where + "." + key));
}

long hops(const json& object, const char* key, const std::string& where) {
  return static_cast<long>(integerFromJson(member(object, key, where), 0, kMaxInteger, where + "." + key));
}

void onlyKeys(const json& object, std::set<std::string> allowed, const std::string& where) {
  if (!object.is_object()) throw DataError(where + ": expected an object, got " + core::excerpt(object));
  for (const auto& [key, value] : object.items()) {
    if (!allowed.count(key)) throw DataError(where + ": unknown key " + core::excerpt(json(key)));
  }
}

Location locationFromJson(const json& value, const std::string& where) {
  if (!value.is_object() || value.size() != 1) {
    throw DataError(where + ": expected {\"bar\": ...} or {\"node\": ...}, got " + core::excerpt(value));
  }
  if (value.contains("bar")) return barFromJson(value["bar"], where + ".bar");
  if (value.contains("node")) return nodeFromJson(value["node"], where + ".node");
  throw DataError(where + ": expected {\"bar\": ...} or {\"node\": ...}, got " + core::excerpt(value));
}

Structure structurePart(const json& value, const std::string& where) {
  onlyKeys(value, {"name", "bars"}, where);
  Structure s;
  const json& name = member(value, "name", where);
  if (!name.is_string()) throw DataError(where + ".name: expected a string");
  s.name = name.get<std::string>();
  const json& bars = member(value, "bars", where);
  if (!bars.is_array()) throw DataError(where + ".bars: expected an array");
  for (std::size_t i = 0; i < bars.size(); ++i) {
    s.bars.push_back(barFromJson(bars[i], where + ".bars[" + std::to_string(i) + "]"));
  }
  return s;
}

}  // namespace

nlohmann::json toJson(const Plan& plan) {
  auto structure = [](const Structure& s) {
    json bars = json::array();
    for (const Bar& b : s.bars) bars.push_back(toJson(b));
    return json{{"name", s.name}, {"bars", bars}};
  };
  json moves = json::array();
  for (const Move& m : plan.moves) {
    json path = json::array();
    for (const Node& n : m.path) path.push_back(toJson(n));
    moves.push_back(json{{"element", m.element},
                         {"type", std::string(toString(m.type))},
                         {"from", toJson(m.from)},
                         {"to", toJson(m.to)},
                         {"path", path}});
  }
  const PlanSummary& s = plan.summary;
  return json{{"format", "trussmorph.plan"},
              {"version", 2},
              {"source", structure(plan.source)},
              {"target", structure(plan.target)},
              {"placement",
               {{"rotation_deg", plan.placement.rotationDeg}, {"translation", {plan.placement.dx, plan.placement.dy, 0}}}},
              {"summary",
               {{"kept", s.kept},
                {"moving", s.moving},
                {"matching_cost", s.matchingCost},
                {"cost", s.cost},
                {"queued", s.queued},
                {"parked", s.parked},
                {"leftover", s.leftover},
                {"unbuilt", s.unbuilt}}},
              {"moves", moves}};
}

Plan planFromJson(const nlohmann::json& doc, const std::string& origin) {
  onlyKeys(doc, {"format", "version", "source", "target", "placement", "summary", "moves"}, origin);
  const json& format = member(doc, "format", origin);
  if (format != "trussmorph.plan") throw DataError(origin + ": format is " + core::excerpt(format) + ", expected \"trussmorph.plan\"");
  const json& version = member(doc, "version", origin);
  if (version == 1) {
    throw DataError(origin + ": plan version 1 counts parked elements as queued; this build reads version 2: plan again");
  }
  if (version != 2) throw DataError(origin + ": unsupported plan version " + core::excerpt(version) + " (this build reads 2)");
  Plan plan;
  plan.source = structurePart(member(doc, "source", origin), origin + ": source");
  plan.target = structurePart(member(doc, "target", origin), origin + ": target");
  const std::string pw = origin + ": placement";
  const json& placement = member(doc, "placement", origin);
  onlyKeys(placement, {"rotation_deg", "translation"}, pw);
  const long long rotation = integerFromJson(member(placement, "rotation_deg", pw), 0, 270, pw + ".rotation_deg");
  plan.placement.rotationDeg = static_cast<int>(rotation);
  if (rotation % 90 != 0) {
    throw DataError(pw + ".rotation_deg: expected 0, 90, 180 or 270");
  }
  const Node t = nodeFromJson(member(placement, "translation", pw), pw + ".translation");
  if (t.z != 0) throw DataError(pw + ".translation: z must be 0");
  plan.placement.dx = t.x;
  plan.placement.dy = t.y;
  const std::string sw = origin + ": summary";
  const json& summary = member(doc, "summary", origin);
  onlyKeys(summary, {"kept", "moving", "matching_cost", "cost", "queued", "parked", "leftover", "unbuilt"}, sw);
  plan.summary = PlanSummary{count(summary, "kept", sw),     count(summary, "moving", sw),
                             hops(summary, "matching_cost", sw), hops(summary, "cost", sw),
                             count(summary, "queued", sw),   count(summary, "leftover", sw),
                             count(summary, "unbuilt", sw),  count(summary, "parked", sw)};
  const json& moves = member(doc, "moves", origin);
  if (!moves.is_array()) throw DataError(origin + ": moves: expected an array");
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const std::string mw = origin + ": moves[" + std::to_string(i) + "]";
    const json& m = moves[i];
    onlyKeys(m, {"element", "type", "from", "to", "path"}, mw);
    Move move;
    move.element = count(m, "element", mw);
    const json& type = member(m, "type", mw);
    const auto parsed = type.is_string() ? barTypeFromString(type.get<std::string>()) : std::nullopt;
    if (!parsed) throw DataError(mw + ".type: expected \"side\", \"diagonal\" or \"body\", got " + core::excerpt(type));
    move.type = *parsed;
    move.from = locationFromJson(member(m, "from", mw), mw + ".from");
    move.to = locationFromJson(member(m, "to", mw), mw + ".to");
    const json& path = member(m, "path", mw);
    if (!path.is_array()) throw DataError(mw + ".path: expected an array of nodes");
    for (std::size_t k = 0; k < path.size(); ++k) {
      move.path.push_back(nodeFromJson(path[k], mw + ".path[" + std::to_string(k) + "]"));
    }
    plan.moves.push_back(std::move(move));
  }
  return plan;
}

Plan readPlan(const std::string& path) { return planFromJson(core::parseJsonText(core::readTextFile(path, kMaxPlanFileBytes), path), path); }

void writePlan(const Plan& plan, const std::string& path) { core::writeFileAtomically(path, toJson(plan).dump(1) + "\n"); }

}  // namespace trussmorph::planning
