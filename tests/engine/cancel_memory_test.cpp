// The heap in use before and after a loop of schedule-and-cancel: keys of cancelled events must
// not pile up. The count comes from the allocator of the build: AddressSanitizer's under it,
// glibc's otherwise (neither replaces operator new, so the test means the same in both builds).
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>
#include <cstddef>

// g++ says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TRUSSMORPH_TEST_UNDER_ASAN
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(TRUSSMORPH_TEST_UNDER_ASAN)
#include <sanitizer/allocator_interface.h>
#else
#include <malloc.h>
#endif

namespace {

std::size_t heapInUse() {
#if defined(__SANITIZE_ADDRESS__) || defined(TRUSSMORPH_TEST_UNDER_ASAN)
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
#endif
}

}  // namespace

TEST_CASE("cancelling far-future events in a loop keeps memory bounded") {
  trussmorph::engine::Simulation sim;
  int fired = 0;
  sim.schedule(1.0, [&fired] { ++fired; });
  const std::size_t before = heapInUse();
  for (int i = 0; i < 200000; ++i) {
    const auto handle = sim.schedule(1000.0, [] {});
    sim.cancel(handle);
  }
  const std::size_t after = heapInUse();
  CHECK(after < before + 64 * 1024);  // 200,000 kept keys would be megabytes
  CHECK(sim.pending() == 1);
  CHECK(sim.run() == 1);
  CHECK(fired == 1);
}
