// Plan files: parse (the checker is not the reader and is not run); an accepted plan written as
// JSON reads back equal, and its check verdict does not change.
#include "core/text_io.hpp"
#include "fuzz_support.hpp"
#include "planning/check_plan.hpp"
#include "planning/plan_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const planning::Plan plan = planning::planFromJson(core::parseJsonText(text, "in.json"), "in.json");
    const std::string written = planning::toJson(plan).dump(1);
    const planning::Plan back = planning::planFromJson(core::parseJsonText(written, "back.json"), "back.json");
    fuzz::requireProperty(back == plan, "a plan written and read again differs");
    if (plan.source.bars.size() + plan.moves.size() <= 256) {
      fuzz::requireProperty(planning::checkPlan(plan).violation == planning::checkPlan(back).violation,
                            "a plan written and read again checks differently");
    }
  });
}
