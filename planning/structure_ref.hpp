// Structure references: the one grammar every command and sweep spec uses to name a structure.
//   G1..G6 | box:WxDxH | tower:H | random:cubes=N,seed=S | a path to a structure file (JSON)
//   StructureRef r = parseStructureRef("box:3x3x2", "source");   // DataError when malformed
//   Structure s = loadStructure(r);                               // or loadStructure("G6")
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planning/structure.hpp"

namespace trussmorph::planning {

struct StructureRef {
  enum class Kind { builtin, box, tower, random, file };
  Kind kind = Kind::file;
  std::string text;  // as written; for a file, its path
  int width = 0;     // box
  int depth = 0;     // box
  int height = 0;    // box, tower
  int cubes = 0;     // random
  std::uint64_t seed = 0;  // random
};

// The grammar in one line, for help texts and messages.
const std::string& structureRefGrammar();

// Text starting with "box:", "tower:" or "random:" is a generator and must be well formed (sizes
// >= 1, at most a million cubes); a built-in name is a built-in; anything else is a file path
// (not opened here; write ./box:1 for a file of that name). Throws DataError
// "<origin>: '<text>': <reason>".
StructureRef parseStructureRef(const std::string& text, const std::string& origin);

// The canonical reference text of a random polycube: "random:cubes=N,seed=S".
std::string randomStructureRef(int cubes, std::uint64_t seed);

// The most pairs one random family expands to (docs/formats.md).
inline constexpr std::uint64_t kMaxRandomPairs = 1'000'000;

// "random:cubes=N,count=C,seed=S" (sweeps; 1 <= C <= kMaxRandomPairs): C pairs of random polycubes, pair i being (seed S+2i,
// seed S+2i+1). nullopt when `text` is not such a family; DataError naming `origin` when it is
// malformed.
std::optional<std::vector<std::pair<StructureRef, StructureRef>>> parseRandomFamily(const std::string& text,
                                                                                     const std::string& origin);

// The structure the reference names: built, generated, or read (MissingInputError / DataError).
Structure loadStructure(const StructureRef& ref);

}  // namespace trussmorph::planning
