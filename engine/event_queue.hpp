// The kernel's priority queue: a 4-ary min-heap of small event keys ordered by (time, sequence).
//   EventQueue q;  q.push({2.0, 1, 0});  q.push({1.0, 2, 1});
//   q.top().sequence == 2;  q.pop();
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/time.hpp"

namespace trussmorph::engine {

// What the heap orders: when, the insertion sequence that breaks ties, and where the handler lives.
struct EventKey {
  Time time = 0.0;
  std::uint64_t sequence = 0;
  std::uint32_t slot = 0;
};

// Strict (time, sequence) order. Times are finite and >= +0.0 (the kernel maps -0.0 to +0.0);
// the bits of such doubles order like the doubles, so (time bits, sequence) is compared as
// one 128-bit unsigned integer: no branches and no floating-point compares, about twice as fast
// as the lexicographic compare.
inline bool earlier(const EventKey& a, const EventKey& b) {
  __extension__ using Order = unsigned __int128;
  const auto order = [](const EventKey& key) {
    return Order{std::bit_cast<std::uint64_t>(key.time)} << 64 | key.sequence;
  };
  return order(a) < order(b);
}

// Keys live in one contiguous vector; children of index i are 4i+1 .. 4i+4.
// Precondition on every key pushed: time finite and >= +0.0 (not -0.0), see earlier().
// push is O(log4 n) worst case and O(1) on average for random times; pop is O(log4 n).
class EventQueue {
 public:
  bool empty() const { return keys_.empty(); }
  std::size_t size() const { return keys_.size(); }
  // Precondition: !empty().
  const EventKey& top() const { return keys_.front(); }

  void push(const EventKey& key) {
    std::size_t hole = keys_.size();
    keys_.push_back(key);
    while (hole > 0) {
      const std::size_t parent = (hole - 1) / arity;
      if (!earlier(key, keys_[parent])) break;
      keys_[hole] = keys_[parent];
      hole = parent;
    }
    keys_[hole] = key;
  }

  // Precondition: !empty().
  void pop() {
    const EventKey last = keys_.back();
    keys_.pop_back();
    if (!keys_.empty()) siftDown(0, last);
  }

  // Drops every key for which keep(key) is false, then restores the heap in O(n).
  template <class Keep>
  void retain(Keep keep) {
    std::erase_if(keys_, [&](const EventKey& key) { return !keep(key); });
    if (keys_.size() < 2) return;
    for (std::size_t i = (keys_.size() - 2) / arity + 1; i-- > 0;) siftDown(i, keys_[i]);
  }

 private:
  static constexpr std::size_t arity = 4;

  // Places key at or below hole, moving earlier children up.
  void siftDown(std::size_t hole, const EventKey key) {
    const std::size_t n = keys_.size();
    for (;;) {
      const std::size_t first = arity * hole + 1;
      if (first >= n) break;
      std::size_t best = first;
      if (first + arity <= n) {
        // A two-round tournament, selected with conditional moves rather than branches.
        const std::size_t left = first + earlier(keys_[first + 1], keys_[first]);
        const std::size_t right = first + 2 + earlier(keys_[first + 3], keys_[first + 2]);
        best = earlier(keys_[right], keys_[left]) ? right : left;
      } else {
        for (std::size_t child = first + 1; child < n; ++child) {
          if (earlier(keys_[child], keys_[best])) best = child;
        }
      }
      if (!earlier(keys_[best], key)) break;
      keys_[hole] = keys_[best];
      hole = best;
    }
    keys_[hole] = key;
  }

  std::vector<EventKey> keys_;
};

}  // namespace trussmorph::engine
