#include <catch2/catch.hpp>

#include "agents/reservations.hpp"

using namespace trussmorph::agents;

TEST_CASE("the earliest start clears every other robot's hold", "[reservations]") {
  Reservations table(3);
  table.add(0, 1, 10, 20);  // robot 1 holds bar 0 from 10 to 20
  // holding bar 0 from 0 to 5 after the start: fits before (t0 <= 5 - margin) ... but t0 >= now
  CHECK(*table.earliestStart({{0, 0, 5}}, 0, 0) == Approx(0));
  CHECK(*table.earliestStart({{0, 0, 5}}, 0, 6) == Approx(20));
  CHECK(*table.earliestStart({{2, 0, 5}, {0, 1, 3}}, 0, 8) == Approx(20 - 1));
  CHECK(*table.earliestStart({{0, 0, 5}}, 1, 6) == Approx(6));  // its own holds do not count
  CHECK(*table.earliestStart({{0, 0, kForever}}, 0, 0) == Approx(20));
  table.add(1, 2, 0, kForever);
  CHECK_FALSE(table.earliestStart({{1, 3, 4}}, 0, 0));
  CHECK(table.holderForever(1, std::nullopt) == 2u);
  CHECK_FALSE(table.holderForever(1, 2));
  table.close(1, 2, 7);
  CHECK(*table.earliestStart({{1, 0, 1}}, 0, 0) == Approx(7));
  CHECK(table.heldBy(1, 2, 5));
  CHECK_FALSE(table.heldBy(1, 2, 8));
  table.prune(0, 30);
  CHECK(*table.earliestStart({{0, 0, 5}}, 0, 6) == Approx(6));
}
