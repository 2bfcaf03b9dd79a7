// Structure references as given on the command line: the input as one reference (plan SRC TGT,
// simulate, generate) and as a pair (--pair SRC->TGT, all-builtin, random families). A reference
// keeps its text (a random polycube's is canonical: "cubes=0401" reads as "cubes=401"), a pair
// the spec accepts round-trips through the canonical spec, and a built-in or small generator
// reference the grammar accepts also loads, the same structure every time.
#include <algorithm>
#include <cstddef>

#include <nlohmann/json.hpp>

#include "experiments/sweep/spec.hpp"
#include "fuzz_support.hpp"
#include "planning/structure_ref.hpp"

namespace {

// A built-in or a generator whose sizes are single digits (bigger ones take long to build).
bool tiny(const trussmorph::planning::StructureRef& ref) {
  using Kind = trussmorph::planning::StructureRef::Kind;
  if (ref.kind == Kind::builtin) return true;
  if (ref.kind == Kind::file) return false;
  const std::string sizes = ref.text.substr(0, ref.text.find("seed="));
  std::size_t run = 0;
  for (char c : sizes) {
    run = c >= '0' && c <= '9' ? run + 1 : 0;
    if (run > 1) return false;
  }
  return true;
}

// Loads a built-in or tiny generator reference twice; the same structure both times.
void loadsTheSame(const trussmorph::planning::StructureRef& ref) {
  using namespace trussmorph;
  if (!tiny(ref)) return;
  fuzz::requireProperty(planning::loadStructure(ref) == planning::loadStructure(ref), "a generator gave two structures");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  if (size > 200) return 0;
  fuzz::fuzzOne(data, size, [](const std::string& text) {
    const planning::StructureRef ref = planning::parseStructureRef(text, "structure reference");
    if (ref.kind == planning::StructureRef::Kind::random) {
      const planning::StructureRef again = planning::parseStructureRef(ref.text, "canonical");
      fuzz::requireProperty(ref.text == planning::randomStructureRef(ref.cubes, ref.seed) && again.text == ref.text &&
                                again.cubes == ref.cubes && again.seed == ref.seed,
                            "a random reference's canonical text names another polycube");
    } else {
      fuzz::requireProperty(ref.text == text, "a structure reference does not keep its text");
    }
    loadsTheSame(ref);
  });
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const nlohmann::json doc = {{"pairs", {text}}};
    const experiments::SweepSpec spec = experiments::parseSweepSpec(doc, "command line", "/fuzz");
    const experiments::SweepSpec back = experiments::parseSweepSpec(experiments::toJson(spec), "back", "/elsewhere");
    fuzz::requireProperty(back == spec, "pairs written and read again differ");
    // The first few pairs only: a random family expands to up to 10^6 of them, and loading each
    // twice would take the harness past the time limit where the sweep itself only lists them.
    const std::size_t loaded = std::min<std::size_t>(spec.pairs.size(), 4);
    for (std::size_t i = 0; i < loaded; ++i) {
      for (const std::string& side : {spec.pairs[i].source, spec.pairs[i].target}) {
        loadsTheSame(planning::parseStructureRef(side, "ref"));
      }
    }
  });
}
