#include <catch2/catch.hpp>

#include <set>

#include "agents/start_positions.hpp"
#include "core/errors.hpp"
#include "planning/builtin.hpp"

using namespace trussmorph;
using namespace trussmorph::agents;

TEST_CASE("default starts: ground bars at distinct nodes spread out, the rest in the depot", "[starts]") {
  const planning::Structure g2 = *planning::builtinStructure("G2");
  std::set<planning::Node> startNodes;  // where a robot on a ground bar may have its hinge
  for (const auto& b : g2.bars) {
    if (planning::touchesGround(b)) startNodes.insert(startNode(b));
  }
  const StartPositions s = defaultStartPositions(g2, 16, 0);
  REQUIRE(s.size() == 16);
  std::set<planning::Node> used;
  std::size_t depot = 0;
  for (const auto& b : s) {
    if (!b) {
      ++depot;
      continue;
    }
    CHECK(planning::touchesGround(*b));
    CHECK(used.insert(startNode(*b)).second);
  }
  CHECK(used == startNodes);
  CHECK(depot == 16 - startNodes.size());
  CHECK(defaultStartPositions(g2, 4, 3) == defaultStartPositions(g2, 4, 3));
  CHECK(defaultStartPositions(g2, 1, 0) != defaultStartPositions(g2, 1, 1));
  CHECK_THROWS_AS(defaultStartPositions(g2, 0, 0), UsageError);
}

TEST_CASE("start files", "[starts][errors]") {
  const planning::Structure g2 = *planning::builtinStructure("G2");
  const StartPositions s = readStartPositions("# two robots\ndepot\n(0,0,0)-(1,0,0)  # on the ground\n", "s.txt", g2, 2);
  REQUIRE(s.size() == 2);
  CHECK_FALSE(s[0]);
  CHECK(*s[1] == *planning::makeBar({0, 0, 0}, {1, 0, 0}));
  CHECK_THROWS_WITH(readStartPositions("depot\n", "s.txt", g2, 2), Catch::Contains("names 1 start(s) for 2 robot(s)"));
  CHECK_THROWS_WITH(readStartPositions("(5,5,0)-(6,5,0)\n", "s.txt", g2, 1), Catch::Contains("is not in the source structure"));
  CHECK_THROWS_WITH(readStartPositions("(0,0,1)-(1,0,1)\n", "s.txt", g2, 1), Catch::Contains("does not touch the ground"));
  CHECK_THROWS_WITH(readStartPositions("(0,0,0)-(1,0,0)\n(1,0,0)-(0,0,0)\n", "s.txt", g2, 2),
                    Catch::Contains("robot 1: bar (0,0,0)-(1,0,0) is already taken by robot 0"));
  CHECK_THROWS_WITH(readStartPositions("(0,0,0)-(1,0,0)\n(0,0,0)-(0,1,0)\n", "s.txt", g2, 2),
                    Catch::Contains("robot 1: bar (0,0,0)-(0,1,0): its hinge would be at (0,0,0) with robot 0's"));
  CHECK_THROWS_WITH(readStartPositions("here\n", "s.txt", g2, 1), Catch::Contains("s.txt:1: expected 'depot' or a bar"));
  CHECK_THROWS_WITH(readStartPositions("(0,0,0)-(2,0,0)\n", "s.txt", g2, 1), Catch::Contains("expected 'depot' or a bar"));
  CHECK_THROWS_AS(readStartPositions("", "s.txt", g2, 0), UsageError);
}
