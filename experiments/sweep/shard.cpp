#include "experiments/sweep/shard.hpp"

#include <filesystem>

#include "core/errors.hpp"
#include "core/parse_integer.hpp"

namespace trussmorph::experiments {

namespace {

std::size_t count(const std::string& text, const std::string& what) { return core::parseInteger<std::size_t>(text, what); }

Shard checked(std::size_t index, std::size_t total, const std::string& what) {
  if (total < 1 || index >= total) {
    throw UsageError(what + ": shard index " + std::to_string(index) + " is not in 0.." +
                     (total < 1 ? "(no shards)" : std::to_string(total - 1)));
  }
  return {index, total};
}

}  // namespace

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw UsageError("--shard: expected I/N, e.g. 0/4, got '" + text + "'");
  return checked(count(text.substr(0, slash), "--shard"), count(text.substr(slash + 1), "--shard"), "--shard");
}

std::optional<Shard> shardFromSlurm(const std::function<const char*(const char*)>& getenv) {
  const char* id = getenv("SLURM_ARRAY_TASK_ID");
  const char* total = getenv("SLURM_ARRAY_TASK_COUNT");
  if (id == nullptr || total == nullptr) return std::nullopt;
  const char* min = getenv("SLURM_ARRAY_TASK_MIN");
  const std::size_t first = min == nullptr ? 0 : count(min, "SLURM_ARRAY_TASK_MIN");
  const std::size_t index = count(id, "SLURM_ARRAY_TASK_ID");
  if (index < first) throw UsageError("SLURM_ARRAY_TASK_ID " + std::string(id) + " is below SLURM_ARRAY_TASK_MIN " + min);
  return checked(index - first, count(total, "SLURM_ARRAY_TASK_COUNT"), "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT");
}

std::string partPath(const std::string& csvPath, const Shard& shard) {
  if (shard.whole()) return csvPath;
  const std::filesystem::path path(csvPath);
  std::filesystem::path part = path;
  part.replace_filename(path.stem().string() + ".shard-" + std::to_string(shard.index) + "-of-" +
                        std::to_string(shard.count) + path.extension().string());
  return part.string();
}

}  // namespace trussmorph::experiments
