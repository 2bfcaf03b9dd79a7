// The hinge robot (paper, section II): its primitive actions and its pose on the truss, and how
// a step, a translate or a swing towards an element changes the pose.
//   Pose p{bar, node};  StepMotion m = stepMotion(p, next);  // degrees to rotate and to swing
//   p = afterStep(p, next);   double s = translateSeconds(p, timing);  p = afterTranslate(p);
#pragma once

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "agents/hinge_timing.hpp"
#include "planning/lattice.hpp"

namespace trussmorph::agents {

// One trace row each (see docs/simulator.md for what each concerns).
enum class Action { start, rotate, step, grip, release, translate, detach, attach, store, retrieve, wait };
std::string_view toString(Action action);
std::optional<Action> actionFromString(std::string_view name);

// A robot on the structure: one half grips `bar`, the hinge sits at `node` (an end of the bar).
// `hingeDeg` is the angle between the halves. `free` is the side the free half folds to, the unit
// direction perpendicular to the bar in the plane of the halves (the hinge axis crossed with the
// bar): the hinge axis does not move while the robot is straight, so `free` is kept then and
// the next bend pays the rotation from it. It is zero only until the first bend after the robot
// is put on the structure or climbs on from the depot: it takes the orientation that bend needs.
struct Pose {
  planning::Bar bar;
  planning::Node node;
  double hingeDeg = 180.0;
  Eigen::Vector3d free = Eigen::Vector3d::Zero();
};

// What it takes to bring the free half onto `next` (a bar at pose.node): rotate about the
// gripped bar into the plane of both bars, then swing the hinge to their angle.
struct StepMotion {
  double rotateDeg = 0;
  double swingDeg = 0;
  double hingeDeg = 180;  // the angle between the bars, the hinge angle after the swing
};
StepMotion stepMotion(const Pose& pose, const planning::Bar& next);
bool hingeReaches(const planning::Bar& held, const planning::Bar& next, const planning::Node& node);

// The free half turned into the plane of pose.bar and `next` (after the rotate).
Pose afterRotate(const Pose& pose, const planning::Bar& next);
// The free half aimed at `next` (after rotate + swing), still gripping pose.bar.
Pose afterSwing(const Pose& pose, const planning::Bar& next);
// Gripped `next` and released pose.bar: the robot now holds `next` at the same node.
Pose afterStep(const Pose& pose, const planning::Bar& next);
// A translate to the other end of the gripped bar. Rolling, the gripping half leads and the hinge
// trails, so the robot would arrive facing the way it went, its hinge short of the far node;
// half way it straightens, grips the bar with the trailing half, releases the leading one and
// rolls on with the hinge first (docs/timing.md). It arrives straight, hinge at the far end.
double translateSeconds(const Pose& pose, const HingeTiming& timing);
Pose afterTranslate(const Pose& pose);

planning::Node otherEnd(const planning::Bar& bar, const planning::Node& end);

}  // namespace trussmorph::agents
