#include "agents/structural_loads.hpp"

#include <map>
#include <optional>

#include "core/errors.hpp"
#include "planning/structural_members.hpp"

namespace trussmorph::agents {

namespace {

struct RobotLoad {
  std::optional<planning::Node> node;  // hinge node, once known
  std::optional<std::size_t> carrying;
};

mechanics::LoadCase robotLoads(const std::map<std::size_t, RobotLoad>& robots, const planning::Plan& plan,
                               const mechanics::MechanicsParams& params) {
  mechanics::LoadCase loads;
  for (const auto& [id, r] : robots) {
    if (!r.node) continue;
    double kg = params.robot_mass_kg;
    if (r.carrying) kg += params.barMassKg(static_cast<int>(planning::typeOf(plan.source.bars[*r.carrying])));
    loads.masses.push_back({planning::toPoint(*r.node), kg});
  }
  return loads;
}

}  // namespace

std::vector<planning::StructuralChange> traceChanges(const planning::Plan& plan, const Trace& trace,
                                                     const mechanics::MechanicsParams& params) {
  std::map<std::size_t, std::vector<std::size_t>> movesOf;  // element -> its moves in plan order
  for (std::size_t i = 0; i < plan.moves.size(); ++i) movesOf[plan.moves[i].element].push_back(i);
  std::map<std::size_t, std::size_t> started;  // element -> moves begun
  std::map<std::size_t, RobotLoad> robots;
  std::vector<planning::StructuralChange> out;
  for (std::size_t line = 0; line < trace.size(); ++line) {
    const TraceRow& row = trace[line];
    RobotLoad& robot = robots[row.robot];
    if (row.a) robot.node = row.a;
    const bool begins = row.action == Action::detach || row.action == Action::retrieve;
    const bool ends = row.action == Action::attach || row.action == Action::store;
    if (!begins && !ends) continue;
    const std::string where = "trace row " + std::to_string(line + 1);
    if (!row.element || !row.a) throw DataError(where + ": a " + std::string(row.action == Action::detach ? "detach" : "structural") + " row without element or node");
    const std::size_t element = *row.element;
    const auto moves = movesOf.find(element);
    std::size_t& begun = started[element];
    if (moves == movesOf.end() || (begins && begun >= moves->second.size()) || (ends && begun == 0)) {
      throw DataError(where + ": element " + std::to_string(element) + " has no such move in the plan");
    }
    if (begins) ++begun;
    const std::size_t move = moves->second[begun - 1];
    planning::StructuralChange c;
    c.move = move;
    c.element = element;
    if (row.action == Action::detach || row.action == Action::attach) {
      const auto bar = rowBar(row);
      if (!bar) throw DataError(where + ": the row names no bar");
      c.at = *bar;
      c.kind = row.action == Action::detach ? planning::ChangeKind::detach : planning::ChangeKind::attach;
    } else {
      c.at = *row.a;
      c.kind = row.action == Action::retrieve ? planning::ChangeKind::retrieve : planning::ChangeKind::store;
    }
    robot.carrying = begins ? std::optional<std::size_t>(element) : std::nullopt;
    c.robots = robotLoads(robots, plan, params);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace trussmorph::agents
