#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/errors.hpp"
#include "planning/builtin.hpp"
#include "planning/generate.hpp"
#include "planning/structure_io.hpp"
#include "planning/structure_ref.hpp"

using namespace trussmorph;
using namespace trussmorph::planning;
using Kind = StructureRef::Kind;

namespace {

const std::string kData = std::string(TRUSSMORPH_TEST_DATA) + "/";

}  // namespace

TEST_CASE("a built-in name, a generator and a path each parse to their own kind with their numbers") {
  CHECK(parseStructureRef("G6", "t").kind == Kind::builtin);
  const StructureRef box = parseStructureRef("box:3x3x2", "t");
  CHECK(box.kind == Kind::box);
  CHECK((box.width == 3 && box.depth == 3 && box.height == 2));
  const StructureRef tower = parseStructureRef("tower:5", "t");
  CHECK((tower.kind == Kind::tower && tower.height == 5));
  const StructureRef random = parseStructureRef("random:seed=7,cubes=40", "t");
  CHECK((random.kind == Kind::random && random.cubes == 40 && random.seed == 7));
  CHECK(random.text == "random:cubes=40,seed=7");
  for (const std::string path : {"a.json", "dir/G6", "G7", "./box:1", "boxes.json"}) {
    INFO(path);
    const StructureRef file = parseStructureRef(path, "t");
    CHECK(file.kind == Kind::file);
    CHECK(file.text == path);
  }
}

TEST_CASE("loading a reference gives the same bars as the generator or built-in it names") {
  CHECK(loadStructure("box:3x3x2").bars == generateBox(3, 3, 2).bars);
  CHECK(loadStructure("tower:4").bars == generateTower(4).bars);
  CHECK(loadStructure("random:cubes=30,seed=9").bars == generateRandomPolycube(30, 9).bars);
  CHECK(loadStructure("G3").bars == builtinStructure("G3")->bars);
  CHECK(loadStructure(kData + "one-bar.json").bars.size() == 1);
}

TEST_CASE("a malformed generator reference is a DataError naming the origin, the text and the reason") {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"box:3x3", "expected box:WxDxH"},
      {"box:3x3x2x1", "expected box:WxDxH"},
      {"box:3xx2", "expected a non-negative integer, got ''"},
      {"box:ax2x2", "got 'a'"},
      {"box:0x2x2", "a side must be between 1 and 1000000"},
      {"box:-1x2x2", "got '-1'"},
      {"box:1000x1000x2", "more than the limit of 1000000 cubes"},
      {"box:99999999999999999999x1x1", "out of range"},
      {"tower:", "got ''"},
      {"tower:0", "the height must be between 1 and 1000000"},
      {"tower:2x", "got '2x'"},
      {"random:cubes=40", "missing seed="},
      {"random:seed=1", "missing cubes="},
      {"random:cubes=0,seed=1", "cubes must be between 1 and 1000000"},
      {"random:cubes=4,seed=1,colour=2", "unknown key 'colour'"},
      {"random:cubes=4,cubes=5,seed=1", "expected distinct key=value items"},
      {"random:cubes=4,seed=-3", "got '-3'"},
      {"random:cubes=4,count=2,seed=1", "unknown key 'count'"},
      {"", "empty structure reference"},
  };
  for (const auto& [text, reason] : bad) {
    INFO(text);
    CHECK_THROWS_AS(parseStructureRef(text, "s.json: pairs[0]"), DataError);
    CHECK_THROWS_WITH(parseStructureRef(text, "s.json: pairs[0]"),
                      Catch::StartsWith("s.json: pairs[0]: '" + text + "'") && Catch::Contains(reason));
  }
}

TEST_CASE("a missing structure file is MissingInputError and a malformed one DataError, both naming the path") {
  CHECK_THROWS_AS(loadStructure(kData + "no-such.json"), MissingInputError);
  CHECK_THROWS_WITH(loadStructure(kData + "no-such.json"), Catch::Contains("no-such.json"));
  CHECK_THROWS_AS(loadStructure(kData + "bad/malformed.json"), DataError);
  CHECK_THROWS_WITH(loadStructure(kData + "bad/malformed.json"), Catch::Contains("malformed.json"));
}

TEST_CASE("a random family gives count pairs of consecutive seeds, and only names a family with count=") {
  const auto family = parseRandomFamily("random:cubes=40,count=3,seed=7", "t");
  REQUIRE(family);
  REQUIRE(family->size() == 3);
  CHECK((*family)[0].first.text == "random:cubes=40,seed=7");
  CHECK((*family)[0].second.text == "random:cubes=40,seed=8");
  CHECK((*family)[2].first.text == "random:cubes=40,seed=11");
  CHECK((*family)[2].second.seed == 12);
  CHECK_FALSE(parseRandomFamily("random:cubes=40,seed=7", "t"));
  CHECK_FALSE(parseRandomFamily("G1", "t"));
  CHECK_THROWS_WITH(parseRandomFamily("random:cubes=40,count=x,seed=7", "t"), Catch::StartsWith("t: 'random:cubes=40,count=x,seed=7'"));
}
