// Trace CSV: parse; an accepted trace written as CSV reads back equal, and the trace checker
// (check-trace) gives it a verdict against a fixed plan, box:2x1x1 -> tower:2 (the pair of the
// seed traces box-2x1x1-tower-2.csv), the same verdict for the trace read back.
#include "agents/check_trace.hpp"
#include "agents/trace.hpp"
#include "fuzz_support.hpp"
#include "planning/planner.hpp"
#include "planning/structure_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  static const planning::Plan plan =
      planning::plan(planning::loadStructure("box:2x1x1"), planning::loadStructure("tower:2")).plan;
  return fuzz::fuzzOne(data, size, [](const std::string& text) {
    const agents::Trace trace = agents::readTraceCsv(text, "in.csv");
    const agents::Trace back = agents::readTraceCsv(agents::traceCsv(trace), "back.csv");
    fuzz::requireProperty(back == trace, "a trace written and read again differs");
    const agents::TraceCheck check = agents::checkTrace(trace, plan, agents::HingeTiming{});
    fuzz::requireProperty(check.ok == check.violation.empty(), "a trace verdict and its violation disagree");
    fuzz::requireProperty(agents::checkTrace(back, plan, agents::HingeTiming{}).violation == check.violation,
                          "a trace written and read again checks differently");
  });
}
