// Replaces the global operator new of this test binary to see the largest allocation made
// while a loop of schedule-and-cancel runs: keys of cancelled events must not pile up.
// AddressSanitizer owns operator new, so under it the check is skipped.
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {
constexpr char testName[] = "cancelling far-future events in a loop keeps memory bounded";
}  // namespace

// g++ says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TRUSSMORPH_TEST_UNDER_ASAN
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(TRUSSMORPH_TEST_UNDER_ASAN)

TEST_CASE(testName) { WARN("skipped: AddressSanitizer replaces operator new"); }

#else

namespace {

bool tracking = false;
std::size_t largestAllocation = 0;

}  // namespace

void* operator new(std::size_t size) {
  if (tracking && size > largestAllocation) largestAllocation = size;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

TEST_CASE(testName) {
  trussmorph::engine::Simulation sim;
  int fired = 0;
  sim.schedule(1.0, [&fired] { ++fired; });
  largestAllocation = 0;
  tracking = true;
  for (int i = 0; i < 200000; ++i) {
    const auto handle = sim.schedule(1000.0, [] {});
    sim.cancel(handle);
  }
  tracking = false;
  CHECK(largestAllocation < 4096);
  CHECK(sim.pending() == 1);
  CHECK(sim.run() == 1);
  CHECK(fired == 1);
}

#endif
