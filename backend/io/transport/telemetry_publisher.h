// Publishes every bus message to remote consoles from its own thread, so
// encoding and sending never slow the backend.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <zmq.hpp>

#include "backend/io/transport/telemetry_queue.h"

namespace attendant::io {

struct TelemetryStats {
  std::uint64_t sent = 0;
  std::uint64_t dropped = 0;    // light messages dropped because the queue was full
  std::uint64_t conflated = 0;  // heavy messages replaced by a newer one before sending
};

// offer(), stats() and stop() are thread-safe; offer() never waits for the
// network. The PUB socket is used only by the publisher's thread. Heavy
// topics are conflated (see TelemetryQueue). Topics published only on change
// (the behaviour's state) are latched: their last message is sent again every
// second while nothing newer comes, so a console that connects late learns
// the current state.
class TelemetryPublisher {
 public:
  // Takes ownership of a bound PUB socket and starts the thread; `capacity`
  // light messages may wait.
  TelemetryPublisher(zmq::socket_t socket, std::size_t capacity);
  ~TelemetryPublisher();
  // Joins the thread and closes the socket; later offers are ignored.
  void stop();
  TelemetryPublisher(const TelemetryPublisher&) = delete;
  TelemetryPublisher& operator=(const TelemetryPublisher&) = delete;

  // `stamp` is the backend time of publication. Sequence numbers are given
  // here, per topic, so drops show as gaps at the console.
  void offer(const TopicInfo& info, ErasedMessage message, Stamp stamp);
  TelemetryStats stats() const;

 private:
  void run();
  void send(const TelemetryItem& item);
  void resendLatched(const std::vector<TelemetryItem>& latched);

  zmq::socket_t socket_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  TelemetryQueue queue_;
  bool stopping_ = false;
  std::atomic<std::uint64_t> sent_{0};
  // When each latched topic was last sent; the publisher's thread only.
  std::map<std::string, std::chrono::steady_clock::time_point> latched_sent_;
  std::thread thread_;
};

}  // namespace attendant::io
