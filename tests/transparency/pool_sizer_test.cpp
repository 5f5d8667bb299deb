// FragmentPoolSizer: grow fast with a re-render, shrink slowly with hysteresis,
// never beyond the budget.
#include "passes/transparency/fragment_pool_sizer.hpp"

#include <gtest/gtest.h>

using skyglass::passes::FragmentPoolDecision;
using skyglass::passes::FragmentPoolSizer;

TEST(FragmentPoolSizer, OverflowGrowsWithHeadroomAndAsksForARerender) {
  FragmentPoolSizer sizer(1000, 1'000'000, 100);
  const FragmentPoolDecision d = sizer.after_frame(4000);
  EXPECT_TRUE(d.rerender);
  EXPECT_GE(d.capacity, 4000u);
  EXPECT_EQ(d.capacity, 5000u);  // +25 % headroom
  // The re-render fits: no second re-render.
  EXPECT_FALSE(sizer.after_frame(4000).rerender);
}

TEST(FragmentPoolSizer, TheBudgetCapsGrowthAndAFullPoolStopsAskingForRerenders) {
  FragmentPoolSizer sizer(1000, 3000, 100);
  FragmentPoolDecision d = sizer.after_frame(10'000);
  EXPECT_TRUE(d.rerender);
  EXPECT_EQ(d.capacity, 3000u);
  d = sizer.after_frame(10'000);  // still too small, but cannot grow: fragments are lost, no loop
  EXPECT_FALSE(d.rerender);
  EXPECT_EQ(d.capacity, 3000u);
}

TEST(FragmentPoolSizer, ShrinksOnlyAfterManyLowFrames) {
  FragmentPoolSizer sizer(100'000, 1'000'000, 1000, 10);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(sizer.after_frame(5000).capacity, 100'000u);
  EXPECT_EQ(sizer.after_frame(6000).capacity, 12'000u);  // twice the largest low frame
}

TEST(FragmentPoolSizer, AlternatingViewsDoNotReallocateEveryFrame) {
  FragmentPoolSizer sizer(100'000, 1'000'000, 1000, 10);
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(sizer.after_frame(i % 2 ? 90'000 : 1000).capacity, 100'000u) << "frame " << i;
  }
}

TEST(FragmentPoolSizer, ShrinkingStopsAtTheFloor) {
  FragmentPoolSizer sizer(100'000, 1'000'000, 4096, 3);
  for (int i = 0; i < 3; ++i) sizer.after_frame(10);
  EXPECT_EQ(sizer.capacity(), 4096u);
}

TEST(FragmentPoolSizer, TheFirstPoolIsNeverBelowTheFloorNorAboveTheBudget) {
  EXPECT_EQ(FragmentPoolSizer(10, 1'000'000, 4096).capacity(), 4096u);
  EXPECT_EQ(FragmentPoolSizer(10'000'000, 1'000'000, 4096).capacity(), 1'000'000u);
}
