#include "bench/order_speed_bench.hpp"

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "bench/repeat.hpp"
#include "planning/matchers.hpp"
#include "planning/move_orders.hpp"
#include "planning/planner.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::bench {

namespace {

struct SpeedPair {
  std::string source;  // structure references
  std::string target;
  bool quick = false;  // also in --quick
  bool whole = false;  // time the whole plan (matching and default order) instead of each order
};

const SpeedPair kPairs[] = {
    {"box:12x8x2", "box:8x8x3", true},
    {"box:24x16x4", "box:16x16x6", false},
    {"box:48x32x8", "box:32x32x12", false, true},  // the ~100,000-bar pair (80,344 -> 79,180 bars)
};

// An order's figures as the child hands them back: ok, cost, queued, moves.
std::vector<double> figures(const planning::OrderOutcome& o) {
  long cost = 0;
  std::size_t queued = 0;
  for (const planning::Move& m : o.moves) {
    cost += m.hops();
    queued += std::holds_alternative<planning::Node>(m.from);
  }
  return {o.ok ? 1.0 : 0.0, static_cast<double>(cost), static_cast<double>(queued), static_cast<double>(o.moves.size())};
}

}  // namespace

PartResult benchOrderSpeed(const BenchConfig& config) {
  PartResult result{Table("order-speed: time to order the moves of box pairs, the matching given",
                          {"pair", "bars", "order", "runs", "cpu_s", "wall_s", "peak_rss_mib", "cost", "matching_cost",
                           "queued", "moves"}),
                    {}};
  for (const SpeedPair& p : kPairs) {
    if (config.quick && !p.quick) continue;
    const planning::Structure source = planning::loadStructure(p.source);
    const planning::Structure target = planning::loadStructure(p.target);
    const std::string name = p.source + " -> " + p.target;
    const std::string bars = std::to_string(source.bars.size()) + "->" + std::to_string(target.bars.size());
    if (p.whole) {
      const Repeated r = repeatInChildren(
          [&] {
            const planning::PlanOutcome out = planning::plan(source, target);
            const planning::PlanSummary& s = out.plan.summary;
            return std::vector<double>{out.status == planning::PlanStatus::ok ? 1.0 : 0.0, static_cast<double>(s.cost),
                                       static_cast<double>(s.matchingCost), static_cast<double>(s.queued),
                                       static_cast<double>(out.plan.moves.size())};
          },
          Budget{1, 900.0, 900.0});
      if (!r.ok() || r.values[0] == 0) {
        result.failures.push_back(name + ": the whole plan " + (r.ok() ? "is infeasible" : r.why()));
        continue;
      }
      const std::vector<double>& v = r.values;
      result.table.add({Cell::of(name), Cell::of(bars), Cell::of("plan (matching + default)"), Cell::integer(r.runs),
                        Cell::spread(r.cpu, 3), Cell::number(r.wall.median, 3),
                        Cell::number(static_cast<double>(r.peakRssKiB) / 1024.0, 1), Cell::integer(static_cast<long long>(v[1])),
                        Cell::integer(static_cast<long long>(v[2])), Cell::integer(static_cast<long long>(v[3])),
                        Cell::integer(static_cast<long long>(v[4]))});
      continue;
    }
    const std::optional<planning::Matching> matching = planning::match(source, target, planning::defaultMatcher());
    if (!matching) {
      result.failures.push_back(name + ": no matching");
      continue;
    }
    const Budget budget{config.quick ? 1 : config.repetitions, config.quick ? 30.0 : 600.0, config.quick ? 5.0 : 120.0};
    auto row = [&](const std::string& label, const Repeated& r) {
      if (!r.ok()) {
        result.table.add({Cell::of(name), Cell::of(bars), Cell::of(label), Cell::integer(r.runs), Cell::of(r.why()), Cell::of(""),
                          Cell::of(""), Cell::of(""), Cell::integer(matching->cost), Cell::of(""), Cell::of("")});
        return;
      }
      const std::vector<double>& v = r.values;
      const bool refused = v[0] == 0;
      if (refused && label == planning::defaultMoveOrder().name) result.failures.push_back(name + ": the default order refused");
      result.table.add({Cell::of(name), Cell::of(bars), Cell::of(label), Cell::integer(r.runs), Cell::spread(r.cpu, 3),
                        Cell::number(r.wall.median, 3), Cell::number(static_cast<double>(r.peakRssKiB) / 1024.0, 1),
                        refused ? Cell::of("refused") : Cell::integer(static_cast<long long>(v[1])), Cell::integer(matching->cost),
                        Cell::integer(static_cast<long long>(v[2])), Cell::integer(static_cast<long long>(v[3]))});
    };
    for (const planning::MoveOrderEntry& order : planning::moveOrders()) {
      row(std::string(order.name),
          repeatInChildren([&] { return figures(order.make()->order(source, *matching, std::nullopt)); }, budget));
    }
  }
  result.table.note("targets (#11): the ~10,000-bar pair ordered by the default order < 1 s; the ~100,000-bar pair planned end to "
                    "end < 120 s and < 4 GiB");
  result.table.note("CPU seconds median [min, max] over fresh children (the matching computed before they fork); greedy is the "
                    "order before #11; a 'plan' row is one whole plan() in a child, matching included, not in --quick");
  return result;
}

}  // namespace trussmorph::bench
