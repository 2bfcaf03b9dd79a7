#include <catch2/catch.hpp>

#include <array>
#include <string>

#include "core/registry.hpp"

using trussmorph::core::RegistryEntry;

namespace {

using Entry = RegistryEntry<int (*)()>;

int one() { return 1; }
int two() { return 2; }
int three() { return 3; }

constexpr std::array<Entry, 3> kThree{Entry{"a", "first", one}, Entry{"bb", "second one", two}, Entry{"c", "third", three}};

std::span<const Entry> firstOf(std::size_t n) { return std::span<const Entry>(kThree).first(n); }

}  // namespace

TEST_CASE("a registry entry is found by its exact name, and only by it", "[core][registry]") {
  for (const Entry& e : kThree) CHECK(trussmorph::core::findEntry(firstOf(3), e.name) == &e);
  CHECK(trussmorph::core::findEntry(firstOf(3), "bb")->make() == 2);
  CHECK(trussmorph::core::findEntry(firstOf(3), "b") == nullptr);
  CHECK(trussmorph::core::findEntry(firstOf(3), "A") == nullptr);
  CHECK(trussmorph::core::findEntry(firstOf(2), "c") == nullptr);
  CHECK(trussmorph::core::findEntry(firstOf(0), "a") == nullptr);
}

TEST_CASE("registry names are listed for synopses, error messages and help texts", "[core][registry]") {
  CHECK(trussmorph::core::joinedNames(firstOf(3), "|") == "a|bb|c");
  CHECK(trussmorph::core::joinedNames(firstOf(1), ", ") == "a");
  CHECK(trussmorph::core::alternatives(firstOf(1)) == "a");
  CHECK(trussmorph::core::alternatives(firstOf(2)) == "a or bb");
  CHECK(trussmorph::core::alternatives(firstOf(3)) == "a, bb or c");
  CHECK(trussmorph::core::described(firstOf(2)) == "a (first) or bb (second one)");
  CHECK(trussmorph::core::described(firstOf(3)) == "a (first), bb (second one) or c (third)");
}
