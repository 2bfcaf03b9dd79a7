// Start files against a 3x3x1 box: the first byte picks the robot count (1 to 8), the rest is the
// file. Accepted starts are distinct ground bars of the source and read back equal when written.
#include "agents/start_positions.hpp"
#include "fuzz_support.hpp"
#include "planning/generate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace trussmorph;
  if (size == 0) return 0;
  static const planning::Structure source = planning::generateBox(3, 3, 1);
  const int robots = 1 + data[0] % 8;
  return fuzz::fuzzOne(data + 1, size - 1, [robots](const std::string& text) {
    const agents::StartPositions starts = agents::readStartPositions(text, "in.txt", source, robots);
    fuzz::requireProperty(starts.size() == static_cast<std::size_t>(robots), "a start file names another robot count");
    agents::validateStartPositions(starts, source, "in.txt");
    const agents::StartPositions back =
        agents::readStartPositions(agents::startPositionsText(starts), "back.txt", source, robots);
    fuzz::requireProperty(back == starts, "start positions written and read again differ");
  });
}
