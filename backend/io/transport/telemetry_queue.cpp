#include "backend/io/transport/telemetry_queue.h"

namespace attendant::io {

bool isLatchedTopic(const TopicInfo& info) { return info.name == topics::kBehaviorState.name; }

std::vector<TelemetryItem> TelemetryQueue::latched() const {
  std::vector<TelemetryItem> items;
  for (const auto& entry : latched_) items.push_back(entry.second);
  return items;
}

void TelemetryQueue::push(const TopicInfo& info, ErasedMessage message, Stamp stamp) {
  TelemetryItem item{&info, std::move(message), stamp, ++sequences_[info.name]};
  if (isLatchedTopic(info)) latched_[info.name] = item;
  if (info.heavy) {
    auto [it, inserted] = heavy_.try_emplace(info.name, item);
    if (!inserted) {
      it->second = std::move(item);
      ++conflated_;
    }
    return;
  }
  if (light_.size() >= capacity_) {
    light_.pop_front();
    ++dropped_;
  }
  light_.push_back(std::move(item));
}

std::vector<TelemetryItem> TelemetryQueue::takeAll() {
  std::vector<TelemetryItem> items(std::make_move_iterator(light_.begin()),
                                   std::make_move_iterator(light_.end()));
  light_.clear();
  for (auto& entry : heavy_) items.push_back(std::move(entry.second));
  heavy_.clear();
  return items;
}

}  // namespace attendant::io
