// Structure files: parse, validate; an accepted structure written as its file text reads back equal.
#include "core/text_io.hpp"
#include "fuzz_support.hpp"
#include "planning/structure_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const planning::Structure s = planning::structureFromJson(core::parseJsonText(text, "in.json"), "in.json");
    const std::string written = planning::structureText(s);
    const planning::Structure back = planning::structureFromJson(core::parseJsonText(written, "back.json"), "back.json");
    fuzz::requireProperty(back == s, "a structure written and read again differs");
  });
}
