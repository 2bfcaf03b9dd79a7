// Sweep specs: parse; an accepted spec's canonical JSON parses to the same spec (and id).
#include "core/text_io.hpp"
#include "experiments/sweep/spec.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const experiments::SweepSpec spec =
        experiments::parseSweepSpec(core::parseJsonText(text, "in.json"), "in.json", "/fuzz/specs");
    const experiments::SweepSpec back = experiments::parseSweepSpec(
        core::parseJsonText(experiments::toJson(spec).dump(), "back.json"), "back.json", "/elsewhere");
    fuzz::requireProperty(back == spec, "a sweep spec written and read again differs");
    fuzz::requireProperty(experiments::specId(back) == experiments::specId(spec), "the spec id changed");
  });
}
