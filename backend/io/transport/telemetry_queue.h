// The bounded queue between the bus and the telemetry publisher's thread.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "backend/runtime/bus.h"

namespace attendant::io {

struct TelemetryItem {
  const TopicInfo* info = nullptr;
  ErasedMessage message;
  Stamp stamp;                 // backend time of publication
  std::uint64_t sequence = 0;  // per topic, from 1; gaps mean drops
};

// Topics published only on change (the behaviour's state): their latest
// message is kept for consoles that connect late.
bool isLatchedTopic(const TopicInfo& info);

// Not thread-safe (TelemetryPublisher locks it). Light topics wait in FIFO
// order up to `capacity`, dropping the oldest; heavy topics (TopicInfo::heavy)
// are conflated: only the newest waiting message of each is kept.
class TelemetryQueue {
 public:
  explicit TelemetryQueue(std::size_t capacity) : capacity_(capacity) {}

  // Numbers the message (per topic, counting drops) and queues it.
  void push(const TopicInfo& info, ErasedMessage message, Stamp stamp);
  // Everything waiting: light messages in order, then the newest heavy ones.
  std::vector<TelemetryItem> takeAll();
  bool empty() const { return light_.empty() && heavy_.empty(); }
  // The latest message of each latched topic, sent or not (it may have been dropped).
  std::vector<TelemetryItem> latched() const;
  std::uint64_t dropped() const { return dropped_; }
  std::uint64_t conflated() const { return conflated_; }

 private:
  const std::size_t capacity_;
  std::deque<TelemetryItem> light_;
  std::map<std::string, TelemetryItem> heavy_;
  std::map<std::string, TelemetryItem> latched_;
  std::map<std::string, std::uint64_t> sequences_;
  std::uint64_t dropped_ = 0;
  std::uint64_t conflated_ = 0;
};

}  // namespace attendant::io
