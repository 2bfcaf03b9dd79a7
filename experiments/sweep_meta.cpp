#include "experiments/sweep_meta.hpp"

#include <unistd.h>

#include <ctime>
#include <set>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/text_io.hpp"
#include "experiments/version.hpp"
#include "planning/structure_io.hpp"

namespace trussmorph::experiments {

namespace {

constexpr std::string_view kFormat = "trussmorph.sweep-meta";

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
  meta.version = versionString();
  meta.hosts = {hostName()};
  meta.started = utcNow();
  return meta;
}

void writeMeta(const SweepMeta& meta, const std::string& path) {
  const nlohmann::json doc = {{"format", kFormat},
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
  core::writeFileAtomically(path, doc.dump(1) + "\n");
}

SweepMeta readMeta(const std::string& path) {
  const nlohmann::json doc = core::parseJsonText(core::readTextFile(path), path);
  SweepMeta meta;
  try {
    if (doc.at("format") != kFormat) throw DataError(path + ": format: expected \"trussmorph.sweep-meta\"");
    meta.spec = doc.at("spec");
    meta.specId = doc.at("spec_id").get<std::string>();
    meta.shard = {doc.at("shard").at("index").get<std::size_t>(), doc.at("shard").at("count").get<std::size_t>()};
    meta.runsTotal = doc.at("runs_total").get<std::size_t>();
    meta.runsInShard = doc.at("runs_in_shard").get<std::size_t>();
    meta.version = doc.at("trussmorph_version").get<std::string>();
    meta.hosts = doc.at("hosts").get<std::vector<std::string>>();
    meta.started = doc.at("started").get<std::string>();
    meta.resumed = doc.at("resumed").get<std::vector<std::string>>();
    if (!doc.at("finished").is_null()) meta.finished = doc.at("finished").get<std::string>();
    meta.statusCounts = doc.at("status_counts").get<std::map<std::string, std::size_t>>();
  } catch (const nlohmann::json::exception& e) {
    throw DataError(path + ": not a sweep meta file: " + e.what());
  }
  if (meta.shard.count < 1 || meta.shard.index >= meta.shard.count) throw DataError(path + ": shard: index out of range");
  return meta;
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
