// A sweep spec: structure pairs × timing variants × policies × robot counts × replicates, read
// from a sweep file (JSON) and validated as a whole; its canonical JSON and the spec id derived from it.
//   SweepSpec spec = parseSweepSpec(core::parseJsonText(text, path), path, "dir/of/sweep/file");
//   std::string id = specId(spec);   nlohmann::json expanded = toJson(spec);   // for runs.meta.json
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/dispatch_policies.hpp"
#include "mechanics/model.hpp"
#include "planning/matchers.hpp"

namespace trussmorph::experiments {

// Structure references as in planning/structure_ref.hpp; relative file paths already resolved against
// the sweep file's directory.
struct SweepPair {
  std::string source;
  std::string target;
  std::string name() const { return source + "->" + target; }
  bool operator==(const SweepPair&) const = default;
};

// The default timing, or a timing file, then KEY=VALUE overrides in key order.
struct TimingVariant {
  std::string name;
  std::string file;                                        // empty: the built-in defaults
  std::vector<std::pair<std::string, std::string>> set;    // sorted by key
  bool operator==(const TimingVariant&) const = default;
};

// The structural check of every completed run (docs/mechanics.md): the model and the mechanics
// parameters, a file (INI, as `check --mechanics`) then KEY=VALUE overrides in key order.
struct StructuralSpec {
  mechanics::Model model = mechanics::Model::frame;
  std::string file;                                        // empty: the built-in defaults
  std::vector<std::pair<std::string, std::string>> set;    // sorted by key
  bool operator==(const StructuralSpec&) const = default;
};

struct SweepSpec {
  std::vector<SweepPair> pairs;
  std::vector<TimingVariant> timings{{"default", "", {}}};
  std::vector<const agents::DispatchPolicyEntry*> policies{&agents::defaultDispatchPolicy()};
  std::vector<int> robots{1};
  int replicates = 1;
  std::uint64_t baseSeed = 1;
  const planning::MatcherEntry* matcher = &planning::defaultMatcher();
  bool check = true;             // the simulator's self-check (SimOptions::check)
  std::uint64_t maxEvents = 0;   // SimOptions::maxEvents
  std::optional<StructuralSpec> structural;  // none: no structural check, its columns stay empty
  bool operator==(const SweepSpec&) const = default;
};

// The most runs a sweep may have (docs/formats.md): pairs x timings x policies x robots x replicates.
inline constexpr std::uint64_t kMaxSweepRuns = 10'000'000;

// The keys (all but "pairs" optional): pairs, timings, policies, robots, replicates, base_seed,
// matcher, check, max_events, structural, and format/version as written by toJson. Throws DataError naming
// `origin`, the item and the reason for an unknown key, a wrong type, a bad value or more than
// kMaxSweepRuns runs. Relative file paths are resolved against `baseDir` (empty: the working
// directory) and made canonical, so a spec's identity does not depend on how a path is spelled.
// The largest sweep file read (thousands of pairs fit in a few hundred KB).
inline constexpr std::uint64_t kMaxSweepFileBytes = std::uint64_t{16} << 20;  // 16 MiB
SweepSpec parseSweepSpec(const nlohmann::json& doc, const std::string& origin, const std::filesystem::path& baseDir);

// Canonical form: every list expanded (families into pairs), every default written out (but
// "structural" only when given, so specs without it keep their ids); parsing it again gives the
// same spec.
nlohmann::json toJson(const SweepSpec& spec);

// 16 hex digits: FNV-1a (64 bit) of toJson(spec).dump(). Same spec, same id.
std::string specId(const SweepSpec& spec);

}  // namespace trussmorph::experiments
