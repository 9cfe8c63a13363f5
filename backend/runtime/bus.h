// The typed in-process message bus.
//
// Messages are immutable and shared (`shared_ptr<const T>`): one allocation
// per message however many subscribers. Callbacks run synchronously on the
// publisher's thread, so they must be quick; a slow consumer subscribes
// through a Mailbox (bounded, drops the oldest and counts).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "backend/msgs/operation_msgs.h"
#include "backend/msgs/topics.h"
#include "backend/runtime/mailbox.h"
#include "backend/runtime/subscription.h"

namespace attendant {

using ErasedMessage = std::shared_ptr<const void>;
using ErasedCallback = std::function<void(const TopicInfo&, const ErasedMessage&)>;

// The callback type of a topic, in a non-deduced context so that lambdas
// convert to it (T is deduced from the Topic argument alone).
template <typename T>
struct CallbackFor {
  using type = std::function<void(const std::shared_ptr<const T>&)>;
};

template <typename T>
struct MailboxHandle {
  std::shared_ptr<Mailbox<T>> mailbox;
  Subscription subscription;
  Mailbox<T>* operator->() const { return mailbox.get(); }
};

// Thread-safe: publish and subscribe from any thread. Subscribing or
// cancelling inside a callback is allowed (the subscriber list is copied on
// write); a cancelled callback may still receive a message already in flight.
// Subscriptions may outlive the bus.
class Bus {
 public:
  template <typename T>
  void publish(Topic<T> topic, std::shared_ptr<const T> message) {
    publishErased(infoFor(topic.name, typeid(T)), std::move(message));
  }
  template <typename T>
  void publish(Topic<T> topic, T message) {
    publish(topic, std::make_shared<const T>(std::move(message)));
  }

  template <typename T>
  Subscription subscribe(Topic<T> topic, typename CallbackFor<T>::type callback) {
    const TopicInfo& info = infoFor(topic.name, typeid(T));
    return addSubscriber(
        info.name, [callback = std::move(callback)](const TopicInfo&, const ErasedMessage& m) {
          callback(std::static_pointer_cast<const T>(m));
        });
  }

  // A bounded mailbox fed by the topic; its drops are reported as
  // `subscriber` on `topic` in drops().
  template <typename T>
  MailboxHandle<T> mailbox(Topic<T> topic, std::size_t capacity, const std::string& subscriber,
                           std::shared_ptr<WakeSignal> wake = nullptr) {
    auto box = std::make_shared<Mailbox<T>>(capacity, std::move(wake));
    registerDropCounter(std::string(topic.name), subscriber, box->dropCounter());
    std::weak_ptr<Mailbox<T>> weak = box;
    Subscription subscription =
        subscribe<T>(topic, [weak](const std::shared_ptr<const T>& message) {
          if (auto alive = weak.lock()) alive->push(message);
        });
    return {std::move(box), std::move(subscription)};
  }

  // Every message on every topic (recorder, transport, diagnostics).
  Subscription subscribeAll(ErasedCallback callback);

  // For sources that hold type-erased messages (session replay): `message`
  // must point to an object of `info.native_type`.
  void publishErased(const TopicInfo& info, ErasedMessage message);

  std::uint64_t publishedCount(const std::string& topic) const;
  // Drops per topic, summed over its mailboxes, for /diagnostics.
  std::vector<msg::TopicDrops> drops() const;
  // Counts drops from zero again and forgets the counters of mailboxes
  // that are gone (a new run: Backend::restart).
  void resetDrops();

 private:
  struct Subscriber {
    std::uint64_t id;
    ErasedCallback callback;
  };
  using SubscriberList = std::vector<Subscriber>;
  struct DropSource {
    std::string topic;
    std::string subscriber;
    std::shared_ptr<std::atomic<std::uint64_t>> counter;
  };
  // The bus's state, shared with its subscriptions through weak pointers so
  // that a subscription outliving the bus cancels harmlessly.
  struct Registry {
    std::mutex mutex;
    std::uint64_t next_id = 1;
    // Copy-on-write lists: publishers take a snapshot without holding the
    // lock while callbacks run. The key "" holds subscribeAll callbacks.
    std::map<std::string, std::shared_ptr<const SubscriberList>> subscribers;
    std::map<std::string, std::uint64_t> published;
    std::vector<DropSource> drop_sources;

    void remove(const std::string& topic, std::uint64_t id);
  };

  const TopicInfo& infoFor(std::string_view name, const std::type_info& type) const;
  Subscription addSubscriber(const std::string& topic, ErasedCallback callback);
  void registerDropCounter(const std::string& topic, const std::string& subscriber,
                           std::shared_ptr<std::atomic<std::uint64_t>> counter);

  std::shared_ptr<Registry> registry_ = std::make_shared<Registry>();
};

}  // namespace attendant
