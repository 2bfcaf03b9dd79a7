#include "bench/planner_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>

#include "bench/pairs.hpp"
#include "bench/power_fit.hpp"
#include "bench/repeat.hpp"
#include "planning/planner.hpp"

namespace trussmorph::bench {

namespace {

using planning::MatcherKind;

double secondsOf(const std::function<void()>& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// What one run of a case reports, summed over its pairs, with each pair's answer.
struct Answer {
  bool found = false;
  long cost = 0;
  planning::Placement placement;
  bool operator==(const Answer&) const = default;
};

struct Figures {
  double matchSeconds = 0;
  double planSeconds = 0;
  planning::MatchStats stats;
  std::size_t planned = 0;  // pairs whose plan() was ok
  std::vector<Answer> answers;

  std::vector<double> encode() const {
    std::vector<double> v{matchSeconds,
                          planSeconds,
                          static_cast<double>(stats.placements),
                          static_cast<double>(stats.evaluated),
                          static_cast<double>(stats.pruned),
                          static_cast<double>(stats.infeasible),
                          static_cast<double>(planned)};
    for (const Answer& a : answers) {
      v.insert(v.end(), {a.found ? 1.0 : 0.0, static_cast<double>(a.cost), static_cast<double>(a.placement.rotationDeg),
                         static_cast<double>(a.placement.dx), static_cast<double>(a.placement.dy)});
    }
    return v;
  }

  static Figures decode(const std::vector<double>& v) {
    Figures f{v[0], v[1], {}, static_cast<std::size_t>(v[6]), {}};
    f.stats = {static_cast<std::size_t>(v[2]), static_cast<std::size_t>(v[3]), static_cast<std::size_t>(v[4]),
               static_cast<std::size_t>(v[5])};
    for (std::size_t i = 7; i + 4 < v.size(); i += 5) {
      f.answers.push_back({v[i] != 0, static_cast<long>(v[i + 1]),
                           {static_cast<int>(v[i + 2]), static_cast<int>(v[i + 3]), static_cast<int>(v[i + 4])}});
    }
    return f;
  }
};

// match() on every pair, timed; then, when asked, plan() (matching and move order) on every pair.
Figures runPairs(const std::vector<BenchPair>& pairs, MatcherKind kind, bool withPlan) {
  Figures f;
  for (const BenchPair& p : pairs) {
    std::optional<planning::Matching> m;
    f.matchSeconds += secondsOf([&] { m = planning::match(p.source, p.target, kind); });
    f.stats.placements += m ? m->stats.placements : 0;
    f.stats.evaluated += m ? m->stats.evaluated : 0;
    f.stats.pruned += m ? m->stats.pruned : 0;
    f.stats.infeasible += m ? m->stats.infeasible : 0;
    f.answers.push_back(m ? Answer{true, m->cost, m->placement} : Answer{});
  }
  if (!withPlan) return f;
  for (const BenchPair& p : pairs) {
    planning::PlanOutcome out;
    f.planSeconds += secondsOf([&] { out = planning::plan(p.source, p.target, planning::PlanOptions{kind}); });
    f.planned += out.status == planning::PlanStatus::ok ? 1 : 0;
  }
  return f;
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

class PlannerBench {
 public:
  explicit PlannerBench(const BenchConfig& config)
      : config_(config),
        result_{Table("planner: default (pruned) vs baseline matcher; match() alone, then plan() = match + order + replay",
                      {"case", "bars", "matcher", "runs", "match_s", "plan_s", "peak_rss_mib", "placements", "evaluated",
                       "pruned", "infeasible", "matching_cost", "placement", "speedup", "status"}),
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
    result_.table.note("speedup = baseline match_s / pruned match_s (medians); peak RSS of the run's child process");
    return std::move(result_);
  }

 private:
  // Skip the baseline when a fit over this family's smaller sizes predicts more than this.
  double baselineSkipSeconds() const { return config_.quick ? 5 : 240; }
  double limitSeconds() const { return config_.quick ? 30 : 300; }

  void runCase(const std::string& name, const std::vector<BenchPair>& pairs) {
    const std::string family = pairs.front().family;
    const std::string bars = pairs.size() == 1 ? std::to_string(pairs.front().bars()) + "->" +
                                                     std::to_string(pairs.front().target.bars.size())
                                               : "";
    const double n = static_cast<double>(pairs.front().bars());
    const Budget budget{config_.repetitions, limitSeconds(), config_.quick ? 5.0 : 60.0};
    const auto matchTime = [](const ChildRun& run) { return run.values[0]; };

    const Repeated pruned =
        repeatInChildren([&] { return runPairs(pairs, MatcherKind::pruned, true).encode(); }, budget, matchTime);
    const std::optional<Figures> prunedFigures = addRow(name, bars, "pruned", pruned, std::nullopt);
    if (prunedFigures && family != "builtin") {
      prunedPoints_[family].emplace_back(n, pruned.seconds.median);
      memoryPoints_[family].emplace_back(n, static_cast<double>(std::max(1L, pruned.peakRssKiB - baselineKiB_)));
    }

    const auto& points = baselinePoints_[family];
    if (points.size() >= 2) {
      const double predicted = fitPower(points).at(n);
      if (predicted > baselineSkipSeconds()) {
        const Cell speedup = prunedFigures ? Cell::of(timesText("~", predicted / pruned.seconds.median)) : Cell::of("");
        result_.table.add({Cell::of(name), Cell::of(bars), Cell::of("baseline"), Cell::integer(0), Cell::of("skipped"),
                           Cell::of(""), Cell::of(""), Cell::of(""), Cell::of(""), Cell::of(""), Cell::of(""), Cell::of(""),
                           Cell::of(""), speedup, Cell::of("skipped, extrapolated " + secondsText(predicted))});
        result_.table.note(name + ": baseline skipped, a power fit over its smaller sizes predicts " + secondsText(predicted) +
                           " for match() (skip above " + secondsText(baselineSkipSeconds()) + ")");
        return;
      }
    }
    const Repeated baseline = repeatInChildren(
        [&] { return runPairs(pairs, MatcherKind::baseline, family == "builtin").encode(); }, budget, matchTime);
    std::optional<double> speedup;
    if (prunedFigures && baseline.ok()) speedup = baseline.seconds.median / pruned.seconds.median;
    const std::optional<Figures> baselineFigures = addRow(name, bars, "baseline", baseline, speedup);
    if (baselineFigures && family != "builtin") baselinePoints_[family].emplace_back(n, baseline.seconds.median);
    if (baseline.end == ChildEnd::timedOut && prunedFigures) {
      result_.table.note(name + ": baseline exceeded " + secondsText(limitSeconds()) + ", so the speedup is " +
                         timesText("above ", limitSeconds() / pruned.seconds.median));
    }
    if (prunedFigures && baselineFigures) compare(name, pairs, *prunedFigures, *baselineFigures);
  }

  std::optional<Figures> addRow(const std::string& name, const std::string& bars, const std::string& matcher,
                                const Repeated& r, std::optional<double> speedup) {
    const double peakMiB = static_cast<double>(r.peakRssKiB) / 1024;
    if (!r.ok()) {
      if (r.end == ChildEnd::failed) result_.failures.push_back("planner " + name + " " + matcher + ": " + r.why());
      result_.table.add({Cell::of(name), Cell::of(bars), Cell::of(matcher), Cell::integer(r.runs), Cell::of(r.why()),
                         Cell::of(""), Cell::number(peakMiB, 1), Cell::of(""), Cell::of(""), Cell::of(""), Cell::of(""),
                         Cell::of(""), Cell::of(""), Cell::of(""), Cell::of(r.why())});
      return std::nullopt;
    }
    const Figures f = Figures::decode(r.values);
    const bool withPlan = matcher == "pruned" || name.rfind("builtin", 0) == 0;
    std::string status = "ok";
    if (withPlan && f.planned != f.answers.size()) {
      status = std::to_string(f.answers.size() - f.planned) + " plan(s) infeasible";
    }
    result_.table.add({Cell::of(name), Cell::of(bars), Cell::of(matcher), Cell::integer(r.runs),
                       Cell::spread(r.seconds, 4), withPlan ? Cell::number(f.planSeconds, 4) : Cell::of("-"),
                       Cell::number(peakMiB, 1), Cell::integer(static_cast<long long>(f.stats.placements)),
                       Cell::integer(static_cast<long long>(f.stats.evaluated)),
                       Cell::integer(static_cast<long long>(f.stats.pruned)),
                       Cell::integer(static_cast<long long>(f.stats.infeasible)), Cell::integer(totalCost(f.answers)),
                       Cell::of(placementText(f.answers)), speedup ? Cell::number(*speedup, 1) : Cell::of(""),
                       Cell::of(status)});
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
