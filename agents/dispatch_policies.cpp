#include "agents/dispatch_policies.hpp"

#include <array>

namespace trussmorph::agents {

// A new policy: its own file defining its factory, the declaration here and a line in the table.
std::unique_ptr<DispatchPolicy> makeSequentialPolicy();  // sequential_policy.cpp
std::unique_ptr<DispatchPolicy> makeParallelPolicy();    // parallel_policy.cpp

namespace {

constexpr std::array kPolicies{
    DispatchPolicyEntry{"sequential", "one move in flight at a time, in plan order", makeSequentialPolicy},
    DispatchPolicyEntry{"parallel",
                        "independent moves overlap, also ahead of plan order, while the structure stays connected "
                        "and grounded",
                        makeParallelPolicy},
};

}  // namespace

std::span<const DispatchPolicyEntry> dispatchPolicies() { return kPolicies; }

const DispatchPolicyEntry& defaultDispatchPolicy() { return kPolicies.front(); }

const DispatchPolicyEntry* findDispatchPolicy(std::string_view name) { return core::findEntry(dispatchPolicies(), name); }

}  // namespace trussmorph::agents
