// Structure references and pairs as given on the command line (--pair SRC->TGT, generator
// references, random families): a pair the spec accepts round-trips through the canonical spec,
// and a small generator reference the check accepts also loads, the same structure every time.
#include <nlohmann/json.hpp>

#include "experiments/sweep_spec.hpp"
#include "experiments/sweep_structures.hpp"
#include "fuzz_support.hpp"

namespace {

// A built-in name or a generator whose sizes are single digits (bigger ones take long to build).
bool tinyGenerator(const std::string& ref) {
  if (ref.size() == 2) return true;
  if (!ref.starts_with("tower:") && !ref.starts_with("box:") && !ref.starts_with("random:")) return false;
  const std::string sizes = ref.substr(0, ref.find("seed="));
  std::size_t run = 0;
  for (char c : sizes) {
    run = c >= '0' && c <= '9' ? run + 1 : 0;
    if (run > 1) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  if (size > 200) return 0;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const nlohmann::json doc = {{"pairs", {text}}};
    const experiments::SweepSpec spec = experiments::parseSweepSpec(doc, "command line", "/fuzz");
    const experiments::SweepSpec back = experiments::parseSweepSpec(experiments::toJson(spec), "back", "/elsewhere");
    fuzz::requireProperty(back == spec, "pairs written and read again differ");
    for (const experiments::SweepPair& pair : spec.pairs) {
      for (const std::string& ref : {pair.source, pair.target}) {
        experiments::checkStructureRef(ref, "ref");
        if (!tinyGenerator(ref)) continue;
        try {
          const planning::Structure s = experiments::loadStructureRef(ref);
          fuzz::requireProperty(s == experiments::loadStructureRef(ref), "a generator gave two structures");
        } catch (const UsageError&) {
          // over the generator's size limit: the check does not know the generators' limits
        }
      }
    }
  });
}
