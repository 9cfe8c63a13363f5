#include "backend/io/transport/telemetry_publisher.h"

#include "attendant/envelope.pb.h"
#include "backend/msgs/schema_version.h"

namespace attendant::io {
namespace {

constexpr auto kLatchedPeriod = std::chrono::seconds(1);

}  // namespace

TelemetryPublisher::TelemetryPublisher(zmq::socket_t socket, std::size_t capacity)
    : socket_(std::move(socket)), queue_(capacity) {
  thread_ = std::thread([this] { run(); });
}

TelemetryPublisher::~TelemetryPublisher() { stop(); }

void TelemetryPublisher::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  ready_.notify_all();
  thread_.join();
  socket_.close();
}

void TelemetryPublisher::offer(const TopicInfo& info, ErasedMessage message, Stamp stamp) {
  if (!info.encode) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    queue_.push(info, std::move(message), stamp);
  }
  ready_.notify_one();
}

TelemetryStats TelemetryPublisher::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {sent_.load(), queue_.dropped(), queue_.conflated()};
}

void TelemetryPublisher::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    ready_.wait_for(lock, kLatchedPeriod, [this] { return stopping_ || !queue_.empty(); });
    if (stopping_) return;
    const std::vector<TelemetryItem> items = queue_.takeAll();
    const std::vector<TelemetryItem> latched = queue_.latched();
    lock.unlock();
    for (const TelemetryItem& item : items) send(item);
    resendLatched(latched);
    lock.lock();
  }
}

void TelemetryPublisher::send(const TelemetryItem& item) {
  Envelope envelope;
  envelope.set_schema_version(kSchemaVersion);
  envelope.set_topic(item.info->name);
  envelope.set_schema_name(item.info->schema_name);
  envelope.set_stamp_ns(item.stamp.ns());
  envelope.set_sequence(item.sequence);
  envelope.set_payload(item.info->encode(item.message.get()));
  const std::string bytes = envelope.SerializeAsString();
  // PUB never blocks: at a subscriber's high-water mark libzmq drops for it.
  socket_.send(zmq::buffer(item.info->name), zmq::send_flags::sndmore | zmq::send_flags::dontwait);
  socket_.send(zmq::buffer(bytes), zmq::send_flags::dontwait);
  ++sent_;
  if (isLatchedTopic(*item.info)) latched_sent_[item.info->name] = std::chrono::steady_clock::now();
}

void TelemetryPublisher::resendLatched(const std::vector<TelemetryItem>& latched) {
  const auto now = std::chrono::steady_clock::now();
  for (const TelemetryItem& item : latched) {
    // Sent again as it was, same sequence number: a repeat, not a new message.
    const auto last = latched_sent_.find(item.info->name);
    if (last == latched_sent_.end() || now - last->second >= kLatchedPeriod) send(item);
  }
}

}  // namespace attendant::io
