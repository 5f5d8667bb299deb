// BlockAllocator on the CPU: alignment, reuse, coalescing in every order, exhaustion,
// misuse, and random sequences checked byte by byte against a reference model.
#include "engine/core/block_allocator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

using skyglass::core::BlockAllocator;

TEST(BlockAllocator, AlignsOffsets) {
  BlockAllocator a(1024);
  ASSERT_EQ(a.allocate(3, 1), 0u);
  const auto aligned = a.allocate(10, 64);
  ASSERT_TRUE(aligned);
  EXPECT_EQ(*aligned, 64u);
  const auto odd = a.allocate(5, 12);  // non-power-of-two alignment still honoured
  ASSERT_TRUE(odd);
  EXPECT_EQ(*odd % 12, 0u);
  EXPECT_EQ(*odd, 12u);  // lowest multiple of 12 past the first block, inside the 64-padding
  EXPECT_EQ(a.used(), 18u);
  EXPECT_EQ(a.allocation_count(), 3u);
}

TEST(BlockAllocator, PaddingStaysUsable) {
  BlockAllocator a(256);
  ASSERT_EQ(a.allocate(1, 1), 0u);
  ASSERT_EQ(a.allocate(16, 128), 128u);  // leaves [1, 128) free
  EXPECT_EQ(a.allocate(100, 1), 1u);     // first fit lands in the padding
}

TEST(BlockAllocator, FirstFitReusesFreedHole) {
  BlockAllocator a(1000);
  const auto x = a.allocate(100, 1), y = a.allocate(100, 1), z = a.allocate(100, 1);
  ASSERT_TRUE(x && y && z);
  a.free(*y);
  EXPECT_EQ(a.allocate(60, 1), *y);       // the hole, not the tail
  EXPECT_EQ(a.allocate(40, 1), *y + 60);  // the rest of the hole
  EXPECT_EQ(a.allocate(1, 1), 300u);      // hole full: the tail
}

TEST(BlockAllocator, CoalescesInEveryFreeOrder) {
  std::vector<int> order = {0, 1, 2, 3};
  int permutations = 0;
  do {
    BlockAllocator a(400);
    std::vector<uint64_t> offsets;
    for (int i = 0; i < 4; ++i) offsets.push_back(*a.allocate(100, 1));
    EXPECT_EQ(a.largest_free_range(), 0u);
    for (int i : order) a.free(offsets[i]);
    EXPECT_TRUE(a.empty());
    EXPECT_EQ(a.used(), 0u);
    EXPECT_EQ(a.largest_free_range(), a.capacity()) << "free order permutation " << permutations;
    EXPECT_EQ(a.allocate(400, 1), 0u);  // one range again: the whole block fits
    ++permutations;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(permutations, 24);
}

TEST(BlockAllocator, ExhaustionReturnsNullopt) {
  BlockAllocator a(256);
  EXPECT_FALSE(a.allocate(257, 1));
  ASSERT_TRUE(a.allocate(200, 1));
  EXPECT_FALSE(a.allocate(57, 1));
  EXPECT_TRUE(a.allocate(56, 1));
  EXPECT_FALSE(a.allocate(1, 1));
  BlockAllocator b(256);
  ASSERT_TRUE(b.allocate(1, 1));
  EXPECT_FALSE(b.allocate(200, 128));       // fits by size, not once aligned to 128
  EXPECT_FALSE(b.allocate(UINT64_MAX, 1));  // no overflow on absurd sizes
  EXPECT_FALSE(b.allocate(10, UINT64_MAX));
}

TEST(BlockAllocator, MisuseThrows) {
  BlockAllocator a(256);
  const auto x = a.allocate(16, 16);
  ASSERT_TRUE(x);
  a.free(*x);
  EXPECT_THROW(a.free(*x), std::invalid_argument);  // double free
  EXPECT_THROW(a.free(77), std::invalid_argument);  // never allocated
  EXPECT_THROW(a.allocate(0, 1), std::invalid_argument);
  const auto y = a.allocate(32, 1);
  ASSERT_TRUE(y);
  EXPECT_THROW(a.free(*y + 1), std::invalid_argument);  // inside an allocation
  EXPECT_EQ(a.allocation_count(), 1u);                  // failed frees changed nothing
}

// Reference: a byte map. First fit by address means the allocator must return the
// lowest aligned offset whose bytes are all free, and nullopt only when none exists.
TEST(BlockAllocator, RandomSequencesMatchReferenceModel) {
  constexpr uint64_t capacity = 2048;
  std::mt19937_64 rng(1234);
  for (int round = 0; round < 40; ++round) {
    BlockAllocator a(capacity);
    std::vector<bool> used(capacity, false);
    std::map<uint64_t, uint64_t> live;  // offset -> size
    for (int step = 0; step < 400; ++step) {
      const bool do_free = !live.empty() && (rng() % 100) < 45;
      if (do_free) {
        auto it = live.begin();
        std::advance(it, static_cast<long>(rng() % live.size()));
        a.free(it->first);
        std::fill(used.begin() + static_cast<long>(it->first),
                  used.begin() + static_cast<long>(it->first + it->second), false);
        live.erase(it);
      } else {
        const uint64_t size = 1 + rng() % 200;
        const uint64_t alignment = uint64_t{1} << (rng() % 8);
        std::optional<uint64_t> expected;
        for (uint64_t o = 0; o + size <= capacity && !expected; o += alignment)
          if (std::none_of(used.begin() + static_cast<long>(o),
                           used.begin() + static_cast<long>(o + size), [](bool b) { return b; }))
            expected = o;
        const std::optional<uint64_t> got = a.allocate(size, alignment);
        ASSERT_EQ(got, expected) << "round " << round << " step " << step << " size " << size
                                 << " alignment " << alignment;
        if (got) {
          std::fill(used.begin() + static_cast<long>(*got),
                    used.begin() + static_cast<long>(*got + size), true);
          live.emplace(*got, size);
        }
      }
      const uint64_t used_bytes = static_cast<uint64_t>(std::count(used.begin(), used.end(), true));
      ASSERT_EQ(a.used(), used_bytes);
      ASSERT_EQ(a.allocation_count(), live.size());
      // Largest free run in the model equals the allocator's (ranges stay maximal).
      uint64_t run = 0, largest = 0;
      for (bool b : used) {
        run = b ? 0 : run + 1;
        largest = std::max(largest, run);
      }
      ASSERT_EQ(a.largest_free_range(), largest);
    }
    for (const auto& [offset, size] : live) a.free(offset);
    EXPECT_TRUE(a.empty());
    EXPECT_EQ(a.largest_free_range(), capacity);
  }
}
