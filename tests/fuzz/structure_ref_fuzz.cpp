// Structure references as given on the command line: the input as one reference (plan SRC TGT,
// simulate, generate) and as a pair (--pair SRC->TGT, all-builtin, random families). A reference
// keeps its text (a random polycube's is canonical: "cubes=0401" reads as "cubes=401"), a pair
// the spec accepts round-trips through the canonical spec, and a built-in or small generator
// reference the grammar accepts also loads, the same structure every time.
#include <algorithm>
#include <cstddef>
#include <string>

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

// A random family of more than 1,000 pairs. The sweep expands one of up to 10^6 pairs in linear
// time (2.4 s for `sweep --list` at 10^6 in Release), but under the sanitizers the round trip
// below takes over 10 s from about 90,000 pairs, so the target leaves those to the CLI tests.
bool largeFamily(const std::string& text) {
  const std::size_t at = text.find("count=");
  if (!text.starts_with("random:") || at == std::string::npos) return false;
  std::size_t digits = at + 6;
  while (digits < text.size() && text[digits] == '0') ++digits;
  std::size_t end = digits;
  while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
  return end - digits > 4 || (end > digits && std::stoul(text.substr(digits, end - digits)) > 1000);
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
    if (largeFamily(text)) return;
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
