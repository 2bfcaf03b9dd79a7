#include "agents/itinerary.hpp"

#include <algorithm>

namespace trussmorph::agents {

using planning::Bar;
using planning::Node;

void ItineraryBuilder::push(std::vector<Op>& ops, Action action, std::optional<std::size_t> bar, const Node& node,
                            std::optional<std::size_t> element, double seconds, std::optional<Pose> after) const {
  ops.push_back(Op{action, bar, node, element, seconds, std::move(after)});
}

// rotate (when needed) and swing the free half towards `next`; the pose is updated.
void ItineraryBuilder::aim(std::vector<Op>& ops, Pose& pose, std::size_t next, std::optional<std::size_t> element) const {
  const Bar& bar = index_.bar(next);
  const StepMotion m = stepMotion(pose, bar);
  if (m.rotateDeg > 1e-9) {
    pose = afterRotate(pose, bar);
    push(ops, Action::rotate, index_.id(pose.bar), pose.node, element, timing_.rotateSeconds(m.rotateDeg), pose);
  }
  pose = afterSwing(pose, bar);
  push(ops, Action::step, next, pose.node, element, timing_.swingSeconds(m.swingDeg), pose);
}

void ItineraryBuilder::stepOnto(std::vector<Op>& ops, Pose& pose, std::size_t next,
                                std::optional<std::size_t> element) const {
  const std::size_t held = index_.id(pose.bar);
  const Pose before = pose;
  aim(ops, pose, next, element);
  push(ops, Action::grip, next, pose.node, element, timing_.grip_s, pose);
  pose = afterStep(before, index_.bar(next));
  push(ops, Action::release, held, pose.node, element, timing_.release_s, pose);
}

void ItineraryBuilder::translate(std::vector<Op>& ops, Pose& pose, std::optional<std::size_t> element) const {
  const std::size_t bar = index_.id(pose.bar);
  const Node from = pose.node;
  const double seconds = translateSeconds(pose, timing_);
  pose = afterTranslate(pose);
  push(ops, Action::translate, bar, from, element, seconds, pose);
}

std::vector<Op> ItineraryBuilder::routeOps(const Route& route, bool entering, Pose& pose) const {
  std::vector<Op> ops;
  if (entering) {
    const Bar& bar = index_.bar(route.front().bar);
    pose = Pose{bar, route.front().end == 0 ? bar.a : bar.b};
    push(ops, Action::grip, route.front().bar, pose.node, std::nullopt, timing_.grip_s, pose);
  }
  for (std::size_t k = 1; k < route.size(); ++k) {
    if (route[k].bar == route[k - 1].bar) {
      translate(ops, pose, std::nullopt);
    } else {
      stepOnto(ops, pose, route[k].bar, std::nullopt);
    }
  }
  return ops;
}

void ItineraryBuilder::taskOps(std::vector<Op>& ops, const Task& t, Pose& pose) const {
  const std::optional<std::size_t> element = t.element;
  if (t.fromBar) {
    aim(ops, pose, *t.fromBar, std::nullopt);
    push(ops, Action::grip, *t.fromBar, pose.node, std::nullopt, timing_.grip_s, pose);
    push(ops, Action::detach, *t.fromBar, pose.node, element, timing_.detach_s, pose);
  } else {
    push(ops, Action::retrieve, std::nullopt, pose.node, element, timing_.retrieve_s, pose);
  }
  for (std::size_t i = 0; i < t.pathBars.size(); ++i) {
    translate(ops, pose, element);
    if (i + 1 < t.pathBars.size()) stepOnto(ops, pose, t.pathBars[i + 1], element);
  }
  if (t.toBar) {
    aim(ops, pose, *t.toBar, element);
    push(ops, Action::attach, *t.toBar, pose.node, element, timing_.attach_s, pose);
  } else {
    push(ops, Action::store, std::nullopt, pose.node, element, timing_.store_s, pose);
  }
}

void ItineraryBuilder::leaveOps(std::vector<Op>& ops, const Pose& pose) const {
  push(ops, Action::release, index_.id(pose.bar), pose.node, std::nullopt, timing_.release_s, std::nullopt);
}

std::vector<std::size_t> ItineraryBuilder::taskSlots(const Task& t) const {
  std::vector<std::size_t> slots;
  if (t.fromBar) slots.push_back(*t.fromBar);
  slots.insert(slots.end(), t.pathBars.begin(), t.pathBars.end());
  for (const Node& n : t.path) slots.push_back(nodeSlot(n));
  return slots;
}

double ItineraryBuilder::seconds(std::span<const Op> ops) {
  double total = 0;
  for (const Op& op : ops) total += op.seconds;
  return total;
}

std::vector<HoldSpan> ItineraryBuilder::holdSpans(std::span<const Op> ops, std::span<const std::size_t> held) const {
  std::vector<HoldSpan> spans;
  std::vector<std::pair<std::size_t, std::size_t>> open;  // (slot, the op that opened it)
  for (std::size_t slot : held) open.emplace_back(slot, HoldSpan::kHeld);
  auto isOpen = [&](std::size_t slot) {
    return std::any_of(open.begin(), open.end(), [&](const auto& o) { return o.first == slot; });
  };
  auto start = [&](std::size_t slot, std::size_t op) {
    if (!isOpen(slot)) open.emplace_back(slot, op);
  };
  auto close = [&](std::size_t slot, std::size_t op) {
    const auto found = std::find_if(open.begin(), open.end(), [&](const auto& o) { return o.first == slot; });
    if (found == open.end()) return;
    spans.push_back(HoldSpan{slot, found->second, op});
    open.erase(found);
  };
  for (std::size_t k = 0; k < ops.size(); ++k) {
    const Op& op = ops[k];
    const bool opens = (op.action == Action::step && structure_.present(*op.bar)) ||
                       (op.action == Action::grip && !isOpen(*op.bar));
    if (opens) open.emplace_back(*op.bar, HoldSpan::startOf(k));
    if (op.action == Action::translate) {
      close(nodeSlot(op.node), HoldSpan::startOf(k));
      start(nodeSlot(otherEnd(index_.bar(*op.bar), op.node)), HoldSpan::endOf(k));
    } else {
      start(nodeSlot(op.node), HoldSpan::startOf(k));
    }
    if (op.action == Action::release) close(*op.bar, HoldSpan::endOf(k));
    if (op.action == Action::release && !op.after) close(nodeSlot(op.node), HoldSpan::endOf(k));
    if (op.action == Action::detach) close(*op.bar, HoldSpan::kNever);
  }
  for (const auto& [slot, from] : open) {
    if (from != HoldSpan::kHeld) spans.push_back(HoldSpan{slot, from, HoldSpan::kNever});
  }
  return spans;
}

void ItineraryBuilder::timeHolds(Itinerary& it, std::span<const std::size_t> held) const {
  std::vector<double> starts{0};
  for (const Op& op : it.ops) starts.push_back(starts.back() + op.seconds);
  const auto at = [&](std::size_t position) { return position == HoldSpan::kNever ? kForever : starts[(position + 1) / 2]; };
  for (const HoldSpan& s : holdSpans(it.ops, held)) {
    if (s.open == HoldSpan::kHeld) {
      it.heldUntil.emplace_back(s.slot, at(s.close));
    } else {
      it.holds.push_back(Occupancy{s.slot, at(s.open), at(s.close)});
    }
  }
}

}  // namespace trussmorph::agents
