#include "bench/planner_bench.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>

#include "bench/pairs.hpp"
#include "bench/power_fit.hpp"
#include "bench/repeat.hpp"
#include "planning/matchers.hpp"
#include "planning/planner.hpp"

namespace trussmorph::bench {

namespace {

using planning::MatcherEntry;

// A pair's answer: whether a placement was found, its matching cost and the placement.
struct Answer {
  bool found = false;
  long cost = 0;
  planning::Placement placement;
  bool operator==(const Answer&) const = default;
};

// What a case's match() run reports, summed over its pairs, with each pair's answer.
struct Figures {
  planning::MatchStats stats;
  std::vector<Answer> answers;

  std::vector<double> encode() const {
    std::vector<double> v{static_cast<double>(stats.placements), static_cast<double>(stats.evaluated),
                          static_cast<double>(stats.pruned), static_cast<double>(stats.infeasible)};
    for (const Answer& a : answers) {
      v.insert(v.end(), {a.found ? 1.0 : 0.0, static_cast<double>(a.cost), static_cast<double>(a.placement.rotationDeg),
                         static_cast<double>(a.placement.dx), static_cast<double>(a.placement.dy)});
    }
    return v;
  }

  static Figures decode(const std::vector<double>& v) {
    Figures f;
    f.stats = {static_cast<std::size_t>(v[0]), static_cast<std::size_t>(v[1]), static_cast<std::size_t>(v[2]),
               static_cast<std::size_t>(v[3])};
    for (std::size_t i = 4; i + 4 < v.size(); i += 5) {
      f.answers.push_back({v[i] != 0, static_cast<long>(v[i + 1]),
                           {static_cast<int>(v[i + 2]), static_cast<int>(v[i + 3]), static_cast<int>(v[i + 4])}});
    }
    return f;
  }
};

// match() on every pair.
Figures matchPairs(const std::vector<BenchPair>& pairs, const MatcherEntry& matcher) {
  Figures f;
  for (const BenchPair& p : pairs) {
    const std::optional<planning::Matching> m = planning::match(p.source, p.target, matcher);
    if (!m) {
      f.answers.emplace_back();
      continue;
    }
    f.stats.placements += m->stats.placements;
    f.stats.evaluated += m->stats.evaluated;
    f.stats.pruned += m->stats.pruned;
    f.stats.infeasible += m->stats.infeasible;
    f.answers.push_back({true, m->cost, m->placement});
  }
  return f;
}

// plan() (matching, move order and its replay check) on every pair: how many came out ok.
std::vector<double> planPairs(const std::vector<BenchPair>& pairs, const MatcherEntry& matcher) {
  double ok = 0;
  for (const BenchPair& p : pairs) ok += planning::plan(p.source, p.target, planning::PlanOptions{&matcher, &planning::defaultMoveOrder(), std::nullopt}).status == planning::PlanStatus::ok;
  return {ok};
}

std::string placementText(const std::vector<Answer>& answers) {
  if (answers.size() != 1) return std::to_string(answers.size()) + " pairs";
  const Answer& a = answers.front();
  if (!a.found) return "none";
  char text[48];
  std::snprintf(text, sizeof text, "rot %d, %+d, %+d", a.placement.rotationDeg, a.placement.dx, a.placement.dy);
  return text;
}

long totalCost(const std::vector<Answer>& answers) {
  long sum = 0;
  for (const Answer& a : answers) sum += a.cost;
  return sum;
}

std::string secondsText(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", s);
  return text;
}

// "~42x" for timesText("~", 42.3).
std::string timesText(const char* prefix, double ratio) {
  char text[48];
  std::snprintf(text, sizeof text, "%s%.0fx", prefix, ratio);
  return text;
}

const std::vector<std::string> kColumns{"case",       "bars",        "matcher",   "runs",          "match_cpu_s",
                                        "match_wall_s", "plan_cpu_s", "plan_wall_s", "peak_rss_mib", "placements",
                                        "evaluated",  "pruned",      "infeasible", "matching_cost", "placement",
                                        "speedup",    "status"};

// A case's match() repetitions and, for the matchers that plan, its plan() repetitions.
struct Measured {
  Repeated match;
  std::optional<Repeated> plan;
  long peakRssKiB() const { return std::max(match.peakRssKiB, plan ? plan->peakRssKiB : 0L); }
};

struct Row {
  std::string name;
  std::string bars;  // "source->target", empty for a group of pairs
};

class PlannerBench {
 public:
  explicit PlannerBench(const BenchConfig& config)
      : config_(config),
        result_{Table("planner: default (pruned) vs baseline matcher; match() alone, and plan() = match + order + replay",
                      kColumns),
                {}} {}

  PartResult run() {
    runCase("builtin (15 pairs)", builtinPairs());
    for (int size : nominalSizes()) {
      if (config_.quick && size > nominalSizes().front()) break;
      for (BenchPair& pair : benchPairs(size)) runCase(pair.family + "-" + std::to_string(size), {pair});
    }
    noteGrowth();
    result_.table.note("targets: 15 built-in pairs planned < 50 ms in total; pruned >= 20x faster than baseline at ~1,000 "
                       "bars with identical answers; ~10,000 bars planned < 60 s with peak RSS < 2 GiB");
    result_.table.note("CPU seconds median [min, max], wall seconds median; speedup = baseline / pruned match CPU medians; "
                       "peak RSS: the largest of the case's child processes");
    return std::move(result_);
  }

 private:
  // Skip the baseline when a fit over this family's smaller sizes predicts more than this.
  double baselineSkipSeconds() const { return config_.quick ? 5 : 240; }
  double limitSeconds() const { return config_.quick ? 30 : 300; }

  void runCase(const std::string& name, const std::vector<BenchPair>& pairs) {
    const std::string family = pairs.front().family;
    const bool builtin = family == "builtin";
    const Row row{name, builtin ? "" : std::to_string(pairs.front().bars()) + "->" + std::to_string(pairs.front().target.bars.size())};
    const double n = static_cast<double>(pairs.front().bars());
    const Budget budget{config_.repetitions, limitSeconds(), config_.quick ? 5.0 : 60.0};
    const auto measure = [&](const MatcherEntry& matcher, bool withPlan) {
      std::cerr << "planner: " << name << ", " << matcher.name << "\n";
      Measured m{repeatInChildren([&] { return matchPairs(pairs, matcher).encode(); }, budget), std::nullopt};
      if (withPlan && m.match.ok()) m.plan = repeatInChildren([&] { return planPairs(pairs, matcher); }, budget);
      return m;
    };

    const Measured pruned = measure(*planning::findMatcher("pruned"), true);
    const std::optional<Figures> prunedFigures = addRow(row, "pruned", pruned, std::nullopt);
    if (prunedFigures && !builtin) {
      prunedPoints_[family].emplace_back(n, pruned.match.cpu.median);
      memoryPoints_[family].emplace_back(n, static_cast<double>(std::max(1L, pruned.peakRssKiB() - baselineKiB_)));
    }
    if (const auto predicted = baselinePrediction(family, n); predicted && *predicted > baselineSkipSeconds()) {
      const std::string why = "skipped, extrapolated " + secondsText(*predicted);
      std::vector<Cell> cells{Cell::of(row.name), Cell::of(row.bars), Cell::of("baseline"), Cell::integer(0), Cell::of(why)};
      cells.resize(kColumns.size() - 2, Cell::of(""));
      cells.push_back(prunedFigures ? Cell::of(timesText("~", *predicted / pruned.match.cpu.median)) : Cell::of(""));
      cells.push_back(Cell::of(why));
      result_.table.add(std::move(cells));
      result_.table.note(name + ": baseline skipped, a power fit over its smaller sizes predicts " + secondsText(*predicted) +
                         " of CPU for match() (skip above " + secondsText(baselineSkipSeconds()) + ")");
      return;
    }
    const Measured baseline = measure(*planning::findMatcher("baseline"), builtin);
    std::optional<double> speedup;
    if (prunedFigures && baseline.match.ok()) speedup = baseline.match.cpu.median / pruned.match.cpu.median;
    const std::optional<Figures> baselineFigures = addRow(row, "baseline", baseline, speedup);
    if (baselineFigures && !builtin) baselinePoints_[family].emplace_back(n, baseline.match.cpu.median);
    if (baseline.match.end == ChildEnd::timedOut && prunedFigures) {
      result_.table.note(name + ": baseline exceeded " + secondsText(limitSeconds()) + ", so the speedup is " +
                         timesText("above ", limitSeconds() / pruned.match.wall.median));
    }
    if (prunedFigures && baselineFigures) compare(name, pairs, *prunedFigures, *baselineFigures);
  }

  // From a power fit over the family's measured baseline sizes; nullopt with fewer than two.
  std::optional<double> baselinePrediction(const std::string& family, double n) {
    const auto& points = baselinePoints_[family];
    if (points.size() < 2) return std::nullopt;
    return fitPower(points).at(n);
  }

  std::optional<Figures> addRow(const Row& row, const std::string& matcher, const Measured& m, std::optional<double> speedup) {
    const Cell peak = Cell::number(static_cast<double>(m.peakRssKiB()) / 1024, 1);
    std::vector<Cell> cells{Cell::of(row.name), Cell::of(row.bars), Cell::of(matcher), Cell::integer(m.match.runs)};
    if (!m.match.ok()) {
      if (m.match.end == ChildEnd::failed) result_.failures.push_back("planner " + row.name + " " + matcher + ": " + m.match.why());
      cells.push_back(Cell::of(m.match.why()));
      cells.resize(6, Cell::of(""));
      cells.push_back(peak);
      cells.resize(kColumns.size() - 1, Cell::of(""));
      cells.push_back(Cell::of(m.match.why()));
      result_.table.add(std::move(cells));
      return std::nullopt;
    }
    const Figures f = Figures::decode(m.match.values);
    std::string status = "ok";
    cells.push_back(Cell::spread(m.match.cpu, 4));
    cells.push_back(Cell::number(m.match.wall.median, 4));
    if (!m.plan) {
      cells.insert(cells.end(), {Cell::of("-"), Cell::of("-")});
    } else if (!m.plan->ok()) {
      status = "plan " + m.plan->why();
      if (m.plan->end == ChildEnd::failed) result_.failures.push_back("planner " + row.name + " " + matcher + ": " + status);
      cells.insert(cells.end(), {Cell::of(m.plan->why()), Cell::of("")});
    } else {
      cells.insert(cells.end(), {Cell::spread(m.plan->cpu, 4), Cell::number(m.plan->wall.median, 4)});
      const auto planned = static_cast<std::size_t>(m.plan->values[0]);
      if (planned != f.answers.size()) status = std::to_string(f.answers.size() - planned) + " plan(s) infeasible";
    }
    const auto count = [](std::size_t v) { return Cell::integer(static_cast<long long>(v)); };
    cells.insert(cells.end(), {peak, count(f.stats.placements), count(f.stats.evaluated), count(f.stats.pruned),
                               count(f.stats.infeasible), Cell::integer(totalCost(f.answers)), Cell::of(placementText(f.answers)),
                               speedup ? Cell::number(*speedup, 1) : Cell::of(""), Cell::of(status)});
    result_.table.add(std::move(cells));
    return f;
  }

  void compare(const std::string& name, const std::vector<BenchPair>& pairs, const Figures& pruned, const Figures& baseline) {
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (pruned.answers[i] == baseline.answers[i]) continue;
      const auto text = [](const Answer& a) {
        return a.found ? "cost " + std::to_string(a.cost) + " at " + placementText({a}) : std::string("no placement");
      };
      result_.failures.push_back("MISMATCH " + name + " " + pairs[i].name() + ": pruned " + text(pruned.answers[i]) +
                                 ", baseline " + text(baseline.answers[i]));
    }
  }

  void noteGrowth() {
    const auto note = [&](const std::string& what, const std::map<std::string, std::vector<std::pair<double, double>>>& all) {
      for (const auto& [family, points] : all) {
        if (points.size() < 2) continue;
        char text[160];
        std::snprintf(text, sizeof text, "growth, %s %s: ~ n^%.2f over %zu sizes", family.c_str(), what.c_str(),
                      fitPower(points).exponent, points.size());
        result_.table.note(text);
      }
    };
    note("pruned match time", prunedPoints_);
    note("baseline match time", baselinePoints_);
    note("pruned peak RSS above a no-op child's", memoryPoints_);
  }

  const BenchConfig& config_;
  PartResult result_;
  long baselineKiB_ = baselineRssKiB();
  std::map<std::string, std::vector<std::pair<double, double>>> baselinePoints_;  // family -> (bars, match s)
  std::map<std::string, std::vector<std::pair<double, double>>> prunedPoints_;
  std::map<std::string, std::vector<std::pair<double, double>>> memoryPoints_;     // family -> (bars, KiB)
};

}  // namespace

PartResult benchPlanner(const BenchConfig& config) { return PlannerBench(config).run(); }

}  // namespace trussmorph::bench
