#include <go2_lockstep/watermark.h>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

using go2_lockstep::StampedInbox;
using go2_lockstep::Watermark;
using go2_lockstep::WatermarkBook;

TEST(StampedInbox, TakesNewestUpToLimitAndKeepsLaterOnes) {
  StampedInbox<int> in;
  EXPECT_TRUE(in.ready(-1));
  EXPECT_FALSE(in.ready(10));
  EXPECT_EQ(in.take(100), nullptr);
  in.push(10, 1);
  in.push(20, 2);
  in.push(30, 3);  // arrived early: belongs to a later step
  EXPECT_TRUE(in.ready(20));
  ASSERT_NE(in.take(20), nullptr);
  EXPECT_EQ(*in.take(20), 2);
  EXPECT_EQ(in.currentStamp(), 20);
  EXPECT_EQ(in.queued(), 1u);
  // Nothing newer announced: the held message stays.
  EXPECT_EQ(*in.take(25), 2);
  EXPECT_EQ(*in.take(30), 3);
}

TEST(StampedInbox, NotReadyUntilTheAnnouncedMessageArrives) {
  StampedInbox<std::shared_ptr<int>> in;
  in.push(10, std::make_shared<int>(1));
  EXPECT_FALSE(in.ready(20));
  in.push(20, std::make_shared<int>(2));
  EXPECT_TRUE(in.ready(20));
}

TEST(StampedInbox, DrainVisitsEveryMessageUpToLimitInOrder) {
  StampedInbox<int> in;
  in.push(10, 1);
  in.push(20, 2);
  in.push(30, 3);
  std::vector<int> seen;
  in.drain(20, [&](std::int64_t, int v) { seen.push_back(v); });
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], 1);
  EXPECT_EQ(seen[1], 2);
  EXPECT_EQ(in.currentStamp(), 20);
  EXPECT_EQ(in.queued(), 1u);
}

TEST(WatermarkBook, FrozenAcknowledgementsOnlyPlusOwnTopics) {
  WatermarkBook book;
  book.acknowledged({{"projected_map", 100}});
  book.freeze();
  // Acknowledged after the freeze: belongs to the next boundary.
  book.acknowledged("projected_map", 200);
  book.acknowledged("plan", 150);
  const Watermark w = book.make(7, 140, {{"odom", 140}});
  EXPECT_EQ(w.step, 7u);
  EXPECT_EQ(w.stampOf("projected_map"), 100);
  EXPECT_EQ(w.stampOf("plan"), -1);
  EXPECT_EQ(w.stampOf("odom"), 140);
  book.freeze();
  const Watermark w2 = book.make(8, 160, {});
  EXPECT_EQ(w2.stampOf("projected_map"), 200);
  EXPECT_EQ(w2.stampOf("plan"), 150);
}

TEST(WatermarkQueue, RunsInOrderOnlyWhenReady) {
  bool input = false;
  std::vector<std::uint64_t> ran;
  go2_lockstep::WatermarkQueue q([&](const Watermark&) { return input; },
                                 [&](const Watermark& w) { ran.push_back(w.step); });
  Watermark a, b;
  a.step = 1;
  b.step = 2;
  q.push(a);
  q.push(b);
  EXPECT_TRUE(ran.empty());
  EXPECT_EQ(q.pending(), 2u);
  input = true;
  q.poll();
  ASSERT_EQ(ran.size(), 2u);
  EXPECT_EQ(ran[0], 1u);
  EXPECT_EQ(ran[1], 2u);
}

TEST(WatermarkBook, StampsNeverGoBack) {
  WatermarkBook book;
  book.acknowledged("plan", 300);
  book.acknowledged("plan", 200);
  book.freeze();
  EXPECT_EQ(book.make(1, 0, {}).stampOf("plan"), 300);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
