#include "experiments/sweep/meta.hpp"

#include <unistd.h>

#include <ctime>
#include <set>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "core/excerpt.hpp"
#include "core/version.hpp"
#include "planning/json_lattice.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::experiments {

namespace {

constexpr std::string_view kMetaFormat = "trussmorph.sweep-meta";

}  // namespace

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

SweepMeta newMeta(const SweepSpec& spec, const Shard& shard, std::size_t runsTotal, std::size_t runsInShard) {
  SweepMeta meta;
  meta.spec = toJson(spec);
  meta.specId = specId(spec);
  meta.shard = shard;
  meta.runsTotal = runsTotal;
  meta.runsInShard = runsInShard;
  meta.version = core::versionString();
  meta.hosts = {hostName()};
  meta.started = utcNow();
  return meta;
}

nlohmann::json toJson(const SweepMeta& meta) {
  return {{"format", kMetaFormat},
          {"version", 1},
          {"spec", meta.spec},
          {"spec_id", meta.specId},
          {"shard", {{"index", meta.shard.index}, {"count", meta.shard.count}}},
          {"runs_total", meta.runsTotal},
          {"runs_in_shard", meta.runsInShard},
          {"trussmorph_version", meta.version},
          {"hosts", meta.hosts},
          {"started", meta.started},
          {"resumed", meta.resumed},
          {"finished", meta.finished.empty() ? nlohmann::json() : nlohmann::json(meta.finished)},
          {"status_counts", meta.statusCounts}};
}

void writeMeta(const SweepMeta& meta, const std::string& path) {
  core::writeFileAtomically(path, toJson(meta).dump(1) + "\n");
}

SweepMeta metaFromJson(const nlohmann::json& doc, const std::string& origin) {
  const auto count = [&](const nlohmann::json& value, std::uint64_t most, const std::string& key) {
    return static_cast<std::size_t>(planning::integerFromJson(value, 0, static_cast<long long>(most), origin + ": " + key));
  };
  SweepMeta meta;
  try {
    if (!doc.is_object()) throw DataError(origin + ": not a sweep meta file: expected an object, got " + core::excerpt(doc));
    if (doc.at("format") != kMetaFormat) throw DataError(origin + ": format: expected \"trussmorph.sweep-meta\"");
    meta.spec = doc.at("spec");
    meta.specId = doc.at("spec_id").get<std::string>();
    const nlohmann::json& shard = doc.at("shard");
    meta.shard.count = count(shard.at("count"), kMaxSweepRuns, "shard.count");
    meta.shard.index = count(shard.at("index"), kMaxSweepRuns, "shard.index");
    meta.runsTotal = count(doc.at("runs_total"), kMaxSweepRuns, "runs_total");
    meta.runsInShard = count(doc.at("runs_in_shard"), meta.runsTotal, "runs_in_shard");
    meta.version = doc.at("trussmorph_version").get<std::string>();
    meta.hosts = doc.at("hosts").get<std::vector<std::string>>();
    meta.started = doc.at("started").get<std::string>();
    meta.resumed = doc.at("resumed").get<std::vector<std::string>>();
    if (!doc.at("finished").is_null()) meta.finished = doc.at("finished").get<std::string>();
    if (!doc.at("status_counts").is_object()) throw DataError(origin + ": status_counts: expected an object");
    for (const auto& [status, value] : doc.at("status_counts").items()) {
      meta.statusCounts[status] = count(value, kMaxSweepRuns, "status_counts." + core::excerpt(status));
    }
  } catch (const nlohmann::json::exception& e) {
    throw DataError(origin + ": not a sweep meta file: " + core::excerpt(e.what(), 4 * core::kExcerptLength));
  }
  if (meta.shard.count < 1 || meta.shard.index >= meta.shard.count) throw DataError(origin + ": shard: index out of range");
  return meta;
}

SweepMeta readMeta(const std::string& path) {
  return metaFromJson(core::parseJsonText(core::readTextFile(path, kMaxMetaFileBytes), path), path);
}

std::string changedSpecKeys(const nlohmann::json& before, const nlohmann::json& after) {
  std::set<std::string> keys;
  for (const auto& [key, value] : before.items()) keys.insert(key);
  for (const auto& [key, value] : after.items()) keys.insert(key);
  std::string changed;
  for (const std::string& key : keys) {
    if (before.value(key, nlohmann::json()) != after.value(key, nlohmann::json())) {
      changed += (changed.empty() ? "" : ", ") + key;
    }
  }
  return changed;
}

}  // namespace trussmorph::experiments
