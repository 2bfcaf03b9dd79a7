#include <catch2/catch.hpp>

#include "agents/hinge_timing.hpp"
#include "agents/robot.hpp"
#include "core/errors.hpp"
#include "sim_fixtures.hpp"

using namespace trussmorph;
using namespace trussmorph::agents;
using agents::testing::bar;
using planning::Bar;
using planning::Node;

TEST_CASE("the defaults are valid and durations follow the geometry", "[timing]") {
  const HingeTiming t;
  CHECK_NOTHROW(validate(t, "defaults"));
  CHECK(t.rollSeconds(bar({0, 0, 0}, {1, 0, 0})) == Approx(0.30 / 0.05));
  CHECK(t.rollSeconds(bar({0, 0, 0}, {1, 1, 0})) == Approx(std::sqrt(2.0) * 0.30 / 0.05));
  CHECK(t.translateSeconds(bar({0, 0, 0}, {1, 1, 0})) == Approx(std::sqrt(2.0) * 0.30 / 0.05 + 2.0 + 1.5));
  CHECK(t.rotateSeconds(90) == Approx(2.0));
  CHECK(t.swingSeconds(45) == Approx(1.5));
}

TEST_CASE("angles between lattice bars at a node", "[timing][geometry]") {
  const Node o{0, 0, 0};
  CHECK(angleAtNodeDeg(bar(o, {1, 0, 0}), bar(o, {0, 1, 0}), o) == Approx(90));
  CHECK(angleAtNodeDeg(bar(o, {1, 0, 0}), bar(o, {1, 1, 0}), o) == Approx(45));
  CHECK(angleAtNodeDeg(bar({-1, 0, 0}, o), bar(o, {1, 1, 0}), o) == Approx(135));
  CHECK(angleAtNodeDeg(bar({-1, 0, 0}, o), bar(o, {1, 0, 0}), o) == Approx(180));
  CHECK(angleAtNodeDeg(bar(o, {1, 1, 0}), bar(o, {1, 0, 1}), o) == Approx(60));
  CHECK(hingeReaches(bar(o, {1, 1, 0}), bar(o, {1, 0, 1}), o));
}

TEST_CASE("a step rotates into the plane of the next bar and swings the hinge", "[timing][robot]") {
  const Node o{0, 0, 0};
  Pose p{bar(o, {1, 0, 0}), o};
  const StepMotion first = stepMotion(p, bar(o, {0, 1, 0}));
  CHECK(first.rotateDeg == Approx(0));  // a straight robot needs no rotation
  CHECK(first.swingDeg == Approx(90));
  p = afterStep(p, bar(o, {0, 1, 0}));  // now on the y side, free half along x
  const StepMotion second = stepMotion(p, bar(o, {0, 0, 1}));
  CHECK(second.rotateDeg == Approx(90));  // from the xy plane into the yz plane
  CHECK(second.swingDeg == Approx(0));
  CHECK(afterTranslate(p).node == Node{0, 1, 0});
}

TEST_CASE("a straight robot keeps its hinge axis, so the next bend pays the rotation from it", "[timing][robot]") {
  const Node o{0, 0, 0};
  Pose p{bar(o, {1, 0, 0}), o};
  p = afterStep(p, bar(o, {0, 1, 0}));  // bent in the xy plane: the free half folds towards +x
  CHECK(p.free.isApprox(Eigen::Vector3d(1, 0, 0)));
  const StepMotion straight = stepMotion(p, bar({0, -1, 0}, o));
  CHECK(straight.rotateDeg == Approx(0));  // in line: no plane to turn into
  CHECK(straight.swingDeg == Approx(90));
  p = afterStep(p, bar({0, -1, 0}, o));  // straight now, on the -y side
  CHECK(p.hingeDeg == Approx(180));
  CHECK(p.free.isApprox(Eigen::Vector3d(1, 0, 0)));  // the axis (z) has not moved
  const StepMotion bend = stepMotion(p, bar(o, {0, 0, 1}));
  CHECK(bend.rotateDeg == Approx(90));  // from the xy plane into the yz plane
  CHECK(bend.swingDeg == Approx(90));
  CHECK(stepMotion(p, bar(o, {-1, 0, 0})).rotateDeg == Approx(180));  // folding to -x: half a turn
}

TEST_CASE("a translate straightens the hinge, hands over to the trailing half and keeps the axis", "[timing][robot]") {
  const HingeTiming t;
  const Node o{0, 0, 0};
  Pose p = afterStep(Pose{bar(o, {1, 0, 0}), o}, bar(o, {0, 1, 0}));  // hinge at 90 degrees
  CHECK(translateSeconds(p, t) == Approx(90 / 30.0 + 0.30 / 0.05 + 2.0 + 1.5));
  p = afterTranslate(p);
  CHECK(p.node == Node{0, 1, 0});
  CHECK(p.hingeDeg == Approx(180));
  CHECK(p.free.isApprox(Eigen::Vector3d(1, 0, 0)));
  CHECK(translateSeconds(p, t) == Approx(t.translateSeconds(p.bar)));  // straight: nothing to unfold
  const Node top{0, 1, 0};
  CHECK(stepMotion(p, bar(top, {0, 1, 1})).rotateDeg == Approx(90));  // the far end's bend turns from +x
  CHECK(stepMotion(p, bar(top, {1, 1, 0})).rotateDeg == Approx(0));
}

TEST_CASE("timing files: INI syntax, overrides and printing round trip", "[timing][ini]") {
  const HingeTiming t = timingFromIni("# comment\ngrip_s = 3\ncapacity = 2\n", "t.ini");
  CHECK(t.grip_s == 3);
  CHECK(t.capacity == 2);
  CHECK(t.release_s == HingeTiming{}.release_s);
  HingeTiming u = t;
  setTimingValue(u, "translate_speed_m_s", "0.1", "--set");
  CHECK(u.translate_speed_m_s == 0.1);
  const HingeTiming back = timingFromIni(timingToIni(u), "printed");
  CHECK(timingToIni(back) == timingToIni(u));
  CHECK(back.translate_speed_m_s == 0.1);
}

TEST_CASE("every timing key reads back by name the value that was set under it", "[timing]") {
  const HingeTiming defaults;
  CHECK(defaults.value("side_length_m") == defaults.side_length_m);
  CHECK(defaults.value("translate_speed_m_s") == defaults.translate_speed_m_s);
  CHECK(defaults.value("capacity") == 1);
  double next = 3;
  for (const TimingKey& key : timingKeys()) {
    INFO(key.name);
    HingeTiming t;
    setTimingValue(t, std::string(key.name), std::to_string(static_cast<int>(next)), "--set");
    CHECK(t.value(key.name) == next);
    for (const TimingKey& other : timingKeys()) {
      if (other.name != key.name) CHECK(t.value(other.name) == defaults.value(other.name));
    }
    next += 1;
  }
  CHECK_THROWS_WITH(defaults.value("grip"), Catch::Contains("unknown timing key 'grip'"));
}

TEST_CASE("bad timing values are data errors naming the key", "[timing][errors]") {
  HingeTiming t;
  CHECK_THROWS_WITH(timingFromIni("grip_speed = 4\n", "t.ini"), Catch::Contains("t.ini: unknown timing key 'grip_speed'"));
  CHECK_THROWS_WITH(timingFromIni("capacity = 0\n", "t.ini"), Catch::Contains("capacity") && Catch::Contains("at least 1"));
  CHECK_THROWS_WITH(timingFromIni("capacity = 1.5\n", "t.ini"), Catch::Contains("whole number"));
  CHECK_THROWS_WITH(timingFromIni("node_capacity = 0\n", "t.ini"), Catch::Contains("node_capacity") && Catch::Contains("whole number of robots"));
  CHECK(timingFromIni("node_capacity = 3\n", "t.ini").node_capacity == 3);
  CHECK_THROWS_WITH(timingFromIni("hinge_rate_deg_s = -30\n", "t.ini"), Catch::Contains("must be greater than 0"));
  CHECK_THROWS_WITH(timingFromIni("side_length_m = 0\n", "t.ini"), Catch::Contains("must be greater than 0"));
  CHECK_THROWS_WITH(timingFromIni("grip_s = -1\n", "t.ini"), Catch::Contains("cannot be negative"));
  CHECK_THROWS_WITH(timingFromIni("grip_s = fast\n", "t.ini"), Catch::Contains("not a number"));
  CHECK_THROWS_WITH(timingFromIni("grip_s = nan\n", "t.ini"), Catch::Contains("not a finite number"));
  CHECK_THROWS_AS(timingFromIni("[section\n", "t.ini"), DataError);
  CHECK_THROWS_AS(setTimingValue(t, "nope", "1", "--set"), DataError);
  t.rotate_rate_deg_s = 0;
  CHECK_THROWS_WITH(validate(t, "timing"), Catch::Contains("rotate_rate_deg_s"));
}
