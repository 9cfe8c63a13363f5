// Random access by time against a brute-force answer.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "backend/io/session/mcap_seek.h"
#include "tests/backend/io/session/sample_session.h"

namespace attendant {
namespace {

// Latest message per channel at or before t, by reading everything.
std::map<std::uint16_t, mcap::Message> bruteForce(const std::vector<mcap::Message>& all,
                                                  std::uint64_t t) {
  std::map<std::uint16_t, mcap::Message> out;
  for (const auto& m : all) {
    if (m.log_time > t) continue;
    auto it = out.find(m.channel_id);
    if (it == out.end() || m.log_time >= it->second.log_time) out[m.channel_id] = m;
  }
  return out;
}

void checkSeek(const mcap::McapReader& reader, Rng& rng) {
  auto all = reader.readAllMessages();
  ASSERT_TRUE(all.isOk());
  const auto& stats = reader.index().statistics;
  std::vector<std::uint64_t> times = {0, stats.message_start_time, stats.message_end_time,
                                      stats.message_end_time + 1000};
  for (int k = 0; k < 60; ++k) {
    times.push_back(static_cast<std::uint64_t>(
        rng.uniformInt(static_cast<std::int64_t>(stats.message_start_time),
                       static_cast<std::int64_t>(stats.message_end_time))));
  }
  for (const std::uint64_t t : times) {
    auto got = mcap::latestMessagesAt(reader, t);
    ASSERT_TRUE(got.isOk()) << got.status().message();
    const auto expected = bruteForce(all.value(), t);
    ASSERT_EQ(got.value().size(), expected.size()) << "t = " << t;
    for (const auto& m : got.value()) {
      const auto& e = expected.at(m.channel_id);
      EXPECT_EQ(m.log_time, e.log_time) << "t = " << t << " channel " << m.channel_id;
      EXPECT_EQ(m.data, e.data) << "t = " << t << " channel " << m.channel_id;
    }
  }
}

TEST(McapSeekTest, LatestMessagePerChannelMatchesBruteForce) {
  auto bytes = std::make_shared<std::string>();
  testing::SampleSessionOptions options;
  options.duration_s = 4.0;
  options.writer.chunk_size = 4 * 1024;
  Rng rng(41);
  testing::writeSampleSession(std::make_unique<mcap::StringSink>(bytes.get()), options, rng);
  for (auto mode : {mcap::ReadMode::kSummaryOnly, mcap::ReadMode::kScan}) {
    auto reader = mcap::McapReader::open(mcap::memorySource(bytes, bytes->size(), "m"), mode);
    ASSERT_TRUE(reader.isOk());
    EXPECT_GT(reader.value()->index().chunks.size(), 30u);
    checkSeek(*reader.value(), rng);
  }
}

TEST(McapSeekTest, ChannelFilterAndEmptyAnswers) {
  auto bytes = std::make_shared<std::string>();
  testing::SampleSessionOptions options;
  options.writer.chunk_size = 4 * 1024;
  Rng rng(42);
  testing::writeSampleSession(std::make_unique<mcap::StringSink>(bytes.get()), options, rng);
  auto reader = mcap::McapReader::open(mcap::memorySource(bytes, bytes->size(), "m"));
  ASSERT_TRUE(reader.isOk());
  auto before = mcap::latestMessagesAt(*reader.value(), 0);
  ASSERT_TRUE(before.isOk());
  EXPECT_TRUE(before.value().empty());  // every message is stamped after t = 0
  const mcap::Channel* imu = reader.value()->findChannel("/imu");
  ASSERT_NE(imu, nullptr);
  auto only = mcap::latestMessagesAt(*reader.value(), 1'000'000'000, {imu->id});
  ASSERT_TRUE(only.isOk());
  ASSERT_EQ(only.value().size(), 1u);
  EXPECT_EQ(only.value()[0].channel_id, imu->id);
  EXPECT_LE(only.value()[0].log_time, 1'000'000'000u);
  EXPECT_GT(only.value()[0].log_time, 1'000'000'000u - 10'000'000u);  // 100 Hz
}

// Counts what the reader takes from the file: the cost of a seek, measured
// without a clock.
class CountingSource final : public mcap::ByteSource {
 public:
  explicit CountingSource(std::unique_ptr<mcap::ByteSource> inner) : inner_(std::move(inner)) {}
  std::uint64_t size() const override { return inner_->size(); }
  Status read(std::uint64_t offset, std::uint64_t length, std::string* out) const override {
    bytes_read_ += length;
    return inner_->read(offset, length, out);
  }
  const std::string& name() const override { return inner_->name(); }
  std::uint64_t bytesRead() const { return bytes_read_; }

 private:
  std::unique_ptr<mcap::ByteSource> inner_;
  mutable std::uint64_t bytes_read_ = 0;
};

struct SeekCost {
  std::uint64_t file_size = 0;
  std::uint64_t max_bytes_per_seek = 0;
  std::size_t chunks = 0;
};

// Every registry topic at a tenth of its nominal rate for `duration_s`,
// 16 KiB chunks; the most bytes any of 20 seeks read from the file.
SeekCost seekCostOfSession(double duration_s) {
  auto bytes = std::make_shared<std::string>();
  testing::SampleSessionOptions options;
  options.duration_s = duration_s;
  options.rate_scale = 0.1;
  options.writer.chunk_size = 16 * 1024;
  Rng rng(43);
  testing::writeSampleSession(std::make_unique<mcap::StringSink>(bytes.get()), options, rng);
  auto counting = std::make_unique<CountingSource>(mcap::memorySource(bytes, bytes->size(), "s"));
  const CountingSource* counter = counting.get();
  auto reader = mcap::McapReader::open(std::move(counting), mcap::ReadMode::kSummaryOnly);
  EXPECT_TRUE(reader.isOk());
  SeekCost cost{bytes->size(), 0, reader.value()->index().chunks.size()};
  const auto end = static_cast<std::int64_t>(reader.value()->index().statistics.message_end_time);
  for (int k = 0; k < 20; ++k) {
    const auto t = static_cast<std::uint64_t>(rng.uniformInt(end / 20, end));
    const std::uint64_t before = counter->bytesRead();
    auto latest = mcap::latestMessagesAt(*reader.value(), t);
    EXPECT_TRUE(latest.isOk());
    EXPECT_FALSE(latest.value().empty());
    cost.max_bytes_per_seek = std::max(cost.max_bytes_per_seek, counter->bytesRead() - before);
  }
  return cost;
}

// The target is the latest message of every topic within 100 ms on a
// 10-minute session (BM_SeekTenMinuteSession measures it). What makes that
// hold whatever the length: a seek reads a bounded part of the file, the
// chunks holding the answers and their indexes, not a scan from the start.
TEST(McapSeekTest, ASeekOnATenMinuteSessionReadsAboutAsMuchAsOnAOneMinuteOne) {
  const SeekCost minute = seekCostOfSession(60.0);
  const SeekCost ten_minutes = seekCostOfSession(600.0);
  RecordProperty("file_bytes_10min", std::to_string(ten_minutes.file_size));
  RecordProperty("max_seek_bytes_10min", std::to_string(ten_minutes.max_bytes_per_seek));
  RecordProperty("max_seek_bytes_1min", std::to_string(minute.max_bytes_per_seek));
  EXPECT_GT(ten_minutes.chunks, 5 * minute.chunks);
  EXPECT_LT(ten_minutes.max_bytes_per_seek, ten_minutes.file_size / 20)
      << ten_minutes.max_bytes_per_seek << " of " << ten_minutes.file_size << " bytes";
  // Chunks cover varying spans of rarely published topics, so a little more
  // is read from the longer file, never in proportion to its length.
  EXPECT_LT(ten_minutes.max_bytes_per_seek, 2 * minute.max_bytes_per_seek + 64 * 1024)
      << "10 min: " << ten_minutes.max_bytes_per_seek << " B, 1 min: " << minute.max_bytes_per_seek
      << " B";
}

}  // namespace
}  // namespace attendant
