// Structure references in sweeps: a built-in name, a generator ("box:WxDxH", "tower:H",
// "random:cubes=N,seed=S") or a structure file path; and the generated pair family "random:...,count=C".
//   checkStructureRef("box:3x3x2", "sweep.json: pairs[2]");   // DataError on a bad generator
//   planning::Structure s = loadStructureRef("random:cubes=40,seed=7");
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planning/structure.hpp"

namespace trussmorph::experiments {

// Throws DataError naming `origin` when `ref` starts like a generator ("box:", "tower:",
// "random:") but is malformed. Built-in names and paths are not looked at (files are read per run).
void checkStructureRef(const std::string& ref, const std::string& origin);

// The structure `ref` names. Throws MissingInputError / DataError for files, as loadStructure.
planning::Structure loadStructureRef(const std::string& ref);

// The most pairs one random family expands to (docs/formats.md).
inline constexpr std::uint64_t kMaxRandomPairs = 1'000'000;

// "random:cubes=N,count=C,seed=S" (1 <= C <= kMaxRandomPairs): C pairs of random polycubes of N cubes, pair i being
// (seed S+2i, seed S+2i+1), as generator references. nullopt when `item` is not such a family;
// DataError naming `origin` when it is malformed.
std::optional<std::vector<std::pair<std::string, std::string>>> expandRandomFamily(const std::string& item,
                                                                                   const std::string& origin);

}  // namespace trussmorph::experiments
