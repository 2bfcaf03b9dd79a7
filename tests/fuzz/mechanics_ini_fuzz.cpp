// Mechanics INI: parse over the defaults; accepted values pass validate(), and the printed INI
// (derived values included) reads back to the same values.
#include "fuzz_support.hpp"
#include "mechanics/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const mechanics::MechanicsParams params = mechanics::mechanicsFromIni(text, "in.ini");
    mechanics::validate(params, "in.ini");
    const mechanics::MechanicsParams back = mechanics::mechanicsFromIni(mechanics::mechanicsToIni(params), "back.ini");
    fuzz::requireProperty(back == params, "mechanics printed and read again differs");
  });
}
