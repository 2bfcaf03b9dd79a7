#include "engine/event_queue.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

using trussmorph::engine::EventKey;
using trussmorph::engine::EventQueue;

namespace {

using Order = std::pair<double, std::uint64_t>;

Order orderOf(const EventKey& key) { return {key.time, key.sequence}; }

std::vector<Order> drain(EventQueue& queue) {
  std::vector<Order> out;
  while (!queue.empty()) {
    out.push_back(orderOf(queue.top()));
    queue.pop();
  }
  return out;
}

}  // namespace

TEST_CASE("the event queue compares keys by time, then by sequence") {
  CHECK(trussmorph::engine::earlier({1.0, 9, 0}, {2.0, 1, 0}));
  CHECK_FALSE(trussmorph::engine::earlier({2.0, 1, 0}, {1.0, 9, 0}));
  CHECK(trussmorph::engine::earlier({1.0, 1, 7}, {1.0, 2, 0}));
  CHECK_FALSE(trussmorph::engine::earlier({1.0, 2, 0}, {1.0, 1, 7}));
  CHECK_FALSE(trussmorph::engine::earlier({1.0, 1, 0}, {1.0, 1, 0}));
  CHECK(trussmorph::engine::earlier({0.0, 5, 0}, {4.9e-324, 1, 0}));
  CHECK(trussmorph::engine::earlier({1e300, 5, 0}, {1.7976931348623157e308, 1, 0}));
}

TEST_CASE("the event queue pops random keys in (time, sequence) order") {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> coarse(0, 20);
  std::uniform_real_distribution<double> fine(0.0, 1e6);
  for (int size : {0, 1, 2, 3, 4, 5, 6, 17, 100, 5000}) {
    EventQueue queue;
    std::vector<Order> expected;
    for (int i = 0; i < size; ++i) {
      const double time = i % 3 == 0 ? fine(rng) : coarse(rng) * 0.5;  // many ties
      const auto sequence = static_cast<std::uint64_t>(size - i);      // not in push order
      queue.push({time, sequence, static_cast<std::uint32_t>(i)});
      expected.push_back({time, sequence});
    }
    std::sort(expected.begin(), expected.end());
    REQUIRE(queue.size() == static_cast<std::size_t>(size));
    CHECK(drain(queue) == expected);
  }
}

TEST_CASE("the event queue stays ordered when pushes and pops interleave") {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> time(0, 50);
  EventQueue queue;
  std::vector<Order> reference;  // kept sorted
  std::uint64_t sequence = 1;
  for (int i = 0; i < 20000; ++i) {
    if (reference.empty() || rng() % 3 != 0) {
      const Order order{time(rng) * 0.25, sequence++};
      queue.push({order.first, order.second, 0});
      reference.insert(std::upper_bound(reference.begin(), reference.end(), order), order);
    } else {
      REQUIRE(orderOf(queue.top()) == reference.front());
      queue.pop();
      reference.erase(reference.begin());
    }
  }
  CHECK(drain(queue) == reference);
}

TEST_CASE("retain drops the rejected keys and leaves the rest in order") {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> time(0, 100);
  for (int size : {0, 1, 2, 5, 6, 9, 1000}) {
    EventQueue queue;
    std::vector<Order> kept;
    for (int i = 0; i < size; ++i) {
      const Order order{time(rng) * 1.0, static_cast<std::uint64_t>(i + 1)};
      queue.push({order.first, order.second, static_cast<std::uint32_t>(i)});
      if (i % 3 != 1) kept.push_back(order);
    }
    queue.retain([](const EventKey& key) { return key.slot % 3 != 1; });
    std::sort(kept.begin(), kept.end());
    CHECK(drain(queue) == kept);
  }
}
