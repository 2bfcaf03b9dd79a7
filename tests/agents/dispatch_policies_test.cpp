#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "agents/dispatch_policies.hpp"
#include "agents/summary.hpp"
#include "tests/agents/sim_fixtures.hpp"

using namespace trussmorph::agents;
using namespace trussmorph::agents::testing;

TEST_CASE("every registered dispatch policy is found by its name and nothing else is", "[dispatch][registry]") {
  REQUIRE(dispatchPolicies().size() >= 2);
  std::set<std::string_view> names;
  for (const DispatchPolicyEntry& entry : dispatchPolicies()) {
    INFO(entry.name);
    CHECK(findDispatchPolicy(entry.name) == &entry);
    CHECK(names.insert(entry.name).second);
    CHECK_FALSE(entry.summary.empty());
    // Names go into comma-separated flags, "a|b" synopses and CSV cells unquoted.
    CHECK(entry.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz-") == std::string_view::npos);
    CHECK(findDispatchPolicy(std::string(entry.name) + "x") == nullptr);
  }
  CHECK(findDispatchPolicy("") == nullptr);
  CHECK(findDispatchPolicy("Parallel") == nullptr);
  CHECK(&defaultDispatchPolicy() == &dispatchPolicies().front());
  CHECK(defaultDispatchPolicy().name == "sequential");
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

TEST_CASE("the sequential policy admits nothing while a move is in flight and parallel looks ahead up to 64 moves",
          "[dispatch][registry]") {
  const std::unique_ptr<DispatchPolicy> sequential = findDispatchPolicy("sequential")->make();
  const std::unique_ptr<DispatchPolicy> parallel = findDispatchPolicy("parallel")->make();
  CHECK(sequential->lookahead(8) == 1);
  CHECK(parallel->lookahead(1) == 4);
  CHECK(parallel->lookahead(8) == 32);
  CHECK(parallel->lookahead(64) == 64);
}
