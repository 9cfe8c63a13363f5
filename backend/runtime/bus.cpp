#include "backend/runtime/bus.h"

#include <algorithm>

namespace attendant {

const TopicInfo& Bus::infoFor(std::string_view name, const std::type_info& type) const {
  const TopicInfo* info = findTopic(name);
  if (info == nullptr) {
    throw std::logic_error("topic '" + std::string(name) + "' is not in the topic registry");
  }
  if (info->native_type != std::type_index(type)) {
    throw std::logic_error("topic '" + std::string(name) + "' used with the wrong message type");
  }
  return *info;
}

Subscription Bus::subscribeAll(ErasedCallback callback) {
  return addSubscriber("", std::move(callback));
}

void Bus::publishErased(const TopicInfo& info, ErasedMessage message) {
  std::shared_ptr<const SubscriberList> topic_subscribers;
  std::shared_ptr<const SubscriberList> all_subscribers;
  {
    Registry& r = *registry_;
    std::lock_guard<std::mutex> lock(r.mutex);
    ++r.published[info.name];
    if (auto it = r.subscribers.find(info.name); it != r.subscribers.end()) {
      topic_subscribers = it->second;
    }
    if (auto it = r.subscribers.find(""); it != r.subscribers.end()) all_subscribers = it->second;
  }
  if (topic_subscribers) {
    for (const auto& subscriber : *topic_subscribers) subscriber.callback(info, message);
  }
  if (all_subscribers) {
    for (const auto& subscriber : *all_subscribers) subscriber.callback(info, message);
  }
}

Subscription Bus::addSubscriber(const std::string& topic, ErasedCallback callback) {
  Registry& r = *registry_;
  std::lock_guard<std::mutex> lock(r.mutex);
  const std::uint64_t id = r.next_id++;
  auto& list = r.subscribers[topic];
  auto updated =
      list ? std::make_shared<SubscriberList>(*list) : std::make_shared<SubscriberList>();
  updated->push_back({id, std::move(callback)});
  list = std::move(updated);
  std::weak_ptr<Registry> weak = registry_;
  return Subscription([weak, topic, id] {
    if (auto alive = weak.lock()) alive->remove(topic, id);
  });
}

void Bus::Registry::remove(const std::string& topic, std::uint64_t id) {
  std::lock_guard<std::mutex> lock(mutex);
  auto it = subscribers.find(topic);
  if (it == subscribers.end()) return;
  auto updated = std::make_shared<SubscriberList>();
  for (const auto& subscriber : *it->second) {
    if (subscriber.id != id) updated->push_back(subscriber);
  }
  it->second = std::move(updated);
}

void Bus::registerDropCounter(const std::string& topic, const std::string& subscriber,
                              std::shared_ptr<std::atomic<std::uint64_t>> counter) {
  std::lock_guard<std::mutex> lock(registry_->mutex);
  registry_->drop_sources.push_back({topic, subscriber, std::move(counter)});
}

std::uint64_t Bus::publishedCount(const std::string& topic) const {
  std::lock_guard<std::mutex> lock(registry_->mutex);
  const auto it = registry_->published.find(topic);
  return it == registry_->published.end() ? 0 : it->second;
}

void Bus::resetDrops() {
  std::lock_guard<std::mutex> lock(registry_->mutex);
  auto& sources = registry_->drop_sources;
  // The registry's is the last reference once the mailbox is destroyed.
  sources.erase(std::remove_if(sources.begin(), sources.end(),
                               [](const DropSource& s) { return s.counter.use_count() == 1; }),
                sources.end());
  for (const auto& source : sources) source.counter->store(0);
}

std::vector<msg::TopicDrops> Bus::drops() const {
  std::map<std::string, std::uint64_t> per_topic;
  {
    std::lock_guard<std::mutex> lock(registry_->mutex);
    for (const auto& source : registry_->drop_sources) {
      per_topic[source.topic] += source.counter->load();
    }
  }
  std::vector<msg::TopicDrops> out;
  for (const auto& [topic, dropped] : per_topic) out.push_back({topic, dropped});
  return out;
}

}  // namespace attendant
