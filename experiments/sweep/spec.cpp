#include "experiments/sweep/spec.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "agents/hinge_timing.hpp"
#include "agents/start_positions.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/text_io.hpp"
#include "mechanics/parameters.hpp"
#include "planning/builtin.hpp"
#include "planning/structure_ref.hpp"

namespace trussmorph::experiments {

namespace {

using nlohmann::json;

constexpr std::string_view kSpecFormat = "trussmorph.sweep";
constexpr int kVersion = 1;

const std::set<std::string> kKeys = {"format",     "version",   "pairs",   "timings", "policies",   "robots",
                                     "replicates", "base_seed", "matcher", "check",   "max_events", "structural"};

[[noreturn]] void fail(const std::string& where, const std::string& why) { throw DataError(where + ": " + why); }

const std::string& stringAt(const json& value, const std::string& where) {
  if (!value.is_string()) fail(where, "expected a string, got " + core::excerpt(value));
  return value.get_ref<const std::string&>();
}

std::uint64_t unsignedAt(const json& value, const std::string& where) {
  const bool negative = value.is_number_integer() && !value.is_number_unsigned() && value.get<std::int64_t>() < 0;
  if (!value.is_number_integer() || negative) fail(where, "expected a non-negative integer, got " + core::excerpt(value));
  return value.get<std::uint64_t>();
}

const json& arrayAt(const json& value, const std::string& where) {
  if (!value.is_array() || value.empty()) fail(where, "expected a non-empty array, got " + core::excerpt(value));
  return value;
}

// A file path as one spelling: absolute, symbolic links and "." / ".." resolved against the file
// system as far as it exists (relative paths against `baseDir`, or the working directory).
std::string canonicalPath(const std::string& text, const std::string& where, const std::filesystem::path& baseDir) {
  core::requirePathWithoutNul(text, where);
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(baseDir / std::filesystem::path(text), error);
  std::filesystem::path canonical = error ? std::filesystem::path() : std::filesystem::weakly_canonical(absolute, error);
  if (error) fail(where, "cannot resolve the path '" + core::excerpt(text) + "': " + error.message());
  return canonical.string();
}

// A structure reference, checked, with a file path made canonical.
std::string structureRef(const std::string& ref, const std::string& where, const std::filesystem::path& baseDir) {
  if (ref.empty()) fail(where, "empty structure reference");
  if (planning::parseStructureRef(ref, where).kind != planning::StructureRef::Kind::file) return ref;
  return canonicalPath(ref, where, baseDir);
}

void addPairs(std::vector<SweepPair>& pairs, const json& item, const std::string& where,
              const std::filesystem::path& baseDir) {
  if (item.is_object()) {
    for (const auto& [key, value] : item.items()) {
      if (key != "source" && key != "target") fail(where, "unknown key '" + core::excerpt(key) + "' (expected source, target)");
    }
    if (!item.contains("source") || !item.contains("target")) fail(where, "expected both source and target");
    pairs.push_back({structureRef(stringAt(item["source"], where + ".source"), where + ".source", baseDir),
                     structureRef(stringAt(item["target"], where + ".target"), where + ".target", baseDir)});
    return;
  }
  const std::string& text = stringAt(item, where);
  if (text == "all-builtin") {
    const std::vector<std::string> names = planning::builtinNames();
    for (std::size_t i = 0; i < names.size(); ++i) {
      for (std::size_t j = i + 1; j < names.size(); ++j) pairs.push_back({names[i], names[j]});
    }
    return;
  }
  if (const auto family = planning::parseRandomFamily(text, where)) {
    for (const auto& [source, target] : *family) pairs.push_back({source.text, target.text});
    return;
  }
  const std::size_t arrow = text.find("->");
  if (arrow == std::string::npos) {
    fail(where, "expected \"SOURCE->TARGET\", all-builtin, random:cubes=N,count=C,seed=S or an object, got '" +
                    core::excerpt(text) + "'");
  }
  pairs.push_back({structureRef(text.substr(0, arrow), where, baseDir), structureRef(text.substr(arrow + 2), where, baseDir)});
}

std::string numberText(const json& value, const std::string& where) {
  if (value.is_string()) return value.get<std::string>();
  if (!value.is_number()) fail(where, "expected a number, got " + core::excerpt(value));
  return value.dump();
}

// A "set" object, KEY: number (or its text), each value checked by `check(key, text)`.
template <typename Check>
std::vector<std::pair<std::string, std::string>> settingsAt(const json& value, const std::string& at, const char* what,
                                                            Check check) {
  if (!value.is_object()) fail(at, std::string("expected an object of ") + what + " parameters, got " + core::excerpt(value));
  std::vector<std::pair<std::string, std::string>> set;
  for (const auto& [name, number] : value.items()) {
    set.emplace_back(name, numberText(number, at + "." + name));
    check(name, set.back().second);
  }
  return set;
}

TimingVariant timingVariant(const json& item, const std::string& where, const std::filesystem::path& baseDir) {
  if (!item.is_object()) fail(where, "expected an object {\"name\", \"file\", \"set\"}, got " + core::excerpt(item));
  TimingVariant variant;
  for (const auto& [key, value] : item.items()) {
    const std::string at = where + "." + key;
    if (key == "name") {
      variant.name = stringAt(value, at);
    } else if (key == "file") {
      variant.file = canonicalPath(stringAt(value, at), at, baseDir);
    } else if (key == "set") {
      agents::HingeTiming probe;
      variant.set = settingsAt(value, at, "timing", [&](const std::string& name, const std::string& text) {
        agents::setTimingValue(probe, name, text, at);
      });
    } else {
      fail(where, "unknown key '" + core::excerpt(key) + "' (expected name, file, set)");
    }
  }
  if (variant.name.empty()) fail(where, "a timing variant needs a non-empty name");
  return variant;
}

StructuralSpec structuralSpec(const json& item, const std::string& where, const std::filesystem::path& baseDir) {
  if (!item.is_object()) fail(where, "expected an object {\"model\", \"file\", \"set\"}, got " + core::excerpt(item));
  StructuralSpec spec;
  for (const auto& [key, value] : item.items()) {
    const std::string at = where + "." + key;
    if (key == "model") {
      const auto model = mechanics::modelFromString(stringAt(value, at));
      if (!model) fail(at, "expected frame or pin, got " + core::excerpt(value));
      spec.model = *model;
    } else if (key == "file") {
      spec.file = canonicalPath(stringAt(value, at), at, baseDir);
    } else if (key == "set") {
      mechanics::MechanicsParams probe;
      spec.set = settingsAt(value, at, "mechanics", [&](const std::string& name, const std::string& text) {
        mechanics::setMechanicsValue(probe, name, text, at);
      });
      std::sort(spec.set.begin(), spec.set.end());
    } else {
      fail(where, "unknown key '" + core::excerpt(key) + "' (expected model, file, set)");
    }
  }
  return spec;
}

template <typename T>
std::vector<T> parseList(const json& value, const std::string& where, auto&& one) {
  std::vector<T> out;
  const json& array = arrayAt(value, where);
  for (std::size_t i = 0; i < array.size(); ++i) out.push_back(one(array[i], where + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace

SweepSpec parseSweepSpec(const json& doc, const std::string& origin, const std::filesystem::path& baseDir) {
  if (!doc.is_object()) fail(origin, "expected a JSON object with at least \"pairs\"");
  for (const auto& [key, value] : doc.items()) {
    if (!kKeys.count(key)) {
      std::string known;
      for (const std::string& k : kKeys) known += (known.empty() ? "" : ", ") + k;
      fail(origin, "unknown key '" + core::excerpt(key) + "' (known: " + known + ")");
    }
  }
  SweepSpec spec;
  if (doc.contains("format") && doc["format"] != kSpecFormat) fail(origin + ": format", "expected \"trussmorph.sweep\"");
  if (doc.contains("version") && doc["version"] != kVersion) fail(origin + ": version", "expected 1");
  if (!doc.contains("pairs")) fail(origin, "missing \"pairs\"");
  const json& pairs = arrayAt(doc["pairs"], origin + ": pairs");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const std::string where = origin + ": pairs[" + std::to_string(i) + "]";
    addPairs(spec.pairs, pairs[i], where, baseDir);
    if (spec.pairs.size() > kMaxSweepRuns) fail(where, "more than " + std::to_string(kMaxSweepRuns) + " pairs");
  }
  if (spec.pairs.empty()) fail(origin + ": pairs", "expands to no pairs");
  if (doc.contains("timings")) {
    spec.timings = parseList<TimingVariant>(doc["timings"], origin + ": timings", [&](const json& v, const std::string& w) {
      return timingVariant(v, w, baseDir);
    });
    std::set<std::string> names;
    for (const TimingVariant& t : spec.timings) {
      if (!names.insert(t.name).second) fail(origin + ": timings", "duplicate name '" + core::excerpt(t.name) + "'");
    }
  }
  for (TimingVariant& t : spec.timings) std::sort(t.set.begin(), t.set.end());
  if (doc.contains("policies")) {
    spec.policies = parseList<const agents::DispatchPolicyEntry*>(doc["policies"], origin + ": policies", [](const json& v, const std::string& w) {
      const agents::DispatchPolicyEntry* policy = agents::findDispatchPolicy(stringAt(v, w));
      if (!policy) fail(w, "unknown policy " + core::excerpt(v) + " (expected " + core::alternatives(agents::dispatchPolicies()) + ")");
      return policy;
    });
  }
  if (doc.contains("robots")) {
    spec.robots = parseList<int>(doc["robots"], origin + ": robots", [](const json& v, const std::string& w) {
      const std::uint64_t k = unsignedAt(v, w);
      if (k < 1 || k > agents::kMaxRobots) {
        fail(w, "robot count must be between 1 and " + std::to_string(agents::kMaxRobots) + ", got " + core::excerpt(v));
      }
      return static_cast<int>(k);
    });
  }
  if (doc.contains("replicates")) {
    const std::uint64_t n = unsignedAt(doc["replicates"], origin + ": replicates");
    if (n < 1 || n > 1000000) fail(origin + ": replicates", "must be between 1 and 1000000");
    spec.replicates = static_cast<int>(n);
  }
  if (doc.contains("base_seed")) spec.baseSeed = unsignedAt(doc["base_seed"], origin + ": base_seed");
  if (doc.contains("matcher")) {
    spec.matcher = planning::findMatcher(stringAt(doc["matcher"], origin + ": matcher"));
    if (!spec.matcher) {
      fail(origin + ": matcher", "expected " + core::alternatives(planning::matchers()) + ", got " + core::excerpt(doc["matcher"]));
    }
  }
  if (doc.contains("check")) {
    if (!doc["check"].is_boolean()) fail(origin + ": check", "expected true or false, got " + core::excerpt(doc["check"]));
    spec.check = doc["check"].get<bool>();
  }
  if (doc.contains("max_events")) spec.maxEvents = unsignedAt(doc["max_events"], origin + ": max_events");
  if (doc.contains("structural")) spec.structural = structuralSpec(doc["structural"], origin + ": structural", baseDir);
  const double runs = static_cast<double>(spec.pairs.size()) * static_cast<double>(spec.timings.size()) *
                      static_cast<double>(spec.policies.size()) * static_cast<double>(spec.robots.size()) *
                      spec.replicates;
  if (runs > static_cast<double>(kMaxSweepRuns)) {
    fail(origin, "the sweep has " + std::to_string(static_cast<unsigned long long>(runs)) + " runs, more than the " +
                     std::to_string(kMaxSweepRuns) + " a sweep may have");
  }
  return spec;
}

json toJson(const SweepSpec& spec) {
  json pairs = json::array();
  for (const SweepPair& p : spec.pairs) pairs.push_back({{"source", p.source}, {"target", p.target}});
  json timings = json::array();
  for (const TimingVariant& t : spec.timings) {
    json set = json::object();
    for (const auto& [key, value] : t.set) set[key] = value;
    json variant = {{"name", t.name}, {"set", set}};
    if (!t.file.empty()) variant["file"] = t.file;
    timings.push_back(variant);
  }
  json policies = json::array();
  for (const agents::DispatchPolicyEntry* p : spec.policies) policies.push_back(std::string(p->name));
  json doc = {{"format", kSpecFormat},         {"version", kVersion},
              {"pairs", pairs},            {"timings", timings},
              {"policies", policies},      {"robots", spec.robots},
              {"replicates", spec.replicates}, {"base_seed", spec.baseSeed},
              {"matcher", std::string(spec.matcher->name)}, {"check", spec.check},
              {"max_events", spec.maxEvents}};
  if (spec.structural) {
    json set = json::object();
    for (const auto& [key, value] : spec.structural->set) set[key] = value;
    json structural = {{"model", std::string(mechanics::toString(spec.structural->model))}, {"set", set}};
    if (!spec.structural->file.empty()) structural["file"] = spec.structural->file;
    doc["structural"] = structural;
  }
  return doc;
}

std::string specId(const SweepSpec& spec) {
  std::uint64_t hash = 14695981039346656037ULL;
  for (unsigned char c : toJson(spec).dump()) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

}  // namespace trussmorph::experiments
