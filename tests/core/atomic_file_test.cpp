#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "tests/experiments/run_cli.hpp"

using namespace trussmorph;
using trussmorph::testing::readWholeFile;
using trussmorph::testing::ScratchDir;

namespace {

std::vector<std::string> entries(const ScratchDir& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("An atomic write replaces the whole file and leaves nothing else behind") {
  ScratchDir dir;
  const std::string path = dir.file("out.txt");
  core::writeFileAtomically(path, "a long first version\n");
  core::writeFileAtomically(path, "short\n");
  CHECK(readWholeFile(path) == "short\n");
  CHECK(entries(dir) == std::vector<std::string>{"out.txt"});
}

TEST_CASE("A failed atomic write throws OutputError naming the path and leaves no temporary file") {
  ScratchDir dir;
  const std::string intoMissingDir = dir.file("no-such-dir/out.json");
  CHECK_THROWS_AS(core::writeFileAtomically(intoMissingDir, "x"), OutputError);
  CHECK_THROWS_WITH(core::writeFileAtomically(intoMissingDir, "x"), Catch::Contains(intoMissingDir));

  std::filesystem::create_directories(dir.file("a-directory"));
  CHECK_THROWS_AS(core::writeFileAtomically(dir.file("a-directory"), "x"), OutputError);
  CHECK(entries(dir) == std::vector<std::string>{"a-directory"});
  CHECK(std::filesystem::is_empty(dir.file("a-directory")));
}
