#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "agents/dispatch_policies.hpp"
#include "planning/matchers.hpp"
#include "planning/move_orders.hpp"
#include "tests/experiments/run_cli.hpp"

using trussmorph::testing::CliRun;
using trussmorph::testing::runTrussmorph;

namespace {

// The --help text of a command with every run of white space (line wraps and their indentation
// included) as one space, so that a summary wrapped over lines reads as written.
std::string helpOf(const std::string& command) {
  const CliRun run = runTrussmorph({command, "--help"});
  REQUIRE(run.status == 0);
  std::istringstream words(run.out);
  std::string text;
  for (std::string word; words >> word;) text += (text.empty() ? "" : " ") + word;
  return text;
}

// "name (summary)" of every entry, each as the help text should show it.
template <class Entries>
void requireListsEvery(const std::string& help, const Entries& entries) {
  for (const auto& entry : entries) {
    const std::string shown = std::string(entry.name) + " (" + std::string(entry.summary) + ")";
    INFO(help);
    CHECK_THAT(help, Catch::Contains(shown));
  }
}

}  // namespace

TEST_CASE("the help of simulate and sweep lists every registered dispatch policy with its summary", "[cli][registry]") {
  const std::string simulate = helpOf("simulate");
  requireListsEvery(simulate, trussmorph::agents::dispatchPolicies());
  CHECK_THAT(simulate, Catch::Contains("--policy " + trussmorph::core::joinedNames(trussmorph::agents::dispatchPolicies(), "|")));
  CHECK_THAT(simulate, Catch::Contains("(=" + std::string(trussmorph::agents::defaultDispatchPolicy().name) + ")"));
  const std::string sweep = helpOf("sweep");
  requireListsEvery(sweep, trussmorph::agents::dispatchPolicies());
  CHECK_THAT(sweep, Catch::Contains("--policies " + trussmorph::core::joinedNames(trussmorph::agents::dispatchPolicies(), ",")));
}

TEST_CASE("an unknown dispatch policy is refused naming every registered one", "[cli][registry][errors]") {
  const std::string expected = "expected " + trussmorph::core::alternatives(trussmorph::agents::dispatchPolicies());
  const CliRun simulate = runTrussmorph({"simulate", "G2", "G3", "--policy", "chaos"});
  CHECK(simulate.status == 64);
  CHECK_THAT(simulate.err, Catch::Contains("--policy: " + expected + ", got 'chaos'"));
  const CliRun sweep = runTrussmorph({"sweep", "--pair", "G1->G2", "--policies", "sequential,chaos", "--list"});
  CHECK(sweep.status == 65);
  CHECK_THAT(sweep.err, Catch::Contains("policies[1]") && Catch::Contains("unknown policy \"chaos\" (" + expected + ")"));
}

TEST_CASE("the help of plan and sweep lists every registered matcher with its summary", "[cli][registry]") {
  const std::string plan = helpOf("plan");
  requireListsEvery(plan, trussmorph::planning::matchers());
  CHECK_THAT(plan, Catch::Contains("--matcher " + trussmorph::core::joinedNames(trussmorph::planning::matchers(), "|")));
  CHECK_THAT(plan, Catch::Contains("(=" + std::string(trussmorph::planning::defaultMatcher().name) + ")"));
  requireListsEvery(helpOf("sweep"), trussmorph::planning::matchers());
}

TEST_CASE("an unknown matcher is refused naming every registered one", "[cli][registry][errors]") {
  const std::string expected = "expected " + trussmorph::core::alternatives(trussmorph::planning::matchers());
  const CliRun plan = runTrussmorph({"plan", "G2", "G3", "--matcher", "greedy"});
  CHECK(plan.status == 64);
  CHECK_THAT(plan.err, Catch::Contains("--matcher: " + expected + ", got 'greedy'"));
  const CliRun sweep = runTrussmorph({"sweep", "--pair", "G1->G2", "--matcher", "greedy", "--list"});
  CHECK(sweep.status == 65);
  CHECK_THAT(sweep.err, Catch::Contains("matcher: " + expected + ", got \"greedy\""));
}

TEST_CASE("the help of plan lists every registered move order with its summary", "[cli][registry]") {
  const std::string plan = helpOf("plan");
  requireListsEvery(plan, trussmorph::planning::moveOrders());
  CHECK_THAT(plan, Catch::Contains("--order " + trussmorph::core::joinedNames(trussmorph::planning::moveOrders(), "|")));
  CHECK_THAT(plan, Catch::Contains("(=" + std::string(trussmorph::planning::defaultMoveOrder().name) + ")"));
}

TEST_CASE("an unknown move order is refused naming every registered one", "[cli][registry][errors]") {
  const std::string expected = "expected " + trussmorph::core::alternatives(trussmorph::planning::moveOrders());
  const CliRun plan = runTrussmorph({"plan", "G2", "G3", "--order", "random"});
  CHECK(plan.status == 64);
  CHECK_THAT(plan.err, Catch::Contains("--order: " + expected + ", got 'random'"));
}
