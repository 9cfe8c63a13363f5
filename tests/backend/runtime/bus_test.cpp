#include "backend/runtime/bus.h"

#include <gtest/gtest.h>

#include <thread>

namespace attendant {
namespace {

msg::Speech speech(const std::string& text) {
  msg::Speech s;
  s.text = text;
  return s;
}

TEST(BusTest, FansOutTheSameImmutableMessageToEverySubscriber) {
  Bus bus;
  // Holding the shared pointers keeps the message alive after publish() returns.
  std::vector<std::shared_ptr<const msg::Speech>> seen;
  auto a = bus.subscribe(topics::kSpeech,
                         [&](const std::shared_ptr<const msg::Speech>& m) { seen.push_back(m); });
  auto b = bus.subscribe(topics::kSpeech,
                         [&](const std::shared_ptr<const msg::Speech>& m) { seen.push_back(m); });
  bus.publish(topics::kSpeech, speech("hello"));
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0], seen[1]);  // one allocation, shared
  EXPECT_EQ(seen[0]->text, "hello");
  EXPECT_EQ(bus.publishedCount("/speech"), 1u);
}

TEST(BusTest, TopicsAreSeparateAndSubscribeAllSeesEverything) {
  Bus bus;
  int speeches = 0;
  std::vector<std::string> all;
  auto s = bus.subscribe(topics::kSpeech, [&](const auto&) { ++speeches; });
  auto everything = bus.subscribeAll(
      [&](const TopicInfo& info, const ErasedMessage&) { all.push_back(info.name); });
  bus.publish(topics::kEvents, msg::Event{});
  bus.publish(topics::kSpeech, speech("x"));
  EXPECT_EQ(speeches, 1);
  EXPECT_EQ(all, (std::vector<std::string>{"/events", "/speech"}));
}

TEST(BusTest, DestroyedSubscriptionStopsDelivery) {
  Bus bus;
  int count = 0;
  {
    auto subscription = bus.subscribe(topics::kSpeech, [&](const auto&) { ++count; });
    bus.publish(topics::kSpeech, speech("1"));
  }
  bus.publish(topics::kSpeech, speech("2"));
  EXPECT_EQ(count, 1);
}

TEST(BusTest, SubscriptionsMayOutliveTheBus) {
  Subscription survivor;
  {
    Bus bus;
    survivor = bus.subscribe(topics::kSpeech, [](const auto&) {});
  }
  survivor.reset();  // must not touch the destroyed bus
  EXPECT_FALSE(survivor.active());
}

TEST(BusTest, CallbacksMaySubscribeAndCancelWhilePublishing) {
  Bus bus;
  Subscription inner;
  int inner_count = 0;
  Subscription outer = bus.subscribe(topics::kSpeech, [&](const auto&) {
    if (!inner.active()) {
      inner = bus.subscribe(topics::kSpeech, [&](const auto&) { ++inner_count; });
    } else {
      inner.reset();
    }
  });
  bus.publish(topics::kSpeech, speech("a"));  // adds inner, which misses this message
  bus.publish(topics::kSpeech, speech("b"));  // inner sees b; outer cancels inner
  bus.publish(topics::kSpeech, speech("c"));
  EXPECT_EQ(inner_count, 1);
}

TEST(BusTest, MailboxDropsAreReportedPerTopic) {
  Bus bus;
  auto box = bus.mailbox(topics::kSpeech, 2, "slow");
  for (int i = 0; i < 5; ++i) bus.publish(topics::kSpeech, speech(std::to_string(i)));
  const auto drained = box->drain();
  ASSERT_EQ(drained.size(), 2u);
  EXPECT_EQ(drained[0]->text, "3");
  EXPECT_EQ(drained[1]->text, "4");
  const auto drops = bus.drops();
  ASSERT_EQ(drops.size(), 1u);
  EXPECT_EQ(drops[0].topic, "/speech");
  EXPECT_EQ(drops[0].dropped, 3u);

  // A new run counts afresh; a mailbox gone since no longer reports at all.
  {
    auto gone = bus.mailbox(topics::kEvents, 1, "old stage");
    msg::Event event;
    for (int i = 0; i < 3; ++i) bus.publish(topics::kEvents, event);
  }
  EXPECT_EQ(bus.drops().size(), 2u);
  bus.resetDrops();
  ASSERT_EQ(bus.drops().size(), 1u);
  EXPECT_EQ(bus.drops()[0].dropped, 0u);
  for (int i = 0; i < 3; ++i) bus.publish(topics::kSpeech, speech("again"));
  EXPECT_EQ(bus.drops()[0].dropped, 1u);  // capacity 2, not drained since
}

TEST(BusTest, WrongTypeOrUnknownTopicIsAProgrammingError) {
  Bus bus;
  const Topic<msg::Speech> wrong{"/events"};
  EXPECT_THROW(bus.publish(wrong, msg::Speech{}), std::logic_error);
  const Topic<msg::Speech> unknown{"/nope"};
  EXPECT_THROW(bus.publish(unknown, msg::Speech{}), std::logic_error);
}

TEST(BusTest, ConcurrentPublishersDeliverEveryMessage) {
  Bus bus;
  std::atomic<int> received{0};
  auto s = bus.subscribe(topics::kSpeech, [&](const auto&) { received.fetch_add(1); });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) bus.publish(topics::kSpeech, speech("x"));
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(received.load(), 4000);
  EXPECT_EQ(bus.publishedCount("/speech"), 4000u);
}

}  // namespace
}  // namespace attendant
