// The hinge robot (paper, section II): its primitive actions and its pose on the truss, and how
// a step, a translate or a swing towards an element changes the pose.
//   Pose p{bar, node};  StepMotion m = stepMotion(p, next);  // degrees to rotate and to swing
//   p = afterStep(p, next);   p = afterTranslate(p);
#pragma once

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "planning/lattice.hpp"

namespace trussmorph::agents {

// One trace row each (see docs/simulator.md for what each concerns).
enum class Action { start, rotate, step, grip, release, translate, detach, attach, store, retrieve, wait };
std::string_view toString(Action action);
std::optional<Action> actionFromString(std::string_view name);

// A robot on the structure: one half grips `bar`, the hinge sits at `node` (an end of the bar).
// `free` is the direction of the free half perpendicular to the bar (zero when the robot is
// straight), `hingeDeg` the angle between the halves.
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
// Rolled along the gripped bar to its other end.
Pose afterTranslate(const Pose& pose);

planning::Node otherEnd(const planning::Bar& bar, const planning::Node& end);

}  // namespace trussmorph::agents
