#include "common/background_consumer.h"

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace softbench {
namespace {

TEST(BackgroundConsumerTest, ConsumesEveryItemInPushOrderOnAnotherThread) {
  std::vector<int> seen;
  std::thread::id consumer_thread;
  BackgroundConsumer<int> consumer(
      [&](int& i) {
        seen.push_back(i);
        consumer_thread = std::this_thread::get_id();
      },
      3);
  for (int i = 0; i < 1000; ++i) consumer.Push(i);
  consumer.Finish();
  ASSERT_EQ(seen.size(), 1000u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(seen[i], i);
  EXPECT_NE(consumer_thread, std::this_thread::get_id());
}

TEST(BackgroundConsumerTest, MoveOnlyItemsArriveWhole) {
  int sum = 0;
  BackgroundConsumer<std::unique_ptr<int>> consumer([&](std::unique_ptr<int>& p) { sum += *p; }, 2);
  for (int i = 1; i <= 10; ++i) consumer.Push(std::make_unique<int>(i));
  consumer.Finish();
  EXPECT_EQ(sum, 55);
}

TEST(BackgroundConsumerTest, ASlowConsumerHoldsBackTheProducerAtTheCapacity) {
  std::atomic<int> consumed{0};
  std::atomic<int> most_waiting{0};
  std::atomic<int> pushed{0};
  BackgroundConsumer<int> consumer(
      [&](int&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        most_waiting = std::max(most_waiting.load(), pushed.load() - consumed.load());
        ++consumed;
      },
      2);
  for (int i = 0; i < 40; ++i) {
    consumer.Push(i);
    ++pushed;
  }
  consumer.Finish();
  EXPECT_EQ(consumed, 40);
  // While item k is consumed, k items are done and at most k + 3 were pushed: k itself and two
  // queued (a third Push blocks). `pushed` counts after Push returns, so it never runs ahead.
  EXPECT_LE(most_waiting, 3);
}

TEST(BackgroundConsumerTest, TheConsumersErrorIsRethrownInTheProducerAndLaterItemsAreDropped) {
  std::vector<int> seen;
  BackgroundConsumer<int> consumer(
      [&](int& i) {
        if (i == 5) throw std::runtime_error("disk full at item 5");
        seen.push_back(i);
      },
      2);
  bool thrown = false;
  try {
    for (int i = 0; i < 10000; ++i) consumer.Push(i);
    consumer.Finish();
  } catch (const std::runtime_error& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "disk full at item 5");
  }
  EXPECT_TRUE(thrown);
  ASSERT_EQ(seen.size(), 5u);  // 0..4, nothing after the failed item
  EXPECT_THROW(consumer.Finish(), std::runtime_error);  // still reported, no second join
}

TEST(BackgroundConsumerTest, DestroyedWithoutFinishDropsWhatWaitsAndReturns) {
  std::atomic<int> consumed{0};
  {
    BackgroundConsumer<int> consumer(
        [&](int&) {
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
          ++consumed;
        },
        8);
    for (int i = 0; i < 8; ++i) consumer.Push(i);
  }  // the producer failed: no Finish
  EXPECT_LT(consumed, 8);
}

}  // namespace
}  // namespace softbench
