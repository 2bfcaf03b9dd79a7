// Timing INI: parse over the defaults; accepted values are in range, and the printed INI reads
// back to the same values.
#include "agents/hinge_timing.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const agents::HingeTiming timing = agents::timingFromIni(text, "in.ini");
    agents::validate(timing, "in.ini");
    const agents::HingeTiming back = agents::timingFromIni(agents::timingToIni(timing), "back.ini");
    fuzz::requireProperty(back == timing, "timing printed and read again differs");
  });
}
