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

TEST_CASE("a carried hold keeps its slot through the wait, and rules out starts it cannot be kept to", "[reservations]") {
  Reservations table(3);
  table.add(0, 1, 10, 20);  // robot 1 holds bar 0 from 10 to 20
  table.add(2, 1, 0, 6);    // and bar 2 from 0 to 6
  // robot 0 has held bar 1 since 0 and keeps it 3 s past its start: nobody else wants bar 1
  CHECK(*table.earliestStart({}, 0, 5, {{1, 0, 3}}) == Approx(5));
  // it has held bar 0 since 0: it must be done with it before robot 1 comes at 10
  CHECK(*table.earliestStart({}, 0, 5, {{0, 0, 3}}) == Approx(5));
  CHECK_FALSE(table.earliestStart({}, 0, 8, {{0, 0, 3}}));
  // bar 2 is free from 6 on, and bar 0 can be kept until 10: a start at 6 keeps it until 9
  CHECK(*table.earliestStart({{2, 0, 1}}, 0, 0, {{0, 0, 3}}) == Approx(6));
  CHECK_FALSE(table.earliestStart({{2, 0, 1}}, 0, 0, {{0, 0, 5}}));
  // a hold kept for good conflicts with every later interval of another robot, not earlier ones
  CHECK_FALSE(table.earliestStart({}, 0, 0, {{0, 5, kForever}}));
  CHECK(*table.earliestStart({}, 0, 30, {{0, 25, kForever}}) == Approx(30));
  CHECK(*table.earliestStart({}, 1, 8, {{0, 0, 3}}) == Approx(8));  // its own holds do not count
}
