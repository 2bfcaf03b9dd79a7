#include "agents/robot.hpp"

#include <array>
#include <cmath>

#include "agents/hinge_timing.hpp"

namespace trussmorph::agents {

namespace {

constexpr std::array<std::string_view, 11> kNames{"start",     "rotate", "step",   "grip",  "release", "translate",
                                                  "detach",    "attach", "store",  "retrieve", "wait"};

// The part of `direction` perpendicular to `axis` (both unit), normalised; `kept` when they are
// parallel (a straight robot: the fold side stays where the hinge axis is).
Eigen::Vector3d perpendicular(const Eigen::Vector3d& direction, const Eigen::Vector3d& axis, const Eigen::Vector3d& kept) {
  const Eigen::Vector3d p = direction - direction.dot(axis) * axis;
  return p.norm() < 1e-9 ? kept : p.normalized();
}

}  // namespace

std::string_view toString(Action action) { return kNames[static_cast<std::size_t>(action)]; }

std::optional<Action> actionFromString(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Action>(i);
  }
  return std::nullopt;
}

planning::Node otherEnd(const planning::Bar& bar, const planning::Node& end) { return bar.a == end ? bar.b : bar.a; }

StepMotion stepMotion(const Pose& pose, const planning::Bar& next) {
  StepMotion m;
  m.hingeDeg = angleAtNodeDeg(pose.bar, next, pose.node);
  // A straight step needs no rotation: the free half swings to 180 degrees in any plane.
  const Eigen::Vector3d wanted = perpendicular(rayFrom(next, pose.node), rayFrom(pose.bar, pose.node), Eigen::Vector3d::Zero());
  m.rotateDeg = angleDeg(pose.free, wanted);
  m.swingDeg = std::abs(m.hingeDeg - pose.hingeDeg);
  return m;
}

bool hingeReaches(const planning::Bar& held, const planning::Bar& next, const planning::Node& node) {
  const double angle = angleAtNodeDeg(held, next, node);
  return angle >= kMinHingeDeg - 1e-9 && angle <= kMaxHingeDeg + 1e-9;
}

Pose afterRotate(const Pose& pose, const planning::Bar& next) {
  Pose p = pose;
  p.free = perpendicular(rayFrom(next, pose.node), rayFrom(pose.bar, pose.node), pose.free);
  return p;
}

Pose afterSwing(const Pose& pose, const planning::Bar& next) {
  Pose p = pose;
  p.hingeDeg = angleAtNodeDeg(pose.bar, next, pose.node);
  p.free = perpendicular(rayFrom(next, pose.node), rayFrom(pose.bar, pose.node), pose.free);
  return p;
}

Pose afterStep(const Pose& pose, const planning::Bar& next) {
  Pose p;
  p.bar = next;
  p.node = pose.node;
  p.hingeDeg = angleAtNodeDeg(pose.bar, next, pose.node);
  // In line, the fold side seen from `next` is the one seen from the old bar (the axis is kept).
  p.free = perpendicular(rayFrom(pose.bar, pose.node), rayFrom(next, pose.node), pose.free);
  return p;
}

double translateSeconds(const Pose& pose, const HingeTiming& timing) {
  return timing.swingSeconds(kMaxHingeDeg - pose.hingeDeg) + timing.translateSeconds(pose.bar);
}

Pose afterTranslate(const Pose& pose) {
  Pose p = pose;
  p.node = otherEnd(pose.bar, pose.node);
  p.hingeDeg = kMaxHingeDeg;
  return p;
}

}  // namespace trussmorph::agents
