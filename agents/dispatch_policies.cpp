#include "agents/dispatch_policies.hpp"

#include <array>

namespace trussmorph::agents {

// A new policy: its own file defining its factory, the declaration here and a line in the table.
std::unique_ptr<DispatchPolicy> makeCriticalPathPolicy();  // critical_path_policy.cpp
std::unique_ptr<DispatchPolicy> makeSequentialPolicy();    // sequential_policy.cpp
std::unique_ptr<DispatchPolicy> makeWindowPolicy();        // window_policy.cpp

namespace {

constexpr std::array kPolicies{
    DispatchPolicyEntry{"critical-path",
                        "moves start as soon as the plan's dependency graph allows, longest remaining chain first, "
                        "each with the robot that can start it earliest",
                        makeCriticalPathPolicy},
    DispatchPolicyEntry{"sequential", "one move in flight at a time, in plan order", makeSequentialPolicy},
    DispatchPolicyEntry{"window",
                        "independent moves among the next 4K (at most 64) overlap, also ahead of plan order, while "
                        "the structure stays connected and grounded (called parallel before)",
                        makeWindowPolicy},
};

}  // namespace

std::span<const DispatchPolicyEntry> dispatchPolicies() { return kPolicies; }

const DispatchPolicyEntry& defaultDispatchPolicy() { return kPolicies.front(); }

const DispatchPolicyEntry* findDispatchPolicy(std::string_view name) { return core::findEntry(dispatchPolicies(), name); }

}  // namespace trussmorph::agents
