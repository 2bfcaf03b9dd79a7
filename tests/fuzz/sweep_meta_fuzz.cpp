// Sweep meta files (runs.meta.json, read by merge and resume): parse; accepted meta written as
// JSON reads back equal.
#include "core/text_io.hpp"
#include "experiments/sweep/meta.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const experiments::SweepMeta meta = experiments::metaFromJson(core::parseJsonText(text, "in.json"), "in.json");
    const experiments::SweepMeta back =
        experiments::metaFromJson(core::parseJsonText(experiments::toJson(meta).dump(1), "back.json"), "back.json");
    fuzz::requireProperty(back == meta, "sweep meta written and read again differs");
  });
}
