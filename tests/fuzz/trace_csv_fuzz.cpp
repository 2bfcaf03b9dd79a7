// Trace CSV: parse; an accepted trace written as CSV reads back equal.
#include "agents/trace.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const agents::Trace trace = agents::readTraceCsv(text, "in.csv");
    const agents::Trace back = agents::readTraceCsv(agents::traceCsv(trace), "back.csv");
    fuzz::requireProperty(back == trace, "a trace written and read again differs");
  });
}
