#include "agents/summary.hpp"

#include <algorithm>
#include <iomanip>

namespace trussmorph::agents {

SimSummary summarize(const SimResult& result, const SimOptions& options, std::size_t moves) {
  SimSummary s;
  s.status = std::string(toString(result.status));
  s.reason = result.reason;
  s.policy = std::string(options.policy->name);
  s.robots = options.robots;
  s.seed = options.seed;
  s.makespan = result.makespan;
  s.endTime = result.endTime;
  s.bound = result.bound;
  if (result.status == SimStatus::completed) s.efficiency = efficiency(result.bound.seconds, result.makespan);
  s.moves = moves;
  s.movesDone = result.movesDone;
  s.events = result.events;
  std::vector<double> busy(static_cast<std::size_t>(options.robots), 0.0);
  std::vector<char> carried(busy.size(), 0);
  for (const TraceRow& row : result.trace) {
    const double seconds = row.end - row.start;
    ActionStats& a = s.actions[static_cast<std::size_t>(row.action)];
    ++a.count;
    a.seconds += seconds;
    if (row.action == Action::step) ++(row.element ? s.loadedSteps : s.emptySteps);
    if (row.action == Action::translate && row.element) ++s.loadedHops;
    if ((row.action == Action::detach || row.action == Action::retrieve) && row.robot < carried.size()) carried[row.robot] = 1;
    if (row.action == Action::wait) {
      s.waitSeconds += seconds;
    } else if (row.robot < busy.size()) {
      busy[row.robot] += seconds;
    }
  }
  for (double b : busy) s.utilisation.push_back(s.endTime > 0 ? b / s.endTime : 0.0);
  s.robotsCarrying = static_cast<std::size_t>(std::count(carried.begin(), carried.end(), 1));
  return s;
}

nlohmann::json toJson(const SimSummary& s) {
  nlohmann::json actions = nlohmann::json::object();
  for (std::size_t i = 0; i < s.actions.size(); ++i) {
    actions[std::string(toString(static_cast<Action>(i)))] = {{"count", s.actions[i].count},
                                                              {"seconds", s.actions[i].seconds}};
  }
  return {{"status", s.status},       {"reason", s.reason},           {"policy", s.policy},
          {"robots", s.robots},       {"robots_carrying", s.robotsCarrying}, {"seed", s.seed},
          {"makespan_s", s.makespan},
          {"end_s", s.endTime},       {"lower_bound_s", s.bound.seconds},
          {"critical_path_s", s.bound.criticalPath}, {"work_s", s.bound.work},
          {"efficiency", s.efficiency ? nlohmann::json(*s.efficiency) : nlohmann::json()}, {"moves", s.moves},             {"moves_done", s.movesDone},
          {"actions", actions},       {"loaded_steps", s.loadedSteps}, {"empty_steps", s.emptySteps},
          {"loaded_hops", s.loadedHops}, {"wait_s", s.waitSeconds},   {"utilisation", s.utilisation},
          {"events", s.events}};
}

void printSummary(const SimSummary& s, std::ostream& out) {
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << std::fixed << std::setprecision(1);
  out << "status      " << s.status << (s.reason.empty() ? "" : ": " + s.reason) << "\n"
      << "robots      " << s.robots << ", " << s.robotsCarrying << " of them carried elements; policy " << s.policy
      << ", seed " << s.seed << "\n"
      << "moves       " << s.movesDone << " of " << s.moves << " done\n"
      << "makespan    " << s.makespan << " s (last element in place; robots clear at " << s.endTime << " s)\n"
      << "bound       " << s.bound.seconds << " s = max(critical path " << s.bound.criticalPath << " s, work "
      << s.bound.work << " s / " << s.robots << ")";
  if (s.efficiency) out << "; efficiency " << std::setprecision(3) << *s.efficiency << std::setprecision(1);
  out << "\n"
      << "steps       " << s.loadedSteps << " loaded, " << s.emptySteps << " empty; " << s.loadedHops
      << " loaded element hops\n"
      << "wait        " << s.waitSeconds << " s in total\n"
      << "actions    ";
  for (std::size_t i = 0; i < s.actions.size(); ++i) {
    if (s.actions[i].count == 0) continue;
    out << " " << toString(static_cast<Action>(i)) << " " << s.actions[i].count << " (" << s.actions[i].seconds << " s)";
  }
  out << "\nutilisation";
  out << std::setprecision(0);
  for (std::size_t r = 0; r < s.utilisation.size(); ++r) out << " r" << r << " " << 100 * s.utilisation[r] << "%";
  out << "\nevents      " << s.events << "\n";
  out.flags(flags);
  out.precision(precision);
}

}  // namespace trussmorph::agents
