// The registry of dispatch policies: {name, summary, factory} for each; the CLI's help texts,
// its error messages and sweep-spec validation take the names and summaries from here.
//   const DispatchPolicyEntry* entry = findDispatchPolicy("window");   // nullptr if unknown
//   for (const DispatchPolicyEntry& e : dispatchPolicies()) e.make()->lookahead(4);
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "agents/dispatch_policy.hpp"
#include "core/registry.hpp"

namespace trussmorph::agents {

using DispatchPolicyEntry = core::RegistryEntry<std::unique_ptr<DispatchPolicy> (*)()>;

// Every policy; the first is the default.
std::span<const DispatchPolicyEntry> dispatchPolicies();
const DispatchPolicyEntry& defaultDispatchPolicy();
const DispatchPolicyEntry* findDispatchPolicy(std::string_view name);

}  // namespace trussmorph::agents
