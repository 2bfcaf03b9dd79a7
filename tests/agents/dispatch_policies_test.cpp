#include <catch2/catch.hpp>

#include <string_view>

#include "agents/dispatch_policies.hpp"
#include "agents/summary.hpp"
#include "tests/agents/sim_fixtures.hpp"
#include "tests/registry_checks.hpp"

using namespace trussmorph::agents;
using namespace trussmorph::agents::testing;

TEST_CASE("every registered dispatch policy is found by its name and nothing else is", "[dispatch][registry]") {
  trussmorph::testing::requireWellFormedRegistry(dispatchPolicies(), [](std::string_view n) { return findDispatchPolicy(n); });
  CHECK(findDispatchPolicy("Parallel") == nullptr);
  CHECK(&defaultDispatchPolicy() == &dispatchPolicies().front());
  CHECK(defaultDispatchPolicy().name == "critical-path");
  CHECK(findDispatchPolicy("parallel") == nullptr);  // renamed window (docs/decisions.md, #10)
  CHECK(SimOptions{}.policy == &defaultDispatchPolicy());
}

TEST_CASE("every registered dispatch policy's factory gives a policy that runs a plan to a checked trace",
          "[dispatch][registry]") {
  const trussmorph::planning::Plan& plan = builtinPlan("G1", "G3");
  for (const DispatchPolicyEntry& entry : dispatchPolicies()) {
    INFO(entry.name);
    const std::unique_ptr<DispatchPolicy> policy = entry.make();
    REQUIRE(policy != nullptr);
    for (std::size_t robots : {1u, 4u, 64u, 1000u}) CHECK(policy->lookahead(robots) >= 1);
    const CheckedRun run = simulateChecked(plan, 4, entry.name);
    requireGoodRun(run, plan);
    SimOptions options;
    options.policy = &entry;
    CHECK(summarize(run.result, options, plan.moves.size()).policy == entry.name);
  }
}

TEST_CASE("the sequential policy offers one move at a time and window 4 per robot, at most 64",
          "[dispatch][registry]") {
  const std::unique_ptr<DispatchPolicy> sequential = findDispatchPolicy("sequential")->make();
  const std::unique_ptr<DispatchPolicy> window = findDispatchPolicy("window")->make();
  CHECK(sequential->lookahead(8) == 1);
  CHECK(window->lookahead(1) == 4);
  CHECK(window->lookahead(8) == 32);
  CHECK(window->lookahead(64) == 64);
}
