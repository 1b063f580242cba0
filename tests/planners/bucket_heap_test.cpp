// The grid searches' open list pops keys in the order of one priority queue, also for keys below
// the bucket being emptied (Theta*'s path 2) and beyond the window of buckets.

#include <cstring>
#include <functional>
#include <queue>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "terranav/planners/global/grid/bucket_heap.hpp"

namespace terranav {
namespace {

// Key with f in the high bits, as the grid planner packs it.
std::uint64_t keyOf(float f, std::uint32_t low) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  return (static_cast<std::uint64_t>(bits) << 32) | low;
}

TEST(BucketHeap, PopsInKeyOrderUnderMixedPushesAndPops) {
  std::mt19937 rng(5);
  BucketHeap open;
  // Reset keeps working on a used queue. The widest buckets hold dozens of entries (several
  // chunks each); the narrower widths make the keys span many windows of buckets, so the
  // overflow is spread again and again.
  for (const double width : {1.0, 0.01, 1e-4, 1e-6}) {
    open.reset(10.0, width);
    std::priority_queue<std::uint64_t, std::vector<std::uint64_t>, std::greater<>> reference;
    float last = 10.0f;
    std::uniform_real_distribution<float> rise(-0.05f, 0.3f);  // some keys below the last pop
    std::uniform_int_distribution<std::uint32_t> low(0, 3);    // many equal f, ties on low bits
    int pops = 0, peeked = 0;
    for (int step = 0; step < 20000; ++step) {
      const int pushes = static_cast<int>(rng() % 3);
      for (int k = 0; k < pushes; ++k) {
        // Mostly near the last key, now and then far beyond the window or below the base.
        float f = last + rise(rng);
        if (rng() % 500 == 0) f = 2000.0f + static_cast<float>(rng() % 100);
        if (rng() % 500 == 0) f = 1.0f;
        const std::uint64_t key = keyOf(f, low(rng));
        open.push({key, f, step});
        reference.push(key);
      }
      if (!reference.empty() && rng() % 2 == 0) {
        ASSERT_FALSE(open.empty());
        const BucketHeap::Entry* next = open.peek();  // a hint: may be absent, never wrong
        if (next) ++peeked;
        const std::uint64_t peeked_key = next ? next->key : 0;
        const BucketHeap::Entry e = open.pop();
        if (next) {
          ASSERT_EQ(peeked_key, e.key) << "peek before pop " << pops;
        }
        ASSERT_EQ(e.key, reference.top()) << "pop " << pops;
        reference.pop();
        std::uint32_t bits = static_cast<std::uint32_t>(e.key >> 32);
        std::memcpy(&last, &bits, sizeof last);
        ++pops;
      }
    }
    while (!reference.empty()) {
      ASSERT_EQ(open.pop().key, reference.top());
      reference.pop();
    }
    EXPECT_TRUE(open.empty());
    EXPECT_GT(pops, 5000);
    EXPECT_GT(peeked, pops / 2);
  }
}

}  // namespace
}  // namespace terranav
