// The checks every registry (core/registry.hpp) must pass, for the agents and planning tests:
// each entry found by its own name and by no near miss, names unique and plain, summaries given.
//   requireWellFormedRegistry(dispatchPolicies(), [](std::string_view n) { return findDispatchPolicy(n); });
#pragma once

#include <set>
#include <string>
#include <string_view>

#include <catch2/catch.hpp>

namespace trussmorph::testing {

template <class Entries, class Find>
void requireWellFormedRegistry(const Entries& entries, Find&& find) {
  REQUIRE(entries.size() >= 2);
  std::set<std::string_view> names;
  for (const auto& entry : entries) {
    INFO(entry.name);
    CHECK(find(entry.name) == &entry);
    CHECK(names.insert(entry.name).second);
    CHECK_FALSE(entry.summary.empty());
    CHECK(entry.make != nullptr);
    // Names go into comma-separated flags, "a|b" synopses, JSON and CSV cells unquoted.
    CHECK(entry.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz-") == std::string_view::npos);
    CHECK(find(std::string(entry.name) + "x") == nullptr);
    CHECK(find(entry.name.substr(1)) == nullptr);
  }
  CHECK(find("") == nullptr);
}

}  // namespace trussmorph::testing
